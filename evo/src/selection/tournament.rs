//! Tournaments: parent selection for both phases, survivor selection for phase 2.

use super::nsga2::Ranking;
use rand::RngExt;

/// Binary tournament with replacement on NSGA-II's crowded comparison: two points drawn
/// uniformly, the better wins; on a complete tie the first drawn wins.
pub fn binary_tournament(ranking: &Ranking, rng: &mut impl RngExt) -> usize {
    tournament(ranking, 2, rng)
}

/// A `k`-way tournament with replacement on NSGA-II's crowded comparison (`k` at least 1):
/// `k` points drawn uniformly, the best wins; on a complete tie the first drawn of the best.
/// With one objective the comparison is by fitness (equal values share a front).
pub fn tournament(ranking: &Ranking, k: usize, rng: &mut impl RngExt) -> usize {
    let n = ranking.rank.len();
    let mut best = rng.random_range(0..n);
    for _ in 1..k.max(1) {
        let c = rng.random_range(0..n);
        if ranking.compare(c, best).is_lt() {
            best = c;
        }
    }
    best
}

/// Phase 2's survivor selection: `mu` rounds of a `k`-way tournament without replacement over
/// the pool; each round's winner (highest fitness; the first drawn on a tie) leaves the pool
/// and survives. Returns the survivors' indices, sorted. `mu` is capped at the pool size.
pub fn tournament_survivors(fitness: &[f64], mu: usize, k: usize, rng: &mut impl RngExt) -> Vec<usize> {
    let mut pool: Vec<usize> = (0..fitness.len()).collect();
    let mut chosen = Vec::with_capacity(mu);
    while chosen.len() < mu && !pool.is_empty() {
        let draws = k.clamp(1, pool.len());
        let mut best: Option<usize> = None;
        let mut picked = Vec::with_capacity(draws);
        while picked.len() < draws {
            let p = rng.random_range(0..pool.len());
            if !picked.contains(&p) {
                picked.push(p);
                if best.is_none_or(|b| fitness[pool[p]] > fitness[pool[b]]) {
                    best = Some(p);
                }
            }
        }
        chosen.push(pool.swap_remove(best.expect("at least one draw")));
    }
    chosen.sort_unstable();
    chosen
}
