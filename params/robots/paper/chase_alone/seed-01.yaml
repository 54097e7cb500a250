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
        - w_yx: 0.9920190452191586
          w_xy: -0.8320371042421895
          w_out: -0.4575144739385558
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9773882430817317
          w_xy: 0.8769152962373498
          w_out: 0.2873313521504373
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9554258923762984
          w_xy: -0.9152156036202285
          w_out: -0.11499291104237308
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.926296736276316
          w_xy: 0.9466507295405369
          w_out: -0.05820811064024906
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8902192773310047
          w_xy: -0.970984873993459
          w_out: 0.23097250379451353
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.847464138442103
          w_xy: 0.988035502593932
          w_out: -0.4020043345392853
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7602800855232816
          w_xy: 0.9999726285653875
          w_out: -0.6854699165869647
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.809512175769623
          w_xy: 0.22687686975975838
          w_out: 1.6662135982304855
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.27256394156646196
          w_xy: -0.4244860142933768
          w_out: 1.9934152687272255
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.6761798806033151
        - from: 1
          to: 0
          weight: -0.8829224711742591
        - from: 0
          to: 2
          weight: 0.04074706501494021
        - from: 2
          to: 0
          weight: 0.45010266154617623
        - from: 0
          to: 6
          weight: -0.9997879781548941
        - from: 6
          to: 0
          weight: 0.6874066551868556
        - from: 0
          to: 7
          weight: -0.3889020726618157
        - from: 7
          to: 0
          weight: 0.7836317213704641
        - from: 1
          to: 2
          weight: -0.6098954652237025
        - from: 2
          to: 1
          weight: 0.9202375255714204
        - from: 1
          to: 3
          weight: 0.04586190617490857
        - from: 3
          to: 1
          weight: -0.5256820199749681
        - from: 2
          to: 3
          weight: 0.539036124520049
        - from: 3
          to: 2
          weight: -0.9506497282506644
        - from: 2
          to: 4
          weight: -0.13212685972906069
        - from: 4
          to: 2
          weight: 0.5973181518629719
        - from: 3
          to: 4
          weight: -0.4641333859601152
        - from: 4
          to: 3
          weight: 0.9739309523211869
        - from: 3
          to: 5
          weight: 0.2174007081659797
        - from: 5
          to: 3
          weight: -0.6644737029051009
        - from: 4
          to: 5
          weight: 0.3857491071982356
        - from: 5
          to: 4
          weight: -0.9899065615253861
        - from: 6
          to: 7
          weight: -0.8847228192175748
        - from: 7
          to: 6
          weight: -0.8448701802596082
        - from: 7
          to: 8
          weight: 0.3404035143794635
        - from: 8
          to: 7
          weight: 0.7656373876827477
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
  run: runs/paper-chase-alone/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 20.34429890711975
      generation: 178
      individual: 24072
    follow:
      fitness: 0.19279668128226346
      generation: 136
      individual: 32089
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
      weight_scale: 1.0
      output_scale: 2.0
