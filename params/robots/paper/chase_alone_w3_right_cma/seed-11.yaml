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
    back:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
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
        - w_yx: -2.73582573916623
          w_xy: 2.4040283471103976
          w_out: 1.0145710229811706
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.663846799218054
          w_xy: 2.3014970687410163
          w_out: 1.1079940515782494
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.583774883876851
          w_xy: 2.1919736618641283
          w_out: 1.1980509073917895
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9632374274313458
          w_xy: -1.55608623922525
          w_out: 1.8128148076392883
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8546552336892685
          w_xy: 2.5868907150725233
          w_out: 0.818771117783041
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9011447749448127
          w_xy: 2.6666662544569517
          w_out: 0.7169890966425936
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.1916669723503244
          w_xy: 1.760017417175325
          w_out: -1.7379036304205515
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.7022568687784463
          w_xy: -2.3556442899652206
          w_out: -1.059872943803906
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.4121623624239
          w_xy: -1.952230345780165
          w_out: 1.6514214381195245
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.5906474002806207
        - from: 1
          to: 0
          weight: 2.6721389504683217
        - from: 0
          to: 2
          weight: 2.048508783604267
        - from: 2
          to: 0
          weight: -0.6084161664688821
        - from: 0
          to: 3
          weight: 1.8839997827366417
        - from: 3
          to: 0
          weight: -2.9925069813772054
        - from: 0
          to: 4
          weight: -0.2814968061929695
        - from: 4
          to: 0
          weight: 1.794920641127319
        - from: 0
          to: 6
          weight: 2.960620395188151
        - from: 6
          to: 0
          weight: 2.5138206914664094
        - from: 1
          to: 2
          weight: 0.42769196600089365
        - from: 2
          to: 1
          weight: 2.7432166918451495
        - from: 3
          to: 4
          weight: 0.7658513643530898
        - from: 4
          to: 3
          weight: 1.8705520897503707
        - from: 3
          to: 6
          weight: 2.6118860700933233
        - from: 6
          to: 3
          weight: 0.9468941149148287
        - from: 4
          to: 5
          weight: 2.411183066922507
        - from: 5
          to: 4
          weight: 1.0667955646171292
        - from: 4
          to: 6
          weight: -0.16903973461057845
        - from: 6
          to: 4
          weight: -2.3613714520817695
        - from: 6
          to: 7
          weight: -2.0954870661751674
        - from: 7
          to: 6
          weight: 2.9892978202497216
        - from: 6
          to: 8
          weight: -2.72351309945236
        - from: 8
          to: 6
          weight: -0.711658236890439
        - from: 7
          to: 8
          weight: 2.059562853867603
        - from: 8
          to: 7
          weight: 0.37492460319503107
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -3.772451197387582
          w_xy: 3.1190737051870845
          w_out: -6.472925939430209
          bias_x: -0.8110888453884921
          bias_y: -0.7182181941231294
        - w_yx: -6.302888854946831
          w_xy: -0.1438507323327345
          w_out: 3.046830244789874
          bias_x: 6.125801904646512
          bias_y: 2.7555535941215776
        - w_yx: -1.0338710017233856
          w_xy: -5.100052117085723
          w_out: -6.273369833408383
          bias_x: -5.929929695385562
          bias_y: -2.4720273273309274
        - w_yx: 0.492992904466381
          w_xy: -6.683676247463416
          w_out: 3.9170515854506633
          bias_x: 5.119683972245452
          bias_y: 0.2952021894380683
        - w_yx: -2.796516394929772
          w_xy: -0.5160108333996252
          w_out: -1.645021336666281
          bias_x: 0.9540380381927482
          bias_y: -2.5170095226807847
        - w_yx: 5.173987926141449
          w_xy: 3.589710512418737
          w_out: -5.488640120249063
          bias_x: -0.04665073409397691
          bias_y: -7.238546117529463
        - w_yx: 5.42450156387968
          w_xy: -2.736273505332075
          w_out: -6.2559051010153715
          bias_x: -7.2969638248840205
          bias_y: -8.254678482910874
        - w_yx: -4.226797219810351
          w_xy: -1.7452583265473918
          w_out: -3.4915504680158476
          bias_x: 5.174221398317394
          bias_y: 4.225582563106
        - w_yx: -2.8407563600685055
          w_xy: -1.817724642766042
          w_out: 5.000344720316074
          bias_x: -8.854301068978351
          bias_y: 2.410362465128721
        couplings:
        - from: 0
          to: 1
          weight: 6.8759759876272835
        - from: 1
          to: 0
          weight: 4.201036213890054
        - from: 0
          to: 2
          weight: -0.0685549096484287
        - from: 2
          to: 0
          weight: 2.9854731210230514
        - from: 0
          to: 3
          weight: -4.3910400205158355
        - from: 3
          to: 0
          weight: 2.1598949064468704
        - from: 0
          to: 4
          weight: -0.9256178310054508
        - from: 4
          to: 0
          weight: -4.04670742575407
        - from: 0
          to: 6
          weight: 2.0336857845513134
        - from: 6
          to: 0
          weight: 2.383867661148108
        - from: 1
          to: 2
          weight: -1.5647905508355842
        - from: 2
          to: 1
          weight: -0.7697371595970111
        - from: 3
          to: 4
          weight: 1.1189098948014862
        - from: 4
          to: 3
          weight: 6.11360062573578
        - from: 3
          to: 6
          weight: -2.483068619219485
        - from: 6
          to: 3
          weight: -2.0604720224793076
        - from: 4
          to: 5
          weight: -5.799632595523921
        - from: 5
          to: 4
          weight: -4.099764619416281
        - from: 4
          to: 6
          weight: 1.1298288815218203
        - from: 6
          to: 4
          weight: 0.7253585688877234
        - from: 6
          to: 7
          weight: -4.687911142738512
        - from: 7
          to: 6
          weight: -8.755889620065252
        - from: 6
          to: 8
          weight: 5.141680139419333
        - from: 8
          to: 6
          weight: 4.470971289071382
        - from: 7
          to: 8
          weight: -5.944236043921621
        - from: 8
          to: 7
          weight: -4.0620914764012745
    rotate:
      weights:
        oscillators:
        - w_yx: 2.4909810576899405
          w_xy: -2.968929760009348
          w_out: -0.7187054762795972
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.953283145507813
          w_xy: 2.891034298167276
          w_out: -0.093605416770936
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.915656282257194
          w_xy: -2.3237473106991438
          w_out: 0.8900708742452023
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7635317347261658
          w_xy: -1.9427241334875642
          w_out: -1.77318618183154
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.45100229942412196
          w_xy: -1.6888776846165259
          w_out: -1.86142950900815
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7813487146020557
          w_xy: 0.5476161405067983
          w_out: 1.998403415502006
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.299278836223894
          w_xy: -2.9063793953795196
          w_out: -0.9129149099058796
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7752073200371963
          w_xy: 2.9950459677976298
          w_out: 0.33057781991368634
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9900127669493832
          w_xy: -2.801904585500748
          w_out: 0.2828637874400617
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.578580521021328
        - from: 1
          to: 0
          weight: 0.7901654058824097
        - from: 0
          to: 2
          weight: -0.2792314681827108
        - from: 2
          to: 0
          weight: -1.2957808174957746
        - from: 0
          to: 3
          weight: 1.3843837905513505
        - from: 3
          to: 0
          weight: -2.96813462018677
        - from: 0
          to: 4
          weight: -2.870074700323256
        - from: 4
          to: 0
          weight: 2.0130429372567153
        - from: 0
          to: 6
          weight: -0.5486534566267391
        - from: 6
          to: 0
          weight: -2.98553582801872
        - from: 1
          to: 2
          weight: 1.7429813124478577
        - from: 2
          to: 1
          weight: -1.888540791294906
        - from: 3
          to: 4
          weight: 1.5383740943872435
        - from: 4
          to: 3
          weight: -2.434440960150579
        - from: 3
          to: 6
          weight: 2.3884447356744403
        - from: 6
          to: 3
          weight: 0.6244924735336852
        - from: 4
          to: 5
          weight: 2.485878449169423
        - from: 5
          to: 4
          weight: 2.281470084868461
        - from: 4
          to: 6
          weight: -2.9976663528398806
        - from: 6
          to: 4
          weight: 1.6592909006175762
        - from: 6
          to: 7
          weight: 2.801560022313896
        - from: 7
          to: 6
          weight: -2.252725925644288
        - from: 6
          to: 8
          weight: 2.99826859159059
        - from: 8
          to: 6
          weight: 2.204894683573867
        - from: 7
          to: 8
          weight: -2.9949904476684304
        - from: 8
          to: 7
          weight: 2.7472797990618028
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
  body_individual: 2880
  body_phase1_objectives:
    follow: 0.3677569447135771
    rotation: 31.133046436475812
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-sweep/seed-11
  seed: 11
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 83.83054783108548
      generation: 101
      individual: 20241
    follow:
      fitness: 0.8302064945576638
      generation: 67
      individual: 28619
  params:
    seed: 11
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
    evaluation: 2035
    evaluations: 2096
    fitness: 0.86533281991679
    generation: 127
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-11
    search: cma
    seed: 11
    task: right
    tool: multibrain trainer 0.1.0
