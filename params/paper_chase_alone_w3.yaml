# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# Issue 21's candidate "chase + alone, 3 rad/s": "chase + alone" (params/paper_chase_alone.yaml)
# with CPG weights up to 3 rad/s instead of 1 (brain.weight_scale, where the paper is silent:
# 1 is Revolve2's raw sine output). That is the reading of params/quick.yaml ("chase + alone"), which
# passed seven quick-budget seeds, on Table 1's sizes and budgets: the quick budget's follow
# brains walk 0.8-2.8 m in 50 s, the paper preset's at 1 rad/s 0.04-1.3 m (docs/RESULTS.md).
# Unlike the follow-only candidates it changes phase 1, so it cannot be forked from them.
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2   # s between yaw/position samples for Eqs. 5 and 6
  rotation: net        # |sum of yaw changes|: the net turn, so wagging scores nothing
  heading: camera      # o(t) is the camera's yaw, not the turn about the vertical
  upright: 0.0         # ...and only turns made with the core not on its back count
  target: [5.0, 0.0]   # m; the robot starts at the origin facing +x
  steering: 1.0        # Fig. 2 exponent p for brains that see the target
  follow: { p1: 0.01, epsilon: 1.0e-6, penalise_retreat: true }
  chase_target: [-5.0, 0.0]  # phase 2's follow task: Fig. 3 tree, learned rotate brain, target behind
  follow_alone: true   # ...and alone from rest towards `target`; it scores the lower of the two
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 3.0, output_scale: 2.0 }  # CPG weights up to 3 rad/s
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
