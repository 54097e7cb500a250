//! The robot artifact: what the trainer exports and the ROS node runs.
//!
//! One YAML file with the body, the multi-brain controller (one CPG weight set per task and
//! the decision tree) and free-form provenance (parameters, seed, individuals, fitness).
//! Loading checks every brain against the body, so an artifact whose brains were made for
//! another body is refused with the brain's name and what does not fit.
//!
//! Formats: 1 (no `format` key, before 2026-12-15) was trained with
//! [`PhysicsConfig::legacy`]; 2 (2026-12-15) names its physics (`physics:`), which every
//! consumer simulates it with; 3 (2026-12-16) adds the physics settings of that day, which a
//! format-2 file lacks and reads as it was made (`PhysicsConfig::fill_added`); 4 (2026-12-21)
//! may carry a third brain and tree conditions on the core's tilt (`any`, `tilt_above`,
//! `held_for`), which an older build must refuse as a newer format. A format this build does
//! not know is refused.

use crate::body::Body;
use crate::controller::MultiBrain;
use crate::error::{Result, RobotError};
use crate::physics::PhysicsConfig;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The artifact format the trainer's export writes (a two-brain robot).
pub const ARTIFACT_FORMAT: u32 = 3;

/// The artifact format of a robot whose tree sees the core's tilt (`trainer extend`), and the
/// newest this build reads.
pub const TREE_FORMAT: u32 = 4;

/// A robot ready to run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Artifact {
    /// The artifact format ([`ARTIFACT_FORMAT`] when written by this build).
    #[serde(default = "format_1")]
    pub format: u32,
    /// The morphology (the body-file format under `body:`).
    pub body: Body,
    /// The brains and the decision tree.
    pub controller: MultiBrain,
    /// The physics the brains were trained with, and every simulation of this robot uses.
    #[serde(default = "PhysicsConfig::legacy")]
    pub physics: PhysicsConfig,
    /// Where it came from: parameters, seed, run, individuals, fitness. Not interpreted.
    #[serde(default, skip_serializing_if = "serde_yaml::Value::is_null")]
    pub provenance: serde_yaml::Value,
}

fn format_1() -> u32 {
    1
}

impl Artifact {
    /// Parses and checks an artifact: its format, its physics, every brain against the body.
    pub fn from_yaml(text: &str) -> Result<Self> {
        // The format first, so that a newer file is refused as such, not for a field it added.
        #[derive(Deserialize)]
        struct Format {
            #[serde(default = "format_1")]
            format: u32,
        }
        let yaml = |source| RobotError::Yaml {
            what: "robot artifact",
            source,
        };
        let format = yaml_guard::from_str::<Format>(text).map_err(yaml)?.format;
        if !(1..=TREE_FORMAT).contains(&format) {
            return Err(RobotError::InvalidArtifact(format!(
                "format {format} is not one this build reads (1 to {TREE_FORMAT}); a newer multibrain wrote it"
            )));
        }
        let a: Artifact = PhysicsConfig::parse_filled(text, &["physics"]).map_err(yaml)?;
        if format == 1 && a.physics != PhysicsConfig::legacy() {
            return Err(RobotError::InvalidArtifact(
                "a format-1 artifact has no `physics:` (add `format: 2` to give one)".into(),
            ));
        }
        a.physics
            .validate()
            .map_err(|e| RobotError::InvalidArtifact(format!("physics: {e}")))?;
        a.controller.validate(&a.body)?;
        Ok(a)
    }

    /// Reads and checks an artifact file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = yaml_guard::read(path).map_err(|source| RobotError::Io {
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
