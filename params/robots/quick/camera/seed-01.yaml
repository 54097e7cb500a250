format: 3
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
        - w_yx: 2.5639929649517934
          w_xy: -2.709832740201366
          w_out: -0.10239943401837562
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.711267232387243
          w_xy: -2.5622535173134344
          w_out: 0.10462797311927598
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.829490026975951
          w_xy: -2.387219516971066
          w_out: 0.3105342820915476
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9018694994632583
          w_xy: -0.9578678193997312
          w_out: 1.3649545978017439
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.191400065404622
          w_xy: 1.6464533274537534
          w_out: 1.9925605395272787
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.4317892282627767
          w_xy: 2.989442791086619
          w_out: 1.0936854706263393
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.04624377810977809
          w_xy: -2.5320930035573213
          w_out: -1.7454055541791753
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3321846285987973
          w_xy: -0.2959986270633562
          w_out: -1.845343476536699
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9239493539741996
          w_xy: 2.166857383228152
          w_out: -0.5315819307290056
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.969826254525751
        - from: 1
          to: 0
          weight: 1.2795067219199248
        - from: 0
          to: 2
          weight: 2.025089361493987
        - from: 2
          to: 0
          weight: -0.42949824085445554
        - from: 0
          to: 3
          weight: 2.674473431316514
        - from: 3
          to: 0
          weight: 2.175362816487353
        - from: 0
          to: 6
          weight: -2.937820180011417
        - from: 6
          to: 0
          weight: 2.010495096514004
        - from: 1
          to: 2
          weight: 2.9100409054737697
        - from: 2
          to: 1
          weight: 1.553155535257094
        - from: 3
          to: 4
          weight: -1.1394124147287257
        - from: 4
          to: 3
          weight: 2.5708104737278874
        - from: 3
          to: 5
          weight: -2.599434185852525
        - from: 5
          to: 3
          weight: 0.687791093722974
        - from: 3
          to: 6
          weight: -2.9998576996049087
        - from: 6
          to: 3
          weight: -0.8337699548126969
        - from: 4
          to: 5
          weight: -2.8870449185687237
        - from: 5
          to: 4
          weight: 2.8029819034981056
        - from: 6
          to: 7
          weight: -2.9792465143828375
        - from: 7
          to: 6
          weight: 2.1798632232209494
        - from: 6
          to: 8
          weight: 0.7445404386091343
        - from: 8
          to: 6
          weight: 2.997531401312653
        - from: 7
          to: 8
          weight: -1.5608292541059647
        - from: 8
          to: 7
          weight: -0.2772172906583955
      steering: 1.0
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
  run: runs/quick-camera/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 25.68752582724
      generation: 32
      individual: 986
    follow:
      fitness: 0.38117936924476925
      generation: 30
      individual: 1578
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
