# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# The paper's literal reading, where it is silent Revolve2's: Eq. 5 as printed (the sum of
# |o(t) - o(t-1)| over the turn about the vertical), CPG weights up to 1 rad/s, phase 2's follow
# brain learned alone with the target ahead. The paper preset until 2026-12-18 (then
# params/paper.yaml); its seeds' robots search too slowly or roll over (docs/RESULTS.md,
# History), which is why params/paper.yaml now reads Eqs. 5 and 6 as the quick preset does.
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2   # s between yaw/position samples for Eqs. 5 and 6
  rotation: sum        # Eq. 5 as printed (sum of |yaw change|)
  target: [5.0, 0.0]   # m; the robot starts at the origin facing +x
  steering: 1.0        # Fig. 2 exponent p for brains that see the target
  follow: { p1: 0.01, epsilon: 1.0e-6, penalise_retreat: true }
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 1.0, output_scale: 2.0 }
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
