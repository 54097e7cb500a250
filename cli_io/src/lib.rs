//! What every multibrain binary does the same way (the trainer, the main job, the nodes, `bag`):
//!
//! - [`emit`] and the macros [`say!`] and [`say_raw!`]: standard output where a failed write
//!   (a full disk, `> /dev/full`) ends the program with a clear message and exit status 1,
//!   where `println!` would panic;
//! - [`quiet_on_closed_pipe`]: `trainer front DIR | head` ends quietly when the pipe closes,
//!   as Unix tools do;
//! - [`stop_flag`]: a flag raised by SIGINT or SIGTERM, for a clean stop.

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Writes `text` to standard output. When that fails the program ends with a message and exit
/// status 1; a closed pipe never gets here where [`quiet_on_closed_pipe`] was called first.
/// For the binaries: see [`say!`].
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

/// Lets SIGPIPE end the program quietly, as Unix tools do, instead of a failed write. For
/// commands that only print; one that must finish a file (a recorder) keeps the default.
pub fn quiet_on_closed_pipe() {
    let _ = signal_hook::flag::register_conditional_default(
        signal_hook::consts::SIGPIPE,
        Arc::new(AtomicBool::new(true)),
    );
}

/// A flag raised by SIGINT or SIGTERM, for a clean stop.
pub fn stop_flag() -> std::io::Result<Arc<AtomicBool>> {
    let stop = Arc::new(AtomicBool::new(false));
    signal_hook::flag::register(signal_hook::consts::SIGINT, stop.clone())?;
    signal_hook::flag::register(signal_hook::consts::SIGTERM, stop.clone())?;
    Ok(stop)
}
