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
        - w_yx: -2.208971979924783
          w_xy: 1.7585898713499908
          w_out: -1.4943581792218723
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9946107344129356
          w_xy: -2.970094599369754
          w_out: 0.08134401040178618
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.9503152609109815
          w_xy: 2.366646316870517
          w_out: 1.3813775167622866
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.618460420198548
          w_xy: -2.858297402731126
          w_out: -0.7957739654925309
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.4849403593885055
          w_xy: 2.0987744258264582
          w_out: -1.2812902874436993
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.06573092824192
          w_xy: -2.4589330890119125
          w_out: -1.304636338449873
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.999900435966434
          w_xy: 2.944231855673552
          w_out: -0.1847071557739797
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7360201643438846
          w_xy: 2.434798910983749
          w_out: -0.9994456599055385
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.329121367880719
          w_xy: -2.6600984434048165
          w_out: -1.098174839825447
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.7613712675169224
        - from: 1
          to: 0
          weight: -2.881771324586609
        - from: 0
          to: 2
          weight: -2.9946158339945046
        - from: 2
          to: 0
          weight: -2.9516279448174583
        - from: 0
          to: 3
          weight: -0.22454144520787822
        - from: 3
          to: 0
          weight: -0.47325298825702883
        - from: 0
          to: 5
          weight: -0.43159905255117137
        - from: 5
          to: 0
          weight: 0.22859070675871446
        - from: 0
          to: 7
          weight: 2.5976385811317906
        - from: 7
          to: 0
          weight: 2.402823707902171
        - from: 1
          to: 2
          weight: -2.761337991545053
        - from: 2
          to: 1
          weight: 2.601298490070657
        - from: 3
          to: 4
          weight: 2.9960891704430286
        - from: 4
          to: 3
          weight: -2.9982871010210546
        - from: 3
          to: 5
          weight: -2.23726375095036
        - from: 5
          to: 3
          weight: -2.4895007549077124
        - from: 3
          to: 7
          weight: -0.18250265516332315
        - from: 7
          to: 3
          weight: -0.07897196180378122
        - from: 5
          to: 6
          weight: -2.675187785860961
        - from: 6
          to: 5
          weight: 2.8183503544082176
        - from: 5
          to: 7
          weight: 0.4275800438397527
        - from: 7
          to: 5
          weight: 0.72944869360636
        - from: 7
          to: 8
          weight: -2.9713697060178434
        - from: 8
          to: 7
          weight: 2.9780678403766996
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 4.642932162953377
          w_xy: -4.019131524021673
          w_out: 2.5228474679476665
          bias_x: -4.201777699940225
          bias_y: 7.26265342517978
        - w_yx: -0.7698995208385873
          w_xy: 1.227405989168593
          w_out: -6.68048737639852
          bias_x: -5.236227779881069
          bias_y: -2.975001722079159
        - w_yx: 8.896102143928381
          w_xy: -4.831108328191247
          w_out: 3.300298742522874
          bias_x: 1.6117677377004684
          bias_y: -3.6126238249795373
        - w_yx: -4.343085162737147
          w_xy: -1.051313969337127
          w_out: 4.571086592144667
          bias_x: -4.125275850439242
          bias_y: 6.539602503119515
        - w_yx: 3.895300864866427
          w_xy: 2.2002576021079774
          w_out: -0.02672080450694292
          bias_x: 3.794747116002047
          bias_y: -7.594559057066936
        - w_yx: 10.439253555769398
          w_xy: -0.9829604341159563
          w_out: 0.32327506322050026
          bias_x: -1.6445148641022493
          bias_y: 6.386878110293872
        - w_yx: 0.10028901794253686
          w_xy: 0.9006439086356153
          w_out: -7.888126989394303
          bias_x: -4.890416932547219
          bias_y: 6.7241659510413
        - w_yx: -1.9728599857349551
          w_xy: 3.3510815778448886
          w_out: -6.986628875986586
          bias_x: -4.334239081489342
          bias_y: -0.2611439554730294
        - w_yx: -1.959994750218964
          w_xy: 3.5769175380556923
          w_out: 1.9603095115861273
          bias_x: 1.8687751698342443
          bias_y: -7.814068519426371
        couplings:
        - from: 0
          to: 1
          weight: 5.605536324906968
        - from: 1
          to: 0
          weight: 4.37878436204783
        - from: 0
          to: 2
          weight: -5.388656131922039
        - from: 2
          to: 0
          weight: 2.20981502405851
        - from: 0
          to: 3
          weight: 3.745017388585464
        - from: 3
          to: 0
          weight: -3.230394566415977
        - from: 0
          to: 5
          weight: -3.033905973780845
        - from: 5
          to: 0
          weight: 9.656156101462155
        - from: 0
          to: 7
          weight: 2.244002372901539
        - from: 7
          to: 0
          weight: -4.653348178004046
        - from: 1
          to: 2
          weight: -3.291632182321063
        - from: 2
          to: 1
          weight: 4.382867631773239
        - from: 3
          to: 4
          weight: -0.6069825171411563
        - from: 4
          to: 3
          weight: 2.849744743569448
        - from: 3
          to: 5
          weight: -1.6848152986619742
        - from: 5
          to: 3
          weight: 3.4518980841120053
        - from: 3
          to: 7
          weight: -3.9548106264658696
        - from: 7
          to: 3
          weight: 1.1377010835307733
        - from: 5
          to: 6
          weight: -3.003557012583661
        - from: 6
          to: 5
          weight: -4.580212734956675
        - from: 5
          to: 7
          weight: 0.9839092517834485
        - from: 7
          to: 5
          weight: 2.885665850665156
        - from: 7
          to: 8
          weight: -9.12723598433227
        - from: 8
          to: 7
          weight: 1.5047578923184426
    rotate:
      weights:
        oscillators:
        - w_yx: 2.29386263365341
          w_xy: -2.1812780090183894
          w_out: -1.3315486223954796
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.42433752607867126
          w_xy: -0.25632677492016487
          w_out: -1.9870784752179114
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.660621045538341
          w_xy: 1.7987599330734245
          w_out: -1.6337812200634103
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.827055996418204
          w_xy: 2.879128169934406
          w_out: -0.6158623447510114
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.380562713601482
          w_xy: -2.479646544781901
          w_out: 1.1718735070411481
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.1812780090183894
          w_xy: -2.29386263365341
          w_out: 1.3315486223954796
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.25632677492016487
          w_xy: -0.42433752607867126
          w_out: 1.9870784752179114
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.879128169934406
          w_xy: 2.827055996418204
          w_out: 0.6158623447510114
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.479646544781901
          w_xy: -2.380562713601482
          w_out: -1.1718735070411481
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9503892889838768
        - from: 1
          to: 0
          weight: -2.0240493195705116
        - from: 0
          to: 2
          weight: 1.4546391757940493
        - from: 2
          to: 0
          weight: -2.1312059679714714
        - from: 0
          to: 3
          weight: -2.394193928718071
        - from: 3
          to: 0
          weight: 1.6060914960282082
        - from: 0
          to: 5
          weight: -2.339615973443288
        - from: 5
          to: 0
          weight: -2.4417054147613686
        - from: 0
          to: 7
          weight: 2.350107726687477
        - from: 7
          to: 0
          weight: -2.8529041689496153
        - from: 1
          to: 2
          weight: 2.5631747801534353
        - from: 2
          to: 1
          weight: -2.984489904244737
        - from: 3
          to: 4
          weight: -2.524298515906659
        - from: 4
          to: 3
          weight: 0.01350249495891247
        - from: 3
          to: 5
          weight: -2.796090838332693
        - from: 5
          to: 3
          weight: 2.2413086848864667
        - from: 3
          to: 7
          weight: 1.6804172666108532
        - from: 7
          to: 3
          weight: 1.5377183765263762
        - from: 5
          to: 6
          weight: 2.976316016420551
        - from: 6
          to: 5
          weight: -2.1456006134687398
        - from: 5
          to: 7
          weight: -2.492246764524284
        - from: 7
          to: 5
          weight: 1.4607684156208025
        - from: 7
          to: 8
          weight: -2.4289476153838057
        - from: 8
          to: 7
          weight: 0.18251544389161217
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
  body_individual: 6811
  body_phase1_objectives:
    follow: 2.959871028860433
    rotation: 5.2153900389389225
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-sweep/seed-12
  seed: 12
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 88.47398522642288
      generation: 164
      individual: 23382
    follow:
      fitness: 2.1292127839609325
      generation: 45
      individual: 27546
  params:
    seed: 12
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
    evaluation: 1135
    evaluations: 2096
    fitness: 0.8974168701718271
    generation: 70
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-12
    search: cma
    seed: 12
    task: right
    tool: multibrain trainer 0.1.0
