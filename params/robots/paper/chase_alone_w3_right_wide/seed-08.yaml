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
        - w_yx: -2.052073081522267
          w_xy: 0.5312733798005038
          w_out: 1.7870618478966784
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9051270477419447
          w_xy: -0.7965813016823795
          w_out: 1.9996440452089277
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.41950859131454105
          w_xy: -1.9680554867261961
          w_out: 1.8196670300079456
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8220396459640833
          w_xy: 2.825406489657572
          w_out: -1.1790366632628355
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7822221311655637
          w_xy: -0.18252347551328468
          w_out: -1.8797744584058411
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.991333241658512
          w_xy: 2.633890435074579
          w_out: 0.4200240187633368
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.599256936281564
          w_xy: 2.9958784966510983
          w_out: -0.4660622025288378
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.26600303125086944
          w_xy: -1.848861973528877
          w_out: 1.859986442096653
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9441951058147064
          w_xy: -2.7837028909272656
          w_out: -0.18859124826567944
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.9051270477419447
        - from: 1
          to: 0
          weight: -2.052073081522267
        - from: 0
          to: 2
          weight: 0.41950859131454105
        - from: 2
          to: 0
          weight: -2.052073081522267
        - from: 0
          to: 3
          weight: 2.0119622880634265
        - from: 3
          to: 0
          weight: 1.778424097119713
        - from: 0
          to: 5
          weight: -2.991333241658512
        - from: 5
          to: 0
          weight: -2.052073081522267
        - from: 0
          to: 7
          weight: 2.9866978155255506
        - from: 7
          to: 0
          weight: -2.5252567291013652
        - from: 1
          to: 2
          weight: 0.41950859131454105
        - from: 2
          to: 1
          weight: -0.9051270477419447
        - from: 3
          to: 4
          weight: 2.697251316555077
        - from: 4
          to: 3
          weight: -2.6750764220692367
        - from: 3
          to: 5
          weight: -0.7684007523376619
        - from: 5
          to: 3
          weight: 2.0119622880634265
        - from: 3
          to: 7
          weight: 0.8209774523331396
        - from: 7
          to: 3
          weight: 2.554274333204159
        - from: 5
          to: 6
          weight: -2.599256936281564
        - from: 6
          to: 5
          weight: -2.991333241658512
        - from: 5
          to: 7
          weight: 2.9866978155255506
        - from: 7
          to: 5
          weight: -0.3202667508415093
        - from: 7
          to: 8
          weight: 1.1020872164122422
        - from: 8
          to: 7
          weight: -2.8898885226533815
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 1.1626482231847408
          w_xy: 0.825421278133739
          w_out: -1.9964467470156058
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2171715096339706
          w_xy: 2.6660673018397443
          w_out: -1.4550010898489338
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8309715182180586
          w_xy: 2.828839563975056
          w_out: 0.0021409377843212953
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.155254913193214
          w_xy: -2.6344876312209036
          w_out: 1.4854658481641991
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7224812179384195
          w_xy: 1.333379563229549
          w_out: 1.3949549942687096
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6899394521902624
          w_xy: -2.9289651788232263
          w_out: 0.2400329234329806
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8762192043963123
          w_xy: -2.479904597044484
          w_out: 1.6104429363588886
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9404653686198138
          w_xy: 2.5172108099022887
          w_out: -1.583389466531435
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8826295272877087
          w_xy: 1.7270560489624187
          w_out: 1.1604427864367977
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 1.9018589054861372
        - from: 1
          to: 0
          weight: -1.94741883390019
        - from: 0
          to: 2
          weight: 2.4836713016575853
        - from: 2
          to: 0
          weight: -2.9139561372735647
        - from: 0
          to: 3
          weight: -1.715494266903881
        - from: 3
          to: 0
          weight: -1.7220638996025275
        - from: 0
          to: 5
          weight: -0.5352957311178201
        - from: 5
          to: 0
          weight: 1.5289341101598022
        - from: 0
          to: 7
          weight: 2.2083515508820466
        - from: 7
          to: 0
          weight: -2.040980430837538
        - from: 1
          to: 2
          weight: -0.38619078764305503
        - from: 2
          to: 1
          weight: -2.9964575919722236
        - from: 3
          to: 4
          weight: 2.6915180816096687
        - from: 4
          to: 3
          weight: -2.879399140712594
        - from: 3
          to: 5
          weight: -0.10211259061349733
        - from: 5
          to: 3
          weight: 2.9987109306757778
        - from: 3
          to: 7
          weight: -2.5883546168424156
        - from: 7
          to: 3
          weight: -2.9492929894250546
        - from: 5
          to: 6
          weight: 2.956765431830343
        - from: 6
          to: 5
          weight: 0.023134418090305083
        - from: 5
          to: 7
          weight: 0.3156977816201143
        - from: 7
          to: 5
          weight: -2.9102492228276575
        - from: 7
          to: 8
          weight: 1.1659382473985045
        - from: 8
          to: 7
          weight: -1.6242556683856868
    rotate:
      weights:
        oscillators:
        - w_yx: 2.016538793900027
          w_xy: -2.998798206595934
          w_out: 0.8355172747096777
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9042319308428746
          w_xy: -2.689111313970015
          w_out: 1.518231883146701
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.3734444034914255
          w_xy: -1.8876292291724441
          w_out: 1.9232863081415807
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9969588138652874
          w_xy: 2.173866910164975
          w_out: 0.7001281894848992
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9887743059668326
          w_xy: -2.257778834978336
          w_out: -0.6217902682847682
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.998798206595934
          w_xy: -2.016538793900027
          w_out: -0.8355172747096777
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.689111313970015
          w_xy: -0.9042319308428746
          w_out: -1.518231883146701
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.173866910164975
          w_xy: 2.9969588138652874
          w_out: -0.7001281894848992
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.257778834978336
          w_xy: -2.9887743059668326
          w_out: 0.6217902682847682
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.9843364721538532
        - from: 1
          to: 0
          weight: 1.2376278347500778
        - from: 0
          to: 2
          weight: 2.4255258528790518
        - from: 2
          to: 0
          weight: -2.9995746615041896
        - from: 0
          to: 3
          weight: -1.602369640357038
        - from: 3
          to: 0
          weight: -0.9300438663594273
        - from: 0
          to: 5
          weight: -1.990936828313081
        - from: 5
          to: 0
          weight: 0.2387257278465295
        - from: 0
          to: 7
          weight: 1.6313463243825392
        - from: 7
          to: 0
          weight: -2.4792231129628206
        - from: 1
          to: 2
          weight: -2.5835406465138995
        - from: 2
          to: 1
          weight: 2.2661137595635124
        - from: 3
          to: 4
          weight: 2.451643990145296
        - from: 4
          to: 3
          weight: -2.6572794696656126
        - from: 3
          to: 5
          weight: -2.9358060070050773
        - from: 5
          to: 3
          weight: 2.9457189102955
        - from: 3
          to: 7
          weight: -1.3784673576167843
        - from: 7
          to: 3
          weight: 0.9662274900953113
        - from: 5
          to: 6
          weight: -2.2885070276277837
        - from: 6
          to: 5
          weight: -1.1130337383692595
        - from: 5
          to: 7
          weight: 0.7185586528760587
        - from: 7
          to: 5
          weight: 1.412229289692589
        - from: 7
          to: 8
          weight: 2.9453840425324644
        - from: 8
          to: 7
          weight: -0.837099816949872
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
  body_individual: 7987
  body_phase1_objectives:
    follow: 0.3897381215622355
    rotation: 19.117599872917282
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-08
  seed: 8
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 59.91770273627005
      generation: 84
      individual: 19357
    follow:
      fitness: 1.641893213270569
      generation: 172
      individual: 33895
  params:
    seed: 8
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
    fitness: 0.5950400411334285
    generation: 29
    individual: 1511
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/paper/seed-08/run
    seed: 8
    task: right
    tool: multibrain trainer 0.1.0
