//! Helpers shared by the integration tests: fixtures, standard bodies, seeded brains.
#![allow(dead_code)]

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::prelude::*;
use serde_json::Value;
use std::collections::HashMap;
use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A Revolve2 fixture, e.g. `v1_gecko`.
pub fn fixture(name: &str) -> Value {
    let path = root().join(format!("robot/tests/fixtures/revolve2/{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

/// A body from `params/bodies/`.
pub fn load_body(name: &str) -> Body {
    let text = std::fs::read_to_string(root().join(format!("params/bodies/{name}.yaml"))).unwrap();
    Body::from_yaml(&text).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A seeded random number generator.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// One random (seeded) gait brain, always active.
pub fn gait(body: &Body, seed: u64) -> MultiBrain {
    let weights = CpgWeights::random(body, &mut rng(seed), 1.0);
    MultiBrain::single(
        "gait",
        Brain {
            weights,
            steering: None,
        },
    )
}

/// Fixture module id -> our module path (`core.left.attachment`...).
pub fn fixture_paths(fx: &Value) -> HashMap<u64, String> {
    let mut paths = HashMap::new();
    for m in fx["modules"].as_array().unwrap() {
        let id = m["id"].as_u64().unwrap();
        let path = match m["parent"].as_u64() {
            None => "core".to_string(),
            Some(p) => format!(
                "{}.{}",
                paths[&p],
                m["parent_slot_name"].as_str().unwrap().to_lowercase()
            ),
        };
        paths.insert(id, path);
    }
    paths
}

/// Revolve2's CPG index -> our hinge index, through module paths.
pub fn cpg_index_to_hinge(body: &Body, fx: &Value) -> HashMap<usize, usize> {
    let paths = fixture_paths(fx);
    let mut map = HashMap::new();
    for m in fx["modules"].as_array().unwrap() {
        if let Some(c) = m["cpg_index"].as_u64() {
            let path = &paths[&m["id"].as_u64().unwrap()];
            let module = body.modules().iter().find(|x| &x.path == path).unwrap();
            map.insert(c as usize, module.hinge_index.unwrap());
        }
    }
    map
}
