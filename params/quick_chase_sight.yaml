# Issue 21's candidates on the quick preset's budget (params/quick.yaml: minutes on a 2-core
# machine), with today's default physics instead of the legacy one the committed quick results
# were made with. "chase + sight": the chase candidate (params/quick_chase.yaml: phase 2's
# follow brain learned in the Fig. 3 tree beside the learned rotate brain, towards a target
# behind the robot) with the sight candidate's share (params/quick_sight.yaml: Eq. 6 times the
# share of samples with the target within 0.8 rad of the camera).
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2
  rotation: net
  heading: camera      # o(t) is the camera's yaw, not the turn about the vertical
  upright: 0.0         # only turns made with the core not on its back count
  target: [5.0, 0.0]
  sight: 0.8           # rad; Eq. 6 times the share of samples with the target in the camera's cone
  chase_target: [-5.0, 0.0]  # phase 2's follow task: Fig. 3 tree, learned rotate brain, target behind
evolve: { population: 30, offspring: 15, generations: 30, tournament: 2 }
learn: { population: 30, offspring: 15, generations: 40, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 3.0 }
