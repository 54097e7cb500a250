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
        - w_yx: 0.6595139695712492
          w_xy: -0.9172775727214034
          w_out: -1.1784760905410747
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9984027579979369
          w_xy: 0.8787568851470783
          w_out: -0.5470120636252813
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5705023752348233
          w_xy: -0.16533695651852007
          w_out: 1.8523862672461213
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2955528903787127
          w_xy: -0.6750643800040886
          w_out: -1.7350984046750721
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.934618843271708
          w_xy: 0.9970055537351965
          w_out: 0.28522741671135426
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8558826842717333
          w_xy: -0.5532306313356677
          w_out: 1.3837027562442716
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7147539263668283
          w_xy: -0.9449003122596238
          w_out: -1.052212219973915
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9208408740566565
          w_xy: 0.6662834981777697
          w_out: -1.1638174570728392
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8349871206061464
          w_xy: -0.9899816919690511
          w_out: -0.7086236935027722
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.7150481217223067
        - from: 1
          to: 0
          weight: -0.9998001335884846
        - from: 0
          to: 2
          weight: 0.7663973844292816
        - from: 2
          to: 0
          weight: 0.6890369032164707
        - from: 0
          to: 6
          weight: 0.9503428957260484
        - from: 6
          to: 0
          weight: -0.3623729016672347
        - from: 0
          to: 7
          weight: -0.5646050586526338
        - from: 7
          to: 0
          weight: 0.14933452098089808
        - from: 1
          to: 2
          weight: -0.9911621320918377
        - from: 2
          to: 1
          weight: 0.6316179422832002
        - from: 1
          to: 3
          weight: -0.9781206323452833
        - from: 3
          to: 1
          weight: 0.1464635566325388
        - from: 2
          to: 3
          weight: 0.5060478869370714
        - from: 3
          to: 2
          weight: 0.2216568577836319
        - from: 2
          to: 4
          weight: 0.4386317036206083
        - from: 4
          to: 2
          weight: -0.8694776793794954
        - from: 3
          to: 4
          weight: 0.36771917062071274
        - from: 4
          to: 3
          weight: -0.9046956715143795
        - from: 3
          to: 5
          weight: 0.4377333382583056
        - from: 5
          to: 3
          weight: 0.9247191384407473
        - from: 4
          to: 5
          weight: -0.9590720663463841
        - from: 5
          to: 4
          weight: 0.8929138443941456
        - from: 6
          to: 7
          weight: -0.992791517001402
        - from: 7
          to: 6
          weight: 0.9679611906042555
        - from: 7
          to: 8
          weight: -0.6651954004693986
        - from: 8
          to: 7
          weight: 0.7894285838986833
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
  run: runs/paper-sight/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 20.34429890711975
      generation: 178
      individual: 24072
    follow:
      fitness: 0.4471306254131253
      generation: 43
      individual: 27426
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
      sight: 0.8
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
