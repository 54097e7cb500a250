# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# Issue 21's candidate "sight": the "camera" candidate (params/paper_camera.yaml) with phase 2's
# positive follow objective (Eq. 6) scaled by the share of samples at which the camera sees the
# target within 0.8 rad of where it looks (the decision tree's exit from the follow brain). The camera
# candidate's seed-1 follow brain walked to the target while its camera yawed 1.37 rad in 5 s
# windows, so in the chase the target left the tree's cone within seconds (docs/RESULTS.md);
# Eq. 6 with the target dead ahead rewards the path, not where the camera looks.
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
  sight: 0.8           # rad; Eq. 6 times the share of samples with the target in the camera's cone
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 1.0, output_scale: 2.0 }
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
