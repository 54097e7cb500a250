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
        rotation: 1
    back:
      type: hinge
      attachment:
        type: hinge
    right:
      type: hinge
      attachment:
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
        - w_yx: 0.06537530519057053
          w_xy: -0.32472809475741926
          w_out: 1.96089514965146
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.2809992593401346
          w_xy: 0.019531654666480817
          w_out: 1.9768846853424766
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.5932518106286374
          w_xy: 0.3614196562760382
          w_out: 1.7528191918139582
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4038112828557298
          w_xy: -0.6295557959423036
          w_out: 1.7067922096044994
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4038112828557298
          w_xy: -0.6295557959423036
          w_out: 1.7067922096044994
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.693212063868376
          w_xy: -0.8579359247873394
          w_out: 1.2454318322440914
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.8984354300418617
          w_xy: -0.9821360602213614
          w_out: 0.6328374567162584
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.4038112828557298
          w_xy: -0.6295557959423036
          w_out: 1.7067922096044994
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: -0.9977615832318666
        - from: 1
          to: 0
          weight: 0.9592855003005207
        - from: 0
          to: 2
          weight: -0.0683679259577813
        - from: 2
          to: 0
          weight: 0.5956636545971782
        - from: 0
          to: 3
          weight: 0.9979576656419975
        - from: 3
          to: 0
          weight: -0.9142356963313762
        - from: 0
          to: 5
          weight: -0.062382096306616015
        - from: 5
          to: 0
          weight: -0.6953706647726704
        - from: 0
          to: 7
          weight: 0.9979576656419975
        - from: 7
          to: 0
          weight: -0.9142356963313762
        - from: 1
          to: 2
          weight: -0.9601283110813773
        - from: 2
          to: 1
          weight: 0.8041263640639139
        - from: 3
          to: 4
          weight: 0.4038112828557298
        - from: 4
          to: 3
          weight: 0.4038112828557298
        - from: 3
          to: 5
          weight: 0.9154468614548057
        - from: 5
          to: 3
          weight: -0.7196932800280339
        - from: 3
          to: 7
          weight: 0.4038112828557298
        - from: 7
          to: 3
          weight: 0.4038112828557298
        - from: 5
          to: 6
          weight: 0.7217724549063593
        - from: 6
          to: 5
          weight: -0.4377578090628801
        - from: 5
          to: 7
          weight: -0.7196932800280339
        - from: 7
          to: 5
          weight: 0.9154468614548057
      steering: 1.0
    rotate:
      weights:
        oscillators:
        - w_yx: 0.774758898748752
          w_xy: -0.9953845689836922
          w_out: 0.5798991409799706
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.3496200737756082
          w_xy: 0.907688494435775
          w_out: -1.4668438056381152
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.1711557023477192
          w_xy: -0.5716984381822952
          w_out: 1.9525401441638208
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.7288690801459928
          w_xy: 0.0360838233237386
          w_out: 1.8209375857623564
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.09262056550537323
          w_xy: -0.7664723060678517
          w_out: 1.7711721627130679
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: 0.9309196091637147
          w_xy: -0.40442106187994814
          w_out: -1.3838646018477065
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.6192244558718862
          w_xy: -0.11258319074533624
          w_out: 1.9235052076396726
          bias_x: 0.0
          bias_y: 0.0
        - w_yx: -0.4847519988320878
          w_xy: 0.9599031766927419
          w_out: -1.2489016331762177
          bias_x: 0.0
          bias_y: 0.0
        couplings:
        - from: 0
          to: 1
          weight: 0.774758898748752
        - from: 1
          to: 0
          weight: -0.3496200737756082
        - from: 0
          to: 2
          weight: 0.774758898748752
        - from: 2
          to: 0
          weight: -0.1711557023477192
        - from: 0
          to: 3
          weight: 0.774758898748752
        - from: 3
          to: 0
          weight: -0.7288690801459928
        - from: 0
          to: 5
          weight: 0.774758898748752
        - from: 5
          to: 0
          weight: 0.9309196091637147
        - from: 0
          to: 7
          weight: 0.774758898748752
        - from: 7
          to: 0
          weight: -0.4847519988320878
        - from: 1
          to: 2
          weight: -0.3496200737756082
        - from: 2
          to: 1
          weight: -0.1711557023477192
        - from: 3
          to: 4
          weight: -0.7288690801459928
        - from: 4
          to: 3
          weight: 0.09262056550537323
        - from: 3
          to: 5
          weight: -0.7288690801459928
        - from: 5
          to: 3
          weight: 0.9309196091637147
        - from: 3
          to: 7
          weight: -0.7288690801459928
        - from: 7
          to: 3
          weight: -0.4847519988320878
        - from: 5
          to: 6
          weight: 0.9309196091637147
        - from: 6
          to: 5
          weight: -0.6192244558718862
        - from: 5
          to: 7
          weight: 0.9309196091637147
        - from: 7
          to: 5
          weight: -0.4847519988320878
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
  body_individual: 5115
  body_phase1_objectives:
    follow: 0.6030475416933935
    rotation: 5.754372185944649
  evolve_generations: 300
  learn_generations: 200
  run: runs/paper-upright-net/seed-01
  seed: 1
  tool: multibrain trainer 0.1.0
  brains:
    rotate:
      fitness: 11.318743642884384
      generation: 97
      individual: 20034
    follow:
      fitness: 0.7639147852355916
      generation: 125
      individual: 31531
  params:
    seed: 1
    evaluation:
      duration: 50.0
      sample_period: 0.2
      rotation: net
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
