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
        type: brick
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
        - w_yx: -2.954278793886841
          w_xy: 2.9220894330542624
          w_out: 0.0535840146549286
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9671973784016066
          w_xy: -2.902841766782785
          w_out: -0.10712955917471141
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9779856916986147
          w_xy: 2.88151003279458
          w_out: 0.16059819104347048
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.514057426984709
          w_xy: -2.9547299840184245
          w_out: 0.7335655056008787
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7384493354378185
          w_xy: -2.558370531943135
          w_out: 1.364881696096365
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9220894330542624
          w_xy: 2.954278793886841
          w_out: -0.0535840146549286
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.902841766782785
          w_xy: -2.9671973784016066
          w_out: 0.10712955917471141
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9547299840184245
          w_xy: -2.514057426984709
          w_out: -0.7335655056008787
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.796317501961552
        - from: 1
          to: 0
          weight: -2.9965752200220486
        - from: 0
          to: 2
          weight: -2.5314918171460605
        - from: 2
          to: 0
          weight: -2.891004784669563
        - from: 0
          to: 3
          weight: 2.6384610148794727
        - from: 3
          to: 0
          weight: -2.9022692627779367
        - from: 0
          to: 5
          weight: -2.9297761710559795
        - from: 5
          to: 0
          weight: -2.441627416736133
        - from: 0
          to: 7
          weight: 2.576210063960294
        - from: 7
          to: 0
          weight: -2.574876500974751
        - from: 1
          to: 2
          weight: -2.8244247787803802
        - from: 2
          to: 1
          weight: 2.9916600513530973
        - from: 3
          to: 4
          weight: 1.3763823400719328
        - from: 4
          to: 3
          weight: 2.7197284527449375
        - from: 3
          to: 5
          weight: -2.9724394671246124
        - from: 5
          to: 3
          weight: 1.766437070081559
        - from: 3
          to: 7
          weight: 2.6923306664222366
        - from: 7
          to: 3
          weight: 1.9571598151365532
        - from: 5
          to: 6
          weight: 2.9984061584477746
        - from: 6
          to: 5
          weight: -2.700038042257443
        - from: 5
          to: 7
          weight: 2.9870907773523605
        - from: 7
          to: 5
          weight: -2.9675305124318023
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -1.3988868565335748
          w_xy: 0.9562937252989158
          w_out: -5.3934446001614935
          bias_x: 1.0102299955141154
          bias_y: 1.0350288211005423
        - w_yx: 2.0020002578758507
          w_xy: -0.03648036934434229
          w_out: -3.923709771296494
          bias_x: -2.5488267721681424
          bias_y: -0.8964814275561808
        - w_yx: -0.9961220560371774
          w_xy: 1.6690872018913543
          w_out: -5.240861338181804
          bias_x: 2.0675964129218465
          bias_y: -0.7573276979394277
        - w_yx: 0.5353284006027845
          w_xy: -0.6490180201363532
          w_out: 3.7252202332473883
          bias_x: 0.446414312704562
          bias_y: -4.655752683772024
        - w_yx: -2.648823625364151
          w_xy: -2.5427109595229416
          w_out: -0.10087347515282019
          bias_x: 3.2689419625050413
          bias_y: 0.8582307229180155
        - w_yx: 1.4576826736041484
          w_xy: 0.462477083704953
          w_out: 0.2799433024064081
          bias_x: 1.2247138964819864
          bias_y: 2.7279497907047103
        - w_yx: -4.095854078239769
          w_xy: -1.2394235028502973
          w_out: 1.584868301341107
          bias_x: -2.4429361895124724
          bias_y: -1.3678071739049522
        - w_yx: -2.8319599512349125
          w_xy: -3.5119470545556863
          w_out: -1.27344296514419
          bias_x: 0.06931455268496162
          bias_y: 0.14657680115814903
        couplings:
        - from: 0
          to: 1
          weight: 0.6243849402909252
        - from: 1
          to: 0
          weight: 2.5352948584302113
        - from: 0
          to: 2
          weight: -0.41165211816247516
        - from: 2
          to: 0
          weight: -0.4176515957294401
        - from: 0
          to: 3
          weight: 0.160930508587241
        - from: 3
          to: 0
          weight: -0.3145011324204785
        - from: 0
          to: 5
          weight: -1.700666621498001
        - from: 5
          to: 0
          weight: -3.327711790324206
        - from: 0
          to: 7
          weight: 2.3451430528172366
        - from: 7
          to: 0
          weight: 1.277266084264668
        - from: 1
          to: 2
          weight: 0.8571026366054586
        - from: 2
          to: 1
          weight: -1.6527914635208658
        - from: 3
          to: 4
          weight: -1.4297271820052948
        - from: 4
          to: 3
          weight: 0.869975560944348
        - from: 3
          to: 5
          weight: -0.9331122043384952
        - from: 5
          to: 3
          weight: -4.13795131648406
        - from: 3
          to: 7
          weight: -1.2652583710654568
        - from: 7
          to: 3
          weight: -1.0144469340566917
        - from: 5
          to: 6
          weight: 0.7775941341734642
        - from: 6
          to: 5
          weight: 0.972464390131229
        - from: 5
          to: 7
          weight: 1.0982373404592485
        - from: 7
          to: 5
          weight: -1.0152347155539965
    rotate:
      weights:
        oscillators:
        - w_yx: -1.6968147095668593
          w_xy: 0.853746582866123
          w_out: -1.8053344625539849
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.996424960574615
          w_xy: -2.806186408302679
          w_out: 0.40737421288471587
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.9299340702022532
          w_xy: 2.5427453253326178
          w_out: 1.312265572483827
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.221896783861739
          w_xy: -2.0052781183411916
          w_out: -1.6775219886343862
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.488949251007507
          w_xy: 2.217730928392157
          w_out: 1.5606030357347882
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8377842571528378
          w_xy: -2.9995270767480586
          w_out: -0.3463538438211607
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.492065986363426
          w_xy: 1.8576565802573608
          w_out: -1.3585155551945578
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.654052760158176
          w_xy: -1.5227528861509014
          w_out: -1.8602224724317604
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.2758800943875
        - from: 1
          to: 0
          weight: 2.9808479042245573
        - from: 0
          to: 2
          weight: -0.8215835840851176
        - from: 2
          to: 0
          weight: -1.0989696019568536
        - from: 0
          to: 3
          weight: 2.3681651689136003
        - from: 3
          to: 0
          weight: -1.9964476147180883
        - from: 0
          to: 5
          weight: -2.3957317758419876
        - from: 5
          to: 0
          weight: 2.99993483286559
        - from: 0
          to: 7
          weight: 1.7340159720090744
        - from: 7
          to: 0
          weight: -0.6982324447148012
        - from: 1
          to: 2
          weight: 2.9336510686510504
        - from: 2
          to: 1
          weight: -1.5345141842202414
        - from: 3
          to: 4
          weight: -0.808083645322099
        - from: 4
          to: 3
          weight: 1.8538095941676307
        - from: 3
          to: 5
          weight: -1.1803436656953428
        - from: 5
          to: 3
          weight: -2.85216898087396
        - from: 3
          to: 7
          weight: 1.9623732850603226
        - from: 7
          to: 3
          weight: -0.22104091688492505
        - from: 5
          to: 6
          weight: 2.6438392684923238
        - from: 6
          to: 5
          weight: -2.1902890425600416
        - from: 5
          to: 7
          weight: -2.9992932425748045
        - from: 7
          to: 5
          weight: 0.26623760186157513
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
  body_individual: 1438
  body_phase1_objectives:
    follow: 0.4407619086766623
    rotation: 31.584967639735964
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-09
  seed: 9
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 76.97037423131115
      generation: 9
      individual: 15607
    follow:
      fitness: 2.3975856932368953
      generation: 86
      individual: 29598
  params:
    seed: 9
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
    evaluation: 261
    evaluations: 2096
    fitness: 0.8750307250878506
    generation: 16
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-09
    search: cma
    seed: 9
    task: right
    tool: multibrain trainer 0.1.0
