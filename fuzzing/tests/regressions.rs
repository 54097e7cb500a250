//! The worst inputs found so far, replayed through every parser on each test run
//! (`fuzzing/regressions/TARGET/`): each must be refused, without a panic or an abort. Those with a known answer are checked too.

use fuzzing::{Target, feed};
use std::path::PathBuf;

fn dir(target: Target) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("regressions")
        .join(target.name())
}

#[test]
fn every_saved_input_is_handled_without_a_panic() {
    let mut n = 0;
    for target in Target::ALL {
        let Ok(entries) = std::fs::read_dir(dir(target)) else {
            continue;
        };
        for e in entries {
            let path = e.unwrap().path();
            let data = std::fs::read(&path).unwrap();
            // Each was bad input: it must be refused, not crash (an abort ends this test too).
            let caught = std::panic::catch_unwind(|| feed(target, &data));
            assert_eq!(
                caught.ok(),
                Some(false),
                "{} on {}",
                target.name(),
                path.display()
            );
            n += 1;
        }
    }
    assert!(n >= 12, "the saved inputs are there: {n}");
}

#[test]
fn a_bag_whose_metadata_names_a_file_outside_it_is_refused() {
    // `relative_file_paths: [/dev/zero]` used to read /dev/zero until memory ran out.
    for name in ["dev_zero.yaml", "dotdot.yaml"] {
        let bag = std::env::temp_dir().join(format!("multibrain_outside_{}_{name}", std::process::id()));
        std::fs::create_dir_all(&bag).unwrap();
        std::fs::copy(dir(Target::BagMetadata).join(name), bag.join("metadata.yaml")).unwrap();
        let e = bags::BagInfo::read(&bag).unwrap_err().to_string();
        std::fs::remove_dir_all(&bag).unwrap();
        assert!(
            e.contains("is not a path inside the bag's directory"),
            "{name}: {e}"
        );
    }
}

#[test]
fn a_bag_whose_metadata_lists_a_file_twice_is_refused() {
    // Issue 45, defect 6: one file listed 1,000,000 times was read as often, until 12 GB.
    let bag = std::env::temp_dir().join(format!("multibrain_twice_{}", std::process::id()));
    std::fs::create_dir_all(&bag).unwrap();
    let listed = dir(Target::BagMetadata).join("listed_twice.yaml");
    std::fs::copy(listed, bag.join("metadata.yaml")).unwrap();
    let e = bags::BagInfo::read(&bag).unwrap_err().to_string();
    std::fs::remove_dir_all(&bag).unwrap();
    assert!(e.contains("`twice.mcap` is listed twice"), "{e}");
}

#[test]
fn cdr_that_claims_more_than_it_holds_is_an_error() {
    for (name, decode) in [
        (
            "joint_state_huge_sequence.cdr",
            (|b| msgs::decode::<msgs::JointState>(b).is_err()) as fn(&[u8]) -> bool,
        ),
        ("string_huge_length.cdr", |b| {
            msgs::decode::<msgs::StringMsg>(b).is_err()
        }),
    ] {
        let data = std::fs::read(dir(Target::Cdr).join(name)).unwrap();
        assert!(decode(&data[1..]), "{name}");
    }
}

#[test]
fn the_fuzzers_seeds_are_valid_inputs() {
    for target in Target::ALL {
        let seeds = fuzzing::seeds(target);
        assert!(!seeds.is_empty(), "{} has seeds", target.name());
        for (name, data) in seeds {
            assert!(feed(target, &data), "{}: seed {name} is refused", target.name());
        }
    }
}
