//! Morphology descriptors tell the standard shapes apart.

use robot::body::standard;
use robot::prelude::*;

mod common;
use common::*;

#[test]
fn gecko_descriptors_by_hand() {
    // Cells: core (0,0,0); left arm (0,1),(0,2); right arm (0,-1),(0,-2); spine (-1..-4, 0);
    // rear legs (-4,±1),(-4,±2). x spans -4..0 (5), y -2..2 (5), z 0 (1).
    let d = Descriptors::of(&standard::gecko());
    assert_eq!((d.modules, d.bricks, d.hinges), (13, 6, 6));
    assert_eq!(d.extent, [5, 5, 1]);
    assert_eq!(d.proportion, 1.0);
    assert_eq!(d.core_arms, 3);
    assert_eq!(d.limbs, 4);
    assert_eq!(d.max_depth, 6);
    // Mirror y -> -y maps every non-core cell onto an occupied one.
    assert_eq!(d.symmetry, 1.0);
    // One module (the rear brick) of 12 has two children.
    assert!((d.branching - 1.0 / 12.0).abs() < 1e-15);
    assert!((d.coverage - 13.0 / 25.0).abs() < 1e-15);
}

#[test]
fn classes_of_the_standard_robots() {
    let snake = Descriptors::of(&load_body("snake"));
    assert_eq!(snake.class(), MorphologyClass::Snake, "{snake:?}");
    assert_eq!(
        Descriptors::of(&standard::snake(20)).class(),
        MorphologyClass::Snake
    );
    let spider = Descriptors::of(&load_body("spider"));
    assert_eq!(spider.class(), MorphologyClass::Beyblade, "{spider:?}");
    assert_eq!(
        Descriptors::of(&standard::gecko()).class(),
        MorphologyClass::Other
    );
    assert_eq!(
        Descriptors::of(&Body::from_yaml("core: {}").unwrap()).class(),
        MorphologyClass::CoreOnly
    );
    let mut counts = std::collections::BTreeMap::new();
    for e in std::fs::read_dir(format!("{}/../params/bodies", env!("CARGO_MANIFEST_DIR"))).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_stem().unwrap().to_string_lossy().to_string();
        let class = Descriptors::of(&load_body(&name)).class();
        println!("{name:12} {class:?}");
        *counts.entry(format!("{class:?}")).or_insert(0) += 1;
    }
    println!("{counts:?}");
}
