//! The controller node's cost and latency over loopback DDS.
//!
//! 1. CPU, wake-ups and memory: `controller_node` at 60 Hz on wall time for 10 s (after 2 s of
//!    warm-up) while this process publishes target observations at 60 Hz; CPU seconds and
//!    context switches (each a wake-up of a thread that slept, or a preemption) per thread from
//!    `/proc/PID/task/*/schedstat` (nanoseconds) and `status`, resident memory from
//!    `/proc/PID/status`.
//! 2. Latency: in lockstep the node answers each observation at once; this process sends an
//!    observation and waits for the stamped answer, `--round-trips` times back to back (default
//!    10,000), then `--paced` times one every 1/60 s as a 60 Hz robot would (default 10,000,
//!    about 167 s; 0 skips it): the observation-to-command time's median, p90, p99, p99.9 and
//!    max, and the node's CPU and wake-ups per round trip.
//!
//! The benchmark and its nodes run on a DDS domain of their own (`ROS_DOMAIN_ID` if set, else
//! a free one), so that another run on the machine does not feed them.
//!
//! ```sh
//! ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST cargo run --release -p controller_node --example bench_node -- [--round-trips N] [--paced N]
//! ```

use controller_node::dds;
use controller_node::ros_args::RosArgs;
use msgs::{ControllerState, Header, TargetObservation, Time};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// One thread of a process: its name, CPU seconds and context switches so far.
#[derive(Debug, Clone)]
struct Thread {
    name: String,
    cpu: f64,
    switches: u64,
}

/// The threads of process `pid` (from `/proc/PID/task`).
fn threads(pid: u32) -> Vec<Thread> {
    let mut out = Vec::new();
    for task in std::fs::read_dir(format!("/proc/{pid}/task")).unwrap().flatten() {
        let (Ok(stat), Ok(status)) = (
            std::fs::read_to_string(task.path().join("stat")),
            std::fs::read_to_string(task.path().join("status")),
        ) else {
            continue; // the thread ended meanwhile
        };
        let name = stat[stat.find('(').unwrap() + 1..stat.rfind(')').unwrap()].to_string();
        // Time on the CPU in nanoseconds (the scheduler's own count; `stat`'s user and
        // system times come in 10 ms ticks, too coarse for a few ms per second).
        let cpu_ns: f64 = std::fs::read_to_string(task.path().join("schedstat"))
            .ok()
            .and_then(|s| s.split_whitespace().next()?.parse().ok())
            .unwrap_or(0.0);
        let switches = status
            .lines()
            .filter(|l| l.contains("ctxt_switches:"))
            .filter_map(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
            .sum();
        out.push(Thread {
            name,
            cpu: cpu_ns * 1e-9,
            switches,
        });
    }
    out
}

/// What the threads of `pid` did since `before`, by name (threads of one name summed), per
/// `per` units: (name, CPU ms, context switches), the busiest first.
fn since(pid: u32, before: &[Thread], per: f64) -> Vec<(String, f64, f64)> {
    let mut by_name: std::collections::BTreeMap<String, (f64, f64)> = Default::default();
    for t in threads(pid) {
        let e = by_name.entry(t.name).or_default();
        e.0 += t.cpu;
        e.1 += t.switches as f64;
    }
    for b in before {
        if let Some(e) = by_name.get_mut(&b.name) {
            e.0 -= b.cpu;
            e.1 -= b.switches as f64;
        }
    }
    let mut out: Vec<(String, f64, f64)> = by_name
        .into_iter()
        .map(|(n, (cpu, switches))| (n, cpu * 1e3 / per, switches / per))
        .collect();
    out.sort_by(|a, b| b.1.total_cmp(&a.1).then(b.2.total_cmp(&a.2)));
    out
}

/// The per-thread lines of [`since`], `unit` naming what they are per.
fn thread_lines(rows: &[(String, f64, f64)], unit: &str) -> String {
    let total = rows.iter().fold((0.0, 0.0), |t, r| (t.0 + r.1, t.1 + r.2));
    let mut out = format!(
        "  all threads: {:.2} ms CPU and {:.1} wake-ups per {unit}\n",
        total.0, total.1
    );
    for (name, cpu, switches) in rows.iter().filter(|r| r.1 > 0.0 || r.2 > 0.0) {
        out += &format!("  {name:<16} {cpu:>8.2} ms CPU {switches:>8.1} wake-ups\n");
    }
    out
}

/// The value of `--NAME N` among the program's arguments, else `default`.
fn arg(name: &str, default: usize) -> usize {
    let args: Vec<String> = std::env::args().collect();
    let at = args.iter().position(|a| a == name);
    at.map_or(default, |k| {
        args.get(k + 1)
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("{name} takes a count"))
    })
}

/// The distribution of `v` (seconds) in microseconds: median, p90, p99, p99.9, max.
fn distribution(mut v: Vec<f64>) -> String {
    v.sort_by(f64::total_cmp);
    let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize] * 1e6;
    format!(
        "median {:.0} us, p90 {:.0} us, p99 {:.0} us, p99.9 {:.0} us, max {:.0} us",
        q(0.5),
        q(0.9),
        q(0.99),
        q(0.999),
        q(1.0)
    )
}

/// The `n` slowest of `rtt` ((seconds into the run, round trip seconds)), in the order they
/// came: to see whether the tail keeps a period (a timer's) or none (the scheduler's).
fn slowest(rtt: &[(f64, f64)], n: usize) -> String {
    let mut v = rtt.to_vec();
    v.sort_by(|a, b| b.1.total_cmp(&a.1));
    v.truncate(n);
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let list: Vec<String> = v
        .iter()
        .map(|(at, r)| format!("{:.0} us at {at:.3} s", r * 1e6))
        .collect();
    format!("the {n} slowest: {}", list.join(", "))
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

/// `controller_node` on loopback in `domain` with the artifact `artifact` and one more
/// parameter `param` (`NAME:=VALUE`), its log in [`node_log`].
fn spawn(domain: u16, artifact: &str, param: &str) -> std::process::Child {
    let bin = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("controller_node");
    let log = std::fs::File::create(node_log()).unwrap();
    Command::new(bin)
        .args(["--ros-args", "-p", &format!("artifact:={artifact}"), "-p", param])
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .env("ROS_DOMAIN_ID", domain.to_string())
        .stdout(Stdio::null())
        .stderr(log)
        .spawn()
        .expect("build the node first: cargo build --release -p controller_node")
}

/// Where the node's log goes (the latest node's), to say what it said when it answers nothing.
fn node_log() -> std::path::PathBuf {
    std::env::temp_dir().join(format!("bench_node_{}.log", std::process::id()))
}

fn main() {
    assert!(
        dds::loopback_only(),
        "set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST"
    );
    let artifact = concat!(env!("CARGO_MANIFEST_DIR"), "/../params/robots/quick.yaml");
    let lease = dds::DomainLease::for_run(None).unwrap();
    let domain = lease.domain();
    let ctx = dds::context_in(domain).unwrap();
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

    // 1. CPU, wake-ups and memory at 60 Hz.
    let mut child = spawn(domain, artifact, "duration:=14.0");
    let t0 = Instant::now();
    let mut before = None;
    let mut steps = 0;
    while t0.elapsed() < Duration::from_secs(12) {
        let _ = target.publish(obs(Time::default()));
        while let Ok(Some(_)) = state.take() {
            if before.is_some() {
                steps += 1;
            }
        }
        if before.is_none() && t0.elapsed() >= Duration::from_secs(2) {
            before = Some(threads(child.id()));
        }
        std::thread::sleep(Duration::from_micros(16_667));
    }
    let rows = since(child.id(), &before.unwrap(), 10.0);
    let cpu: f64 = rows.iter().map(|r| r.1).sum();
    let rss = rss_mib(child.id());
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let _ = child.wait();
    println!(
        "controller_node at 60 Hz (9 hinges): {cpu:.1} ms CPU per second of control ({:.2} % of a core), {rss:.1} MiB resident, {steps} states received in 10 s",
        cpu / 10.0
    );
    print!("{}", thread_lines(&rows, "second"));

    // 2. Latency, lockstep: back to back, then paced at 60 Hz.
    let mut child = spawn(domain, artifact, "lockstep:=true");
    let mut k: u64 = 1;
    let mut run = |n: usize, pace: Option<Duration>| {
        let (mut rtt, start) = (Vec::new(), Instant::now());
        let limit = Duration::from_secs(60) + pace.unwrap_or_default() * n as u32;
        while rtt.len() < n && start.elapsed() < limit {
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
                let at = sent.duration_since(start).as_secs_f64();
                rtt.push((at, sent.elapsed().as_secs_f64()));
            }
            k += 1;
            if let Some(p) = pace {
                std::thread::sleep(p.saturating_sub(sent.elapsed()));
            }
        }
        rtt
    };
    let _ = run(50, None); // discovery and warm-up
    for (name, n, pace) in [
        ("back to back", arg("--round-trips", 10_000), None),
        (
            "one every 1/60 s",
            arg("--paced", 10_000),
            Some(Duration::from_micros(16_667)),
        ),
    ] {
        if n == 0 {
            continue;
        }
        let before = threads(child.id());
        let rtt = run(n, pace);
        if rtt.is_empty() {
            let log = std::fs::read_to_string(node_log()).unwrap_or_default();
            eprintln!(
                "lockstep ({name}): the node answered none of the observations (no latency figures); its log:\n{log}"
            );
            std::process::exit(1);
        }
        let rows = since(child.id(), &before, rtt.len() as f64);
        println!(
            "observation -> command over loopback (lockstep, {name}, {} round trips): {}",
            rtt.len(),
            distribution(rtt.iter().map(|r| r.1).collect())
        );
        println!("  {}", slowest(&rtt, 10));
        print!("{}", thread_lines(&rows, "round trip"));
    }
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let _ = child.wait();
    let _ = std::fs::remove_file(node_log());
}
