//! Bag writing throughput: 100,000 JointState messages (9 joints, 1 kHz stamps) into a zstd
//! MCAP bag, timed end to end (encode, write, finish). This is the writer alone; recording
//! over DDS is measured by `bench_record`.
//!
//! ```sh
//! cargo run --release -p bags --example bench_write
//! ```

use msgs::{Header, JOINT_STATE, JointState, Time};
use std::time::Instant;

fn main() {
    let dir = std::env::temp_dir().join(format!("multibrain_bench_bag_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let n = 100_000u64;
    let names: Vec<String> = (0..9).map(|h| format!("hinge_{h}")).collect();
    let t0 = Instant::now();
    let mut w = bags::BagWriter::create(&dir).unwrap();
    let topic = w.add_topic("/joint_states", &JOINT_STATE).unwrap();
    let mut raw = 0usize;
    for k in 0..n {
        let t = k * 1_000_000;
        let x = k as f64 * 1e-3;
        let msg = JointState {
            header: Header {
                stamp: Time::from_nanos(t),
                frame_id: String::new(),
            },
            name: names.clone(),
            position: (0..9).map(|h| (x + h as f64).sin()).collect(),
            velocity: (0..9).map(|h| (x + h as f64).cos()).collect(),
            effort: Vec::new(),
        };
        let cdr = msgs::encode(&msg);
        raw += cdr.len();
        w.write_cdr(topic, t, t, &cdr).unwrap();
    }
    w.finish().unwrap();
    let s = t0.elapsed().as_secs_f64();
    let file: u64 = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().metadata().unwrap().len())
        .sum();
    println!(
        "{n} JointState messages ({:.1} MB of CDR) in {s:.3} s: {:.0} messages/s, {:.1} MB/s of CDR; bag on disk {:.1} MB (zstd); a 1 kHz stream uses {:.2} % of that",
        raw as f64 / 1e6,
        n as f64 / s,
        raw as f64 / 1e6 / s,
        file as f64 / 1e6,
        1000.0 / (n as f64 / s) * 100.0
    );
    let _ = std::fs::remove_dir_all(&dir);
}
