//! The search-and-chase evaluation on committed robots: the quick-preset robot reaches the
//! paper's target and the trials do not depend on the thread count; the paper run's snake
//! rolls onto its back, and its beyblade reaches the target upright.

use robot::prelude::*;
use trainer::chase::{ChaseParams, Trial, chase, write_traces};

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

    // The traces hold the sampled points behind the measures, one CSV per trial.
    let dir = std::env::temp_dir().join(format!("multibrain_chase_traces_{}", std::process::id()));
    let files = write_traces(&one, &dir).unwrap();
    assert_eq!(files, [dir.join("trial_00.csv"), dir.join("trial_01.csv")]);
    for (t, file) in one.trials.iter().zip(&files) {
        let text = std::fs::read_to_string(file).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time,x,y,yaw,up_z,target,state"));
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        assert_eq!(rows.len(), t.trace.len());
        assert_eq!(
            rows[0][..3],
            ["0.000", "0.00000", "0.00000"],
            "the start is the origin"
        );
        // Sampled every 0.2 s, until the target is reached: every row chases target 0.
        let times: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
        assert!(
            times.windows(2).all(|w| (w[1] - w[0] - 0.2).abs() < 0.011),
            "{times:?}"
        );
        assert!(*times.last().unwrap() <= t.reached[0]);
        assert!(
            rows.iter()
                .all(|r| r[5] == "0" && r[4].parse::<f64>().unwrap() > 0.0)
        );
        // The sum of the rows' steps is the trial's length, to the CSV's rounding.
        let xy: Vec<[f64; 2]> = rows
            .iter()
            .map(|r| [r[1].parse().unwrap(), r[2].parse().unwrap()])
            .collect();
        let length: f64 = xy
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum();
        assert!(
            (length - t.length).abs() < 1e-3 * rows.len() as f64,
            "{length} vs {}",
            t.length
        );
        // States are named, and the search-and-chase tree switched brains on the way.
        let states: std::collections::BTreeSet<&str> = rows.iter().map(|r| r[6]).collect();
        assert!(
            states.iter().all(|s| t.states.iter().any(|n| n == s)),
            "{states:?}"
        );
        assert!(t.switches > 0 && t.states.len() > 1, "{t:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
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
    // It rolls over within the first 5 s, and the tree keeps switching brains on its back.
    let over = t.trace.iter().find(|p| p.up_z < 0.0).unwrap();
    println!(
        "trial 0: first on its back at {:.1} s, {} brain switches",
        over.time, t.switches
    );
    assert!(over.time < 5.0, "{over:?}");
}

#[test]
fn the_paper_runs_beyblade_reaches_the_target_upright_in_trial_0() {
    // docs/results/paper_beyblade/one/trials.txt: trial 0 reaches (0, 5) at 138.2 s, never on
    // its back, at the default physics step.
    let (a, params) = setup("paper_beyblade.yaml", 1, 300.0);
    let c = chase(&a, &Scenario::one_target(), &params).unwrap();
    let t = &c.trials[0];
    assert!(t.valid && t.success, "{t:?}");
    assert!((t.reached[0] - 138.2).abs() < 0.05, "{:?}", t.reached);
    assert_eq!((t.upside_down, t.physics_steps), (0.0, 1), "{t:?}");
    assert!((t.mae - 0.090).abs() < 5e-4, "{}", t.mae);
}

#[test]
fn the_committed_quick_sweep_robots_repeat_their_first_trial() {
    // `trainer sweep --seeds 1-5 --out runs/quick-sweep` (the quick preset): trial 0 of the
    // one-target chase of each committed seed (docs/RESULTS.md, "The quick preset over seeds"):
    // when it reached the target (s), and its MAE (m).
    for (seed, reached, mae) in [
        (1, Some(66.567), 0.17120061804712883),
        (2, Some(266.350), 0.11437670948372837),
        (3, Some(255.433), 0.7982001968085625),
        (4, None, 0.3308101195048939),
        (5, None, 1.9427116381450271),
    ] {
        let (a, params) = setup(&format!("quick/seed-{seed:02}.yaml"), 1, 300.0);
        let c = chase(&a, &Scenario::one_target(), &params).unwrap();
        let t = &c.trials[0];
        assert_eq!(
            t.reached.first().map(|r| (r * 1000.0).round() / 1000.0),
            reached,
            "seed {seed}"
        );
        assert!((t.mae - mae).abs() < 1e-12, "seed {seed}: MAE {}", t.mae);
    }
}

#[test]
fn the_committed_paper_sweep_robot_repeats_its_first_trial() {
    // `trainer sweep --params params/paper_dec15.yaml --seeds 1-3 --out runs/paper-sweep`, seed 1
    // (the 2026-12-15 physics; docs/RESULTS.md, "The paper preset over seeds"): trial 0 of the one-target chase reaches
    // the target at 140.667 s with a physics step refined to 1/120 s.
    let (a, params) = setup("paper/seed-01.yaml", 1, 300.0);
    let c = chase(&a, &Scenario::one_target(), &params).unwrap();
    let t = &c.trials[0];
    assert_eq!(
        t.reached.first().map(|r| (r * 1000.0).round() / 1000.0),
        Some(140.667)
    );
    assert_eq!(t.physics_steps, 2);
    assert!((t.mae - 0.9846714188809232).abs() < 1e-12, "MAE {}", t.mae);
}

#[test]
fn the_committed_paper_sweep_robot_of_the_2026_12_16_physics_repeats_its_first_trial() {
    // `trainer sweep --params params/paper_literal.yaml --seeds 1 --out runs/paper-sweep-1216` with
    // today's default physics, seed 1 (docs/RESULTS.md, "The paper preset over seeds"): trial 0
    // of the one-target chase never reaches the target, 38 % of it on its back, with the
    // physics step refined to 1/240 s.
    let (a, params) = setup("paper/dec16/seed-01.yaml", 1, 300.0);
    assert_eq!(a.physics, robot::physics::PhysicsConfig::default());
    let c = chase(&a, &Scenario::one_target(), &params).unwrap();
    let t = &c.trials[0];
    assert!(t.valid && t.reached.is_empty(), "{t:?}");
    assert_eq!((t.physics_steps, t.switches), (4, 326));
    assert!((t.mae - 2.4015052683071074).abs() < 1e-12, "MAE {}", t.mae);
}

/// Trial 0 of the one-target chase of the upright sweep's robot `robot`, which must have been
/// trained with the upright rotation and must reach the target without ever lying on its back.
fn upright_trial_0(robot: &str) -> Trial {
    let (a, params) = setup(robot, 1, 300.0);
    let upright = &a.provenance["params"]["evaluation"]["upright"];
    assert_eq!(upright.as_f64(), Some(0.0), "trained with the upright rotation");
    let c = chase(&a, &Scenario::one_target(), &params).unwrap();
    let t = c.trials.into_iter().next().unwrap();
    assert!(t.valid && t.success && t.upside_down == 0.0, "{t:?}");
    t
}

#[test]
fn the_committed_upright_paper_robot_repeats_its_first_trial() {
    // `trainer sweep --params params/paper_upright.yaml --seeds 1-3 --out runs/paper-upright`,
    // seed 1 (docs/RESULTS.md, "Candidate: only upright turns count"): Eq. 5 counts only turns
    // made while the core is not on its back. Trial 0 of the one-target chase reaches the
    // target at 198.2 s, never on its back, with 3 brain switches and no refinement.
    let t = upright_trial_0("paper/upright/seed-01.yaml");
    assert!((t.reached[0] - 198.23333333338323).abs() < 1e-9, "{t:?}");
    assert_eq!((t.physics_steps, t.switches), (1, 3));
    assert!((t.mae - 0.20782562921283726).abs() < 1e-12, "MAE {}", t.mae);
}

#[test]
fn the_committed_upright_paper_robot_of_seed_2_repeats_its_first_trial() {
    // Seed 2 of the same sweep: trial 0 reaches the one target at 181.95 s.
    let t = upright_trial_0("paper/upright/seed-02.yaml");
    assert!((t.reached[0] - 181.95000000003694).abs() < 1e-9, "{t:?}");
    assert_eq!((t.physics_steps, t.switches), (1, 3));
    assert!((t.mae - 0.2637780016168974).abs() < 1e-12, "MAE {}", t.mae);
}

#[test]
fn the_committed_quick_chase_robots_repeat_their_first_trials() {
    // `trainer sweep --params params/quick_chase.yaml --seeds 1-7 --out runs/quick-chase`
    // (docs/RESULTS.md, "chase": the follow brain learned in the Fig. 3 tree beside the rotate
    // brain): trial 0 of the one-target chase of seeds 1, 3 and 7, as the sweep's
    // chase_one.json recorded it: when it reached the target (s), its MAE (m), its brain
    // switches and the physics steps per control period it needed. Seeds 3 and 7's follow
    // brains go nowhere alone; in the tree they reach the target.
    for (seed, reached, mae, switches, steps) in [
        (1, Some(105.983), 0.32393810090823955, 33, 2),
        (3, Some(149.417), 0.915439032107991, 121, 1),
        (7, Some(72.350), 0.44923655637603643, 107, 2),
    ] {
        let a = repeats_trial_0(
            &format!("quick/chase/seed-{seed:02}.yaml"),
            reached,
            mae,
            switches,
            steps,
        );
        let trained = &a.provenance["params"]["evaluation"]["chase_target"];
        assert_eq!(
            trained[0].as_f64(),
            Some(-5.0),
            "seed {seed}: trained with the chase target"
        );
    }
}

/// Checks the first one-target trial of the committed `robot` against what its sweep
/// recorded: when it reached the target (s, to 1 ms; None: never), its MAE (m, to 1e-12),
/// its brain switches and physics steps per control period. Returns the artifact.
fn repeats_trial_0(robot: &str, reached: Option<f64>, mae: f64, switches: usize, steps: u32) -> Artifact {
    let (a, params) = setup(robot, 1, 300.0);
    let c = chase(&a, &Scenario::one_target(), &params).unwrap();
    let t = &c.trials[0];
    assert_eq!(
        t.reached.first().map(|r| (r * 1000.0).round() / 1000.0),
        reached,
        "{robot}"
    );
    assert_eq!((t.switches, t.physics_steps), (switches, steps), "{robot}");
    assert!((t.mae - mae).abs() < 1e-12, "{robot}: MAE {}", t.mae);
    a
}

#[test]
fn the_committed_quick_chase_alone_robots_repeat_their_first_trials() {
    // `trainer sweep --params params/quick.yaml --seeds 1-7 --out
    // runs/quick-chase-alone`, each seed forked from runs/quick-chase (docs/RESULTS.md, "chase
    // + alone"): trial 0 of the one-target chase of seeds 3 and 4, whose "chase" follow brains
    // went nowhere alone and whose new ones walk, as the sweep's chase_one.json recorded it.
    for (seed, reached, mae, switches, steps) in [
        (3, Some(159.767), 0.1347331123171241, 43, 1),
        (4, Some(86.183), 0.5029778112645524, 39, 4),
    ] {
        let robot = format!("quick/chase_alone/seed-{seed:02}.yaml");
        let a = repeats_trial_0(&robot, reached, mae, switches, steps);
        let trained = &a.provenance["params"]["evaluation"];
        assert_eq!(trained["follow_alone"].as_bool(), Some(true), "seed {seed}");
    }
}

#[test]
fn the_committed_paper_chase_alone_3_rad_s_robots_repeat_their_first_trials() {
    // `trainer sweep --params params/paper.yaml --seeds 1-12 --out runs/paper-chase-alone-w3`
    // (docs/RESULTS.md, the paper protocol over seeds; the file was named
    // params/paper_chase_alone_w3.yaml for seeds 1-3): trial 0 of the one-target chase, as
    // `trainer chase ARTIFACT --trials 1 --json` gives it and the sweep's chase_one.json
    // recorded it (results/paper-chase-alone-w3/seed-0N): the 9-hinge beyblade 2007 of seed 1
    // reaches the target at 131.217 s with 3 brain switches, seed 2's 9-hinge body 12273 at
    // 86.417 s with 83, seed 3's 6-hinge beyblade 8183 at 50.050 s with 1, all without
    // refinement; seed 4's 8-hinge body 13618 at 171.917 s with 31, its steps refined once;
    // seed 5's 9-hinge body 7671 at 156.800 s with 65, refined twice; seed 6's 9-hinge
    // beyblade 6713 at 55.267 s with 5, without refinement; seed 7's 9-hinge beyblade 15048
    // at 77.050 s with 43, without refinement; seed 8's 9-hinge beyblade 7987 at 97.467 s
    // with 15, its steps refined once; seed 9's 8-hinge beyblade 1438 (one brick) at 67.217 s
    // with 1, without refinement; seed 10's 9-hinge body 12992 never, rolled onto its back by
    // its follow brain at 41.2 s, after 155 switches, its steps refined once; seed 11's
    // 9-hinge beyblade 2880 (issue 46) at 164.183 s with 33, without refinement; seed 12's
    // 9-hinge beyblade 6811 at 64.750 s with 5, without refinement.
    for (seed, reached, mae, switches, steps) in [
        (1, Some(131.217), 0.2649654711274532, 3, 1),
        (2, Some(86.417), 0.5658266104659593, 83, 1),
        (3, Some(50.050), 0.1230268420424515, 1, 1),
        (4, Some(171.917), 1.3603262516285413, 31, 2),
        (5, Some(156.800), 0.08868477805488559, 65, 4),
        (6, Some(55.267), 0.3327733000548873, 5, 1),
        (7, Some(77.050), 0.07436314117025207, 43, 1),
        (8, Some(97.467), 0.19664989785825682, 15, 2),
        (9, Some(67.217), 0.07118632079828252, 1, 1),
        (10, None, 3.2565180757411047, 155, 2),
        (11, Some(164.183), 0.573604072293895, 33, 1),
        (12, Some(64.750), 0.32959030651815097, 5, 1),
    ] {
        let robot = format!("paper/chase_alone_w3/seed-{seed:02}.yaml");
        let a = repeats_trial_0(&robot, reached, mae, switches, steps);
        let trained = &a.provenance["params"];
        assert_eq!(
            trained["brain"]["weight_scale"].as_f64(),
            Some(3.0),
            "seed {seed}"
        );
        let alone = trained["evaluation"]["follow_alone"].as_bool();
        assert_eq!(alone, Some(true), "seed {seed}");
    }
}

#[test]
fn the_committed_three_brain_paper_robots_repeat_their_first_trials() {
    // `trainer extend params/robots/paper/chase_alone_w3/seed-NN.yaml --generations 40`
    // (docs/RESULTS.md, "Three brains"): trial 0 of the one-target chase as
    // results/paper-chase-alone-w3-right/seed-NN/chase_one.json recorded it. Seed 5's never
    // rolls over and equals its two-brain trial 0; seed 10's rolls over and now lies there with
    // its righting brain running (14 switches where the two-brain robot made 155).
    for (seed, reached, mae, switches, steps) in [
        (5, Some(156.800), 0.08868477805488559, 65, 4),
        (10, None, 0.027279480476707262, 14, 2),
    ] {
        let robot = format!("paper/chase_alone_w3_right/seed-{seed:02}.yaml");
        let a = repeats_trial_0(&robot, reached, mae, switches, steps);
        assert_eq!(a.format, robot::artifact::TREE_FORMAT, "seed {seed}");
        assert_eq!(a.controller.brains.len(), 3, "seed {seed}");
        assert_eq!(a.provenance["extended"]["task"].as_str(), Some("right"));
    }
    // Seed 10's righting brain learned on 5 poses turned by up to 1.2 rad
    // (results/paper-chase-alone-w3-right-wide/seed-10/params.yaml): trial 0 rolls over, gets
    // up and reaches the target at 100.600 s (on its back 4.8 % of the trial).
    let a = repeats_trial_0(
        "paper/chase_alone_w3_right_wide/seed-10.yaml",
        Some(100.600),
        0.3535966922007906,
        34,
        2,
    );
    assert_eq!(a.provenance["extended"]["righting"]["spread"].as_f64(), Some(1.2));
}
