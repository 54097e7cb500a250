format: 2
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
    back:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
    right:
      type: hinge
      attachment:
        type: hinge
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
        - w_yx: -2.9020568407904976
          w_xy: 2.872411968535434
          w_out: -0.5420562653669995
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.002046642957638
          w_xy: 2.0821621569660946
          w_out: 1.4649115687777494
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.0729207187141037
          w_xy: -0.9700796593836463
          w_out: 1.8804479934141063
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.3087721759633792
          w_xy: -2.3770688209806865
          w_out: -1.2488036385062686
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.758739332751534
          w_xy: -2.7139373585101954
          w_out: 0.819203760750922
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2117034496564692
          w_xy: -0.10247423710212063
          w_out: 1.9972553268828661
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.9047829930498335
          w_xy: -1.9880062755308692
          w_out: -1.5217370918354178
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.9991915209893265
          w_xy: -2.994659320736303
          w_out: 0.08287124740872054
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 1.7951497509178953
          w_xy: -1.706335349629998
          w_out: 1.6239706570062853
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 2.3053460456431267
        - from: 1
          to: 0
          weight: 0.8650132870341253
        - from: 0
          to: 2
          weight: -1.2730948515569238
        - from: 2
          to: 0
          weight: 2.8393392500742984
        - from: 0
          to: 3
          weight: -2.4415033802048254
        - from: 3
          to: 0
          weight: 2.9495184873346827
        - from: 0
          to: 6
          weight: -0.01582960448479575
        - from: 6
          to: 0
          weight: -1.7464605820511108
        - from: 1
          to: 2
          weight: 2.7608408207690984
        - from: 2
          to: 1
          weight: -2.1601881112739587
        - from: 3
          to: 4
          weight: -1.2779460892124748
        - from: 4
          to: 3
          weight: -1.9980517477713464
        - from: 3
          to: 5
          weight: 0.005682431486124292
        - from: 5
          to: 3
          weight: -2.1639038905568353
        - from: 3
          to: 6
          weight: 0.23315630577874985
        - from: 6
          to: 3
          weight: -2.9919847069660523
        - from: 4
          to: 5
          weight: -2.998228622219578
        - from: 5
          to: 4
          weight: 1.0779243242781649
        - from: 6
          to: 7
          weight: -1.946922195143435
        - from: 7
          to: 6
          weight: 0.4584851952118329
        - from: 6
          to: 8
          weight: -2.58904442595558
        - from: 8
          to: 6
          weight: -2.5159080085268735
        - from: 7
          to: 8
          weight: 0.5956047385462702
        - from: 8
          to: 7
          weight: -2.050766244581141
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.24887155660483878
          w_xy: 0.13717843087422163
          w_out: -1.9996519910209842
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2588636896956082
          w_xy: 0.1271600645434543
          w_out: -1.9995161087459017
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2688529303340017
          w_xy: 0.11714027737057892
          w_out: -1.9993578845768194
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2288790596916599
          w_xy: 0.15721045325966643
          w_out: -1.9998567240656033
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.2188789192584199
          w_xy: 0.16722388548352865
          w_out: -1.9999255725475245
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.20887633314865478
          w_xy: 0.17723544920615197
          w_out: -1.99997207456024
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 2.6502293905312015
          w_xy: -2.8088385979313775
          w_out: 0.8215599732126018
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -2.3419469827389503
          w_xy: 2.0817382635000348
          w_out: 1.347822562836735
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7917943226404642
          w_xy: 1.15689027477428
          w_out: -1.8911148070887716
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -2.515019569746098
        - from: 1
          to: 0
          weight: 2.75479787065015
        - from: 0
          to: 2
          weight: -2.6317146190979224
        - from: 2
          to: 0
          weight: 2.344914416903259
        - from: 0
          to: 3
          weight: 2.3573716283138686
        - from: 3
          to: 0
          weight: -2.6220277858053085
        - from: 0
          to: 6
          weight: 0.007390461176129177
        - from: 6
          to: 0
          weight: -2.5204723110132057
        - from: 1
          to: 2
          weight: -2.5095387265295286
        - from: 2
          to: 1
          weight: 2.7587532441969773
        - from: 3
          to: 4
          weight: 2.7427472416224674
        - from: 4
          to: 3
          weight: -2.5312932443056226
        - from: 3
          to: 5
          weight: 2.369723478232898
        - from: 5
          to: 3
          weight: -2.6122237623526208
        - from: 3
          to: 6
          weight: 2.4879388306663994
        - from: 6
          to: 3
          weight: 2.746794824651276
        - from: 4
          to: 5
          weight: 2.7386690120948023
        - from: 5
          to: 4
          weight: -2.536661315421604
        - from: 6
          to: 7
          weight: -2.3419469827389503
        - from: 7
          to: 6
          weight: 2.6502293905312015
        - from: 6
          to: 8
          weight: -0.7917943226404642
        - from: 8
          to: 6
          weight: 2.6502293905312015
        - from: 7
          to: 8
          weight: -0.7917943226404642
        - from: 8
          to: 7
          weight: -2.3419469827389503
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
  body_individual: 72
  body_phase1_objectives:
    follow: 0.5646391228027083
    rotation: 12.857976950175427
  evolve_generations: 30
  learn_generations: 40
  run: runs/quick-sweep/seed-03
  seed: 3
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 21.39872721471958
      generation: 19
      individual: 788
    follow:
      fitness: 0.5637007966314398
      generation: 19
      individual: 1415
  params:
    seed: 3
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
