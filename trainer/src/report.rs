//! Reports: fitness per generation, the final population coloured by morphology class
//! (the paper's Fig. 7), and a Table-2-style comparison of phase 1 against phase 1 + 2.
//!
//! One or several runs (directories) at once; with several runs the curves are the mean over
//! runs with a band from the lowest to the highest run.

use crate::chase::{Chase, Spread, Trial, median, spread};
use crate::error::{Result, TrainerError};
use crate::layout::{CHASE_TABLE_FILE, RunDir, SUMMARY_FILE, Targets};
use crate::phase::{PhaseName, Task};
use crate::plot::{plot_err, write_svg};
use crate::store::RunStore;
use plotters::prelude::*;
use robot::body::MorphologyClass;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// One curve set: per run, per generation, (mean, max) of an objective over the population.
type Curves = Vec<Vec<(u32, f64, f64)>>;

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

/// Per generation, the statistic `which` (1 the mean, 2 the max) of each of `runs`.
fn by_generation(runs: &Curves, which: usize) -> BTreeMap<u32, Vec<f64>> {
    let mut by_gen: BTreeMap<u32, Vec<f64>> = BTreeMap::new();
    for p in runs.iter().flatten() {
        by_gen
            .entry(p.0)
            .or_default()
            .push(if which == 2 { p.2 } else { p.1 });
    }
    by_gen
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
    write_svg(path, (800, 480), |root| {
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let mut chart = ChartBuilder::on(root)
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
            let by_gen = by_generation(runs, which);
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
        Ok(())
    })
}

/// Class colours of the scatter plot (the paper's Fig. 7: snakes orange, beyblades blue,
/// others green).
fn class_colour(class: MorphologyClass) -> RGBColor {
    match class {
        MorphologyClass::Snake => RGBColor(242, 153, 74),
        MorphologyClass::Beyblade => RGBColor(47, 128, 237),
        MorphologyClass::CoreOnly => RGBColor(130, 130, 130),
        MorphologyClass::Other => RGBColor(39, 174, 96),
    }
}

/// What `report` wrote and found.
#[derive(Debug, Clone)]
pub struct Report {
    /// Files written.
    pub files: Vec<PathBuf>,
    /// The Table-2-style comparison, as Markdown.
    pub table: String,
    /// The searches and chases of the runs that have them (a sweep's), per run and pooled,
    /// as Markdown.
    pub chase: Option<String>,
}

/// The body whose phase 2 a report shows: `pick` when given (an error when the run did not
/// learn on it), else the run's first pick; `None` when the run has no phase 2.
fn reported_pick(s: &RunStore, pick: Option<u64>) -> Result<Option<u64>> {
    let picks = s.learn_picks()?;
    match pick {
        None => Ok(picks.first().copied()),
        Some(id) if picks.contains(&id) => Ok(Some(id)),
        Some(id) => Err(TrainerError::Params(format!(
            "{} has no phase 2 on body {id} (its phase 2 bodies: {picks:?})",
            s.path().display()
        ))),
    }
}

/// Format of [`SUMMARY_FILE`]; a file of another format is refused.
const SUMMARY_FORMAT: u32 = 1;

/// Everything a report shows of one run but its searches and chases, in a few tens of kB:
/// the run database grows to about 85 MB on the paper preset, so this is what outlives it
/// ([`archive`] writes it beside a copy of the run's `chase_*.json`, and a report reads a
/// directory holding these files as it reads the run).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Format of this file ([`SUMMARY_FORMAT`]).
    pub format: u32,
    /// The parameters the run was made with, as YAML.
    pub params: String,
    /// The body whose phase 2 is summarised, if the run has one.
    pub pick: Option<u64>,
    /// Phase 1 per generation: (generation, population mean, population max) of rotation,
    /// then of follow.
    pub evolve: [Vec<(u32, f64, f64)>; 2],
    /// Phase 2 on `pick`, per task that stored a generation: (generation, mean, max).
    pub learn: BTreeMap<Task, Vec<(u32, f64, f64)>>,
    /// Phase 1's last population: rotation, follow and class of each member with a body.
    pub final_population: Vec<(f64, f64, MorphologyClass)>,
    /// Table 2's figures; none before phase 1 stored a generation.
    pub table2: Option<Table2Figures>,
}

impl RunSummary {
    /// Summarises the run in `s` with phase 2 on body `pick`.
    pub fn of_store(s: &RunStore, pick: Option<u64>) -> Result<RunSummary> {
        let history = s.history(&PhaseName::Evolve)?;
        let mut learn = BTreeMap::new();
        for task in s.params()?.learn.tasks {
            let Some(pick) = pick else { break };
            let h = s.history(&PhaseName::Learn {
                pick,
                task: task.clone(),
            })?;
            if !h.is_empty() {
                learn.insert(task, stats(&h, 0));
            }
        }
        let mut final_population = Vec::new();
        if let Some(state) = s.load_state(&PhaseName::Evolve)? {
            let classes = s.classes(&state.population.iter().map(|i| i.id).collect::<Vec<_>>())?;
            for (i, c) in state.population.iter().zip(classes) {
                if let Some(c) = c {
                    final_population.push((i.evaluation.objectives[0], i.evaluation.objectives[1], c));
                }
            }
        }
        Ok(RunSummary {
            format: SUMMARY_FORMAT,
            params: s.params()?.to_yaml(),
            pick,
            evolve: [stats(&history, 0), stats(&history, 1)],
            learn,
            final_population,
            table2: table2_figures(s, pick)?,
        })
    }

    /// The summary of the run in `dir` with phase 2 on `pick` (or its first pick): from its
    /// database where it has one, else from its [`SUMMARY_FILE`].
    pub fn of_dir(dir: &Path, pick: Option<u64>) -> Result<RunSummary> {
        let run = RunDir::new(dir);
        if run.db().is_file() {
            let s = RunStore::open(dir)?;
            return RunSummary::of_store(&s, reported_pick(&s, pick)?);
        }
        let path = run.summary();
        if !path.is_file() {
            return Err(TrainerError::Params(format!(
                "{} holds neither a run (run.db) nor a run summary ({SUMMARY_FILE})",
                dir.display()
            )));
        }
        let text = std::fs::read_to_string(&path).map_err(|e| TrainerError::Io {
            what: format!("cannot read {}", path.display()),
            source: e,
        })?;
        let bad = |e: String| TrainerError::Params(format!("{}: {e}", path.display()));
        let summary: RunSummary = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
        if summary.format != SUMMARY_FORMAT {
            return Err(bad(format!(
                "summary format {} (this trainer reads format {SUMMARY_FORMAT})",
                summary.format
            )));
        }
        match pick {
            Some(id) if summary.pick != Some(id) => Err(bad(format!(
                "summarises phase 2 on body {:?}, not {id}",
                summary.pick
            ))),
            _ => Ok(summary),
        }
    }
}

/// Copies what a report needs of each of the run directories `runs` (a sweep's done seeds:
/// `sweep::expand_done_runs`) into `out/NAME/`, NAME being the run directory's name: its
/// [`RunSummary`] (phase 2 on its first pick) and its searches and chases (`chase_*.json`).
/// The copy is small enough to commit, and `trainer report out/*` reads it as it reads the
/// runs. An archived run is replaced only by a run of the same parameters. The directories
/// written.
pub fn archive(runs: &[PathBuf], out: &Path) -> Result<Vec<PathBuf>> {
    if let Some(run) = runs.iter().find(|r| crate::overlaps(r, out)) {
        return Err(TrainerError::Params(format!(
            "{} would archive into {}, which it reads; archive into another directory",
            out.display(),
            run.display()
        )));
    }
    let mut planned = Vec::new();
    for run in runs {
        let summary = RunSummary::of_dir(run, None)?;
        let name = run.file_name().ok_or_else(|| {
            TrainerError::Params(format!("{}: a run directory needs a name", run.display()))
        })?;
        let dst = out.join(name);
        if planned.iter().any(|(d, _, _)| d == &dst) {
            return Err(TrainerError::Params(format!(
                "two runs would be archived as {} (name the runs' directories apart)",
                dst.display()
            )));
        }
        if RunDir::new(&dst).summary().is_file() {
            let old = RunSummary::of_dir(&dst, None)?;
            if old.params != summary.params {
                return Err(TrainerError::Params(format!(
                    "{} already archives a run of other parameters than {}",
                    dst.display(),
                    run.display()
                )));
            }
        }
        // Every chase is read and checked before anything is written.
        let mut chases = Vec::new();
        for targets in Targets::ALL {
            if let Some(text) = RunDir::new(run).chase_text(targets)? {
                chases.push((targets, text));
            }
        }
        planned.push((dst, summary, chases));
    }
    for (dst, summary, chases) in &planned {
        std::fs::create_dir_all(dst).map_err(|e| TrainerError::Io {
            what: format!("cannot create {}", dst.display()),
            source: e,
        })?;
        let text = serde_json::to_string(summary).expect("a summary serialises");
        crate::write_atomic(&RunDir::new(dst).summary(), &text)?;
        for (targets, text) in chases {
            crate::write_atomic(&RunDir::new(dst).chase(*targets), text)?;
        }
    }
    Ok(planned.into_iter().map(|(d, _, _)| d).collect())
}

/// Writes the report of `dirs` (run directories, or directories holding a [`RunSummary`] and
/// the chases; a sweep's seeds: `sweep::expand_runs`) into `out`; phase 2 is that of body
/// `pick` in every run, or of each run's first pick.
pub fn report(dirs: &[PathBuf], out: &Path, pick: Option<u64>) -> Result<Report> {
    // Every run summarised (and so checked) before anything is written.
    let runs: Vec<RunSummary> = dirs
        .iter()
        .map(|d| RunSummary::of_dir(d, pick))
        .collect::<Result<_>>()?;
    std::fs::create_dir_all(out).map_err(|e| TrainerError::Io {
        what: format!("cannot create report directory {}", out.display()),
        source: e,
    })?;
    let mut files = Vec::new();
    for (k, (name, unit)) in [("rotation", "rotation (rad)"), ("follow", "follow target (m)")]
        .iter()
        .enumerate()
    {
        let curves: Curves = runs.iter().map(|r| r.evolve[k].clone()).collect();
        let path = out.join(format!("evolve_{name}.svg"));
        fitness_plot(&path, &format!("Phase 1 (NSGA-II): {name}"), unit, &curves)?;
        files.push(path);
    }
    // Phase 2: the reported pick of each run.
    let mut learned: BTreeMap<Task, Curves> = BTreeMap::new();
    for (task, curve) in runs.iter().flat_map(|r| &r.learn) {
        learned.entry(task.clone()).or_default().push(curve.clone());
    }
    for (task, curves) in &learned {
        let path = out.join(format!("learn_{}.svg", task.name()));
        let unit = match task.name() {
            robot::controller::ROTATE => "rotation (rad)",
            robot::controller::FOLLOW => "follow target (m)",
            _ => "objective",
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
    let points: Vec<_> = runs
        .iter()
        .flat_map(|r| r.final_population.iter().copied())
        .collect();
    scatter(&path, &points)?;
    files.push(path);
    let table = table2(&runs, dirs);
    let path = out.join("table2.md");
    crate::write_atomic(&path, &table)?;
    files.push(path);
    let chase = chase_table(dirs)?;
    if let Some(text) = &chase {
        let path = out.join(CHASE_TABLE_FILE);
        crate::write_atomic(&path, text)?;
        files.push(path);
    }
    Ok(Report { files, table, chase })
}

/// The searches and chases of `dirs` (`chase_one.json`, `chase_two.json`, as a sweep writes
/// them): a row per run, the trials of all runs pooled, and the spread of the runs' counts.
fn chase_table(dirs: &[PathBuf]) -> Result<Option<String>> {
    let mut t = String::new();
    for targets in Targets::ALL {
        let (title, paper) = (targets.title(), targets.paper());
        let mut runs = Vec::new();
        for d in dirs {
            if let Some(c) = RunDir::new(d).read_chase(targets)? {
                runs.push((d, c));
            }
        }
        let Some((_, first)) = runs.first() else { continue };
        let (trials, seconds) = (first.params.trials, first.params.seconds);
        let _ = writeln!(
            t,
            "### {title}: {trials} trials of at most {seconds} s per run (the paper's robot: {paper})\n"
        );
        let _ = writeln!(
            t,
            "| run | reached (all targets) | MAE (m) | path (m) | time (s, reached trials) |"
        );
        let _ = writeln!(t, "|---|---|---|---|---|");
        let pm = |s: Spread, digits: usize| format!("{:.digits$} ± {:.digits$}", s.mean, s.std);
        // The time is over reached trials only: none reached, no time.
        let time = |s: Spread, reached: usize| if reached == 0 { "-".into() } else { pm(s, 1) };
        let first_of = |c: &Chase| match c.reached_per_target.as_slice() {
            [first, _, ..] => format!(" (the first target: {first})"),
            _ => String::new(),
        };
        for (d, c) in &runs {
            let _ = writeln!(
                t,
                "| {} | {} of {}{} | {} | {} | {} |",
                d.display(),
                c.successes,
                c.trials.len(),
                first_of(c),
                pm(c.mae, 3),
                pm(c.length, 2),
                time(c.time, c.successes)
            );
        }
        let all: Vec<&Trial> = runs.iter().flat_map(|(_, c)| &c.trials).collect();
        let of = |f: fn(&Trial) -> f64| spread(&all.iter().map(|x| f(x)).collect::<Vec<_>>());
        let times: Vec<f64> = all
            .iter()
            .filter(|x| x.success)
            .filter_map(|x| x.reached.last().copied())
            .collect();
        let counts: Vec<f64> = runs.iter().map(|(_, c)| c.successes as f64).collect();
        let _ = writeln!(
            t,
            "| all {} runs pooled | {} of {} (per run {}) | {} | {} | {} |",
            runs.len(),
            all.iter().filter(|x| x.success).count(),
            all.len(),
            pm(spread(&counts), 1),
            pm(of(|x| x.mae), 3),
            pm(of(|x| x.length), 2),
            time(spread(&times), times.len())
        );
        t.push_str(&median_row(&runs, trials));
        // The paper's bar, 29 of 30, for any number of trials.
        let bar = (29 * trials).div_ceil(30);
        let good = runs.iter().filter(|(_, c)| c.successes >= bar).count();
        let _ = writeln!(
            t,
            "\nRuns whose robot reaches every target in at least {bar} of {trials} trials: {good} of {}.\n",
            runs.len()
        );
    }
    Ok((!t.is_empty()).then_some(t))
}

/// The median run's row of a chase table: each column's median over `runs` taken apart (the
/// issue's targets are on the median run); the time over the runs that reached a target.
fn median_row(runs: &[(&PathBuf, Chase)], trials: usize) -> String {
    let med = |f: fn(&Chase) -> f64| median(&runs.iter().map(|(_, c)| f(c)).collect::<Vec<_>>());
    let reaching: Vec<f64> = runs
        .iter()
        .filter(|(_, c)| c.successes > 0)
        .map(|(_, c)| c.time.mean)
        .collect();
    let time = if reaching.is_empty() {
        "-".into()
    } else {
        format!("{:.1}", median(&reaching))
    };
    format!(
        "| the median run (each column apart) | {} of {trials} | {:.3} | {:.2} | {time} |\n",
        med(|c| c.successes as f64),
        med(|c| c.mae.mean),
        med(|c| c.length.mean),
    )
}

fn scatter(path: &Path, points: &[(f64, f64, MorphologyClass)]) -> Result<()> {
    let e = plot_err(path);
    let range = |f: fn(&(f64, f64, MorphologyClass)) -> f64| {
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
    write_svg(path, (800, 600), |root| {
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let mut chart = ChartBuilder::on(root)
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
        for class in MorphologyClass::ALL {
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
        Ok(())
    })
}

/// One run's figures of Table 2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table2Figures {
    /// Phase-1 generations stored.
    pub generations: u32,
    /// Best rotation and follow of phase 1's final population.
    pub phase1: [f64; 2],
    /// The picked body's own rotation and follow in phase 1, the brain it evolved with (none
    /// without a pick, and in summaries archived before 2026-12-20).
    #[serde(default)]
    pub pick_phase1: Option<[f64; 2]>,
    /// Best learned rotate and follow brains, where phase 2 finished.
    pub learned: [Option<f64>; 2],
    /// Evaluations of phase 1, and of phase 2.
    pub evaluations: [u64; 2],
}

/// The Table 2 figures of the run in `s` with phase 2 on `body`; none before phase 1 has
/// stored a generation.
fn table2_figures(s: &RunStore, body: Option<u64>) -> Result<Option<Table2Figures>> {
    let params = s.params()?;
    let Some(state) = s.load_state(&PhaseName::Evolve)? else {
        return Ok(None);
    };
    let best = |k: usize| {
        state
            .population
            .iter()
            .map(|i| i.evaluation.objectives[k])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let (evals1, _) = s.effort(&PhaseName::Evolve)?;
    let mut learned = [None, None];
    let mut evals2 = 0;
    for (k, task) in Task::paper().into_iter().enumerate() {
        let Some(pick) = body else { break };
        let phase = PhaseName::Learn { pick, task };
        if let Some(st) = s.load_state(&phase)?
            && st.generation >= params.learn.generations
        {
            learned[k] = s.best_ever(&phase)?.map(|i| i.evaluation.objectives[0]);
            evals2 += s.effort(&phase)?.0;
        }
    }
    let pick = body.map(|b| s.individual(b)).transpose()?;
    Ok(Some(Table2Figures {
        generations: state.generation,
        phase1: [best(0), best(1)],
        pick_phase1: pick.map(|i| [i.evaluation.objectives[0], i.evaluation.objectives[1]]),
        learned,
        evaluations: [evals1, evals2],
    }))
}

/// Table 2: best rotation and follow of phase 1's final population (evolution only) against
/// the best brain phase 2 ever evaluated per task (evolution + learning), per run (`runs`,
/// read from `dirs`) and averaged.
fn table2(runs: &[RunSummary], dirs: &[PathBuf]) -> String {
    let rows: Vec<(String, &Table2Figures)> = runs
        .iter()
        .zip(dirs)
        .filter_map(|(r, dir)| {
            let label = match r.pick {
                Some(id) => format!("{} (body {id})", dir.display()),
                None => dir.display().to_string(),
            };
            r.table2.as_ref().map(|f| (label, f))
        })
        .collect();
    let mut t = String::new();
    let _ = writeln!(
        t,
        "Phase 1 only (best of the final population after the run's phase-1 generations) against\n\
         phase 1 + 2 (best learned brain per task on the picked body), as in the paper's Table 2.\n\
         The paper ran phase 1 alone for 500 generations for its left column; here the left column\n\
         is the run's own phase 1, and the evaluation counts say what each column cost. The best of\n\
         phase 1 may be another body than the pick; \"the pick\" is the picked body's own phase-1 brain.\n"
    );
    let _ = writeln!(
        t,
        "| run | phase-1 generations | rotation, phase 1 (rad) | rotation, the pick in phase 1 (rad) | rotation, phase 1+2 (rad) | follow, phase 1 (m) | follow, the pick in phase 1 (m) | follow, phase 1+2 (m) | evaluations phase 1 / phase 2 |"
    );
    let _ = writeln!(t, "|---|---|---|---|---|---|---|---|---|");
    let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    for (run, r) in &rows {
        let pick = |k: usize| f(r.pick_phase1.map(|p| p[k]));
        let _ = writeln!(
            t,
            "| {} | {} | {:.3} | {} | {} | {:.3} | {} | {} | {} / {} |",
            run,
            r.generations,
            r.phase1[0],
            pick(0),
            f(r.learned[0]),
            r.phase1[1],
            pick(1),
            f(r.learned[1]),
            r.evaluations[0],
            r.evaluations[1]
        );
    }
    if rows.len() > 1 {
        let pm = |v: Vec<f64>| {
            if v.is_empty() {
                return "-".to_string();
            }
            let s = spread(&v);
            format!("{:.3} ± {:.3}", s.mean, s.std)
        };
        let p1 = |k: usize| pm(rows.iter().map(|(_, r)| r.phase1[k]).collect());
        let p2 = |k: usize| pm(rows.iter().filter_map(|(_, r)| r.learned[k]).collect());
        // Over every run or none: a mean of the runs that recorded it would be another mean.
        let pick = |k: usize| match rows
            .iter()
            .map(|(_, r)| r.pick_phase1)
            .collect::<Option<Vec<_>>>()
        {
            Some(p) => pm(p.iter().map(|p| p[k]).collect()),
            None => "-".to_string(),
        };
        let _ = writeln!(
            t,
            "| mean ± std of {} runs | | {} | {} | {} | {} | {} | {} | |",
            rows.len(),
            p1(0),
            pick(0),
            p2(0),
            p1(1),
            pick(1),
            p2(1)
        );
    }
    let _ = writeln!(
        t,
        "| the paper (mean of 30 runs) | 300 (phase 1 alone: 500) | 66.38 | | 82 | 2.02 | | 0.72 | |"
    );
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every plot is drawn in memory and written whole: on a full disk (its partial file is
    /// `/dev/full`) the plot is an error naming the file and leaves nothing behind, where it
    /// used to leave a 0-byte SVG; with room it is a whole SVG.
    #[test]
    fn a_plot_on_a_full_disk_is_an_error_and_leaves_no_file() {
        let dir = std::env::temp_dir().join(format!("multibrain_plots_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let curves: Curves = vec![vec![(0, 1.0, 2.0), (1, 1.5, 3.0)]];
        let points = [(1.0, 0.5, MorphologyClass::Snake)];
        type Plot<'a> = Box<dyn Fn(&Path) -> Result<()> + 'a>;
        let plots: [(&str, Plot); 3] = [
            ("fitness", Box::new(|p| fitness_plot(p, "t", "rad", &curves))),
            ("scatter", Box::new(|p| scatter(p, &points))),
            (
                "histogram",
                Box::new(|p| crate::chase::histogram(p, "m", &[0.5, 1.0, 1.5])),
            ),
        ];
        for (name, plot) in &plots {
            let path = dir.join(format!("{name}.svg"));
            std::os::unix::fs::symlink("/dev/full", path.with_extension("partial")).unwrap();
            let e = plot(&path).unwrap_err().to_string();
            assert!(
                e.contains(&format!("cannot write {}", path.display())),
                "{name}: {e}"
            );
            assert!(!path.exists(), "{name}: {e}");
            assert!(
                std::fs::symlink_metadata(path.with_extension("partial")).is_err(),
                "{name}"
            );
            plot(&path).unwrap();
            let svg = std::fs::read_to_string(&path).unwrap();
            assert!(
                svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
                "{name}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
