//! Whole simulations: the standard robots, determinism, timestep convergence, servo limits,
//! sensors.

use robot::body::standard;
use robot::physics::RobotWorld;
use robot::prelude::*;

mod common;
use common::*;
use std::path::PathBuf;

fn bits(t: &Trajectory) -> Vec<u64> {
    let mut out = Vec::new();
    for s in &t.samples {
        out.push(s.time.to_bits());
        out.extend(
            s.position
                .iter()
                .chain(&s.orientation)
                .chain(&s.commands)
                .chain(&s.joints)
                .map(|v| v.to_bits()),
        );
        out.push(s.yaw.to_bits());
        out.push(s.state as u64);
    }
    out
}

fn fnv(bits: &[u64]) -> u64 {
    bits.iter()
        .fold(0xcbf29ce484222325u64, |h, b| (h ^ b).wrapping_mul(0x100000001b3))
}

#[test]
fn all_standard_robots_simulate_50_s_without_an_invalid_result() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../params/bodies");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    names.sort();
    assert_eq!(names.len(), 22);
    for path in names {
        let body = Body::from_yaml(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let t = simulate(
            &body,
            &gait(&body, 7),
            &Scenario::one_target(),
            50.0,
            &PhysicsConfig::default(),
        )
        .unwrap();
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        println!(
            "{name:12} {:2} hinges moved {:.2} m, physics steps per control {}",
            body.hinge_count(),
            t.displacement(),
            t.steps_per_control
        );
        assert!(t.is_valid(), "{name}: {:?}", t.invalid);
        assert_eq!(t.samples.len(), 3001, "{name}");
        assert!(t.samples.iter().all(|s| s.position.iter().all(|v| v.is_finite())));
    }
}

#[test]
fn same_inputs_give_bit_identical_trajectories_in_one_thread_and_across_threads() {
    let body = standard::gecko();
    let ctl = gait(&body, 42);
    let run = || {
        bits(
            &simulate(
                &body,
                &ctl,
                &Scenario::two_targets(),
                10.0,
                &PhysicsConfig::default(),
            )
            .unwrap(),
        )
    };
    let first = run();
    let second = run();
    assert_eq!(first, second);
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(run);
        let b = s.spawn(run);
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(first, a);
    assert_eq!(first, b);
}

const CHILD: &str = "MULTIBRAIN_DETERMINISM_CHILD";

#[test]
fn same_inputs_give_bit_identical_trajectories_across_processes() {
    let body = standard::gecko();
    let hash = fnv(&bits(
        &simulate(
            &body,
            &gait(&body, 42),
            &Scenario::one_target(),
            10.0,
            &PhysicsConfig::default(),
        )
        .unwrap(),
    ));
    if std::env::var_os(CHILD).is_some() {
        println!("HASH {hash:016x}");
        return;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "same_inputs_give_bit_identical_trajectories_across_processes",
            "--nocapture",
        ])
        .env(CHILD, "1")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    let child = text
        .lines()
        .find_map(|l| l.strip_prefix("HASH "))
        .expect("the child prints its hash");
    assert_eq!(child, format!("{hash:016x}"));
}

#[test]
fn the_gecko_and_the_spider_travel_the_same_distance_at_a_4_times_finer_timestep() {
    // Each physics at its 1/60 s step against the finest of them, the 2026-12-15 default at
    // 1/240 s (two solver iterations, so 1/480 s substeps): within 10 % (seed 42; over seeds
    // 42-44 the largest gaps are 10 % for today's default and 17 % for the 2026-12-15 one:
    // docs/RESULTS.md, Physics).
    let spider =
        Body::from_yaml(&std::fs::read_to_string(root().join("params/bodies/spider.yaml")).unwrap()).unwrap();
    for (name, body) in [("gecko", standard::gecko()), ("spider", spider)] {
        let ctl = gait(&body, 42);
        let run = |base: &PhysicsConfig, k| {
            let physics = PhysicsConfig {
                steps_per_control: k,
                ..base.clone()
            };
            let t = simulate(&body, &ctl, &Scenario::one_target(), 50.0, &physics).unwrap();
            assert!(t.is_valid());
            assert_eq!(t.steps_per_control, k, "{name}");
            t.displacement()
        };
        let fine = run(&PhysicsConfig::dec15(), 4);
        assert!(
            fine > 0.2,
            "the gait must really walk for the comparison to mean something"
        );
        for (setting, base) in [
            ("default", PhysicsConfig::default()),
            ("dec15", PhysicsConfig::dec15()),
            ("legacy", PhysicsConfig::legacy()),
        ] {
            let coarse = run(&base, 1);
            println!("{name}, {setting}, seed 42: {coarse:.3} m at dt = 1/60 s, {fine:.3} m finest");
            assert!(
                (coarse - fine).abs() / fine < 0.10,
                "{name} {setting}: {coarse} vs {fine}"
            );
        }
    }
}

#[test]
fn compound_links_weigh_what_their_boxes_weigh_and_keep_the_20_hinge_snake_valid() {
    // Same masses and inertias either way; today's default runs the 20-hinge snake's 50 s
    // at the 1/60 s step without a guard trip (the 2026-12-15 default needs 1/120 s for part
    // of it, the legacy physics for all of it).
    use robot::physics::{Colliders, Pose2, RobotWorld};
    let body = standard::snake(20);
    let mass = |colliders| {
        let physics = PhysicsConfig {
            colliders,
            ..PhysicsConfig::default()
        };
        RobotWorld::new(&body, Pose2::default(), &physics).link_masses()
    };
    let (boxes, compound) = (mass(Colliders::Boxes), mass(Colliders::Compound));
    assert_eq!(boxes.len(), 21);
    for (b, c) in boxes.iter().zip(&compound) {
        assert!((b.0 - c.0).abs() < 1e-6 * b.0, "{b:?} {c:?}");
        for k in 0..3 {
            assert!((b.1[k] - c.1[k]).abs() < 1e-4 * b.1[k], "{b:?} {c:?}");
        }
    }
    let ctl = gait(&body, 42);
    let t = simulate(
        &body,
        &ctl,
        &Scenario::one_target(),
        50.0,
        &PhysicsConfig::default(),
    )
    .unwrap();
    assert!(t.is_valid(), "{:?}", t.invalid);
    assert_eq!(t.steps_per_control, 1);
}

#[test]
fn a_blown_up_run_is_repeated_finer_or_reported_invalid() {
    // A 20-hinge snake trips the penetration guard at dt = 1/60 s (measured, legacy physics:
    // 1.04 cm at 0.57 s).
    let body = standard::snake(20);
    let ctl = gait(&body, 42);
    for base in [PhysicsConfig::dec15(), PhysicsConfig::legacy()] {
        let strict = PhysicsConfig {
            refinements: 0,
            ..base.clone()
        };
        let t = simulate(&body, &ctl, &Scenario::one_target(), 5.0, &strict).unwrap();
        let (when, why) = t.invalid.clone().expect("the guard trips");
        println!("snake20 at 1/60 s, {:?}: {why:?} at {when:.2} s", base.refine);
        assert!(when < 5.0 && (t.samples.last().unwrap().time - when).abs() < 0.02);
        let t = simulate(&body, &ctl, &Scenario::one_target(), 5.0, &base).unwrap();
        assert!(t.is_valid());
        assert_eq!(t.steps_per_control, 2);
    }
}

#[test]
fn a_checkpoint_refinement_repeats_only_the_last_second() {
    // The 20-hinge snake trips the guard at the 2026-12-15 default's step; with Refine::Checkpoint the run
    // before the last checkpoint is the strict run's, bit for bit, and the rest runs finer
    // for a while; with Refine::Restart the whole run is repeated finer from t = 0.
    let body = standard::snake(20);
    let ctl = gait(&body, 42);
    let scenario = Scenario::one_target();
    let strict = PhysicsConfig {
        refinements: 0,
        ..PhysicsConfig::dec15()
    };
    let cut = simulate(&body, &ctl, &scenario, 20.0, &strict).unwrap();
    let tripped = cut.samples.len() - 1; // control steps completed before the trip
    let kept = tripped / robot::physics::CHECKPOINT_STEPS * robot::physics::CHECKPOINT_STEPS + 1;
    let local = simulate(&body, &ctl, &scenario, 20.0, &PhysicsConfig::dec15()).unwrap();
    assert!(local.is_valid() && local.steps_per_control == 2);
    assert_eq!(local.samples.len(), 1201);
    let n = bits(&Trajectory {
        samples: cut.samples[..kept].to_vec(),
        ..cut.clone()
    })
    .len();
    assert_eq!(
        bits(&local)[..n],
        bits(&cut)[..n],
        "identical up to the checkpoint"
    );
    if let Some(first_fine) = cut.samples.get(kept) {
        assert_ne!(
            &local.samples[kept], first_fine,
            "the step after the checkpoint ran finer"
        );
    }
    let restart = simulate(
        &body,
        &ctl,
        &scenario,
        20.0,
        &PhysicsConfig {
            refine: robot::physics::Refine::Restart,
            ..PhysicsConfig::default()
        },
    )
    .unwrap();
    assert_ne!(
        restart.samples[1], cut.samples[1],
        "a restart is finer from the first step"
    );
    // And a refined run is as deterministic as any: the same in another thread.
    let again = std::thread::spawn(move || {
        simulate(
            &standard::snake(20),
            &gait(&standard::snake(20), 42),
            &Scenario::one_target(),
            20.0,
            &PhysicsConfig::dec15(),
        )
        .unwrap()
    })
    .join()
    .unwrap();
    assert_eq!(bits(&again), bits(&local));
}

#[test]
fn servo_respects_range_torque_and_speed() {
    // A full-range step on one hinge of a snake lying still.
    let body = standard::snake(2);
    let servo = *body.servo();
    let mut world = RobotWorld::new(
        &body,
        Pose2::default(),
        &PhysicsConfig {
            steps_per_control: 4,
            ..Default::default()
        },
    );
    let mut peak_speed = 0.0f64;
    let mut peak_angle = 0.0f64;
    world.command(&[5.0, -5.0]);
    assert_eq!(
        world.setpoints(),
        &[0.0, 0.0],
        "commands are clamped, not yet applied"
    );
    for _ in 0..120 {
        world.step();
        for (&a, &v) in world.joint_angles().iter().zip(world.joint_velocities()) {
            peak_speed = peak_speed.max(v.abs());
            peak_angle = peak_angle.max(a.abs());
        }
    }
    println!(
        "peak |angle| {peak_angle:.4} rad (range {}), peak |speed| {peak_speed:.3} rad/s (limit {})",
        servo.range, servo.velocity
    );
    assert!(peak_angle <= servo.range * 1.02);
    assert!(
        peak_angle > servo.range * 0.9,
        "the hinge reaches the end of its range"
    );
    assert!(
        peak_speed <= servo.velocity * 1.15,
        "the governor holds the speed limit to within one physics step"
    );
    for &sp in world.setpoints() {
        assert!((sp.abs() - servo.range).abs() < 1e-12);
    }
}

#[test]
fn target_sensor_angle_is_positive_to_the_left() {
    let body = standard::gecko();
    let world = RobotWorld::new(
        &body,
        Pose2 {
            x: 0.0,
            y: 0.0,
            heading: 0.0,
            ..Pose2::default()
        },
        &PhysicsConfig::default(),
    );
    let o = world.observe([0.0, 5.0]).unwrap();
    assert!((o.angle - std::f64::consts::FRAC_PI_2).abs() < 1e-6 && (o.distance - 5.0).abs() < 1e-6);
    let o = world.observe([3.0, -3.0]).unwrap();
    assert!((o.angle + std::f64::consts::FRAC_PI_4).abs() < 1e-6);
    let world = RobotWorld::new(
        &body,
        Pose2 {
            x: 1.0,
            y: 0.0,
            heading: std::f64::consts::PI,
            ..Pose2::default()
        },
        &PhysicsConfig::default(),
    );
    assert!((world.forward_yaw().abs() - std::f64::consts::PI).abs() < 1e-6);
    let o = world.observe([0.0, 0.0]).unwrap();
    assert!(o.angle.abs() < 1e-6 && (o.distance - 1.0).abs() < 1e-6);
}

#[test]
fn a_robot_without_hinges_stays_put() {
    let body = Body::from_yaml("core: {}\n").unwrap();
    let ctl = MultiBrain::single(
        "none",
        Brain {
            weights: CpgWeights::default(),
            steering: None,
        },
    );
    let t = simulate(
        &body,
        &ctl,
        &Scenario::one_target(),
        5.0,
        &PhysicsConfig::default(),
    )
    .unwrap();
    assert!(t.is_valid());
    assert!(t.displacement() < 1e-4);
    // resting on the ground: core centre at half its height
    assert!((t.samples.last().unwrap().position[2] - 0.03015).abs() < 2e-3);
}

/// The rotate brain of the first paper-preset run (seed 1, 2026-12-13), kept as a fixture: it
/// stands the core on its face and trembles. The forward axis' yaw then flips by about pi from
/// one sample to the next, so Eq. 5 over that yaw counts over 100 rad in 50 s; the heading
/// (turns about the vertical, `sample_headings`) shows it hardly turns, and the target sensor
/// sees nothing while the camera points at the sky.
#[test]
fn a_core_standing_on_its_face_scores_no_rotation() {
    let artifact =
        robot::artifact::Artifact::load(&root().join("robot/tests/fixtures/stands_on_its_face.yaml"))
            .unwrap();
    let rotate = artifact.controller.brains["rotate"].clone();
    let none = Scenario {
        targets: Vec::new(),
        ..Scenario::one_target()
    };
    let traj = simulate(
        &artifact.body,
        &MultiBrain::single("rotate", rotate),
        &none,
        50.0,
        &artifact.physics,
    )
    .unwrap();
    let yaws: Vec<f64> = traj.samples.iter().step_by(12).map(|s| s.yaw).collect();
    let headings = robot::fitness::sample_headings(&traj, 0.2);
    assert_eq!(yaws.len(), headings.len());
    let by_yaw = robot::fitness::rotation(&yaws);
    let by_heading = robot::fitness::rotation(&headings);
    assert!(by_yaw > 100.0, "{by_yaw}");
    assert!(by_heading < 1.0, "{by_heading}");
    // Standing on its face: the forward axis is steeper than the camera limit at the end.
    let [x, y, z, w] = traj.samples.last().unwrap().orientation;
    let horizontal = (1.0 - 2.0 * (y * y + z * z)).hypot(2.0 * (x * y + z * w));
    assert!(horizontal < robot::physics::MAX_CAMERA_TILT.cos(), "{horizontal}");
}

#[test]
fn a_robot_laid_on_its_back_touches_the_ground_upside_down_and_stays_there_without_a_brain() {
    let body = standard::gecko();
    for seed in 0..3 {
        let scenario = Scenario::on_its_back(seed);
        let start = scenario.start;
        let spread = robot::scenario::ON_ITS_BACK_SPREAD;
        assert!((start.roll - std::f64::consts::PI).abs() <= spread && start.pitch.abs() <= spread);
        assert_eq!(Scenario::on_its_back(seed), scenario, "seeded");
        let world = RobotWorld::new(&body, start, &PhysicsConfig::default());
        let (_, q) = world.core_pose();
        let tilt = robot::controller::tilt_of(q);
        assert!(
            tilt > std::f64::consts::PI - 2.0 * spread,
            "seed {seed}: tilt {tilt}"
        );
        // Its lowest box touches the ground: the core stands as high as the tilted robot reaches below it.
        let below = robot::body::ModuleGeometry::of(&body).min_z_tilted(start.roll, start.pitch);
        let z = world.core_pose().0[2];
        assert!(
            (z + below).abs() < 1e-5,
            "seed {seed}: core at {z}, lowest box {below} below it"
        );
    }
    assert_ne!(Scenario::on_its_back(0), Scenario::on_its_back(1));
    // Exactly on its back (no spread), a gecko's lowest box is its top face: the core's top at z = 0.
    let flat = Pose2 {
        roll: std::f64::consts::PI,
        ..Pose2::default()
    };
    let world = RobotWorld::new(&body, flat, &PhysicsConfig::default());
    let ((_, _, z), up) = {
        let (p, q) = world.core_pose();
        ((p[0], p[1], p[2]), robot::math::up_z(q))
    };
    let geometry = robot::body::ModuleGeometry::of(&body);
    let top = geometry
        .boxes
        .iter()
        .map(|b| b.center[2] + b.aabb_half_extents()[2])
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((z - top).abs() < 1e-6, "core at {z}, top face {top}");
    assert!((up + 1.0).abs() < 1e-6);
    // A gait without a righting brain does not right it in 10 s.
    let traj = simulate(
        &body,
        &gait(&body, 1),
        &Scenario {
            targets: vec![],
            ..Scenario::on_its_back(0)
        },
        10.0,
        &PhysicsConfig::default(),
    )
    .unwrap();
    let last = traj.samples.last().unwrap();
    assert!(robot::math::up_z(last.orientation) < 0.0);
}
