//! The SVG plumbing every plot of the crate shares (reports, chases): drawing into a string
//! and writing it whole, and plotting errors as the crate's I/O errors.

use crate::error::{Result, TrainerError};
use plotters::prelude::*;
use std::path::Path;

/// Turns a plotting error for `path` into the trainer's I/O error.
pub fn plot_err(path: &Path) -> impl Fn(String) -> TrainerError + '_ {
    move |e| TrainerError::Io {
        what: format!("cannot draw {}", path.display()),
        source: std::io::Error::other(e),
    }
}

/// Draws an SVG of `size` (pixels) with `draw` and writes it to `path` whole
/// ([`crate::write_atomic`]): a full disk is an error and leaves no empty or partial file.
pub fn write_svg(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<SVGBackend<'_>, plotters::coord::Shift>) -> Result<()>,
) -> Result<()> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        draw(&root)?;
        root.present().map_err(|x| plot_err(path)(x.to_string()))?;
    }
    crate::write_atomic(path, &text)
}
