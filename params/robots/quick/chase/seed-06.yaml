format: 3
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
        type: hinge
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
        - w_yx: 2.2328531146642305
          w_xy: -2.196673348910288
          w_out: 1.3489801503998649
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.0258101638387846
          w_xy: -1.9859245078902836
          w_out: 1.4871560674585806
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.1756931096161445
          w_xy: -2.1384152445109166
          w_out: 1.3899233184160609
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.446485486749566
          w_xy: -1.399262945479081
          w_out: 1.7607154025971243
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9861648179565474
          w_xy: -0.9353499832293306
          w_out: 1.894655810075173
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.697027413054145
          w_xy: -1.6525247383198445
          w_out: 1.6593038568728125
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.5197397853080012
          w_xy: -1.4732505220570058
          w_out: 1.7333747752491149
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.931664216444462
        - from: 1
          to: 0
          weight: -0.607327471952205
        - from: 0
          to: 3
          weight: -0.8423774248592206
        - from: 3
          to: 0
          weight: 2.9952286901757814
        - from: 0
          to: 5
          weight: -2.827267712379472
        - from: 5
          to: 0
          weight: 1.3615347783146412
        - from: 1
          to: 2
          weight: 2.33694184764201
        - from: 2
          to: 1
          weight: -1.9231221985206135
        - from: 1
          to: 3
          weight: -2.9119606968769
        - from: 3
          to: 1
          weight: 1.6168938224566052
        - from: 1
          to: 5
          weight: -2.290037280009771
        - from: 5
          to: 1
          weight: -1.3696315051236763
        - from: 3
          to: 4
          weight: -0.1766593641846819
        - from: 4
          to: 3
          weight: 2.3443585050973352
        - from: 3
          to: 5
          weight: -1.2834112340684996
        - from: 5
          to: 3
          weight: 2.9991098141092176
        - from: 5
          to: 6
          weight: -2.3610733704962583
        - from: 6
          to: 5
          weight: 2.6779031779943767
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -0.7723697610121543
          w_xy: -2.3047148567160916
          w_out: -1.9059758577829884
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.995833186792295
          w_xy: 1.1172479798109545
          w_out: -1.163613776061232
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.09798933554513187
          w_xy: -2.7612473132887496
          w_out: -1.6496476500457342
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.1845316325976958
          w_xy: -2.9987881394050704
          w_out: -1.1237679594113597
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.020739205816236
          w_xy: 2.8617940166040747
          w_out: 0.5209574527779313
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9870923070044286
          w_xy: -1.004774494659713
          w_out: 1.2278667512145405
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.33780164974061844
          w_xy: -2.846303883173377
          w_out: -1.553790451056031
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.3066883039062259
        - from: 1
          to: 0
          weight: -2.8569221604790136
        - from: 0
          to: 3
          weight: 1.1845316325976958
        - from: 3
          to: 0
          weight: -0.7723697610121543
        - from: 0
          to: 5
          weight: 0.12926129230917835
        - from: 5
          to: 0
          weight: 2.9336589974620875
        - from: 1
          to: 2
          weight: 2.9898296117898804
        - from: 2
          to: 1
          weight: -0.009044902406269135
        - from: 1
          to: 3
          weight: -2.8116848287649283
        - from: 3
          to: 1
          weight: 0.3066883039062259
        - from: 1
          to: 5
          weight: -2.999934734578435
        - from: 5
          to: 1
          weight: 2.965362948870724
        - from: 3
          to: 4
          weight: -2.020739205816236
        - from: 4
          to: 3
          weight: 1.1845316325976958
        - from: 3
          to: 5
          weight: 0.12926129230917835
        - from: 5
          to: 3
          weight: 2.693998695282918
        - from: 5
          to: 6
          weight: -2.9940213960621938
        - from: 6
          to: 5
          weight: -0.42603626588610155
  tree:
    initial: rotate
    transitions:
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
  body_individual: 361
  body_phase1_objectives:
    follow: 2.588451573820066
    rotation: 3.4642203143098533
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase/seed-06
  seed: 6
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 47.278274185402346
      generation: 8
      individual: 623
    follow:
      fitness: 2.1027250837030564
      generation: 13
      individual: 1325
  params:
    seed: 6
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
