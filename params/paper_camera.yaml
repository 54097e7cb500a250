# The paper's protocol (Table 1): phase 1 (mu + lambda) = (100 + 50) for 300 generations with
# NSGA-II survivors, phase 2 100 + 50 for 200 generations per task with tournament survivors,
# tournament size 2, 50 s evaluations. One run per seed; the paper made 30.
# Issue 21's candidate "camera": the "upright + net" candidate (params/paper_upright_net.yaml)
# with o(t) of Eq. 5 read as the camera's yaw (the core's forward axis, the paper's "forward
# orientation"), counted while the camera looks within 60 degrees of level. The turn about the
# world vertical that the other presets add up also grows when a tilted core wobbles in a cone
# without turning its camera: the upright + net seed-1 rotate brain scored 11.32 rad that way
# while its camera turned 1.64 rad (docs/RESULTS.md). Everything else is params/paper_literal.yaml.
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
evolve: { population: 100, offspring: 50, generations: 300, tournament: 2 }
learn: { population: 100, offspring: 50, generations: 200, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 1.0, output_scale: 2.0 }
# neat: MultiNEAT's parameters as Revolve2 sets them (the defaults); see docs/DECISIONS.md.
