format: 4
body:
  core:
    front:
      type: hinge
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
          attachment:
            type: hinge
            rotation: 1
    back:
      type: hinge
      rotation: 1
    right:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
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
        - w_yx: -2.7284416167027894
          w_xy: 2.780590184620958
          w_out: -0.7913362237428254
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8358467070540652
          w_xy: -0.7084907255908507
          w_out: -1.9325823405219196
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9723226685009063
          w_xy: -2.9873116586521187
          w_out: 0.22745266720634383
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.0314094208455908
          w_xy: -0.16313884860298855
          w_out: 1.998947853772643
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.25227751901907
          w_xy: -2.3371460504861568
          w_out: 1.2878501919966272
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.183999383573448
          w_xy: -1.3039274710853208
          w_out: 1.8198666556148935
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9492426295591985
          w_xy: -2.970532481647421
          w_out: 0.3230660366738002
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.097280694808938
          w_xy: -2.0010393554908674
          w_out: -1.460428561402166
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6158417443017165
          w_xy: 0.744208167932789
          w_out: -1.947915445942582
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.7284416167027894
        - from: 1
          to: 0
          weight: 0.8358467070540652
        - from: 0
          to: 2
          weight: -2.7284416167027894
        - from: 2
          to: 0
          weight: 2.9723226685009063
        - from: 0
          to: 4
          weight: -2.7284416167027894
        - from: 4
          to: 0
          weight: 2.25227751901907
        - from: 0
          to: 5
          weight: 1.7802547614017472
        - from: 5
          to: 0
          weight: -2.3729942838987426
        - from: 1
          to: 2
          weight: 0.8358467070540652
        - from: 2
          to: 1
          weight: 2.9723226685009063
        - from: 1
          to: 3
          weight: 0.8358467070540652
        - from: 3
          to: 1
          weight: 0.0314094208455908
        - from: 2
          to: 3
          weight: 2.9723226685009063
        - from: 3
          to: 2
          weight: 0.0314094208455908
        - from: 4
          to: 5
          weight: -1.0074631516825594
        - from: 5
          to: 4
          weight: -2.3729942838987426
        - from: 5
          to: 6
          weight: 0.30257168368887427
        - from: 6
          to: 5
          weight: -2.8453174568186377
        - from: 5
          to: 7
          weight: -1.7130970003325787
        - from: 7
          to: 5
          weight: -0.7111804576273563
        - from: 6
          to: 7
          weight: -2.3119306621057065
        - from: 7
          to: 6
          weight: -0.7926603130335081
        - from: 6
          to: 8
          weight: 1.0935580334741588
        - from: 8
          to: 6
          weight: -2.8175227763138437
        - from: 7
          to: 8
          weight: -2.8747886820925244
        - from: 8
          to: 7
          weight: 1.9634162975132272
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -0.16720922144415007
          w_xy: 1.3417880735397132
          w_out: -1.9329167045874682
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.1594730531818316
          w_xy: 1.1561191140379663
          w_out: 1.6511446516551354
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9872943497899755
          w_xy: -2.851579693903263
          w_out: -0.22333547462799494
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.741675126195271
          w_xy: 2.5677974568220643
          w_out: -1.3594878283840803
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.938036220182452
          w_xy: 2.4563026256805336
          w_out: 0.7927530027570802
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2507514916637075
          w_xy: 0.06633602414897002
          w_out: 1.9491040880282673
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9375576501074017
          w_xy: 2.938064379669962
          w_out: -0.0008338870008040583
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.06383495195695801
          w_xy: 1.2484771860216213
          w_out: -1.9494772608055673
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9089908703307645
          w_xy: -2.379358345814356
          w_out: -0.8715766950036203
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.7225155174289535
        - from: 1
          to: 0
          weight: 2.8530450373113205
        - from: 0
          to: 2
          weight: -2.391786770051046
        - from: 2
          to: 0
          weight: -1.896514093845976
        - from: 0
          to: 4
          weight: 2.57847861092005
        - from: 4
          to: 0
          weight: 2.1434450558844786
        - from: 0
          to: 5
          weight: -0.48117235821762344
        - from: 5
          to: 0
          weight: 0.6347630795267871
        - from: 1
          to: 2
          weight: -0.823274095159688
        - from: 2
          to: 1
          weight: -1.1604809787832138
        - from: 1
          to: 3
          weight: 2.933299720441758
        - from: 3
          to: 1
          weight: 2.998896063174891
        - from: 2
          to: 3
          weight: -1.6473907183992376
        - from: 3
          to: 2
          weight: -1.3375571986588715
        - from: 4
          to: 5
          weight: -1.6416398260390914
        - from: 5
          to: 4
          weight: 2.078286651230102
        - from: 5
          to: 6
          weight: 1.2632456203920446
        - from: 6
          to: 5
          weight: -1.4428081142971814
        - from: 5
          to: 7
          weight: 2.8901334472945504
        - from: 7
          to: 5
          weight: 2.9717669288454323
        - from: 6
          to: 7
          weight: -2.369418840993471
        - from: 7
          to: 6
          weight: 2.2407422026240296
        - from: 6
          to: 8
          weight: -0.13736493862157023
        - from: 8
          to: 6
          weight: 0.26474767402888955
        - from: 7
          to: 8
          weight: -2.323584261751313
        - from: 8
          to: 7
          weight: 2.4455626723602597
    rotate:
      weights:
        oscillators:
        - w_yx: 2.1509799964387244
          w_xy: -1.7136896692328227
          w_out: 1.5248530238218347
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.669423648952643
          w_xy: -2.360105454673857
          w_out: 1.0786078596406468
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9534308330510517
          w_xy: -2.7992499858503193
          w_out: 0.5376362486032001
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9780592203512724
          w_xy: -2.9925563260178785
          w_out: -0.05055212529771222
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6094983446861093
          w_xy: -0.039342160150746444
          w_out: 1.98816284731151
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.2042369486590976
          w_xy: -0.6593207182440645
          w_out: 1.9001498775131016
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9553153502908455
          w_xy: -0.39665242115888233
          w_out: 1.9480852966201592
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6988356657941326
          w_xy: -0.13084596329645887
          w_out: 1.9806082171706274
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4368270633855439
          w_xy: 0.13599569729756134
          w_out: 1.9974613303767907
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.7044728299778966
        - from: 1
          to: 0
          weight: -2.09528977790796
        - from: 0
          to: 2
          weight: 2.9770131923563943
        - from: 2
          to: 0
          weight: 2.0381527590338395
        - from: 0
          to: 4
          weight: 0.45434724301400525
        - from: 4
          to: 0
          weight: 2.2578672413642624
        - from: 0
          to: 5
          weight: 1.611686172301396
        - from: 5
          to: 0
          weight: -2.934785464261485
        - from: 1
          to: 2
          weight: -2.966246111121347
        - from: 2
          to: 1
          weight: -2.632531227392084
        - from: 1
          to: 3
          weight: 2.9549219482795532
        - from: 3
          to: 1
          weight: 2.5938210395617545
        - from: 2
          to: 3
          weight: -2.9675151208594817
        - from: 3
          to: 2
          weight: -2.938576207111849
        - from: 4
          to: 5
          weight: 1.4765383161254633
        - from: 5
          to: 4
          weight: -2.7160974105527216
        - from: 5
          to: 6
          weight: -1.7670619511936492
        - from: 6
          to: 5
          weight: 2.937907696507641
        - from: 5
          to: 7
          weight: -2.984421319968344
        - from: 7
          to: 5
          weight: 2.194824701751922
        - from: 6
          to: 7
          weight: -1.9754980565338975
        - from: 7
          to: 6
          weight: 2.8723300898361868
        - from: 6
          to: 8
          weight: -2.945483699180861
        - from: 8
          to: 6
          weight: 2.367875186733035
        - from: 7
          to: 8
          weight: -2.1683047841473573
        - from: 8
          to: 7
          weight: 2.7840277167284504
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
  body_individual: 7671
  body_phase1_objectives:
    follow: 0.5255457821634222
    rotation: 54.35741197865441
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-05
  seed: 5
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 69.01416885568949
      generation: 144
      individual: 22385
    follow:
      fitness: 0.27004111924413515
      generation: 197
      individual: 35109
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
    fitness: 0.831429296607201
    generation: 40
    individual: 2098
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/paper/seed-05/run
    seed: 5
    task: right
    tool: multibrain trainer 0.1.0
