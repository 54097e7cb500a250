//! NSGA-II ranks and crowding distances against pymoo 0.6.2 (tools/nsga2_fixtures.py), and
//! the properties every selection must keep.

use evo::selection::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::Value;

#[test]
fn ranks_and_crowding_equal_pymoo() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/nsga2_pymoo.json"
    ))
    .unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    let cases = fx["cases"].as_array().unwrap();
    assert!(cases.len() >= 5);
    let mut objectives_seen = std::collections::BTreeSet::new();
    for (c, case) in cases.iter().enumerate() {
        let points: Vec<Vec<f64>> = case["objectives"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                p.as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_f64().unwrap())
                    .collect()
            })
            .collect();
        objectives_seen.insert(points[0].len());
        let ranking = Ranking::of(&points);
        for (i, (r, cd)) in case["rank"]
            .as_array()
            .unwrap()
            .iter()
            .zip(case["crowding"].as_array().unwrap())
            .enumerate()
        {
            assert_eq!(
                ranking.rank[i],
                r.as_u64().unwrap() as usize,
                "case {c} point {i}: rank"
            );
            match cd.as_f64() {
                None => assert!(
                    ranking.crowding[i].is_infinite(),
                    "case {c} point {i}: {} not inf",
                    ranking.crowding[i]
                ),
                Some(v) => assert!(
                    (ranking.crowding[i] - v).abs() < 1e-12,
                    "case {c} point {i}: {} vs {v}",
                    ranking.crowding[i]
                ),
            }
        }
        let dup = points.iter().enumerate().any(|(i, p)| points[..i].contains(p));
        assert!(dup, "case {c} holds duplicate points");
    }
    assert_eq!(objectives_seen.into_iter().collect::<Vec<_>>(), vec![2, 3]);
}

fn random_points(rng: &mut ChaCha8Rng) -> Vec<Vec<f64>> {
    let n = rng.random_range(1..80);
    let m = rng.random_range(1..5);
    let levels = rng.random_range(2..12);
    (0..n)
        .map(|_| (0..m).map(|_| rng.random_range(0..levels) as f64).collect())
        .collect()
}

#[test]
fn fronts_partition_the_population_and_respect_dominance() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..500 {
        let points = random_points(&mut rng);
        let fronts = non_dominated_fronts(&points);
        let mut all: Vec<usize> = fronts.concat();
        all.sort_unstable();
        assert_eq!(all, (0..points.len()).collect::<Vec<_>>(), "a partition");
        for (k, front) in fronts.iter().enumerate() {
            for &i in front {
                // nothing in this front or a later one dominates i
                for later in &fronts[k..] {
                    assert!(later.iter().all(|&j| !dominates(&points[j], &points[i])));
                }
                // and something in the previous front does
                if k > 0 {
                    assert!(fronts[k - 1].iter().any(|&j| dominates(&points[j], &points[i])));
                }
            }
        }
    }
}

#[test]
fn survivors_are_always_mu_and_never_worse_than_the_rest() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..500 {
        let points = random_points(&mut rng);
        let mu = rng.random_range(0..=points.len());
        let chosen = nsga2_survivors(&points, mu);
        assert_eq!(chosen.len(), mu);
        let ranking = Ranking::of(&points);
        let worst_kept = chosen.iter().map(|&i| ranking.rank[i]).max();
        for i in 0..points.len() {
            if !chosen.contains(&i)
                && let Some(w) = worst_kept
            {
                assert!(
                    ranking.rank[i] >= w,
                    "a dropped point ranks better than a kept one"
                );
            }
        }
        let t = tournament_survivors(&points.iter().map(|p| p[0]).collect::<Vec<_>>(), mu, 2, &mut rng);
        assert_eq!(t.len(), mu);
        let mut d = t.clone();
        d.dedup();
        assert_eq!(d, t, "no point survives twice");
    }
}

#[test]
fn crowding_by_hand() {
    // Front (0,4), (1,3), (2,2), (4,0): per objective ranges 4; (1,3): f1 gaps 1 and 1 -> 0.5,
    // f2 gaps 1 and 1 -> 0.5; mean 0.5. (2,2): f1 gaps 1, 2 -> 0.75; f2 gaps 1, 2 -> 0.75.
    let points = vec![vec![0.0, 4.0], vec![1.0, 3.0], vec![2.0, 2.0], vec![4.0, 0.0]];
    let cd = crowding_distance(&points, &[0, 1, 2, 3]);
    assert!(cd[0].is_infinite() && cd[3].is_infinite());
    assert!((cd[1] - 0.5).abs() < 1e-15 && (cd[2] - 0.75).abs() < 1e-15);
    assert_eq!(non_dominated_fronts(&points), vec![vec![0, 1, 2, 3]]);
}

#[test]
fn tournaments_prefer_the_better() {
    let points = vec![vec![0.0, 0.0], vec![1.0, 1.0]];
    let ranking = Ranking::of(&points);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let wins = (0..4000)
        .filter(|_| binary_tournament(&ranking, &mut rng) == 1)
        .count();
    // P(1 wins) = 1 - P(both draws are 0) = 3/4
    assert!((wins as f64 / 4000.0 - 0.75).abs() < 0.03, "{wins}");
    let fitness = [5.0, 1.0, 3.0, 4.0];
    assert_eq!(tournament_survivors(&fitness, 4, 2, &mut rng), vec![0, 1, 2, 3]);
    // With k = the pool size the best always wins.
    assert_eq!(tournament_survivors(&fitness, 2, 4, &mut rng), vec![0, 3]);
}
