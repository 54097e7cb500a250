//! Our body builder against the 22 Revolve2 v1 standard robots measured from Revolve2 1.2.4
//! (module trees, geometry in the core frame, joint anchors and axes, grid positions).

use robot::body::{Body, ModuleGeometry, ModuleKind};
use serde_json::Value;
use std::collections::HashMap;

mod common;
use common::*;

fn fixture_names() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root().join("robot/tests/fixtures/revolve2"))
        .unwrap()
        .filter_map(|e| {
            let n = e.unwrap().file_name().into_string().unwrap();
            n.strip_prefix("v1_")
                .and_then(|n| n.strip_suffix(".json"))
                .map(str::to_string)
        })
        .collect();
    names.sort();
    names
}

fn load(name: &str) -> (Body, Value) {
    (load_body(name), fixture(&format!("v1_{name}")))
}

fn vec3(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|i| v[i].as_f64().unwrap())
}

/// |R| * h for a quaternion (w, x, y, z): the box's half extents along the core axes.
fn extents(q: [f64; 4], h: [f64; 3]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let r = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    [0, 1, 2].map(|i| (0..3).map(|j| r[i][j].abs() * h[j]).sum())
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() <= tol)
}

#[test]
fn all_22_standard_robots_are_present() {
    assert_eq!(fixture_names().len(), 22);
}

/// Positions agree to 10 µm: the fixture's numbers went through Revolve2's URDF text (rounded
/// decimals), and the rounding accumulates along deep chains (1.4 µm seen on the salamander).
const TOL: f64 = 1e-5;

#[test]
fn module_tree_grid_and_geometry_match_revolve2() {
    let mut worst = 0.0f64;
    let mut checked_boxes = 0;
    let mut checked_joints = 0;
    for name in fixture_names() {
        let (body, fx) = load(&name);
        let geometry = ModuleGeometry::of(&body);
        let paths = fixture_paths(&fx);
        let index: HashMap<&str, usize> = body
            .modules()
            .iter()
            .enumerate()
            .map(|(i, m)| (m.path.as_str(), i))
            .collect();
        let modules = fx["modules"].as_array().unwrap();
        assert_eq!(modules.len(), body.modules().len(), "{name}: module count");
        for m in modules {
            let path = &paths[&m["id"].as_u64().unwrap()];
            let i = index[path.as_str()];
            let ours = &body.modules()[i];
            let kind = match m["type"].as_str().unwrap() {
                "Core" => ModuleKind::Core,
                "Brick" => ModuleKind::Brick,
                "ActiveHinge" => ModuleKind::Hinge,
                t => panic!("{t}"),
            };
            assert_eq!(ours.kind, kind, "{name} {path}");
            let cell = vec3(&m["grid_position"]).map(|v| v as i32);
            assert_eq!(ours.cell, cell, "{name} {path}: grid cell");
            let boxes: Vec<_> = geometry.boxes.iter().filter(|b| b.module == i).collect();
            let geoms = m["geoms"].as_array().unwrap();
            assert_eq!(boxes.len(), geoms.len(), "{name} {path}: boxes");
            for (b, g) in boxes.iter().zip(geoms) {
                let center = vec3(&g["center_core_frame"]);
                worst = (0..3)
                    .map(|k| (b.center[k] - center[k]).abs())
                    .fold(worst, f64::max);
                assert!(
                    close(b.center, center, TOL),
                    "{name} {path}: centre {:?} vs {center:?}",
                    b.center
                );
                let q = [0, 1, 2, 3].map(|k| g["quat_wxyz_core_frame"][k].as_f64().unwrap());
                let e = extents(q, vec3(&g["half_size"]));
                assert!(
                    close(b.aabb_half_extents(), e, 1e-6),
                    "{name} {path}: extents {:?} vs {e:?}",
                    b.aabb_half_extents()
                );
                assert!(
                    (b.mass - g["mass"].as_f64().unwrap()).abs() < 1e-9,
                    "{name} {path}: mass"
                );
                checked_boxes += 1;
            }
            if kind == ModuleKind::Hinge {
                let h = &geometry.hinges[ours.hinge_index.unwrap()];
                let anchor = vec3(&m["joint_anchor_core_frame"]);
                let axis = vec3(&m["joint_axis_core_frame"]);
                assert!(
                    close(h.anchor, anchor, TOL),
                    "{name} {path}: anchor {:?} vs {anchor:?}",
                    h.anchor
                );
                assert!(
                    close(h.axis, axis, 1e-9),
                    "{name} {path}: axis {:?} vs {axis:?}",
                    h.axis
                );
                checked_joints += 1;
            }
        }
        // The start height: the lowest box touches the ground. (The fixture's `total_mass` holds
        // 0.2421 kg more than the robot's boxes for every robot: MuJoCo scene mass, not robot.)
        let z0 = fx["mujoco_model"]["core_start_height_z"].as_f64().unwrap();
        assert!(
            (-geometry.min_z() - z0).abs() < 1e-6,
            "{name}: start height {} vs {z0}",
            -geometry.min_z()
        );
    }
    println!(
        "checked {checked_boxes} boxes and {checked_joints} joints; largest centre deviation {worst:.2e} m"
    );
    assert!(checked_boxes > 300 && checked_joints > 100);
}

#[test]
fn cpg_neighbours_follow_a_true_distance_rule() {
    // Revolve2 records the pairs at tree distance <= 2 for the gecko; on it our grid rule agrees
    // (Revolve2's own rule, ancestor-only, finds 3 of these 7).
    let (body, fx) = load("gecko");
    let cpg_to_ours = cpg_index_to_hinge(&body, &fx);
    let mut expected: Vec<(usize, usize)> = fx["cpg"]["pairs_true_tree_distance_le_2"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let (a, b) = (
                cpg_to_ours[&(p[0].as_u64().unwrap() as usize)],
                cpg_to_ours[&(p[1].as_u64().unwrap() as usize)],
            );
            (a.min(b), a.max(b))
        })
        .collect();
    expected.sort();
    assert_eq!(body.hinge_neighbours(), expected);
}

#[test]
fn yaml_round_trip_keeps_the_body() {
    for name in fixture_names() {
        let (body, _) = load(&name);
        let again = Body::from_yaml(&body.to_yaml()).unwrap();
        assert_eq!(again, body, "{name}");
    }
}
