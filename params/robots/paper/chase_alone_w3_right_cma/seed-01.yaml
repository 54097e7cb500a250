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
        - w_yx: 1.4883311503711196
          w_xy: -2.583922137049291
          w_out: -0.512927900268934
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.2944439861977537
          w_xy: 2.981152621321371
          w_out: 1.2578488100077672
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.976780993811455
          w_xy: -2.849781425629044
          w_out: -1.7914994290001256
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.1254719388125918
          w_xy: 2.7650342954894587
          w_out: 0.7676014928893242
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4961651941037629
          w_xy: 2.965271552562309
          w_out: 1.6205568537619803
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9281238011116173
          w_xy: -0.6121528055461019
          w_out: 1.0842788543204096
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.939322249727601
          w_xy: -0.6409591062981639
          w_out: -1.6761968842828379
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9892216157862963
          w_xy: 0.21266367964716543
          w_out: -1.2999139728932816
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.68021912214087
          w_xy: -1.384727856462135
          w_out: -1.9031050307936357
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.9674775824209538
        - from: 1
          to: 0
          weight: -2.9153630333127944
        - from: 0
          to: 2
          weight: -2.776993794557713
        - from: 2
          to: 0
          weight: 2.516790904947453
        - from: 0
          to: 3
          weight: 0.40127125224590954
        - from: 3
          to: 0
          weight: -2.0873728328676564
        - from: 0
          to: 5
          weight: 0.486753566189324
        - from: 5
          to: 0
          weight: -2.684491635785209
        - from: 0
          to: 7
          weight: -0.6604914668392262
        - from: 7
          to: 0
          weight: 2.9326228669693815
        - from: 1
          to: 2
          weight: 2.7324051807261425
        - from: 2
          to: 1
          weight: 2.371984359004618
        - from: 3
          to: 4
          weight: 2.827608231384813
        - from: 4
          to: 3
          weight: -2.977613896875938
        - from: 3
          to: 5
          weight: 0.2619728878773111
        - from: 5
          to: 3
          weight: -2.9909274613209673
        - from: 3
          to: 7
          weight: 1.36504675881477
        - from: 7
          to: 3
          weight: 2.9554161860301225
        - from: 5
          to: 6
          weight: 1.582734143247778
        - from: 6
          to: 5
          weight: -1.5369339693484347
        - from: 5
          to: 7
          weight: 2.9589519305256466
        - from: 7
          to: 5
          weight: -2.6750480950599917
        - from: 7
          to: 8
          weight: -0.1226107486268153
        - from: 8
          to: 7
          weight: -1.2287941711611499
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 7.733354142891915
          w_xy: -7.374251271811525
          w_out: -13.311442427994692
          bias_x: 2.3312824496146254
          bias_y: 6.387520999029333
        - w_yx: 2.564461548704286
          w_xy: 5.915020844519458
          w_out: 15.371070232746106
          bias_x: 8.358500207238908
          bias_y: -7.248220202411423
        - w_yx: 0.6621675866010457
          w_xy: 1.1932210728423138
          w_out: 7.332853042829254
          bias_x: -7.122185607520365
          bias_y: 7.570560072392443
        - w_yx: 2.0635389051158453
          w_xy: 11.003370062516867
          w_out: -2.938166973556844
          bias_x: 2.703270241562234
          bias_y: 1.1315668939219041
        - w_yx: -2.755369417792939
          w_xy: -2.1673010155618835
          w_out: -4.445694668259297
          bias_x: 3.602213096773921
          bias_y: 0.9474357836376761
        - w_yx: -2.3021713506939445
          w_xy: -2.4518667943859724
          w_out: -2.3378451467338497
          bias_x: 3.1335349359021647
          bias_y: 6.0974857165300484
        - w_yx: 2.8297340013700687
          w_xy: -7.0007996027888275
          w_out: 10.528556867660559
          bias_x: -2.0905946678841403
          bias_y: 8.469922151530238
        - w_yx: 4.098184473954872
          w_xy: 0.16785532264658154
          w_out: -8.986386736169568
          bias_x: -6.533058730361683
          bias_y: 0.7546005696804614
        - w_yx: -0.9794436556551789
          w_xy: -4.624630291581756
          w_out: -7.5378818247303165
          bias_x: -6.674931698708702
          bias_y: 5.046260319636857
        couplings:
        - from: 0
          to: 1
          weight: -7.528442749580914
        - from: 1
          to: 0
          weight: -5.256019758757956
        - from: 0
          to: 2
          weight: 4.523383673494193
        - from: 2
          to: 0
          weight: 0.634882890106825
        - from: 0
          to: 3
          weight: 10.433827356037426
        - from: 3
          to: 0
          weight: -11.794708569700445
        - from: 0
          to: 5
          weight: -1.8592154144045736
        - from: 5
          to: 0
          weight: -5.187141613629474
        - from: 0
          to: 7
          weight: -2.051230184164346
        - from: 7
          to: 0
          weight: -3.9937623166606486
        - from: 1
          to: 2
          weight: 8.807670420748748
        - from: 2
          to: 1
          weight: 3.050372569455464
        - from: 3
          to: 4
          weight: 2.0706599642809445
        - from: 4
          to: 3
          weight: -6.414294812380234
        - from: 3
          to: 5
          weight: 14.340990180184097
        - from: 5
          to: 3
          weight: -5.296093121768973
        - from: 3
          to: 7
          weight: 6.9575624601378525
        - from: 7
          to: 3
          weight: 8.191125445728154
        - from: 5
          to: 6
          weight: 1.9394429574121723
        - from: 6
          to: 5
          weight: 11.899923939137606
        - from: 5
          to: 7
          weight: -1.7435487822054596
        - from: 7
          to: 5
          weight: -4.2218265011407565
        - from: 7
          to: 8
          weight: -8.721456855457443
        - from: 8
          to: 7
          weight: -2.784675809102354
    rotate:
      weights:
        oscillators:
        - w_yx: 1.3988414892676624
          w_xy: -0.36453866919071476
          w_out: -1.9086238763972594
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.0641543300584084
          w_xy: -0.001965187768389161
          w_out: 1.9673359941781772
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7135262287327193
          w_xy: 0.3684396063804717
          w_out: -1.996577584685982
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.709627279202059
          w_xy: 1.6990574209941023
          w_out: -1.8258192436436869
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6531371400740653
          w_xy: -2.9775675979455856
          w_out: 0.5986793288236544
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.0006525367186065
          w_xy: -1.075755712382823
          w_out: -1.7067343604457665
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.258761346224558
          w_xy: 1.4098149272908755
          w_out: 1.5665812501973428
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9795285821674877
          w_xy: -2.6607670367181857
          w_out: -0.5882183483523401
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.2365897302342512
          w_xy: 2.801085189250299
          w_out: -1.0416770507458388
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.3988414892676624
        - from: 1
          to: 0
          weight: -1.0641543300584084
        - from: 0
          to: 2
          weight: 1.3988414892676624
        - from: 2
          to: 0
          weight: 0.7135262287327193
        - from: 0
          to: 3
          weight: 2.5349534585636273
        - from: 3
          to: 0
          weight: -2.8496026209590557
        - from: 0
          to: 5
          weight: 1.3988414892676624
        - from: 5
          to: 0
          weight: 2.0006525367186065
        - from: 0
          to: 7
          weight: -2.75623877098802
        - from: 7
          to: 0
          weight: 0.1131058884916111
        - from: 1
          to: 2
          weight: -1.0641543300584084
        - from: 2
          to: 1
          weight: 0.7135262287327193
        - from: 3
          to: 4
          weight: 2.9618598676792036
        - from: 4
          to: 3
          weight: 1.186068814864246
        - from: 3
          to: 5
          weight: -2.8496026209590557
        - from: 5
          to: 3
          weight: 2.0702369541466865
        - from: 3
          to: 7
          weight: 1.1604111679430316
        - from: 7
          to: 3
          weight: -2.997421011055201
        - from: 5
          to: 6
          weight: 2.0006525367186065
        - from: 6
          to: 5
          weight: -2.258761346224558
        - from: 5
          to: 7
          weight: -2.3867238649489986
        - from: 7
          to: 5
          weight: 0.1131058884916111
        - from: 7
          to: 8
          weight: -0.5844430044128097
        - from: 8
          to: 7
          weight: 2.1700574822972216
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
  body_individual: 2007
  body_phase1_objectives:
    follow: 0.4528732392849092
    rotation: 25.233747740168035
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 66.86391221572947
      generation: 38
      individual: 17092
    follow:
      fitness: 0.5757934910978673
      generation: 70
      individual: 28759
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
      weight_scale: 3.0
      output_scale: 2.0
  extended:
    evaluation: 1619
    evaluations: 2096
    fitness: 0.9182911944578518
    generation: 101
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-01
    search: cma
    seed: 1
    task: right
    tool: multibrain trainer 0.1.0
