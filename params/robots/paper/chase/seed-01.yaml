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
    left:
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
        - w_yx: -0.31000230204598955
          w_xy: 0.9195859886060315
          w_out: 0.8263083882028418
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.997687254513781
          w_xy: 0.020549929704275844
          w_out: 1.3802500707448802
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.43608499984709687
          w_xy: -0.9349535715212085
          w_out: -1.858482595661924
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.671575560232863
          w_xy: 0.6786240693777452
          w_out: 0.009554458820260662
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9383004942162824
          w_xy: 0.42746708351500656
          w_out: 1.8513376107280095
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.03010132390849396
          w_xy: -0.9982911409424172
          w_out: -1.3940158485314136
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9999965371097502
          w_xy: 0.09108073931816507
          w_out: 1.4789869308635049
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.17568155384925435
          w_xy: 0.9961285121288711
          w_out: 1.5884225714148579
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.49617291620870246
          w_xy: -0.8209287828543399
          w_out: -0.4402160074881566
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.51036157110353
        - from: 1
          to: 0
          weight: 0.7089580984132486
        - from: 0
          to: 2
          weight: 0.9830481843554103
        - from: 2
          to: 0
          weight: 0.949097342644247
        - from: 0
          to: 6
          weight: -0.3789300273945149
        - from: 6
          to: 0
          weight: -0.7606600869474559
        - from: 0
          to: 7
          weight: 0.40863740879187915
        - from: 7
          to: 0
          weight: -0.5308116936331666
        - from: 1
          to: 2
          weight: 0.6067547931964444
        - from: 2
          to: 1
          weight: 0.38901030694529765
        - from: 1
          to: 3
          weight: -0.19752157148759916
        - from: 3
          to: 1
          weight: -0.6470112999449833
        - from: 2
          to: 3
          weight: -0.964103006125921
        - from: 3
          to: 2
          weight: -0.9998665459295634
        - from: 2
          to: 4
          weight: -0.8353382324941074
        - from: 4
          to: 2
          weight: -0.4652514150889775
        - from: 3
          to: 4
          weight: 0.11421764313888137
        - from: 4
          to: 3
          weight: 0.35870670570642815
        - from: 3
          to: 5
          weight: 0.8222015453270968
        - from: 5
          to: 3
          weight: 0.9949341298851554
        - from: 4
          to: 5
          weight: 0.8786891323768731
        - from: 5
          to: 4
          weight: 0.7316196408792484
        - from: 6
          to: 7
          weight: -0.9995593104994082
        - from: 7
          to: 6
          weight: -0.14377721687992423
        - from: 7
          to: 8
          weight: 0.9814795418358726
        - from: 8
          to: 7
          weight: 0.8600923502526892
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -0.845687885031654
          w_xy: 0.778770756486002
          w_out: -1.1629133209919795
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.778527460219213
          w_xy: -0.845480888905211
          w_out: -1.1635441597275802
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.34205936885903254
          w_xy: -0.23183014451100045
          w_out: 1.9156086960528929
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.999805271451345
          w_xy: 0.9954515420293588
          w_out: -0.07566089655757349
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3047135082092009
          w_xy: -0.4121263100151248
          w_out: -1.8666637493263496
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8026864544041681
          w_xy: -0.7288475073686256
          w_out: 1.2832035232514885
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6414733830563282
          w_xy: -0.7253662210238012
          w_out: -1.4579241657334245
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.22727204417202812
          w_xy: 0.11387898525421378
          w_out: -1.970591111565599
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6381722692760973
          w_xy: -0.5454894476498064
          w_out: 1.6106801089470937
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.845687885031654
        - from: 1
          to: 0
          weight: 0.778527460219213
        - from: 0
          to: 2
          weight: -0.845687885031654
        - from: 2
          to: 0
          weight: 0.34205936885903254
        - from: 0
          to: 6
          weight: -0.24896107593391892
        - from: 6
          to: 0
          weight: 0.5337618312756686
        - from: 0
          to: 7
          weight: 0.7670815513591096
        - from: 7
          to: 0
          weight: -0.8573940674078259
        - from: 1
          to: 2
          weight: 0.778527460219213
        - from: 2
          to: 1
          weight: 0.34205936885903254
        - from: 1
          to: 3
          weight: 0.778527460219213
        - from: 3
          to: 1
          weight: -0.999805271451345
        - from: 2
          to: 3
          weight: 0.34205936885903254
        - from: 3
          to: 2
          weight: -0.999805271451345
        - from: 2
          to: 4
          weight: 0.34205936885903254
        - from: 4
          to: 2
          weight: 0.3047135082092009
        - from: 3
          to: 4
          weight: -0.999805271451345
        - from: 4
          to: 3
          weight: 0.3047135082092009
        - from: 3
          to: 5
          weight: -0.999805271451345
        - from: 5
          to: 3
          weight: 0.8026864544041681
        - from: 4
          to: 5
          weight: 0.3047135082092009
        - from: 5
          to: 4
          weight: 0.8026864544041681
        - from: 6
          to: 7
          weight: -0.9684887496936526
        - from: 7
          to: 6
          weight: 0.7525644477819643
        - from: 7
          to: 8
          weight: 0.9966349169712065
        - from: 8
          to: 7
          weight: 0.5373892472702839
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
  body_individual: 11519
  body_phase1_objectives:
    follow: 0.3250177847199361
    rotation: 9.066937706402715
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 20.34429890711975
      generation: 178
      individual: 24072
    follow:
      fitness: 5.471280831301416
      generation: 36
      individual: 27076
  params:
    seed: 1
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
