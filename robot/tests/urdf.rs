//! The URDF of a body: urdfdom's `check_urdf` (Debian's liburdfdom-tools; tools/test.sh installs it)
//! parses it into the right tree, and its joint origins put every link where the physics puts
//! it, with the physics' mass.

#![allow(clippy::needless_range_loop)] // 3x3 matrices read best by index

use robot::body::{Body, ModuleGeometry, standard};
use std::path::PathBuf;
use std::process::Command;

fn bodies() -> Vec<(&'static str, Body)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let file = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
    vec![
        ("gecko", standard::gecko()),
        (
            "spider",
            Body::from_yaml(&file("params/bodies/spider.yaml")).unwrap(),
        ),
        (
            "quick",
            robot::artifact::Artifact::from_yaml(&file("params/robots/quick.yaml"))
                .unwrap()
                .body,
        ),
    ]
}

/// The value of attribute `name` in `tag` (one element's text).
fn attr<'a>(tag: &'a str, name: &str) -> &'a str {
    let start = tag
        .find(&format!(" {name}=\""))
        .unwrap_or_else(|| panic!("no {name} in {tag}"))
        + name.len()
        + 3;
    &tag[start..start + tag[start..].find('"').unwrap()]
}

fn three(text: &str) -> [f64; 3] {
    let v: Vec<f64> = text.split_whitespace().map(|x| x.parse().unwrap()).collect();
    [v[0], v[1], v[2]]
}

/// URDF's rotation of roll, pitch, yaw: Rz(yaw) Ry(pitch) Rx(roll).
fn rotation([r, p, y]: [f64; 3]) -> [[f64; 3]; 3] {
    let (sr, cr, sp, cp, sy, cy) = (r.sin(), r.cos(), p.sin(), p.cos(), y.sin(), y.cos());
    [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]
}

fn mul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn apply(a: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| (0..3).map(|k| a[i][k] * v[k]).sum())
}

#[test]
fn check_urdf_parses_the_tree_and_the_frames_are_the_physics_frames() {
    for (name, body) in bodies() {
        let text = robot::urdf::urdf(&body, name);
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        let path = dir.join(format!("{name}.urdf"));
        std::fs::write(&path, &text).unwrap();
        let out = Command::new("check_urdf")
            .arg(&path)
            .output()
            .expect("check_urdf runs (apt-get install liburdfdom-tools, which tools/test.sh provisions)");
        let report = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{name}: {report}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let g = ModuleGeometry::of(&body);
        let on_core = g.hinges.iter().filter(|h| h.parent_link == 0).count();
        assert!(report.contains("Successfully Parsed XML"), "{report}");
        assert!(
            report.contains(&format!("root Link: core has {on_core} child(ren)")),
            "{name}: {report}"
        );
        for h in 0..body.hinge_count() {
            assert!(
                report.contains(&format!(":  hinge_{h}\n")),
                "{name}: hinge_{h} in\n{report}"
            );
        }

        // Compose the joint origins from the core: every link frame lands on the physics'.
        let joints: Vec<&str> = text.split("<joint").skip(1).collect();
        assert_eq!(joints.len(), body.hinge_count());
        let mut frames = vec![None; body.hinge_count() + 1];
        frames[0] = Some(([0.0; 3], rotation([0.0; 3])));
        for (h, joint) in joints.iter().enumerate() {
            assert_eq!(attr(joint, "name"), format!("hinge_{h}"));
            let parent = &joint[joint.find("<parent").unwrap()..];
            let parent = attr(parent, "link");
            let p = if parent == "core" {
                0
            } else {
                parent[6..].parse::<usize>().unwrap() + 1
            };
            let origin = &joint[joint.find("<origin").unwrap()..];
            let (xyz, r) = (three(attr(origin, "xyz")), rotation(three(attr(origin, "rpy"))));
            let (po, pr) = frames[p].expect("parents come first");
            let o = apply(&pr, xyz);
            frames[h + 1] = Some(([po[0] + o[0], po[1] + o[1], po[2] + o[2]], mul(&pr, &r)));
        }
        for (k, (origin, orientation)) in g.links.iter().enumerate() {
            let (o, r) = frames[k].unwrap();
            for i in 0..3 {
                assert!(
                    (o[i] - origin[i]).abs() < 1e-9,
                    "{name} link {k}: {o:?} vs {origin:?}"
                );
                for j in 0..3 {
                    assert!(
                        (r[i][j] - f64::from(orientation[i][j])).abs() < 1e-9,
                        "{name} link {k}"
                    );
                }
            }
        }
        // Every visual box, placed through its link's frame, is the physics' box.
        for (k, link) in text.split("<link").skip(1).enumerate() {
            let (o, r) = frames[k].unwrap();
            let mine: Vec<_> = g.boxes.iter().filter(|b| b.link == k).collect();
            let visuals: Vec<&str> = link.split("<visual>").skip(1).collect();
            assert_eq!(visuals.len(), mine.len(), "{name} link {k}");
            for (visual, b) in visuals.iter().zip(mine) {
                let origin = &visual[visual.find("<origin").unwrap()..];
                let at = apply(&r, three(attr(origin, "xyz")));
                let turned = mul(&r, &rotation(three(attr(origin, "rpy"))));
                for i in 0..3 {
                    assert!(
                        (o[i] + at[i] - b.center[i]).abs() < 1e-9,
                        "{name} link {k} box centre"
                    );
                    for j in 0..3 {
                        assert!(
                            (turned[i][j] - f64::from(b.orientation[i][j])).abs() < 1e-9,
                            "{name} box turn"
                        );
                    }
                }
                let size = three(attr(&visual[visual.find("<box").unwrap()..], "size"));
                assert_eq!(size, b.half_size.map(|x| 2.0 * x), "{name} box size");
            }
        }
        // The URDF's mass is the physics' mass.
        let mass: f64 = text
            .split("<mass value=\"")
            .skip(1)
            .map(|s| s[..s.find('"').unwrap()].parse::<f64>().unwrap())
            .sum();
        let physics: f64 = g.boxes.iter().map(|b| b.mass).sum();
        assert!((mass - physics).abs() < 1e-12, "{name}: {mass} vs {physics}");
    }
}

#[test]
fn the_ros2_control_joints_are_the_urdf_joints_in_command_order() {
    for (name, body) in bodies() {
        let text = robot::urdf::urdf(&body, name);
        let urdf_joints: Vec<&str> = text
            .split("<joint name=\"")
            .skip(1)
            .map(|j| j.split('"').next().unwrap())
            .collect();
        let params: serde_yaml::Value =
            serde_yaml::from_str(&robot::urdf::ros2_control_parameters(&body)).unwrap();
        let cm = &params["controller_manager"]["ros__parameters"];
        assert_eq!(
            cm["forward_position_controller"]["type"].as_str(),
            Some("forward_command_controller/ForwardCommandController")
        );
        let ctl = &params["forward_position_controller"]["ros__parameters"];
        assert_eq!(ctl["interface_name"].as_str(), Some("position"));
        let joints: Vec<&str> = ctl["joints"]
            .as_sequence()
            .unwrap()
            .iter()
            .map(|j| j.as_str().unwrap())
            .collect();
        // Command h drives hinge h, the URDF's h-th joint.
        assert_eq!(joints, urdf_joints, "{name}");
        assert_eq!(joints.len(), body.hinge_count());
        assert!(
            joints
                .iter()
                .enumerate()
                .all(|(h, j)| *j == robot::urdf::joint_name(h))
        );
    }
}
