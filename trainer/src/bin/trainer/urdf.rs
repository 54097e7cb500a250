//! `trainer urdf`: the URDF of an artifact's (or a body file's) body, and ros2_control's
//! controller parameters for it.

use crate::Cx;
use robot::artifact::Artifact;
use robot::body::Body;
use std::path::PathBuf;
use trainer::{Result, TrainerError};

#[derive(clap::Args)]
pub struct Args {
    /// The robot artifact (or a body file).
    artifact: PathBuf,
    /// The URDF file to write (default: standard output).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Also write ros2_control's parameter file for a `forward_position_controller` of
    /// the URDF's joints, in the order of the node's commands.
    #[arg(long)]
    ros2_control: Option<PathBuf>,
}

pub fn run(a: Args, cx: &Cx) -> Result<()> {
    let text = yaml_guard::read(&a.artifact).map_err(|e| TrainerError::Io {
        what: format!("cannot read {}", a.artifact.display()),
        source: e,
    })?;
    let body = match Artifact::from_yaml(&text) {
        Ok(artifact) => artifact.body,
        Err(_) => Body::from_yaml(&text)?,
    };
    let name = a
        .artifact
        .file_stem()
        .map_or("robot".into(), |s| s.to_string_lossy().into_owned());
    let urdf = robot::urdf::urdf(&body, &name);
    if let Some(path) = &a.ros2_control {
        crate::wrote(path, &robot::urdf::ros2_control_parameters(&body), cx.quiet)?;
    }
    match &a.out {
        Some(path) => crate::wrote(path, &urdf, cx.quiet),
        None => {
            trainer::say_raw!("{urdf}");
            Ok(())
        }
    }
}
