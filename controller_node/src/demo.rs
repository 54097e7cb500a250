//! Search and chase through ROS 2: starts the simulated robot and the controller node as two
//! processes on loopback (talking only over DDS), runs a scenario to its end, stops both by
//! PID, and reads back what happened. Used by the `demo` binary and by the main job.
//!
//! The node processes never outlive this one: each watches its parent and stops as on SIGINT
//! when it is gone, however it ended (SIGKILL included; [`crate::PARENT_ENV`]), and a
//! controller that exits before the run ends stops the simulated robot and is an error.

use std::path::PathBuf;
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// What to run.
#[derive(Debug, Clone)]
pub struct DemoOptions {
    /// The robot artifact.
    pub artifact: PathBuf,
    /// `one`, `two` or a scenario YAML file.
    pub scenario: String,
    /// Most simulated seconds (the run ends when every target is reached).
    pub seconds: f64,
    /// Real time instead of lockstep.
    pub realtime: bool,
    /// DDS domain (loopback only).
    pub domain: u16,
    /// Where the simulated robot writes the run (JSON).
    pub trajectory: PathBuf,
    /// A bag of the whole run, recorded by the simulated robot.
    pub record: Option<PathBuf>,
    /// A bag of the controller node's own messages.
    pub record_controller: Option<PathBuf>,
    /// Physics steps per control period of the simulated robot (its default when `None`).
    pub physics_substeps: Option<u32>,
}

/// What happened.
#[derive(Debug, Clone)]
pub struct DemoRun {
    /// Simulated times at which targets were reached (s).
    pub reached: Vec<f64>,
    /// Control steps run.
    pub steps: usize,
    /// The controller's state at the end.
    pub final_state: String,
    /// Wall-clock seconds.
    pub wall: f64,
}

fn stop(mut child: Child) {
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let deadline = Instant::now() + Duration::from_secs(10);
    while child.try_wait().ok().flatten().is_none() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
    }
    if child.try_wait().ok().flatten().is_none() {
        let _ = child.kill();
    }
    let _ = child.wait();
}

/// Makes the node that `c` starts stop when this process dies ([`crate::PARENT_ENV`]).
fn die_with_parent(c: &mut Command) {
    c.env(crate::PARENT_ENV, std::process::id().to_string());
}

/// Which node ended first, its exit status, and the other one.
enum Ended {
    Sim(ExitStatus, Child),
    Controller(ExitStatus, Child),
}

fn wait_either(mut sim: Child, mut ctl: Child) -> std::io::Result<Ended> {
    loop {
        if let Some(status) = sim.try_wait()? {
            return Ok(Ended::Sim(status, ctl));
        }
        if let Some(status) = ctl.try_wait()? {
            return Ok(Ended::Controller(status, sim));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Runs `opts`; `launch(name)` gives the command that starts node `name` (`sim_robot` or
/// `controller_node`), to which the ROS arguments are appended.
pub fn run(
    opts: &DemoOptions,
    launch: &dyn Fn(&str) -> Command,
) -> Result<DemoRun, Box<dyn std::error::Error>> {
    let spawn = |bin: &str, params: Vec<(String, String)>| {
        let mut c = launch(bin);
        c.arg("--ros-args");
        for (k, v) in params {
            c.args(["-p".to_string(), format!("{k}:={v}")]);
        }
        c.env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
            .env("ROS_LOCALHOST_ONLY", "1")
            .env("ROS_DOMAIN_ID", opts.domain.to_string())
            .stdout(Stdio::inherit())
            .stderr(Stdio::inherit());
        die_with_parent(&mut c);
        c.spawn().map_err(|e| {
            format!(
                "cannot start {bin}: {e} (build the nodes with `cargo build --release -p controller_node`)"
            )
        })
    };
    let artifact = opts.artifact.display().to_string();
    let lockstep = (!opts.realtime).to_string();
    let mut ctl_params = vec![
        ("artifact".to_string(), artifact.clone()),
        ("lockstep".into(), lockstep.clone()),
    ];
    if let Some(r) = &opts.record_controller {
        ctl_params.push(("record".into(), r.display().to_string()));
    }
    let ctl = spawn("controller_node", ctl_params)?;
    let t0 = Instant::now();
    let mut sim_params = vec![
        ("artifact".to_string(), artifact),
        ("scenario".into(), opts.scenario.clone()),
        ("duration".into(), opts.seconds.to_string()),
        ("lockstep".into(), lockstep),
        ("trajectory_out".into(), opts.trajectory.display().to_string()),
    ];
    if let Some(r) = &opts.record {
        sim_params.push(("record".into(), r.display().to_string()));
    }
    if let Some(n) = opts.physics_substeps {
        sim_params.push(("physics_substeps".into(), n.to_string()));
    }
    let sim = match spawn("sim_robot", sim_params) {
        Ok(s) => s,
        Err(e) => {
            stop(ctl);
            return Err(e.into());
        }
    };
    let status = match wait_either(sim, ctl)? {
        Ended::Sim(status, ctl) => {
            stop(ctl);
            status
        }
        Ended::Controller(status, sim) => {
            stop(sim);
            return Err(format!("controller_node exited ({status}) before the run ended").into());
        }
    };
    if !status.success() {
        return Err(format!("sim_robot failed ({status})").into());
    }
    let run: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&opts.trajectory)?)?;
    let samples = run["samples"].as_array().cloned().unwrap_or_default();
    Ok(DemoRun {
        reached: run["reached"]
            .as_array()
            .map(|a| a.iter().filter_map(|v| v.as_f64()).collect())
            .unwrap_or_default(),
        steps: samples.len().saturating_sub(1),
        final_state: samples
            .last()
            .and_then(|s| s["state"].as_str())
            .unwrap_or("-")
            .to_string(),
        wall: t0.elapsed().as_secs_f64(),
    })
}
