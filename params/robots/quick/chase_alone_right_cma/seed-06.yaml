format: 4
body:
  core:
    front:
      type: hinge
      rotation: 1
      attachment:
        type: brick
        rotation: 1
        front:
          type: brick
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
        - w_yx: -2.9851054668723807
          w_xy: 2.9780993775025815
          w_out: 0.021216310654574827
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.3556304561350898
          w_xy: 1.9083687759236985
          w_out: -1.6738393252410677
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.3504047115645221
          w_xy: 1.9038474672749734
          w_out: -1.6759725454392695
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.515221973830192
          w_xy: -0.9119548854935586
          w_out: -1.8268539378049884
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9974737878100806
          w_xy: -2.897904244073377
          w_out: -0.30152318364057695
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.3660664343837734
          w_xy: 1.917389568790382
          w_out: -1.6695537657636548
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.3712766283106874
          w_xy: 1.9218890186476552
          w_out: -1.6674014428083705
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.9999995569680085
        - from: 1
          to: 0
          weight: -1.0840699679392907
        - from: 0
          to: 3
          weight: -2.0563191813408017
        - from: 3
          to: 0
          weight: 2.976198390309657
        - from: 0
          to: 5
          weight: -2.2624386985164175
        - from: 5
          to: 0
          weight: 1.0099611301736688
        - from: 1
          to: 2
          weight: -0.3304522704586125
        - from: 2
          to: 1
          weight: -2.20447731386906
        - from: 1
          to: 3
          weight: -2.878312737334296
        - from: 3
          to: 1
          weight: 2.9242508892958825
        - from: 1
          to: 5
          weight: -2.7804611818688687
        - from: 5
          to: 1
          weight: 0.7253848661320735
        - from: 3
          to: 4
          weight: 0.21530085569601087
        - from: 4
          to: 3
          weight: 2.7434127842727674
        - from: 3
          to: 5
          weight: 1.7640711615134081
        - from: 5
          to: 3
          weight: -1.623735143859016
        - from: 5
          to: 6
          weight: -2.2163531059459896
        - from: 6
          to: 5
          weight: -0.3479047407016924
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 2.351012106983892
          w_xy: 0.27828902344698403
          w_out: -6.945695390081683
          bias_x: 2.9634129377623593
          bias_y: -4.84778776083472
        - w_yx: 7.776753832082448
          w_xy: -4.543893480518554
          w_out: -11.39426866208927
          bias_x: 3.6303724330495206
          bias_y: -3.8146530994942855
        - w_yx: -2.9497902624675563
          w_xy: 7.376641590089596
          w_out: 7.317238602412983
          bias_x: 4.535839083129533
          bias_y: -2.6907356423003703
        - w_yx: -3.387808779620637
          w_xy: 1.8827091687783324
          w_out: 0.6744138967827433
          bias_x: -4.604573739726442
          bias_y: 1.1207679400262163
        - w_yx: -1.9475365518714365
          w_xy: -2.2178191852065847
          w_out: -4.045449678950001
          bias_x: 1.3955737644614414
          bias_y: -0.10059519678871467
        - w_yx: 0.972155976259424
          w_xy: 2.6187235750931346
          w_out: -2.8394516769875646
          bias_x: 1.827457790728931
          bias_y: 2.513716439753814
        - w_yx: 2.365800543839868
          w_xy: 12.12304748086732
          w_out: -3.81021530844493
          bias_x: 2.4015847918308877
          bias_y: 8.322248228312958
        couplings:
        - from: 0
          to: 1
          weight: -7.71118989173895
        - from: 1
          to: 0
          weight: 2.4090190430062255
        - from: 0
          to: 3
          weight: -2.2429458276527767
        - from: 3
          to: 0
          weight: 3.022154214145757
        - from: 0
          to: 5
          weight: -3.539317839939373
        - from: 5
          to: 0
          weight: -3.1935392813081167
        - from: 1
          to: 2
          weight: -4.760080828627575
        - from: 2
          to: 1
          weight: 7.787183501942716
        - from: 1
          to: 3
          weight: -5.335110375511787
        - from: 3
          to: 1
          weight: 5.839863443307819
        - from: 1
          to: 5
          weight: 3.1035233770581074
        - from: 5
          to: 1
          weight: 3.975191375008532
        - from: 3
          to: 4
          weight: -4.847274670134599
        - from: 4
          to: 3
          weight: -4.114280027449875
        - from: 3
          to: 5
          weight: -1.6489884333315437
        - from: 5
          to: 3
          weight: -1.2802973426808628
        - from: 5
          to: 6
          weight: -7.950388282397061
        - from: 6
          to: 5
          weight: -0.9424958176532574
    rotate:
      weights:
        oscillators:
        - w_yx: -0.7723697610121543
          w_xy: -2.3047148567160916
          w_out: -1.9059758577829884
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.995833186792295
          w_xy: 1.1172479798109545
          w_out: -1.163613776061232
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.09798933554513187
          w_xy: -2.7612473132887496
          w_out: -1.6496476500457342
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.1845316325976958
          w_xy: -2.9987881394050704
          w_out: -1.1237679594113597
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.020739205816236
          w_xy: 2.8617940166040747
          w_out: 0.5209574527779313
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9870923070044286
          w_xy: -1.004774494659713
          w_out: 1.2278667512145405
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.33780164974061844
          w_xy: -2.846303883173377
          w_out: -1.553790451056031
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.3066883039062259
        - from: 1
          to: 0
          weight: -2.8569221604790136
        - from: 0
          to: 3
          weight: 1.1845316325976958
        - from: 3
          to: 0
          weight: -0.7723697610121543
        - from: 0
          to: 5
          weight: 0.12926129230917835
        - from: 5
          to: 0
          weight: 2.9336589974620875
        - from: 1
          to: 2
          weight: 2.9898296117898804
        - from: 2
          to: 1
          weight: -0.009044902406269135
        - from: 1
          to: 3
          weight: -2.8116848287649283
        - from: 3
          to: 1
          weight: 0.3066883039062259
        - from: 1
          to: 5
          weight: -2.999934734578435
        - from: 5
          to: 1
          weight: 2.965362948870724
        - from: 3
          to: 4
          weight: -2.020739205816236
        - from: 4
          to: 3
          weight: 1.1845316325976958
        - from: 3
          to: 5
          weight: 0.12926129230917835
        - from: 5
          to: 3
          weight: 2.693998695282918
        - from: 5
          to: 6
          weight: -2.9940213960621938
        - from: 6
          to: 5
          weight: -0.42603626588610155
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
  body_individual: 361
  body_phase1_objectives:
    follow: 2.588451573820066
    rotation: 3.4642203143098533
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-06
  seed: 6
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 47.278274185402346
      generation: 8
      individual: 623
    follow:
      fitness: 0.3753198662270219
      generation: 15
      individual: 1355
  params:
    seed: 6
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
    evaluation: 606
    evaluations: 630
    fitness: -0.9598311672348241
    generation: 40
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/quick-chase-alone/seed-06
    search: cma
    seed: 6
    task: right
    tool: multibrain trainer 0.1.0
