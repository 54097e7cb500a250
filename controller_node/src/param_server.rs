//! The six `rcl_interfaces` parameter services (`ros2 param list/get/describe/set`, with
//! `get_parameter_types` and `set_parameters_atomically`) and `/parameter_events`, for the
//! parameters a node declares ([`ParamSpec`]): their types, descriptions, ranges and read-only
//! flags come from the same table as the parser and `--help`.
//!
//! A set is checked against the table (type, range, read-only) and then offered to the node,
//! which may refuse it too; an accepted set is published on `/parameter_events`. Service
//! mapping: rmw_cyclonedds's when `RMW_IMPLEMENTATION=rmw_cyclonedds_cpp`, else the Enhanced
//! one of rmw_fastrtps (ROS 2's default): a service has one mapping, and the two are not
//! compatible on the wire.

use crate::ros_args::{ParamKind, ParamSpec, Params, RosArgs};
use msgs::dds::DdsError;
use ros2_client::parameters::raw::{
    FloatingPointRange, IntegerRange, Parameter, ParameterDescriptor, ParameterEvent, ParameterType,
    ParameterValue, SetParametersResult,
};
use ros2_client::rcl_interfaces::*;
use ros2_client::service::Server;
use ros2_client::{Name, Publisher, ServiceMapping, ServiceTypeName};
use serde_yaml::Value;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

/// A node's parameter services and its current parameter values.
pub struct ParamServer {
    specs: &'static [ParamSpec],
    values: BTreeMap<&'static str, Value>,
    fqn: String,
    list: Server<ListParametersRequest, ListParametersResponse>,
    get: Server<GetParametersRequest, GetParametersResponse>,
    types: Server<GetParameterTypesRequest, GetParameterTypesResponse>,
    set: Server<SetParametersRequest, SetParametersResponse>,
    set_atomically: Server<SetParametersRequest, SetParametersAtomicallyResponse>,
    describe: Server<DescribeParametersRequest, DescribeParametersResponse>,
    events: Publisher<ParameterEvent>,
    /// The first of the six poll tokens once registered ([`ParamServer::register`]).
    first_token: Option<usize>,
    /// When the servers were last polled.
    served: Instant,
    /// The requests refused since [`ParamServer::take_refusals`], one line each.
    refused: Vec<String>,
}

/// The most names (or parameters) one request may carry: `ros2 param dump` of a node asks
/// for all of its tens. Above it, or above [`REQUEST_BYTES`] of names, a request is answered
/// with nothing (a set with one failure that says why) and refused in the node's log.
pub const REQUEST_NAMES: usize = 10_000;

/// The most bytes of names one request may carry (1 MiB).
pub const REQUEST_BYTES: usize = 1 << 20;

/// Why a request to `service` for `names` is over the bounds, if it is.
fn over_bounds<'a>(service: &str, names: impl Iterator<Item = &'a str>) -> Option<String> {
    let (count, bytes) = names.fold((0, 0), |(c, b), n| (c + 1, b + n.len()));
    (count > REQUEST_NAMES || bytes > REQUEST_BYTES).then(|| {
        format!(
            "{service}: a request for {count} names ({bytes} bytes) is over the bound of \
             {REQUEST_NAMES} names and {REQUEST_BYTES} bytes: answered with none"
        )
    })
}

/// The longest a registered server waits for a poll when no wake-up named it: a safety net
/// for a request whose wake-up was missed, not the normal path.
const SERVE_AT_LEAST_EVERY: Duration = Duration::from_secs(1);

/// The service mapping of the ROS 2 middleware the user runs (see the module docs).
pub fn mapping() -> ServiceMapping {
    match std::env::var("RMW_IMPLEMENTATION").as_deref() {
        Ok("rmw_cyclonedds_cpp") => ServiceMapping::Cyclone,
        _ => ServiceMapping::Enhanced,
    }
}

fn server<Q, R>(
    node: &mut ros2_client::Node,
    fqn: &str,
    name: &str,
    ty: &str,
) -> Result<Server<Q, R>, DdsError>
where
    Q: ros2_client::Message + Clone + 'static,
    R: ros2_client::Message + 'static,
{
    let what = format!("service {fqn}/{name}");
    let full = Name::new(fqn, name).map_err(|e| DdsError::new(&what, format!("{e:?}")))?;
    let qos = msgs::dds::reliable(10);
    node.create_server(
        mapping(),
        &full,
        &ServiceTypeName::new("rcl_interfaces", ty),
        qos.clone(),
        qos,
    )
    .map_err(|e| DdsError::new(&what, format!("{e:?}")))
}

/// `v` as a ROS parameter value of `kind`'s type (`NOT_SET` when absent).
fn to_ros(kind: &ParamKind, v: Option<&Value>) -> ParameterValue {
    let mut out = ParameterValue {
        ptype: ParameterType::NOT_SET,
        boolean_value: false,
        int_value: 0,
        double_value: 0.0,
        string_value: String::new(),
        byte_array: vec![],
        bool_array: vec![],
        int_array: vec![],
        double_array: vec![],
        string_array: vec![],
    };
    let Some(v) = v else { return out };
    match kind {
        ParamKind::Bool(_) => {
            (out.ptype, out.boolean_value) = (ParameterType::BOOL, v.as_bool().unwrap_or(false))
        }
        ParamKind::Float { .. } => {
            (out.ptype, out.double_value) = (ParameterType::DOUBLE, v.as_f64().unwrap_or(0.0))
        }
        ParamKind::Int { .. } => {
            (out.ptype, out.int_value) = (ParameterType::INTEGER, v.as_i64().unwrap_or(0))
        }
        ParamKind::Str(_) => {
            (out.ptype, out.string_value) =
                (ParameterType::STRING, v.as_str().unwrap_or_default().to_string())
        }
    }
    out
}

/// A ROS parameter value as YAML, if it has a type.
fn from_ros(v: &ParameterValue) -> Option<Value> {
    Some(match v.ptype {
        ParameterType::BOOL => Value::from(v.boolean_value),
        ParameterType::INTEGER => Value::from(v.int_value),
        ParameterType::DOUBLE => Value::from(v.double_value),
        ParameterType::STRING => Value::from(v.string_value.clone()),
        _ => return None,
    })
}

/// The type code of `kind`.
fn type_of(kind: &ParamKind) -> u8 {
    match kind {
        ParamKind::Bool(_) => ParameterType::BOOL,
        ParamKind::Float { .. } => ParameterType::DOUBLE,
        ParamKind::Int { .. } => ParameterType::INTEGER,
        ParamKind::Str(_) => ParameterType::STRING,
    }
}

/// The descriptor of `spec`: type, description, range, read-only.
fn descriptor(spec: &ParamSpec) -> ParameterDescriptor {
    let (floating_point_range, integer_range) = match spec.kind {
        ParamKind::Float { min, max, .. } => (
            vec![FloatingPointRange {
                from_value: min,
                to_value: max,
                step: 0.0,
            }],
            vec![],
        ),
        ParamKind::Int { min, max, .. } => (
            vec![],
            vec![IntegerRange {
                from_value: min as i64,
                to_value: max as i64,
                step: 1,
            }],
        ),
        _ => (vec![], vec![]),
    };
    ParameterDescriptor {
        name: spec.name.into(),
        r#type: type_of(&spec.kind),
        description: spec.description.into(),
        additional_constraints: if spec.settable {
            String::new()
        } else {
            "read-only: set at start-up (-p or --params-file)".into()
        },
        read_only: !spec.settable,
        dynamic_typing: false,
        floating_point_range,
        integer_range,
    }
}

impl ParamServer {
    /// The services of the node `node` (its ROS arguments `args`) for the parameters `specs`,
    /// with the values it started with (defaults where none was given).
    pub fn new(
        node: &mut ros2_client::Node,
        args: &RosArgs,
        specs: &'static [ParamSpec],
    ) -> Result<Self, DdsError> {
        let fqn = args.fqn();
        let values = specs
            .iter()
            .filter_map(|s| {
                let given = args.params.get(s.name).cloned();
                given.or_else(|| s.default()).map(|v| (s.name, v))
            })
            .collect();
        let events = {
            let what = "publisher on /parameter_events";
            let name =
                Name::new("/", "parameter_events").map_err(|e| DdsError::new(what, format!("{e:?}")))?;
            let ty = ros2_client::MessageTypeName::new("rcl_interfaces", "ParameterEvent");
            let qos = msgs::dds::reliable(1000);
            let topic = node
                .create_topic(&name, ty, &qos)
                .map_err(|e| DdsError::new(what, format!("{e:?}")))?;
            node.create_publisher(&topic, None)
                .map_err(|e| DdsError::new(what, format!("{e:?}")))?
        };
        Ok(ParamServer {
            specs,
            values,
            list: server(node, &fqn, "list_parameters", "ListParameters")?,
            get: server(node, &fqn, "get_parameters", "GetParameters")?,
            types: server(node, &fqn, "get_parameter_types", "GetParameterTypes")?,
            set: server(node, &fqn, "set_parameters", "SetParameters")?,
            set_atomically: server(node, &fqn, "set_parameters_atomically", "SetParametersAtomically")?,
            describe: server(node, &fqn, "describe_parameters", "DescribeParameters")?,
            events,
            fqn,
            first_token: None,
            served: Instant::now(),
            refused: Vec::new(),
        })
    }

    fn spec(&self, name: &str) -> Option<&'static ParamSpec> {
        self.specs.iter().find(|s| s.name == name)
    }

    /// Whether `p` may be set now: declared, settable, of its type and in its range, and
    /// accepted by `accept` (the node's own check, which applies it).
    fn try_set(
        &self,
        p: &Parameter,
        accept: &mut dyn FnMut(&str, &Value) -> Result<(), String>,
    ) -> Result<Value, String> {
        let spec = self
            .spec(&p.name)
            .ok_or_else(|| format!("parameter `{}` is not declared", p.name))?;
        if !spec.settable {
            return Err(format!(
                "parameter `{}` is read-only: set it at start-up (-p or --params-file)",
                p.name
            ));
        }
        let v = from_ros(&p.value)
            .filter(|_| p.value.ptype == type_of(&spec.kind))
            .ok_or_else(|| format!("parameter `{}` takes a {}", p.name, spec.summary()))?;
        Params::check(spec, &v).map_err(|e| e.to_string())?;
        accept(spec.name, &v)?;
        Ok(v)
    }

    /// After a wait that returned `events`, answers every request waiting, if one of the
    /// servers' tokens is among `events` or a second has passed since the last poll (always
    /// before [`ParamServer::register`]); `accept` is offered each set that the table allows, and applies
    /// it or says why not. Returns whether anything was set.
    pub fn serve(
        &mut self,
        events: &rustdds::mio1::Events,
        accept: &mut dyn FnMut(&str, &Value) -> Result<(), String>,
    ) -> bool {
        if !self.due(events) {
            return false;
        }
        self.served = Instant::now();
        self.answer_queries();
        let mut changed = Vec::new();
        self.answer_sets(accept, &mut changed);
        self.announce(&changed);
        !changed.is_empty()
    }

    /// Answers the requests that read: list, get, types, describe.
    fn answer_queries(&mut self) {
        while let Ok(Some((id, req))) = self.list.receive_request() {
            let want = |n: &str| req.prefixes.is_empty() || req.prefixes.iter().any(|p| n == p);
            let names = self
                .specs
                .iter()
                .filter(|s| want(s.name))
                .map(|s| s.name.to_string())
                .collect();
            let result = ListParametersResult {
                names,
                prefixes: vec![],
            };
            let _ = self.list.send_response(id, ListParametersResponse { result });
        }
        while let Ok(Some((id, req))) = self.get.receive_request() {
            let values = match self.refuse("get_parameters", &req.names) {
                true => vec![],
                false => req.names.iter().map(|n| self.value(n)).collect(),
            };
            let _ = self.get.send_response(id, GetParametersResponse { values });
        }
        while let Ok(Some((id, req))) = self.types.receive_request() {
            let values = match self.refuse("get_parameter_types", &req.names) {
                true => vec![],
                false => req.names.iter().map(|n| self.value(n).ptype).collect(),
            };
            let _ = self.types.send_response(id, GetParameterTypesResponse { values });
        }
        while let Ok(Some((id, req))) = self.describe.receive_request() {
            let values = match self.refuse("describe_parameters", &req.names) {
                true => vec![],
                false => req.names.iter().map(|n| self.describe_one(n)).collect(),
            };
            let _ = self
                .describe
                .send_response(id, DescribeParametersResponse { values });
        }
    }

    /// Answers the sets, one by one and all at once; what was set goes into `changed`.
    fn answer_sets(
        &mut self,
        accept: &mut dyn FnMut(&str, &Value) -> Result<(), String>,
        changed: &mut Vec<Parameter>,
    ) {
        while let Ok(Some((id, req))) = self.set.receive_request() {
            let results = match over_bounds("set_parameters", req.parameter.iter().map(|p| p.name.as_str())) {
                Some(reason) => vec![self.refusal(reason)],
                None => req
                    .parameter
                    .iter()
                    .map(|p| self.apply(p, accept, changed))
                    .collect(),
            };
            let _ = self.set.send_response(id, SetParametersResponse { results });
        }
        while let Ok(Some((id, req))) = self.set_atomically.receive_request() {
            let names = req.parameter.iter().map(|p| p.name.as_str());
            if let Some(reason) = over_bounds("set_parameters_atomically", names) {
                let result = self.refusal(reason);
                let _ = self
                    .set_atomically
                    .send_response(id, SetParametersAtomicallyResponse { result });
                continue;
            }
            // All or nothing: every one is checked (without applying) before any is applied.
            let check = req
                .parameter
                .iter()
                .try_for_each(|p| self.try_set(p, &mut |_, _| Ok(())).map(|_| ()));
            let result = match check {
                Ok(()) => {
                    req.parameter
                        .iter()
                        .for_each(|p| drop(self.apply(p, accept, changed)));
                    ok()
                }
                Err(reason) => SetParametersResult {
                    successful: false,
                    reason,
                },
            };
            let _ = self
                .set_atomically
                .send_response(id, SetParametersAtomicallyResponse { result });
        }
    }

    /// Whether a request to `service` for `names` is over the bounds (then noted for the log).
    fn refuse(&mut self, service: &str, names: &[String]) -> bool {
        match over_bounds(service, names.iter().map(String::as_str)) {
            Some(line) => {
                self.refused.push(line);
                true
            }
            None => false,
        }
    }

    /// A set refused for `reason`, noted for the log.
    fn refusal(&mut self, reason: String) -> SetParametersResult {
        self.refused.push(reason.clone());
        SetParametersResult {
            successful: false,
            reason,
        }
    }

    /// The requests refused since the last call, a log line each.
    pub fn take_refusals(&mut self) -> Vec<String> {
        std::mem::take(&mut self.refused)
    }

    fn value(&self, name: &str) -> ParameterValue {
        match self.spec(name) {
            Some(s) => to_ros(&s.kind, self.values.get(s.name)),
            None => to_ros(&ParamKind::Bool(false), None),
        }
    }

    fn describe_one(&self, name: &str) -> ParameterDescriptor {
        match self.spec(name) {
            Some(s) => descriptor(s),
            None => ParameterDescriptor {
                name: name.into(),
                r#type: ParameterType::NOT_SET,
                description: "not declared".into(),
                additional_constraints: String::new(),
                read_only: true,
                dynamic_typing: false,
                floating_point_range: vec![],
                integer_range: vec![],
            },
        }
    }

    fn apply(
        &mut self,
        p: &Parameter,
        accept: &mut dyn FnMut(&str, &Value) -> Result<(), String>,
        changed: &mut Vec<Parameter>,
    ) -> SetParametersResult {
        match self.try_set(p, accept) {
            Ok(v) => {
                let spec = self.spec(&p.name).expect("checked");
                self.values.insert(spec.name, v);
                changed.push(p.clone());
                ok()
            }
            Err(reason) => SetParametersResult {
                successful: false,
                reason,
            },
        }
    }

    /// `/parameter_events` for the parameters `changed`, if any.
    fn announce(&self, changed: &[Parameter]) {
        if changed.is_empty() {
            return;
        }
        let _ = self.events.publish(ParameterEvent {
            stamp: ros2_client::builtin_interfaces::Time::now(),
            node: self.fqn.clone(),
            new_parameters: vec![],
            changed_parameters: changed.to_vec(),
            deleted_parameters: vec![],
        });
    }

    /// Whether the servers should be polled after a wait that returned `events`: when one of
    /// their tokens woke the poll, when [`SERVE_AT_LEAST_EVERY`] has passed, and always
    /// before [`ParamServer::register`]. Polling the six readers costs system calls, and a
    /// node wakes 120 times a second for its observations and ticks.
    fn due(&self, events: &rustdds::mio1::Events) -> bool {
        let Some(first) = self.first_token else {
            return true;
        };
        events.iter().any(|e| (first..first + 6).contains(&e.token().0))
            || self.served.elapsed() >= SERVE_AT_LEAST_EVERY
    }

    /// Registers the six servers with `poll` (tokens `first` to `first + 5`), so that a
    /// request wakes the node.
    pub fn register(&mut self, poll: &rustdds::mio1::Poll, first: usize) -> std::io::Result<()> {
        self.first_token = Some(first);
        let sources: [&mut dyn rustdds::mio1::event::Source; 6] = [
            &mut self.list,
            &mut self.get,
            &mut self.types,
            &mut self.set,
            &mut self.set_atomically,
            &mut self.describe,
        ];
        for (i, source) in sources.into_iter().enumerate() {
            let token = rustdds::mio1::Token(first + i);
            poll.registry()
                .register(source, token, rustdds::mio1::Interest::READABLE)?;
        }
        Ok(())
    }
}

fn ok() -> SetParametersResult {
    SetParametersResult {
        successful: true,
        reason: String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_over_either_bound_are_refused_with_the_counts() {
        let names = |n: usize, len: usize| vec!["x".repeat(len); n];
        let over = |v: &[String]| over_bounds("get_parameters", v.iter().map(String::as_str));
        assert_eq!(over(&names(REQUEST_NAMES, 8)), None);
        assert_eq!(
            over(&names(REQUEST_NAMES + 1, 8)).as_deref(),
            Some(
                "get_parameters: a request for 10001 names (80008 bytes) is over the bound of \
                 10000 names and 1048576 bytes: answered with none"
            )
        );
        // 1 MiB of names in two: at the bound; one byte more: over.
        assert_eq!(over(&names(2, REQUEST_BYTES / 2)), None);
        let mut v = names(2, REQUEST_BYTES / 2);
        v[1].push('x');
        assert!(over(&v).unwrap().contains("2 names (1048577 bytes)"));
    }
}
