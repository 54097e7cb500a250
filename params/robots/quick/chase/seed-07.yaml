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
    left:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: brick
    back:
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
        - w_yx: 0.7289214714793324
          w_xy: -0.6811005383949464
          w_out: 1.943985146400225
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.365817310719476
          w_xy: 1.32183079836454
          w_out: -1.788110794681776
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.9324832210227263
          w_xy: -1.8945929030712332
          w_out: 1.540292305884236
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.1679195636869837
          w_xy: -2.1336217047403188
          w_out: 1.3942540231909089
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9989665626776505
          w_xy: 2.999854498125186
          w_out: 0.036095768309778474
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6226367399092322
          w_xy: 0.6706789721363252
          w_out: 1.952981253723668
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.0910934372797314
          w_xy: 2.12608865126294
          w_out: 1.4226024418722412
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.999846489853927
          w_xy: -2.9999407778686153
          w_out: -0.0038329344120981287
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.846015411599978
        - from: 1
          to: 0
          weight: -2.5308634565549113
        - from: 0
          to: 2
          weight: -2.1876925692912854
        - from: 2
          to: 0
          weight: 2.945012530926623
        - from: 0
          to: 3
          weight: -2.344914197034833
        - from: 3
          to: 0
          weight: 2.7865103468092984
        - from: 0
          to: 5
          weight: 2.8970471438139573
        - from: 5
          to: 0
          weight: -2.8668031343020415
        - from: 0
          to: 6
          weight: 1.9115001935314218
        - from: 6
          to: 0
          weight: -0.49275175784108055
        - from: 1
          to: 2
          weight: 0.1758061012748502
        - from: 2
          to: 1
          weight: 2.8287073841481467
        - from: 3
          to: 4
          weight: -2.286042989154968
        - from: 4
          to: 3
          weight: 0.3873685222191625
        - from: 3
          to: 5
          weight: 0.3848359454723614
        - from: 5
          to: 3
          weight: -1.9943005681315316
        - from: 3
          to: 6
          weight: -2.5469923133065557
        - from: 6
          to: 3
          weight: 2.487675416175777
        - from: 5
          to: 6
          weight: 2.411395216851766
        - from: 6
          to: 5
          weight: -2.825077839828218
        - from: 6
          to: 7
          weight: 2.355161872611103
        - from: 7
          to: 6
          weight: -0.2789541253137987
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -2.209014608001432
          w_xy: 2.7364094720560743
          w_out: -1.1006306631622675
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.5502515430214796
          w_xy: -1.9218941078599063
          w_out: -1.311331428690537
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8338557004975957
          w_xy: -1.7000764840671982
          w_out: 1.807733105581351
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.999223724899416
          w_xy: -2.8677109989570315
          w_out: -0.2744564815353368
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2360453019792739
          w_xy: 2.0349929833002784
          w_out: -1.6673395519323642
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9418729233708327
          w_xy: -2.9770947455130594
          w_out: 0.073505109936312
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8232372985004253
          w_xy: 2.4814936242153998
          w_out: -1.373728008521842
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.93669044703183
          w_xy: -2.593518735421889
          w_out: -0.7161717609912995
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.5502515430214796
        - from: 1
          to: 0
          weight: -2.209014608001432
        - from: 0
          to: 2
          weight: 0.8338557004975957
        - from: 2
          to: 0
          weight: -2.209014608001432
        - from: 0
          to: 3
          weight: 1.869239269085445
        - from: 3
          to: 0
          weight: 0.27928318808516855
        - from: 0
          to: 5
          weight: 2.9418729233708327
        - from: 5
          to: 0
          weight: -2.209014608001432
        - from: 0
          to: 6
          weight: 0.793405801228543
        - from: 6
          to: 0
          weight: -2.9527491507234376
        - from: 1
          to: 2
          weight: 0.8338557004975957
        - from: 2
          to: 1
          weight: 2.5502515430214796
        - from: 3
          to: 4
          weight: -2.9242081406869174
        - from: 4
          to: 3
          weight: 1.7605794355134292
        - from: 3
          to: 5
          weight: 1.3123247387243575
        - from: 5
          to: 3
          weight: 1.869239269085445
        - from: 3
          to: 6
          weight: 2.783458836402939
        - from: 6
          to: 3
          weight: -0.7369717941853694
        - from: 5
          to: 6
          weight: 0.793405801228543
        - from: 6
          to: 5
          weight: 2.248085001686902
        - from: 6
          to: 7
          weight: 2.265148251175663
        - from: 7
          to: 6
          weight: -2.9999837214005747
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
  body_individual: 451
  body_phase1_objectives:
    follow: 0.16721560711482555
    rotation: 13.10242124148381
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase/seed-07
  seed: 7
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 41.599018708890014
      generation: 29
      individual: 936
    follow:
      fitness: 0.7198549870781012
      generation: 40
      individual: 1730
  params:
    seed: 7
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
