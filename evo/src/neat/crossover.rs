//! NEAT crossover by aligned innovation numbers.

use super::genome::Genome;
use rand::RngExt;

impl Genome {
    /// The child of `self` (the primary parent, the tournament's first winner) and `other`.
    ///
    /// Matching genes (same innovation number, or same node id) come from either parent with
    /// equal probability, each gene whole (weight and enabled flag together); disjoint and excess
    /// genes come from the primary parent only, as NEAT does with the fitter parent (in a
    /// multi-objective run there is no single fitter one, so the primary parent takes that role).
    /// The child therefore has exactly the primary parent's topology, which keeps it valid, and
    /// the crossover of a genome with itself is that genome.
    ///
    /// # Panics
    /// When the parents have different numbers of inputs or outputs (genomes of different kinds).
    pub fn crossover(&self, other: &Genome, rng: &mut impl RngExt) -> Genome {
        assert!(
            self.inputs() == other.inputs() && self.outputs() == other.outputs(),
            "crossover of genomes of different shapes"
        );
        let mut child = self.clone();
        for c in child.connections_mut() {
            if let Some(o) = other.connection(c.innovation)
                && rng.random_bool(0.5)
            {
                *c = *o;
            }
        }
        for n in child.nodes_mut() {
            if let Some(o) = other.node(n.id)
                && rng.random_bool(0.5)
            {
                *n = *o;
            }
        }
        debug_assert!(child.validate().is_ok());
        child
    }
}
