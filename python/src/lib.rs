//! The Python package's native module `multibrain._native`: thin classes over the workspace's
//! types (bodies, brains, controllers, scenarios, physics, parameters, trajectories,
//! artifacts, runs) and the functions an experiment calls (`simulate`, `evaluate`, a chase).
//! The Python side (`python/multibrain/`) re-exports it and adds the table helpers and the
//! Gymnasium environment. Every error is a `multibrain.MultibrainError` subclass carrying the
//! project's own message.

mod body;
mod evaluate;
mod params;
mod runs;
mod sim;
mod world;

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use robot::RobotError;
use trainer::TrainerError;

create_exception!(
    multibrain,
    MultibrainError,
    PyException,
    "Every error multibrain raises."
);
create_exception!(
    multibrain,
    BodyError,
    MultibrainError,
    "A body that is not a valid robot (the message names the module path)."
);
create_exception!(
    multibrain,
    BrainError,
    MultibrainError,
    "Brain weights that do not fit their body, or a weight vector of the wrong length."
);
create_exception!(
    multibrain,
    ControllerError,
    MultibrainError,
    "A controller (brains and decision tree) that is not valid."
);
create_exception!(
    multibrain,
    ScenarioError,
    MultibrainError,
    "A scenario or a duration out of range."
);
create_exception!(
    multibrain,
    PhysicsError,
    MultibrainError,
    "Physics settings out of range."
);
create_exception!(
    multibrain,
    ArtifactError,
    MultibrainError,
    "A robot artifact that cannot be read."
);
create_exception!(
    multibrain,
    ParamsError,
    MultibrainError,
    "Experiment parameters, or an argument, out of range (the message names the key and line)."
);
create_exception!(
    multibrain,
    RunError,
    MultibrainError,
    "A run directory, database or file that cannot be read."
);

/// The Python exception of a robot error, with its message.
pub(crate) fn robot_err(e: RobotError) -> PyErr {
    let msg = e.to_string();
    match e {
        RobotError::InvalidBody { .. } => BodyError::new_err(msg),
        RobotError::InvalidBrain { .. } => BrainError::new_err(msg),
        RobotError::InvalidController(_) => ControllerError::new_err(msg),
        RobotError::InvalidScenario(_) => ScenarioError::new_err(msg),
        RobotError::InvalidPhysics(_) => PhysicsError::new_err(msg),
        RobotError::InvalidArtifact(_) => ArtifactError::new_err(msg),
        RobotError::Yaml { what, .. } => match what {
            "body" => BodyError::new_err(msg),
            "scenario" => ScenarioError::new_err(msg),
            "robot artifact" => ArtifactError::new_err(msg),
            _ => MultibrainError::new_err(msg),
        },
        RobotError::Io { .. } => RunError::new_err(msg),
    }
}

/// The Python exception of a trainer error, with its message.
pub(crate) fn trainer_err(e: TrainerError) -> PyErr {
    match e {
        TrainerError::Robot(e) => robot_err(e),
        TrainerError::InvalidParams { .. } | TrainerError::Params(_) | TrainerError::Evo(_) => {
            ParamsError::new_err(e.to_string())
        }
        _ => RunError::new_err(e.to_string()),
    }
}

/// A JSON value as the Python object `json.loads` would give.
pub(crate) fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(json_to_py(py, item)?)?;
            }
            list.into_any()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (k, item) in map {
                dict.set_item(k, json_to_py(py, item)?)?;
            }
            dict.into_any()
        }
    })
}

/// Any serialisable value as the Python object of its JSON.
pub(crate) fn to_py<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(v).map_err(|e| MultibrainError::new_err(e.to_string()))?;
    json_to_py(py, &json)
}

/// A rayon pool `threads` wide (`None`: every core), for one call's parallel work.
pub(crate) fn pool(threads: Option<usize>) -> PyResult<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| ParamsError::new_err(format!("threads: {e}")))
}

/// What pickling (and `copy.deepcopy`) of an immutable class does: `from_yaml` of its YAML.
pub(crate) fn reduce_by_yaml<'py>(
    slf: &Bound<'py, PyAny>,
    yaml: String,
) -> PyResult<(Bound<'py, PyAny>, (String,))> {
    Ok((slf.get_type().getattr("from_yaml")?, (yaml,)))
}

/// The native module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    for (name, ty) in [
        ("MultibrainError", py.get_type::<MultibrainError>()),
        ("BodyError", py.get_type::<BodyError>()),
        ("BrainError", py.get_type::<BrainError>()),
        ("ControllerError", py.get_type::<ControllerError>()),
        ("ScenarioError", py.get_type::<ScenarioError>()),
        ("PhysicsError", py.get_type::<PhysicsError>()),
        ("ArtifactError", py.get_type::<ArtifactError>()),
        ("ParamsError", py.get_type::<ParamsError>()),
        ("RunError", py.get_type::<RunError>()),
    ] {
        m.add(name, ty)?;
    }
    m.add_class::<body::Body>()?;
    m.add_class::<body::Brain>()?;
    m.add_class::<body::Controller>()?;
    m.add_class::<world::Scenario>()?;
    m.add_class::<world::Physics>()?;
    m.add_class::<sim::Trajectory>()?;
    m.add_class::<params::Params>()?;
    m.add_class::<runs::Artifact>()?;
    m.add_class::<runs::Run>()?;
    m.add_class::<sim::Episode>()?;
    m.add_function(wrap_pyfunction!(sim::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate::evaluate, m)?)?;
    m.add("MAX_DURATION", robot::MAX_DURATION)?;
    Ok(())
}
