format: 3
body:
  core:
    front:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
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
        - w_yx: 0.27212451649353836
          w_xy: -0.6499112278127904
          w_out: 1.7632198523549678
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.28280188119605376
          w_xy: 0.14464428142462737
          w_out: -1.9949922460581964
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7506386431794358
          w_xy: 0.40516627875769134
          w_out: 1.6124011595359429
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.1980445516705804
          w_xy: -0.23041573500365864
          w_out: 1.9997254026526667
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9446871677146913
          w_xy: -0.7206725989520916
          w_out: -1.0455289268371464
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9854885428140706
          w_xy: -0.9660550534627067
          w_out: -0.0907006869172201
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.924243710651545
          w_xy: 0.679574551330198
          w_out: 1.1419287816342396
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9540284810441592
          w_xy: -0.7409836394004595
          w_out: -0.9943306182375208
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.22712500552800105
          w_xy: -0.2013568362791512
          w_out: 1.9998260055514319
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.27212451649353836
        - from: 1
          to: 0
          weight: 0.28280188119605376
        - from: 0
          to: 2
          weight: 0.27212451649353836
        - from: 2
          to: 0
          weight: -0.7506386431794358
        - from: 0
          to: 3
          weight: 0.27212451649353836
        - from: 3
          to: 0
          weight: -0.1980445516705804
        - from: 0
          to: 5
          weight: 0.27212451649353836
        - from: 5
          to: 0
          weight: 0.9854885428140706
        - from: 0
          to: 7
          weight: 0.27212451649353836
        - from: 7
          to: 0
          weight: 0.9540284810441592
        - from: 1
          to: 2
          weight: 0.28280188119605376
        - from: 2
          to: 1
          weight: -0.7506386431794358
        - from: 3
          to: 4
          weight: -0.1980445516705804
        - from: 4
          to: 3
          weight: 0.9446871677146913
        - from: 3
          to: 5
          weight: -0.1980445516705804
        - from: 5
          to: 3
          weight: 0.9854885428140706
        - from: 3
          to: 7
          weight: -0.1980445516705804
        - from: 7
          to: 3
          weight: 0.9540284810441592
        - from: 5
          to: 6
          weight: 0.9854885428140706
        - from: 6
          to: 5
          weight: -0.924243710651545
        - from: 5
          to: 7
          weight: 0.9854885428140706
        - from: 7
          to: 5
          weight: 0.9540284810441592
        - from: 7
          to: 8
          weight: 0.9540284810441592
        - from: 8
          to: 7
          weight: -0.22712500552800105
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.14914860363123256
          w_xy: -0.058270442922107715
          w_out: 1.9891926387713603
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.22093829350744018
          w_xy: -0.13099515059509087
          w_out: 1.968726439808353
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2915488932852568
          w_xy: -0.20302077128522436
          w_out: 1.9377536608642714
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2421697941586013
          w_xy: -0.1525993248648281
          w_out: 1.9605691486291328
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4009606462069018
          w_xy: -0.3156689007947542
          w_out: 1.8669140176025898
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.00356869292244062
          w_xy: 0.08772212252989073
          w_out: 1.9982250594446678
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.06944460586319445
          w_xy: 0.1602108560311265
          w_out: 1.9867430774795831
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.09119880530682842
          w_xy: 0.18171422732887213
          w_out: 1.9812528089980856
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.25639371903698827
          w_xy: 0.34354877371663717
          w_out: 1.9076991858954517
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.5759422849228079
        - from: 1
          to: 0
          weight: -0.83395697790384
        - from: 0
          to: 2
          weight: -0.9813225089837997
        - from: 2
          to: 0
          weight: 0.9684215595109277
        - from: 0
          to: 3
          weight: 0.8328520293704336
        - from: 3
          to: 0
          weight: -0.9815774088430035
        - from: 0
          to: 5
          weight: 0.994404394165823
        - from: 5
          to: 0
          weight: -0.9988750302376359
        - from: 0
          to: 7
          weight: -0.3249989143139807
        - from: 7
          to: 0
          weight: 0.3796260637877026
        - from: 1
          to: 2
          weight: 0.5147251948534599
        - from: 2
          to: 1
          weight: -0.8720175636980774
        - from: 3
          to: 4
          weight: -0.9966387824778717
        - from: 4
          to: 3
          weight: 0.7390210458219832
        - from: 3
          to: 5
          weight: -0.23392833998177706
        - from: 5
          to: 3
          weight: 0.4655769988791654
        - from: 3
          to: 7
          weight: -0.7819772032588856
        - from: 7
          to: 3
          weight: 0.677645190453769
        - from: 5
          to: 6
          weight: -0.6940015798121375
        - from: 6
          to: 5
          weight: 0.7399285055792093
        - from: 5
          to: 7
          weight: -0.9075936127262622
        - from: 7
          to: 5
          weight: 0.9408985168432198
        - from: 7
          to: 8
          weight: 0.9724469321260177
        - from: 8
          to: 7
          weight: -0.8332123480048398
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
  body_individual: 4966
  body_phase1_objectives:
    follow: 0.5692176951314007
    rotation: 10.09972682447529
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-upright/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 34.67910983620751
      generation: 43
      individual: 17334
    follow:
      fitness: 1.0679010297186078
      generation: 169
      individual: 33714
  params:
    seed: 1
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: sum
      upright: 0.0
      target:
      - 5.0
      - 0.0
      steering: 1.0
      follow:
        p1: 0.01
        epsilon: 1e-6
        penalise_retreat: true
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
      weight_scale: 1.0
      output_scale: 2.0
