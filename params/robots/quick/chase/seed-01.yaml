format: 3
body:
  core:
    front:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
    left:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
    right:
      type: hinge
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
        - w_yx: 0.871485750542132
          w_xy: -1.239163032933555
          w_out: 1.8715999289703376
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.3283994001864434
          w_xy: -1.668534264703427
          w_out: 1.731399840995923
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7496754781563766
          w_xy: -2.0531429729121036
          w_out: 1.544750706204836
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.607141522105179
          w_xy: 2.3908194615835656
          w_out: 1.1011513968816642
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.357934378041005
          w_xy: 2.58010396894426
          w_out: -1.1309172757408406
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8283931950551828
          w_xy: -0.4444736849095155
          w_out: -1.9542782824259655
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9022442016180654
          w_xy: -2.9766219543006756
          w_out: 0.37860755424522136
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7981654398375757
          w_xy: -1.4689177205291248
          w_out: -1.6759806427619477
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.5457671945999385
          w_xy: 1.8685186235641995
          w_out: -1.64291235943567
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.5117046845268622
        - from: 1
          to: 0
          weight: -2.8753970815812675
        - from: 0
          to: 2
          weight: -2.9278020594017815
        - from: 2
          to: 0
          weight: 2.299147874566695
        - from: 0
          to: 3
          weight: -2.8997859243383646
        - from: 3
          to: 0
          weight: 2.6337127067866484
        - from: 0
          to: 6
          weight: -2.3933337553915157
        - from: 6
          to: 0
          weight: -1.9002399267473502
        - from: 1
          to: 2
          weight: 1.068424212315001
        - from: 2
          to: 1
          weight: -2.9764998715238873
        - from: 3
          to: 4
          weight: -2.2721088259964786
        - from: 4
          to: 3
          weight: -1.9561358094796928
        - from: 3
          to: 5
          weight: -1.8518329230895565
        - from: 5
          to: 3
          weight: 1.8576900447244593
        - from: 3
          to: 6
          weight: -2.97486897306624
        - from: 6
          to: 3
          weight: 2.973897249150941
        - from: 4
          to: 5
          weight: -2.671269803682287
        - from: 5
          to: 4
          weight: 1.3687168454265515
        - from: 6
          to: 7
          weight: 2.701365791591382
        - from: 7
          to: 6
          weight: 1.30148980432008
        - from: 6
          to: 8
          weight: 2.399139646731058
        - from: 8
          to: 6
          weight: -2.403606299322788
        - from: 7
          to: 8
          weight: 2.2273789068657317
        - from: 8
          to: 7
          weight: -2.0124372729627704
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 2.970663301532373
          w_xy: -1.8722392896457856
          w_out: -0.7389422954100634
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.14424883490972615
          w_xy: 2.652781355033901
          w_out: -1.6875639629796624
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9167262749539216
          w_xy: 0.8803204395363244
          w_out: 1.3699503890354652
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8036299951134924
          w_xy: -1.1455358203735129
          w_out: 1.983991003162693
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.46101194903849
          w_xy: -0.22420843756778733
          w_out: 1.806427112561713
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8731745614895834
          w_xy: 0.7194594484747263
          w_out: 1.448867807011181
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.033125879492646115
          w_xy: -2.5653320880584287
          w_out: 1.748059469103278
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9035802946745726
          w_xy: -2.922330101199337
          w_out: 1.3580726565963435
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7502522189408658
          w_xy: -2.9881422615996898
          w_out: 0.8327652160630473
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.79754661920942
        - from: 1
          to: 0
          weight: 2.556605061772954
        - from: 0
          to: 2
          weight: -1.2391517945219332
        - from: 2
          to: 0
          weight: 0.9709887694933301
        - from: 0
          to: 3
          weight: 2.9682567297677958
        - from: 3
          to: 0
          weight: -1.7900869540094155
        - from: 0
          to: 6
          weight: -1.932861014303791
        - from: 6
          to: 0
          weight: 2.5590072209414747
        - from: 1
          to: 2
          weight: -2.6955547362069296
        - from: 2
          to: 1
          weight: -2.019942611209321
        - from: 3
          to: 4
          weight: 1.216782006688718
        - from: 4
          to: 3
          weight: -2.6963009476992585
        - from: 3
          to: 5
          weight: 2.987716316321806
        - from: 5
          to: 3
          weight: 0.7790092637097974
        - from: 3
          to: 6
          weight: -1.0884592882967339
        - from: 6
          to: 3
          weight: 2.5677931482896876
        - from: 4
          to: 5
          weight: 0.30141791263793494
        - from: 5
          to: 4
          weight: -2.1519906173479724
        - from: 6
          to: 7
          weight: -2.6368917535739778
        - from: 7
          to: 6
          weight: 2.9388757914869195
        - from: 6
          to: 8
          weight: -2.5329109609195646
        - from: 8
          to: 6
          weight: 1.1499274240484993
        - from: 7
          to: 8
          weight: -2.0595752584776017
        - from: 8
          to: 7
          weight: 2.980261103053097
  tree:
    initial: rotate
    transitions:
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
  body_individual: 45
  body_phase1_objectives:
    follow: 0.9969819041260657
    rotation: 3.2424324506198854
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 25.68752582724
      generation: 32
      individual: 986
    follow:
      fitness: 0.5756509995926822
      generation: 3
      individual: 1170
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
