//! ROS 2 command-line arguments and parameter files, which ros2-client does not parse.
//!
//! Supported after `--ros-args` (until a lone `--`): `-r`/`--remap FROM:=TO` (also
//! `node:FROM:=TO` for this node only), `-r __node:=NAME`, `-r __ns:=/NS`, `-p`/`--param
//! NAME:=VALUE` (the value is YAML, as in ROS), `--params-file FILE` (ROS YAML:
//! `node_name:` or `/ns/node_name:` or `/**:` then `ros__parameters:`), `--log-level LEVEL`
//! or `--log-level LOGGER:=LEVEL` (this node's logger is its name with dots, e.g.
//! `robot1.controller_node`; others, such as `rcl`, are ignored), `--disable-rosout-logs`
//! and `--disable-stdout-logs` ([`crate::log`]). Later sources override earlier ones; `-p`
//! beats files.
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
    /// The least severe level logged (`--log-level`; default info, 20).
    pub log_level: u8,
    /// Whether logs go to `/rosout` (`--disable-rosout-logs`).
    pub rosout_logs: bool,
    /// Whether logs go to standard error (`--disable-stdout-logs`; ROS says stdout).
    pub stdout_logs: bool,
}

/// A `--log-level` value as a `rcl_interfaces/msg/Log` level.
fn level(text: &str) -> Result<u8, ArgsError> {
    Ok(match text.to_ascii_lowercase().as_str() {
        "debug" => msgs::Log::DEBUG,
        "info" => msgs::Log::INFO,
        "warn" => msgs::Log::WARN,
        "error" => msgs::Log::ERROR,
        "fatal" => msgs::Log::FATAL,
        _ => {
            return Err(ArgsError::Bad(format!(
                "log level `{text}`: expected debug, info, warn, error or fatal"
            )));
        }
    })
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
            log_level: msgs::Log::INFO,
            rosout_logs: true,
            stdout_logs: true,
        };
        let mut levels = Vec::new();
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
                "--log-level" => levels.push(value(a)?),
                "--enclave" | "-e" => {
                    value(a)?;
                }
                "--disable-rosout-logs" => out.rosout_logs = false,
                "--disable-stdout-logs" => out.stdout_logs = false,
                "--disable-external-lib-logs" => {}
                other => return Err(ArgsError::Bad(format!("unknown ROS argument `{other}`"))),
            }
        }
        // Node name and namespace first: remaps and file sections depend on them.
        out.set_names(&remaps)?;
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
        out.set_log_level(&levels)?;
        for f in &files {
            out.load_params_file(f)?;
        }
        for p in &overrides {
            let (name, v) = split(p)?;
            let value: Value =
                yaml_guard::from_str(v).map_err(|e| ArgsError::Bad(format!("`-p {p}`: {e}")))?;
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

    /// Takes the node's name and namespace from the remaps `__node:=` and `__ns:=`.
    fn set_names(&mut self, remaps: &[String]) -> Result<(), ArgsError> {
        for r in remaps {
            let (from, to) = split(r)?;
            match from {
                "__node" | "__name" => self.node = to.to_string(),
                "__ns" => {
                    if !to.starts_with('/') {
                        return Err(ArgsError::Bad(format!("namespace `{to}` must start with `/`")));
                    }
                    self.namespace = to.trim_end_matches('/').to_string();
                    if self.namespace.is_empty() {
                        self.namespace = "/".into();
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Takes the node's level from `--log-level` values (`LEVEL` or `LOGGER:=LEVEL`), the last
    /// that applies winning; every value must be a level.
    fn set_log_level(&mut self, values: &[String]) -> Result<(), ArgsError> {
        for l in values {
            match l.split_once(":=") {
                None => self.log_level = level(l)?,
                Some((name, v)) => {
                    let lv = level(v)?;
                    if name == self.logger_name() {
                        self.log_level = lv;
                    }
                }
            }
        }
        Ok(())
    }

    /// The node's logger name, as rcl names it: the fully qualified name without the first
    /// slash, dots for the others (`robot1.controller_node`).
    pub fn logger_name(&self) -> String {
        self.fqn()[1..].replace('/', ".")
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
        let text = yaml_guard::read(std::path::Path::new(path)).map_err(|e| bad(e.to_string()))?;
        self.load_params_text(path, &text)
    }

    /// Takes the parameters of this node from `text`, the contents of the ROS parameter file
    /// `path` (`node_name: { ros__parameters: { ... } }`, wildcards `/**` too).
    pub fn load_params_text(&mut self, path: &str, text: &str) -> Result<(), ArgsError> {
        let bad = |problem: String| ArgsError::File {
            path: path.to_string(),
            problem,
        };
        let doc: Value = yaml_guard::from_str(text).map_err(|e| bad(e.to_string()))?;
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

/// A parameter's kind, default and range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamKind {
    /// `true` or `false`.
    Bool(bool),
    /// A number in `min..=max`.
    Float {
        /// The value when absent.
        default: f64,
        /// Least value.
        min: f64,
        /// Greatest value.
        max: f64,
    },
    /// A whole number in `min..=max`; without a default the description says what decides.
    Int {
        /// The value when absent.
        default: Option<u64>,
        /// Least value.
        min: u64,
        /// Greatest value.
        max: u64,
    },
    /// Text; without a default, absent.
    Str(Option<&'static str>),
}

/// One parameter a node declares: its parser, its `--help` and the ROS 2 guide (docs/guide/ros2.md) all come from this.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// The name (`-p NAME:=VALUE`).
    pub name: &'static str,
    /// Kind, default and range.
    pub kind: ParamKind,
    /// Whether the node cannot start without it.
    pub required: bool,
    /// Whether `ros2 param set` may change it while the node runs (else it is read-only).
    pub settable: bool,
    /// What it does, for a person.
    pub description: &'static str,
}

impl ParamSpec {
    /// The value when none is given, if there is one.
    pub fn default(&self) -> Option<Value> {
        match self.kind {
            ParamKind::Bool(d) => Some(d.into()),
            ParamKind::Float { default, .. } => Some(default.into()),
            ParamKind::Int { default, .. } => default.map(Value::from),
            ParamKind::Str(d) => d.map(Value::from),
        }
    }

    /// Kind, range and default, as `--help` shows them.
    pub fn summary(&self) -> String {
        let g = |v: f64| format!("{v}");
        let mut s = match self.kind {
            ParamKind::Bool(d) => format!("bool, default {d}"),
            ParamKind::Float { default, min, max } => {
                format!("float {} to {}, default {}", g(min), g(max), g(default))
            }
            ParamKind::Int { default, min, max } => match default {
                Some(d) => format!("int {min} to {max}, default {d}"),
                None => format!("int {min} to {max}"),
            },
            ParamKind::Str(Some(d)) => format!("string, default `{d}`"),
            ParamKind::Str(None) => "string".to_string(),
        };
        if self.required {
            s += ", required";
        }
        if self.settable {
            s += ", settable";
        }
        s
    }
}

/// `control_rate`, which both nodes declare alike.
pub const CONTROL_RATE: ParamSpec = ParamSpec {
    name: "control_rate",
    kind: ParamKind::Float {
        default: 60.0,
        min: 1.0,
        max: 1000.0,
    },
    required: false,
    settable: false,
    description: "control steps per second (Hz)",
};

/// A node's `--help`: what it is, how to pass ROS arguments, and every parameter it declares.
pub fn usage(node: &str, about: &str, specs: &[ParamSpec]) -> String {
    let mut s = format!(
        "{node}: {about}\n\nusage: {node} [--ros-args [-p NAME:=VALUE]... [--params-file FILE] [-r FROM:=TO]... [-r __ns:=/NS] [-r __node:=NAME] [--log-level [LOGGER:=]LEVEL]]\n\nparameters:\n"
    );
    for p in specs {
        s += &format!("  {:<22}{}: {}\n", p.name, p.summary(), p.description);
    }
    s
}

/// A node's start: with `--help` its `help` printed and `None`, else its ROS arguments.
pub fn help_or_parse(node: &str, help: &str, argv: &[String]) -> Result<Option<RosArgs>, ArgsError> {
    if wants_help(argv) {
        print!("{help}");
        return Ok(None);
    }
    RosArgs::parse(node, argv).map(Some)
}

/// `--help` or `-h` before any ROS arguments.
pub fn wants_help(argv: &[String]) -> bool {
    argv.iter()
        .take_while(|a| *a != "--ros-args")
        .any(|a| a == "--help" || a == "-h")
}

/// Typed access to the parameters a node declares ([`ParamSpec`]); a parameter given that is
/// not declared is an error.
pub struct Params {
    values: BTreeMap<String, Value>,
    specs: &'static [ParamSpec],
}

impl Params {
    /// Starts checking `args`' parameters against `specs`.
    pub fn new(args: &RosArgs, specs: &'static [ParamSpec]) -> Self {
        Params {
            values: args.params.clone(),
            specs,
        }
    }

    fn spec(&self, name: &str) -> &'static ParamSpec {
        self.specs
            .iter()
            .find(|p| p.name == name)
            .unwrap_or_else(|| panic!("parameter `{name}` is not declared"))
    }

    /// The value of parameter `name` as given, if it was.
    fn given<T: serde::de::DeserializeOwned>(&self, name: &'static str) -> Result<Option<T>, ArgsError> {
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

    /// A number, its default when absent, checked against its range.
    pub fn f64(&self, name: &'static str) -> Result<f64, ArgsError> {
        let ParamKind::Float { default, min, max } = self.spec(name).kind else {
            panic!("parameter `{name}` is not a float")
        };
        let v = self.given::<f64>(name)?.unwrap_or(default);
        if !(min..=max).contains(&v) {
            return Err(ArgsError::Param {
                name: name.into(),
                problem: format!("{v} is outside {min} to {max}"),
            });
        }
        Ok(v)
    }

    /// A whole number, its default when absent (if it has one), checked against its range.
    pub fn int(&self, name: &'static str) -> Result<Option<u64>, ArgsError> {
        let ParamKind::Int { default, min, max } = self.spec(name).kind else {
            panic!("parameter `{name}` is not an int")
        };
        let v = self.given::<u64>(name)?.or(default);
        if let Some(v) = v
            && !(min..=max).contains(&v)
        {
            return Err(ArgsError::Param {
                name: name.into(),
                problem: format!("{v} is outside {min} to {max}"),
            });
        }
        Ok(v)
    }

    /// A boolean, its default when absent.
    pub fn bool(&self, name: &'static str) -> Result<bool, ArgsError> {
        let ParamKind::Bool(default) = self.spec(name).kind else {
            panic!("parameter `{name}` is not a bool")
        };
        Ok(self.given::<bool>(name)?.unwrap_or(default))
    }

    /// Text, its default when absent; a required one that is absent is an error.
    pub fn string(&self, name: &'static str) -> Result<Option<String>, ArgsError> {
        let spec = self.spec(name);
        let ParamKind::Str(default) = spec.kind else {
            panic!("parameter `{name}` is not a string")
        };
        let v = self.given::<String>(name)?.or(default.map(String::from));
        if v.is_none() && spec.required {
            return Err(ArgsError::Param {
                name: name.into(),
                problem: format!("is required ({})", spec.description),
            });
        }
        Ok(v)
    }

    /// Whether `v` is a valid value of `spec`: its type, in its range.
    pub fn check(spec: &'static ParamSpec, v: &Value) -> Result<(), ArgsError> {
        let p = Params {
            values: BTreeMap::from([(spec.name.to_string(), v.clone())]),
            specs: std::slice::from_ref(spec),
        };
        match spec.kind {
            ParamKind::Bool(_) => p.bool(spec.name).map(drop),
            ParamKind::Float { .. } => p.f64(spec.name).map(drop),
            ParamKind::Int { .. } => p.int(spec.name).map(drop),
            ParamKind::Str(_) => p.string(spec.name).map(drop),
        }
    }

    /// Fails on any parameter the node does not declare (a typo in a params file or `-p`).
    pub fn finish(self) -> Result<(), ArgsError> {
        let names: Vec<&str> = self.specs.iter().map(|p| p.name).collect();
        match self.values.keys().find(|k| !names.contains(&k.as_str())) {
            Some(k) => Err(ArgsError::Param {
                name: k.clone(),
                problem: format!("this node has no such parameter (it has: {})", names.join(", ")),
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
        assert_eq!(a.logger_name(), "robot1.brain");
        assert_eq!(
            (a.log_level, a.rosout_logs, a.stdout_logs),
            (msgs::Log::INFO, true, true)
        );
        // A bare level is the node's; `NAME:=LEVEL` only when NAME is this node's logger.
        let levels = |s: &str| RosArgs::parse("n", &args(s)).unwrap().log_level;
        assert_eq!(levels("--ros-args --log-level DEBUG"), msgs::Log::DEBUG);
        assert_eq!(
            levels("--ros-args -r __ns:=/a --log-level a.n:=warn --log-level rcl:=fatal"),
            msgs::Log::WARN
        );
        let quiet = RosArgs::parse(
            "n",
            &args("--ros-args --disable-rosout-logs --disable-stdout-logs"),
        )
        .unwrap();
        assert!(!quiet.rosout_logs && !quiet.stdout_logs);

        const SPECS: &[ParamSpec] = &[
            ParamSpec {
                name: "control_rate",
                kind: ParamKind::Float {
                    default: 1.0,
                    min: 1.0,
                    max: 1000.0,
                },
                required: false,
                settable: false,
                description: "Hz",
            },
            ParamSpec {
                name: "use_sim_time",
                kind: ParamKind::Bool(false),
                required: false,
                settable: false,
                description: "clock",
            },
        ];
        let p = Params::new(&a, SPECS);
        assert_eq!(p.f64("control_rate").unwrap(), 60.0);
        assert!(p.bool("use_sim_time").unwrap());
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
        assert!(e("--ros-args --log-level loud").contains("expected debug, info"));
        assert!(e("--ros-args --log-level n:=loud").contains("log level `loud`"));
        assert!(e("--ros-args --params-file /does/not/exist.yaml").contains("/does/not/exist.yaml"));
        // A parameter file or value nested 100,000 deep is refused at once (serde_yaml alone
        // takes tens of seconds on it).
        let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
        let file = std::env::temp_dir().join(format!("ros_args_deep_{}.yaml", std::process::id()));
        std::fs::write(&file, format!("n:\n  ros__parameters:\n    rate: {deep}\n")).unwrap();
        let e = e(&format!("--ros-args --params-file {}", file.display()));
        std::fs::remove_file(&file).unwrap();
        assert!(e.contains("nested deeper than 64 levels at line 3"), "{e}");
        let e = RosArgs::parse("n", &["--ros-args".into(), "-p".into(), format!("rate:={deep}")]);
        assert!(e.unwrap_err().to_string().contains("nested deeper"));
        const SPECS: &[ParamSpec] = &[
            ParamSpec {
                name: "rate",
                kind: ParamKind::Float {
                    default: 1.0,
                    min: 0.0,
                    max: 10.0,
                },
                required: false,
                settable: false,
                description: "Hz",
            },
            ParamSpec {
                name: "file",
                kind: ParamKind::Str(None),
                required: true,
                settable: false,
                description: "the file to read",
            },
        ];
        let a = RosArgs::parse("n", &args("--ros-args -p rate:=fast")).unwrap();
        let e = Params::new(&a, SPECS).f64("rate").unwrap_err().to_string();
        assert!(e.contains("`rate`") && e.contains("fast"), "{e}");
        let a = RosArgs::parse("n", &args("--ros-args -p rate:=100")).unwrap();
        let e = Params::new(&a, SPECS).f64("rate").unwrap_err().to_string();
        assert!(e.contains("100 is outside 0 to 10"), "{e}");
        let e = Params::new(&a, SPECS).string("file").unwrap_err().to_string();
        assert!(e.contains("`file`: is required (the file to read)"), "{e}");
        let help = usage("n", "a node", SPECS);
        assert!(
            help.contains("  rate                  float 0 to 10, default 1: Hz\n"),
            "{help}"
        );
        assert!(
            help.contains("  file                  string, required: the file to read\n"),
            "{help}"
        );
        assert!(wants_help(&args("--help")) && !wants_help(&args("--ros-args -p x:=--help")));
    }
}
