//! The search-and-chase evaluation on committed robots: the quick-preset robot reaches the
//! paper's target and the trials do not depend on the thread count; the paper run's snake
//! rolls onto its back.

use robot::prelude::*;
use trainer::chase::{ChaseParams, chase};

/// A committed robot of `params/robots/`, and chase settings of `trials` trials of `seconds`.
fn setup(robot: &str, trials: usize, seconds: f64) -> (Artifact, ChaseParams) {
    let path = format!("{}/../params/robots/{robot}", env!("CARGO_MANIFEST_DIR"));
    let params = ChaseParams {
        trials,
        seconds,
        ..Default::default()
    };
    (Artifact::load(std::path::Path::new(&path)).unwrap(), params)
}

#[test]
fn the_quick_robot_reaches_the_target_and_trials_are_deterministic() {
    let (a, params) = setup("quick.yaml", 2, 200.0);
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| chase(&a, &Scenario::one_target(), &params).unwrap())
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(
        serde_json::to_string(&one).unwrap(),
        serde_json::to_string(&two).unwrap()
    );
    assert_eq!(one.successes, 2, "{:?}", one.trials);
    for t in &one.trials {
        assert!(t.valid && t.reached.len() == 1 && t.reached[0] < 200.0);
        // The straight line is 5 m; the core's gait wobbles, so the path is longer.
        assert!(t.length > 4.0 && t.mae < 1.0, "{t:?}");
        assert_eq!(t.upside_down, 0.0, "this beyblade's core stays level: {t:?}");
    }
    assert_ne!(
        one.trials[0].heading, one.trials[1].heading,
        "trials differ in heading"
    );
}

#[test]
fn the_paper_runs_snake_rolls_onto_its_back_in_trial_0() {
    // docs/RESULTS.md: in trial 0 of the 30 the snake lies on its back for 98 % of the 300 s
    // trial and never reaches the target.
    let (a, params) = setup("paper.yaml", 1, 300.0);
    let c = chase(&a, &Scenario::one_target(), &params).unwrap();
    let t = &c.trials[0];
    assert!(t.valid && !t.success, "{t:?}");
    assert!(t.upside_down > 0.8, "{}", t.upside_down);
}
