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
          attachment:
            type: hinge
            rotation: 1
            attachment:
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
    right:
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
        - w_yx: 0.4187146221120138
          w_xy: -0.954526209008008
          w_out: 1.3198942288707876
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5609930179035187
          w_xy: -0.9903308666183869
          w_out: 1.0576115982063514
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6882980588500369
          w_xy: -0.9997027968924503
          w_out: 0.7671004633667686
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7972318710194268
          w_xy: -0.9823918554734996
          w_out: 0.456114800194073
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8848869233512752
          w_xy: -0.9388600853109024
          w_out: 0.13295506615882152
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9489236319993773
          w_xy: -0.8702693843621604
          w_out: -0.19375334552570622
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9876328057062801
          w_xy: -0.7784504936019295
          w_out: -0.5152903245856337
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5611587689358173
          w_xy: -0.9903586250813371
          w_out: 1.057271673500794
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.05880320143108948
          w_xy: -0.7012860513488208
          w_out: 1.872369770841948
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.5992628683608179
        - from: 1
          to: 0
          weight: 0.995064086448012
        - from: 0
          to: 2
          weight: -0.9893036497800086
        - from: 2
          to: 0
          weight: 0.23112463964161994
        - from: 0
          to: 7
          weight: -0.5163455921246481
        - from: 7
          to: 0
          weight: 0.9999999185418572
        - from: 0
          to: 8
          weight: -0.4025155995461491
        - from: 8
          to: 0
          weight: 0.04105940996323547
        - from: 1
          to: 2
          weight: -0.46091375357377196
        - from: 2
          to: 1
          weight: 0.965626496159591
        - from: 1
          to: 3
          weight: -0.9998527310204608
        - from: 3
          to: 1
          weight: 0.06962165098080669
        - from: 2
          to: 3
          weight: -0.31026247999875023
        - from: 3
          to: 2
          weight: 0.9104155580517048
        - from: 2
          to: 4
          weight: -0.9837149387054327
        - from: 4
          to: 2
          weight: -0.09373959554019436
        - from: 3
          to: 4
          weight: -0.15133005129372668
        - from: 4
          to: 3
          weight: 0.8309048964676714
        - from: 3
          to: 5
          weight: -0.9413210034911643
        - from: 5
          to: 3
          weight: -0.25459885686306544
        - from: 4
          to: 5
          weight: 0.01164149819251256
        - from: 5
          to: 4
          weight: 0.7292167149142413
        - from: 4
          to: 6
          weight: -0.8738024536052454
        - from: 6
          to: 4
          weight: -0.408662669926731
        - from: 5
          to: 6
          weight: 0.17430232672893467
        - from: 6
          to: 5
          weight: 0.6080651527431501
        - from: 7
          to: 8
          weight: -0.9998349334336804
        - from: 8
          to: 7
          weight: 0.8498383695005625
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.5868484643915145
          w_xy: -0.1939101693179583
          w_out: -1.833320636048179
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6626948217755073
          w_xy: 0.9153700787228451
          w_out: -1.1788995081113562
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.08815614127626495
          w_xy: -0.33701436877547103
          w_out: 1.9837055326232966
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7608207866007365
          w_xy: -0.4191984516653129
          w_out: -1.593897271465579
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9975750724185237
          w_xy: 0.9350629607590885
          w_out: 0.29166091914440967
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6633389999762076
          w_xy: -0.9157161909226964
          w_out: 1.1775088303456311
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.050575727356760955
          w_xy: 0.37223634740352385
          w_out: -1.9727018505113485
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.08223929040685286
          w_xy: 0.34259944270580917
          w_out: -1.9821575707254724
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.0822339030643108
          w_xy: 0.3426045212115933
          w_out: -1.982156129794902
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.5868484643915145
        - from: 1
          to: 0
          weight: -0.6626948217755073
        - from: 0
          to: 2
          weight: 0.5868484643915145
        - from: 2
          to: 0
          weight: -0.08815614127626495
        - from: 0
          to: 7
          weight: 0.9665952978633578
        - from: 7
          to: 0
          weight: -0.9003195228328424
        - from: 0
          to: 8
          weight: -0.5444005326010914
        - from: 8
          to: 0
          weight: 0.9594831846263178
        - from: 1
          to: 2
          weight: -0.6626948217755073
        - from: 2
          to: 1
          weight: -0.08815614127626495
        - from: 1
          to: 3
          weight: -0.6626948217755073
        - from: 3
          to: 1
          weight: 0.7608207866007365
        - from: 2
          to: 3
          weight: -0.08815614127626495
        - from: 3
          to: 2
          weight: 0.7608207866007365
        - from: 2
          to: 4
          weight: -0.08815614127626495
        - from: 4
          to: 2
          weight: -0.9975750724185237
        - from: 3
          to: 4
          weight: 0.7608207866007365
        - from: 4
          to: 3
          weight: -0.9975750724185237
        - from: 3
          to: 5
          weight: 0.7608207866007365
        - from: 5
          to: 3
          weight: 0.6633389999762076
        - from: 4
          to: 5
          weight: -0.9975750724185237
        - from: 5
          to: 4
          weight: 0.6633389999762076
        - from: 4
          to: 6
          weight: -0.9975750724185237
        - from: 6
          to: 4
          weight: 0.050575727356760955
        - from: 5
          to: 6
          weight: 0.6633389999762076
        - from: 6
          to: 5
          weight: 0.050575727356760955
        - from: 7
          to: 8
          weight: -0.7299536709796515
        - from: 8
          to: 7
          weight: 0.6080444268388343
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
  body_individual: 13742
  body_phase1_objectives:
    follow: 0.6052087333786965
    rotation: 34.26234612185005
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-sweep-1216/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 70.28547792253521
      generation: 117
      individual: 21023
    follow:
      fitness: 1.3651885051515593
      generation: 46
      individual: 27565
  params:
    seed: 1
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: sum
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
      weight_scale: 1.0
      output_scale: 2.0
