format: 2
body:
  core:
    front:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
    back:
      type: hinge
    right:
      type: hinge
      attachment:
        type: brick
        front:
          type: brick
        left:
          type: brick
        right:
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
        - w_yx: 2.81273886070912
          w_xy: -1.693435273890648
          w_out: -1.2311158315321808
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3860032434560017
          w_xy: 2.9981167901475674
          w_out: -0.6732603083755826
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.26028392228186553
          w_xy: -1.513835306307516
          w_out: 1.951343938377166
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.1463231752987753
          w_xy: 2.962755220760998
          w_out: -0.897989096412816
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.7265376175531904
          w_xy: -1.5028759951664674
          w_out: -1.345898658326167
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.62496788682852
          w_xy: -1.3038455584064015
          w_out: -1.4530951504713658
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.9800983503210685
        - from: 1
          to: 0
          weight: -2.7498121651162895
        - from: 0
          to: 2
          weight: 2.976707612108952
        - from: 2
          to: 0
          weight: 1.1489258525841766
        - from: 0
          to: 3
          weight: 2.0133598995649216
        - from: 3
          to: 0
          weight: -0.9362059754218298
        - from: 0
          to: 4
          weight: -2.450753582246401
        - from: 4
          to: 0
          weight: -0.5092230645964659
        - from: 1
          to: 2
          weight: -1.8854838681406598
        - from: 2
          to: 1
          weight: 0.4574254832398512
        - from: 3
          to: 4
          weight: -1.821696566220493
        - from: 4
          to: 3
          weight: 0.913229098783221
        - from: 3
          to: 5
          weight: 2.995988769855767
        - from: 5
          to: 3
          weight: -2.9300041339345024
        - from: 4
          to: 5
          weight: -2.5736587814536325
        - from: 5
          to: 4
          weight: -0.28598026718076247
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.9113498047750195
          w_xy: 0.7211240830838347
          w_out: 1.998914091343119
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.6006715094101973
          w_xy: 2.6926933371791733
          w_out: 1.3371471579522176
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9720813213093176
          w_xy: 2.745494765109233
          w_out: -0.27744827250579507
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6598913521465577
          w_xy: -2.9925214326751974
          w_out: -0.4072953081322311
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.9884067276250441
          w_xy: -0.516834654465836
          w_out: 1.8018947655714515
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.726462434242391
          w_xy: -1.666678835762533
          w_out: 1.2976724372321877
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.9113498047750195
        - from: 1
          to: 0
          weight: -1.6006715094101973
        - from: 0
          to: 2
          weight: 0.9113498047750195
        - from: 2
          to: 0
          weight: -2.9720813213093176
        - from: 0
          to: 3
          weight: 0.9113498047750195
        - from: 3
          to: 0
          weight: 2.6598913521465577
        - from: 0
          to: 4
          weight: -2.887904359704432
        - from: 4
          to: 0
          weight: 0.7809588124116877
        - from: 1
          to: 2
          weight: -1.6006715094101973
        - from: 2
          to: 1
          weight: -2.9720813213093176
        - from: 3
          to: 4
          weight: -0.3057666521766184
        - from: 4
          to: 3
          weight: 0.7809588124116877
        - from: 3
          to: 5
          weight: -2.323280481499791
        - from: 5
          to: 3
          weight: -2.224629344953387
        - from: 4
          to: 5
          weight: -2.9699461170152643
        - from: 5
          to: 4
          weight: -0.4558492818978792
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
  solver_iterations: 4
  friction: 1.0
  self_collision: true
  max_speed: 5.0
  max_penetration: 0.01
  refinements: 2
  refine: restart
  prediction_distance: 0.02
  stabilization_iterations: 1
  ccd: true
provenance:
  body_individual: 79
  body_phase1_objectives:
    follow: 0.7683708292723435
    rotation: 7.7862256490427155
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-sweep/seed-04
  seed: 4
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 34.18788865660225
      generation: 24
      individual: 861
    follow:
      fitness: 0.2512601177407653
      generation: 9
      individual: 1260
  params:
    seed: 4
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: net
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
        solver_iterations: 4
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
        refine: restart
        prediction_distance: 0.02
        stabilization_iterations: 1
        ccd: true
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
