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
        - w_yx: -2.2211864683338804
          w_xy: -4.801835841631489
          w_out: -3.3815530481254807
          bias_x: 1.6381642080477858
          bias_y: 1.091454341247314
        - w_yx: 6.611416275835912
          w_xy: 0.2918999863474329
          w_out: 2.927182008674245
          bias_x: -6.291754907427556
          bias_y: -1.9896185322432756
        - w_yx: 4.185906690227552
          w_xy: -1.286800153451578
          w_out: 3.474012074943324
          bias_x: 0.2244399364373938
          bias_y: -1.6834054045539395
        - w_yx: -1.1364563411087414
          w_xy: 0.22595109077164588
          w_out: -1.6270820147357714
          bias_x: 1.4042429966774432
          bias_y: -0.8902888797149567
        - w_yx: 5.868043010179032
          w_xy: 1.1880741515003441
          w_out: 0.0054715503163529355
          bias_x: -0.055328478678109694
          bias_y: -1.2901896993974433
        - w_yx: -1.1538943488581404
          w_xy: 0.013678064127728401
          w_out: 2.160856361046165
          bias_x: -9.078564186489205
          bias_y: -6.365087942527326
        - w_yx: -1.5306249264066545
          w_xy: 1.4224849615672868
          w_out: -3.1791647084299863
          bias_x: -0.9975992907286488
          bias_y: -0.8338968908716566
        - w_yx: -4.600614698074081
          w_xy: 0.6452010238274064
          w_out: -1.958518049433817
          bias_x: 1.2969079637487988
          bias_y: 3.160251177154701
        - w_yx: -5.0700928227156705
          w_xy: -3.326135318971324
          w_out: -1.9139758661416613
          bias_x: -0.5785608866882319
          bias_y: 2.470585168341235
        couplings:
        - from: 0
          to: 1
          weight: -0.24114812414072406
        - from: 1
          to: 0
          weight: -3.922614881317438
        - from: 0
          to: 2
          weight: -0.20651620359258954
        - from: 2
          to: 0
          weight: -0.8741217107776008
        - from: 0
          to: 4
          weight: -0.9022085844743137
        - from: 4
          to: 0
          weight: -1.1706963264826755
        - from: 0
          to: 5
          weight: 1.0679665702369086
        - from: 5
          to: 0
          weight: -0.02161543457610393
        - from: 1
          to: 2
          weight: 5.549682822445674
        - from: 2
          to: 1
          weight: -2.210364705622469
        - from: 1
          to: 3
          weight: 3.242365222973602
        - from: 3
          to: 1
          weight: -2.1807869935801905
        - from: 2
          to: 3
          weight: 0.3389741736130205
        - from: 3
          to: 2
          weight: -2.4056182609442276
        - from: 4
          to: 5
          weight: -0.9747113726225629
        - from: 5
          to: 4
          weight: -2.520183845825358
        - from: 5
          to: 6
          weight: 2.7997171946518176
        - from: 6
          to: 5
          weight: 0.1605690713886317
        - from: 5
          to: 7
          weight: 4.7432371859246825
        - from: 7
          to: 5
          weight: -5.5708658418806465
        - from: 6
          to: 7
          weight: -0.47445383847190165
        - from: 7
          to: 6
          weight: -0.39513626767962085
        - from: 6
          to: 8
          weight: -0.45371145367058013
        - from: 8
          to: 6
          weight: -0.5878108895346109
        - from: 7
          to: 8
          weight: -0.3464998645732337
        - from: 8
          to: 7
          weight: 1.5721605713681959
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
    evaluation: 570
    evaluations: 624
    fitness: 0.947522398255727
    generation: 35
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/quick-chase-alone/seed-04
    search: cma
    seed: 4
    task: right
    tool: multibrain trainer 0.1.0
