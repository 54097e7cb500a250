format: 4
body:
  core:
    front:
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
        - w_yx: -2.0591754064579497
          w_xy: 0.9888541919464715
          w_out: 1.709001452892116
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.986148643833313
          w_xy: -2.84344527215115
          w_out: -0.22785708274383043
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.0962276375905002
          w_xy: 0.1395828767480375
          w_out: -1.9732412437212907
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.3537827218012826
          w_xy: -1.3891269789443241
          w_out: -1.5402834623209136
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9703180811776115
          w_xy: -2.5395275771358206
          w_out: -0.6878510743483474
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.62336196602148
          w_xy: -2.9889462084864356
          w_out: 0.5837350442616807
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.7585759912496006
          w_xy: 2.036679783147591
          w_out: 1.1526648745785584
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8907279286541856
          w_xy: 2.6769919996979907
          w_out: -1.255442218235433
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.8066729385952187
          w_xy: 2.9946634661647487
          w_out: -0.3001679125765262
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.9277340355752113
        - from: 1
          to: 0
          weight: 2.6353147565508928
        - from: 0
          to: 2
          weight: -2.9293042007130583
        - from: 2
          to: 0
          weight: -0.6625440153961419
        - from: 0
          to: 5
          weight: 1.2565338886658817
        - from: 5
          to: 0
          weight: -0.3721764839401582
        - from: 0
          to: 7
          weight: 2.5702411171287967
        - from: 7
          to: 0
          weight: 2.678475132655409
        - from: 2
          to: 3
          weight: 2.999952564330173
        - from: 3
          to: 2
          weight: -0.8551512407967904
        - from: 2
          to: 4
          weight: 1.127565405454038
        - from: 4
          to: 2
          weight: -2.4440630569442137
        - from: 2
          to: 5
          weight: -2.961956629704975
        - from: 5
          to: 2
          weight: -1.9807137950264022
        - from: 2
          to: 7
          weight: -2.717654325887352
        - from: 7
          to: 2
          weight: 2.974864705317306
        - from: 3
          to: 4
          weight: 2.5999540432867185
        - from: 4
          to: 3
          weight: 0.7099312206135897
        - from: 5
          to: 6
          weight: 2.9884291664961244
        - from: 6
          to: 5
          weight: -2.9457750895746218
        - from: 5
          to: 7
          weight: 2.98778554872759
        - from: 7
          to: 5
          weight: -0.25502023657199335
        - from: 7
          to: 8
          weight: -2.8640790562816347
        - from: 8
          to: 7
          weight: -0.056199594423502475
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 0.08466099686391515
          w_xy: -1.1285239519135686
          w_out: 2.2954729876694753
          bias_x: -1.8097733567204766
          bias_y: 0.8790410653008802
        - w_yx: -0.05233314604955108
          w_xy: -2.5606016579643898
          w_out: -0.6437074996669735
          bias_x: 1.0792644535422176
          bias_y: 3.0736324486101614
        - w_yx: 0.7118173669438079
          w_xy: -4.004364322271755
          w_out: -3.0754791173807536
          bias_x: 0.26238198588907813
          bias_y: -2.700242711467096
        - w_yx: 0.886024327466785
          w_xy: -0.15768513287491764
          w_out: -8.440381670354807
          bias_x: -1.6398163064997144
          bias_y: -6.225262318682957
        - w_yx: -2.7785462211408967
          w_xy: 1.7095991339749566
          w_out: 0.599584161882295
          bias_x: -4.511347823471958
          bias_y: 0.9092409777133019
        - w_yx: -1.9536738518922674
          w_xy: -3.871358181543399
          w_out: -3.133758829500025
          bias_x: -2.5775466807507508
          bias_y: -1.7854293176117928
        - w_yx: -1.4082556829469446
          w_xy: -1.1893042595335017
          w_out: -0.27238053831418785
          bias_x: -0.4976568839072696
          bias_y: -1.82885473388047
        - w_yx: -3.826823850477274
          w_xy: -0.5390749645360244
          w_out: -0.3884265654688348
          bias_x: 0.3869373271640697
          bias_y: 0.02803531751156174
        - w_yx: 1.8089405713943205
          w_xy: -1.1469502253420312
          w_out: -1.091034655075771
          bias_x: -2.9113098794471566
          bias_y: -1.6695565637844165
        couplings:
        - from: 0
          to: 1
          weight: 0.5278362995647946
        - from: 1
          to: 0
          weight: 0.7236118082278102
        - from: 0
          to: 2
          weight: 4.055836254503954
        - from: 2
          to: 0
          weight: 1.332499404731558
        - from: 0
          to: 5
          weight: 2.1777264290651823
        - from: 5
          to: 0
          weight: -0.9285392064131758
        - from: 0
          to: 7
          weight: -3.1385733836475165
        - from: 7
          to: 0
          weight: -3.259663174218896
        - from: 2
          to: 3
          weight: 0.7074386555193886
        - from: 3
          to: 2
          weight: 3.8790853402559913
        - from: 2
          to: 4
          weight: 1.813225045320236
        - from: 4
          to: 2
          weight: 0.18166537230399227
        - from: 2
          to: 5
          weight: -1.3075320487578743
        - from: 5
          to: 2
          weight: 0.027784409124693626
        - from: 2
          to: 7
          weight: -2.8119692977306485
        - from: 7
          to: 2
          weight: 2.8726776224770596
        - from: 3
          to: 4
          weight: -1.858591199214666
        - from: 4
          to: 3
          weight: 3.5086174811904685
        - from: 5
          to: 6
          weight: 3.188685724793218
        - from: 6
          to: 5
          weight: 0.5853486536685112
        - from: 5
          to: 7
          weight: -3.8593505662723335
        - from: 7
          to: 5
          weight: 1.173167218018947
        - from: 7
          to: 8
          weight: -0.04329714883894195
        - from: 8
          to: 7
          weight: 2.528070615530819
    rotate:
      weights:
        oscillators:
        - w_yx: -0.01574210670794386
          w_xy: 1.2618712341287903
          w_out: -1.9519300797412242
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.4986152809109068
          w_xy: 1.6836754677344161
          w_out: -1.8562720139221638
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.42036035364824764
          w_xy: 0.8529759064425468
          w_out: -1.994547188573194
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.37155631443084547
          w_xy: 0.9000622173861895
          w_out: -1.9918565480828978
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.32386399665217025
          w_xy: 0.9457494427201643
          w_out: -1.988715781873883
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9462867817469865
          w_xy: 0.3233010714346128
          w_out: -1.9886757037999332
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.3993464868623517
          w_xy: -0.16906986372001684
          w_out: -1.9270988008155043
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5211137099148165
          w_xy: 0.7546898728949063
          w_out: -1.998411989840995
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5729625754005742
          w_xy: 0.7035380691652009
          w_out: -1.999503863691901
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.9891586416843359
        - from: 1
          to: 0
          weight: 2.3445948005237898
        - from: 0
          to: 2
          weight: 2.91681296660258
        - from: 2
          to: 0
          weight: -2.07127342320159
        - from: 0
          to: 5
          weight: -2.9825321245952323
        - from: 5
          to: 0
          weight: 2.9355260536856065
        - from: 0
          to: 7
          weight: -2.141692056889443
        - from: 7
          to: 0
          weight: 0.4783886246737544
        - from: 2
          to: 3
          weight: -2.375559058644897
        - from: 3
          to: 2
          weight: 2.993320471327393
        - from: 2
          to: 4
          weight: -2.8652341249367805
        - from: 4
          to: 2
          weight: -0.25140984451856846
        - from: 2
          to: 5
          weight: -2.4315281496743433
        - from: 5
          to: 2
          weight: 0.06929333609658667
        - from: 2
          to: 7
          weight: -0.3839501944044387
        - from: 7
          to: 2
          weight: -2.900658560803426
        - from: 3
          to: 4
          weight: -2.3723784565958104
        - from: 4
          to: 3
          weight: 2.997334204817447
        - from: 5
          to: 6
          weight: 1.1864605138898303
        - from: 6
          to: 5
          weight: -2.809779550974535
        - from: 5
          to: 7
          weight: -1.600682229062008
        - from: 7
          to: 5
          weight: 2.9853949221131164
        - from: 7
          to: 8
          weight: 2.9702709733819566
        - from: 8
          to: 7
          weight: -2.3784889423338056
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
  body_individual: 15048
  body_phase1_objectives:
    follow: 3.2215237756187927
    rotation: 4.178261097229852
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-chase-alone-w3/seed-07
  seed: 7
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 71.58904647761238
      generation: 153
      individual: 22811
    follow:
      fitness: 1.5265678073492044
      generation: 7
      individual: 25618
  params:
    seed: 7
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
    evaluation: 473
    evaluations: 2096
    fitness: 0.8322775348974258
    generation: 29
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: runs/right-cma/paper-chase-alone-w3/seed-07
    search: cma
    seed: 7
    task: right
    tool: multibrain trainer 0.1.0
