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
pub mod evaluate;
pub mod evolution;
pub mod inspect;
pub mod params;
pub mod phase;
pub mod plot;
pub mod progress;
pub mod protocol;
pub mod render;
pub mod report;
pub mod run;
pub mod store;
pub mod sweep;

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

/// Writes `text` to standard output. When that fails (a full disk, `> /dev/full`) the program
/// ends with a clear message and exit status 1, where `println!` would panic; a closed pipe
/// never gets here, since the binaries let SIGPIPE end them quietly first. For the binaries:
/// see [`say!`].
pub fn emit(text: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(text).and_then(|()| out.flush()) {
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

/// `println!` through [`emit`]: a failed write ends the program with a message, not a panic.
#[macro_export]
macro_rules! say {
    ($($t:tt)*) => {
        $crate::emit(format_args!("{}\n", format_args!($($t)*)))
    };
}

/// `print!` through [`emit`].
#[macro_export]
macro_rules! say_raw {
    ($($t:tt)*) => {
        $crate::emit(format_args!($($t)*))
    };
}
