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
        - w_yx: -2.9830531601575423
          w_xy: 2.8648900153457793
          w_out: -0.40478601699804384
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2923903693416654
          w_xy: 0.29143979451117247
          w_out: 1.9999999746602848
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.864606467109468
          w_xy: -2.982951632628809
          w_out: -0.40540955691270575
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.19830140417652894
          w_xy: -0.7743351360565947
          w_out: -1.9732920984432012
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5311973518443939
          w_xy: -0.050740040786519086
          w_out: -1.993515995876282
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6119682376955007
          w_xy: -2.276687853401133
          w_out: 1.1485544968551016
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.9741404456132026
          w_xy: 2.3742816369885977
          w_out: 1.3707451621376778
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.5794394161063745
          w_xy: -2.043540047149255
          w_out: -1.5898480547838767
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.1491562417660353
          w_xy: -2.5138667631636435
          w_out: -1.2493719556042298
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.1428635319881986
        - from: 1
          to: 0
          weight: 2.7836451400935402
        - from: 0
          to: 2
          weight: 2.3415297971586386
        - from: 2
          to: 0
          weight: -1.9332134688571174
        - from: 0
          to: 3
          weight: -2.589041667844943
        - from: 3
          to: 0
          weight: 1.9374239971034584
        - from: 0
          to: 5
          weight: 2.684642874089291
        - from: 5
          to: 0
          weight: -1.405417349690261
        - from: 0
          to: 7
          weight: 2.9550630548565118
        - from: 7
          to: 0
          weight: -1.4052449394116695
        - from: 1
          to: 2
          weight: -2.9477725689583307
        - from: 2
          to: 1
          weight: -1.6592616154707034
        - from: 3
          to: 4
          weight: 2.878734394529558
        - from: 4
          to: 3
          weight: -2.95499018176651
        - from: 3
          to: 5
          weight: -0.39814443593083604
        - from: 5
          to: 3
          weight: -2.7048508280562538
        - from: 3
          to: 7
          weight: -2.086336992367012
        - from: 7
          to: 3
          weight: 0.44367595756448386
        - from: 5
          to: 6
          weight: 0.6832753411812369
        - from: 6
          to: 5
          weight: -1.614063236808423
        - from: 5
          to: 7
          weight: 1.2249305634219754
        - from: 7
          to: 5
          weight: -0.24416260569201886
        - from: 7
          to: 8
          weight: -1.850931816037808
        - from: 8
          to: 7
          weight: 2.7050335231064038
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: -0.5337795235124234
          w_xy: -0.6404189526318439
          w_out: -7.027210056907954
          bias_x: -4.248653166888978
          bias_y: -3.499722023080671
        - w_yx: -0.3056947553608167
          w_xy: -0.7154692248623902
          w_out: -1.0193998995511555
          bias_x: -4.023065362103305
          bias_y: -3.40123521374294
        - w_yx: -2.0099212593098637
          w_xy: 2.27927426797301
          w_out: -2.905714414234648
          bias_x: 1.8093051882667026
          bias_y: 0.5643368755214792
        - w_yx: 1.4215003231618566
          w_xy: -2.206435695245828
          w_out: -2.9205596265893594
          bias_x: 1.9724447739686035
          bias_y: -1.5017783462066112
        - w_yx: 3.2748190959259693
          w_xy: 3.5891168498427346
          w_out: 3.568964292385046
          bias_x: -1.1538025004163868
          bias_y: -2.3609747533916607
        - w_yx: -0.45263073079588834
          w_xy: -1.2512678496049547
          w_out: 1.608551548410591
          bias_x: 2.4192683944014646
          bias_y: -1.235401690822257
        - w_yx: -0.3431006975221715
          w_xy: -2.812532747721744
          w_out: -2.6064573724157825
          bias_x: -4.742327771757033
          bias_y: -0.8268523028823556
        - w_yx: -2.522019165739402
          w_xy: -0.11444404869121139
          w_out: -1.6520649646678922
          bias_x: 1.576502612636307
          bias_y: -2.058806093177113
        - w_yx: -0.1380302946585118
          w_xy: 1.9528451420749104
          w_out: -3.4728694413389802
          bias_x: -0.3044236522850168
          bias_y: 0.1411274123721073
        couplings:
        - from: 0
          to: 1
          weight: 0.26834277470957446
        - from: 1
          to: 0
          weight: 5.276228331594424
        - from: 0
          to: 2
          weight: 1.197935466082302
        - from: 2
          to: 0
          weight: 4.77458245295899
        - from: 0
          to: 3
          weight: -4.119379181697849
        - from: 3
          to: 0
          weight: 0.14385247318437408
        - from: 0
          to: 5
          weight: 3.2125946128156326
        - from: 5
          to: 0
          weight: 1.997401162665314
        - from: 0
          to: 7
          weight: 0.7800268131213834
        - from: 7
          to: 0
          weight: -0.8011468603397758
        - from: 1
          to: 2
          weight: -1.4948638231508928
        - from: 2
          to: 1
          weight: -2.384554636075948
        - from: 3
          to: 4
          weight: -2.642788780845893
        - from: 4
          to: 3
          weight: -1.0991225363078392
        - from: 3
          to: 5
          weight: -0.7232006015792206
        - from: 5
          to: 3
          weight: 4.857541751299261
        - from: 3
          to: 7
          weight: 1.180092942392394
        - from: 7
          to: 3
          weight: 4.429397847371066
        - from: 5
          to: 6
          weight: -0.8031812847862939
        - from: 6
          to: 5
          weight: -1.8181657419559987
        - from: 5
          to: 7
          weight: 2.0178767433059575
        - from: 7
          to: 5
          weight: -1.8379752116619883
        - from: 7
          to: 8
          weight: 1.115327064470197
        - from: 8
          to: 7
          weight: 2.8613421480768113
    rotate:
      weights:
        oscillators:
        - w_yx: -1.0904127538284134
          w_xy: 1.1502359313010806
          w_out: -1.8552901364320928
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.39428687930260786
          w_xy: -0.3302695832214323
          w_out: -1.9853619115220311
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7810092301921776
          w_xy: -1.7287056253123825
          w_out: -1.6220863941515282
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6874148954897428
          w_xy: -2.7154544152488445
          w_out: 0.8695867828672671
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.923637330005308
          w_xy: 2.937418758572397
          w_out: -0.42740204660887526
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.945329034937533
          w_xy: 2.9569033607492776
          w_out: -0.35895339267447846
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8546131346909998
          w_xy: 2.834122199089278
          w_out: 0.6354833078786182
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7948218459067822
          w_xy: -1.8460789038812182
          w_out: 1.5896299411035149
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.1872886028460294
          w_xy: 1.2462347825242779
          w_out: -1.828091892768219
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.514697548924334
        - from: 1
          to: 0
          weight: 2.0533592057200925
        - from: 0
          to: 2
          weight: -2.9969250419524833
        - from: 2
          to: 0
          weight: 2.858004673736471
        - from: 0
          to: 3
          weight: 1.2550866845536057
        - from: 3
          to: 0
          weight: 2.8251741192216206
        - from: 0
          to: 5
          weight: 2.297034395645622
        - from: 5
          to: 0
          weight: -1.4852046882713283
        - from: 0
          to: 7
          weight: 0.2052273661281298
        - from: 7
          to: 0
          weight: 2.6484126336820846
        - from: 1
          to: 2
          weight: -1.4124934026562586
        - from: 2
          to: 1
          weight: 2.8541112764589878
        - from: 3
          to: 4
          weight: 2.4024357918194577
        - from: 4
          to: 3
          weight: -2.997027317966677
        - from: 3
          to: 5
          weight: 1.8624536282970188
        - from: 5
          to: 3
          weight: -2.9072926474432403
        - from: 3
          to: 7
          weight: 2.9857873966203585
        - from: 7
          to: 3
          weight: 0.8237791676194985
        - from: 5
          to: 6
          weight: -2.061431642787661
        - from: 6
          to: 5
          weight: -1.7823210593217511
        - from: 5
          to: 7
          weight: -2.4547615572842574
        - from: 7
          to: 5
          weight: -0.48472691640077337
        - from: 7
          to: 8
          weight: 2.199434371346157
        - from: 8
          to: 7
          weight: -0.6702226395414813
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
  body_individual: 3105
  body_phase1_objectives:
    follow: 1.7043434707113563
    rotation: 4.032887207719247
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-sweep/seed-13
  seed: 13
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 75.21962777591857
      generation: 26
      individual: 16493
    follow:
      fitness: 2.414113566841071
      generation: 163
      individual: 33409
  params:
    seed: 13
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
    evaluation: 388
    evaluations: 2096
    fitness: 0.8163373907895775
    generation: 24
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-13
    search: cma
    seed: 13
    task: right
    tool: multibrain trainer 0.1.0
