//! Evolution for multibrain: the library behind the `trainer` CLI.
//!
//! - the evolution library is the crate `evo` (NEAT genomes for CPPNs, NSGA-II, tournaments);
//! - [`encoding`]: body CPPN -> body, brain CPPN (HyperNEAT) -> CPG weights;
//! - [`evolution`]: the (mu + lambda) loop of both phases; [`run`] runs them against the
//!   run database ([`store`]);
//! - the experiment tools: [`inspect`] (front, export, check), [`chase`], [`report`],
//!   [`sweep`], [`bench`].
//!
//! Every random draw takes an explicitly passed RNG.

pub mod encoding;
mod error;

pub use error::{PickError, Result, TrainerError};
pub mod bench;
pub mod chase;
pub mod direct;
pub mod evaluate;
pub mod evolution;
pub mod extend;
pub mod inspect;
pub mod layout;
pub mod params;
pub mod phase;
pub mod plot;
pub mod progress;
pub mod protocol;
pub mod render;
pub mod report;
pub mod righting;
pub mod run;
pub mod store;
pub mod sweep;
pub mod task;

/// Whether one of the directories `a` and `b` is the other or lies inside it, after links and
/// `..` are resolved; a path that does not exist yet is taken from its deepest existing
/// ancestor. An output directory must not overlap what a command reads (issue 45, defect 10).
pub fn overlaps(a: &std::path::Path, b: &std::path::Path) -> bool {
    fn resolved(p: &std::path::Path) -> std::path::PathBuf {
        let abs = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
        abs.ancestors()
            .find_map(|up| Some(up.canonicalize().ok()?.join(abs.strip_prefix(up).ok()?)))
            .unwrap_or(abs.clone())
    }
    let (a, b) = (resolved(a), resolved(b));
    a.starts_with(&b) || b.starts_with(&a)
}

/// Writes `text` to `path` through a file beside it and a rename, so that a failed or
/// interrupted write never leaves half a file.
pub fn write_atomic(path: &std::path::Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            TrainerError::Io {
                what: format!("cannot write {}", path.display()),
                source: e,
            }
        })
}

// The binaries' standard output (`trainer::say!` in the trainer and the main job).
pub use cli_io::{emit, say, say_raw};
