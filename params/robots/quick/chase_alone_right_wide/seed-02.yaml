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
        - w_yx: -0.32232324835388415
          w_xy: 0.7307525569116624
          w_out: -0.13830031040752092
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6690588023479818
          w_xy: 0.3853251417076898
          w_out: 0.09607648745428479
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.0066050634833217
          w_xy: 0.03460541802415425
          w_out: 0.32913370775884515
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8874552078281166
          w_xy: -2.9906601498465784
          w_out: 1.9904183209776143
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.591453745800885
          w_xy: 0.6120630798530337
          w_out: -0.7461439583075836
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3796057599138424
          w_xy: 1.3868910039844158
          w_out: -0.5981623885996127
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.725158460339835
          w_xy: 1.688590199636586
          w_out: -0.8173316212277926
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.871272056329457
          w_xy: 2.3923947171189663
          w_out: -1.782356783405726
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.6400511935146609
          w_xy: -2.4086336111458353
          w_out: 1.370945604280858
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.9579777915994931
        - from: 1
          to: 0
          weight: 0.02262511807954906
        - from: 0
          to: 2
          weight: -1.5485464244425198
        - from: 2
          to: 0
          weight: 0.2772995589572948
        - from: 0
          to: 3
          weight: -0.32850099634344715
        - from: 3
          to: 0
          weight: 2.6439588387734387
        - from: 0
          to: 5
          weight: 0.9638647923558812
        - from: 5
          to: 0
          weight: -0.9090685985965294
        - from: 0
          to: 7
          weight: -0.32850099634344715
        - from: 7
          to: 0
          weight: -2.991194532760908
        - from: 1
          to: 2
          weight: 1.2840041520420307
        - from: 2
          to: 1
          weight: 0.37344048427643456
        - from: 3
          to: 4
          weight: -2.8874552078281166
        - from: 4
          to: 3
          weight: 1.591453745800885
        - from: 3
          to: 5
          weight: 2.995057459155683
        - from: 5
          to: 3
          weight: 0.27111115665106716
        - from: 3
          to: 7
          weight: -2.8874552078281166
        - from: 7
          to: 3
          weight: 2.871272056329457
        - from: 5
          to: 6
          weight: -1.012457052212871
        - from: 6
          to: 5
          weight: -0.08029524053147524
        - from: 5
          to: 7
          weight: 0.27111115665106716
        - from: 7
          to: 5
          weight: -2.6162170999926664
        - from: 7
          to: 8
          weight: 2.871272056329457
        - from: 8
          to: 7
          weight: -1.6400511935146609
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 1.648593862045028
          w_xy: 2.8565980088475387
          w_out: -1.592510715597557
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.4476294372216736
          w_xy: -0.8166325515058879
          w_out: 1.1538625533692382
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8186690059487032
          w_xy: -2.913342259673123
          w_out: 1.6726876152642376
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9831562475069537
          w_xy: 2.521589173786628
          w_out: -1.945836341995758
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.176391761143076
          w_xy: 2.9902765146457604
          w_out: -1.826331669976478
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.4705588836550674
          w_xy: -2.786061369327708
          w_out: 1.5046447652764807
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.6643658206035683
          w_xy: -1.2087164556903054
          w_out: 1.3690704423132563
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.0867265158627581
          w_xy: -0.909120343425766
          w_out: -0.06278084060960118
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.8359795146573141
          w_xy: -2.459211348163487
          w_out: 1.1647953981461903
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.5357322091301437
        - from: 1
          to: 0
          weight: -2.9452540851194406
        - from: 0
          to: 2
          weight: 2.9712494028519427
        - from: 2
          to: 0
          weight: 0.5934629327812547
        - from: 0
          to: 3
          weight: -1.7798568363265717
        - from: 3
          to: 0
          weight: 1.3315119009866483
        - from: 0
          to: 5
          weight: -0.796244359654377
        - from: 5
          to: 0
          weight: -2.935303173242702
        - from: 0
          to: 7
          weight: 2.4372821499688806
        - from: 7
          to: 0
          weight: 2.0165915610866065
        - from: 1
          to: 2
          weight: -1.514074991428072
        - from: 2
          to: 1
          weight: -0.6724891569718345
        - from: 3
          to: 4
          weight: 1.870145022012204
        - from: 4
          to: 3
          weight: 2.9984030020495833
        - from: 3
          to: 5
          weight: 2.8987972790691776
        - from: 5
          to: 3
          weight: -0.43586178943386755
        - from: 3
          to: 7
          weight: 0.27972163498342634
        - from: 7
          to: 3
          weight: 2.782291423796208
        - from: 5
          to: 6
          weight: -0.26092448271251606
        - from: 6
          to: 5
          weight: -1.8583079702206762
        - from: 5
          to: 7
          weight: -2.9624217040117773
        - from: 7
          to: 5
          weight: 2.999575974870284
        - from: 7
          to: 8
          weight: -1.2261472256506452
        - from: 8
          to: 7
          weight: 1.4627520242127563
    rotate:
      weights:
        oscillators:
        - w_yx: 1.7028900400712792
          w_xy: -2.7756121258924082
          w_out: -1.2547811839373846
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.445535217034106
          w_xy: -2.9976229967921513
          w_out: -0.6457864222977077
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8926319937509537
          w_xy: -2.8573644245566903
          w_out: 0.041253072732530476
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.0939844557059937
          w_xy: -2.927525870242609
          w_out: -0.9750075036373371
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8833149201121184
          w_xy: -2.8676641256308124
          w_out: 0.01830699925767211
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.28517303557324447
          w_xy: -1.3926426409505464
          w_out: -1.9625694006343704
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2903290654001436
          w_xy: -0.39881898207757505
          w_out: -1.975825066785314
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.783326369247235
          w_xy: -0.9259630836528723
          w_out: -1.9993848096824924
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.1152757467319745
          w_xy: 0.60953860734558
          w_out: -1.761286222620756
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9209069326594888
        - from: 1
          to: 0
          weight: -0.7255434236285914
        - from: 0
          to: 2
          weight: 0.42859229510586455
        - from: 2
          to: 0
          weight: -2.6628766496177505
        - from: 0
          to: 3
          weight: -1.6471175419793198
        - from: 3
          to: 0
          weight: -2.1415983812856796
        - from: 0
          to: 5
          weight: -2.9275658389427615
        - from: 5
          to: 0
          weight: 2.238289865731761
        - from: 0
          to: 7
          weight: 2.9415138088003854
        - from: 7
          to: 0
          weight: -2.577378337412767
        - from: 1
          to: 2
          weight: 2.510131305179376
        - from: 2
          to: 1
          weight: 0.3148484819314563
        - from: 3
          to: 4
          weight: -2.789657445898169
        - from: 4
          to: 3
          weight: -0.34745492787037524
        - from: 3
          to: 5
          weight: 2.9987547301393556
        - from: 5
          to: 3
          weight: -2.282488505168642
        - from: 3
          to: 7
          weight: -2.9999384878347883
        - from: 7
          to: 3
          weight: 2.6111342887704696
        - from: 5
          to: 6
          weight: -2.8845814328660975
        - from: 6
          to: 5
          weight: 2.0508193167584756
        - from: 5
          to: 7
          weight: 0.21818125262704202
        - from: 7
          to: 5
          weight: 0.8480222032798694
        - from: 7
          to: 8
          weight: 2.9740088810020477
        - from: 8
          to: 7
          weight: -1.1470662203196358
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
  body_individual: 454
  body_phase1_objectives:
    follow: 0.3634141722241706
    rotation: 2.7978801902395305
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-02
  seed: 2
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 43.39565799308963
      generation: 3
      individual: 541
    follow:
      fitness: 0.851866671108398
      generation: 25
      individual: 1500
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
  extended:
    fitness: -0.6675976889650324
    generation: 38
    individual: 598
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/quick/seed-02/run
    seed: 2
    task: right
    tool: multibrain trainer 0.1.0
