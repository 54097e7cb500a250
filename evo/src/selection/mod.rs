//! Selection operators, apart from any algorithm (pymoo's habit). Every objective is
//! maximised; any number of objectives works (the paper's extension to N tasks).

mod nsga2;
mod tournament;

pub use nsga2::{Ranking, crowding_distance, dominates, non_dominated_fronts, nsga2_survivors};
pub use tournament::{binary_tournament, tournament, tournament_survivors};
