format: 2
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
      type: hinge
      rotation: 1
      attachment:
        type: hinge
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
        - w_yx: 2.988076928497886
          w_xy: -2.9864411132602253
          w_out: 0.005925731022342401
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.99968419041858
          w_xy: 2.940909218980925
          w_out: -0.2129119863703977
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.979065636952484
          w_xy: -2.863782932911015
          w_out: 0.41761091347625023
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.4398416293077476
          w_xy: 2.078632338265667
          w_out: -1.308478520194417
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.4063254115398254
          w_xy: -0.14525302395571393
          w_out: -1.9980896199158689
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.86902861351226
          w_xy: -2.9811097929895696
          w_out: -0.4060134096800642
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7628665047552285
          w_xy: 2.9303038531831884
          w_out: 0.6065408042639996
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.603731443238114
          w_xy: 2.0411889592137853
          w_out: 1.5846872639969942
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7419250802127296
          w_xy: -0.1966749287782196
          w_out: 1.9751654483375023
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9828829760873488
        - from: 1
          to: 0
          weight: -2.998444896436954
        - from: 0
          to: 2
          weight: 2.9767556324134556
        - from: 2
          to: 0
          weight: 2.964687124267912
        - from: 0
          to: 3
          weight: -2.8791047744540945
        - from: 3
          to: 0
          weight: 2.05388839094002
        - from: 0
          to: 5
          weight: 2.9956584510309074
        - from: 5
          to: 0
          weight: 2.836221199236503
        - from: 0
          to: 7
          weight: -2.969861232945134
        - from: 7
          to: 0
          weight: 0.9805120898024207
        - from: 1
          to: 2
          weight: -2.9999848357711416
        - from: 2
          to: 1
          weight: 2.972341426933143
        - from: 3
          to: 4
          weight: 2.7541462079737027
        - from: 4
          to: 3
          weight: -0.23227657807305213
        - from: 3
          to: 5
          weight: 1.9752562194494288
        - from: 5
          to: 3
          weight: -2.592011768094163
        - from: 3
          to: 7
          weight: -1.4985561056067087
        - from: 7
          to: 3
          weight: -0.4105548138022554
        - from: 5
          to: 6
          weight: 2.884088170650582
        - from: 6
          to: 5
          weight: -2.7417560434089596
        - from: 5
          to: 7
          weight: -2.984740895910864
        - from: 7
          to: 5
          weight: 1.0801864893145547
        - from: 7
          to: 8
          weight: 2.1042213812352992
        - from: 8
          to: 7
          weight: -1.3406107910706244
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -1.6547526849004566
          w_xy: 1.257876823058296
          w_out: 1.746986660937925
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.967691867788222
          w_xy: -2.9999668113816402
          w_out: 0.1420693505483306
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8592264369195173
          w_xy: 1.283442918329516
          w_out: -1.8673358740774997
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.800621658057497
          w_xy: 1.4176009941181078
          w_out: 1.6859982052317735
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8945781921179066
          w_xy: -2.9804273794615566
          w_out: 0.3778949529597772
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.981272284584284
          w_xy: -2.896537318236884
          w_out: -0.3729903230617845
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9595588377262051
          w_xy: 0.5193036789181437
          w_out: 1.9379356715644012
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9560955833457583
          w_xy: -2.8449673707853713
          w_out: -0.48916934402546464
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6153374145428645
          w_xy: 0.16486263235750917
          w_out: 1.9829208859260579
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.4508514110423727
        - from: 1
          to: 0
          weight: -0.3485971002481188
        - from: 0
          to: 2
          weight: 1.8038923089198091
        - from: 2
          to: 0
          weight: 1.032463364913684
        - from: 0
          to: 3
          weight: 2.041346854189887
        - from: 3
          to: 0
          weight: -2.756595948274917
        - from: 0
          to: 5
          weight: 1.4994855340940672
        - from: 5
          to: 0
          weight: -2.9961094958279815
        - from: 0
          to: 7
          weight: 2.87878084699824
        - from: 7
          to: 0
          weight: -0.3821413545318051
        - from: 1
          to: 2
          weight: 0.5291875870369456
        - from: 2
          to: 1
          weight: 2.8468488653562214
        - from: 3
          to: 4
          weight: 2.372831250042264
        - from: 4
          to: 3
          weight: -2.999989056103087
        - from: 3
          to: 5
          weight: 2.823490343155672
        - from: 5
          to: 3
          weight: -0.5584001931932361
        - from: 3
          to: 7
          weight: -0.319137502831746
        - from: 7
          to: 3
          weight: 2.8014210414986636
        - from: 5
          to: 6
          weight: 0.4252407533570114
        - from: 6
          to: 5
          weight: 2.8118900020067135
        - from: 5
          to: 7
          weight: 1.0285638670248292
        - from: 7
          to: 5
          weight: 0.20044826517476733
        - from: 7
          to: 8
          weight: -2.7144049402425208
        - from: 8
          to: 7
          weight: 1.3724642762779866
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
  body_individual: 136
  body_phase1_objectives:
    follow: 0.3679505415670439
    rotation: 9.63699912616614
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-sweep/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 50.64062710841022
      generation: 17
      individual: 755
    follow:
      fitness: 2.25052902282655
      generation: 28
      individual: 1556
  params:
    seed: 1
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
