//! Where and how a simulation runs: `Scenario` (targets, start, sensor noise; the chase's
//! trials) and `Physics` (the numerical settings).

use crate::{ParamsError, robot_err, trainer_err};
use pyo3::prelude::*;
use robot::physics::PhysicsConfig;
use std::path::PathBuf;
use trainer::layout::Targets;

/// The protocol's search and chase `name`: `"one"` or `"two"`.
pub(crate) fn targets_named(name: &str) -> PyResult<Targets> {
    Targets::ALL
        .into_iter()
        .find(|t| t.name() == name)
        .ok_or_else(|| ParamsError::new_err(format!("targets `{name}`: give \"one\" or \"two\"")))
}

/// Where a simulation starts and what the robot looks for: targets, start pose, sensor noise.
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Scenario {
    pub(crate) inner: robot::scenario::Scenario,
}

#[pymethods]
impl Scenario {
    /// Pickles (and copies) as its YAML.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::reduce_by_yaml(slf.as_any(), slf.get().to_yaml())
    }

    /// The paper's first scenario: one target, start at the origin facing +x.
    #[staticmethod]
    fn one_target() -> Scenario {
        Scenario {
            inner: robot::scenario::Scenario::one_target(),
        }
    }

    /// The paper's second scenario: two targets one after the other.
    #[staticmethod]
    fn two_targets() -> Scenario {
        Scenario {
            inner: robot::scenario::Scenario::two_targets(),
        }
    }

    /// The start of the rotate task: no target.
    #[staticmethod]
    fn no_target() -> Scenario {
        Scenario::one_target().with_targets(vec![])
    }

    /// Lying rolled by `roll` rad (pi: on its back), the pose varied by up to `spread` rad from
    /// `seed`: the righting task's starts.
    #[staticmethod]
    #[pyo3(signature = (seed, roll = std::f64::consts::PI, spread = 0.35))]
    fn lying(seed: u64, roll: f64, spread: f64) -> PyResult<Scenario> {
        let inner = robot::scenario::Scenario::lying(seed, roll, spread);
        inner.validate().map_err(robot_err)?;
        Ok(Scenario { inner })
    }

    /// The scenario of trial `trial` of a search and chase (`Artifact.chase`) of `targets`
    /// (`"one"` or `"two"`) with `seed`: its start heading, its sensor noise and noise seed.
    #[staticmethod]
    #[pyo3(signature = (targets, trial, seed = 1))]
    fn chase_trial(targets: &str, trial: usize, seed: u64) -> PyResult<Scenario> {
        let base = targets_named(targets)?.scenario();
        let params = trainer::chase::ChaseParams {
            seed,
            ..Default::default()
        };
        Ok(Scenario {
            inner: trainer::chase::trial_scenario(&base, &params, trial),
        })
    }

    /// A scenario from the YAML of a scenario file (`params/scenarios/`), checked.
    #[staticmethod]
    fn from_yaml(text: &str) -> PyResult<Scenario> {
        let inner = robot::scenario::Scenario::from_yaml(text).map_err(robot_err)?;
        Ok(Scenario { inner })
    }

    /// A scenario file, checked.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Scenario> {
        let inner = robot::scenario::Scenario::named(&path.display().to_string()).map_err(robot_err)?;
        Ok(Scenario { inner })
    }

    /// This scenario with other targets (m), taken one after another.
    fn with_targets(&self, targets: Vec<[f64; 2]>) -> Scenario {
        let inner = robot::scenario::Scenario {
            targets,
            ..self.inner.clone()
        };
        Scenario { inner }
    }

    /// The targets (m).
    #[getter]
    fn targets(&self) -> Vec<[f64; 2]> {
        self.inner.targets.clone()
    }

    /// The scenario as YAML.
    fn to_yaml(&self) -> String {
        serde_yaml::to_string(&self.inner).expect("a scenario always serialises")
    }

    fn __repr__(&self) -> String {
        format!("Scenario(targets={:?})", self.inner.targets)
    }
}

/// Physics settings: the control period, physics steps per control step, solver, contacts.
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Physics {
    pub(crate) inner: PhysicsConfig,
}

#[pymethods]
impl Physics {
    /// Pickles (and copies) as its YAML.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::reduce_by_yaml(slf.as_any(), slf.get().to_yaml())
    }

    /// The settings `name`: `default`, `dec15`, `legacy`, or a YAML file (as `trainer bench
    /// --physics`).
    #[staticmethod]
    #[pyo3(signature = (name = "default"))]
    fn named(name: &str) -> PyResult<Physics> {
        let inner = trainer::bench::physics_named(name).map_err(trainer_err)?;
        Ok(Physics { inner })
    }

    /// Settings from YAML (a physics file's text), checked.
    #[staticmethod]
    fn from_yaml(text: &str) -> PyResult<Physics> {
        let inner: PhysicsConfig =
            yaml_guard::from_str(text).map_err(|e| crate::PhysicsError::new_err(format!("physics: {e}")))?;
        inner.validate().map_err(crate::PhysicsError::new_err)?;
        Ok(Physics { inner })
    }

    /// The control period (s).
    #[getter]
    fn control_period(&self) -> f64 {
        self.inner.control_period
    }

    /// Physics steps per control period.
    #[getter]
    fn steps_per_control(&self) -> u32 {
        self.inner.steps_per_control
    }

    /// The settings as YAML.
    fn to_yaml(&self) -> String {
        serde_yaml::to_string(&self.inner).expect("physics always serialises")
    }

    fn __repr__(&self) -> String {
        format!(
            "Physics(control_period={}, steps_per_control={})",
            self.inner.control_period, self.inner.steps_per_control
        )
    }
}

impl Physics {
    /// The settings given, the default when none.
    pub(crate) fn or_default(p: Option<&Physics>) -> PhysicsConfig {
        p.map_or_else(PhysicsConfig::default, |p| p.inner.clone())
    }
}
