# The paper preset (params/paper.yaml) with a third task inside phase 2 (issue 43): phase 2
# learns rotate, follow, then right (on its back in 5 poses turned by up to 1.2 rad, the wide
# poses of the committed three-brain robots), 200 generations each, and exports one
# three-brain robot. Phase 1 and the first two brains are params/paper.yaml's bit for bit.
# Seed 12: 1 h 02 min on 2 cores, 6,703 CPU-s (docs/RESULTS.md, Three brains). The presets
# keep two tasks and add the third with `trainer extend` (docs/DECISIONS.md, Three brains).
# Below, params/paper.yaml's own comment:
# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# Where the paper is silent or ambiguous it reads as the quick preset (params/quick.yaml) does,
# issue 21's "chase + alone, 3 rad/s" (until 2026-12-18 params/paper_chase_alone_w3.yaml; the
# literal reading is params/paper_literal.yaml): Eq. 5 is the net turn of the camera's yaw,
# counted while the core is upright; phase 2's follow brain is learned in the Fig. 3 tree beside
# the rotate brain learned first, towards a target behind, and alone from rest towards a target
# ahead, the lower Eq. 6 counting; CPG weights up to 3 rad/s (1 is Revolve2's raw sine output).
# docs/DECISIONS.md says why, docs/RESULTS.md what its seeds gave.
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
  righting: { duration: 10.0, poses: 5, spread: 1.2 }  # the third task: on its back in 5 poses turned by up to 1.2 rad (the wide poses)
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2, tasks: [rotate, follow, right] }
body: { max_modules: 10 }
brain: { weight_scale: 3.0, output_scale: 2.0 }  # CPG weights up to 3 rad/s
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
