//! Running the phases against the run database: start, resume, learn; progress output.

use crate::encoding::{BodyEncoding, BrainEncoding};
use crate::error::{Result, TrainerError};
use crate::evaluate::{Evaluation, Task, evaluate};
use crate::evolution::{Individual, Phase, State, Survivors};
use crate::neat::Genome;
use crate::params::{ExperimentParams, PhaseParams};
use crate::store::{GenerationStats, RunLock, RunStore};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use robot::body::{Body, Descriptors};
use std::path::Path;
use std::time::Instant;

/// The phase-1 name in the database.
pub const EVOLVE: &str = "evolve";

/// The database name of the phase-2 phase learning `task` on the body of individual `pick`.
pub fn learn_phase(pick: u64, task: Task) -> String {
    format!("learn/{pick}/{}", task.name())
}

/// How a command runs: threads and output.
#[derive(Debug, Clone, Copy)]
pub struct RunOptions {
    /// Evaluation threads (0: one per core).
    pub threads: usize,
    /// No progress bar and no per-generation lines.
    pub quiet: bool,
}

/// A thread pool of `threads` (0: one per core).
pub fn pool(threads: usize) -> Result<rayon::ThreadPool> {
    check_threads(threads)?;
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| TrainerError::InvalidParams {
            name: "--threads".into(),
            problem: e.to_string(),
        })
}

/// A thread count is 0 (one per core) to 1024.
fn check_threads(threads: usize) -> Result<()> {
    if threads > 1024 {
        return Err(TrainerError::InvalidParams {
            name: "--threads".into(),
            problem: format!("must be 0 (one per core) to 1024, found {threads}"),
        });
    }
    Ok(())
}

/// Starts a new run in `dir` and runs phase 1 to the end.
pub fn start(dir: &Path, params: &ExperimentParams, opts: RunOptions) -> Result<()> {
    params.validate()?;
    check_threads(opts.threads)?;
    let _lock = RunLock::acquire(dir)?;
    let mut store = RunStore::create(dir, params)?;
    evolve(&mut store, params, opts)
}

/// Continues the run in `dir`: phase 1 if unfinished, then any phase-2 learning left unfinished.
pub fn resume(dir: &Path, opts: RunOptions) -> Result<()> {
    let mut store = RunStore::open(dir)?;
    let _lock = RunLock::acquire(dir)?;
    let params = store.params()?;
    let mut did = false;
    if !finished(&store, EVOLVE, params.evolve.generations)? {
        evolve(&mut store, &params, opts)?;
        did = true;
    }
    for pick in learn_picks(&store)? {
        let mut complete = true;
        for t in Task::ALL {
            complete &= finished(&store, &learn_phase(pick, t), params.learn.generations)?;
        }
        if !complete {
            learn_on(&mut store, &params, pick, opts)?;
            did = true;
        }
    }
    if !did && !opts.quiet {
        println!("{}: nothing to resume, every phase is complete", dir.display());
    }
    Ok(())
}

/// Phase 2 on the body of phase-1 individual `pick`: one brain per task.
pub fn learn(dir: &Path, pick: u64, opts: RunOptions) -> Result<()> {
    let mut store = RunStore::open(dir)?;
    let _lock = RunLock::acquire(dir)?;
    let params = store.params()?;
    if !finished(&store, EVOLVE, params.evolve.generations)? {
        return Err(TrainerError::InvalidParams {
            name: "--pick".into(),
            problem: "phase 1 of this run is not finished; run `trainer resume` first".into(),
        });
    }
    match store.phase_of(pick)? {
        Some(p) if p == EVOLVE => {}
        _ => {
            return Err(TrainerError::InvalidParams {
                name: "--pick".into(),
                problem: format!("{pick} is not a phase-1 individual of this run (see `trainer front`)"),
            });
        }
    }
    hinged(&body_of(&store, &params, pick)?, pick)?; // before anything is recorded
    let mut picks = learn_picks(&store)?;
    if !picks.contains(&pick) {
        picks.push(pick);
        store.set_meta("learn", &serde_json::to_string(&picks).expect("ids serialise"))?;
    }
    learn_on(&mut store, &params, pick, opts)
}

/// Phase-1 individuals whose bodies phase 2 has been started on, in order.
pub fn learn_picks(store: &RunStore) -> Result<Vec<u64>> {
    let text = store.meta("learn")?.unwrap_or_else(|| "[]".into());
    serde_json::from_str(&text).map_err(|e| TrainerError::Store {
        path: store.path().display().to_string(),
        problem: format!("corrupt `learn` record: {e}"),
    })
}

/// True when `phase` has stored its last generation.
pub fn finished(store: &RunStore, phase: &str, generations: u32) -> Result<bool> {
    Ok(store.last_generation(phase)?.is_some_and(|g| g >= generations))
}

/// The body of a phase-1 individual.
pub fn body_of(store: &RunStore, params: &ExperimentParams, id: u64) -> Result<Body> {
    let ind = store.individual(id)?;
    let genome = ind.body.ok_or_else(|| TrainerError::InvalidParams {
        name: "--id".into(),
        problem: format!("individual {id} has no body genome (it is from phase 2)"),
    })?;
    Ok(params.body.develop(&genome))
}

fn evolve(store: &mut RunStore, params: &ExperimentParams, opts: RunOptions) -> Result<()> {
    let (body_enc, brain_enc, ev) = (&params.body, &params.brain, &params.evaluation);
    let evaluate_fn = |body: Option<&Genome>, brain: &Genome| -> Evaluation {
        let body = body_enc.develop(body.expect("phase 1 evolves bodies"));
        evaluate(&body, brain_enc.develop(brain, &body), None, ev)
    };
    let body_enc: BodyEncoding = body_enc.clone();
    run_phase(
        store,
        EVOLVE,
        params,
        &params.evolve,
        true,
        Survivors::Nsga2,
        &evaluate_fn,
        0,
        &["rotation", "follow"],
        move |g: &Genome| Descriptors::of(&body_enc.develop(g)),
        opts,
    )?;
    Ok(())
}

/// Phase 2 needs a body with hinges: a brain to learn.
fn hinged(body: &Body, pick: u64) -> Result<()> {
    if body.hinge_count() == 0 {
        return Err(TrainerError::InvalidParams {
            name: "--pick".into(),
            problem: format!("individual {pick}'s body has no hinges: there is no brain to learn"),
        });
    }
    Ok(())
}

fn learn_on(store: &mut RunStore, params: &ExperimentParams, pick: u64, opts: RunOptions) -> Result<()> {
    let body = body_of(store, params, pick)?;
    hinged(&body, pick)?;
    let brain_enc: &BrainEncoding = &params.brain;
    for task in Task::ALL {
        let phase = learn_phase(pick, task);
        let evaluate_fn = |_: Option<&Genome>, brain: &Genome| -> Evaluation {
            evaluate(
                &body,
                brain_enc.develop(brain, &body),
                Some(task),
                &params.evaluation,
            )
        };
        let first_id = store.next_id()?;
        run_phase(
            store,
            &phase,
            params,
            &params.learn,
            false,
            Survivors::Tournament(params.learn.tournament),
            &evaluate_fn,
            first_id,
            &[task.name()],
            |_: &Genome| unreachable!("phase 2 has no body genomes"),
            opts,
        )?;
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn run_phase(
    store: &mut RunStore,
    name: &str,
    params: &ExperimentParams,
    sizes: &PhaseParams,
    evolve_body: bool,
    survivors: Survivors,
    evaluate_fn: &(dyn Fn(Option<&Genome>, &Genome) -> Evaluation + Sync),
    first_id: u64,
    objectives: &[&str],
    describe: impl Fn(&Genome) -> Descriptors,
    opts: RunOptions,
) -> Result<State> {
    let bar = if opts.quiet {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::with_draw_target(Some(0), ProgressDrawTarget::stderr());
        b.set_style(
            ProgressStyle::with_template(
                "{prefix} [{bar:30}] {pos}/{len} evaluations, {per_sec}, ETA {eta} (whole phase {msg})",
            )
            .expect("a valid template")
            .progress_chars("=> "),
        );
        b
    };
    let tick = || bar.inc(1);
    let phase = Phase {
        name: name.to_string(),
        seed: params.seed,
        sizes: sizes.clone(),
        neat: params.neat.clone(),
        evolve_body,
        survivors,
        evaluate: evaluate_fn,
        progress: &tick,
    };
    let pool = pool(opts.threads)?;
    let mut state = store.load_state(name)?;
    let phase_started = Instant::now();
    let mut done_here = 0u32;
    let gens = sizes.generations;
    loop {
        if let Some(s) = &state
            && s.generation >= gens
        {
            break;
        }
        let generation = state.as_ref().map_or(0, |s| s.generation + 1);
        let evaluations = if generation == 0 {
            sizes.population
        } else {
            sizes.offspring
        };
        bar.reset();
        bar.set_length(evaluations as u64);
        bar.set_prefix(format!("{name} generation {generation}/{gens}"));
        if done_here > 0 {
            let per_gen = phase_started.elapsed().as_secs_f64() / f64::from(done_here);
            let left = per_gen * f64::from(gens + 1 - generation);
            bar.set_message(format!("ETA {}", human(left)));
        } else {
            bar.set_message("ETA after this generation".to_string());
        }
        let t0 = Instant::now();
        let (next, born): (State, Vec<Individual>) = pool.install(|| match &state {
            None => {
                let s = phase.initial(first_id);
                let born = s.population.clone();
                (s, born)
            }
            Some(s) => phase.step(s),
        });
        let stats = GenerationStats {
            evaluations,
            seconds: t0.elapsed().as_secs_f64(),
        };
        store.save_generation(name, &next, &born, stats, &describe)?;
        done_here += 1;
        if !opts.quiet {
            let line = summary_line(name, &next, objectives, stats);
            bar.suspend(|| println!("{line}"));
        }
        state = Some(next);
    }
    bar.finish_and_clear();
    Ok(state.expect("the loop ran or the phase was complete"))
}

fn summary_line(name: &str, state: &State, objectives: &[&str], stats: GenerationStats) -> String {
    let mut line = format!("{name} gen {:>3}:", state.generation);
    for (k, o) in objectives.iter().enumerate() {
        let v: Vec<f64> = state
            .population
            .iter()
            .map(|i| i.evaluation.objectives[k])
            .collect();
        let best = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        line += &format!("  {o} best {best:8.3} mean {mean:8.3}");
    }
    let invalid = state.population.iter().filter(|i| !i.evaluation.valid).count();
    if invalid > 0 {
        line += &format!("  ({invalid} invalid)");
    }
    line + &format!(
        "  [{} evaluations in {:.1} s, {:.1}/s]",
        stats.evaluations,
        stats.seconds,
        stats.evaluations as f64 / stats.seconds.max(1e-9)
    )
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
