//! `Body` (a robot's morphology), `Brain` (one CPG's weights, as a NumPy vector in a fixed
//! layout for optimisers) and `Controller` (named brains and their decision tree).

use crate::{BodyError, BrainError, ControllerError, robot_err, to_py};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::body::{Descriptors, standard};
use robot::brain::CpgWeights;
use robot::controller::MultiBrain;
use std::path::PathBuf;

/// A robot body: a core, bricks and active hinges (Revolve2 v1 modules), validated.
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Body {
    pub(crate) inner: robot::body::Body,
}

#[pymethods]
impl Body {
    /// Pickles (and copies) as its YAML.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::reduce_by_yaml(slf.as_any(), slf.get().to_yaml())
    }

    /// A body from the text of a body file (`params/bodies/*.yaml`); a bad body is refused with
    /// `BodyError` naming the module path.
    #[staticmethod]
    fn from_yaml(text: &str) -> PyResult<Body> {
        let inner = robot::body::Body::from_yaml(text).map_err(robot_err)?;
        Ok(Body { inner })
    }

    /// A body from a body file.
    #[staticmethod]
    fn load(path: PathBuf) -> PyResult<Body> {
        let text = std::fs::read_to_string(&path)
            .map_err(|e| crate::RunError::new_err(format!("cannot read {}: {e}", path.display())))?;
        Body::from_yaml(&text)
    }

    /// One of the 22 standard robots of Revolve2 v1 by name (`standard_names()`).
    #[staticmethod]
    fn standard(name: &str) -> PyResult<Body> {
        let inner = standard::named(name).ok_or_else(|| {
            BodyError::new_err(format!(
                "no standard robot `{name}` (the standard robots: {})",
                Body::standard_names().join(", ")
            ))
        })?;
        Ok(Body { inner })
    }

    /// The names of the 22 standard robots.
    #[staticmethod]
    fn standard_names() -> Vec<&'static str> {
        standard::STANDARD.iter().map(|(n, _)| *n).collect()
    }

    /// The number of active hinges (one CPG oscillator each).
    #[getter]
    fn hinge_count(&self) -> usize {
        self.inner.hinge_count()
    }

    /// The number of modules, the core included.
    #[getter]
    fn module_count(&self) -> usize {
        self.inner.modules().len()
    }

    /// The morphology class: `core_only`, `snake`, `beyblade` or `other`.
    #[getter]
    fn morphology_class(&self) -> &'static str {
        Descriptors::of(&self.inner).class().name()
    }

    /// Table 1's morphology descriptors, by name.
    fn descriptors<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &Descriptors::of(&self.inner))
    }

    /// The length of a brain vector for this body (`Brain.to_vector`): 5 per hinge plus one
    /// per coupling, two per pair of neighbouring hinges.
    #[getter]
    fn weight_count(&self) -> usize {
        CpgWeights::vector_len(&self.inner)
    }

    /// The body as body-file YAML.
    fn to_yaml(&self) -> String {
        self.inner.to_yaml()
    }

    /// The body as URDF (one joint per hinge, named as `sim_robot`'s `joint_states`).
    #[pyo3(signature = (name = "multibrain_robot"))]
    fn urdf(&self, name: &str) -> String {
        robot::urdf::urdf(&self.inner, name)
    }

    fn __repr__(&self) -> String {
        format!(
            "Body(modules={}, hinges={}, class={})",
            self.module_count(),
            self.hinge_count(),
            self.morphology_class()
        )
    }

    fn __eq__(&self, other: &Body) -> bool {
        self.inner == other.inner
    }
}

/// One brain: the weights of a CPG network for a body, and the steering exponent `p` of
/// Fig. 2 (`None`: blind to the target).
///
/// As a vector (`to_vector`, the constructor): per hinge, in the body's hinge order, `w_yx,
/// w_xy, w_out, bias_x, bias_y`; then one weight per coupling, for each pair `(a, b)` of
/// neighbouring hinges `a -> b` then `b -> a` (the order phase 2's HyperNEAT writes them).
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Brain {
    pub(crate) inner: robot::controller::Brain,
}

impl Brain {
    /// The weights of `v` for `body`, in the vector layout ([`CpgWeights::from_vector`]).
    pub(crate) fn weights_of(body: &robot::body::Body, v: &[f64]) -> PyResult<CpgWeights> {
        CpgWeights::from_vector(body, v).map_err(robot_err)
    }
}

#[pymethods]
impl Brain {
    /// Pickles (and copies) as its YAML.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::reduce_by_yaml(slf.as_any(), slf.get().to_yaml())
    }

    /// A brain for `body` from a vector of `body.weight_count` values (see the class).
    #[new]
    #[pyo3(signature = (body, weights, steering = None))]
    fn new(body: &Body, weights: PyReadonlyArray1<'_, f64>, steering: Option<f64>) -> PyResult<Brain> {
        let weights = Brain::weights_of(&body.inner, weights.as_slice()?)?;
        Ok(Brain {
            inner: robot::controller::Brain { weights, steering },
        })
    }

    /// Random oscillating weights for `body` (Revolve2's random CPG, uniform in `[-scale,
    /// scale]`), from `seed`; `trainer bench` uses seed 42.
    #[staticmethod]
    #[pyo3(signature = (body, seed, scale = 1.0, steering = None))]
    fn random(body: &Body, seed: u64, scale: f64, steering: Option<f64>) -> Brain {
        let weights = CpgWeights::random(&body.inner, &mut ChaCha8Rng::seed_from_u64(seed), scale);
        Brain {
            inner: robot::controller::Brain { weights, steering },
        }
    }

    /// A brain from YAML (`weights:` and `steering:`, as an artifact's brains are written).
    #[staticmethod]
    fn from_yaml(text: &str) -> PyResult<Brain> {
        let inner = yaml_guard::from_str(text).map_err(|e| BrainError::new_err(format!("brain: {e}")))?;
        Ok(Brain { inner })
    }

    /// The weights as a vector for `body` (see the class). A brain whose couplings are not
    /// every neighbouring pair both ways, in order, has no vector: `BrainError`.
    fn to_vector<'py>(&self, py: Python<'py>, body: &Body) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let v = self.inner.weights.to_vector(&body.inner).map_err(robot_err)?;
        Ok(PyArray1::from_vec(py, v))
    }

    /// The steering exponent `p` (`None`: the brain ignores the target).
    #[getter]
    fn steering(&self) -> Option<f64> {
        self.inner.steering
    }

    /// The brain as YAML.
    fn to_yaml(&self) -> String {
        serde_yaml::to_string(&self.inner).expect("a brain always serialises")
    }

    fn __repr__(&self) -> String {
        format!(
            "Brain(hinges={}, couplings={}, steering={:?})",
            self.inner.weights.oscillators.len(),
            self.inner.weights.couplings.len(),
            self.inner.steering
        )
    }

    fn __eq__(&self, other: &Brain) -> bool {
        self.inner == other.inner
    }
}

/// A robot's controller: named brains and the decision tree that switches them (Fig. 3).
#[pyclass(module = "multibrain", frozen, from_py_object)]
#[derive(Clone)]
pub struct Controller {
    pub(crate) inner: MultiBrain,
}

#[pymethods]
impl Controller {
    /// One brain that runs all the time, under `name`.
    #[staticmethod]
    #[pyo3(signature = (brain, name = "gait"))]
    fn single(brain: &Brain, name: &str) -> Controller {
        Controller {
            inner: MultiBrain::single(name, brain.inner.clone()),
        }
    }

    /// The paper's two-brain controller: the Fig. 3 tree over a `rotate` and a `follow` brain
    /// (the follow brain keeps its steering).
    #[staticmethod]
    fn fig3(rotate: &Brain, follow: &Brain) -> Controller {
        let mut inner = MultiBrain::fig3(rotate.inner.weights.clone(), follow.inner.weights.clone());
        if let Some(f) = inner.brains.get_mut(robot::controller::FOLLOW) {
            f.steering = follow.inner.steering;
        }
        Controller { inner }
    }

    /// A controller from YAML (an artifact's `controller:`), checked against `body`.
    #[staticmethod]
    fn from_yaml(text: &str, body: &Body) -> PyResult<Controller> {
        let inner: MultiBrain =
            yaml_guard::from_str(text).map_err(|e| ControllerError::new_err(format!("controller: {e}")))?;
        inner.validate(&body.inner).map_err(robot_err)?;
        Ok(Controller { inner })
    }

    /// The brains by name.
    #[getter]
    pub(crate) fn brains(&self) -> std::collections::BTreeMap<String, Brain> {
        let brains = self.inner.brains.iter();
        brains
            .map(|(n, b)| (n.clone(), Brain { inner: b.clone() }))
            .collect()
    }

    /// The decision tree as data: its initial state, states and transitions (conditions with
    /// their thresholds), as an artifact writes it.
    fn tree<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.tree)
    }

    /// The controller as YAML.
    fn to_yaml(&self) -> String {
        serde_yaml::to_string(&self.inner).expect("a controller always serialises")
    }

    fn __repr__(&self) -> String {
        let names: Vec<&String> = self.inner.brains.keys().collect();
        format!("Controller(brains={names:?})")
    }
}
