# Issue 21's candidates on the quick preset's budget (params/quick_legacy.yaml: minutes on a 2-core
# machine), with today's default physics instead of the legacy one the committed quick results
# were made with. "sight": the camera candidate (params/quick_camera.yaml) with phase
# 2's positive follow objective scaled by the share of samples with the target within 0.8 rad of the
# camera, as params/paper_sight.yaml reads it.
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2
  rotation: net
  heading: camera      # o(t) is the camera's yaw, not the turn about the vertical
  upright: 0.0         # only turns made with the core not on its back count
  target: [5.0, 0.0]
  sight: 0.8           # rad; Eq. 6 times the share of samples with the target in the camera's cone
evolve: { population: 30, offspring: 15, generations: 30, tournament: 2 }
learn: { population: 30, offspring: 15, generations: 40, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 3.0 }
