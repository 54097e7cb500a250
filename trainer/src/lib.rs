//! Evolution for multibrain. So far: the selection operators (NSGA-II and tournaments).
//! NEAT genomes, CPPN encodings, phases and the CLI come with the rest of issues 3 and 4.

pub mod selection;
