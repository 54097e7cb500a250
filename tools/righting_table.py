"""The two-brain and three-brain chases of the committed seeds side by side, as RESULTS shows them.

    python3 tools/righting_table.py results/paper-chase-alone-w3 results/paper-chase-alone-w3-right

Each seed directory of the second holds `chase_one.json`, `chase_two.json` (`trainer chase
ROBOT --json`, 30 trials of 300 s / 400 s), `righting.json` (`trainer righting ROBOT --json`)
and `extend.time` (`/usr/bin/time -f "%e %U %S %M"` over `trainer extend`).
"""
import json
import statistics
import sys
from pathlib import Path


def chase(d, n):
    c = json.loads((d / f'chase_{n}.json').read_text())
    return c['successes'], c['mae']['mean']


def main(base, right):
    base, right = Path(base), Path(right)
    print('| seed | one target: two brains | three brains | two targets: two brains | three brains '
          '| righting alone (30 poses, 10 s) | hinges (vertical axis) | learning the third brain (wall, CPU) |')
    print('|---|---|---|---|---|---|---|---|')
    maes = {k: [] for k in ('b1', 'r1', 'b2', 'r2')}
    for d in sorted(p for p in right.iterdir() if p.is_dir()):
        b = base / d.name
        (b1, m1), (b2, m2) = chase(b, 'one'), chase(b, 'two')
        (r1, n1), (r2, n2) = chase(d, 'one'), chase(d, 'two')
        for k, v in (('b1', m1), ('r1', n1), ('b2', m2), ('r2', n2)):
            maes[k].append(v)
        r = json.loads((d / 'righting.json').read_text())
        wall, user, sys_, _ = (d / 'extend.time').read_text().split()
        at = f" at {r['time']['mean']:.1f} s" if r['upright'] else ''
        print(f"| {d.name[-2:]} | {b1} of 30, MAE {m1:.3f} m | {r1} of 30, MAE {n1:.3f} m "
              f"| {b2} of 30, MAE {m2:.3f} m | {r2} of 30, MAE {n2:.3f} m "
              f"| {r['upright']} of 30{at} | {r['hinges']} ({r['in_plane_hinges']}) "
              f"| {float(wall) / 60:.1f} min, {float(user) + float(sys_):.0f} CPU-s |")
    med = {k: statistics.median(v) for k, v in maes.items()}
    print(f"\nmedian MAE: one target {med['b1']:.3f} -> {med['r1']:.3f} m, "
          f"two targets {med['b2']:.3f} -> {med['r2']:.3f} m")


if __name__ == '__main__':
    main(*sys.argv[1:3])
