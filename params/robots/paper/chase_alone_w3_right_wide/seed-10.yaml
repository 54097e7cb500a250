format: 4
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
    right:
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
        - w_yx: 2.6754206348112355
          w_xy: -2.975497194632231
          w_out: -0.58852670258925
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.20261354678283608
          w_xy: 1.1935323972278944
          w_out: 1.9434447126888144
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.4681007791382017
          w_xy: 1.7542414184841961
          w_out: -1.4000603575593877
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.6977844409388747
          w_xy: -2.428209514293387
          w_out: -1.4325499471410732
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.4083353399051246
          w_xy: -1.669989988961469
          w_out: 1.4480836324642816
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8773919538691906
          w_xy: 2.5527531123405387
          w_out: 1.3245555597181597
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.5087341967368546
          w_xy: 2.290160709482657
          w_out: 1.5325767835263138
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6474693293188793
          w_xy: -2.021874017292117
          w_out: 1.2269520363804294
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.3112926802174045
          w_xy: -2.139374497244218
          w_out: -1.6240797399824352
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.6296170886142654
        - from: 1
          to: 0
          weight: -2.95554468986067
        - from: 0
          to: 2
          weight: -2.3345502887336718
        - from: 2
          to: 0
          weight: 2.059336293609122
        - from: 0
          to: 3
          weight: 1.0699938715635369
        - from: 3
          to: 0
          weight: -2.6373639123289268
        - from: 0
          to: 6
          weight: 1.0699938715635369
        - from: 6
          to: 0
          weight: 2.7365859257930882
        - from: 1
          to: 2
          weight: 2.997925780666852
        - from: 2
          to: 1
          weight: 1.954202231147527
        - from: 3
          to: 4
          weight: 1.6977844409388747
        - from: 4
          to: 3
          weight: 2.4083353399051246
        - from: 3
          to: 5
          weight: 1.6977844409388747
        - from: 5
          to: 3
          weight: -1.8773919538691906
        - from: 3
          to: 6
          weight: 1.6977844409388747
        - from: 6
          to: 3
          weight: -1.5087341967368546
        - from: 4
          to: 5
          weight: 2.4083353399051246
        - from: 5
          to: 4
          weight: -1.8773919538691906
        - from: 6
          to: 7
          weight: -1.5087341967368546
        - from: 7
          to: 6
          weight: 2.6474693293188793
        - from: 6
          to: 8
          weight: -1.5087341967368546
        - from: 8
          to: 6
          weight: 1.3112926802174045
        - from: 7
          to: 8
          weight: 2.6474693293188793
        - from: 8
          to: 7
          weight: 1.3112926802174045
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 2.782772970832025
          w_xy: 1.6679103807212141
          w_out: -1.9111503441339177
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.188226378109037
          w_xy: -1.559596514099206
          w_out: -0.26993746488749426
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9401844273919606
          w_xy: -2.9811632955094796
          w_out: 1.6838504243345944
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8687551418101394
          w_xy: 1.447568731355915
          w_out: -1.8534555716519097
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8047068021830652
          w_xy: -1.9751911535047735
          w_out: 0.07320701136471987
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.6359232765061766
          w_xy: -2.796861919125578
          w_out: 1.903464767752309
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7628727976566547
          w_xy: 0.5772372604133552
          w_out: 0.938525116080454
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.0423726064568055
          w_xy: -2.5697322553928688
          w_out: 1.9804657167600068
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.3676865951011579
          w_xy: -2.3326735484106758
          w_out: 0.41437123296102635
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.963121673750437
        - from: 1
          to: 0
          weight: -2.651240370976741
        - from: 0
          to: 2
          weight: -1.5087548540860842
        - from: 2
          to: 0
          weight: 2.491001073413591
        - from: 0
          to: 3
          weight: 0.6249079741119367
        - from: 3
          to: 0
          weight: -1.3584776258680513
        - from: 0
          to: 6
          weight: -0.3144553457213495
        - from: 6
          to: 0
          weight: 0.2625538188069739
        - from: 1
          to: 2
          weight: 1.2311347878489
        - from: 2
          to: 1
          weight: -2.389637737329857
        - from: 3
          to: 4
          weight: 2.6956886748121125
        - from: 4
          to: 3
          weight: 1.406682695840107
        - from: 3
          to: 5
          weight: 2.4559535653859133
        - from: 5
          to: 3
          weight: -2.334246235759511
        - from: 3
          to: 6
          weight: 2.9995159964468012
        - from: 6
          to: 3
          weight: -2.9890631052422676
        - from: 4
          to: 5
          weight: 2.1580976563234815
        - from: 5
          to: 4
          weight: -2.009939243593796
        - from: 6
          to: 7
          weight: -2.5454385364471905
        - from: 7
          to: 6
          weight: -1.6726125381165327
        - from: 6
          to: 8
          weight: -2.2650515562554
        - from: 8
          to: 6
          weight: 2.1273163209621706
        - from: 7
          to: 8
          weight: -2.3616215715390383
        - from: 8
          to: 7
          weight: 1.7693812558299502
    rotate:
      weights:
        oscillators:
        - w_yx: -1.9048401671397022
          w_xy: 1.3909165248009216
          w_out: 1.66697439245399
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.924592338485046
          w_xy: -1.519867591350378
          w_out: 1.824931628158159
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9289260105598167
          w_xy: -2.999441927350745
          w_out: 0.2006359254643804
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.0674896978179063
          w_xy: 2.461106184652965
          w_out: -1.3030633947445882
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.1521303757075406
          w_xy: 0.7493421660641063
          w_out: -1.9770635858797716
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8366709768480485
          w_xy: -1.3241721599043064
          w_out: -1.69662214501991
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.461106184652965
          w_xy: 2.0674896978179063
          w_out: 1.3030633947445882
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7493421660641063
          w_xy: 0.1521303757075406
          w_out: 1.9770635858797716
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.3241721599043064
          w_xy: -1.8366709768480485
          w_out: 1.69662214501991
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.911732865678709
        - from: 1
          to: 0
          weight: -2.6251789997131123
        - from: 0
          to: 2
          weight: 2.6342168097025667
        - from: 2
          to: 0
          weight: -2.958874006855634
        - from: 0
          to: 3
          weight: 2.7068662625572446
        - from: 3
          to: 0
          weight: 2.793328638773535
        - from: 0
          to: 6
          weight: 0.3979708482015051
        - from: 6
          to: 0
          weight: -2.932679536039872
        - from: 1
          to: 2
          weight: 2.9779354269789855
        - from: 2
          to: 1
          weight: -0.07849520458835285
        - from: 3
          to: 4
          weight: 2.9741836750439488
        - from: 4
          to: 3
          weight: -2.333131227706248
        - from: 3
          to: 5
          weight: -1.4323877631790236
        - from: 5
          to: 3
          weight: 1.6920163317416375
        - from: 3
          to: 6
          weight: 2.7044191517259883
        - from: 6
          to: 3
          weight: 2.389417525057291
        - from: 4
          to: 5
          weight: 2.512150996236162
        - from: 5
          to: 4
          weight: -2.998666183173384
        - from: 6
          to: 7
          weight: 2.835191574211641
        - from: 7
          to: 6
          weight: -1.9079762382061354
        - from: 6
          to: 8
          weight: -0.8752120029065475
        - from: 8
          to: 6
          weight: 2.1540534770960496
        - from: 7
          to: 8
          weight: 2.7897663507631973
        - from: 8
          to: 7
          weight: -2.9557840304326235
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
  body_individual: 12992
  body_phase1_objectives:
    follow: 0.2633145464790777
    rotation: 43.42515223421295
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-10
  seed: 10
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 67.26633437358609
      generation: 184
      individual: 24353
    follow:
      fitness: 0.7498452447513801
      generation: 142
      individual: 32359
  params:
    seed: 10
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
    fitness: 0.9453884477716259
    generation: 19
    individual: 1006
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right/wide10
    seed: 10
    task: right
    tool: multibrain trainer 0.1.0
