//! The nodes' log, the ROS 2 way: each line at or above the `--log-level` goes to standard
//! error and, as `rcl_interfaces/msg/Log`, to `/rosout` (reliable, transient local, keep last
//! 1000, as rcl offers it), named by the node's logger name (`robot1.controller_node`) and
//! stamped with the wall clock. `--disable-stdout-logs` and `--disable-rosout-logs` turn
//! either off.

use crate::ros_args::RosArgs;
use msgs::Log;
use msgs::dds::{DdsError, EndpointQos};
use ros2_client::Publisher;

/// `/rosout`'s QoS, as rcl's publisher offers it.
pub const ROSOUT: EndpointQos = EndpointQos {
    reliable: true,
    transient_local: true,
    depth: 1000,
};

/// A node's logger.
pub struct Logger {
    name: String,
    level: u8,
    stderr: bool,
    rosout: Option<Publisher<Log>>,
}

impl Logger {
    /// The logger of the node `node`, configured by its ROS arguments.
    pub fn new(node: &mut ros2_client::Node, args: &RosArgs) -> Result<Self, DdsError> {
        let rosout = match args.rosout_logs {
            true => Some(crate::dds::publisher(node, "/rosout", &ROSOUT.profile())?),
            false => None,
        };
        Ok(Logger {
            name: args.logger_name(),
            level: args.log_level,
            stderr: args.stdout_logs,
            rosout,
        })
    }

    /// Logs `text` at `level` (a [`Log`] level), naming the caller's file and line.
    #[track_caller]
    pub fn log(&self, level: u8, text: &str) {
        if level < self.level {
            return;
        }
        if self.stderr {
            eprintln!("{text}");
        }
        if let Some(p) = &self.rosout {
            let at = std::panic::Location::caller();
            let now = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap_or_default();
            let _ = p.publish(Log {
                stamp: msgs::Time::from_nanos(now.as_nanos() as u64),
                level,
                name: self.name.clone(),
                msg: text.to_string(),
                file: at.file().to_string(),
                function: String::new(),
                line: at.line(),
            });
        }
    }

    /// Logs `text` at info.
    #[track_caller]
    pub fn info(&self, text: &str) {
        self.log(Log::INFO, text);
    }

    /// Logs `text` at warn.
    #[track_caller]
    pub fn warn(&self, text: &str) {
        self.log(Log::WARN, text);
    }

    /// Logs `text` at debug.
    #[track_caller]
    pub fn debug(&self, text: &str) {
        self.log(Log::DEBUG, text);
    }
}

/// Whether the `n`th event of a kind is worth a line: the 1st, 10th, 100th, ... (a flood of
/// bad inputs must not flood the log).
pub fn worth_logging(n: u64) -> bool {
    n > 0 && 10u64.pow(n.ilog10()) == n
}

#[cfg(test)]
mod tests {
    #[test]
    fn floods_are_logged_by_powers_of_ten() {
        let logged: Vec<u64> = (0..2000).filter(|&n| super::worth_logging(n)).collect();
        assert_eq!(logged, [1, 10, 100, 1000]);
    }
}
