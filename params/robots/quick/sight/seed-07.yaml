format: 3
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
      attachment:
        type: hinge
        attachment:
          type: brick
    back:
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
        - w_yx: -2.5904925080940524
          w_xy: 1.049370179085718
          w_out: -0.6715131888489709
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.926261911003427
          w_xy: 2.594568990173093
          w_out: 1.9698615207590018
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.944086061228076
          w_xy: -1.9200441577934089
          w_out: 0.01047577790388689
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.726501694629402
          w_xy: 0.768430614698064
          w_out: -0.8531902563008876
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.4398163098725192
          w_xy: 2.838807542694538
          w_out: 1.864324650315955
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9451810911893492
          w_xy: -0.06052561081212086
          w_out: 1.2569308509112496
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.8749213966284928
          w_xy: -0.35464786796906617
          w_out: 1.098158713390874
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6532541213378152
          w_xy: 2.9965123000090768
          w_out: 1.5903126195891328
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.4114199583612346
        - from: 1
          to: 0
          weight: -1.3920370636401032
        - from: 0
          to: 2
          weight: 2.904132577738675
        - from: 2
          to: 0
          weight: 0.2311456323879086
        - from: 0
          to: 3
          weight: -0.7272421426506255
        - from: 3
          to: 0
          weight: 1.9648024725081399
        - from: 0
          to: 5
          weight: 0.7713734032091557
        - from: 5
          to: 0
          weight: -2.4917265824680994
        - from: 0
          to: 6
          weight: -2.9991550951616217
        - from: 6
          to: 0
          weight: 2.1015448667117202
        - from: 1
          to: 2
          weight: 2.860495041049262
        - from: 2
          to: 1
          weight: 2.853378185470855
        - from: 3
          to: 4
          weight: -2.910759291529741
        - from: 4
          to: 3
          weight: 2.7685589157194705
        - from: 3
          to: 5
          weight: -2.991660018528396
        - from: 5
          to: 3
          weight: 2.3015442426138373
        - from: 3
          to: 6
          weight: 0.6230225365900679
        - from: 6
          to: 3
          weight: 1.4668828074386209
        - from: 5
          to: 6
          weight: -1.3726596939139362
        - from: 6
          to: 5
          weight: 0.017998078721838062
        - from: 6
          to: 7
          weight: 1.7091947258574205
        - from: 7
          to: 6
          weight: -1.3192719906472152
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -2.209014608001432
          w_xy: 2.7364094720560743
          w_out: -1.1006306631622675
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.5502515430214796
          w_xy: -1.9218941078599063
          w_out: -1.311331428690537
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8338557004975957
          w_xy: -1.7000764840671982
          w_out: 1.807733105581351
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.999223724899416
          w_xy: -2.8677109989570315
          w_out: -0.2744564815353368
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.2360453019792739
          w_xy: 2.0349929833002784
          w_out: -1.6673395519323642
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9418729233708327
          w_xy: -2.9770947455130594
          w_out: 0.073505109936312
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -1.8232372985004253
          w_xy: 2.4814936242153998
          w_out: -1.373728008521842
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.93669044703183
          w_xy: -2.593518735421889
          w_out: -0.7161717609912995
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.5502515430214796
        - from: 1
          to: 0
          weight: -2.209014608001432
        - from: 0
          to: 2
          weight: 0.8338557004975957
        - from: 2
          to: 0
          weight: -2.209014608001432
        - from: 0
          to: 3
          weight: 1.869239269085445
        - from: 3
          to: 0
          weight: 0.27928318808516855
        - from: 0
          to: 5
          weight: 2.9418729233708327
        - from: 5
          to: 0
          weight: -2.209014608001432
        - from: 0
          to: 6
          weight: 0.793405801228543
        - from: 6
          to: 0
          weight: -2.9527491507234376
        - from: 1
          to: 2
          weight: 0.8338557004975957
        - from: 2
          to: 1
          weight: 2.5502515430214796
        - from: 3
          to: 4
          weight: -2.9242081406869174
        - from: 4
          to: 3
          weight: 1.7605794355134292
        - from: 3
          to: 5
          weight: 1.3123247387243575
        - from: 5
          to: 3
          weight: 1.869239269085445
        - from: 3
          to: 6
          weight: 2.783458836402939
        - from: 6
          to: 3
          weight: -0.7369717941853694
        - from: 5
          to: 6
          weight: 0.793405801228543
        - from: 6
          to: 5
          weight: 2.248085001686902
        - from: 6
          to: 7
          weight: 2.265148251175663
        - from: 7
          to: 6
          weight: -2.9999837214005747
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
  body_individual: 451
  body_phase1_objectives:
    follow: 0.16721560711482555
    rotation: 13.10242124148381
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-sight/seed-07
  seed: 7
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 41.599018708890014
      generation: 29
      individual: 936
    follow:
      fitness: 0.15800462807404597
      generation: 17
      individual: 1386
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
      sight: 0.8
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
