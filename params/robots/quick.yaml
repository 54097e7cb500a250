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
        - w_yx: 2.620018797557959
          w_xy: -2.357633659925998
          w_out: -0.15773817445828298
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9629455887843386
          w_xy: 0.707281114055806
          w_out: 1.3560386828508282
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.039089602048687
          w_xy: 1.245463597858612
          w_out: -1.974576114868241
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.3508695664263946
          w_xy: -1.9517938493641012
          w_out: 1.9854634403404148
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.913504481630963
          w_xy: -0.46201832135361853
          w_out: -1.4737608811299854
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.4376553263388523
          w_xy: 2.5525713399763585
          w_out: -0.06908410427052823
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8008028974234266
          w_xy: -2.3597404947207523
          w_out: 1.9000250908734486
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.4161538968675718
          w_xy: 0.710594023926977
          w_out: -1.8797082543187602
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8552565222585806
          w_xy: -1.949203356907928
          w_out: -0.544692331106909
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.9213682239948244
        - from: 1
          to: 0
          weight: -1.0107670957234238
        - from: 0
          to: 2
          weight: -1.9082045529386398
        - from: 2
          to: 0
          weight: -1.0980476750291288
        - from: 0
          to: 3
          weight: -0.9507230983069566
        - from: 3
          to: 0
          weight: 2.382060598932634
        - from: 0
          to: 6
          weight: -2.9722356374182857
        - from: 6
          to: 0
          weight: 1.7984012073381535
        - from: 0
          to: 8
          weight: -0.9507230983069566
        - from: 8
          to: 0
          weight: 1.4335683443989529
        - from: 1
          to: 2
          weight: -0.08692300333712413
        - from: 2
          to: 1
          weight: 2.540112212827677
        - from: 3
          to: 4
          weight: -1.3508695664263946
        - from: 4
          to: 3
          weight: 2.913504481630963
        - from: 3
          to: 5
          weight: -1.3508695664263946
        - from: 5
          to: 3
          weight: -2.4376553263388523
        - from: 3
          to: 6
          weight: -2.8825207335370147
        - from: 6
          to: 3
          weight: 2.6927723173145854
        - from: 3
          to: 8
          weight: -1.3508695664263946
        - from: 8
          to: 3
          weight: 2.8552565222585806
        - from: 4
          to: 5
          weight: 2.913504481630963
        - from: 5
          to: 4
          weight: -2.4376553263388523
        - from: 6
          to: 7
          weight: -2.9894478334388466
        - from: 7
          to: 6
          weight: -1.2999237767167147
        - from: 6
          to: 8
          weight: 2.6927723173145854
        - from: 8
          to: 6
          weight: -0.3757740917386402
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -1.42668045347591
          w_xy: 2.9175041958271564
          w_out: -1.2185177058615762
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.6065298567235757
          w_xy: -2.9589861709068335
          w_out: 1.1054237455579183
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.7786200377343044
          w_xy: 2.9861768265939705
          w_out: -0.9869908066651758
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.022706964977514704
          w_xy: -2.218992108069952
          w_out: 1.8322420914854554
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2811506251221196
          w_xy: -1.165248070203064
          w_out: 1.9995523556318981
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3024132038665455
          w_xy: 0.10421985833740213
          w_out: 1.7966828917078492
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.047211808968684
          w_xy: 2.792535743114041
          w_out: -1.4265322289984275
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8494253263922966
          w_xy: -2.7096528384507224
          w_out: 1.5204481227264846
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.27303610434146
          w_xy: -2.9750373396126255
          w_out: 0.5737773758321838
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.9046784395312515
        - from: 1
          to: 0
          weight: -0.7634841326439614
        - from: 0
          to: 2
          weight: -2.5262246723540205
        - from: 2
          to: 0
          weight: 2.540896002528828
        - from: 0
          to: 3
          weight: -2.9913010062689236
        - from: 3
          to: 0
          weight: -2.535044587732224
        - from: 0
          to: 6
          weight: 2.73739967854189
        - from: 6
          to: 0
          weight: -2.72607615667592
        - from: 0
          to: 8
          weight: 2.513490022054474
        - from: 8
          to: 0
          weight: -1.0625857887964376
        - from: 1
          to: 2
          weight: 2.949770923985402
        - from: 2
          to: 1
          weight: 0.5601365298254337
        - from: 3
          to: 4
          weight: 2.9117927948995384
        - from: 4
          to: 3
          weight: -2.3101204568590052
        - from: 3
          to: 5
          weight: -1.4218186810832918
        - from: 5
          to: 3
          weight: 2.943386371382506
        - from: 3
          to: 6
          weight: -1.41221228662128
        - from: 6
          to: 3
          weight: -0.42194534767020586
        - from: 3
          to: 8
          weight: 1.461644195784641
        - from: 8
          to: 3
          weight: -2.9342683452268936
        - from: 4
          to: 5
          weight: 2.9456927880006476
        - from: 5
          to: 4
          weight: -1.2920373244922965
        - from: 6
          to: 7
          weight: 1.3475672659724411
        - from: 7
          to: 6
          weight: 2.686435402748243
        - from: 6
          to: 8
          weight: 1.7974637669551827
        - from: 8
          to: 6
          weight: 2.8764616497436015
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
  body_individual: 375
  body_phase1_objectives:
    follow: 0.3749771439315319
    rotation: 4.170926901369956
  evolve_generations: 30
  learn_generations: 30
  run: /work/main/target/tmp/quick
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 33.88178850190189
      generation: 23
      individual: 726
    follow:
      fitness: 0.44211775006964543
      generation: 30
      individual: 1117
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
    evolve:
      population: 30
      offspring: 15
      generations: 30
      tournament: 2
    learn:
      population: 20
      offspring: 10
      generations: 30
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
