# Seconds: for tests and CI. Proves the pipeline, finds nothing.
seed: 7
evaluation:
  duration: 5.0
  sample_period: 0.2
  rotation: net
  # The physics the tests' known values were made with (PhysicsConfig::legacy).
  physics: { solver_iterations: 4, pgs_iterations: 1, prediction_distance: 0.02, ccd: true, refine: restart, colliders: boxes }
evolve: { population: 6, offspring: 4, generations: 3, tournament: 2 }
learn: { population: 6, offspring: 4, generations: 3, tournament: 2 }
body: { max_modules: 8 }
