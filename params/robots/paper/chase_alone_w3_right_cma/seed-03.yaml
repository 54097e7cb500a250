format: 4
body:
  core:
    front:
      type: hinge
      rotation: 1
      attachment:
        type: brick
        rotation: 1
        front:
          type: brick
          rotation: 1
    left:
      type: hinge
      rotation: 1
      attachment:
        type: brick
        rotation: 1
    back:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
    right:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
  servo:
    range: 1.0471975511965979
    effort: 0.948013269
    velocity: 6.338968228
    armature: 0.002
    kp: 5.0
    kd: 0.05
controller:
  brains:
    follow:
      weights:
        oscillators:
        - w_yx: 1.2010378188059674
          w_xy: -2.4335764555101864
          w_out: -1.556350618818064
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.94929547982726
          w_xy: -2.8179353505213864
          w_out: 0.16587100188590528
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.276593476403061
          w_xy: -2.9542135482463627
          w_out: -0.8556441045587659
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.654874915005686
          w_xy: -2.9962655075056603
          w_out: -0.43108057149165463
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.3389298569659545
          w_xy: -1.2262259233828756
          w_out: -1.9763527850179203
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.279716504513481
          w_xy: 0.9689332492277887
          w_out: -1.6551516275021294
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.7750811402840507
        - from: 1
          to: 0
          weight: -2.6482639656975473
        - from: 0
          to: 2
          weight: 0.21760707626351544
        - from: 2
          to: 0
          weight: -2.9245597249646638
        - from: 0
          to: 4
          weight: 1.6954608605509458
        - from: 4
          to: 0
          weight: -0.8921289357191471
        - from: 1
          to: 2
          weight: 2.9999681326753094
        - from: 2
          to: 1
          weight: 1.8696347708932999
        - from: 1
          to: 4
          weight: -2.336809635478814
        - from: 4
          to: 1
          weight: 2.4833789786393767
        - from: 2
          to: 3
          weight: 2.442818612215543
        - from: 3
          to: 2
          weight: -0.7193567118260922
        - from: 2
          to: 4
          weight: -2.9980551654251673
        - from: 4
          to: 2
          weight: 2.1235234225038395
        - from: 4
          to: 5
          weight: -2.8498189299530314
        - from: 5
          to: 4
          weight: 0.819422713531627
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -2.1410746946188275
          w_xy: 6.1279389452010715
          w_out: 1.3142377861337171
          bias_x: 9.693901825366181
          bias_y: -4.813255694321196
        - w_yx: -3.189322270830285
          w_xy: 6.220243976687978
          w_out: -5.156835764649871
          bias_x: -1.66087309682856
          bias_y: 1.6149762396101188
        - w_yx: -3.286715837716984
          w_xy: -3.6647789934970216
          w_out: 5.387777897178927
          bias_x: 2.9909753332031417
          bias_y: -1.225004047815636
        - w_yx: 0.4870724683562726
          w_xy: 1.532000358926143
          w_out: -5.9583242957827
          bias_x: -2.679348009037182
          bias_y: -1.0619863161209757
        - w_yx: -2.502945713416902
          w_xy: 3.0429916916294193
          w_out: 6.598601666530879
          bias_x: -3.8996450248427172
          bias_y: 3.023694211766121
        - w_yx: 4.56689919060263
          w_xy: 2.473777141561314
          w_out: 5.257167744088878
          bias_x: -1.7360479111612022
          bias_y: -1.4898146080406893
        couplings:
        - from: 0
          to: 1
          weight: 2.03500508350421
        - from: 1
          to: 0
          weight: -2.1441196396981423
        - from: 0
          to: 2
          weight: 3.6391497779717317
        - from: 2
          to: 0
          weight: 5.688277419669225
        - from: 0
          to: 4
          weight: -3.475283547677048
        - from: 4
          to: 0
          weight: -3.6817909157222806
        - from: 1
          to: 2
          weight: 8.079149456867432
        - from: 2
          to: 1
          weight: 8.787943229291141
        - from: 1
          to: 4
          weight: 8.934762998802503
        - from: 4
          to: 1
          weight: 6.193212577504135
        - from: 2
          to: 3
          weight: -7.1699693264048765
        - from: 3
          to: 2
          weight: -9.870709304366878
        - from: 2
          to: 4
          weight: 3.303080754437765
        - from: 4
          to: 2
          weight: 0.0090769601324997
        - from: 4
          to: 5
          weight: -4.356579873915008
        - from: 5
          to: 4
          weight: -6.086380337149811
    rotate:
      weights:
        oscillators:
        - w_yx: 0.5918357003265788
          w_xy: -0.1577611608470889
          w_out: -1.9842463103401202
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7940577697575781
          w_xy: -1.4252471149892048
          w_out: -1.6859113225479587
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.624948076015893
          w_xy: -1.2408643828655606
          w_out: -1.7557276036259264
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.0652555919741524
          w_xy: -1.726797224694032
          w_out: -1.5471646120609477
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.38875864135471805
          w_xy: 0.04805245017893277
          w_out: -1.9967556671962705
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.37576913550936486
          w_xy: 0.8046924314803727
          w_out: -1.9606988893427566
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.7672840808956543
        - from: 1
          to: 0
          weight: -2.7102372716873773
        - from: 0
          to: 2
          weight: -2.9422767955579756
        - from: 2
          to: 0
          weight: 2.5184011776989963
        - from: 0
          to: 4
          weight: 0.004227425201186319
        - from: 4
          to: 0
          weight: -0.9719643548481256
        - from: 1
          to: 2
          weight: -1.2806328685365207
        - from: 2
          to: 1
          weight: -2.093543464115736
        - from: 1
          to: 4
          weight: 2.9117578898686167
        - from: 4
          to: 1
          weight: -2.591697593430729
        - from: 2
          to: 3
          weight: -0.6372531615433459
        - from: 3
          to: 2
          weight: 2.9990592863091363
        - from: 2
          to: 4
          weight: -2.792067221362032
        - from: 4
          to: 2
          weight: 2.840215030284622
        - from: 4
          to: 5
          weight: -1.9700394320884063
        - from: 5
          to: 4
          weight: 1.960143885869232
  tree:
    initial: rotate
    transitions:
    - from: any
      to: right
      when:
        tilt_above: 1.75
    - from: rotate
      to: follow
      when:
        angle_below: 0.2
    - from: follow
      to: stop
      when:
        distance_below: 0.3
      reached: true
    - from: follow
      to: rotate
      when:
        any:
        - angle_above: 0.8
        - lost_for: 1.0
    - from: stop
      to: rotate
      when:
        not: all_reached
    - from: right
      to: rotate
      when:
        held_for:
          seconds: 1.0
          when:
            tilt_below: 0.6
physics:
  control_period: 0.016666666666666666
  steps_per_control: 1
  solver_iterations: 1
  pgs_iterations: 2
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: checkpoint
  prediction_distance: 0.005
  stabilization_iterations: 1
  ccd: false
  colliders: compound
provenance:
  body_individual: 8183
  body_phase1_objectives:
    follow: 0.25329056248392706
    rotation: 31.19668502546906
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-03
  seed: 3
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 80.35840460528199
      generation: 180
      individual: 24175
    follow:
      fitness: 2.615793206066974
      generation: 44
      individual: 27468
  params:
    seed: 3
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: net
      heading: camera
      upright: 0.0
      target:
      - 5.0
      - 0.0
      steering: 1.0
      follow:
        p1: 0.01
        epsilon: 1e-6
        penalise_retreat: true
      chase_target:
      - -5.0
      - 0.0
      follow_alone: true
      physics:
        control_period: 0.016666666666666666
        steps_per_control: 1
        solver_iterations: 1
        pgs_iterations: 2
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
        refine: checkpoint
        prediction_distance: 0.005
        stabilization_iterations: 1
        ccd: false
        colliders: compound
    evolve:
      population: 100
      offspring: 50
      generations: 300
      tournament: 2
    learn:
      population: 100
      offspring: 50
      generations: 200
      tournament: 2
    neat:
      add_connection: 0.08
      add_node: 0.01
      weights: 0.9
      remove_connection: 0.02
      activation: 0.03
      max_weight: 8.0
      perturb_power: 0.2
      replace_power: 1.0
      replace_rate: 0.2
      hidden_activations:
      - tanh
      - step
      - gauss
      - sine
      - linear
      slope_range:
      - 0.05
      - 6.0
      initial_mutations: 5
    body:
      max_modules: 10
    brain:
      weight_scale: 3.0
      output_scale: 2.0
  extended:
    evaluation: 1286
    evaluations: 2100
    fitness: -0.9728129873912574
    generation: 85
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-03
    search: cma
    seed: 3
    task: right
    tool: multibrain trainer 0.1.0
