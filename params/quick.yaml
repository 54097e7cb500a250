# The quick preset, built in: the default of `trainer run`, `trainer sweep` and the main job
# (`cargo run --release`). Minutes on a 2-core machine: (30 + 15) x 30 generations of phase 1,
# (30 + 15) x 40 per task of phase 2, the paper's 50 s evaluations, CPG weights up to 3 rad/s,
# today's default physics. The readings of Eqs. 5 and 6 are issue 21's "chase + alone" (until
# 2026-12-18 params/quick_chase_alone.yaml; the earlier preset is params/quick_legacy.yaml):
# rotation is the net turn of the camera's yaw, counted while the core is upright, so wagging or
# rolling over scores nothing; phase 2's follow brain is learned as the chase runs it, in the
# Fig. 3 tree beside the rotate brain learned first, towards a target behind the robot, and
# also alone from rest towards a target ahead, the lower Eq. 6 counting (two simulations per
# follow evaluation), so that it must both take over from a turning body and walk from a
# standstill. Seven seeds of seven reach the one target in at least 28 of 30 trials
# (docs/RESULTS.md; results/quick-chase-alone/).
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2
  rotation: net
  heading: camera      # o(t) is the camera's yaw, not the turn about the vertical
  upright: 0.0         # only turns made with the core not on its back count
  target: [5.0, 0.0]
  chase_target: [-5.0, 0.0]  # phase 2's follow task: Fig. 3 tree, learned rotate brain, target behind
  follow_alone: true   # ...and alone from rest towards `target`; it scores the lower of the two
evolve: { population: 30, offspring: 15, generations: 30, tournament: 2 }
learn: { population: 30, offspring: 15, generations: 40, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 3.0 }
