//! NEAT genomes: validity under every operator, crossover, exact storage, hand-worked CPPNs.

use evo::neat::*;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Parameters with all the probability on one operator (or the defaults for `None`).
fn only(op: Option<Mutation>) -> NeatParams {
    let mut p = NeatParams::default();
    if let Some(op) = op {
        p.add_connection = 0.0;
        p.add_node = 0.0;
        p.weights = 0.0;
        p.remove_connection = 0.0;
        p.activation = 0.0;
        match op {
            Mutation::AddConnection => p.add_connection = 1.0,
            Mutation::AddNode => p.add_node = 1.0,
            Mutation::Weights => p.weights = 1.0,
            Mutation::RemoveConnection => p.remove_connection = 1.0,
            Mutation::Activation => p.activation = 1.0,
        }
    }
    p
}

/// A genome grown with a mix of structural operators, so that it has hidden nodes.
fn grown(tracker: &mut InnovationTracker, seed: u64, steps: usize) -> Genome {
    let params = NeatParams {
        add_node: 0.3,
        add_connection: 0.3,
        ..NeatParams::default()
    };
    let mut r = rng(seed);
    let mut g = Genome::random(tracker, &params, Activation::Sine, &mut r);
    for _ in 0..steps {
        g.mutate(tracker, &params, &mut r);
    }
    g
}

const OPERATORS: [Option<Mutation>; 6] = [
    None,
    Some(Mutation::AddConnection),
    Some(Mutation::AddNode),
    Some(Mutation::Weights),
    Some(Mutation::RemoveConnection),
    Some(Mutation::Activation),
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Every operator, applied many times from varied genomes, keeps the genome valid: nodes
    /// exist for every connection, no cycle, no gene into an input, weights within bounds.
    #[test]
    fn every_mutation_keeps_the_genome_valid(seed in any::<u64>(), steps in 1usize..60, op in 0usize..6) {
        let mut tracker = InnovationTracker::new(5, 5);
        let mut g = grown(&mut tracker, seed, 20);
        let params = only(OPERATORS[op]);
        let mut r = rng(seed ^ 0xabcdef);
        for _ in 0..steps {
            let applied = g.mutate(&mut tracker, &params, &mut r);
            if let (Some(want), Some(got)) = (OPERATORS[op], applied) {
                prop_assert_eq!(want, got);
            }
            prop_assert!(g.validate().is_ok(), "{:?}", g.validate());
            prop_assert!(g.connections().iter().all(|c| c.weight.abs() <= params.max_weight));
            // Feed-forward: no connection leads back to its own source.
            for c in g.connections() {
                prop_assert!(!g.reaches(c.to, c.from));
            }
        }
    }

    /// Crossover of a genome with itself gives that genome; crossover of relatives gives a valid
    /// child whose every gene is one of a parent's, with the primary parent's topology.
    #[test]
    fn crossover_aligns_innovations(seed in any::<u64>(), steps in 0usize..40) {
        let mut tracker = InnovationTracker::new(8, 1);
        let a = grown(&mut tracker, seed, steps);
        let b = grown(&mut tracker, seed.wrapping_add(1), steps);
        let mut r = rng(seed);
        prop_assert_eq!(&a.crossover(&a, &mut r), &a);
        let child = a.crossover(&b, &mut r);
        prop_assert!(child.validate().is_ok());
        let innovations = |g: &Genome| g.connections().iter().map(|c| c.innovation).collect::<Vec<_>>();
        prop_assert_eq!(innovations(&child), innovations(&a));
        for c in child.connections() {
            prop_assert!(Some(c) == a.connection(c.innovation) || Some(c) == b.connection(c.innovation));
        }
        for n in child.nodes() {
            prop_assert!(Some(n) == a.node(n.id) || Some(n) == b.node(n.id));
        }
    }

    /// Genomes and the tracker read back from JSON bit for bit.
    #[test]
    fn genomes_store_exactly(seed in any::<u64>(), steps in 0usize..40) {
        let mut tracker = InnovationTracker::new(5, 5);
        let g = grown(&mut tracker, seed, steps);
        let text = serde_json::to_string(&g).unwrap();
        let back: Genome = serde_json::from_str(&text).unwrap();
        prop_assert_eq!(&back, &g);
        for (x, y) in back.connections().iter().zip(g.connections()) {
            prop_assert_eq!(x.weight.to_bits(), y.weight.to_bits());
        }
        let t: InnovationTracker = serde_json::from_str(&serde_json::to_string(&tracker).unwrap()).unwrap();
        prop_assert_eq!(t, tracker);
    }
}

#[test]
fn each_operator_does_what_it_says() {
    let mut tracker = InnovationTracker::new(2, 1);
    let mut r = rng(7);
    let mut g = Genome::initial(&mut tracker, Activation::Tanh, 3.025);
    assert_eq!(g.connections().len(), 2);
    assert_eq!(g.connections()[0].innovation, 0);

    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::Weights)), &mut r),
        Some(Mutation::Weights)
    );
    assert!(
        g.connections()
            .iter()
            .all(|c| c.weight != 0.0 && c.weight.abs() <= 1.0)
    );

    // No hidden node yet: changing an activation cannot apply; nor can adding a connection
    // (inputs already reach the only output).
    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::Activation)), &mut r),
        None
    );
    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::AddConnection)), &mut r),
        None
    );

    let before = g.clone();
    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::AddNode)), &mut r),
        Some(Mutation::AddNode)
    );
    assert_eq!(g.nodes().len(), 4);
    let split = before
        .connections()
        .iter()
        .find(|c| !g.connection(c.innovation).unwrap().enabled)
        .unwrap();
    let hidden = g.nodes()[3];
    assert_eq!((hidden.id, hidden.kind), (3, NodeKind::Hidden));
    let into = g.connections().iter().find(|c| c.to == 3).unwrap();
    let out = g.connections().iter().find(|c| c.from == 3).unwrap();
    assert_eq!((into.from, into.weight), (split.from, 1.0));
    assert_eq!((out.to, out.weight), (split.to, split.weight));

    // The other input can now feed the hidden node.
    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::AddConnection)), &mut r),
        Some(Mutation::AddConnection)
    );
    assert_eq!(g.connections().len(), 5);

    let was = g.nodes()[3].activation;
    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::Activation)), &mut r),
        Some(Mutation::Activation)
    );
    assert_ne!(g.nodes()[3].activation, was);

    for _ in 0..5 {
        g.mutate(&mut tracker, &only(Some(Mutation::RemoveConnection)), &mut r);
    }
    assert!(g.connections().is_empty());
    assert_eq!(g.nodes().len(), 3, "the hidden node goes with its last gene");
    assert_eq!(
        g.mutate(&mut tracker, &only(Some(Mutation::RemoveConnection)), &mut r),
        None
    );
}

#[test]
fn the_same_split_makes_the_same_node_in_every_genome() {
    let mut tracker = InnovationTracker::new(2, 1);
    let mut a = Genome::initial(&mut tracker, Activation::Tanh, 3.0);
    let mut b = a.clone();
    let p = only(Some(Mutation::AddNode));
    // Both genomes have two connections; try seeds until both split connection 0.
    let mut seeds = (0..).filter(|&s| {
        let mut g = a.clone();
        g.mutate(&mut tracker.clone(), &p, &mut rng(s));
        !g.connection(0).unwrap().enabled
    });
    let (s1, s2) = (seeds.next().unwrap(), seeds.next().unwrap());
    a.mutate(&mut tracker, &p, &mut rng(s1));
    b.mutate(&mut tracker, &p, &mut rng(s2));
    assert_eq!(a.nodes()[3].id, b.nodes()[3].id);
    let innovations = |g: &Genome| g.connections().iter().map(|c| c.innovation).collect::<Vec<_>>();
    assert_eq!(innovations(&a), innovations(&b));
    assert_eq!(tracker.node_count(), 4);
}

#[test]
fn validation_names_the_broken_rule() {
    let node = |id, kind, activation| NodeGene {
        id,
        kind,
        activation,
        slope: 1.0,
    };
    let link = |innovation, from, to| ConnectionGene {
        innovation,
        from,
        to,
        weight: 0.5,
        enabled: true,
    };
    let nodes = vec![
        node(0, NodeKind::Input, Activation::Linear),
        node(1, NodeKind::Output, Activation::Linear),
        node(2, NodeKind::Hidden, Activation::Tanh),
        node(3, NodeKind::Hidden, Activation::Tanh),
    ];
    let ok = vec![link(0, 0, 2), link(1, 2, 3), link(2, 3, 1)];
    assert!(Genome::from_parts(1, 1, nodes.clone(), ok.clone()).is_ok());
    let cases = [
        (vec![link(0, 0, 2), link(1, 2, 3), link(2, 3, 2)], "cycle"),
        (vec![link(0, 0, 9)], "does not exist"),
        (vec![link(0, 2, 0)], "Input"),
        (vec![link(0, 1, 2)], "Output"),
        (vec![link(0, 0, 2), link(1, 0, 2)], "two genes"),
        (vec![link(0, 0, 2), link(0, 2, 1)], "repeated"),
    ];
    for (links, want) in cases {
        let e = Genome::from_parts(1, 1, nodes.clone(), links)
            .unwrap_err()
            .to_string();
        assert!(e.contains(want), "{e} should say {want}");
    }
    let mut nan = ok.clone();
    nan[1].weight = f64::NAN;
    assert!(
        Genome::from_parts(1, 1, nodes.clone(), nan)
            .unwrap_err()
            .to_string()
            .contains("weight NaN")
    );
    // Stored genomes are checked on load.
    let text = serde_json::to_string(&Genome::from_parts(1, 1, nodes, ok).unwrap()).unwrap();
    let broken = text.replace(r#""from":3,"to":1"#, r#""from":3,"to":2"#);
    assert_ne!(broken, text);
    let e = serde_json::from_str::<Genome>(&broken).unwrap_err().to_string();
    assert!(e.contains("cycle"), "{e}");
}

#[test]
fn a_hand_built_cppn_evaluates_as_worked_by_hand() {
    // out = sine(slope 2) of 0.5 * tanh(slope 1)(1.5 a - b) + 0.25 * bias, with a disabled
    // gene that must not count.
    let node = |id, kind, activation, slope| NodeGene {
        id,
        kind,
        activation,
        slope,
    };
    let link = |innovation, from, to, weight, enabled| ConnectionGene {
        innovation,
        from,
        to,
        weight,
        enabled,
    };
    let g = Genome::from_parts(
        3,
        1,
        vec![
            node(0, NodeKind::Input, Activation::Linear, 1.0),
            node(1, NodeKind::Input, Activation::Linear, 1.0),
            node(2, NodeKind::Input, Activation::Linear, 1.0),
            node(3, NodeKind::Output, Activation::Sine, 2.0),
            node(4, NodeKind::Hidden, Activation::Tanh, 1.0),
        ],
        vec![
            link(0, 1, 4, 1.5, true),
            link(1, 2, 4, -1.0, true),
            link(2, 4, 3, 0.5, true),
            link(3, 0, 3, 0.25, true),
            link(4, 1, 3, 100.0, false),
        ],
    )
    .unwrap();
    let mut cppn = Cppn::new(&g);
    for (a, b) in [(0.0f64, 0.0f64), (1.0, 0.5), (-2.0, 3.0)] {
        let want = (2.0 * (0.5 * (1.5 * a - b).tanh() + 0.25)).sin();
        let got = cppn.eval(&[1.0, a, b])[0];
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
    }
}
