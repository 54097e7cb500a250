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
        - w_yx: -0.7509270217105394
          w_xy: -1.9741356001063357
          w_out: -1.9461360453496794
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5808508444604643
          w_xy: 2.102085950019509
          w_out: 1.9160513822068335
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.4088109912949791
          w_xy: -2.2229298016095167
          w_out: -1.8794891457113727
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.16847745743798442
          w_xy: 2.567884852385611
          w_out: 1.71356547236805
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.232939833036821
          w_xy: 2.953630346543183
          w_out: 1.2288516984586986
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.0828970323753537
          w_xy: -1.6986682090517955
          w_out: -1.9864880665472424
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.243668578509638
          w_xy: 1.5520824374204116
          w_out: 1.9966190069778489
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8828575570870552
          w_xy: 0.8656952374309477
          w_out: 1.9629118329734796
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.596024423277111
          w_xy: -0.2236289246048056
          w_out: 1.6942746037568908
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.5808508444604643
        - from: 1
          to: 0
          weight: -0.7509270217105394
        - from: 0
          to: 2
          weight: -0.4088109912949791
        - from: 2
          to: 0
          weight: -0.7509270217105394
        - from: 0
          to: 3
          weight: -0.8643836445350326
        - from: 3
          to: 0
          weight: -1.4094469379920787
        - from: 0
          to: 5
          weight: -1.0828970323753537
        - from: 5
          to: 0
          weight: -0.7509270217105394
        - from: 0
          to: 7
          weight: 2.376907904427127
        - from: 7
          to: 0
          weight: -0.0507482491109105
        - from: 1
          to: 2
          weight: -0.4088109912949791
        - from: 2
          to: 1
          weight: 0.5808508444604643
        - from: 3
          to: 4
          weight: -1.8384290678580333
        - from: 4
          to: 3
          weight: 0.5367752813069973
        - from: 3
          to: 5
          weight: -1.7072378118359102
        - from: 5
          to: 3
          weight: -0.8643836445350326
        - from: 3
          to: 7
          weight: 2.739095551386139
        - from: 7
          to: 3
          weight: -1.5123367909100085
        - from: 5
          to: 6
          weight: 1.243668578509638
        - from: 6
          to: 5
          weight: -1.0828970323753537
        - from: 5
          to: 7
          weight: 2.376907904427127
        - from: 7
          to: 5
          weight: -0.39848083869378786
        - from: 7
          to: 8
          weight: 2.875688487455196
        - from: 8
          to: 7
          weight: 1.2843527285918885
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
    fitness: -0.7378550084225216
    generation: 30
    individual: 1589
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right/paper/seed-12
    seed: 12
    task: right
    tool: multibrain trainer 0.1.0
