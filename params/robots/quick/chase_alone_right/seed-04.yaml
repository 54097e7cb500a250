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
        - w_yx: -0.9793853133043021
          w_xy: -2.9866277946847677
          w_out: -1.572171113549356
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.2711438240402377
          w_xy: -2.7246771738914997
          w_out: -1.9803982608100938
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9483728309905466
          w_xy: -1.7254793149779633
          w_out: -1.8527662750510028
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8278266932648837
          w_xy: -0.2593986739165945
          w_out: -1.2238100104920024
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.1721624259228443
          w_xy: 2.7830342766338507
          w_out: 1.9642943443685972
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.792839816886261
          w_xy: -0.15955920935029122
          w_out: -1.1703633695436448
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.424913433178882
          w_xy: 2.611977614095988
          w_out: 1.9966788790156296
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.1860688379162203
          w_xy: -2.6483049184915677
          w_out: -0.9760573995133179
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.624936592824147
          w_xy: 0.23493820175539787
          w_out: -0.9474215867564096
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9050907115376075
        - from: 1
          to: 0
          weight: -1.7714666219265816
        - from: 0
          to: 2
          weight: 0.5130456071349245
        - from: 2
          to: 0
          weight: 2.9990557557265434
        - from: 0
          to: 4
          weight: 2.181001119531551
        - from: 4
          to: 0
          weight: 2.7799818590267664
        - from: 0
          to: 5
          weight: 2.9928695250409496
        - from: 5
          to: 0
          weight: 1.7853169135957592
        - from: 1
          to: 2
          weight: 2.1360419996815643
        - from: 2
          to: 1
          weight: -0.3157322697086077
        - from: 1
          to: 3
          weight: 1.92825566755657
        - from: 3
          to: 1
          weight: 2.631113989414196
        - from: 2
          to: 3
          weight: 0.7890198383966625
        - from: 3
          to: 2
          weight: 1.2254333938069337
        - from: 4
          to: 5
          weight: 0.3644059371002698
        - from: 5
          to: 4
          weight: -1.4621850547280102
        - from: 5
          to: 6
          weight: 2.9986632713277297
        - from: 6
          to: 5
          weight: -2.878492420555867
        - from: 5
          to: 7
          weight: -2.853230897483073
        - from: 7
          to: 5
          weight: -1.7573104027396602
        - from: 6
          to: 7
          weight: -1.6872862218356688
        - from: 7
          to: 6
          weight: 0.8344961671890507
        - from: 6
          to: 8
          weight: 0.752014571694154
        - from: 8
          to: 6
          weight: -1.1057913499326135
        - from: 7
          to: 8
          weight: -1.1848382101455266
        - from: 8
          to: 7
          weight: 1.9814128131249196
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
    fitness: 0.9478246443609447
    generation: 16
    individual: 259
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 3
    run: runs/right/quick/seed-04
    seed: 4
    task: right
    tool: multibrain trainer 0.1.0
