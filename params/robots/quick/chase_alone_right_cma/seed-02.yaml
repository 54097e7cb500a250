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
        - w_yx: 1.444619184617414
          w_xy: -2.6931891675781716
          w_out: -3.059965296423955
          bias_x: 0.21058141448063172
          bias_y: -0.12888809315438676
        - w_yx: -1.996278838838251
          w_xy: 2.726155095402375
          w_out: -4.275743918451539
          bias_x: -4.459811467591777
          bias_y: -0.7701356670042253
        - w_yx: 0.890374663725725
          w_xy: -0.8854100351225904
          w_out: -0.7897485473137991
          bias_x: 1.3888815675614363
          bias_y: 0.43031593107741994
        - w_yx: 2.6427921547642854
          w_xy: -1.9357934125533904
          w_out: -5.190200194637901
          bias_x: -0.4766606794442503
          bias_y: 2.506062856261554
        - w_yx: 0.21184691624306373
          w_xy: 0.9221282061648489
          w_out: 0.30824822602469504
          bias_x: -5.391286833373748
          bias_y: -0.5790129681695195
        - w_yx: -0.3978422281180085
          w_xy: 2.2850321824069413
          w_out: -0.25955358796771133
          bias_x: 0.3286226046022928
          bias_y: -3.1555713531692433
        - w_yx: 0.45765095762419183
          w_xy: 2.7843760857039053
          w_out: 4.051474534135306
          bias_x: 3.1407806443560986
          bias_y: 1.4985183317905457
        - w_yx: 1.586096980900653
          w_xy: 0.23890538604662803
          w_out: -0.9814940219423678
          bias_x: -2.628301269361789
          bias_y: -3.374533154857459
        - w_yx: 0.5061750237920448
          w_xy: -1.0741580774752135
          w_out: 4.511554458519184
          bias_x: -5.510003934511547
          bias_y: -4.086633308499544
        couplings:
        - from: 0
          to: 1
          weight: -1.3612152481896702
        - from: 1
          to: 0
          weight: 1.0057174599715843
        - from: 0
          to: 2
          weight: 0.8562391355936978
        - from: 2
          to: 0
          weight: -0.29688212978627637
        - from: 0
          to: 3
          weight: 2.320183014471844
        - from: 3
          to: 0
          weight: -2.139786159484666
        - from: 0
          to: 5
          weight: 0.48624077233699026
        - from: 5
          to: 0
          weight: 2.6666912095494957
        - from: 0
          to: 7
          weight: 0.5945690322997308
        - from: 7
          to: 0
          weight: 2.4235293969074725
        - from: 1
          to: 2
          weight: 0.9944115151727511
        - from: 2
          to: 1
          weight: -5.812062896984719
        - from: 3
          to: 4
          weight: 2.87419267017268
        - from: 4
          to: 3
          weight: -0.642568690307066
        - from: 3
          to: 5
          weight: -6.311697082228436
        - from: 5
          to: 3
          weight: -5.456142355277807
        - from: 3
          to: 7
          weight: 1.5656102797301714
        - from: 7
          to: 3
          weight: -2.7631930361929538
        - from: 5
          to: 6
          weight: 1.8323361659448567
        - from: 6
          to: 5
          weight: -3.8715510370727992
        - from: 5
          to: 7
          weight: 1.6734958966513325
        - from: 7
          to: 5
          weight: -2.8991958947525047
        - from: 7
          to: 8
          weight: -0.39461659885552647
        - from: 8
          to: 7
          weight: 2.830928656767319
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
    evaluation: 580
    evaluations: 624
    fitness: 0.8997238234682496
    generation: 36
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/quick-chase-alone/seed-02
    search: cma
    seed: 2
    task: right
    tool: multibrain trainer 0.1.0
