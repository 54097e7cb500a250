//! Recording throughput over DDS on loopback: a publisher in this process sends
//! `sensor_msgs/msg/JointState` (9 joints) to a `bag record` process, first at 1 kHz for 10 s,
//! then at 5 and 10 kHz and unpaced for 3 s each. Prints what arrived in the bag, the data rate, and the
//! recorder's CPU time (from /proc), and how often the writer waited on a full send window.
//! A domain of its own, loopback only.
//!
//! ```sh
//! cargo build --release -p bags && cargo run --release -p bags --example bench_record
//! ```

use msgs::dds::{self, EndpointQos, RawCdr};
use msgs::{Header, JOINT_STATE, JointState, Time, encode};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// utime + stime of process `pid` in seconds (Linux).
fn cpu_seconds(pid: u32) -> f64 {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
    let after = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 = f
        .get(11..13)
        .map_or(0.0, |v| v.iter().filter_map(|x| x.parse::<f64>().ok()).sum());
    ticks / 100.0 // USER_HZ
}

fn message(i: u64, names: &[String]) -> RawCdr {
    let x = i as f64 * 1e-3;
    RawCdr(encode(&JointState {
        header: Header {
            stamp: Time::from_nanos(i * 1_000_000),
            frame_id: "core".into(),
        },
        name: names.to_vec(),
        position: (0..9).map(|h| (x + h as f64).sin()).collect(),
        velocity: (0..9).map(|h| (x + h as f64).cos()).collect(),
        effort: vec![0.1; 9],
    }))
}

/// Writes `m`, waiting while the reliable writer's send window is full (`WouldBlock`: the reader
/// has not acknowledged enough yet, the back-pressure of reliable QoS); returns how many writes
/// blocked, which the benchmark prints rather than failing on.
fn write_waiting(w: &rustdds::no_key::DataWriter<RawCdr, dds::RawAdapter>, mut m: RawCdr) -> u64 {
    let mut blocked = 0;
    loop {
        match w.write(m, None) {
            Ok(()) => return blocked,
            Err(rustdds::dds::WriteError::WouldBlock { data }) if blocked < 10_000 => {
                blocked += 1;
                m = data;
                std::thread::sleep(Duration::from_millis(1));
            }
            Err(e) => panic!("write: {e}"),
        }
    }
}

fn run(label: &str, rate_hz: Option<f64>, seconds: f64) {
    let bin = std::env::current_exe().unwrap().parent().unwrap().join("../bag");
    let dir = std::env::temp_dir().join(format!("multibrain_bench_record_{}_{label}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // A domain no other multibrain run on this machine holds.
    let lease = dds::DomainLease::acquire(None).unwrap();
    let mut rec = Command::new(&bin)
        .args(["record", "/joint_states", "--quiet", "-o"])
        .arg(&dir)
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_DOMAIN_ID", lease.domain().to_string())
        .env("RUST_LOG", "off")
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e} (build with `cargo build --release -p bags`)",
                bin.display()
            )
        });
    let ctx = dds::context_in(lease.domain()).unwrap();
    let w = dds::raw_writer(&ctx, "/joint_states", JOINT_STATE.name, EndpointQos::DEFAULT).unwrap();
    std::thread::sleep(Duration::from_millis(2500)); // discovery
    let names: Vec<String> = (0..9).map(|h| format!("hinge_{h}")).collect();
    let cpu0 = cpu_seconds(rec.id());
    let (t0, mut sent, mut bytes, mut blocked) = (Instant::now(), 0u64, 0u64, 0u64);
    while t0.elapsed().as_secs_f64() < seconds {
        if let Some(hz) = rate_hz {
            let due = t0 + Duration::from_secs_f64(sent as f64 / hz);
            if let Some(d) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(d);
            }
        }
        let m = message(sent, &names);
        bytes += m.0.len() as u64;
        blocked += write_waiting(&w, m);
        sent += 1;
    }
    let wall = t0.elapsed().as_secs_f64();
    std::thread::sleep(Duration::from_millis(1000)); // let the last ones arrive
    let cpu = cpu_seconds(rec.id()) - cpu0;
    let _ = Command::new("kill")
        .args(["-INT", &rec.id().to_string()])
        .status();
    rec.wait().unwrap();
    let got = bags::read_messages(&dir).unwrap().len() as u64;
    let disk: u64 = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok()?.metadata().ok())
        .map(|m| m.len())
        .sum();
    println!(
        "{label}: sent {sent} in {wall:.2} s ({:.0} msg/s, {:.2} MB/s of CDR); recorded {got} ({} lost); \
         recorder CPU {cpu:.2} s = {:.1} % of a core; bag {:.2} MB on disk; \
         writer blocked {blocked} times (window full)",
        sent as f64 / wall,
        bytes as f64 / wall * 1e-6,
        sent - got,
        100.0 * cpu / (wall + 1.0),
        disk as f64 * 1e-6
    );
    let _ = std::fs::remove_dir_all(Path::new(&dir));
}

fn main() {
    run("1 kHz", Some(1000.0), 10.0);
    run("5 kHz", Some(5000.0), 3.0);
    run("10 kHz", Some(10000.0), 3.0);
    // Unpaced, the writer's keep-last-10 history overwrites what the recorder has not fetched
    // yet (allowed by reliable QoS with KEEP_LAST): the count recorded is the recorder's ceiling.
    run("unpaced", None, 3.0);
}
