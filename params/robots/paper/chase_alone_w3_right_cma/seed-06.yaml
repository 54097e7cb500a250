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
        - w_yx: 2.8228498132697775
          w_xy: -2.899965706138715
          w_out: 0.08637787749329968
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.247327663669643
          w_xy: -0.5239236195651634
          w_out: 1.983986966384893
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.6149749567988074
          w_xy: 2.987280812177848
          w_out: -0.4170215550849506
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.732748346620937
          w_xy: 2.255983677913191
          w_out: -1.706183121855887
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.056821366856698
          w_xy: 2.933452174333611
          w_out: -0.981918326794008
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.952322047450007
          w_xy: 2.7321061393756416
          w_out: 0.24666488348973348
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.28485961569066204
          w_xy: -1.4625431664740178
          w_out: 1.9572741471825645
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.089779061723737
          w_xy: -0.496605774506909
          w_out: -1.7845209581207375
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8734702897002347
          w_xy: -1.874674319344073
          w_out: -1.1187561053705601
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.089466564725204
        - from: 1
          to: 0
          weight: 0.07840191453836032
        - from: 0
          to: 2
          weight: 0.9310465289927619
        - from: 2
          to: 0
          weight: -2.7659267518684656
        - from: 0
          to: 3
          weight: -1.0187304192998716
        - from: 3
          to: 0
          weight: -2.908332470685079
        - from: 0
          to: 5
          weight: 2.534577472396856
        - from: 5
          to: 0
          weight: -1.3917454534508202
        - from: 0
          to: 7
          weight: -1.607743282148744
        - from: 7
          to: 0
          weight: -0.3317290517023446
        - from: 1
          to: 2
          weight: -2.31932734177445
        - from: 2
          to: 1
          weight: -2.9950784953098917
        - from: 3
          to: 4
          weight: 2.934540338733973
        - from: 4
          to: 3
          weight: -1.0549420469396118
        - from: 3
          to: 5
          weight: -1.2043220327067583
        - from: 5
          to: 3
          weight: 2.6591626607002086
        - from: 3
          to: 7
          weight: 2.7489733591754097
        - from: 7
          to: 3
          weight: -2.9812375335683843
        - from: 5
          to: 6
          weight: -2.886122922324363
        - from: 6
          to: 5
          weight: -1.5681363154488186
        - from: 5
          to: 7
          weight: -0.5294876431859172
        - from: 7
          to: 5
          weight: 2.1501077921652936
        - from: 7
          to: 8
          weight: -2.8527521897816617
        - from: 8
          to: 7
          weight: -0.4914607035595179
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 4.262029578787123
          w_xy: 1.3520635058182886
          w_out: -4.58462459616808
          bias_x: -3.542665675036614
          bias_y: 0.3266816534925496
        - w_yx: -4.521095669274243
          w_xy: 2.64547169823823
          w_out: 7.256386707402758
          bias_x: 10.672292704294245
          bias_y: -0.5988824510513697
        - w_yx: -9.758614809021058
          w_xy: 2.747596709283709
          w_out: 4.218263651682139
          bias_x: -1.8177224014287092
          bias_y: -4.204507624300061
        - w_yx: 2.078329039051363
          w_xy: -1.1894852813192067
          w_out: -3.921447736160763
          bias_x: 1.1342810837681745
          bias_y: -1.7436653946255969
        - w_yx: 1.2025838531353603
          w_xy: 1.3910314022881665
          w_out: 2.559034358931739
          bias_x: -0.22755851363019855
          bias_y: -0.7802649826022732
        - w_yx: -2.7135398932608648
          w_xy: -0.4611899028359668
          w_out: 2.6382143129055446
          bias_x: -3.5930031210357374
          bias_y: 9.886320745459587
        - w_yx: 3.4437730122665613
          w_xy: -3.3975747846971074
          w_out: -3.348896841516086
          bias_x: -6.295830596683719
          bias_y: -4.59265026193841
        - w_yx: 8.306832302545846
          w_xy: -5.944723118663178
          w_out: -5.91192727975353
          bias_x: 2.396243566312168
          bias_y: -1.3675206738981844
        - w_yx: -1.8085189044567054
          w_xy: 1.3371208100051997
          w_out: 0.3967968221822341
          bias_x: -1.4052770223974997
          bias_y: -0.5323909172157024
        couplings:
        - from: 0
          to: 1
          weight: -4.61831639512613
        - from: 1
          to: 0
          weight: 1.5069815706935006
        - from: 0
          to: 2
          weight: -8.820050689020928
        - from: 2
          to: 0
          weight: 1.5050778309557873
        - from: 0
          to: 3
          weight: -3.0766837754642142
        - from: 3
          to: 0
          weight: -2.6405440540531098
        - from: 0
          to: 5
          weight: 6.850241166294125
        - from: 5
          to: 0
          weight: -9.451810905164033
        - from: 0
          to: 7
          weight: -2.086658008292752
        - from: 7
          to: 0
          weight: -1.396845510653832
        - from: 1
          to: 2
          weight: 2.106230686304257
        - from: 2
          to: 1
          weight: 1.0650979284570699
        - from: 3
          to: 4
          weight: 3.158215984473175
        - from: 4
          to: 3
          weight: -4.779159262302007
        - from: 3
          to: 5
          weight: -4.714743673707628
        - from: 5
          to: 3
          weight: 1.1089478861288788
        - from: 3
          to: 7
          weight: 0.7132535142885582
        - from: 7
          to: 3
          weight: 4.596303587340277
        - from: 5
          to: 6
          weight: 1.9214378073779803
        - from: 6
          to: 5
          weight: 0.14777522243465036
        - from: 5
          to: 7
          weight: -7.602007344757904
        - from: 7
          to: 5
          weight: 1.9607987488277594
        - from: 7
          to: 8
          weight: -5.891149471812781
        - from: 8
          to: 7
          weight: -8.811612451811985
    rotate:
      weights:
        oscillators:
        - w_yx: -0.908920420199616
          w_xy: 0.8496096616687531
          w_out: 1.9121611199244537
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6040881854350758
          w_xy: -0.6647204136826715
          w_out: 1.954764908445863
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.963019148381686
          w_xy: -2.0095080996011543
          w_out: 1.498789886183536
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.2621569375892445
          w_xy: -2.220929782911168
          w_out: -1.3291511390721378
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3313072286179186
          w_xy: 2.2917674598644755
          w_out: 1.274750321424275
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.912679108767803
          w_xy: 2.8971988805683293
          w_out: 0.49907792825122277
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.892354115753578
          w_xy: 2.9082036121809782
          w_out: -0.510983025500939
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.115233224645437
          w_xy: -2.0707922377362995
          w_out: -1.432764129200941
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.0376484926386125
          w_xy: 1.9916851868555625
          w_out: 1.4818432344920052
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.251358254617724
        - from: 1
          to: 0
          weight: 2.0310127651490326
        - from: 0
          to: 2
          weight: -2.9509309948168942
        - from: 2
          to: 0
          weight: 2.924794057007844
        - from: 0
          to: 3
          weight: 0.6930554998921787
        - from: 3
          to: 0
          weight: 2.953839139096069
        - from: 0
          to: 5
          weight: 2.0971325789961877
        - from: 5
          to: 0
          weight: -2.0023739889806396
        - from: 0
          to: 7
          weight: 0.6930554998921787
        - from: 7
          to: 0
          weight: 2.9087101117142806
        - from: 1
          to: 2
          weight: -0.9953310238873571
        - from: 2
          to: 1
          weight: 2.8509435788569495
        - from: 3
          to: 4
          weight: 2.2621569375892445
        - from: 4
          to: 3
          weight: -2.3313072286179186
        - from: 3
          to: 5
          weight: 0.9245261271311258
        - from: 5
          to: 3
          weight: -2.8668319512120464
        - from: 3
          to: 7
          weight: 2.2621569375892445
        - from: 7
          to: 3
          weight: 2.115233224645437
        - from: 5
          to: 6
          weight: -2.1268240146508313
        - from: 6
          to: 5
          weight: -2.06929680645325
        - from: 5
          to: 7
          weight: -2.8668319512120464
        - from: 7
          to: 5
          weight: 0.7177611255895024
        - from: 7
          to: 8
          weight: 2.115233224645437
        - from: 8
          to: 7
          weight: -2.0376484926386125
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
  body_individual: 6713
  body_phase1_objectives:
    follow: 0.3573760474885302
    rotation: 31.558838040435703
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-06
  seed: 6
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 72.34197486287009
      generation: 165
      individual: 23405
    follow:
      fitness: 3.9075562062548426
      generation: 53
      individual: 27949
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
    evaluation: 1622
    evaluations: 2096
    fitness: 0.9247368218415739
    generation: 101
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-06
    search: cma
    seed: 6
    task: right
    tool: multibrain trainer 0.1.0
