//! Reports: fitness per generation, the final population coloured by morphology class
//! (the paper's Fig. 7), and a Table-2-style comparison of phase 1 against phase 1 + 2.
//!
//! One or several runs (directories) at once; with several runs the curves are the mean over
//! runs with a band from the lowest to the highest run.

use crate::error::{Result, TrainerError};
use crate::evaluate::Task;
use crate::run::{EVOLVE, learn_phase, learn_picks};
use crate::store::RunStore;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// One curve set: per run, per generation, (mean, max) of an objective over the population.
type Curves = Vec<Vec<(u32, f64, f64)>>;

/// Turns a plotting error for `path` into the trainer's I/O error.
pub(crate) fn plot_err(path: &Path) -> impl Fn(String) -> TrainerError + '_ {
    move |e| TrainerError::Io {
        what: format!("cannot draw {}", path.display()),
        source: std::io::Error::other(e),
    }
}

fn stats(history: &[(u32, Vec<Vec<f64>>)], k: usize) -> Vec<(u32, f64, f64)> {
    history
        .iter()
        .map(|(g, pop)| {
            let v: Vec<f64> = pop.iter().map(|o| o[k]).collect();
            let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
            let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (*g, mean, max)
        })
        .collect()
}

/// Draws mean and max per generation of one objective across `runs`.
fn fitness_plot(path: &Path, title: &str, unit: &str, runs: &Curves) -> Result<()> {
    let e = plot_err(path);
    let gens = runs
        .iter()
        .flat_map(|r| r.iter().map(|p| p.0))
        .max()
        .unwrap_or(0)
        .max(1);
    let values = runs.iter().flat_map(|r| r.iter().flat_map(|p| [p.1, p.2]));
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else {
        (lo.min(0.0), lo.max(0.0) + 1.0)
    };
    let pad = 0.05 * (hi - lo);
    let root = SVGBackend::new(path, (800, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0u32..gens, (lo - pad)..(hi + pad))
        .map_err(|x| e(x.to_string()))?;
    chart
        .configure_mesh()
        .x_desc("generation")
        .y_desc(unit)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    for (which, colour, name) in [(2usize, RED, "max"), (1, BLUE, "mean")] {
        // Per generation across runs: mean, min, max of the statistic.
        let mut by_gen: BTreeMap<u32, Vec<f64>> = BTreeMap::new();
        for r in runs {
            for p in r {
                by_gen
                    .entry(p.0)
                    .or_default()
                    .push(if which == 2 { p.2 } else { p.1 });
            }
        }
        if runs.len() > 1 {
            let upper: Vec<(u32, f64)> = by_gen
                .iter()
                .map(|(g, v)| (*g, v.iter().copied().fold(f64::NEG_INFINITY, f64::max)))
                .collect();
            let lower: Vec<(u32, f64)> = by_gen
                .iter()
                .rev()
                .map(|(g, v)| (*g, v.iter().copied().fold(f64::INFINITY, f64::min)))
                .collect();
            chart
                .draw_series(std::iter::once(Polygon::new(
                    upper.into_iter().chain(lower).collect::<Vec<_>>(),
                    colour.mix(0.15).filled(),
                )))
                .map_err(|x| e(x.to_string()))?;
        }
        let line: Vec<(u32, f64)> = by_gen
            .iter()
            .map(|(g, v)| (*g, v.iter().sum::<f64>() / v.len() as f64))
            .collect();
        chart
            .draw_series(LineSeries::new(line, colour.stroke_width(2)))
            .map_err(|x| e(x.to_string()))?
            .label(if runs.len() > 1 {
                format!("{name} (mean of {} runs, band min-max)", runs.len())
            } else {
                name.to_string()
            })
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))
}

/// Class colours of the scatter plot.
fn class_colour(class: &str) -> RGBColor {
    match class {
        "snake" => RGBColor(242, 153, 74),
        "beyblade" => RGBColor(47, 128, 237),
        "core_only" => RGBColor(130, 130, 130),
        _ => RGBColor(39, 174, 96),
    }
}

/// What `report` wrote and found.
#[derive(Debug, Clone)]
pub struct Report {
    /// Files written.
    pub files: Vec<PathBuf>,
    /// The Table-2-style comparison, as Markdown.
    pub table: String,
}

/// The body whose phase 2 a report shows: `pick` when given (an error when the run did not
/// learn on it), else the run's first pick; `None` when the run has no phase 2.
fn reported_pick(s: &RunStore, pick: Option<u64>) -> Result<Option<u64>> {
    let picks = learn_picks(s)?;
    match pick {
        None => Ok(picks.first().copied()),
        Some(id) if picks.contains(&id) => Ok(Some(id)),
        Some(id) => Err(TrainerError::Params(format!(
            "{} has no phase 2 on body {id} (its phase 2 bodies: {picks:?})",
            s.path().display()
        ))),
    }
}

/// Writes the report of `dirs` (one or several runs) into `out`; phase 2 is that of body
/// `pick` in every run, or of each run's first pick.
pub fn report(dirs: &[PathBuf], out: &Path, pick: Option<u64>) -> Result<Report> {
    std::fs::create_dir_all(out).map_err(|e| TrainerError::Io {
        what: format!("cannot create report directory {}", out.display()),
        source: e,
    })?;
    let stores: Vec<RunStore> = dirs.iter().map(|d| RunStore::open(d)).collect::<Result<_>>()?;
    // Each run's phase-2 body, resolved once (and checked before anything is written).
    let picks: Vec<Option<u64>> = stores
        .iter()
        .map(|s| reported_pick(s, pick))
        .collect::<Result<_>>()?;
    let mut files = Vec::new();
    let histories: Vec<_> = stores.iter().map(|s| s.history(EVOLVE)).collect::<Result<_>>()?;
    for (k, (name, unit)) in [("rotation", "rotation (rad)"), ("follow", "follow target (m)")]
        .iter()
        .enumerate()
    {
        let curves: Curves = histories.iter().map(|h| stats(h, k)).collect();
        let path = out.join(format!("evolve_{name}.svg"));
        fitness_plot(&path, &format!("Phase 1 (NSGA-II): {name}"), unit, &curves)?;
        files.push(path);
    }
    // Phase 2: the reported pick of each run.
    let mut learned: BTreeMap<Task, Curves> = BTreeMap::new();
    for (s, body) in stores.iter().zip(&picks) {
        if let Some(pick) = *body {
            for task in Task::ALL {
                let h = s.history(&learn_phase(pick, task))?;
                if !h.is_empty() {
                    learned.entry(task).or_default().push(stats(&h, 0));
                }
            }
        }
    }
    for (task, curves) in &learned {
        let path = out.join(format!("learn_{}.svg", task.name()));
        let unit = if *task == Task::Rotate {
            "rotation (rad)"
        } else {
            "follow target (m)"
        };
        fitness_plot(
            &path,
            &format!("Phase 2 (learning): {}", task.name()),
            unit,
            curves,
        )?;
        files.push(path);
    }
    // Final population scatter by class (Fig. 7).
    let path = out.join("final_population.svg");
    let mut points: Vec<(f64, f64, String)> = Vec::new();
    for s in &stores {
        if let Some(state) = s.load_state(EVOLVE)? {
            let classes = s.classes(&state.population.iter().map(|i| i.id).collect::<Vec<_>>())?;
            for (i, c) in state.population.iter().zip(classes) {
                points.push((i.evaluation.objectives[0], i.evaluation.objectives[1], c));
            }
        }
    }
    scatter(&path, &points)?;
    files.push(path);
    let table = table2(&stores, dirs, &picks)?;
    let path = out.join("table2.md");
    std::fs::write(&path, &table).map_err(|e| TrainerError::Io {
        what: format!("cannot write {}", path.display()),
        source: e,
    })?;
    files.push(path);
    Ok(Report { files, table })
}

fn scatter(path: &Path, points: &[(f64, f64, String)]) -> Result<()> {
    let e = plot_err(path);
    let range = |f: fn(&(f64, f64, String)) -> f64| {
        let (lo, hi) = points
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        if lo.is_finite() && hi > lo {
            let p = 0.05 * (hi - lo);
            (lo - p)..(hi + p)
        } else {
            let c = if lo.is_finite() { lo } else { 0.0 };
            (c - 1.0)..(c + 1.0)
        }
    };
    let root = SVGBackend::new(path, (800, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
    let mut chart = ChartBuilder::on(&root)
        .caption("Final phase-1 population by morphology class", ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(range(|p| p.0), range(|p| p.1))
        .map_err(|x| e(x.to_string()))?;
    chart
        .configure_mesh()
        .x_desc("rotation (rad)")
        .y_desc("follow target (m)")
        .draw()
        .map_err(|x| e(x.to_string()))?;
    for class in ["snake", "beyblade", "other", "core_only"] {
        let colour = class_colour(class);
        let mine: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.2 == class)
            .map(|p| (p.0, p.1))
            .collect();
        if mine.is_empty() {
            continue;
        }
        chart
            .draw_series(mine.iter().map(|&(x, y)| Circle::new((x, y), 4, colour.filled())))
            .map_err(|x| e(x.to_string()))?
            .label(format!("{class} ({})", mine.len()))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, colour.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|x| e(x.to_string()))?;
    root.present().map_err(|x| e(x.to_string()))
}

/// Table 2: best rotation and follow of phase 1's final population (evolution only) against
/// the best brain phase 2 ever evaluated per task (evolution + learning), per run and averaged.
fn table2(stores: &[RunStore], dirs: &[PathBuf], picks: &[Option<u64>]) -> Result<String> {
    let mut rows = Vec::new();
    for ((s, dir), &body) in stores.iter().zip(dirs).zip(picks) {
        let params = s.params()?;
        let Some(state) = s.load_state(EVOLVE)? else {
            continue;
        };
        let best = |k: usize| {
            state
                .population
                .iter()
                .map(|i| i.evaluation.objectives[k])
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let (evals1, _) = s.effort(EVOLVE)?;
        let mut learned = [None, None];
        let mut evals2 = 0;
        if let Some(pick) = body {
            for (k, task) in Task::ALL.into_iter().enumerate() {
                let phase = learn_phase(pick, task);
                if let Some(st) = s.load_state(&phase)?
                    && st.generation >= params.learn.generations
                {
                    learned[k] = s.best_ever(&phase)?.map(|i| i.evaluation.objectives[0]);
                    evals2 += s.effort(&phase)?.0;
                }
            }
        }
        rows.push((
            match body {
                Some(id) => format!("{} (body {id})", dir.display()),
                None => dir.display().to_string(),
            },
            state.generation,
            [best(0), best(1)],
            learned,
            evals1,
            evals2,
        ));
    }
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Phase 1 only (best of the final population after the run's phase-1 generations) against\n\
         phase 1 + 2 (best learned brain per task on the picked body), as in the paper's Table 2.\n\
         The paper ran phase 1 alone for 500 generations for its left column; here the left column\n\
         is the run's own phase 1, and the evaluation counts say what each column cost.\n"
    );
    let _ = writeln!(
        t,
        "| run | phase-1 generations | rotation, phase 1 (rad) | rotation, phase 1+2 (rad) | follow, phase 1 (m) | follow, phase 1+2 (m) | evaluations phase 1 / phase 2 |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|");
    let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    for (dir, g, p1, p2, e1, e2) in &rows {
        let _ = writeln!(
            t,
            "| {dir} | {g} | {:.3} | {} | {:.3} | {} | {e1} / {e2} |",
            p1[0],
            f(p2[0]),
            p1[1],
            f(p2[1])
        );
    }
    if rows.len() > 1 {
        let n = rows.len() as f64;
        let mean = |k: usize| rows.iter().map(|r| r.2[k]).sum::<f64>() / n;
        let mean2 = |k: usize| {
            let v: Vec<f64> = rows.iter().filter_map(|r| r.3[k]).collect();
            (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
        };
        let _ = writeln!(
            t,
            "| mean of {} runs | | {:.3} | {} | {:.3} | {} | |",
            rows.len(),
            mean(0),
            f(mean2(0)),
            mean(1),
            f(mean2(1))
        );
    }
    Ok(t)
}
