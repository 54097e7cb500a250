format: 4
body:
  core:
    front:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
    left:
      type: hinge
      rotation: 1
    right:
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
        - w_yx: -2.624040819395556
          w_xy: 2.2071896751439697
          w_out: 1.1702538496833734
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.117485350002414
          w_xy: 0.4295113610600696
          w_out: 1.9313949839031623
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8905246849046946
          w_xy: -1.5409036479104545
          w_out: 1.825851975474517
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.4989253030553518
          w_xy: -2.8198615659579
          w_out: 0.9009856452211803
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8770536997333456
          w_xy: -1.5287916858845692
          w_out: 1.8296672512383538
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8174756692400744
          w_xy: -1.2034464454492104
          w_out: -1.7238049430078286
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.2947574251015754
          w_xy: -1.8963505556291846
          w_out: 1.6888922740202628
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9988662219684246
          w_xy: 2.9337556042522355
          w_out: 0.18278935319809425
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.4415329060789657
          w_xy: -0.7805301385329184
          w_out: -1.8556768861962554
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.71997679732579
        - from: 1
          to: 0
          weight: -1.593113895174353
        - from: 0
          to: 2
          weight: -0.577692065280752
        - from: 2
          to: 0
          weight: 2.4526900925102555
        - from: 0
          to: 4
          weight: 2.4725358135470024
        - from: 4
          to: 0
          weight: -0.5979456400594243
        - from: 0
          to: 5
          weight: -1.9832038310109943
        - from: 5
          to: 0
          weight: -1.9412965276686216
        - from: 1
          to: 2
          weight: 2.9085257019090394
        - from: 2
          to: 1
          weight: -2.8401702923336494
        - from: 1
          to: 3
          weight: -2.306191791245276
        - from: 3
          to: 1
          weight: 0.8120048407032625
        - from: 2
          to: 3
          weight: 1.7919179061079227
        - from: 3
          to: 2
          weight: -2.812743440182532
        - from: 4
          to: 5
          weight: 2.7430704872286182
        - from: 5
          to: 4
          weight: 2.1516470703570185
        - from: 5
          to: 6
          weight: -0.5803961337426802
        - from: 6
          to: 5
          weight: -1.1661705025866647
        - from: 5
          to: 7
          weight: -2.587499303496319
        - from: 7
          to: 5
          weight: 0.44145734626638744
        - from: 6
          to: 7
          weight: 2.8839521348106185
        - from: 7
          to: 6
          weight: -1.9276164494487915
        - from: 6
          to: 8
          weight: 2.5314419149038243
        - from: 8
          to: 6
          weight: 2.4391360572278806
        - from: 7
          to: 8
          weight: -2.051041802455088
        - from: 8
          to: 7
          weight: 2.925007963962037
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -0.0325336585141703
          w_xy: 0.5011786988028581
          w_out: 1.9920226608673322
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6888482120946327
          w_xy: -2.4477509154815476
          w_out: 1.0248081960523243
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.365040809363519
          w_xy: -2.6245401024616712
          w_out: -1.1030277243777973
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6372357130783479
          w_xy: 0.17102940731064298
          w_out: -1.9816565756386344
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.404897585086734
          w_xy: 2.094898853885181
          w_out: -1.3176806416498423
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.16323304357763163
          w_xy: 0.6296032584470724
          w_out: 1.9823532876848828
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.56278511538969
          w_xy: -2.2874198897344957
          w_out: 1.1704674590860813
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.5855357999611677
          w_xy: -2.7916352878347066
          w_out: -0.8760465062946956
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.11897878244167057
          w_xy: -0.3511883228433722
          w_out: -1.9984923505117262
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.9176227314249483
        - from: 1
          to: 0
          weight: 0.6998126358400955
        - from: 0
          to: 2
          weight: 1.3289590678521335
        - from: 2
          to: 0
          weight: -1.3319390878553081
        - from: 0
          to: 4
          weight: 0.9095789392376004
        - from: 4
          to: 0
          weight: -1.72139147148384
        - from: 0
          to: 5
          weight: -0.3542249879577234
        - from: 5
          to: 0
          weight: 0.547810295729283
        - from: 1
          to: 2
          weight: -1.8945836754494376
        - from: 2
          to: 1
          weight: -2.3250092483807814
        - from: 1
          to: 3
          weight: -1.8470031063122363
        - from: 3
          to: 1
          weight: 1.8443819583840935
        - from: 2
          to: 3
          weight: 1.2741197806110307
        - from: 3
          to: 2
          weight: -2.7166987781093184
        - from: 4
          to: 5
          weight: 2.02359597586558
        - from: 5
          to: 4
          weight: -0.4045217807255749
        - from: 5
          to: 6
          weight: 2.966633850347858
        - from: 6
          to: 5
          weight: -1.3098166375431808
        - from: 5
          to: 7
          weight: 0.7251319291503777
        - from: 7
          to: 5
          weight: -2.2522691557005645
        - from: 6
          to: 7
          weight: 1.7952240632458962
        - from: 7
          to: 6
          weight: 1.7595338475312636
        - from: 6
          to: 8
          weight: -2.2227585224978967
        - from: 8
          to: 6
          weight: 0.6820643975835169
        - from: 7
          to: 8
          weight: -1.2698173008006095
        - from: 8
          to: 7
          weight: 2.972899376408323
    rotate:
      weights:
        oscillators:
        - w_yx: 2.3201585889811738
          w_xy: -1.6128226534720678
          w_out: -1.495829414460215
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5567261845449911
          w_xy: -0.3886372775391165
          w_out: 1.999195011806592
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.4667583915900115
          w_xy: 2.208560986916023
          w_out: -1.568717332327998
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8051059727726457
          w_xy: -2.996844552680477
          w_out: 0.4054766530510475
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.9100672434549266
          w_xy: 2.535320909511378
          w_out: -1.3222470091430587
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.959936876200409
          w_xy: 1.1554850080601362
          w_out: 1.7012040622757256
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4713516983924184
          w_xy: -1.3702521353758796
          w_out: 1.9009379374217983
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.5680171857376486
          w_xy: -2.9232167155413964
          w_out: 0.7511535580338735
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8415899766373127
          w_xy: -2.4009245280228226
          w_out: -0.9318914915575813
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.02095088711129117
        - from: 1
          to: 0
          weight: 2.6427655054033425
        - from: 0
          to: 2
          weight: -2.3464946360515544
        - from: 2
          to: 0
          weight: 2.866586251515211
        - from: 0
          to: 4
          weight: -2.936212807140195
        - from: 4
          to: 0
          weight: 2.762538829100132
        - from: 0
          to: 5
          weight: -2.4492484376211543
        - from: 5
          to: 0
          weight: -1.6698274563104332
        - from: 1
          to: 2
          weight: -1.9429399121668653
        - from: 2
          to: 1
          weight: -1.1135929165891465
        - from: 1
          to: 3
          weight: 2.9990741724814525
        - from: 3
          to: 1
          weight: -1.6288337157650243
        - from: 2
          to: 3
          weight: 2.957362960148334
        - from: 3
          to: 2
          weight: -0.9357496667154569
        - from: 4
          to: 5
          weight: 0.3948646945576144
        - from: 5
          to: 4
          weight: 0.33008127007864274
        - from: 5
          to: 6
          weight: -2.7042779124142036
        - from: 6
          to: 5
          weight: 1.6160454490465361
        - from: 5
          to: 7
          weight: -2.9979861065657496
        - from: 7
          to: 5
          weight: 2.884077864366501
        - from: 6
          to: 7
          weight: -0.7518866997930636
        - from: 7
          to: 6
          weight: 2.9738219556112178
        - from: 6
          to: 8
          weight: -1.8498329307493069
        - from: 8
          to: 6
          weight: 1.2292383204774286
        - from: 7
          to: 8
          weight: 1.7342856567239435
        - from: 8
          to: 7
          weight: 2.2204159054879233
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
  body_individual: 291
  body_phase1_objectives:
    follow: 0.17774816645404182
    rotation: 14.133953240216554
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-04
  seed: 4
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 57.11572859957035
      generation: 28
      individual: 917
    follow:
      fitness: 0.17283560607053305
      generation: 40
      individual: 1726
  params:
    seed: 4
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
    fitness: 0.2215970607827764
    generation: 24
    individual: 387
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/quick/seed-04/run
    seed: 4
    task: right
    tool: multibrain trainer 0.1.0
