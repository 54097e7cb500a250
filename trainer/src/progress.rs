//! Progress of a run as it goes. The library reports it to a [`Progress`] the caller supplies
//! and prints nothing itself; [`Terminal`] is the command line's (a bar on standard error and
//! a line per generation on standard output), [`Silent`] hears nothing.

use crate::phase::PhaseName;
use crate::store::GenerationStats;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::fmt;
use std::sync::Mutex;

/// What a run reports. Every method has an empty default.
pub trait Progress: Sync {
    /// A generation starts.
    fn generation_started(&self, _start: &GenerationStart) {}
    /// One evaluation of the generation in flight finished (called from any thread).
    fn evaluated(&self) {}
    /// A generation is stored.
    fn generation_done(&self, _summary: &GenerationSummary) {}
    /// A phase has run to its last generation.
    fn phase_done(&self, _phase: &PhaseName) {}
}

/// Hears nothing (scripts, `--quiet`, the seeds of a sweep).
pub struct Silent;

impl Progress for Silent {}

/// A generation about to run.
#[derive(Debug, Clone, PartialEq)]
pub struct GenerationStart {
    /// The phase.
    pub phase: PhaseName,
    /// The generation (0: the initial population).
    pub generation: u32,
    /// The phase's last generation.
    pub generations: u32,
    /// Evaluations this generation makes.
    pub evaluations: usize,
    /// Seconds the phase has left, from the generations run so far in this process (none
    /// before the first has finished).
    pub eta: Option<f64>,
}

/// A stored generation: its population's objectives and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct GenerationSummary {
    /// The phase.
    pub phase: PhaseName,
    /// The generation.
    pub generation: u32,
    /// Per objective: its name, the population's best and mean.
    pub objectives: Vec<(String, f64, f64)>,
    /// Members the physics guard declared invalid.
    pub invalid: usize,
    /// Evaluations and seconds.
    pub stats: GenerationStats,
}

impl fmt::Display for GenerationSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} gen {:>3}:", self.phase, self.generation)?;
        for (name, best, mean) in &self.objectives {
            write!(f, "  {name} best {best:8.3} mean {mean:8.3}")?;
        }
        if self.invalid > 0 {
            write!(f, "  ({} invalid)", self.invalid)?;
        }
        let s = self.stats;
        write!(
            f,
            "  [{} evaluations in {:.1} s, {:.1}/s]",
            s.evaluations,
            s.seconds,
            s.evaluations as f64 / s.seconds.max(1e-9)
        )
    }
}

/// The command line's progress: a bar of the generation in flight on standard error, and each
/// generation's summary line on standard output.
#[derive(Default)]
pub struct Terminal {
    bar: Mutex<Option<ProgressBar>>,
}

impl Terminal {
    fn with_bar(&self, f: impl FnOnce(&ProgressBar)) {
        let mut bar = self.bar.lock().expect("no panics hold it");
        f(bar.get_or_insert_with(|| {
            let b = ProgressBar::with_draw_target(Some(0), ProgressDrawTarget::stderr());
            b.set_style(
                ProgressStyle::with_template(
                    "{prefix} [{bar:30}] {pos}/{len} evaluations, {per_sec}, ETA {eta} (whole phase {msg})",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            b
        }));
    }
}

impl Progress for Terminal {
    fn generation_started(&self, g: &GenerationStart) {
        self.with_bar(|bar| {
            bar.reset();
            bar.set_length(g.evaluations as u64);
            bar.set_prefix(format!(
                "{} generation {}/{}",
                g.phase, g.generation, g.generations
            ));
            bar.set_message(match g.eta {
                Some(s) => format!("ETA {}", human(s)),
                None => "ETA after this generation".to_string(),
            });
        });
    }

    fn evaluated(&self) {
        self.with_bar(|bar| bar.inc(1));
    }

    fn generation_done(&self, summary: &GenerationSummary) {
        self.with_bar(|bar| bar.suspend(|| crate::say!("{summary}")));
    }

    fn phase_done(&self, _phase: &PhaseName) {
        if let Some(bar) = self.bar.lock().expect("no panics hold it").take() {
            bar.finish_and_clear();
        }
    }
}

/// Seconds for a person: `42s`, `3m05s`, `2h10m`.
pub fn human(seconds: f64) -> String {
    let s = seconds.round() as u64;
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, s % 3600 / 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::phase::Task;

    #[test]
    fn a_summary_line_names_phase_objectives_and_cost() {
        let s = GenerationSummary {
            phase: PhaseName::Learn {
                pick: 7,
                task: Task::follow(),
            },
            generation: 3,
            objectives: vec![("follow".into(), 0.5, 0.25)],
            invalid: 2,
            stats: GenerationStats {
                evaluations: 50,
                seconds: 2.0,
            },
        };
        assert_eq!(
            s.to_string(),
            "learn/7/follow gen   3:  follow best    0.500 mean    0.250  (2 invalid)  [50 evaluations in 2.0 s, 25.0/s]"
        );
    }
}
