# The quick preset until 2026-12-18 (then params/quick.yaml, the main job's default): minutes on
# a 2-core machine, small populations, few generations, the paper's 50 s evaluations. Rotation
# is the net turn, so a brain cannot score by wobbling. CPG weights up to 3 rad/s (Revolve2's
# 1 rad/s gives gaits too slow to cover a metre with this small a budget). Its five seeds reach
# the one target in 30, 30, 22, 1 and 0 of 30 trials (docs/RESULTS.md), which is why the
# default is now the "chase + alone" reading (docs/DECISIONS.md, Fitness).
seed: 1
evaluation:
  duration: 50.0
  sample_period: 0.2
  rotation: net
  target: [5.0, 0.0]
  # The physics every documented result of this preset was made with (PhysicsConfig::legacy);
  # kept until those results are redone with today's default (docs/RESULTS.md, Physics).
  physics: { solver_iterations: 4, pgs_iterations: 1, prediction_distance: 0.02, ccd: true, refine: restart, colliders: boxes }
evolve: { population: 30, offspring: 15, generations: 30, tournament: 2 }
learn: { population: 30, offspring: 15, generations: 40, tournament: 2 }
body: { max_modules: 10 }
brain: { weight_scale: 3.0 }
