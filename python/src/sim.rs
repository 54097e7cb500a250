//! Simulation: `simulate` and the `Trajectory` it returns (NumPy arrays, and the fitness
//! functions on it), and `Episode`, a simulation stepped one control period at a time (the
//! Gymnasium environment's).

use crate::body::{Body, Brain, Controller};
use crate::params::Params;
use crate::runs::Artifact;
use crate::world::{Physics, Scenario};
use crate::{ScenarioError, robot_err};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use robot::controller::{MultiBrain, Observation};
use trainer::evaluate::score;
use trainer::task::Measure;

/// What drives a simulation: a brain alone, a controller, or an artifact's controller.
#[derive(FromPyObject)]
pub enum Driver<'py> {
    /// One brain, run all the time.
    Brain(PyRef<'py, Brain>),
    /// Brains and a tree.
    Controller(PyRef<'py, Controller>),
    /// A robot artifact's controller.
    Artifact(PyRef<'py, Artifact>),
}

impl Driver<'_> {
    fn controller(&self) -> MultiBrain {
        match self {
            Driver::Brain(b) => MultiBrain::single("gait", b.inner.clone()),
            Driver::Controller(c) => c.inner.clone(),
            Driver::Artifact(a) => a.inner.controller.clone(),
        }
    }
}

/// Simulates `body` driven by `controller` (a `Brain`, a `Controller` or an `Artifact`) for
/// `seconds` in `scenario` (default: one target) with `physics` (default: the default
/// settings; an artifact's own when `controller` is one). Deterministic, bit for bit as the
/// trainer and the nodes simulate; the GIL is released while it runs.
#[pyfunction]
#[pyo3(signature = (body, controller, seconds, scenario = None, physics = None))]
pub fn simulate(
    py: Python<'_>,
    body: &Body,
    controller: Driver<'_>,
    seconds: f64,
    scenario: Option<&Scenario>,
    physics: Option<&Physics>,
) -> PyResult<Trajectory> {
    let physics = match (&controller, physics) {
        (Driver::Artifact(a), None) => a.inner.physics.clone(),
        (_, p) => Physics::or_default(p),
    };
    let multi = controller.controller();
    multi.validate(&body.inner).map_err(robot_err)?;
    let scenario = scenario.map_or_else(robot::scenario::Scenario::one_target, |s| s.inner.clone());
    let body = body.inner.clone();
    let traj = py.detach(move || robot::simulate(&body, &multi, &scenario, seconds, &physics));
    let inner = traj.map_err(robot_err)?;
    Ok(Trajectory { inner })
}

/// Everything a simulation recorded: one sample at t = 0 and one after each control step.
#[pyclass(module = "multibrain", frozen)]
pub struct Trajectory {
    pub(crate) inner: robot::Trajectory,
}

impl Trajectory {
    fn column<'py>(&self, py: Python<'py>, f: impl Fn(&robot::Sample) -> f64) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.samples.iter().map(f).collect())
    }

    fn matrix<'py>(
        &self,
        py: Python<'py>,
        width: usize,
        f: impl Fn(&robot::Sample) -> Vec<f64>,
    ) -> Bound<'py, PyArray2<f64>> {
        let flat: Vec<f64> = self.inner.samples.iter().flat_map(f).collect();
        let rows = self.inner.samples.len();
        Array2::from_shape_vec((rows, width), flat)
            .expect("every sample has the same width")
            .into_pyarray(py)
    }

    fn ev(params: Option<&Params>) -> PyResult<trainer::params::EvaluationParams> {
        Ok(Params::or_quick(params)?.evaluation)
    }

    fn scored(&self, measure: Measure, target: Option<[f64; 2]>, params: Option<&Params>) -> PyResult<f64> {
        let ev = Trajectory::ev(params)?;
        let scenario = robot::scenario::Scenario {
            targets: vec![target.unwrap_or(ev.target)],
            ..robot::scenario::Scenario::one_target()
        };
        Ok(score(measure, &self.inner, &scenario, &ev))
    }
}

#[pymethods]
impl Trajectory {
    /// Simulated time of each sample (s).
    #[getter]
    fn time<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |s| s.time)
    }

    /// The core's centre (m), one row per sample.
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.matrix(py, 3, |s| s.position.to_vec())
    }

    /// The core's orientation, quaternion `[x, y, z, w]`, one row per sample.
    #[getter]
    fn orientation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.matrix(py, 4, |s| s.orientation.to_vec())
    }

    /// Yaw of the forward direction (rad).
    #[getter]
    fn yaw<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |s| s.yaw)
    }

    /// World z of the core's up axis: 1 upright, below 0 on its back.
    #[getter]
    fn up_z<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py, |s| robot::math::up_z(s.orientation))
    }

    /// Index of the active controller state (brain) in `states`.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u16>> {
        PyArray1::from_vec(py, self.inner.samples.iter().map(|s| s.state).collect())
    }

    /// Index of the target being sought (the number of targets once all are reached).
    #[getter]
    fn target<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<u16>> {
        PyArray1::from_vec(py, self.inner.samples.iter().map(|s| s.target).collect())
    }

    /// Commanded hinge angles (rad), one row per sample.
    #[getter]
    fn commands<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let width = self.inner.samples.first().map_or(0, |s| s.commands.len());
        self.matrix(py, width, |s| s.commands.clone())
    }

    /// Measured hinge angles (rad), one row per sample.
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let width = self.inner.samples.first().map_or(0, |s| s.joints.len());
        self.matrix(py, width, |s| s.joints.clone())
    }

    /// The controller's state names, indexed by `state`.
    #[getter]
    fn states(&self) -> Vec<String> {
        self.inner.states.clone()
    }

    /// The time (s) each target was reached.
    #[getter]
    fn reached(&self) -> Vec<f64> {
        self.inner.reached.clone()
    }

    /// `None`, or the time (s) and the reason the physics guard stopped the run.
    #[getter]
    fn invalid(&self) -> Option<(f64, String)> {
        self.inner
            .invalid
            .as_ref()
            .map(|(t, why)| (*t, format!("{why:?}")))
    }

    /// True when the run completed without tripping the guard.
    #[getter]
    fn is_valid(&self) -> bool {
        self.inner.is_valid()
    }

    /// The most physics steps per control period any stretch of the run used.
    #[getter]
    fn steps_per_control(&self) -> u32 {
        self.inner.steps_per_control
    }

    /// Eq. 5, the rotation objective (rad), in the reading of `params` (default quick:
    /// heading measure, sum or net, upright filter), sampled every `evaluation.sample_period`.
    #[pyo3(signature = (params = None))]
    fn rotation(&self, params: Option<&Params>) -> PyResult<f64> {
        self.scored(Measure::Rotation, None, params)
    }

    /// Eq. 6, the follow objective (m), towards `target` (default: `evaluation.target`).
    #[pyo3(signature = (target = None, params = None))]
    fn follow(&self, target: Option<[f64; 2]>, params: Option<&Params>) -> PyResult<f64> {
        self.scored(Measure::Follow, target, params)
    }

    /// The righting measure: being upright at the end, with its shaping term (docs/DECISIONS.md).
    #[pyo3(signature = (params = None))]
    fn righting(&self, params: Option<&Params>) -> PyResult<f64> {
        self.scored(Measure::Righting, None, params)
    }

    fn __len__(&self) -> usize {
        self.inner.samples.len()
    }

    fn __repr__(&self) -> String {
        let end = self.inner.samples.last().map_or(0.0, |s| s.time);
        format!(
            "Trajectory(samples={}, seconds={end}, valid={})",
            self.__len__(),
            self.is_valid()
        )
    }
}

/// A simulation stepped by the caller, one control period at a time: what the target sensor
/// reports, then hinge commands in. The world side of every simulation (`robot::episode`).
#[pyclass(module = "multibrain", unsendable)]
pub struct Episode {
    inner: robot::episode::Episode,
    range: f64,
}

#[pymethods]
impl Episode {
    /// `body` at the start of `scenario` (default: one target) with `physics` (default settings).
    #[new]
    #[pyo3(signature = (body, scenario = None, physics = None))]
    fn new(body: &Body, scenario: Option<&Scenario>, physics: Option<&Physics>) -> PyResult<Episode> {
        let scenario = scenario.map_or_else(robot::scenario::Scenario::one_target, |s| s.inner.clone());
        scenario.validate().map_err(robot_err)?;
        let physics = Physics::or_default(physics);
        physics.validate().map_err(crate::PhysicsError::new_err)?;
        Ok(Episode {
            inner: robot::episode::Episode::new(&body.inner, &scenario, &physics),
            range: body.inner.servo().range,
        })
    }

    /// What the sensor reports this control step (call it once per step, before `advance`):
    /// `target` (angle in rad, positive left, and distance in m; `None` when not in sight),
    /// `lost_for` (s), `all_reached`, `tilt` (rad, 0 upright).
    fn observe<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o: Observation = self.inner.observe();
        let d = PyDict::new(py);
        d.set_item("target", o.target.map(|t| (t.angle, t.distance)))?;
        d.set_item("lost_for", o.lost_for)?;
        d.set_item("all_reached", o.all_reached)?;
        d.set_item("tilt", o.tilt)?;
        Ok(d)
    }

    /// Marks the current target reached; the time (s), or `None` when none was left.
    fn reached(&mut self) -> Option<f64> {
        self.inner.reached()
    }

    /// Commands the hinges (rad; clamped to the servo range, NaN as 0) and advances one
    /// control period. `None`, or why the physics guard tripped.
    fn advance(&mut self, commands: PyReadonlyArray1<'_, f64>) -> PyResult<Option<String>> {
        let commands = commands.as_slice()?;
        let hinges = self.inner.world().joint_angles().len();
        if commands.len() != hinges {
            return Err(ScenarioError::new_err(format!(
                "{} commands for a body of {hinges} hinges",
                commands.len()
            )));
        }
        Ok(self.inner.advance(commands).map(|i| format!("{i:?}")))
    }

    /// Simulated time (s).
    #[getter]
    fn time(&self) -> f64 {
        self.inner.world().time()
    }

    /// The core's centre (m) and orientation (quaternion `[x, y, z, w]`).
    #[getter]
    fn pose(&self) -> ([f64; 3], [f64; 4]) {
        self.inner.world().core_pose()
    }

    /// Measured hinge angles (rad).
    #[getter]
    fn joints<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.world().joint_angles())
    }

    /// Index of the current target (the number of targets once all are reached).
    #[getter]
    fn target(&self) -> usize {
        self.inner.target()
    }

    /// The scenario's targets (m).
    #[getter]
    fn targets(&self) -> Vec<[f64; 2]> {
        self.inner.scenario().targets.clone()
    }

    /// The hinges' range: commands are clamped to `[-range, range]` (rad).
    #[getter]
    fn hinge_range(&self) -> f64 {
        self.range
    }
}
