//! `Params`: experiment parameters (the presets by name, or a YAML file or text), as every
//! evaluation, chase and run reads them.

use crate::{ParamsError, trainer_err};
use pyo3::prelude::*;
use std::path::PathBuf;
use trainer::params::ExperimentParams;
use trainer::phase::Task;

/// The presets the package carries, by name: `quick` (the main job's), `paper` (Table 1) and
/// `smoke` (seconds, for tests).
const PRESETS: [(&str, &str); 3] = [
    ("quick", trainer::params::QUICK),
    ("paper", include_str!("../../params/paper.yaml")),
    ("smoke", include_str!("../../params/smoke.yaml")),
];

/// Experiment parameters: both phases, the evaluation (tasks, durations, physics) and the
/// encodings, checked as the trainer checks them.
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Params {
    pub(crate) inner: ExperimentParams,
}

impl Params {
    /// The parameters `params` names, the quick preset when none.
    pub(crate) fn or_quick(params: Option<&Params>) -> PyResult<ExperimentParams> {
        match params {
            Some(p) => Ok(p.inner.clone()),
            None => Ok(Params::preset("quick")?.inner),
        }
    }

    /// A task's name, checked.
    pub(crate) fn task_name(name: &str) -> PyResult<Task> {
        Task::new(name).map_err(|e| ParamsError::new_err(format!("task `{name}`: {e}")))
    }
}

#[pymethods]
impl Params {
    /// Pickles (and copies) as its YAML.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::reduce_by_yaml(slf.as_any(), slf.get().to_yaml())
    }

    /// The preset `name`: one of `preset_names()`.
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Params> {
        let (_, text) = PRESETS.iter().find(|(n, _)| *n == name).ok_or_else(|| {
            let names: Vec<&str> = PRESETS.iter().map(|(n, _)| *n).collect();
            ParamsError::new_err(format!("no preset `{name}` (the presets: {})", names.join(", ")))
        })?;
        Params::from_yaml(text)
    }

    /// The names of the presets the package carries.
    #[staticmethod]
    fn preset_names() -> Vec<&'static str> {
        PRESETS.iter().map(|(n, _)| *n).collect()
    }

    /// Parameters from YAML text (a parameter file's contents), checked; a wrong value is
    /// refused with its key and line.
    #[staticmethod]
    fn from_yaml(text: &str) -> PyResult<Params> {
        let inner = ExperimentParams::from_yaml(text).map_err(trainer_err)?;
        Ok(Params { inner })
    }

    /// Parameters from a YAML file (`params/*.yaml`), checked.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Params> {
        let inner = ExperimentParams::load(&path).map_err(trainer_err)?;
        Ok(Params { inner })
    }

    /// The parameters as YAML, as a run stores them.
    fn to_yaml(&self) -> String {
        self.inner.to_yaml()
    }

    /// The seed of every random draw of a run.
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed
    }

    /// Phase 2's tasks (`learn.tasks`), in the order they are learned.
    #[getter]
    fn tasks(&self) -> Vec<String> {
        self.inner
            .learn
            .tasks
            .iter()
            .map(|t| t.name().to_string())
            .collect()
    }

    /// Seconds of simulation of one evaluation of `task`.
    fn duration(&self, task: &str) -> PyResult<f64> {
        let task = Params::task_name(task)?;
        let spec = self.inner.task(&task).ok_or_else(|| no_task(&task))?;
        Ok(spec.duration)
    }

    /// The physics every evaluation of these parameters uses (`evaluation.physics`).
    #[getter]
    fn physics(&self) -> crate::world::Physics {
        crate::world::Physics {
            inner: self.inner.evaluation.physics.clone(),
        }
    }

    /// Phase 2's budget per task: population + generations x offspring evaluations.
    #[getter]
    fn learn_evaluations(&self) -> usize {
        let l = &self.inner.learn;
        l.population + l.generations as usize * l.offspring
    }

    fn __repr__(&self) -> String {
        format!("Params(seed={}, tasks={:?})", self.inner.seed, self.tasks())
    }
}

/// The error for a task the parameters do not declare.
pub(crate) fn no_task(task: &Task) -> PyErr {
    ParamsError::new_err(format!(
        "no task `{task}` (the built-in rotate, follow, right, or one declared under tasks:)"
    ))
}
