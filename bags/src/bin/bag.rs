//! `bag`: rosbag2 MCAP bags. So far `bag info DIR` (like `ros2 bag info`); recording is done
//! by `sim_robot -p record:=DIR` (and `demo --record DIR`).

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [cmd, dir] if cmd == "info" => match info(std::path::Path::new(dir)) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("bag: error: {e}");
                ExitCode::FAILURE
            }
        },
        _ => {
            eprintln!("usage: bag info BAG_DIR");
            ExitCode::from(2)
        }
    }
}

fn info(dir: &std::path::Path) -> bags::Result<()> {
    let info = bags::BagInfo::read(dir)?;
    // Count what is really in the file, not only what metadata.yaml claims; a damaged file
    // is reported with what could be read before the damage.
    let (messages, damage) = bags::read_readable(dir)?;
    let secs = |ns: u64| ns as f64 * 1e-9;
    println!("Files:             {}", info.files().join(", "));
    println!("Duration:          {:.3} s", secs(info.duration_ns()));
    println!("Start:             {:.3} s", secs(info.start_ns()));
    println!(
        "Messages:          {} (metadata.yaml: {})",
        messages.len(),
        info.message_count
    );
    println!("Topic information:");
    for t in &info.topics_with_message_count {
        let n = messages
            .iter()
            .filter(|m| m.topic == t.topic_metadata.name)
            .count();
        println!(
            "  Topic: {} | Type: {} | Count: {} | Serialization Format: {}",
            t.topic_metadata.name, t.topic_metadata.ty, n, t.topic_metadata.serialization_format
        );
    }
    if let Some(e) = damage {
        eprintln!("warning: the bag is damaged: {e}");
    }
    if messages.len() as u64 != info.message_count {
        eprintln!(
            "warning: the file holds {} messages, metadata.yaml says {}",
            messages.len(),
            info.message_count
        );
    }
    Ok(())
}
