# params/paper_literal.yaml with the default physics of 2026-12-15 (PhysicsConfig::dec15), which the
# paper sweep's seed 1 (params/robots/paper/seed-01.yaml) was made with: this file repeats it.
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2   # s between yaw/position samples for Eqs. 5 and 6
  rotation: sum        # Eq. 5 as printed (sum of |yaw change|)
  target: [5.0, 0.0]   # m; the robot starts at the origin facing +x
  steering: 1.0        # Fig. 2 exponent p for brains that see the target
  follow: { p1: 0.01, epsilon: 1.0e-6, penalise_retreat: true }
  physics: { solver_iterations: 2, pgs_iterations: 1, colliders: boxes }
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 1.0, output_scale: 2.0 }
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
