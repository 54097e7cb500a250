//! Running the phases against the run database: start, resume, learn.

use crate::encoding::BrainEncoding;
use crate::error::{PickError, Result, TrainerError};
use crate::evaluate::{Evaluation, Job, evaluate, robot_controller};
use crate::evolution::{Individual, Phase, State, Survivors};
use crate::params::{BrainSearch, ExperimentParams};
use crate::phase::{PhaseName, Task};
use crate::progress::{GenerationStart, GenerationSummary, Progress, Silent};
use crate::store::{DB_FILE, GenerationStats, RunLock, RunStore};
use crate::task::TaskSpec;
use evo::neat::Genome;
use robot::body::{Body, Descriptors};
use robot::brain::CpgWeights;
use std::collections::BTreeSet;
use std::path::Path;
use std::time::Instant;

/// How a command runs: its threads, and who hears of its progress.
#[derive(Clone, Copy)]
pub struct RunOptions<'a> {
    /// Evaluation threads (0: one per core).
    pub threads: usize,
    /// Told of each generation as it starts, evaluates and is stored.
    pub progress: &'a dyn Progress,
}

impl RunOptions<'static> {
    /// `threads`, and no one told of the progress.
    pub fn silent(threads: usize) -> Self {
        RunOptions {
            threads,
            progress: &Silent,
        }
    }
}

/// A thread pool of `threads` (0: one per core).
pub fn pool(threads: usize) -> Result<rayon::ThreadPool> {
    check_threads(threads)?;
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| TrainerError::InvalidParams {
            name: "threads".into(),
            problem: e.to_string(),
        })
}

/// A thread count is 0 (one per core) to 1024.
fn check_threads(threads: usize) -> Result<()> {
    if threads > 1024 {
        return Err(TrainerError::InvalidParams {
            name: "threads".into(),
            problem: format!("must be 0 (one per core) to 1024, found {threads}"),
        });
    }
    Ok(())
}

/// Starts a new run in `dir` and runs phase 1 to the end.
pub fn start(dir: &Path, params: &ExperimentParams, opts: RunOptions) -> Result<()> {
    params.validate()?;
    if params.learn.search != BrainSearch::Cppn {
        return Err(TrainerError::InvalidParams {
            name: "learn.search".into(),
            problem: "the protocol learns its brains with the paper's CPPN; `cma` is for `trainer extend`"
                .into(),
        });
    }
    check_threads(opts.threads)?;
    let _lock = RunLock::acquire(dir)?;
    let mut store = RunStore::create(dir, params)?;
    evolve(&mut store, params, opts)
}

/// Forks the run in `src` into a new run directory `dst` under `params` (with the run's own
/// seed), which may differ from the run's parameters only in what phase 2's follow task alone
/// reads ([`crate::params::EvaluationParams::without_follow_only`]). Phase 1 and the rotate
/// tasks are copied, since they are what a fresh run of `params` computes; the follow tasks
/// are dropped, so that [`resume`] learns only the follow brains, from the ids and generation
/// seeds a fresh run would use. Works on a run being written (it copies a committed
/// snapshot). Returns the phases dropped.
pub fn fork(src: &Path, params: &ExperimentParams, dst: &Path) -> Result<Vec<PhaseName>> {
    let store = RunStore::open(src)?;
    let own = store.params()?;
    let params = ExperimentParams {
        seed: own.seed,
        ..params.clone()
    };
    params.validate()?;
    let shared = |p: &ExperimentParams| ExperimentParams {
        evaluation: p.evaluation.without_follow_only(),
        ..p.clone()
    };
    let (new, old) = (shared(&params).to_yaml(), shared(&own).to_yaml());
    if new != old {
        let (n, o) = new
            .lines()
            .zip(old.lines())
            .find(|(n, o)| n != o)
            .unwrap_or_default();
        return Err(TrainerError::Params(format!(
            "{} was made with parameters that differ in more than what only phase 2's follow \
             task reads (evaluation.sight, chase_target, follow_alone): `{}` where the run has \
             `{}`; start a new run instead",
            src.display(),
            n.trim(),
            o.trim()
        )));
    }
    let drop: Vec<PhaseName> = store
        .learn_picks()?
        .into_iter()
        .map(|pick| PhaseName::Learn {
            pick,
            task: Task::follow(),
        })
        .collect();
    let _lock = RunLock::acquire(dst)?;
    store.fork(dst, &params, &drop)?;
    Ok(drop)
}

/// What [`checkpoint`] wrote.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Checkpoint {
    /// Individuals whose genomes it keeps.
    pub kept: usize,
    /// Individuals it records (all the run's).
    pub individuals: usize,
    /// Bytes of the run's database and of the checkpoint's.
    pub bytes: (u64, u64),
}

/// Writes a checkpoint of the run in `src` into the run directory `dst`: the run, small enough
/// to commit, that [`resume`] (or a sweep, as a seed's directory) continues to the result
/// `src` would reach. It keeps every individual's record (objectives, class, descriptors: all
/// a report reads) and the genomes of those that the rest of the run can read: each phase's
/// last population, each phase's best ever and the phase-1 picks. Works on a run being
/// written (it reads a committed snapshot); replaces an earlier checkpoint of the same run in
/// `dst`, and nothing else.
pub fn checkpoint(src: &Path, dst: &Path) -> Result<Checkpoint> {
    let store = RunStore::open(src)?;
    if crate::overlaps(src, dst) {
        return Err(TrainerError::Params(format!(
            "{} is the run itself, inside it or holds it; checkpoint it into another directory",
            dst.display()
        )));
    }
    if dst.join(DB_FILE).exists() {
        let there = RunStore::open(dst)?;
        if !there.is_checkpoint()? || there.params_text()? != store.params_text()? {
            return Err(TrainerError::Store {
                path: there.path().display().to_string(),
                problem: format!(
                    "holds a run that is not an earlier checkpoint of {}; choose another --out",
                    src.display()
                ),
            });
        }
    }
    let _lock = RunLock::acquire(dst)?;
    let (kept, individuals) = store.checkpoint(dst, |snap| {
        let mut keep: BTreeSet<u64> = snap.learn_picks()?.into_iter().collect();
        for phase in snap.phases()? {
            let state = snap.load_state(&phase)?.expect("a phase listed has a generation");
            keep.extend(state.population.iter().map(|i| i.id));
            keep.extend(snap.best_ever(&phase)?.map(|i| i.id));
        }
        Ok(keep)
    })?;
    let size = |d: &Path| std::fs::metadata(d.join(DB_FILE)).map_or(0, |m| m.len());
    Ok(Checkpoint {
        kept,
        individuals,
        bytes: (size(src), size(dst)),
    })
}

/// Continues the run in `dir`: phase 1 if unfinished, then any phase-2 learning left
/// unfinished. False when there was nothing left to run.
pub fn resume(dir: &Path, opts: RunOptions) -> Result<bool> {
    let mut store = RunStore::open(dir)?;
    let _lock = RunLock::acquire(dir)?;
    if store.extends()?.is_some() {
        return Err(TrainerError::Params(format!(
            "{} extends a robot with one more brain; continue it with `trainer extend`",
            dir.display()
        )));
    }
    let params = store.params()?;
    let mut did = false;
    if !finished(&store, &PhaseName::Evolve, params.evolve.generations)? {
        evolve(&mut store, &params, opts)?;
        did = true;
    }
    for pick in store.learn_picks()? {
        let mut complete = true;
        for task in &params.learn.tasks {
            let phase = PhaseName::Learn {
                pick,
                task: task.clone(),
            };
            complete &= finished(&store, &phase, params.learn.generations)?;
        }
        if !complete {
            learn_on(&mut store, &params, pick, opts)?;
            did = true;
        }
    }
    Ok(did)
}

/// Phase 2 on the body of phase-1 individual `pick`: one brain per task.
pub fn learn(dir: &Path, pick: u64, opts: RunOptions) -> Result<()> {
    let mut store = RunStore::open(dir)?;
    let _lock = RunLock::acquire(dir)?;
    let params = store.params()?;
    let pick_err = |problem| TrainerError::Pick {
        dir: dir.display().to_string(),
        problem,
    };
    if !finished(&store, &PhaseName::Evolve, params.evolve.generations)? {
        return Err(pick_err(PickError::Phase1Unfinished));
    }
    if store.phase_of(pick)? != Some(PhaseName::Evolve) {
        return Err(pick_err(PickError::NotPhase1(pick)));
    }
    hinged(&store, &body_of(&store, &params, pick)?, pick)?; // before anything is recorded
    let mut picks = store.learn_picks()?;
    if !picks.contains(&pick) {
        picks.push(pick);
        store.set_learn_picks(&picks)?;
    }
    learn_on(&mut store, &params, pick, opts)
}

/// True when `phase` has stored its last generation.
pub fn finished(store: &RunStore, phase: &PhaseName, generations: u32) -> Result<bool> {
    Ok(store.last_generation(phase)?.is_some_and(|g| g >= generations))
}

/// The body of a phase-1 individual.
pub fn body_of(store: &RunStore, params: &ExperimentParams, id: u64) -> Result<Body> {
    let ind = store.individual(id)?;
    let genome = ind.body.ok_or_else(|| TrainerError::InvalidParams {
        name: "id".into(),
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
    run_phase(store, PhaseName::Evolve, params, &evaluate_fn, opts)
}

/// Phase 2 needs a body with hinges: a brain to learn.
fn hinged(store: &RunStore, body: &Body, pick: u64) -> Result<()> {
    if body.hinge_count() == 0 {
        return Err(TrainerError::Pick {
            dir: store.dir().display().to_string(),
            problem: PickError::NoHinges(pick),
        });
    }
    Ok(())
}

fn learn_on(store: &mut RunStore, params: &ExperimentParams, pick: u64, opts: RunOptions) -> Result<()> {
    let body = body_of(store, params, pick)?;
    hinged(store, &body, pick)?;
    let brain_enc: &BrainEncoding = &params.brain;
    for (k, task) in params.learn.tasks.iter().enumerate() {
        let spec = params.task(task).expect("the parameters check learn.tasks");
        let before = learned_before(store, params, pick, k, &body, &spec)?;
        let tree = |weights: CpgWeights| {
            let mut brains = before.clone();
            brains.push((task.clone(), weights));
            robot_controller(brains, params)
        };
        let job = Job {
            task,
            spec: &spec,
            tree: Some(&tree),
        };
        let evaluate_fn = |_: Option<&Genome>, brain: &Genome| -> Evaluation {
            evaluate(
                &body,
                brain_enc.develop(brain, &body),
                Some(&job),
                &params.evaluation,
            )
        };
        let phase = PhaseName::Learn {
            pick,
            task: task.clone(),
        };
        run_phase(store, phase, params, &evaluate_fn, opts)?;
    }
    Ok(())
}

/// The brains that the `k`th task of `learn.tasks` runs beside when it has a run in the tree:
/// the best that each earlier task ever evaluated on `pick`'s body (the ones the artifact
/// takes). None when the task has no run in the tree.
fn learned_before(
    store: &RunStore,
    params: &ExperimentParams,
    pick: u64,
    k: usize,
    body: &Body,
    spec: &TaskSpec,
) -> Result<Vec<(Task, CpgWeights)>> {
    if !spec.runs.iter().any(|r| r.tree) {
        return Ok(Vec::new());
    }
    let mut brains = Vec::new();
    for task in &params.learn.tasks[..k] {
        let phase = PhaseName::Learn {
            pick,
            task: task.clone(),
        };
        let best = store
            .best_ever(&phase)?
            .expect("phase 2 learns the tasks in order");
        brains.push((task.clone(), params.brain.develop(&best.brain, body)));
    }
    Ok(brains)
}

/// Runs `phase` from its last stored generation to its end, storing each generation.
pub(crate) fn run_phase(
    store: &mut RunStore,
    phase: PhaseName,
    params: &ExperimentParams,
    evaluate_fn: &(dyn Fn(Option<&Genome>, &Genome) -> Evaluation + Sync),
    opts: RunOptions,
) -> Result<()> {
    let progress = opts.progress;
    let tick = || progress.evaluated();
    let (sizes, survivors) = match phase {
        PhaseName::Evolve => (&params.evolve, Survivors::Nsga2),
        PhaseName::Learn { .. } | PhaseName::Extend { .. } => {
            (&params.learn, Survivors::Tournament(params.learn.tournament))
        }
    };
    let gens = sizes.generations;
    let runner = Phase {
        name: phase.to_string(),
        seed: params.seed,
        sizes: sizes.clone(),
        neat: params.neat.clone(),
        evolve_body: phase == PhaseName::Evolve,
        survivors,
        evaluate: evaluate_fn,
        progress: &tick,
    };
    let describe = |g: &Genome| Descriptors::of(&params.body.develop(g));
    let (pool, first_id) = (pool(opts.threads)?, store.next_id()?);
    let mut state = store.load_state(&phase)?;
    let (phase_started, mut done_here) = (Instant::now(), 0u32);
    while state.as_ref().is_none_or(|s| s.generation < gens) {
        let generation = state.as_ref().map_or(0, |s| s.generation + 1);
        let evaluations = if generation == 0 {
            sizes.population
        } else {
            sizes.offspring
        };
        let per_gen = phase_started.elapsed().as_secs_f64() / f64::from(done_here.max(1));
        progress.generation_started(&GenerationStart {
            phase: phase.clone(),
            generation,
            generations: gens,
            evaluations,
            eta: (done_here > 0).then(|| per_gen * f64::from(gens + 1 - generation)),
        });
        let t0 = Instant::now();
        let (next, born): (State, Vec<Individual>) = pool.install(|| match &state {
            None => {
                let s = runner.initial(first_id);
                let born = s.population.clone();
                (s, born)
            }
            Some(s) => runner.step(s),
        });
        let stats = GenerationStats {
            evaluations,
            seconds: t0.elapsed().as_secs_f64(),
        };
        store.save_generation(&phase, &next, &born, stats, describe)?;
        done_here += 1;
        progress.generation_done(&summary(&phase, &next, stats));
        state = Some(next);
    }
    progress.phase_done(&phase);
    Ok(())
}

/// A stored generation's summary: each objective's best and mean, the invalid members.
fn summary(phase: &PhaseName, state: &State, stats: GenerationStats) -> GenerationSummary {
    let names: Vec<String> = match phase {
        PhaseName::Evolve => vec!["rotation".into(), "follow".into()],
        PhaseName::Learn { task, .. } | PhaseName::Extend { task } => vec![task.name().into()],
    };
    let objectives = names
        .into_iter()
        .enumerate()
        .map(|(k, name)| {
            let v: Vec<f64> = state
                .population
                .iter()
                .map(|i| i.evaluation.objectives[k])
                .collect();
            let best = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (name, best, v.iter().sum::<f64>() / v.len() as f64)
        })
        .collect();
    GenerationSummary {
        phase: phase.clone(),
        generation: state.generation,
        objectives,
        invalid: state.population.iter().filter(|i| !i.evaluation.valid).count(),
        stats,
    }
}
