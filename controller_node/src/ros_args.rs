//! ROS 2 command-line arguments and parameter files, which ros2-client does not parse.
//!
//! Supported after `--ros-args` (until a lone `--`): `-r`/`--remap FROM:=TO` (also
//! `node:FROM:=TO` for this node only), `-r __node:=NAME`, `-r __ns:=/NS`, `-p`/`--param
//! NAME:=VALUE` (the value is YAML, as in ROS), `--params-file FILE` (ROS YAML:
//! `node_name:` or `/ns/node_name:` or `/**:` then `ros__parameters:`), and `--log-level`
//! (accepted, logging is not routed). Later sources override earlier ones; `-p` beats files.
//! Environment: `ROS_DOMAIN_ID`, `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` or
//! `ROS_LOCALHOST_ONLY=1` (DDS on loopback only).

use serde_yaml::Value;
use std::collections::BTreeMap;

/// An argument or parameter problem, with what to fix.
#[derive(Debug, thiserror::Error)]
pub enum ArgsError {
    /// A malformed or unknown argument.
    #[error("bad argument: {0}")]
    Bad(String),
    /// A parameter file that cannot be read or parsed.
    #[error("parameter file {path}: {problem}")]
    File {
        /// The file.
        path: String,
        /// What is wrong.
        problem: String,
    },
    /// A parameter this node does not have, or a value of the wrong type or range.
    #[error("parameter `{name}`: {problem}")]
    Param {
        /// The parameter.
        name: String,
        /// What is wrong.
        problem: String,
    },
}

/// The parsed ROS arguments of one node.
#[derive(Debug, Clone, PartialEq)]
pub struct RosArgs {
    /// Node name (default or `__node:=`).
    pub node: String,
    /// Namespace, starting with `/` (default `/`).
    pub namespace: String,
    /// Remappings of fully resolved names, in order.
    pub remaps: Vec<(String, String)>,
    /// Parameter values by name.
    pub params: BTreeMap<String, Value>,
    /// Arguments that were not ROS arguments.
    pub rest: Vec<String>,
}

impl RosArgs {
    /// Parses `args` (without the program name) for a node called `default_node`.
    pub fn parse(default_node: &str, args: &[String]) -> Result<Self, ArgsError> {
        let mut out = RosArgs {
            node: default_node.to_string(),
            namespace: "/".into(),
            remaps: Vec::new(),
            params: BTreeMap::new(),
            rest: Vec::new(),
        };
        let mut files = Vec::new();
        let mut overrides = Vec::new();
        let mut remaps = Vec::new();
        let mut in_ros = false;
        let mut it = args.iter();
        while let Some(a) = it.next() {
            if !in_ros {
                if a == "--ros-args" {
                    in_ros = true;
                } else {
                    out.rest.push(a.clone());
                }
                continue;
            }
            let mut value = |flag: &str| {
                it.next()
                    .cloned()
                    .ok_or_else(|| ArgsError::Bad(format!("`{flag}` needs a value")))
            };
            match a.as_str() {
                "--" => in_ros = false,
                "--ros-args" => {}
                "-r" | "--remap" => remaps.push(value(a)?),
                "-p" | "--param" => overrides.push(value(a)?),
                "--params-file" => files.push(value(a)?),
                "--log-level" | "--enclave" | "-e" => {
                    value(a)?;
                }
                "--disable-rosout-logs" | "--disable-stdout-logs" | "--disable-external-lib-logs" => {}
                other => return Err(ArgsError::Bad(format!("unknown ROS argument `{other}`"))),
            }
        }
        // Node name and namespace first: remaps and file sections depend on them.
        for r in &remaps {
            let (from, to) = split(r)?;
            match from {
                "__node" | "__name" => out.node = to.to_string(),
                "__ns" => {
                    if !to.starts_with('/') {
                        return Err(ArgsError::Bad(format!("namespace `{to}` must start with `/`")));
                    }
                    out.namespace = to.trim_end_matches('/').to_string();
                    if out.namespace.is_empty() {
                        out.namespace = "/".into();
                    }
                }
                _ => {}
            }
        }
        for r in &remaps {
            let (from, to) = split(r)?;
            if from == "__node" || from == "__name" || from == "__ns" {
                continue;
            }
            let (only_for, from) = match from.split_once(':') {
                Some((node, f)) => (Some(node), f),
                None => (None, from),
            };
            if only_for.is_some_and(|n| n != out.node) {
                continue;
            }
            let (f, t) = (out.resolve_raw(from), out.resolve_raw(to));
            out.remaps.push((f, t));
        }
        for f in &files {
            out.load_params_file(f)?;
        }
        for p in &overrides {
            let (name, v) = split(p)?;
            let value: Value =
                serde_yaml::from_str(v).map_err(|e| ArgsError::Bad(format!("`-p {p}`: {e}")))?;
            out.params.insert(name.to_string(), value);
        }
        Ok(out)
    }

    /// The fully qualified node name, e.g. `/ns/controller_node`.
    pub fn fqn(&self) -> String {
        if self.namespace == "/" {
            format!("/{}", self.node)
        } else {
            format!("{}/{}", self.namespace, self.node)
        }
    }

    fn resolve_raw(&self, name: &str) -> String {
        if name.starts_with('/') {
            name.to_string()
        } else if let Some(private) = name.strip_prefix("~/") {
            format!("{}/{private}", self.fqn())
        } else if self.namespace == "/" {
            format!("/{name}")
        } else {
            format!("{}/{name}", self.namespace)
        }
    }

    /// The topic name `name` resolves to: namespaced, then remapped.
    pub fn resolve(&self, name: &str) -> String {
        let full = self.resolve_raw(name);
        self.remaps
            .iter()
            .find(|(f, _)| *f == full)
            .map_or(full, |(_, t)| t.clone())
    }

    fn load_params_file(&mut self, path: &str) -> Result<(), ArgsError> {
        let bad = |problem: String| ArgsError::File {
            path: path.to_string(),
            problem,
        };
        let text = std::fs::read_to_string(path).map_err(|e| bad(e.to_string()))?;
        let doc: Value = serde_yaml::from_str(&text).map_err(|e| bad(e.to_string()))?;
        let Value::Mapping(top) = doc else {
            return Err(bad("expected `node_name: { ros__parameters: { ... } }`".into()));
        };
        let fqn = self.fqn();
        let mut matched = false;
        // Wildcards first, so that the node's own section wins.
        let mut sections: Vec<(String, &Value)> = top
            .iter()
            .map(|(k, v)| (k.as_str().unwrap_or_default().to_string(), v))
            .collect();
        sections.sort_by_key(|(k, _)| !k.contains('*'));
        for (key, section) in sections {
            let applies =
                key == "/**" || key == self.node || key == fqn || key == format!("/**/{}", self.node);
            if !applies {
                continue;
            }
            let Some(Value::Mapping(params)) = section.get("ros__parameters") else {
                return Err(bad(format!("section `{key}` has no `ros__parameters` mapping")));
            };
            matched = true;
            flatten("", params, &mut self.params);
        }
        if !matched {
            return Err(bad(format!("no section for node `{fqn}` (nor `/**`)")));
        }
        Ok(())
    }
}

/// Nested parameter mappings become dotted names, as in ROS.
fn flatten(prefix: &str, m: &serde_yaml::Mapping, out: &mut BTreeMap<String, Value>) {
    for (k, v) in m {
        let name = format!("{prefix}{}", k.as_str().unwrap_or_default());
        match v {
            Value::Mapping(inner) => flatten(&format!("{name}."), inner, out),
            v => {
                out.insert(name, v.clone());
            }
        }
    }
}

fn split(arg: &str) -> Result<(&str, &str), ArgsError> {
    arg.split_once(":=")
        .filter(|(a, _)| !a.is_empty())
        .ok_or_else(|| ArgsError::Bad(format!("`{arg}` is not of the form NAME:=VALUE")))
}

/// Typed access to the parameters a node declares; anything left over is an error.
pub struct Params {
    values: BTreeMap<String, Value>,
    known: Vec<&'static str>,
}

impl Params {
    /// Starts checking `args`' parameters.
    pub fn new(args: &RosArgs) -> Self {
        Params {
            values: args.params.clone(),
            known: Vec::new(),
        }
    }

    /// The value of parameter `name`, if it was given (and records that the node has it).
    pub fn get<T: serde::de::DeserializeOwned>(
        &mut self,
        name: &'static str,
    ) -> Result<Option<T>, ArgsError> {
        self.known.push(name);
        match self.values.get(name) {
            None => Ok(None),
            Some(v) => serde_yaml::from_value(v.clone())
                .map(Some)
                .map_err(|e| ArgsError::Param {
                    name: name.into(),
                    problem: format!(
                        "{e} (found {})",
                        serde_yaml::to_string(v).unwrap_or_default().trim()
                    ),
                }),
        }
    }

    /// A number, `default` when absent, checked to lie in `range`.
    pub fn f64(
        &mut self,
        name: &'static str,
        default: f64,
        range: std::ops::RangeInclusive<f64>,
    ) -> Result<f64, ArgsError> {
        let v = self.get::<f64>(name)?.unwrap_or(default);
        if !range.contains(&v) {
            return Err(ArgsError::Param {
                name: name.into(),
                problem: format!("{v} is outside {range:?}"),
            });
        }
        Ok(v)
    }

    /// A boolean, `default` when absent.
    pub fn bool(&mut self, name: &'static str, default: bool) -> Result<bool, ArgsError> {
        Ok(self.get::<bool>(name)?.unwrap_or(default))
    }

    /// A string, `None` when absent.
    pub fn string(&mut self, name: &'static str) -> Result<Option<String>, ArgsError> {
        self.get::<String>(name)
    }

    /// An integer, `default` when absent.
    pub fn u64(&mut self, name: &'static str, default: u64) -> Result<u64, ArgsError> {
        Ok(self.get::<u64>(name)?.unwrap_or(default))
    }

    /// Fails on any parameter that was not asked for (a typo in a params file or `-p`).
    pub fn finish(self) -> Result<(), ArgsError> {
        match self.values.keys().find(|k| !self.known.contains(&k.as_str())) {
            Some(k) => Err(ArgsError::Param {
                name: k.clone(),
                problem: format!(
                    "this node has no such parameter (it has: {})",
                    self.known.join(", ")
                ),
            }),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn remaps_names_and_parameters() {
        let dir = std::env::temp_dir().join(format!("ros_args_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("p.yaml");
        std::fs::write(
            &file,
            "/**:\n  ros__parameters:\n    control_rate: 30.0\n    use_sim_time: true\n\
             brain:\n  ros__parameters:\n    control_rate: 50.0\n    limits: { timeout: 0.5 }\n\
             other:\n  ros__parameters:\n    control_rate: 1.0\n",
        )
        .unwrap();
        let a = RosArgs::parse(
            "controller_node",
            &args(&format!(
                "mine --ros-args -r __node:=brain -r __ns:=/robot1 -r joint_commands:=/forward_position_controller/commands \
                 -r other:target:=/nope --params-file {} -p control_rate:=60 -- tail",
                file.display()
            )),
        )
        .unwrap();
        assert_eq!(a.fqn(), "/robot1/brain");
        assert_eq!(
            a.resolve("joint_commands"),
            "/forward_position_controller/commands"
        );
        assert_eq!(
            a.resolve("target"),
            "/robot1/target",
            "a remap for another node is ignored"
        );
        assert_eq!(a.resolve("/clock"), "/clock");
        assert_eq!(a.resolve("~/state"), "/robot1/brain/state");
        assert_eq!(a.params["control_rate"], Value::from(60), "-p beats the file");
        assert_eq!(
            a.params["use_sim_time"],
            Value::from(true),
            "the wildcard section applies"
        );
        assert_eq!(a.params["limits.timeout"], Value::from(0.5));
        assert_eq!(a.rest, ["mine", "tail"]);

        let mut p = Params::new(&a);
        assert_eq!(p.f64("control_rate", 1.0, 1.0..=1000.0).unwrap(), 60.0);
        assert!(p.bool("use_sim_time", false).unwrap());
        let e = p.finish().unwrap_err().to_string();
        assert!(
            e.contains("`limits.timeout`") && e.contains("no such parameter"),
            "{e}"
        );
    }

    #[test]
    fn bad_arguments_say_what_is_wrong() {
        let e = |s: &str| RosArgs::parse("n", &args(s)).unwrap_err().to_string();
        assert!(e("--ros-args -r nothing").contains("NAME:=VALUE"));
        assert!(e("--ros-args -p").contains("needs a value"));
        assert!(e("--ros-args --frobnicate").contains("unknown ROS argument"));
        assert!(e("--ros-args -r __ns:=relative").contains("must start with `/`"));
        assert!(e("--ros-args --params-file /does/not/exist.yaml").contains("/does/not/exist.yaml"));
        let a = RosArgs::parse("n", &args("--ros-args -p rate:=fast")).unwrap();
        let mut p = Params::new(&a);
        let e = p.f64("rate", 1.0, 0.0..=10.0).unwrap_err().to_string();
        assert!(e.contains("`rate`") && e.contains("fast"), "{e}");
        let a = RosArgs::parse("n", &args("--ros-args -p rate:=100")).unwrap();
        let e = Params::new(&a)
            .f64("rate", 1.0, 0.0..=10.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("outside"), "{e}");
    }
}
