//! What the trainer's command-line tests share: running the binary, and scratch directories.

#![allow(dead_code)] // each test file uses its own part

use rusqlite::Connection;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// The plots `trainer report` writes into its output directory.
pub const REPORT_PLOTS: [&str; 5] = [
    "evolve_rotation.svg",
    "evolve_follow.svg",
    "learn_rotate.svg",
    "learn_follow.svg",
    "final_population.svg",
];

/// `trainer ARGS`, its output.
pub fn trainer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trainer"))
        .args(args)
        .output()
        .expect("the trainer binary runs")
}

/// `trainer ARGS`, which must succeed; its standard output.
pub fn ok(args: &[&str]) -> String {
    let out = trainer(args);
    assert!(
        out.status.success(),
        "trainer {args:?} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// `trainer ARGS`, which must fail; its standard error.
pub fn fails(args: &[&str]) -> String {
    let out = trainer(args);
    assert!(!out.status.success(), "trainer {args:?} should fail");
    String::from_utf8(out.stderr).unwrap()
}

/// The repository's root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A fresh scratch directory under the target directory.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The last stored generation of the phases named like `phase` (SQL `LIKE`) in `run`, if its
/// database is readable yet.
pub fn last_generation(run: &Path, phase: &str) -> Option<i64> {
    let c =
        Connection::open_with_flags(run.join("run.db"), rusqlite::OpenFlags::SQLITE_OPEN_READ_ONLY).ok()?;
    c.query_row(
        "SELECT MAX(generation) FROM generations WHERE phase LIKE ?1",
        [phase],
        |r| r.get(0),
    )
    .ok()?
}

/// Waits (at most `limit`) for `what`, polling.
pub fn wait_for(limit: Duration, what: &str, mut done: impl FnMut() -> bool) {
    let t0 = Instant::now();
    while !done() {
        assert!(t0.elapsed() < limit, "waited {limit:?} for {what}");
        std::thread::sleep(Duration::from_millis(20));
    }
}
