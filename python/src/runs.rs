//! What a run leaves: `Artifact` (a trained robot: body, brains, tree, physics; its search and
//! chase) and `Run` (a run directory or an archived one, read only: parameters, per-generation
//! statistics, the final population, the chases).

use crate::body::Controller;
use crate::body::{Body, Brain};
use crate::params::Params;
use crate::world::{Physics, Scenario, targets_named};
use crate::{RunError, robot_err, to_py, trainer_err};
use pyo3::prelude::*;
use std::path::PathBuf;
use trainer::chase::{ChaseParams, chase};
use trainer::layout::RunDir;
use trainer::protocol::Trials;
use trainer::report::RunSummary;
use trainer::store::RunStore;

/// A trained robot as `trainer export` writes it: body, brains and tree, physics, provenance.
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Artifact {
    pub(crate) inner: robot::artifact::Artifact,
}

/// The scenario and trial length of a chase: `"one"` (300 s), `"two"` (400 s) or a `Scenario`.
#[derive(FromPyObject)]
pub enum ChaseOf<'py> {
    /// One of the protocol's two, by name.
    Named(String),
    /// Any scenario.
    Scenario(PyRef<'py, Scenario>),
}

impl ChaseOf<'_> {
    fn resolve(&self) -> PyResult<(robot::scenario::Scenario, f64)> {
        match self {
            ChaseOf::Named(n) => {
                let t = targets_named(n)?;
                Ok((t.scenario(), Trials::PAPER.params(t).seconds))
            }
            ChaseOf::Scenario(s) => Ok((s.inner.clone(), Trials::PAPER.seconds_one)),
        }
    }
}

#[pymethods]
impl Artifact {
    /// Pickles (and copies) as its YAML.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::reduce_by_yaml(slf.as_any(), slf.get().to_yaml())
    }

    /// An artifact from its YAML text, checked (format, physics, every brain against the body).
    #[staticmethod]
    fn from_yaml(text: &str) -> PyResult<Artifact> {
        let inner = robot::artifact::Artifact::from_yaml(text).map_err(robot_err)?;
        Ok(Artifact { inner })
    }

    /// An artifact file (`params/robots/`, a run's `robot.yaml`), checked.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Artifact> {
        let inner = robot::artifact::Artifact::load(&path).map_err(robot_err)?;
        Ok(Artifact { inner })
    }

    /// The artifact format.
    #[getter]
    fn format(&self) -> u32 {
        self.inner.format
    }

    /// The body.
    #[getter]
    fn body(&self) -> Body {
        Body {
            inner: self.inner.body.clone(),
        }
    }

    /// The brains and the decision tree.
    #[getter]
    fn controller(&self) -> Controller {
        Controller {
            inner: self.inner.controller.clone(),
        }
    }

    /// The brains by name.
    #[getter]
    fn brains(&self) -> std::collections::BTreeMap<String, Brain> {
        self.controller().brains()
    }

    /// The physics the brains were trained with, which every simulation of this robot uses.
    #[getter]
    fn physics(&self) -> Physics {
        Physics {
            inner: self.inner.physics.clone(),
        }
    }

    /// Where it came from (parameters, seed, run, individuals, fitness), as written.
    #[getter]
    fn provenance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.provenance)
    }

    /// The parameters it was trained with (its provenance's `params`), if it records them,
    /// with the artifact's own physics (what its brains were trained with, written whole; a
    /// provenance of an older format may leave keys of `evaluation.physics` out).
    #[getter]
    fn params(&self) -> PyResult<Option<Params>> {
        let Some(p) = self.inner.provenance.get("params") else {
            return Ok(None);
        };
        let text = serde_yaml::to_string(p).expect("a YAML value always serialises");
        let mut inner = trainer::params::ExperimentParams::from_yaml(&text).map_err(trainer_err)?;
        inner.evaluation.physics = self.inner.physics.clone();
        Ok(Some(Params { inner }))
    }

    /// The search and chase (`trainer chase`): `trials` trials of `targets` (`"one"`,
    /// `"two"` or a `Scenario`), each at most `seconds` (default 300 s for one target or a
    /// scenario, 400 s for two), headings and sensor noise from `seed`; on `threads` threads
    /// (default every core; the results are the same whatever it is). The result is the
    /// chase as `trainer chase --json` writes it: a dict with `successes`, `mae`, `trials`.
    #[pyo3(signature = (targets = ChaseOf::Named("one".into()), trials = 30, seconds = None, seed = 1, threads = None))]
    fn chase<'py>(
        &self,
        py: Python<'py>,
        targets: ChaseOf<'_>,
        trials: usize,
        seconds: Option<f64>,
        seed: u64,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (scenario, default_seconds) = targets.resolve()?;
        let params = ChaseParams {
            trials,
            seconds: seconds.unwrap_or(default_seconds),
            seed,
            ..ChaseParams::default()
        };
        let pool = crate::pool(threads)?;
        let artifact = self.inner.clone();
        let result = py.detach(move || pool.install(|| chase(&artifact, &scenario, &params)));
        to_py(py, &result.map_err(trainer_err)?)
    }

    /// The artifact as YAML.
    fn to_yaml(&self) -> String {
        self.inner.to_yaml()
    }

    fn __repr__(&self) -> String {
        let names: Vec<&String> = self.inner.controller.brains.keys().collect();
        format!("Artifact(format={}, brains={names:?})", self.inner.format)
    }
}

/// A run directory (`trainer run`, a sweep's `seed-NN/`) or an archived run (`trainer
/// archive`: `summary.json` and the chases), read only: the package never writes to it.
#[pyclass(module = "multibrain", frozen)]
pub struct Run {
    dir: RunDir,
}

#[pymethods]
impl Run {
    /// The run in `path`: a directory holding `run.db` or an archive's `summary.json`.
    #[new]
    fn new(path: PathBuf) -> PyResult<Run> {
        let dir = RunDir::new(path);
        if !dir.db().is_file() && !dir.summary().is_file() {
            return Err(RunError::new_err(format!(
                "{} holds neither a run (run.db) nor a run summary (summary.json)",
                dir.path().display()
            )));
        }
        Ok(Run { dir })
    }

    /// The directory.
    #[getter]
    fn path(&self) -> PathBuf {
        self.dir.path().to_path_buf()
    }

    /// True for a run with its database, false for an archive.
    #[getter]
    fn has_database(&self) -> bool {
        self.dir.db().is_file()
    }

    /// The parameters the run was made with.
    #[getter]
    fn params(&self) -> PyResult<Params> {
        let summary = RunSummary::of_dir(self.dir.path(), None).map_err(trainer_err)?;
        let inner = trainer::params::ExperimentParams::from_yaml(&summary.params).map_err(trainer_err)?;
        Ok(Params { inner })
    }

    /// Everything `trainer report` shows of the run but its chases (`trainer archive`'s
    /// `summary.json`): `evolve` (per generation: generation, mean, max of rotation, then of
    /// follow), `learn` (per task: generation, mean, max), `final_population` (rotation,
    /// follow, class), `table2` (Table 2's figures), `params`, `pick`.
    #[pyo3(signature = (pick = None))]
    fn summary<'py>(&self, py: Python<'py>, pick: Option<u64>) -> PyResult<Bound<'py, PyAny>> {
        to_py(
            py,
            &RunSummary::of_dir(self.dir.path(), pick).map_err(trainer_err)?,
        )
    }

    /// Phase 1's final population as `trainer front --json` lists it: id, generation,
    /// rotation, follow, rank, valid, class, balanced, descriptors (a run with its database).
    fn population<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        if !self.has_database() {
            return Err(RunError::new_err(format!(
                "{} is an archive: it keeps the summary (summary()) but not the population",
                self.dir.path().display()
            )));
        }
        let store = RunStore::open(self.dir.path()).map_err(trainer_err)?;
        to_py(py, &trainer::inspect::population(&store).map_err(trainer_err)?)
    }

    /// The search and chase the run recorded for `targets` (`"one"` or `"two"`), as
    /// `Artifact.chase` returns one; `None` when it has not been run.
    #[pyo3(signature = (targets = "one"))]
    fn chase<'py>(&self, py: Python<'py>, targets: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
        let chase = self
            .dir
            .read_chase(targets_named(targets)?)
            .map_err(trainer_err)?;
        chase.map(|c| to_py(py, &c)).transpose()
    }

    /// The run's robot (`robot.yaml`), when it has been exported.
    fn artifact(&self) -> PyResult<Option<Artifact>> {
        let path = self.dir.robot();
        if !path.is_file() {
            return Ok(None);
        }
        let inner = robot::artifact::Artifact::load(&path).map_err(robot_err)?;
        Ok(Some(Artifact { inner }))
    }

    fn __repr__(&self) -> String {
        format!("Run({:?})", self.dir.path().display().to_string())
    }
}
