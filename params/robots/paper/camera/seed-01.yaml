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
        - w_yx: -0.44183679523696595
          w_xy: 0.056226174774657946
          w_out: -1.9343389070005617
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.40468196321630967
          w_xy: -0.7297938106500579
          w_out: -1.6308588566984243
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9610860639507448
          w_xy: -0.9926279345173614
          w_out: -0.15822351408121033
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8284919393494453
          w_xy: -0.5438516095870345
          w_out: 1.4278415457043132
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.10195571390213584
          w_xy: 0.29480945918310425
          w_out: 1.990293499492993
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6976720988403263
          w_xy: 0.9221229683451413
          w_out: 1.1259131013371748
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9979100388640829
          w_xy: 0.8933489365560294
          w_out: -0.5245099528401187
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9158861497002698
          w_xy: 0.6862497803871089
          w_out: -1.1519251287535928
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8324409569388401
          w_xy: 0.5497868834526722
          w_out: -1.4178778865348527
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.855553202266648
        - from: 1
          to: 0
          weight: -0.8760613830378103
        - from: 0
          to: 2
          weight: 0.5897188180166993
        - from: 2
          to: 0
          weight: -0.9942997761282774
        - from: 0
          to: 6
          weight: 0.16548710015004636
        - from: 6
          to: 0
          weight: 0.9744067531815551
        - from: 0
          to: 7
          weight: -0.5446509609685393
        - from: 7
          to: 0
          weight: -0.8620912646299433
        - from: 1
          to: 2
          weight: 0.94601049566383
        - from: 2
          to: 1
          weight: -0.19215383505387915
        - from: 1
          to: 3
          weight: -0.24116443409130778
        - from: 3
          to: 1
          weight: -0.7196817511216399
        - from: 2
          to: 3
          weight: 0.3582771700211319
        - from: 3
          to: 2
          weight: 0.6295079227865001
        - from: 2
          to: 4
          weight: -0.8991580009405726
        - from: 4
          to: 2
          weight: 0.07087284598655343
        - from: 3
          to: 4
          weight: -0.4863034282873777
        - from: 4
          to: 3
          weight: 0.9998783156769534
        - from: 3
          to: 5
          weight: -0.9125492889909731
        - from: 5
          to: 3
          weight: 0.8106190223498891
        - from: 4
          to: 5
          weight: -0.9822553120275552
        - from: 5
          to: 4
          weight: 0.6534404945130095
        - from: 6
          to: 7
          weight: 0.9410560424650835
        - from: 7
          to: 6
          weight: 0.680165851760153
        - from: 7
          to: 8
          weight: 0.20672455683765864
        - from: 8
          to: 7
          weight: -0.7118708245307326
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
  run: runs/paper-camera/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 20.34429890711975
      generation: 178
      individual: 24072
    follow:
      fitness: 0.7039480578246576
      generation: 78
      individual: 29172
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
