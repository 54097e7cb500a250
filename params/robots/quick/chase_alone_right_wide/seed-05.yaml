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
        - w_yx: -2.9606743430340767
          w_xy: -2.229220958231967
          w_out: -1.8029599656666355
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.98097014866767
          w_xy: -2.690343424241749
          w_out: -1.9702037769823846
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8389956600932282
          w_xy: -1.8644642793662916
          w_out: -1.6339732265684919
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8857415029741331
          w_xy: -2.2944650260150308
          w_out: -1.1047978276017227
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.2147125411481448
          w_xy: -0.4606985021070328
          w_out: 0.26194307342001544
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.926759683194473
        - from: 1
          to: 0
          weight: 2.955723021112939
        - from: 0
          to: 3
          weight: 2.939364906898672
        - from: 3
          to: 0
          weight: 0.7724380313850391
        - from: 1
          to: 2
          weight: 0.21886339072559216
        - from: 2
          to: 1
          weight: 0.8562189267948592
        - from: 1
          to: 3
          weight: -2.973617466850911
        - from: 3
          to: 1
          weight: -0.9429546927299867
        - from: 3
          to: 4
          weight: 2.8483049568202112
        - from: 4
          to: 3
          weight: -2.7186792700734004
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
    fitness: -0.8427163082819851
    generation: 34
    individual: 526
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/quick/seed-05/run
    seed: 5
    task: right
    tool: multibrain trainer 0.1.0
