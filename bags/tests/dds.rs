//! `bag record` and `bag play` over DDS on loopback: every test uses its own domain, starts
//! only its own processes (ended by PID), and is bounded in time.

use bags::{BagInfo, BagMessage, BagWriter, TopicType, read_messages};
use msgs::dds::{self, EndpointQos, RawCdr};
use msgs::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn tmp(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A DDS domain of this test's own, free of every other multibrain run on the machine.
fn free_domain() -> dds::DomainLease {
    dds::DomainLease::acquire(None).unwrap()
}

/// `bag ARGS` on loopback in `domain`, stderr captured.
fn bag(domain: u16, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_bag"));
    c.args(args)
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        .env("ROS_LOCALHOST_ONLY", "1")
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("RUST_LOG", "off")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    c
}

/// Waits at most `limit` for `child`, killing it past that; its stderr.
fn finish(mut child: Child, limit: Duration) -> (bool, String) {
    let t0 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t0.elapsed() > limit {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn interrupt(child: &Child) {
    let ok = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
}

fn by_topic(messages: &[BagMessage]) -> BTreeMap<String, Vec<Vec<u8>>> {
    let mut m: BTreeMap<String, Vec<Vec<u8>>> = BTreeMap::new();
    for x in messages {
        m.entry(x.topic.clone()).or_default().push(x.data.clone());
    }
    m
}

/// The same messages, in order, per topic, byte for byte up to the wire's padding: DDS pads
/// every payload to a multiple of 4 bytes and RustDDS does not say how much was padding, so a
/// recorded message may end in up to 3 more zero bytes than it was sent with (CDR readers,
/// rosbags and mcap-ros2 included, ignore them).
fn same_up_to_padding(got: &BTreeMap<String, Vec<Vec<u8>>>, want: &BTreeMap<String, Vec<Vec<u8>>>) {
    assert_eq!(got.keys().collect::<Vec<_>>(), want.keys().collect::<Vec<_>>());
    for (topic, sent) in want {
        assert_eq!(got[topic].len(), sent.len(), "{topic}: every message once");
        for (k, (r, m)) in got[topic].iter().zip(sent).enumerate() {
            let pad = r.len().checked_sub(m.len());
            assert!(
                pad.is_some_and(|p| p < 4 && r[..m.len()] == m[..] && r[m.len()..].iter().all(|&b| b == 0)),
                "{topic} #{k}: {} bytes recorded, {} sent",
                r.len(),
                m.len()
            );
        }
    }
}

fn python_check(dir: &Path) -> serde_json::Value {
    let out = Command::new("python3")
        .arg(root().join("tools/check_bag.py"))
        .arg(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}\n{}\n(needs `pip install rosbags mcap mcap-ros2-support`, which tools/test.sh provisions)",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Records while `bag play` plays `source` (at `rate`), stops the recorder with SIGINT once
/// the player is done, and returns the recorder's stderr.
fn play_and_record(domain: u16, source: &Path, out: &Path, play_args: &[&str]) -> String {
    let out_s = out.display().to_string();
    let rec = bag(domain, &["record", "--all", "-o", &out_s, "--duration", "60"])
        .spawn()
        .unwrap();
    let src = source.display().to_string();
    let mut args = vec!["play", src.as_str(), "--delay", "2.5"];
    args.extend_from_slice(play_args);
    let (ok, err) = finish(bag(domain, &args).spawn().unwrap(), Duration::from_secs(60));
    assert!(ok, "bag play failed: {err}");
    std::thread::sleep(Duration::from_millis(500));
    interrupt(&rec);
    let (ok, err) = finish(rec, Duration::from_secs(20));
    assert!(ok, "bag record did not stop cleanly on SIGINT: {err}");
    err
}

#[test]
fn playing_the_sample_bag_into_bag_record_gives_the_same_messages() {
    let sample = root().join("bags/samples/chase_10s");
    let out = tmp("rec_sample");
    let lease = free_domain();
    play_and_record(lease.domain(), &sample, &out, &["--rate", "4"]);
    let want = read_messages(&sample).unwrap();
    let got = read_messages(&out).unwrap();
    assert_eq!(got.len(), want.len(), "every message of the sample arrives once");
    same_up_to_padding(&by_topic(&got), &by_topic(&want));
    // Types, hashes and QoS as the player offered them (the sample's: reliable, volatile).
    let (a, b) = (BagInfo::read(&sample).unwrap(), BagInfo::read(&out).unwrap());
    let meta = |i: &BagInfo| {
        let mut v: Vec<_> = i
            .topics_with_message_count
            .iter()
            .map(|t| {
                (
                    t.topic_metadata.name.clone(),
                    t.topic_metadata.ty.clone(),
                    t.topic_metadata.type_description_hash.clone(),
                    t.message_count,
                )
            })
            .collect();
        v.sort();
        v
    };
    assert_eq!(meta(&a), meta(&b));
    assert_eq!(
        b.topics_with_message_count[0].topic_metadata.offered_qos_profiles,
        bags::qos_profiles(EndpointQos::DEFAULT)
    );
    // Log times are receive times: spread over about 10 s / 4.
    let span = got.iter().map(|m| m.log_time).max().unwrap() - got.iter().map(|m| m.log_time).min().unwrap();
    assert!((1.5e9..6e9).contains(&(span as f64)), "span {span} ns");
    // Third-party readers agree.
    let report = python_check(&out);
    assert_eq!(report["rosbags"]["/joint_states"], 600);
    assert_eq!(report["mcap_ros2"]["/controller_state"], 600);
}

#[test]
fn a_bag_written_by_rosbags_plays_with_bag() {
    let src = tmp("rosbags_src");
    let out = Command::new("python3")
        .arg(root().join("tools/write_bag_rosbags.py"))
        .arg(&src)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rec = tmp("rec_rosbags");
    let lease = free_domain();
    play_and_record(lease.domain(), &src, &rec, &["--fast", "--remap", "/x:=/renamed"]);
    let got = by_topic(&read_messages(&rec).unwrap());
    let mut want = by_topic(&read_messages(&src).unwrap());
    let x = want.remove("/x").unwrap();
    want.insert("/renamed".into(), x);
    same_up_to_padding(&got, &want);
    let xs: Vec<f64> = got["/renamed"]
        .iter()
        .map(|d| decode::<Float64Msg>(d).unwrap().data)
        .collect();
    assert_eq!(xs, (0..50).map(|i| i as f64 * 0.5).collect::<Vec<_>>());
    python_check(&rec);
}

#[test]
fn a_killed_recorder_loses_at_most_the_last_second() {
    let lease = free_domain();
    let domain = lease.domain();
    let out = tmp("rec_killed");
    let out_s = out.display().to_string();
    let mut rec = bag(
        domain,
        &["record", "/joint_states", "-o", &out_s, "--duration", "60"],
    )
    .spawn()
    .unwrap();
    let ctx = dds::context_in(domain).unwrap();
    let w = dds::raw_writer(&ctx, "/joint_states", JOINT_STATE.name, EndpointQos::DEFAULT).unwrap();
    std::thread::sleep(Duration::from_millis(2500)); // discovery
    // JointState at 1 kHz; position[0] numbers the messages. Kill the recorder after 3 s.
    let msg = |i: u64| {
        RawCdr(encode(&JointState {
            header: Header {
                stamp: Time::from_nanos(i * 1_000_000),
                frame_id: "core".into(),
            },
            name: (0..9).map(|j| format!("hinge_{j}")).collect(),
            position: (0..9)
                .map(|j| if j == 0 { i as f64 } else { 0.1 * j as f64 })
                .collect(),
            velocity: vec![0.0; 9],
            effort: vec![0.0; 9],
        }))
    };
    let t0 = Instant::now();
    let mut sent = 0u64;
    while t0.elapsed() < Duration::from_secs(3) {
        let due = t0 + Duration::from_millis(sent);
        if let Some(d) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(d);
        }
        w.write(msg(sent), None).unwrap();
        sent += 1;
    }
    rec.kill().unwrap(); // SIGKILL
    rec.wait().unwrap();

    // The killed bag is still a bag: info reads what was flushed and says it is damaged.
    let info = bag(domain, &["info", &out_s]).output().unwrap();
    let err = String::from_utf8_lossy(&info.stderr);
    assert!(info.status.success(), "{err}");
    assert!(err.contains("damaged"), "{err}");
    // Reindex makes it whole; what it keeps is the start of what was sent, in order.
    let r = bag(domain, &["reindex", &out_s]).output().unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let kept: Vec<u64> = read_messages(&out)
        .unwrap()
        .iter()
        .map(|m| decode::<JointState>(&m.data).unwrap().position[0] as u64)
        .collect();
    assert!(!kept.is_empty(), "nothing survived");
    let first = kept[0];
    assert!(
        kept.iter().enumerate().all(|(k, &i)| i == first + k as u64),
        "kept messages are contiguous"
    );
    let lost = sent - 1 - kept.last().unwrap();
    eprintln!(
        "SIGKILL after {sent} messages at 1 kHz: {} kept (from #{first}), {lost} lost",
        kept.len()
    );
    assert!(lost <= 1300, "lost {lost} messages: more than the last second");
    assert_eq!(BagInfo::read(&out).unwrap().message_count, kept.len() as u64);
    let report = python_check(&out);
    assert_eq!(report["rosbags"]["/joint_states"], kept.len());
}

#[test]
fn unknown_types_are_said_and_the_rest_still_works() {
    // A bag with a type the project does not describe (geometry_msgs/msg/Twist) beside a
    // known one: info lists both and says which it cannot decode; play publishes both (raw);
    // record skips the unknown one, saying why, and records the rest.
    let src = tmp("unknown_src");
    let mut w = BagWriter::create(&src).unwrap();
    let x = w.add_topic("/x", &FLOAT64).unwrap();
    let twist = TopicType {
        name: "geometry_msgs/msg/Twist".into(),
        schema_encoding: "ros2msg".into(),
        schema: b"geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n\
                  ================================================================================\n\
                  MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z\n"
            .to_vec(),
        hash: String::new(),
    };
    let t = w
        .add_topic_with("/cmd_vel", &twist, &bags::qos_profiles(EndpointQos::DEFAULT))
        .unwrap();
    for i in 0..20u64 {
        w.write(x, i * 10_000_000, i * 10_000_000, &Float64Msg { data: i as f64 })
            .unwrap();
        let mut cdr = ENCAPSULATION.to_vec();
        for v in [i as f64, 0.0, 0.0, 0.0, 0.0, 0.5] {
            cdr.extend_from_slice(&v.to_le_bytes());
        }
        w.write_cdr(t, i * 10_000_000, i * 10_000_000, &cdr).unwrap();
    }
    w.finish().unwrap();
    let src_s = src.display().to_string();
    let lease = free_domain();
    let info = bag(lease.domain(), &["info", &src_s]).output().unwrap();
    let (stdout, stderr) = (
        String::from_utf8_lossy(&info.stdout),
        String::from_utf8_lossy(&info.stderr),
    );
    assert!(info.status.success());
    assert!(
        stdout.contains("Topic: /cmd_vel | Type: geometry_msgs/msg/Twist | Count: 20"),
        "{stdout}"
    );
    assert!(stderr.contains("does not decode"), "{stderr}");
    assert!(
        decode::<Float64Msg>(&read_messages(&src).unwrap()[1].data).is_err(),
        "a Twist is not a Float64"
    );

    let rec = tmp("unknown_rec");
    let err = play_and_record(lease.domain(), &src, &rec, &[]);
    assert!(
        err.contains("not recording /cmd_vel") && err.contains("geometry_msgs::msg::dds_::Twist_"),
        "{err}"
    );
    let got = by_topic(&read_messages(&rec).unwrap());
    assert_eq!(got.keys().collect::<Vec<_>>(), ["/x"]);
    assert_eq!(got["/x"].len(), 20);
}

#[test]
fn bad_arguments_are_clear_errors() {
    let lease = free_domain();
    let sample = root().join("bags/samples/chase_10s").display().to_string();
    let cases: [(&[&str], &str); 8] = [
        (&["record", "-o", "/tmp/never_made"], "--all"),
        (
            &["play", &sample, "--rate", "0"],
            "is not between 0.001 and 1000000",
        ),
        (
            &["play", &sample, "--rate", "1e-22"],
            "is not between 0.001 and 1000000",
        ),
        (&["play", &sample, "--remap", "/nope:=/x"], "no such topic"),
        (&["play", &sample, "--remap", "nonsense"], "FROM:=TO"),
        // Names a ROS 2 node refuses (issue 45, defect 7): bag play refuses them too.
        (
            &["play", &sample, "--remap", "/target:=bad name!"],
            "--remap /target:=bad name!: topic name /bad name!",
        ),
        (
            &["play", &sample, "--remap", "/pose:="],
            "--remap /pose:=: topic name /",
        ),
        (&["play", "/nonexistent/bag"], "metadata.yaml"),
    ];
    for (args, want) in cases {
        let out = bag(lease.domain(), args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(want), "{args:?}: {err}");
    }
    assert!(!Path::new("/tmp/never_made").exists());
}

/// A reliable writer faster than its send window (8,192 samples) per heartbeat period (1 s)
/// must not block: the HEARTBEATs piggybacked on its samples carry the final flag (RustDDS patch
/// 5), so it asks for acknowledgements itself once a quarter of the window is outstanding.
/// Before that, `bench_record`'s 10 kHz round failed with `WouldBlock` after 8,192 samples (a
/// machine too loaded to write 8.2 kHz would pass without the fix).
#[test]
fn a_reliable_writer_faster_than_a_window_a_second_is_not_blocked() {
    let lease = free_domain();
    let (wctx, rctx) = (
        dds::context_in(lease.domain()).unwrap(),
        dds::context_in(lease.domain()).unwrap(),
    );
    let ty = STRING.name;
    let mut reader = dds::raw_reader(&rctx, "/fast", ty, EndpointQos::DEFAULT).unwrap();
    let writer = dds::raw_writer(&wctx, "/fast", ty, EndpointQos::DEFAULT).unwrap();
    let sample = |i: u64| RawCdr(encode(&StringMsg { data: i.to_string() }));
    let mut last = None;
    let mut take = |last: &mut Option<u64>| {
        while let Ok(Some(s)) = reader.take_next_sample() {
            let m: StringMsg = decode(&s.value().0).unwrap();
            *last = Some(m.data.parse().unwrap());
        }
    };
    // Matched once the reader has taken a sample (discovery on loopback: well under 10 s).
    let t0 = Instant::now();
    while last.is_none() {
        assert!(t0.elapsed() < Duration::from_secs(10), "no match in 10 s");
        writer.write(sample(0), None).unwrap();
        std::thread::sleep(Duration::from_millis(50));
        take(&mut last);
    }
    // 25,000 samples at 12.5 kHz, paced (unpaced, the socket drops some and the reader's NACKs
    // acknowledge the rest): more than a window within one heartbeat period.
    let t1 = Instant::now();
    for i in 1..=25_000 {
        let due = t1 + Duration::from_micros(80 * i);
        if let Some(d) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(d);
        }
        if let Err(e) = writer.write(sample(i), None) {
            panic!("write {i} after {:.3} s: {e:?}", t1.elapsed().as_secs_f64());
        }
        take(&mut last);
    }
    while last != Some(25_000) && t1.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(10));
        take(&mut last);
    }
    assert_eq!(last, Some(25_000));
}
