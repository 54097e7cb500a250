//! The controller node's cost and latency over loopback DDS.
//!
//! 1. CPU and memory: `controller_node` at 60 Hz on wall time for 10 s (after 2 s of warm-up)
//!    while this process publishes target observations at 60 Hz; CPU seconds from
//!    `/proc/PID/stat`, resident memory from `/proc/PID/status`.
//! 2. Latency: in lockstep mode the node answers each observation at once; this process sends
//!    an observation and waits for the stamped answer, 2000 times: observation-to-command
//!    time, median and 99th percentile.
//!
//! ```sh
//! ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST cargo run --release -p controller_node --example bench_node
//! ```

use controller_node::dds;
use controller_node::ros_args::RosArgs;
use msgs::{ControllerState, Header, TargetObservation, Time};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn cpu_seconds(pid: u32) -> f64 {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap();
    let fields: Vec<&str> = stat.rsplit(')').next().unwrap().split_whitespace().collect();
    let ticks: f64 = fields[11].parse::<f64>().unwrap() + fields[12].parse::<f64>().unwrap();
    ticks / 100.0 // USER_HZ
}

fn rss_mib(pid: u32) -> f64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let kb: f64 = status
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .unwrap()
        .parse()
        .unwrap();
    kb / 1024.0
}

fn spawn(args: &[&str]) -> std::process::Child {
    let bin = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("controller_node");
    Command::new(bin)
        .args(args)
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("build the node first: cargo build --release -p controller_node")
}

fn main() {
    assert!(
        dds::loopback_only(),
        "set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST"
    );
    let artifact = concat!(env!("CARGO_MANIFEST_DIR"), "/../params/robots/quick.yaml");
    let ctx = dds::context().unwrap();
    let mut node = dds::node(&ctx, &RosArgs::parse("bench", &[]).unwrap()).unwrap();
    let qos = dds::reliable(10);
    let target = dds::publisher::<TargetObservation>(&mut node, "/target", &qos).unwrap();
    let state = dds::subscription::<ControllerState>(&mut node, "/controller_state", &qos).unwrap();
    let obs = |stamp: Time| TargetObservation {
        header: Header {
            stamp,
            frame_id: "core".into(),
        },
        visible: true,
        angle: 0.1,
        distance: 3.0,
        all_reached: false,
    };

    // 1. CPU and memory at 60 Hz.
    let mut child = spawn(&[
        "--ros-args",
        "-p",
        &format!("artifact:={artifact}"),
        "-p",
        "duration:=14.0",
    ]);
    let t0 = Instant::now();
    let mut cpu0 = None;
    let mut steps = 0;
    while t0.elapsed() < Duration::from_secs(12) {
        let _ = target.publish(obs(Time::default()));
        while let Ok(Some(_)) = state.take() {
            if cpu0.is_some() {
                steps += 1;
            }
        }
        if cpu0.is_none() && t0.elapsed() >= Duration::from_secs(2) {
            cpu0 = Some(cpu_seconds(child.id()));
        }
        std::thread::sleep(Duration::from_micros(16_667));
    }
    let cpu = cpu_seconds(child.id()) - cpu0.unwrap();
    let rss = rss_mib(child.id());
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let _ = child.wait();
    println!(
        "controller_node at 60 Hz (9 hinges): {:.1} ms CPU per second of control ({:.2} % of a core), {rss:.1} MiB resident, {steps} states received in 10 s",
        cpu / 10.0 * 1e3,
        cpu / 10.0 * 100.0
    );

    // 2. Latency, lockstep.
    let mut child = spawn(&[
        "--ros-args",
        "-p",
        &format!("artifact:={artifact}"),
        "-p",
        "lockstep:=true",
    ]);
    let mut rtt = Vec::new();
    let mut k: u64 = 1;
    let start = Instant::now();
    while rtt.len() < 2000 && start.elapsed() < Duration::from_secs(60) {
        let stamp = Time::from_nanos(k * 16_666_667);
        let sent = Instant::now();
        let _ = target.publish(obs(stamp));
        let mut answered = false;
        while sent.elapsed() < Duration::from_millis(200) {
            if let Ok(Some((s, _))) = state.take()
                && s.header.stamp == stamp
            {
                answered = true;
                break;
            }
            std::hint::spin_loop();
        }
        if answered && k > 20 {
            rtt.push(sent.elapsed().as_secs_f64());
        }
        k += 1;
    }
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let _ = child.wait();
    if rtt.is_empty() {
        eprintln!(
            "lockstep: the node answered none of {} observations in 60 s (no latency figures)",
            k - 1
        );
        std::process::exit(1);
    }
    rtt.sort_by(f64::total_cmp);
    let q = |p: f64| rtt[((rtt.len() - 1) as f64 * p).round() as usize] * 1e6;
    println!(
        "observation -> command over loopback (lockstep, {} samples): median {:.0} us, p99 {:.0} us, max {:.0} us",
        rtt.len(),
        q(0.5),
        q(0.99),
        q(1.0)
    );
}
