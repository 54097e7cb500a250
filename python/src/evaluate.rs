//! `evaluate`: a matrix of brain vectors for one body and one task in, their fitness out: the
//! call an optimiser's loop makes. Each row is scored exactly as phase 2 scores a brain
//! (`trainer::evaluate::evaluate`), in parallel on a thread pool of its own with the GIL
//! released; the values do not depend on the threads.

use crate::body::{Body, Brain};
use crate::params::{Params, no_task};
use crate::{ParamsError, trainer_err};
use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use rayon::prelude::*;
use robot::brain::CpgWeights;
use std::collections::BTreeMap;
use trainer::evaluate::{Job, robot_controller};
use trainer::params::ExperimentParams;
use trainer::phase::Task;

/// The brains a task's runs in the tree run beside: those of the tasks learned before it
/// (`learn.tasks` up to it, or all of them for a task not listed), each taken from `beside`.
fn before(
    task: &Task,
    params: &ExperimentParams,
    beside: &BTreeMap<String, Brain>,
) -> PyResult<Vec<(Task, CpgWeights)>> {
    let tasks = &params.learn.tasks;
    let earlier = tasks
        .iter()
        .position(|t| t == task)
        .map_or(&tasks[..], |k| &tasks[..k]);
    earlier
        .iter()
        .map(|t| match beside.get(t.name()) {
            Some(b) => Ok((t.clone(), b.inner.weights.clone())),
            None => Err(ParamsError::new_err(format!(
                "task `{task}` runs in the robot's tree beside {}: pass their brains as beside={{name: Brain}} (missing `{t}`)",
                earlier.iter().map(|t| format!("`{t}`")).collect::<Vec<_>>().join(", ")
            ))),
        })
        .collect()
}

/// The fitness of each row of `weights` (one brain vector per row, `body.weight_count`
/// columns) on `task` under `params` (default: the quick preset): phase 2's objective, the
/// lowest score over the task's simulations; for a row whose simulation the physics guard
/// declared invalid, the measure's least (0 for rotation and follow, -1 for righting). `seconds` replaces the task's duration. A task with runs in the robot's
/// tree (follow with `evaluation.chase_target`, right) needs the brains learned before it in
/// `beside`. `threads`: the size of the pool (default: every core); the values are the same
/// whatever it is.
#[pyfunction]
#[pyo3(signature = (body, weights, task = "rotate", params = None, seconds = None, threads = None, beside = None))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate<'py>(
    py: Python<'py>,
    body: &Body,
    weights: PyReadonlyArray2<'py, f64>,
    task: &str,
    params: Option<&Params>,
    seconds: Option<f64>,
    threads: Option<usize>,
    beside: Option<BTreeMap<String, Brain>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let params = Params::or_quick(params)?;
    let task = Params::task_name(task)?;
    let mut spec = params.task(&task).ok_or_else(|| no_task(&task))?;
    if let Some(s) = seconds {
        trainer::chase::check_trials(1, s).map_err(trainer_err)?;
        spec.duration = s;
    }
    let in_tree = spec.runs.iter().any(|r| r.tree);
    let before = match in_tree {
        true => before(&task, &params, &beside.unwrap_or_default())?,
        false => Vec::new(),
    };
    let rows: Vec<CpgWeights> = weights
        .as_array()
        .rows()
        .into_iter()
        .map(|r| Brain::weights_of(&body.inner, &r.to_vec()))
        .collect::<PyResult<_>>()?;
    let pool = crate::pool(threads)?;
    let body = body.inner.clone();
    let values = py.detach(move || {
        let tree = |w: CpgWeights| {
            let mut brains = before.clone();
            brains.push((task.clone(), w));
            robot_controller(brains, &params)
        };
        let job = Job {
            task: &task,
            spec: &spec,
            tree: Some(&tree),
        };
        pool.install(|| {
            rows.into_par_iter()
                .map(|w| trainer::evaluate::evaluate(&body, w, Some(&job), &params.evaluation).objectives[0])
                .collect::<Vec<f64>>()
        })
    });
    Ok(PyArray1::from_vec(py, values))
}
