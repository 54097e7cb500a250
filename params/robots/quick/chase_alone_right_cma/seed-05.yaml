format: 4
body:
  core:
    front:
      type: hinge
      attachment:
        type: brick
    left:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
    back:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
    right:
      type: brick
      front:
        type: brick
      left:
        type: brick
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
        - w_yx: 2.8806552976521314
          w_xy: -2.760638608725441
          w_out: 0.6718603971812975
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.9052027715936402
          w_xy: -2.1671761913863135
          w_out: -1.4665424237820772
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.922134412548127
          w_xy: -2.820687579755245
          w_out: 0.5679052636974778
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2829904049836962
          w_xy: 1.5962665893263641
          w_out: 1.7537382802526027
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8960264711898613
          w_xy: -2.968567243257485
          w_out: -0.40608745641167476
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.6999532736083838
        - from: 1
          to: 0
          weight: 2.9669269420833837
        - from: 0
          to: 3
          weight: -2.810707359616576
        - from: 3
          to: 0
          weight: 2.648771757363641
        - from: 1
          to: 2
          weight: -2.888012304922057
        - from: 2
          to: 1
          weight: -1.7972025951107078
        - from: 1
          to: 3
          weight: -2.1141509207926203
        - from: 3
          to: 1
          weight: 1.022993715798003
        - from: 3
          to: 4
          weight: -2.977762724655264
        - from: 4
          to: 3
          weight: 0.16799779574920692
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -1.4112042691342834
          w_xy: -2.050532691056002
          w_out: -10.945075210703619
          bias_x: 5.462880526324245
          bias_y: 5.306433537584321
        - w_yx: -2.6550827401512143
          w_xy: 1.3562814288399487
          w_out: -11.421481931309065
          bias_x: 8.989077400087039
          bias_y: 11.10131251977298
        - w_yx: 1.3306982936108571
          w_xy: -2.4741049435878737
          w_out: -1.5434528417439553
          bias_x: -0.7221282876542473
          bias_y: -3.268170532950475
        - w_yx: -4.582383718350203
          w_xy: 10.968205933262231
          w_out: -6.559116026863293
          bias_x: 0.38858261260472604
          bias_y: 9.28493642454958
        - w_yx: -4.098356454889797
          w_xy: -1.710686156160485
          w_out: -0.5092752352103982
          bias_x: -5.135723834992513
          bias_y: 0.32749184486688676
        couplings:
        - from: 0
          to: 1
          weight: -4.184811118801729
        - from: 1
          to: 0
          weight: 1.7483918890852717
        - from: 0
          to: 3
          weight: 3.432767460413158
        - from: 3
          to: 0
          weight: 4.365529303628943
        - from: 1
          to: 2
          weight: 10.176039282173196
        - from: 2
          to: 1
          weight: 4.5608311300439635
        - from: 1
          to: 3
          weight: -0.9581318426313423
        - from: 3
          to: 1
          weight: 3.6516629378208734
        - from: 3
          to: 4
          weight: 6.720797422695521
        - from: 4
          to: 3
          weight: -8.936985829071336
    rotate:
      weights:
        oscillators:
        - w_yx: -0.16744263630535777
          w_xy: 0.47349907509001304
          w_out: 1.98852568492632
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8740414863878225
          w_xy: -2.770768863023883
          w_out: 0.6709882168282398
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.5154695148776796
          w_xy: 2.669744581506525
          w_out: 1.0023639226588288
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.3153510420041017
          w_xy: -2.1076807206526973
          w_out: 1.349286326548198
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9274219989062518
          w_xy: 2.8448003330816456
          w_out: -0.5368137500261162
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.1361633686013852
        - from: 1
          to: 0
          weight: 2.9973836000150813
        - from: 0
          to: 3
          weight: 2.9289486830075826
        - from: 3
          to: 0
          weight: -2.4628466724888587
        - from: 1
          to: 2
          weight: -0.07518986220874302
        - from: 2
          to: 1
          weight: -0.7724623639308974
        - from: 1
          to: 3
          weight: -0.9313985179855822
        - from: 3
          to: 1
          weight: -2.8871495980138913
        - from: 3
          to: 4
          weight: -2.9187947882806573
        - from: 4
          to: 3
          weight: 1.2452315239644913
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
  body_individual: 461
  body_phase1_objectives:
    follow: 0.7890658154310448
    rotation: 1.213082560703993
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-05
  seed: 5
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 29.80225440919723
      generation: 24
      individual: 869
    follow:
      fitness: 0.3873018244195888
      generation: 30
      individual: 1583
  params:
    seed: 5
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
      population: 30
      offspring: 15
      generations: 30
      tournament: 2
    learn:
      population: 30
      offspring: 15
      generations: 40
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
    evaluation: 535
    evaluations: 630
    fitness: -0.7704468892900578
    generation: 38
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/quick-chase-alone/seed-05
    search: cma
    seed: 5
    task: right
    tool: multibrain trainer 0.1.0
