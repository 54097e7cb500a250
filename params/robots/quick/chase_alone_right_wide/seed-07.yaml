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
        - w_yx: -2.8000799130322824
          w_xy: 1.8166899963725611
          w_out: 1.2003634603843405
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9136103405177844
          w_xy: -2.1035205588488513
          w_out: -0.9888266668922855
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.9805282017053623
          w_xy: 2.3566985459807794
          w_out: 0.7614704112275762
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3905856613523304
          w_xy: 1.2304624482360542
          w_out: -1.9787135146600443
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.185155706577655
          w_xy: 2.939215243797029
          w_out: -0.9204340008965791
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.441163156752232
          w_xy: 1.1608912229709016
          w_out: 1.5627490404688342
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.697643169248103
          w_xy: -2.9849035311238454
          w_out: 0.3506410185531115
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5118114061318748
          w_xy: -1.9885784394811339
          w_out: 1.802598497606945
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.7377649358752847
        - from: 1
          to: 0
          weight: 1.5472199625302148
        - from: 0
          to: 2
          weight: -1.0602202807053611
        - from: 2
          to: 0
          weight: 0.3588990075390371
        - from: 0
          to: 3
          weight: 2.98529116212743
        - from: 3
          to: 0
          weight: 0.9881011723969708
        - from: 0
          to: 5
          weight: 1.0933923081330743
        - from: 5
          to: 0
          weight: -1.7292761441786269
        - from: 0
          to: 6
          weight: -2.232439529063212
        - from: 6
          to: 0
          weight: 2.3957688530119787
        - from: 1
          to: 2
          weight: 2.561025568191698
        - from: 2
          to: 1
          weight: -1.8592866156624424
        - from: 3
          to: 4
          weight: -2.9484375017353175
        - from: 4
          to: 3
          weight: 2.633143360941399
        - from: 3
          to: 5
          weight: 2.8267032607230433
        - from: 5
          to: 3
          weight: 0.44282116631117296
        - from: 3
          to: 6
          weight: -2.073366821214702
        - from: 6
          to: 3
          weight: -2.951719386635456
        - from: 5
          to: 6
          weight: 1.3968371456658553
        - from: 6
          to: 5
          weight: -1.819787196241522
        - from: 6
          to: 7
          weight: -2.0863871922607538
        - from: 7
          to: 6
          weight: 2.6502672288488416
      steering: 1.0
    right:
      weights:
        oscillators:
        - w_yx: 2.8269627224505136
          w_xy: -0.43016771140723975
          w_out: 1.546695398992698
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6816863989224615
          w_xy: 2.9022678589603155
          w_out: 1.4329815906259085
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.979432475580584
          w_xy: 1.079305004849636
          w_out: -1.2261868048531803
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.927535169119956
          w_xy: -0.7855643274948532
          w_out: 1.382252729271157
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.0386556779236971
          w_xy: 2.63551998342213
          w_out: 1.725694175949351
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.533070564490505
          w_xy: -0.24048926878032256
          w_out: -1.7898285890889156
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3204245674393946
          w_xy: -0.5998518931664044
          w_out: -1.8845074963000716
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.386107797351795
          w_xy: 2.721326420641359
          w_out: 0.2163226725313288
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -1.5230182706249509
        - from: 1
          to: 0
          weight: -1.352732486232182
        - from: 0
          to: 2
          weight: -0.49138154815741186
        - from: 2
          to: 0
          weight: -0.8691390082759651
        - from: 0
          to: 3
          weight: -2.1147857893365956
        - from: 3
          to: 0
          weight: -0.6569846372760964
        - from: 0
          to: 5
          weight: 1.4855904495238124
        - from: 5
          to: 0
          weight: 1.1368727870897604
        - from: 0
          to: 6
          weight: -2.9911023105717964
        - from: 6
          to: 0
          weight: 1.7432133826303655
        - from: 1
          to: 2
          weight: 2.398113195579577
        - from: 2
          to: 1
          weight: 2.5096300442196164
        - from: 3
          to: 4
          weight: 2.9325102780679235
        - from: 4
          to: 3
          weight: -1.222925071409354
        - from: 3
          to: 5
          weight: -2.997093676028759
        - from: 5
          to: 3
          weight: 2.025305060083175
        - from: 3
          to: 6
          weight: 1.3987453964817675
        - from: 6
          to: 3
          weight: -2.952056000026383
        - from: 5
          to: 6
          weight: -0.3722635015288095
        - from: 6
          to: 5
          weight: 2.7100477054466503
        - from: 6
          to: 7
          weight: -1.309081526559247
        - from: 7
          to: 6
          weight: -1.4035619007934832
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
  body_individual: 451
  body_phase1_objectives:
    follow: 0.16721560711482555
    rotation: 13.10242124148381
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-chase-alone/seed-07
  seed: 7
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 41.599018708890014
      generation: 29
      individual: 936
    follow:
      fitness: 0.6394008042279006
      generation: 38
      individual: 1695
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
    fitness: 0.6133801953749891
    generation: 12
    individual: 198
    learn_generations: 40
    righting:
      duration: 10.0
      poses: 5
      spread: 1.2
    run: /work/wide/quick/seed-07/run
    seed: 7
    task: right
    tool: multibrain trainer 0.1.0
