body:
  core:
    front:
      type: hinge
      attachment:
        type: hinge
        attachment:
          type: hinge
          attachment:
            type: hinge
            attachment:
              type: hinge
              attachment:
                type: brick
                front:
                  type: brick
                left:
                  type: brick
                right:
                  type: brick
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
        - w_yx: -0.6248537957254948
          w_xy: -0.6248537957254948
          w_out: -1.2497075914509896
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.4820356993507777
          w_xy: -0.4820356993507777
          w_out: -0.9640713987015554
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9939449720019624
          w_xy: 0.9939449720019624
          w_out: 1.9878899440039248
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.27902062773118047
          w_xy: -0.27902062773118047
          w_out: -0.5580412554623609
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7803009372688475
          w_xy: -0.7803009372688475
          w_out: -1.560601874537695
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.9824361189452752
        - from: 1
          to: 0
          weight: 0.9998762568028962
        - from: 0
          to: 2
          weight: -0.29508587383765117
        - from: 2
          to: 0
          weight: -0.6491055211837664
        - from: 1
          to: 2
          weight: -0.5485046577472061
        - from: 2
          to: 1
          weight: -0.36826624933124896
        - from: 1
          to: 3
          weight: 0.9956479168489815
        - from: 3
          to: 1
          weight: 0.951249980864873
        - from: 2
          to: 3
          weight: -0.5624501519438637
        - from: 3
          to: 2
          weight: -0.7178975084826754
        - from: 2
          to: 4
          weight: -0.46727438554136685
        - from: 4
          to: 2
          weight: -0.07925956638807598
        - from: 3
          to: 4
          weight: 0.9791685866998454
        - from: 4
          to: 3
          weight: 0.9179550715672115
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: -0.9932567641353401
          w_xy: -0.558384922358745
          w_out: 1.817029147841298
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.30970654831671895
          w_xy: -0.9870102364490327
          w_out: 1.5185027670519495
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.7344330401726457
          w_xy: -0.26646578349650313
          w_out: -0.54800676793954
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9234768915396031
          w_xy: 0.7643230935130915
          w_out: -1.9764754938340234
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.03732244695171273
          w_xy: 0.9052154336054221
          w_out: -1.1037463203160738
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.44858953447653815
        - from: 1
          to: 0
          weight: -0.7876109024477336
        - from: 0
          to: 2
          weight: 0.68646746504216
        - from: 2
          to: 0
          weight: -0.12651115179971203
        - from: 1
          to: 2
          weight: 0.9994184627679437
        - from: 2
          to: 1
          weight: -0.8889077869058395
        - from: 1
          to: 3
          weight: -0.37379332434782486
        - from: 3
          to: 1
          weight: -0.9540779129046578
        - from: 2
          to: 3
          weight: 0.3866308047012455
        - from: 3
          to: 2
          weight: 0.04474503501012656
        - from: 2
          to: 4
          weight: -0.9988489136292988
        - from: 4
          to: 2
          weight: -0.6708178026917815
        - from: 3
          to: 4
          weight: -0.676308650542939
        - from: 4
          to: 3
          weight: 0.9263014960576357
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
provenance:
  body_individual: 8745
  body_phase1_objectives:
    follow: 0.6844326817688225
    rotation: 63.419929113226125
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 170.74228904631238
      generation: 190
      individual: 24652
    follow:
      fitness: 0.6501825078542255
      generation: 190
      individual: 34790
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
