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
        - w_yx: -2.8387256401677017
          w_xy: -2.992469384817686
          w_out: 1.9600828058258843
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.831839469512322
          w_xy: 2.9909034023325676
          w_out: -1.9572417209415836
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.824813575982336
          w_xy: -2.989189848763162
          w_out: 1.954304065809394
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.8188789795976887
          w_xy: 2.368335859554563
          w_out: -1.4074795604254193
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.16295368302072885
          w_xy: 0.9233392705504191
          w_out: -0.3651437023219703
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.5778323111288786
          w_xy: 0.8731115550613617
          w_out: -0.8238539286680685
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.5598707408910464
          w_xy: -0.852929616505921
          w_out: 0.8110324683294561
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8875306644956997
          w_xy: 2.583553767464461
          w_out: -1.8390361629747853
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.9305033342125597
          w_xy: 1.2793096427794928
          w_out: -1.0789382277837092
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.999572455564791
        - from: 1
          to: 0
          weight: 2.3276644630240897
        - from: 0
          to: 2
          weight: -2.804347858559644
        - from: 2
          to: 0
          weight: -1.5290862993231769
        - from: 0
          to: 3
          weight: 1.56545769454417
        - from: 3
          to: 0
          weight: 1.9322103153515195
        - from: 0
          to: 5
          weight: 2.856643884835669
        - from: 5
          to: 0
          weight: -2.789100671940834
        - from: 0
          to: 7
          weight: -2.156908571355382
        - from: 7
          to: 0
          weight: 2.0396897809254066
        - from: 1
          to: 2
          weight: 2.9998542083147406
        - from: 2
          to: 1
          weight: -2.3143129614028055
        - from: 3
          to: 4
          weight: -2.136831842485763
        - from: 4
          to: 3
          weight: 2.9921573733446545
        - from: 3
          to: 5
          weight: -0.1799930085971216
        - from: 5
          to: 3
          weight: -0.4708444239659677
        - from: 3
          to: 7
          weight: -1.1628766973736906
        - from: 7
          to: 3
          weight: -2.5914142914002745
        - from: 5
          to: 6
          weight: 2.3501512755461627
        - from: 6
          to: 5
          weight: -0.5975774278515772
        - from: 5
          to: 7
          weight: -0.2867714659521027
        - from: 7
          to: 5
          weight: -2.9496871650417624
        - from: 7
          to: 8
          weight: -0.4424358197884025
        - from: 8
          to: 7
          weight: 2.5218179822544524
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
    fitness: -0.6172705643311478
    generation: 27
    individual: 1427
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 3
    run: runs/right/paper/seed-08
    seed: 8
    task: right
    tool: multibrain trainer 0.1.0
