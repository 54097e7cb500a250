//! Body and brain encodings: hand-built CPPNs give the bodies and weights worked by hand,
//! random genomes give valid bodies, and CPPN evaluation equals MultiNEAT's on Revolve2's genomes.

use evo::neat::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use robot::body::standard::gecko;
use robot::prelude::*;
use serde_json::Value;
use std::collections::{BTreeMap, HashSet};
use trainer::encoding::*;

fn node(id: u32, kind: NodeKind, activation: Activation, slope: f64) -> NodeGene {
    NodeGene {
        id,
        kind,
        activation,
        slope,
    }
}

fn link(innovation: u32, from: u32, to: u32, weight: f64) -> ConnectionGene {
    ConnectionGene {
        innovation,
        from,
        to,
        weight,
        enabled: true,
    }
}

/// Inputs and outputs (linear unless given) of a hand-built genome.
fn io_nodes(inputs: u32, outputs: u32, output: Activation) -> Vec<NodeGene> {
    let mut v: Vec<NodeGene> = (0..inputs)
        .map(|i| node(i, NodeKind::Input, Activation::Linear, 1.0))
        .collect();
    v.extend((0..outputs).map(|o| node(inputs + o, NodeKind::Output, output, 3.025)));
    v
}

fn fixture(name: &str) -> Value {
    let path = format!(
        "{}/tests/fixtures/revolve2/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    serde_json::from_str(&std::fs::read_to_string(&path).expect(&path)).unwrap()
}

fn cells(body: &Body) -> Vec<[i32; 3]> {
    body.hinges().iter().map(|&m| body.modules()[m].cell).collect()
}

#[test]
fn cppn_evaluation_equals_multineat_on_revolve2_brain_genomes() {
    // Revolve2's random brain CPPNs before any mutation (7 inputs [1, cell a, cell b], one
    // SIGNED_SINE output with A = 3.025), with the weights MultiNEAT computed for the gecko
    // (v1 and v2 grids). Later items of the fixture have hidden nodes whose ids the dump
    // does not keep apart from the inputs', so only these two are used.
    let fx = fixture("cppn_brain");
    let mut checked = 0;
    for item in fx["items"].as_array().unwrap() {
        if !item["seed_note"].as_str().unwrap().contains("+ 0 mutate") {
            continue;
        }
        let g = &item["genome"];
        let links: Vec<ConnectionGene> = g["links"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
            .map(|(k, l)| {
                let from = l["from"].as_u64().unwrap() as u32 - 1; // MultiNEAT ids start at 1
                link(k as u32, from, 7, l["weight"].as_f64().unwrap())
            })
            .collect();
        let genome = Genome::from_parts(7, 1, io_nodes(7, 1, Activation::Sine), links).unwrap();
        let mut cppn = Cppn::new(&genome);
        let cell = |i: usize| -> Vec<f64> {
            item["hinge_grid_positions"][i]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect()
        };
        let mut query = |a: usize, b: usize| {
            let input: Vec<f64> = [vec![1.0], cell(a), cell(b)].concat();
            cppn.eval(&input)[0]
        };
        for (i, want) in item["internal_weights"].as_array().unwrap().iter().enumerate() {
            assert_eq!(query(i, i), want.as_f64().unwrap(), "internal weight {i}");
            checked += 1;
        }
        let pairs = item["pairs_revolve2_order"].as_array().unwrap();
        for (p, want) in pairs
            .iter()
            .zip(item["external_weights_in_pair_order"].as_array().unwrap())
        {
            let (a, b) = (p[0].as_u64().unwrap() as usize, p[1].as_u64().unwrap() as usize);
            assert_eq!(query(a, b), want.as_f64().unwrap(), "external weight {a}-{b}");
            checked += 1;
        }
    }
    assert_eq!(checked, 18);
}

/// The hand-built brain CPPN of `hyperneat_weights_on_the_gecko_as_worked_by_hand`:
/// `w = 0.5 step(sx - tx) + 0.25 flag + 0.1 + 0.05 ty` (linear output).
fn hand_built_brain() -> Genome {
    // Inputs: 0 bias, 1 sx, 2 sy, 3 sz, 4 tx, 5 ty, 6 tz, 7 flag; output 8; hidden 9.
    let mut nodes = io_nodes(8, 1, Activation::Linear);
    nodes.push(node(9, NodeKind::Hidden, Activation::Step, 1.0));
    let links = vec![
        link(0, 0, 8, 0.1),
        link(1, 5, 8, 0.05),
        link(2, 7, 8, 0.25),
        link(3, 1, 9, 1.0),
        link(4, 4, 9, -1.0),
        link(5, 9, 8, 0.5),
    ];
    Genome::from_parts(8, 1, nodes, links).unwrap()
}

#[test]
fn hyperneat_weights_on_the_gecko_as_worked_by_hand() {
    let body = gecko();
    // Hinge cells, depth-first: core.left, the back chain (two hinges, then the hind legs
    // left and right of the rotated brick), core.right.
    let want_cells = [
        [0, 1, 0],
        [-1, 0, 0],
        [-3, 0, 0],
        [-4, -1, 0],
        [-4, 1, 0],
        [0, -1, 0],
    ];
    assert_eq!(cells(&body), want_cells);
    assert_eq!(
        body.hinge_neighbours(),
        [(0, 1), (0, 5), (1, 2), (1, 5), (2, 3), (2, 4), (3, 4)]
    );

    let enc = BrainEncoding::default(); // weight scale 1, output scale 2
    let w = enc.develop(&hand_built_brain(), &body);
    // Same hinge as source and target: step(0) = -1, so w = -0.5 + 0.25 flag + 0.1 + 0.05 ty.
    // (w_yx: flag 1; w_xy: flag -1; w_out: flag 0, times the output scale 2.)
    let by_hand = [
        (-0.10, -0.60, -0.70), // ty = 1
        (-0.15, -0.65, -0.80), // ty = 0
        (-0.15, -0.65, -0.80), // ty = 0
        (-0.20, -0.70, -0.90), // ty = -1
        (-0.10, -0.60, -0.70), // ty = 1
        (-0.20, -0.70, -0.90), // ty = -1
    ];
    for (i, (o, &(yx, xy, out))) in w.oscillators.iter().zip(&by_hand).enumerate() {
        assert!((o.w_yx - yx).abs() < 1e-12, "hinge {i} w_yx {}", o.w_yx);
        assert!((o.w_xy - xy).abs() < 1e-12, "hinge {i} w_xy {}", o.w_xy);
        assert!((o.w_out - out).abs() < 1e-12, "hinge {i} w_out {}", o.w_out);
        assert_eq!((o.bias_x, o.bias_y), (0.0, 0.0));
    }
    // Couplings x_from -> x_to (flag 1): 0.5 step(sx - tx) + 0.35 + 0.05 ty.
    let by_hand = [
        (0, 1, 0.85),  // sx 0 > tx -1; ty 0
        (1, 0, -0.10), // -0.5 + 0.35 + 0.05
        (0, 5, -0.20), // sx = tx; ty -1
        (5, 0, -0.10),
        (1, 2, 0.85),
        (2, 1, -0.15),
        (1, 5, -0.20),
        (5, 1, 0.85),
        (2, 3, 0.80),
        (3, 2, -0.15),
        (2, 4, 0.90),
        (4, 2, -0.15),
        (3, 4, -0.10), // sx = tx = -4; ty 1
        (4, 3, -0.20),
    ];
    assert_eq!(w.couplings.len(), by_hand.len());
    for (c, &(from, to, weight)) in w.couplings.iter().zip(&by_hand) {
        assert_eq!((c.from, c.to), (from, to));
        assert!((c.weight - weight).abs() < 1e-12, "{from}->{to}: {}", c.weight);
    }
    w.validate(&body).unwrap();
}

#[test]
fn one_brain_genome_gives_consistent_weights_on_different_bodies() {
    let mut tracker = InnovationTracker::new(BRAIN_INPUTS, BRAIN_OUTPUTS);
    let params = NeatParams {
        add_node: 0.3,
        ..NeatParams::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut genome = Genome::random(&mut tracker, &params, BRAIN_OUTPUT_ACTIVATION, &mut rng);
    for _ in 0..30 {
        genome.mutate(&mut tracker, &params, &mut rng);
    }
    let enc = BrainEncoding::default();
    let full = gecko();
    // The gecko without its right front leg: hinges 0..=4 keep their cells.
    let mut spec = full.to_spec();
    spec.right = None;
    let three_legs = Body::from_spec(&spec).unwrap();
    let (a, b) = (enc.develop(&genome, &full), enc.develop(&genome, &three_legs));
    assert_eq!((a.oscillators.len(), b.oscillators.len()), (6, 5));
    assert_eq!(&a.oscillators[..5], &b.oscillators[..]);
    let coupling =
        |w: &CpgWeights, f: usize, t: usize| w.couplings.iter().find(|c| (c.from, c.to) == (f, t)).copied();
    for c in &b.couplings {
        assert_eq!(coupling(&a, c.from, c.to), Some(*c));
    }
    assert_eq!(
        a.couplings.len(),
        b.couplings.len() + 4,
        "the leg's two pairs, both ways"
    );
    // Different hinges do get different weights (the genome is not constant).
    let distinct: HashSet<u64> = a.oscillators.iter().map(|o| o.w_yx.to_bits()).collect();
    assert!(distinct.len() > 1, "{:?}", a.oscillators);
    a.validate(&full).unwrap();
    b.validate(&three_legs).unwrap();
}

#[test]
fn a_hand_built_body_cppn_grows_the_body_worked_by_hand() {
    // Inputs 0 bias, 1 x, 2 y, 3 z, 4 chain; outputs 5 empty, 6 brick, 7 hinge, 8 rot0, 9 rot1;
    // hidden 10 = gauss(y), 11 = gauss(z) (slope 3: 1 at 0, -0.90 at +-1).
    //   empty = 0.5, brick = -1, hinge = x + 2 gy + 2 gz - 4, rot0 = 0, rot1 = chain - 2.5
    // Along the core's front (y = z = 0): hinge = x > 0.5 from x = 1 on. At the core's
    // left and right (0, +-1, 0): 2 (-0.90) + 2 - 4 = -3.8; at its back (-1, 0, 0): -1; both
    // lose to empty. Rotation 1 from chain length 3.
    let mut nodes = io_nodes(5, 5, Activation::Linear);
    nodes.push(node(10, NodeKind::Hidden, Activation::Gauss, 3.0));
    nodes.push(node(11, NodeKind::Hidden, Activation::Gauss, 3.0));
    let links = vec![
        link(0, 0, 5, 0.5),
        link(1, 0, 6, -1.0),
        link(2, 1, 7, 1.0),
        link(3, 10, 7, 2.0),
        link(4, 11, 7, 2.0),
        link(5, 0, 7, -4.0),
        link(6, 4, 9, 1.0),
        link(7, 0, 9, -2.5),
        link(8, 2, 10, 1.0),
        link(9, 3, 11, 1.0),
    ];
    let genome = Genome::from_parts(5, 5, nodes, links).unwrap();
    let body = BodyEncoding { max_modules: 5 }.develop(&genome);
    let want = Body::from_yaml(
        "core:
           front:
             type: hinge
             attachment:
               type: hinge
               attachment:
                 type: hinge
                 rotation: 1
                 attachment:
                   type: hinge
                   rotation: 1
        ",
    )
    .unwrap();
    assert_eq!(body, want, "{}", body.to_yaml());
    // The chain only stops at the bound: with 100 modules it is 99 hinges straight ahead
    // (hinges have no side slots; the core's left, back and right stay empty).
    let long = BodyEncoding { max_modules: 100 }.develop(&genome);
    assert_eq!(long.modules().len(), 100);
    for (i, m) in long.modules().iter().enumerate() {
        assert_eq!(m.cell, [i as i32, 0, 0]);
        assert_eq!(m.rotation, u8::from(i >= 3));
    }
}

#[test]
fn random_body_genomes_grow_valid_bodies() {
    let mut report = String::new();
    for (mutations, samples) in [(5, 3000), (50, 1000)] {
        let params = NeatParams {
            initial_mutations: mutations,
            ..NeatParams::default()
        };
        let enc = BodyEncoding::default();
        let mut tracker = InnovationTracker::new(BODY_INPUTS, BODY_OUTPUTS);
        let mut rng = ChaCha8Rng::seed_from_u64(mutations as u64);
        let (mut modules, mut hinges, mut classes) = (BTreeMap::new(), BTreeMap::new(), BTreeMap::new());
        for _ in 0..samples {
            let genome = Genome::random(&mut tracker, &params, BODY_OUTPUT_ACTIVATION, &mut rng);
            let body = enc.develop(&genome);
            let n = body.modules().len();
            assert!((1..=enc.max_modules).contains(&n));
            let cells: HashSet<[i32; 3]> = body.modules().iter().map(|m| m.cell).collect();
            assert_eq!(cells.len(), n, "two modules share a cell");
            // Every child sits one cell from its parent.
            for m in body.modules() {
                if let Some((p, _)) = m.parent {
                    let d: i32 = (0..3)
                        .map(|k| (m.cell[k] - body.modules()[p].cell[k]).abs())
                        .sum();
                    assert_eq!(d, 1);
                }
            }
            assert_eq!(Body::from_yaml(&body.to_yaml()).unwrap(), body);
            assert_eq!(enc.develop(&genome), body, "development is deterministic");
            *modules.entry(n).or_insert(0) += 1;
            *hinges.entry(body.hinge_count()).or_insert(0) += 1;
            *classes
                .entry(format!("{:?}", Descriptors::of(&body).class()))
                .or_insert(0) += 1;
        }
        let mean = modules.iter().map(|(n, c)| n * c).sum::<usize>() as f64 / samples as f64;
        report += &format!(
            "{samples} random body genomes ({mutations} mutations): mean {mean:.2} modules\n  modules {modules:?}\n  hinges  {hinges:?}\n  classes {classes:?}\n"
        );
        // Random genomes are not all one thing: several sizes occur.
        assert!(modules.len() >= 3, "{modules:?}");
    }
    println!("{report}");
}
