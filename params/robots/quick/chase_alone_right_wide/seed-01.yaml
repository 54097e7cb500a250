format: 4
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
        - w_yx: -1.797501975705155
          w_xy: 2.9484364005096455
          w_out: 0.7257121916881129
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.6844268461260903
          w_xy: -0.018018207697835645
          w_out: -1.7040043990867773
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8380751236428844
          w_xy: -2.954876193166423
          w_out: -1.3347314238103716
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9812624842017135
          w_xy: -1.6153878102887442
          w_out: 0.861240989767987
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.5036893081945144
          w_xy: -2.993019251780635
          w_out: -0.9390846899815496
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.1928920185719958
          w_xy: -1.9442752156940384
          w_out: -1.9781148779680304
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.552677920781139
          w_xy: 2.8901068615085332
          w_out: 1.4738465050071403
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.699303034123392
          w_xy: 2.365463754106378
          w_out: -0.2104995995874254
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.657662006292746
          w_xy: -0.07680926584975337
          w_out: -1.7241982664232265
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.6875651587959144
        - from: 1
          to: 0
          weight: -2.9999610177377485
        - from: 0
          to: 2
          weight: -2.999916823488789
        - from: 2
          to: 0
          weight: -1.8218969593102683
        - from: 0
          to: 3
          weight: -2.992517276658501
        - from: 3
          to: 0
          weight: 1.6970956207299013
        - from: 0
          to: 6
          weight: 2.739532204918021
        - from: 6
          to: 0
          weight: -2.75379388981261
        - from: 1
          to: 2
          weight: -1.7918557590640347
        - from: 2
          to: 1
          weight: -0.5511474813177786
        - from: 3
          to: 4
          weight: 1.0485013219291348
        - from: 4
          to: 3
          weight: -2.153245740403813
        - from: 3
          to: 5
          weight: -2.472187023342497
        - from: 5
          to: 3
          weight: -0.24421066420652585
        - from: 3
          to: 6
          weight: -2.7875463216207734
        - from: 6
          to: 3
          weight: -0.901287518391219
        - from: 4
          to: 5
          weight: 2.8833271542734424
        - from: 5
          to: 4
          weight: -2.9598835113717845
        - from: 6
          to: 7
          weight: 2.7262744331252358
        - from: 7
          to: 6
          weight: -1.925238440941857
        - from: 6
          to: 8
          weight: 1.876357142203934
        - from: 8
          to: 6
          weight: 2.9999031862616996
        - from: 7
          to: 8
          weight: 0.614654555776359
        - from: 8
          to: 7
          weight: 0.7048863227671279
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 1.16516990329906
          w_xy: -2.96255565403572
          w_out: 1.2341764048020023
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9295927483297444
          w_xy: -2.0972682391148507
          w_out: -0.5715163091675867
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.219938862363806
          w_xy: 0.5391877288448741
          w_out: -1.8945565443232693
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.798374388494506
          w_xy: -2.988969741229975
          w_out: 0.8175232786900622
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8906698216440976
          w_xy: -0.8470498045267616
          w_out: -1.4032533664370943
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.30314021746744113
          w_xy: 2.3731652232384475
          w_out: -1.8376873331774666
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9493981069929776
          w_xy: 2.025020610526885
          w_out: 0.6347245686135116
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5609569156414939
          w_xy: 2.798117097439339
          w_out: -1.5361478797780828
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.541582886206027
          w_xy: 0.009208240319921982
          w_out: -1.7515028260607848
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.4485491067761447
        - from: 1
          to: 0
          weight: 2.3219059426106736
        - from: 0
          to: 2
          weight: -2.9596970584547355
        - from: 2
          to: 0
          weight: -2.4789557665735944
        - from: 0
          to: 3
          weight: 2.999813276214505
        - from: 3
          to: 0
          weight: -1.485251716678118
        - from: 0
          to: 6
          weight: 2.5928259203077273
        - from: 6
          to: 0
          weight: -2.027386094037963
        - from: 1
          to: 2
          weight: 1.3074040447636888
        - from: 2
          to: 1
          weight: -0.20907942471367258
        - from: 3
          to: 4
          weight: 2.351452357953492
        - from: 4
          to: 3
          weight: 2.999752834902176
        - from: 3
          to: 5
          weight: 2.7489158320714284
        - from: 5
          to: 3
          weight: 1.7361414353557778
        - from: 3
          to: 6
          weight: 0.3796574540363625
        - from: 6
          to: 3
          weight: -2.836174900542341
        - from: 4
          to: 5
          weight: 2.590287961113502
        - from: 5
          to: 4
          weight: 1.054534331100083
        - from: 6
          to: 7
          weight: -2.711829226859706
        - from: 7
          to: 6
          weight: -1.2942387870166885
        - from: 6
          to: 8
          weight: -2.2947968185109806
        - from: 8
          to: 6
          weight: 1.4244366437261353
        - from: 7
          to: 8
          weight: 0.20944798186704408
        - from: 8
          to: 7
          weight: 2.050871073319777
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
  body_individual: 45
  body_phase1_objectives:
    follow: 0.9969819041260657
    rotation: 3.2424324506198854
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 25.68752582724
      generation: 32
      individual: 986
    follow:
      fitness: 0.10880089515763847
      generation: 26
      individual: 1518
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
    fitness: 0.804811231881055
    generation: 10
    individual: 167
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/quick/seed-01/run
    seed: 1
    task: right
    tool: multibrain trainer 0.1.0
