//! Message type descriptions: one table per type gives its `.msg` text, its rosbag2 schema,
//! its DDS type name and its RIHS01 type hash (REP 2011), so they cannot disagree.

use sha2::{Digest, Sha256};
use std::fmt::Write;

/// A field's element type.
#[derive(Debug, Clone, Copy)]
pub enum Base {
    /// `bool`
    Bool,
    /// `uint8`
    UInt8,
    /// `int32`
    Int32,
    /// `uint32`
    UInt32,
    /// `int64`
    Int64,
    /// `uint64`
    UInt64,
    /// `float32`
    Float32,
    /// `float64`
    Float64,
    /// `string` (unbounded)
    String,
    /// Another message.
    Nested(&'static MsgType),
}

/// Scalar, fixed array or sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// One value.
    Single,
    /// `T[n]`
    Array(u32),
    /// `T[<=n]`
    Bounded(u32),
    /// `T[]`
    Sequence,
}

/// One field of a message.
#[derive(Debug, Clone, Copy)]
pub struct FieldDef {
    /// Field name.
    pub name: &'static str,
    /// Element type.
    pub base: Base,
    /// Scalar, array or sequence.
    pub shape: Shape,
    /// Default value as written in the `.msg` file (not part of the type hash).
    pub default: Option<&'static str>,
}

/// A message type: its full name (`pkg/msg/Type`) and its fields in order.
#[derive(Debug)]
pub struct MsgType {
    /// Full ROS name, e.g. `std_msgs/msg/Float64MultiArray`.
    pub name: &'static str,
    /// Fields in `.msg` order (the CDR order).
    pub fields: &'static [FieldDef],
}

/// A field with no default.
pub const fn field(name: &'static str, base: Base, shape: Shape) -> FieldDef {
    FieldDef {
        name,
        base,
        shape,
        default: None,
    }
}

impl Base {
    fn msg_name(&self) -> String {
        match self {
            Base::Bool => "bool".into(),
            Base::UInt8 => "uint8".into(),
            Base::Int32 => "int32".into(),
            Base::UInt32 => "uint32".into(),
            Base::Int64 => "int64".into(),
            Base::UInt64 => "uint64".into(),
            Base::Float32 => "float32".into(),
            Base::Float64 => "float64".into(),
            Base::String => "string".into(),
            Base::Nested(t) => t.short_name(),
        }
    }

    /// `type_description_interfaces/msg/FieldType` id of the scalar type.
    fn type_id(&self) -> u32 {
        match self {
            Base::Nested(_) => 1,
            Base::UInt8 => 3,
            Base::Int32 => 6,
            Base::UInt32 => 7,
            Base::Int64 => 8,
            Base::UInt64 => 9,
            Base::Float32 => 10,
            Base::Float64 => 11,
            Base::Bool => 15,
            Base::String => 17,
        }
    }
}

impl MsgType {
    /// The package, e.g. `std_msgs`.
    pub fn package(&self) -> &'static str {
        self.name.split('/').next().expect("names are pkg/msg/Type")
    }

    /// The bare type name, e.g. `Float64MultiArray`.
    pub fn type_name(&self) -> &'static str {
        self.name.rsplit('/').next().expect("names are pkg/msg/Type")
    }

    /// `pkg/Type`, as `.msg` files and rosbag2 schemas refer to it.
    pub fn short_name(&self) -> String {
        format!("{}/{}", self.package(), self.type_name())
    }

    /// The DDS type name, e.g. `std_msgs::msg::dds_::Float64MultiArray_`.
    pub fn dds_name(&self) -> String {
        format!("{}::msg::dds_::{}_", self.package(), self.type_name())
    }

    /// The `.msg` text: one line per field.
    pub fn msg_text(&self) -> String {
        let mut t = String::new();
        for f in self.fields {
            let shape = match f.shape {
                Shape::Single => String::new(),
                Shape::Array(n) => format!("[{n}]"),
                Shape::Bounded(n) => format!("[<={n}]"),
                Shape::Sequence => "[]".into(),
            };
            let _ = write!(t, "{}{shape} {}", f.base.msg_name(), f.name);
            if let Some(d) = f.default {
                let _ = write!(t, " {d}");
            }
            t.push('\n');
        }
        t
    }

    /// Every nested type this one uses, directly or not, each once, in first-use order.
    pub fn dependencies(&self) -> Vec<&'static MsgType> {
        fn visit(t: &MsgType, out: &mut Vec<&'static MsgType>) {
            for f in t.fields {
                if let Base::Nested(n) = f.base
                    && !out.iter().any(|o| o.name == n.name)
                {
                    out.push(n);
                    visit(n, out);
                }
            }
        }
        let mut out = Vec::new();
        visit(self, &mut out);
        out
    }

    /// The rosbag2 `ros2msg` schema: this type's text, then each dependency's after a line of
    /// 80 `=` and a `MSG: pkg/Type` line.
    pub fn schema_text(&self) -> String {
        let mut t = self.msg_text();
        for d in self.dependencies() {
            let _ = write!(t, "{}\nMSG: {}\n{}", "=".repeat(80), d.short_name(), d.msg_text());
        }
        t
    }

    fn description_json(&self) -> String {
        let mut fields = Vec::new();
        for f in self.fields {
            let (add, capacity) = match f.shape {
                Shape::Single => (0, 0),
                Shape::Array(n) => (48, n),
                Shape::Bounded(n) => (96, n),
                Shape::Sequence => (144, 0),
            };
            let nested = match f.base {
                Base::Nested(n) => n.name,
                _ => "",
            };
            fields.push(format!(
                "{{\"name\": \"{}\", \"type\": {{\"type_id\": {}, \"capacity\": {capacity}, \"string_capacity\": 0, \"nested_type_name\": \"{nested}\"}}}}",
                f.name,
                f.base.type_id() + add
            ));
        }
        format!(
            "{{\"type_name\": \"{}\", \"fields\": [{}]}}",
            self.name,
            fields.join(", ")
        )
    }

    /// The RIHS01 type hash (REP 2011): SHA-256 of the type description as JSON (this type,
    /// then every referenced type sorted by name; default values left out).
    pub fn type_hash(&self) -> String {
        let mut deps = self.dependencies();
        deps.sort_by_key(|d| d.name);
        let referenced: Vec<String> = deps.iter().map(|d| d.description_json()).collect();
        let json = format!(
            "{{\"type_description\": {}, \"referenced_type_descriptions\": [{}]}}",
            self.description_json(),
            referenced.join(", ")
        );
        let digest = Sha256::digest(json.as_bytes());
        let mut hex = String::with_capacity(64);
        for b in digest {
            let _ = write!(hex, "{b:02x}");
        }
        format!("RIHS01_{hex}")
    }
}
