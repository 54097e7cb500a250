# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# Issue 21's candidate "chase": the "camera" candidate (params/paper_camera.yaml) with phase 2's
# follow brain learned as the chase runs it: in the Fig. 3 tree beside the rotate brain phase 2
# learned first, towards a target behind the robot, so that every evaluation starts with a
# half turn and the switch to the follow brain on a turning body. The camera and sight
# candidates' follow brains, learned alone with the target dead ahead, lost the target in the
# chase (docs/RESULTS.md); on the quick budget this reading reached 30 of 30 on seeds the
# others failed. Everything else is params/paper_literal.yaml.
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
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 1.0, output_scale: 2.0 }
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
