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
        - w_yx: -0.7039539265645002
          w_xy: -0.2912957124711186
          w_out: 1.9413929119522293
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.52469555881515
          w_xy: -0.5004970329480316
          w_out: 1.9998014095875956
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.31813882460030424
          w_xy: -0.6836589650772301
          w_out: 1.9541661225558815
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.09503026318788782
          w_xy: -0.8312521323244785
          w_out: 1.806861320599265
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.13302244327441975
          w_xy: -0.9355976963622389
          w_out: 1.5655508392474742
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.3541543833158309
          w_xy: -0.9912668644395604
          w_out: 1.2427893529993435
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.5568607125841135
          w_xy: -0.9953633334994179
          w_out: 0.8553691925398229
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7305952170542507
          w_xy: -0.9476739763069189
          w_out: 0.42344668917125045
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8663190015211114
          w_xy: -0.8506799298323942
          w_out: -0.03050649981185465
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.870057952677536
        - from: 1
          to: 0
          weight: -0.6838060181290831
        - from: 0
          to: 2
          weight: 0.24740752021244197
        - from: 2
          to: 0
          weight: 0.7543813854150551
        - from: 1
          to: 2
          weight: 0.9591300595550039
        - from: 2
          to: 1
          weight: -0.8313641374730242
        - from: 1
          to: 3
          weight: 0.021410254006995443
        - from: 3
          to: 1
          weight: 0.586004730891395
        - from: 2
          to: 3
          weight: 0.9983014508385948
        - from: 3
          to: 2
          weight: -0.9356688263090758
        - from: 2
          to: 4
          weight: -0.20570092473341117
        - from: 4
          to: 2
          weight: 0.3871399740279488
        - from: 3
          to: 4
          weight: 0.985534154267523
        - from: 4
          to: 3
          weight: -0.9912934185027928
        - from: 3
          to: 5
          weight: -0.42211008945573836
        - from: 5
          to: 3
          weight: 0.1681334631379929
        - from: 4
          to: 5
          weight: 0.9214924147257316
        - from: 5
          to: 4
          weight: -0.9953439301492479
        - from: 4
          to: 6
          weight: -0.6165581079149518
        - from: 6
          to: 4
          weight: -0.05962053725276699
        - from: 5
          to: 6
          weight: 0.8095081355345445
        - from: 6
          to: 5
          weight: -0.9476096250425787
        - from: 5
          to: 7
          weight: -0.7789284217045421
        - from: 7
          to: 5
          weight: -0.2842726564717659
        - from: 6
          to: 7
          weight: 0.655407529324079
        - from: 7
          to: 6
          weight: -0.8505739786608698
        - from: 6
          to: 8
          weight: -0.9007733810312563
        - from: 8
          to: 6
          weight: -0.4941349055992207
        - from: 7
          to: 8
          weight: 0.46720799732865664
        - from: 8
          to: 7
          weight: -0.7092854702424931
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -0.6902146269974437
          w_xy: 0.8027036871288991
          w_out: -1.3247672581510057
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.03778060666138644
          w_xy: 0.20632629969322003
          w_out: -1.9849380497091293
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.6336068241989762
          w_xy: -0.49355887667489656
          w_out: -1.6493242563706918
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.987132491809315
          w_xy: -0.9458401939685469
          w_out: -0.4862933704783644
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8454430474224356
          w_xy: -0.9236215211655441
          w_out: 0.9206964853831829
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.27961988553510264
          w_xy: -0.43804930783761803
          w_out: 1.8658002044721658
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.42648028483982436
          w_xy: 0.2672792592128985
          w_out: 1.8748872643094947
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9186279374180252
          w_xy: 0.8385217442188001
          w_out: 0.9433989563201741
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.9499271824248969
          w_xy: 0.9891027243903237
          w_out: -0.4613646451972217
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.9630705026191279
        - from: 1
          to: 0
          weight: 0.47820313345827886
        - from: 0
          to: 2
          weight: -0.9654103460212162
        - from: 2
          to: 0
          weight: 0.9823417474579414
        - from: 1
          to: 2
          weight: -0.5431521851780401
        - from: 2
          to: 1
          weight: 0.9399908967758419
        - from: 1
          to: 3
          weight: -0.8959582208541876
        - from: 3
          to: 1
          weight: 0.6120069442187599
        - from: 2
          to: 3
          weight: 0.14924948424092566
        - from: 3
          to: 2
          weight: 0.9302130890219836
        - from: 2
          to: 4
          weight: -0.3770304129731884
        - from: 4
          to: 2
          weight: -0.06535360271655216
        - from: 3
          to: 4
          weight: 0.7667771112520413
        - from: 4
          to: 3
          weight: 0.4537749465272798
        - from: 3
          to: 5
          weight: 0.33104237771012146
        - from: 5
          to: 3
          weight: -0.7099281842852703
        - from: 4
          to: 5
          weight: 0.9996353892382909
        - from: 5
          to: 4
          weight: -0.25030863650414087
        - from: 4
          to: 6
          weight: 0.8730410197722439
        - from: 6
          to: 4
          weight: -0.9983528384552616
        - from: 5
          to: 6
          weight: 0.7310062221798798
        - from: 6
          to: 5
          weight: -0.8288197958854505
        - from: 5
          to: 7
          weight: 0.9770608596249125
        - from: 7
          to: 5
          weight: -0.7859334652929356
        - from: 6
          to: 7
          weight: 0.0956529008755142
        - from: 7
          to: 6
          weight: -0.9915366303402025
        - from: 6
          to: 8
          weight: 0.5909182268186263
        - from: 8
          to: 6
          weight: -0.17923456808817131
        - from: 7
          to: 8
          weight: -0.5876866455941322
        - from: 8
          to: 7
          weight: -0.6568289270378495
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
  body_individual: 1654
  body_phase1_objectives:
    follow: 1.389981059385202
    rotation: 56.72015603928477
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 84.53332698571062
      generation: 163
      individual: 23312
    follow:
      fitness: 2.1046835972815168
      generation: 18
      individual: 26183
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
        solver_iterations: 4
        friction: 1.0
        self_collision: true
        max_speed: 5.0
        max_penetration: 0.01
        refinements: 2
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
