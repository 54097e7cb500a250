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
        - w_yx: 1.5554347045577714
          w_xy: 2.9446757588390597
          w_out: 1.828867003726361
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.997470736150181
          w_xy: -1.15107573841516
          w_out: -1.6859896712470575
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.578950596502601
          w_xy: -0.5473768504312013
          w_out: 0.8256415525902836
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.65029503081833
          w_xy: 2.2347001250581746
          w_out: 1.9852860338903702
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.965501279448549
          w_xy: 1.4501759444486806
          w_out: 1.7945529203289523
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2624241373759264
          w_xy: -2.990015023978779
          w_out: -1.728212169637491
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.313993276879844
          w_xy: 2.5911392590608777
          w_out: 1.9934699640939735
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.10946896172779
          w_xy: 2.730510171242041
          w_out: 1.966991300993778
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9565313484549827
        - from: 1
          to: 0
          weight: -1.873387311453217
        - from: 0
          to: 2
          weight: 2.885257717105707
        - from: 2
          to: 0
          weight: 2.160028163749423
        - from: 0
          to: 3
          weight: -2.96660901281727
        - from: 3
          to: 0
          weight: -0.6158378748805166
        - from: 0
          to: 4
          weight: 2.9828604612202554
        - from: 4
          to: 0
          weight: 0.8472857603479474
        - from: 0
          to: 6
          weight: -2.154896818521257
        - from: 6
          to: 0
          weight: -1.7544306883570102
        - from: 1
          to: 2
          weight: -2.75512873757096
        - from: 2
          to: 1
          weight: 2.9883104634415054
        - from: 3
          to: 4
          weight: -2.9200552184328243
        - from: 4
          to: 3
          weight: -2.753648257654404
        - from: 3
          to: 6
          weight: 1.3399912848337172
        - from: 6
          to: 3
          weight: 2.9927026378105674
        - from: 4
          to: 5
          weight: 1.6029741169905165
        - from: 5
          to: 4
          weight: -2.8821917028041915
        - from: 4
          to: 6
          weight: -1.5491153010534489
        - from: 6
          to: 4
          weight: -2.9479660693557923
        - from: 6
          to: 7
          weight: 1.6211139661851228
        - from: 7
          to: 6
          weight: 2.659712155958599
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
    fitness: -0.6260883815690883
    generation: 21
    individual: 337
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/quick/seed-03/run
    seed: 3
    task: right
    tool: multibrain trainer 0.1.0
