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
        type: brick
        rotation: 1
    back:
      type: hinge
      rotation: 1
      attachment:
        type: hinge
        rotation: 1
    right:
      type: hinge
      attachment:
        type: hinge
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
        - w_yx: 0.9665618847131592
          w_xy: -2.997194758473887
          w_out: -1.1992028561992714
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.665518217788698
          w_xy: 2.484465192384503
          w_out: 1.8602422679507593
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.1000911316575577
          w_xy: -1.234415862104692
          w_out: -1.969213816346063
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.0560079162851128
          w_xy: 2.9997989274027415
          w_out: 1.1479178548260793
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9709494109395775
          w_xy: -1.4660132685269665
          w_out: 0.8887493863114568
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7484106912311157
          w_xy: -0.12348595732512568
          w_out: -1.6960164036345495
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9562713755422396
          w_xy: 1.5481593633136077
          w_out: -0.8315692948404672
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.81902234384395
          w_xy: 0.0664981208530423
          w_out: -1.6255202762748735
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9513719849643767
        - from: 1
          to: 0
          weight: 2.9913498774751743
        - from: 0
          to: 2
          weight: -0.09764134971094132
        - from: 2
          to: 0
          weight: 1.3852146353462667
        - from: 0
          to: 3
          weight: -1.4038805644175794
        - from: 3
          to: 0
          weight: -2.7677572766995313
        - from: 0
          to: 4
          weight: -1.7517021245704547
        - from: 4
          to: 0
          weight: -2.7209079733483414
        - from: 0
          to: 6
          weight: -2.9738028382121606
        - from: 6
          to: 0
          weight: 0.8559618465852226
        - from: 1
          to: 2
          weight: -2.795413055955994
        - from: 2
          to: 1
          weight: -2.4281466243829155
        - from: 3
          to: 4
          weight: 2.9848382897245065
        - from: 4
          to: 3
          weight: -0.9465801356375463
        - from: 3
          to: 6
          weight: 2.266380152356226
        - from: 6
          to: 3
          weight: -1.505402317498652
        - from: 4
          to: 5
          weight: 0.02539463359596008
        - from: 5
          to: 4
          weight: 0.7849122335875248
        - from: 4
          to: 6
          weight: 2.3407288440412692
        - from: 6
          to: 4
          weight: -1.6561657972443249
        - from: 6
          to: 7
          weight: -2.13488780288986
        - from: 7
          to: 6
          weight: -1.727550030955872
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 1.2633009697172237
          w_xy: -0.7430363553010657
          w_out: 2.3834811220849876
          bias_x: 2.581910804421123
          bias_y: -2.4028153683193656
        - w_yx: 1.250511230461964
          w_xy: -4.7070484234878185
          w_out: 5.675054991249241
          bias_x: 3.1248434788330126
          bias_y: 1.6491606525077032
        - w_yx: -6.76817996042964
          w_xy: -0.30222602379735863
          w_out: 0.7290757486567093
          bias_x: 0.5928637583843116
          bias_y: -0.9298440076492481
        - w_yx: 2.5884380172617423
          w_xy: -3.815207252879495
          w_out: -3.154874922443548
          bias_x: 0.134907151647558
          bias_y: -4.568710110970127
        - w_yx: 0.37867763784241926
          w_xy: 3.5155466467713707
          w_out: -3.262355919251756
          bias_x: 0.7841744910155583
          bias_y: -1.4407480138425428
        - w_yx: 4.483045153107146
          w_xy: -1.8074348597585614
          w_out: 0.5579580455259974
          bias_x: 4.697909327339549
          bias_y: -3.1298121759697963
        - w_yx: 3.87049377468395
          w_xy: -0.7367620899000981
          w_out: 3.5329161354943914
          bias_x: 2.232632986102095
          bias_y: 2.32111142168595
        - w_yx: 0.4982223804090308
          w_xy: 3.8256196935850637
          w_out: 1.9509697989153285
          bias_x: 1.9684071719492184
          bias_y: -0.25220360096703176
        couplings:
        - from: 0
          to: 1
          weight: 1.673144869945315
        - from: 1
          to: 0
          weight: -2.444743489598073
        - from: 0
          to: 2
          weight: -0.24466830599002906
        - from: 2
          to: 0
          weight: 0.00011818732777735264
        - from: 0
          to: 3
          weight: -2.676648272744841
        - from: 3
          to: 0
          weight: -0.2220149498107019
        - from: 0
          to: 4
          weight: -1.1755149397272207
        - from: 4
          to: 0
          weight: 2.7112467656941592
        - from: 0
          to: 6
          weight: -3.2464101973976938
        - from: 6
          to: 0
          weight: -1.6208616514779908
        - from: 1
          to: 2
          weight: -0.19537144390709624
        - from: 2
          to: 1
          weight: -0.7415670313827778
        - from: 3
          to: 4
          weight: 0.9610886547999221
        - from: 4
          to: 3
          weight: -2.8655853750157236
        - from: 3
          to: 6
          weight: -0.11612632239818677
        - from: 6
          to: 3
          weight: -4.464237852415744
        - from: 4
          to: 5
          weight: -2.157318435859571
        - from: 5
          to: 4
          weight: 0.3901132880700844
        - from: 4
          to: 6
          weight: 0.3662909829167773
        - from: 6
          to: 4
          weight: -2.761410413375602
        - from: 6
          to: 7
          weight: 4.444767945505381
        - from: 7
          to: 6
          weight: -0.016753132651274205
    rotate:
      weights:
        oscillators:
        - w_yx: 2.1860173386081705
          w_xy: -1.7324877680400301
          w_out: -1.5088484801042534
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.11515666991272133
          w_xy: 0.7105386174035113
          w_out: -1.9807774505808524
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.337192051016232
          w_xy: 2.665264577426833
          w_out: -1.0914651766112897
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.338810577519693
          w_xy: 2.6664492569006146
          w_out: -1.0900218100177739
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7324877680400301
          w_xy: -2.1860173386081705
          w_out: 1.5088484801042534
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7105386174035113
          w_xy: 0.11515666991272133
          w_out: 1.9807774505808524
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.6664492569006146
          w_xy: 2.338810577519693
          w_out: 1.0900218100177739
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.4863525614620499
          w_xy: -0.9369490499923354
          w_out: -1.8278116952915882
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.391656296502713
        - from: 1
          to: 0
          weight: -2.9747384459090562
        - from: 0
          to: 2
          weight: -1.3849730556547435
        - from: 2
          to: 0
          weight: 1.5850424341920468
        - from: 0
          to: 3
          weight: -2.805216090819145
        - from: 3
          to: 0
          weight: 2.7142740534992194
        - from: 0
          to: 4
          weight: -2.741834151598716
        - from: 4
          to: 0
          weight: -2.444038994739353
        - from: 0
          to: 6
          weight: 0.10842967575746801
        - from: 6
          to: 0
          weight: -2.8622696233574776
        - from: 1
          to: 2
          weight: 2.936168693134617
        - from: 2
          to: 1
          weight: -2.2456728114421325
        - from: 3
          to: 4
          weight: -2.983956315997345
        - from: 4
          to: 3
          weight: -0.4914913183327955
        - from: 3
          to: 6
          weight: 1.0303300765881531
        - from: 6
          to: 3
          weight: 0.44789142372073276
        - from: 4
          to: 5
          weight: 2.7047263763933245
        - from: 5
          to: 4
          weight: -2.99247161987825
        - from: 4
          to: 6
          weight: -2.9609081718133345
        - from: 6
          to: 4
          weight: 2.4050173406456294
        - from: 6
          to: 7
          weight: -2.9679664487799764
        - from: 7
          to: 6
          weight: -0.3112972440497631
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
  body_individual: 459
  body_phase1_objectives:
    follow: 0.8436529194945865
    rotation: 2.7288244508426107
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-03
  seed: 3
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 61.11699733188068
      generation: 40
      individual: 1100
    follow:
      fitness: 0.41566775798832806
      generation: 24
      individual: 1490
  params:
    seed: 3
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
    evaluation: 594
    evaluations: 624
    fitness: 0.13155670181699888
    generation: 37
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/quick-chase-alone/seed-03
    search: cma
    seed: 3
    task: right
    tool: multibrain trainer 0.1.0
