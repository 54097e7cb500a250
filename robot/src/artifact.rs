//! The robot artifact: what the trainer exports and the ROS node runs.
//!
//! One YAML file with the body, the multi-brain controller (one CPG weight set per task and
//! the decision tree) and free-form provenance (parameters, seed, individuals, fitness).
//! Loading checks every brain against the body, so an artifact whose brains were made for
//! another body is refused with the brain's name and what does not fit.

use crate::body::Body;
use crate::controller::MultiBrain;
use crate::error::{Result, RobotError};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A robot ready to run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Artifact {
    /// The morphology (the body-file format under `body:`).
    pub body: Body,
    /// The brains and the decision tree.
    pub controller: MultiBrain,
    /// Where it came from: parameters, seed, run, individuals, fitness. Not interpreted.
    #[serde(default, skip_serializing_if = "serde_yaml::Value::is_null")]
    pub provenance: serde_yaml::Value,
}

impl Artifact {
    /// Parses and checks an artifact.
    pub fn from_yaml(text: &str) -> Result<Self> {
        let a: Artifact = serde_yaml::from_str(text).map_err(|source| RobotError::Yaml {
            what: "robot artifact",
            source,
        })?;
        a.controller.validate(&a.body)?;
        Ok(a)
    }

    /// Reads and checks an artifact file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| RobotError::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_yaml(&text)
    }

    /// The artifact as YAML.
    pub fn to_yaml(&self) -> String {
        serde_yaml::to_string(self).expect("an artifact always serialises")
    }
}
