//! One more brain for a trained robot (`trainer extend`): learn a task on a robot artifact's
//! body, as phase 2 learns the paper's two, and write the artifact with the new brain and its
//! edges in the decision tree. The run directory is a run like any other (a database with
//! resume, the generation seeds named after the phase `extend/TASK`), so the result is a
//! function of the artifact, the parameters and their seed, whatever the threads and however
//! often it was stopped. With `learn.search: cma` the brain is searched directly
//! ([`crate::direct`]): the run directory holds that search's state instead of a database.

use crate::direct::{Best, DirectRun};
use crate::error::{Result, TrainerError};
use crate::evaluate::{Job, brain};
use crate::layout::RunDir;
use crate::params::{BrainSearch, ExperimentParams};
use crate::phase::{PhaseName, Task};
use crate::run::{RunOptions, run_phase};
use crate::store::{RunLock, RunStore};
use crate::task::TaskSpec;
use crate::{evaluate::evaluate, evolution::Individual, write_atomic};
use evo::neat::Genome;
use robot::artifact::{Artifact, TREE_FORMAT};
use robot::brain::CpgWeights;

/// What [`extend`] produced.
#[derive(Debug, Clone)]
pub struct Extended {
    /// The robot with its new brain (also written to the run directory's `robot.yaml`).
    pub artifact: Artifact,
    /// The best brain the search ever evaluated: the new brain.
    pub found: Found,
}

/// Learns `task` (built in or declared under `tasks:`, with tree edges: `right`, say) on
/// `base`'s body into the run directory `dir` under `params` (their `learn` sizes, `neat`,
/// `brain`, `seed` and the task's declaration; the evaluation's physics is the robot's own),
/// resuming a run already there, and writes `dir/robot.yaml`: `base` with the new brain, the
/// task's edges in its tree ([`robot::controller::MultiBrain::with_brain`]; a brain of that
/// name is replaced) and its provenance under `extended`. A task run in the tree runs in
/// `base`'s tree with the new brain.
pub fn extend(
    base: &Artifact,
    params: &ExperimentParams,
    task: &Task,
    dir: &RunDir,
    opts: RunOptions,
) -> Result<Extended> {
    let spec = task_to_add(params, task)?;
    if base.body.hinge_count() == 0 {
        return Err(TrainerError::Params(
            "the robot has no hinges: no brain to learn".into(),
        ));
    }
    let mut params = params.clone();
    params.evaluation.physics = base.physics.clone();
    params.validate()?;
    let ev = &params.evaluation;
    let with = |weights| {
        base.controller
            .clone()
            .with_brain(task.name(), brain(weights, &spec, ev), &spec.edges)
    };
    let any_brain = base.controller.brains.values().next().map(|b| b.weights.clone());
    let any_brain = any_brain.ok_or_else(|| TrainerError::Params("the robot has no brains".into()))?;
    with(any_brain).validate(&base.body).map_err(|e| {
        TrainerError::Params(format!("the edges of `{task}` do not fit the robot's tree: {e}"))
    })?;
    let base_yaml = base.to_yaml();
    let _lock = RunLock::acquire(dir.path())?;
    let (body, phase) = (&base.body, PhaseName::Extend { task: task.clone() });
    let job = Job {
        task,
        spec: &spec,
        tree: Some(&with),
    };
    let (weights, found) = match params.learn.search {
        BrainSearch::Cppn => {
            let mut store = open_or_create(dir, &params, &base_yaml)?;
            let evaluate_fn = |_: Option<&Genome>, brain: &Genome| {
                evaluate(body, params.brain.develop(brain, body), Some(&job), ev)
            };
            run_phase(&mut store, phase.clone(), &params, &evaluate_fn, opts)?;
            let best = store
                .best_ever(&phase)?
                .expect("a finished phase has individuals");
            (
                params.brain.develop(&best.brain, body),
                Found::of_individual(&best),
            )
        }
        BrainSearch::Cma => {
            let budget = params.learn.population + params.learn.generations as usize * params.learn.offspring;
            let dim = CpgWeights::vector_len(body);
            let mut run = DirectRun::open(dir, &base_yaml, &params.to_yaml(), dim, budget)?;
            let evaluate_fn = |w: CpgWeights| evaluate(body, w, Some(&job), ev);
            run.run(dir, &phase, params.seed, body, &evaluate_fn, &opts)?;
            let best = run
                .best
                .expect("a direct search evaluates at least one generation");
            let weights = CpgWeights::from_vector(body, &best.x)?;
            (weights, Found::of_direct(&best, run.evaluations))
        }
    };
    let mut artifact = base.clone();
    artifact.format = TREE_FORMAT;
    artifact.controller = with(weights);
    artifact.provenance = provenance(&base.provenance, dir, &params, task, &found);
    artifact.controller.validate(body)?;
    write_atomic(&dir.robot(), &artifact.to_yaml())?;
    Ok(Extended { artifact, found })
}

/// The brain an extension picked: where it came from and how well it did.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// How it was searched.
    pub search: BrainSearch,
    /// Its individual's id in the run database (a CPPN search).
    pub individual: Option<u64>,
    /// Its number among the evaluations (a direct search).
    pub evaluation: Option<usize>,
    /// The search's evaluations in all (a direct search).
    pub evaluations: Option<usize>,
    /// The generation it was born in.
    pub generation: u32,
    /// Its score on the task (maximised).
    pub fitness: f64,
}

impl Found {
    fn of_individual(best: &Individual) -> Self {
        Found {
            search: BrainSearch::Cppn,
            individual: Some(best.id),
            evaluation: None,
            evaluations: None,
            generation: best.generation,
            fitness: best.evaluation.objectives[0],
        }
    }

    fn of_direct(best: &Best, evaluations: usize) -> Self {
        Found {
            search: BrainSearch::Cma,
            individual: None,
            evaluation: Some(best.evaluation),
            evaluations: Some(evaluations),
            generation: best.generation,
            fitness: best.score,
        }
    }
}

impl std::fmt::Display for Found {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.individual, self.evaluation) {
            (Some(id), _) => write!(f, "individual {id}")?,
            (None, Some(n)) => write!(f, "CMA-ES evaluation {n}")?,
            (None, None) => write!(f, "a brain")?,
        }
        write!(f, ", generation {}, fitness {:.4}", self.generation, self.fitness)
    }
}

/// The declaration of `task`, a task that joins a tree by its edges.
fn task_to_add(params: &ExperimentParams, task: &Task) -> Result<TaskSpec> {
    let declared = params.tasks.keys().map(Task::name).collect::<Vec<_>>().join(", ");
    let spec = params.task(task).ok_or_else(|| {
        TrainerError::Params(format!(
            "`{task}` is not a task of the parameters (built in: rotate, follow, right; declared: {declared})"
        ))
    })?;
    if spec.edges.is_empty() {
        return Err(TrainerError::Params(format!(
            "`{task}` has no tree edges to join the robot's tree by (the paper's two tasks make the \
             Fig. 3 tree, which phase 2 learns); `trainer extend` adds a task with edges, such as `right`"
        )));
    }
    Ok(spec)
}

/// The run in `dir` if it extends the same robot under the same parameters, else a new one.
fn open_or_create(dir: &RunDir, params: &ExperimentParams, base_yaml: &str) -> Result<RunStore> {
    if dir.path().join(crate::direct::FILE).exists() {
        return Err(TrainerError::Params(format!(
            "{} holds a direct search, not a run database (learn.search: cma); choose another --out",
            dir.path().display()
        )));
    }
    if !dir.has_run() {
        let store = RunStore::create(dir.path(), params)?;
        store.set_extends(base_yaml)?;
        return Ok(store);
    }
    let store = RunStore::open(dir.path())?;
    let refuse = |what: &str| {
        Err(TrainerError::Params(format!(
            "{} holds a run with {what}; choose another --out",
            dir.path().display()
        )))
    };
    match store.extends()? {
        None => refuse("the protocol's phases, not an extension of a robot"),
        Some(there) if there != base_yaml => refuse("another robot"),
        Some(_) if store.params_text()?.as_deref() != Some(params.to_yaml().as_str()) => {
            refuse("other parameters")
        }
        Some(_) => Ok(store),
    }
}

/// `base`'s provenance with `extended`: the task, the run, its seed and budget, the best.
fn provenance(
    base: &serde_yaml::Value,
    dir: &RunDir,
    params: &ExperimentParams,
    task: &Task,
    found: &Found,
) -> serde_yaml::Value {
    let mut extended = serde_json::json!({
        "task": task.name(),
        "tool": format!("multibrain trainer {}", env!("CARGO_PKG_VERSION")),
        "run": dir.path().display().to_string(),
        "seed": params.seed,
        "learn_generations": params.learn.generations,
        "generation": found.generation,
        "fitness": found.fitness,
    });
    match (found.individual, found.evaluation, found.evaluations) {
        (Some(id), _, _) => extended["individual"] = id.into(),
        (None, Some(n), Some(all)) => {
            extended["search"] = "cma".into();
            extended["evaluation"] = n.into();
            extended["evaluations"] = all.into();
        }
        _ => {}
    }
    let setting = if *task == Task::right() {
        ("righting", serde_json::to_value(&params.evaluation.righting))
    } else {
        ("declared", serde_json::to_value(&params.tasks[task]))
    };
    extended[setting.0] = setting.1.expect("plain values convert");
    let mut out = match base {
        serde_yaml::Value::Mapping(m) => m.clone(),
        _ => serde_yaml::Mapping::new(),
    };
    out.insert(
        "extended".into(),
        serde_yaml::to_value(extended).expect("plain values convert"),
    );
    serde_yaml::Value::Mapping(out)
}
