format: 2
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
    left:
      type: hinge
      attachment:
        type: hinge
        rotation: 1
        attachment:
          type: hinge
          rotation: 1
    right:
      type: hinge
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
        - w_yx: -0.31729782205686724
          w_xy: -2.955189275815233
          w_out: 1.5971312400824116
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8755564687843311
          w_xy: -2.4619015549047933
          w_out: 0.2861646284627767
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.980495062032438
          w_xy: -0.5405889293399123
          w_out: -1.190791648934469
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.4445943062859046
          w_xy: 2.526522723069288
          w_out: -1.9380962784331581
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.3517044411016431
          w_xy: -2.9490307897184502
          w_out: 1.6109176888157248
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7926486391461198
          w_xy: 2.9400214001627054
          w_out: -1.048021281108089
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.867245466001805
          w_xy: 0.68834401803865
          w_out: -1.7352988329769294
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9888370758872647
          w_xy: 0.45835479352762676
          w_out: 1.234997170274428
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.67308656764553
          w_xy: -1.5379847581927668
          w_out: -0.5539843263950236
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.3067785005374324
        - from: 1
          to: 0
          weight: -0.3552890048669156
        - from: 0
          to: 2
          weight: 2.536270618178401
        - from: 2
          to: 0
          weight: 1.0100169769922176
        - from: 0
          to: 3
          weight: 2.2955816087977268
        - from: 3
          to: 0
          weight: 0.7798691855946804
        - from: 0
          to: 6
          weight: 1.315442519082087
        - from: 6
          to: 0
          weight: -2.394507687243436
        - from: 1
          to: 2
          weight: -2.8294961596507076
        - from: 2
          to: 1
          weight: -2.350058255715361
        - from: 3
          to: 4
          weight: 1.9580450271815881
        - from: 4
          to: 3
          weight: 0.27325776009030367
        - from: 3
          to: 5
          weight: 2.386506746488702
        - from: 5
          to: 3
          weight: -1.8976145769884072
        - from: 3
          to: 6
          weight: 0.2545928445750488
        - from: 6
          to: 3
          weight: 2.9788433251286484
        - from: 4
          to: 5
          weight: -0.9614009007562188
        - from: 5
          to: 4
          weight: -1.3749719570426753
        - from: 6
          to: 7
          weight: 2.6221489563744207
        - from: 7
          to: 6
          weight: -2.870396933310836
        - from: 6
          to: 8
          weight: 2.2632379947170236
        - from: 8
          to: 6
          weight: 1.8914409673582806
        - from: 7
          to: 8
          weight: -2.977546657897275
        - from: 8
          to: 7
          weight: 2.3328934210374808
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -1.342961875316343
          w_xy: 1.873190268699191
          w_out: -1.684611457469957
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7257468647016396
          w_xy: -0.10234205401120086
          w_out: -1.9806462645856786
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.445156572816373
          w_xy: -2.028617559878438
          w_out: -1.3234040319900604
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5905852034287575
          w_xy: 1.1913553708566191
          w_out: -1.9087327649471357
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.1019491417106897
          w_xy: -1.6090049893695317
          w_out: -1.5661540899925601
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.951544491527753
          w_xy: -2.998628058319427
          w_out: 0.14959122722523868
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.5154750927520535
          w_xy: 2.1189690061089967
          w_out: 1.2597565593458844
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.060132981297783654
          w_xy: -0.5670872833426535
          w_out: 1.9927685076036428
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.4479322974013806
          w_xy: -2.7559349355895746
          w_out: 0.9785684427656893
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.721449836726763
        - from: 1
          to: 0
          weight: -2.21573440946474
        - from: 0
          to: 2
          weight: 2.9799562902865078
        - from: 2
          to: 0
          weight: -2.7936945414251633
        - from: 0
          to: 3
          weight: -2.9430637607417616
        - from: 3
          to: 0
          weight: 2.6785530539269167
        - from: 0
          to: 6
          weight: -2.9008199055553607
        - from: 6
          to: 0
          weight: -2.889289144607872
        - from: 1
          to: 2
          weight: 2.9058756722840435
        - from: 2
          to: 1
          weight: -0.36651965557598754
        - from: 3
          to: 4
          weight: -1.2360059571558994
        - from: 4
          to: 3
          weight: 2.5289445021552286
        - from: 3
          to: 5
          weight: -1.8182907149956784
        - from: 5
          to: 3
          weight: 2.4188345182801028
        - from: 3
          to: 6
          weight: 0.756249253394836
        - from: 6
          to: 3
          weight: -1.546320167748088
        - from: 4
          to: 5
          weight: 1.5675848389093843
        - from: 5
          to: 4
          weight: 2.7555676062588903
        - from: 6
          to: 7
          weight: -2.8183311501047754
        - from: 7
          to: 6
          weight: 0.6149551984884708
        - from: 6
          to: 8
          weight: -2.9772250017156385
        - from: 8
          to: 6
          weight: 2.960044524521974
        - from: 7
          to: 8
          weight: -0.7321495289143579
        - from: 8
          to: 7
          weight: 2.7748592266347463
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
  solver_iterations: 4
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: restart
  prediction_distance: 0.02
  stabilization_iterations: 1
  ccd: true
provenance:
  body_individual: 48
  body_phase1_objectives:
    follow: 0.13203387738325748
    rotation: 10.26899178819716
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-sweep/seed-02
  seed: 2
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 25.810586803701824
      generation: 7
      individual: 607
    follow:
      fitness: 0.39619587918733357
      generation: 20
      individual: 1434
  params:
    seed: 2
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: net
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
        solver_iterations: 4
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
        refine: restart
        prediction_distance: 0.02
        stabilization_iterations: 1
        ccd: true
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
