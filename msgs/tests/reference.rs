//! The messages against a third-party ROS 2 type system (rosbags) and DDS (Cyclone DDS):
//! RIHS01 hashes and CDR bytes (fixtures made by tools/ros_msgs_fixtures.py); the interface
//! package; bad bytes.

use msgs::*;
use serde_json::Value;

fn fixture() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/rosbags.json"
    ))
    .unwrap();
    serde_json::from_str(&text).unwrap()
}

fn hex(b: &[u8]) -> String {
    b.iter().map(|x| format!("{x:02x}")).collect()
}

fn header(sec: i32, nanosec: u32, frame: &str) -> Header {
    Header {
        stamp: Time { sec, nanosec },
        frame_id: frame.into(),
    }
}

#[test]
fn type_hashes_equal_rosbags() {
    let fx = fixture();
    let hashes = fx["hashes"].as_object().unwrap();
    assert_eq!(hashes.len(), ALL.len());
    for t in ALL {
        assert_eq!(
            Some(t.type_hash().as_str()),
            hashes[t.name].as_str(),
            "{}",
            t.name
        );
    }
    // The one every ROS 2 user can look up.
    assert_eq!(
        STRING.type_hash(),
        "RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18"
    );
}

fn check<T: RosMessage + PartialEq + std::fmt::Debug>(msg: T, fx: &Value) {
    let want = fx["cdr"][T::TYPE.name]
        .as_str()
        .unwrap_or_else(|| panic!("no bytes for {}", T::TYPE.name));
    let bytes = encode(&msg);
    assert_eq!(hex(&bytes), want, "{}", T::TYPE.name);
    // Cyclone DDS's serialiser, for the types that have a sample there.
    if let Some(cyclone) = fx["cyclonedds_cdr"][T::TYPE.name].as_str() {
        assert_eq!(hex(&bytes), cyclone, "{} (Cyclone DDS)", T::TYPE.name);
    }
    let back: T = decode(&bytes).unwrap();
    assert_eq!(back, msg);
    // DDS pads payloads to 4 bytes; the padding is accepted.
    let mut padded = bytes.clone();
    padded.resize(bytes.len().div_ceil(4) * 4, 0);
    assert_eq!(decode::<T>(&padded).unwrap(), msg);
}

#[test]
fn cdr_bytes_equal_rosbags() {
    let fx = fixture();
    check(
        Time {
            sec: 12,
            nanosec: 345678901,
        },
        &fx,
    );
    check(Float64Msg { data: -0.1 }, &fx);
    check(
        StringMsg {
            data: "follow".into(),
        },
        &fx,
    );
    check(
        Float64MultiArray {
            layout: MultiArrayLayout {
                dim: vec![MultiArrayDimension {
                    label: "hinges".into(),
                    size: 3,
                    stride: 3,
                }],
                data_offset: 0,
            },
            data: vec![0.5, -std::f64::consts::FRAC_PI_3, 0.0],
        },
        &fx,
    );
    check(
        JointState {
            header: header(1, 500, "base"),
            name: vec!["h0".into(), "h1".into()],
            position: vec![0.1, -0.2],
            velocity: vec![1.5, 0.0],
            effort: vec![],
        },
        &fx,
    );
    check(
        Clock {
            clock: Time {
                sec: 3,
                nanosec: 16666667,
            },
        },
        &fx,
    );
    check(
        PoseStamped {
            header: header(2, 0, "world"),
            pose: Pose {
                position: Point {
                    x: 1.0,
                    y: -2.0,
                    z: 0.03,
                },
                orientation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: std::f64::consts::FRAC_1_SQRT_2,
                    w: std::f64::consts::FRAC_1_SQRT_2,
                },
            },
        },
        &fx,
    );
    check(
        TargetObservation {
            header: header(4, 250_000_000, "core"),
            visible: true,
            angle: 0.25,
            distance: 4.5,
            all_reached: false,
        },
        &fx,
    );
    check(
        ControllerState {
            header: header(5, 0, ""),
            state: "rotate".into(),
            targets_reached: 1,
            ignored_inputs: 7,
            commands: vec![0.25, -0.5],
        },
        &fx,
    );
    check(
        TfMessage {
            transforms: vec![TransformStamped {
                header: header(6, 5, "odom"),
                child_frame_id: "core".into(),
                transform: Transform {
                    translation: Vector3 {
                        x: 0.5,
                        y: -1.25,
                        z: 0.04,
                    },
                    rotation: Quaternion {
                        x: 0.0,
                        y: 0.0,
                        z: 0.6,
                        w: 0.8,
                    },
                },
            }],
        },
        &fx,
    );
    check(
        MarkerArray {
            markers: vec![Marker {
                header: header(7, 0, "world"),
                ns: "targets".into(),
                id: 1,
                kind: Marker::CYLINDER,
                action: Marker::ADD,
                pose: Pose {
                    position: Point {
                        x: 0.0,
                        y: 5.0,
                        z: 0.05,
                    },
                    orientation: Quaternion::default(),
                },
                scale: Vector3 {
                    x: 0.5,
                    y: 0.5,
                    z: 0.1,
                },
                color: ColorRgba {
                    r: 1.0,
                    g: 0.5,
                    b: 0.0,
                    a: 0.75,
                },
                text: "target 1".into(),
                ..Default::default()
            }],
        },
        &fx,
    );
    check(
        Log {
            stamp: Time { sec: 8, nanosec: 9 },
            level: Log::INFO,
            name: "robot1.controller_node".into(),
            msg: "switched to follow".into(),
            file: "controller.rs".into(),
            function: "run".into(),
            line: 42,
        },
        &fx,
    );
    // The core on its back, rolled 3.0416 rad about x (cos and sin of half that): what
    // sim_robot publishes on `imu`, angular velocity and acceleration marked unmeasured.
    let unmeasured = {
        let mut c = [0.0; 9];
        c[0] = -1.0;
        c
    };
    check(
        Imu {
            header: header(9, 16666667, "core"),
            orientation: Quaternion {
                x: 0.9987502603949663,
                y: 0.0,
                z: 0.0,
                w: 0.04997916927067833,
            },
            orientation_covariance: [0.0; 9],
            angular_velocity: Vector3::default(),
            angular_velocity_covariance: unmeasured,
            linear_acceleration: Vector3::default(),
            linear_acceleration_covariance: unmeasured,
        },
        &fx,
    );
    assert_eq!(
        fx["cdr"].as_object().unwrap().len(),
        13,
        "every stored sample is checked"
    );
    assert_eq!(fx["cyclonedds_cdr"].as_object().unwrap().len(), 6);
}

#[test]
fn the_interface_package_matches_the_tables() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/ros/multibrain_msgs/msg");
    for t in PROJECT {
        let path = format!("{dir}/{}.msg", t.type_name());
        let text = std::fs::read_to_string(&path).unwrap();
        let fields: String = text
            .lines()
            .map(|l| l.split('#').next().unwrap().trim())
            .filter(|l| !l.is_empty())
            .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" ") + "\n")
            .collect();
        assert_eq!(fields, t.msg_text(), "{path}");
    }
    let cmake = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/ros/multibrain_msgs/CMakeLists.txt"
    ))
    .unwrap();
    for t in PROJECT {
        assert!(cmake.contains(&format!("\"msg/{}.msg\"", t.type_name())));
    }
}

#[test]
fn names_and_schemas_follow_the_ros_conventions() {
    assert_eq!(
        FLOAT64_MULTI_ARRAY.dds_name(),
        "std_msgs::msg::dds_::Float64MultiArray_"
    );
    assert_eq!(
        <JointState as RosMessage>::TYPE.name,
        "sensor_msgs/msg/JointState"
    );
    let eq = "=".repeat(80);
    assert_eq!(
        FLOAT64_MULTI_ARRAY.schema_text(),
        format!(
            "std_msgs/MultiArrayLayout layout\nfloat64[] data\n{eq}\nMSG: std_msgs/MultiArrayLayout\n\
             std_msgs/MultiArrayDimension[] dim\nuint32 data_offset\n{eq}\nMSG: std_msgs/MultiArrayDimension\n\
             string label\nuint32 size\nuint32 stride\n"
        )
    );
    assert_eq!(
        QUATERNION.msg_text(),
        "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
    );
    let deps: Vec<&str> = POSE_STAMPED.dependencies().iter().map(|d| d.name).collect();
    assert_eq!(
        deps,
        [
            "std_msgs/msg/Header",
            "builtin_interfaces/msg/Time",
            "geometry_msgs/msg/Pose",
            "geometry_msgs/msg/Point",
            "geometry_msgs/msg/Quaternion"
        ]
    );
    assert_eq!(Time::from_secs_f64(1.5).nanos(), 1_500_000_000);
    assert_eq!(
        Time::from_nanos(3_016_666_667),
        Time {
            sec: 3,
            nanosec: 16_666_667
        }
    );
}

#[test]
fn bad_bytes_are_errors_not_panics() {
    let good = encode(&StringMsg {
        data: "follow".into(),
    });
    assert!(matches!(
        decode::<StringMsg>(&good[..2]),
        Err(CdrError::TooShort(2))
    ));
    let mut big_endian = good.clone();
    big_endian[1] = 0;
    assert!(matches!(
        decode::<StringMsg>(&big_endian),
        Err(CdrError::Encapsulation(_))
    ));
    assert!(matches!(decode::<StringMsg>(&good[..10]), Err(CdrError::Body(_))));
    let mut long = good.clone();
    long.extend([0; 8]);
    assert!(matches!(decode::<StringMsg>(&long), Err(CdrError::Trailing(_))));
    // A length prefix far beyond the data.
    let mut lie = good.clone();
    lie[4..8].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(decode::<StringMsg>(&lie).is_err());
}
