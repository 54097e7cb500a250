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
        - w_yx: 2.187166180908931
          w_xy: 1.7613838226907852
          w_out: -1.9910353420174154
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.015710174438638
          w_xy: 2.672328600670528
          w_out: -1.8596739403777758
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.37743891541313146
          w_xy: 2.999999938843892
          w_out: -1.32241245001018
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.7740239896095895
          w_xy: 2.623529674034994
          w_out: -0.42835872393504065
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.6632589465290981
          w_xy: -2.26721665125312
          w_out: 1.9819214189986358
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.915959900117254
          w_xy: -1.0669373488473575
          w_out: -0.9323597888868936
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.20413704752491746
          w_xy: -2.9434637315055214
          w_out: 1.5871609547549919
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.741088876946484
          w_xy: 1.5548879564582818
          w_out: 0.5981355062674862
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.086073608882565
          w_xy: 1.8759315844511568
          w_out: -1.9978200498898069
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.9595337466614758
        - from: 1
          to: 0
          weight: 2.9896989660813253
        - from: 0
          to: 2
          weight: -2.9841854044654923
        - from: 2
          to: 0
          weight: 2.496040396839689
        - from: 0
          to: 3
          weight: 2.7989081271407406
        - from: 3
          to: 0
          weight: -2.9493587007542463
        - from: 0
          to: 6
          weight: 2.752460070359511
        - from: 6
          to: 0
          weight: 2.6665625745186166
        - from: 1
          to: 2
          weight: -2.146017816349767
        - from: 2
          to: 1
          weight: 2.550590446343873
        - from: 3
          to: 4
          weight: -1.8230767417129194
        - from: 4
          to: 3
          weight: -1.7139169871222932
        - from: 3
          to: 5
          weight: -1.8713685694163211
        - from: 5
          to: 3
          weight: 2.884722791642874
        - from: 3
          to: 6
          weight: -1.6737179167353389
        - from: 6
          to: 3
          weight: -0.08170269906186903
        - from: 4
          to: 5
          weight: -1.6119066870438195
        - from: 5
          to: 4
          weight: 2.9009467513233647
        - from: 6
          to: 7
          weight: -0.2652391855568414
        - from: 7
          to: 6
          weight: -2.7654236427294383
        - from: 6
          to: 8
          weight: -0.3262306168019968
        - from: 8
          to: 6
          weight: 1.9962616079164444
        - from: 7
          to: 8
          weight: -2.715610022513217
        - from: 8
          to: 7
          weight: 2.041593673415118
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
    fitness: 0.9368745178255562
    generation: 19
    individual: 1047
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 3
    run: runs/right/paper/seed-10
    seed: 10
    task: right
    tool: multibrain trainer 0.1.0
