# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# Issue 21's candidate "upright": Eq. 5 counts only the turns made while the core is not on its
# back (evaluation.upright: 0), since the paper preset's rotate brains learned to roll the robot
# over (docs/RESULTS.md). Everything else is params/paper_literal.yaml.
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2   # s between yaw/position samples for Eqs. 5 and 6
  rotation: sum        # Eq. 5 as printed (sum of |yaw change|)
  upright: 0.0         # ...but only turns made with the core not on its back count
  target: [5.0, 0.0]   # m; the robot starts at the origin facing +x
  steering: 1.0        # Fig. 2 exponent p for brains that see the target
  follow: { p1: 0.01, epsilon: 1.0e-6, penalise_retreat: true }
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 1.0, output_scale: 2.0 }
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
