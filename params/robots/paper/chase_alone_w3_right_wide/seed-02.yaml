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
        - w_yx: -1.8198748467554706
          w_xy: 1.1356566878610206
          w_out: -1.7356185399506547
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.5880731402145134
          w_xy: -2.89397488794681
          w_out: -0.7759641246957658
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.19211436418388
          w_xy: -0.43369697738043905
          w_out: 1.923835636990222
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8772312311943407
          w_xy: 2.9991720014208205
          w_out: 0.30932043943836324
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.49421597866340944
          w_xy: -0.2937792417696432
          w_out: -1.9988640994064684
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3578143542572585
          w_xy: 1.7931145763103578
          w_out: -1.4324428420524473
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.5314830162996729
          w_xy: -2.1506804492453497
          w_out: -1.5706840435904754
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.757384314501937
          w_xy: -2.3542355893793117
          w_out: 1.022645179150002
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7977459234455668
          w_xy: -1.1099346969317665
          w_out: 1.744732876795378
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.904903238750315
        - from: 1
          to: 0
          weight: 2.972176821338126
        - from: 0
          to: 2
          weight: -2.7464730585985278
        - from: 2
          to: 0
          weight: -2.3947913540847643
        - from: 0
          to: 5
          weight: 0.4259806278759385
        - from: 5
          to: 0
          weight: 2.962984449980563
        - from: 0
          to: 8
          weight: -0.5132120696488596
        - from: 8
          to: 0
          weight: -2.983631540163023
        - from: 1
          to: 2
          weight: 1.0961316183624645
        - from: 2
          to: 1
          weight: -0.7650885030107507
        - from: 1
          to: 3
          weight: -0.8650146049997545
        - from: 3
          to: 1
          weight: -1.503146889817652
        - from: 2
          to: 3
          weight: 2.6390266284593995
        - from: 3
          to: 2
          weight: -2.786597704427934
        - from: 2
          to: 4
          weight: 2.9562901528020973
        - from: 4
          to: 2
          weight: 2.759393189429223
        - from: 3
          to: 4
          weight: -1.7362513290687993
        - from: 4
          to: 3
          weight: 1.4410029091699026
        - from: 5
          to: 6
          weight: 2.6191282388823285
        - from: 6
          to: 5
          weight: -1.9164408938107897
        - from: 5
          to: 7
          weight: -2.815855368793753
        - from: 7
          to: 5
          weight: 2.2567497522711393
        - from: 5
          to: 8
          weight: -1.6686357258653042
        - from: 8
          to: 5
          weight: 2.4523217795217747
        - from: 6
          to: 7
          weight: -1.1087593217302558
        - from: 7
          to: 6
          weight: -2.5383646098078856
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -0.5285762226500912
          w_xy: -2.9732074770025636
          w_out: 1.4445454599291738
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.389521902238978
          w_xy: 2.4578565272898256
          w_out: -1.9996262200972041
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9864499340785264
          w_xy: -0.6423400410238486
          w_out: 1.4969377132261468
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.0035952414919027
          w_xy: -1.512963725262187
          w_out: -0.20239386268720616
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.039128264943765714
          w_xy: 2.8679346520191022
          w_out: -1.1992130007469384
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.6025393958173235
          w_xy: -2.216787194896617
          w_out: 1.9880543584751706
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.3692616073032455
          w_xy: -2.122520977699005
          w_out: 0.31073232871642953
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.730238376576504
          w_xy: 2.018838341261583
          w_out: -1.9590750885866615
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.4522044345198273
          w_xy: 2.3954552061813246
          w_out: -1.9997422244987146
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.9132794849490662
        - from: 1
          to: 0
          weight: 2.9603091397268186
        - from: 0
          to: 2
          weight: 2.143248214910992
        - from: 2
          to: 0
          weight: -1.4456703794943788
        - from: 0
          to: 5
          weight: -1.8477986946253497
        - from: 5
          to: 0
          weight: -1.6030226240118783
        - from: 0
          to: 8
          weight: -1.8477986946253497
        - from: 8
          to: 0
          weight: 1.3598161855605502
        - from: 1
          to: 2
          weight: 1.2643495261299469
        - from: 2
          to: 1
          weight: -2.50686490916609
        - from: 1
          to: 3
          weight: -0.15416043631902215
        - from: 3
          to: 1
          weight: -0.7176797751653563
        - from: 2
          to: 3
          weight: -2.773158505697929
        - from: 3
          to: 2
          weight: 0.7273305169121824
        - from: 2
          to: 4
          weight: -1.9164756687015152
        - from: 4
          to: 2
          weight: 2.5013891739099536
        - from: 3
          to: 4
          weight: 2.815012406124815
        - from: 4
          to: 3
          weight: 1.436949714357555
        - from: 5
          to: 6
          weight: -2.6025393958173235
        - from: 6
          to: 5
          weight: 1.3692616073032455
        - from: 5
          to: 7
          weight: -2.6025393958173235
        - from: 7
          to: 5
          weight: 2.730238376576504
        - from: 5
          to: 8
          weight: -2.6025393958173235
        - from: 8
          to: 5
          weight: 2.4522044345198273
        - from: 6
          to: 7
          weight: 1.3692616073032455
        - from: 7
          to: 6
          weight: 2.730238376576504
    rotate:
      weights:
        oscillators:
        - w_yx: -1.7300519416257485
          w_xy: 1.5604637154783034
          w_out: 1.671995341389205
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.737138035272695
          w_xy: -2.8138717637759325
          w_out: 0.7565291500442473
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6804554780575223
          w_xy: -0.4814425575630926
          w_out: -1.962097744059448
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.998068852126309
          w_xy: 2.9984881036599824
          w_out: -0.0041334627237789145
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.46919880469125774
          w_xy: -0.6683724934485228
          w_out: 1.9636827820813754
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.684653057328067
          w_xy: -2.768998547156553
          w_out: 0.831574627933233
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9792589549012556
          w_xy: 2.9962469303479753
          w_out: -0.1674869562103618
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9228290758302413
          w_xy: -2.870457902514022
          w_out: -0.5163351241829505
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.2184547973858335
          w_xy: -1.400935377521592
          w_out: 1.7991029614032357
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.642512056267444
        - from: 1
          to: 0
          weight: 2.692111533904977
        - from: 0
          to: 2
          weight: -1.5529273635571417
        - from: 2
          to: 0
          weight: 0.8847849298133529
        - from: 0
          to: 5
          weight: -2.464874023822859
        - from: 5
          to: 0
          weight: 2.980855750124574
        - from: 0
          to: 8
          weight: -0.9881295521642888
        - from: 8
          to: 0
          weight: 0.41630605129674564
        - from: 1
          to: 2
          weight: 2.7787570000219732
        - from: 2
          to: 1
          weight: 0.783107659809528
        - from: 1
          to: 3
          weight: 2.8169166155863388
        - from: 3
          to: 1
          weight: -2.9830175477661625
        - from: 2
          to: 3
          weight: 0.5769561790140895
        - from: 3
          to: 2
          weight: -2.9924058631412382
        - from: 2
          to: 4
          weight: 0.4727386117350436
        - from: 4
          to: 2
          weight: 0.25909770546098115
        - from: 3
          to: 4
          weight: -2.999999464714367
        - from: 4
          to: 3
          weight: 0.3643750652262843
        - from: 5
          to: 6
          weight: 2.139206894266342
        - from: 6
          to: 5
          weight: -2.942180779374043
        - from: 5
          to: 7
          weight: 1.384166091267124
        - from: 7
          to: 5
          weight: 1.9665694183380746
        - from: 5
          to: 8
          weight: 2.9587668436271612
        - from: 8
          to: 5
          weight: -0.6264754914578862
        - from: 6
          to: 7
          weight: -2.724436094765797
        - from: 7
          to: 6
          weight: 2.570631572836453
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
  body_individual: 12273
  body_phase1_objectives:
    follow: 0.24207855208457202
    rotation: 36.975182378916365
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-02
  seed: 2
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 69.06910930354366
      generation: 52
      individual: 17798
    follow:
      fitness: 0.6015131906824671
      generation: 4
      individual: 25468
  params:
    seed: 2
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
    fitness: 0.9070077283133886
    generation: 28
    individual: 1464
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/paper/seed-02/run
    seed: 2
    task: right
    tool: multibrain trainer 0.1.0
