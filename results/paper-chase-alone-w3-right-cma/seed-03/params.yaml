body:
  max_modules: 10
brain:
  output_scale: 2.0
  weight_scale: 3.0
evaluation:
  chase_target:
  - -5.0
  - 0.0
  duration: 50.0
  follow:
    epsilon: 1e-6
    p1: 0.01
    penalise_retreat: true
  follow_alone: true
  heading: camera
  physics:
    ccd: false
    colliders: compound
    control_period: 0.016666666666666666
    friction: 1.0
    max_penetration: 0.01
    max_speed: 5.0
    pgs_iterations: 2
    prediction_distance: 0.005
    refine: checkpoint
    refinements: 2
    self_collision: true
    solver_iterations: 1
    stabilization_iterations: 1
    steps_per_control: 1
  righting:
    duration: 10.0
    poses: 5
    spread: 1.2
  rotation: net
  sample_period: 0.2
  steering: 1.0
  target:
  - 5.0
  - 0.0
  upright: 0.0
evolve:
  generations: 300
  offspring: 50
  population: 100
  tournament: 2
learn:
  generations: 200
  offspring: 50
  population: 100
  search: cma
  tournament: 2
neat:
  activation: 0.03
  add_connection: 0.08
  add_node: 0.01
  hidden_activations:
  - tanh
  - step
  - gauss
  - sine
  - linear
  initial_mutations: 5
  max_weight: 8.0
  perturb_power: 0.2
  remove_connection: 0.02
  replace_power: 1.0
  replace_rate: 0.2
  slope_range:
  - 0.05
  - 6.0
  weights: 0.9
seed: 3
