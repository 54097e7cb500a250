seed: 8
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
  righting:
    duration: 10.0
    poses: 5
    spread: 1.2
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
