# Issue 21's candidates on the quick preset's budget (params/quick_legacy.yaml: minutes on a 2-core
# machine), with today's default physics instead of the legacy one the committed quick results
# were made with. "camera": Eq. 5's o(t) is the camera's yaw and only upright
# turns count, as params/paper_camera.yaml reads it.
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2
  rotation: net
  heading: camera      # o(t) is the camera's yaw, not the turn about the vertical
  upright: 0.0         # only turns made with the core not on its back count
  target: [5.0, 0.0]
evolve: { population: 30, offspring: 15, generations: 30, tournament: 2 }
learn: { population: 30, offspring: 15, generations: 40, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 3.0 }
