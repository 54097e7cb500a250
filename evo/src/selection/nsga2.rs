//! NSGA-II (Deb et al. 2002): fast non-dominated sorting, crowding distance, survivors.

use std::cmp::Ordering;

/// True when `a` is at least as good as `b` in every objective and better in one (maximising).
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut better = false;
    for (x, y) in a.iter().zip(b) {
        if x < y {
            return false;
        }
        better |= x > y;
    }
    better
}

/// The non-dominated fronts of `points` (maximising), best first; each front lists point
/// indices in increasing order. Equal points share a front.
pub fn non_dominated_fronts(points: &[Vec<f64>]) -> Vec<Vec<usize>> {
    let n = points.len();
    let mut dominated_by_me: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut count = vec![0usize; n];
    for i in 0..n {
        for j in i + 1..n {
            if dominates(&points[i], &points[j]) {
                dominated_by_me[i].push(j);
                count[j] += 1;
            } else if dominates(&points[j], &points[i]) {
                dominated_by_me[j].push(i);
                count[i] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| count[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &i in &current {
            for &j in &dominated_by_me[i] {
                count[j] -= 1;
                if count[j] == 0 {
                    next.push(j);
                }
            }
        }
        next.sort_unstable();
        fronts.push(current);
        current = next;
    }
    fronts
}

/// Crowding distance of each member of `front` (indices into `points`), in `front`'s order.
///
/// pymoo's definition ("cd"): per objective, sort the front (stable, best first); a member's
/// share is the normalised gap to its neighbours on both sides, infinite at the ends; an
/// objective with no spread adds nothing, not even at the ends; the distance is the mean over
/// objectives. Fronts of one or two points are infinite everywhere.
#[expect(
    clippy::needless_range_loop,
    reason = "k indexes one objective across all points"
)]
pub fn crowding_distance(points: &[Vec<f64>], front: &[usize]) -> Vec<f64> {
    let n = front.len();
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let m = points[front[0]].len();
    let mut cd = vec![0.0; n];
    for k in 0..m {
        let v = |i: usize| points[front[i]][k];
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| v(b).total_cmp(&v(a)));
        let (hi, lo) = (v(order[0]), v(order[n - 1]));
        let range = hi - lo;
        if range == 0.0 {
            continue;
        }
        for (pos, &i) in order.iter().enumerate() {
            let prev = if pos == 0 {
                f64::INFINITY
            } else {
                v(order[pos - 1]) - v(i)
            };
            let next = if pos == n - 1 {
                f64::INFINITY
            } else {
                v(i) - v(order[pos + 1])
            };
            cd[i] += prev / range + next / range;
        }
    }
    cd.iter_mut().for_each(|c| *c /= m as f64);
    cd
}

/// Front rank (0 = non-dominated) and crowding distance of every point.
#[derive(Debug, Clone, PartialEq)]
pub struct Ranking {
    /// Front index per point.
    pub rank: Vec<usize>,
    /// Crowding distance within its front per point.
    pub crowding: Vec<f64>,
    /// The fronts, best first.
    pub fronts: Vec<Vec<usize>>,
}

impl Ranking {
    /// Ranks `points` (maximising).
    pub fn of(points: &[Vec<f64>]) -> Self {
        let fronts = non_dominated_fronts(points);
        let mut rank = vec![0; points.len()];
        let mut crowding = vec![0.0; points.len()];
        for (r, front) in fronts.iter().enumerate() {
            for (&i, c) in front.iter().zip(crowding_distance(points, front)) {
                rank[i] = r;
                crowding[i] = c;
            }
        }
        Ranking {
            rank,
            crowding,
            fronts,
        }
    }

    /// NSGA-II's crowded comparison: lower rank first, then larger crowding distance.
    pub fn compare(&self, a: usize, b: usize) -> Ordering {
        self.rank[a]
            .cmp(&self.rank[b])
            .then(self.crowding[b].total_cmp(&self.crowding[a]))
    }
}

/// NSGA-II survivor selection: the indices of the `mu` best points, whole fronts first, the
/// last front cut by crowding distance (largest first; equal distances by index). Sorted.
pub fn nsga2_survivors(points: &[Vec<f64>], mu: usize) -> Vec<usize> {
    let ranking = Ranking::of(points);
    let mut chosen = Vec::with_capacity(mu);
    for front in &ranking.fronts {
        if chosen.len() + front.len() <= mu {
            chosen.extend_from_slice(front);
        } else {
            let mut rest = front.clone();
            rest.sort_by(|&a, &b| {
                ranking.crowding[b]
                    .total_cmp(&ranking.crowding[a])
                    .then(a.cmp(&b))
            });
            chosen.extend_from_slice(&rest[..mu - chosen.len()]);
        }
        if chosen.len() == mu {
            break;
        }
    }
    chosen.sort_unstable();
    chosen
}
