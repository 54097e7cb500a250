//! The search-and-chase evaluation on the committed quick-preset robot: it reaches the paper's
//! target, and the trials do not depend on the thread count.

use robot::prelude::*;
use trainer::chase::{ChaseParams, chase};

#[test]
fn the_quick_robot_reaches_the_target_and_trials_are_deterministic() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../params/robots/quick.yaml");
    let a = Artifact::load(std::path::Path::new(path)).unwrap();
    let params = ChaseParams {
        trials: 2,
        seconds: 200.0,
        ..Default::default()
    };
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
    }
    assert_ne!(
        one.trials[0].heading, one.trials[1].heading,
        "trials differ in heading"
    );
}
