# The quick preset with one more task declared only in YAML, the worked example of
# docs/guide/tasks.md: `side`, getting up from lying on its side. The three-brain robots'
# righting brain takes over above 1.75 rad of tilt (past lying on its side), so a robot on its
# side (about 1.57 rad) is in no brain's hands; this task learns one for it:
#   trainer extend params/robots/quick/chase_alone_right/seed-01.yaml \
#     --params params/quick_side.yaml --task side --out runs/side-01
# Everything else is the quick preset (params/quick.yaml), so the file also runs the protocol.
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
tasks:
  side:
    measure: righting          # upright at the end, shaped by upright on the way (docs/DECISIONS.md)
    duration: 10.0             # simulated seconds per pose
    runs:
      - lying: { roll: 1.5708, spread: 0.35, poses: 3 }   # on its side, turned by up to 0.35 rad
    edges:
      # From the search or the walk to `side` once the core has lain between 1.2 and 1.75 rad
      # (69 and 100 degrees) for a second; back to the search after a second below 0.6 rad.
      # The righting brain's own edge (from any state above 1.75 rad) comes first.
      - from: rotate
        to: side
        when: { held_for: { seconds: 1.0, when: { all: [ { tilt_above: 1.2 }, { tilt_below: 1.75 } ] } } }
      - from: follow
        to: side
        when: { held_for: { seconds: 1.0, when: { all: [ { tilt_above: 1.2 }, { tilt_below: 1.75 } ] } } }
      - from: side
        to: rotate
        when: { held_for: { seconds: 1.0, when: { tilt_below: 0.6 } } }
