//! Looking into a run: the Pareto front of phase 1, and the robot artifact.

use crate::error::{PickError, Result, TrainerError};
use crate::evaluate::robot_controller;
use crate::phase::PhaseName;
use crate::run::{body_of, finished};
use crate::store::RunStore;
use evo::selection::Ranking;
use robot::artifact::Artifact;
use robot::body::{Descriptors, MorphologyClass};
use serde::Serialize;
use std::path::Path;

/// One individual of the final phase-1 population.
#[derive(Debug, Clone, Serialize)]
pub struct FrontEntry {
    /// Individual id (pass it to `render --id` and `learn --pick`).
    pub id: u64,
    /// Generation it was born in.
    pub generation: u32,
    /// Rotation objective (rad).
    pub rotation: f64,
    /// Follow objective (m).
    pub follow: f64,
    /// Non-dominated front in the final population (0 = the Pareto front).
    pub rank: usize,
    /// False when its simulation was invalid.
    pub valid: bool,
    /// Automatic morphology class.
    pub class: MorphologyClass,
    /// The front's balanced choice (see [`balanced`]); at most one entry has it.
    pub balanced: bool,
    /// Morphology descriptors.
    pub descriptors: Descriptors,
}

/// Entries as `trainer front` prints them: a header and a line each (`*` marks the balanced
/// choice).
pub struct FrontTable<'a>(pub &'a [FrontEntry]);

impl std::fmt::Display for FrontTable<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "{:>6}  {:>4} {:>4} {:>10} {:>10} {:>7} {:>6} {:>6} {:>8}  class",
            "id", "rank", "gen", "rotation", "follow", "modules", "hinges", "bricks", "symmetry"
        )?;
        for e in self.0 {
            writeln!(
                f,
                "{:>6}{} {:>4} {:>4} {:>10.3} {:>10.3} {:>7} {:>6} {:>6} {:>8.2}  {}{}",
                e.id,
                if e.balanced { "*" } else { " " },
                e.rank,
                e.generation,
                e.rotation,
                e.follow,
                e.descriptors.modules,
                e.descriptors.hinges,
                e.descriptors.bricks,
                e.descriptors.symmetry,
                e.class,
                if e.valid { "" } else { " (invalid)" }
            )?;
        }
        Ok(())
    }
}

/// Phase 1's last stored generation; an error when it has stored none.
pub fn final_state(store: &RunStore) -> Result<crate::evolution::State> {
    store
        .load_state(&PhaseName::Evolve)?
        .ok_or_else(|| TrainerError::Store {
            path: store.path().display().to_string(),
            problem: "phase 1 has not stored a generation yet".into(),
        })
}

/// The final phase-1 population by rank (rank 0 is the Pareto front), best rotation first
/// within a rank.
pub fn population(store: &RunStore) -> Result<Vec<FrontEntry>> {
    let params = store.params()?;
    let state = final_state(store)?;
    let ranking = Ranking::of(&state.objectives());
    let mut out = Vec::new();
    for (k, ind) in state.population.iter().enumerate() {
        let genome = ind.body.as_ref().expect("phase-1 individuals have bodies");
        let d = Descriptors::of(&params.body.develop(genome));
        out.push(FrontEntry {
            id: ind.id,
            generation: ind.generation,
            rotation: ind.evaluation.objectives[0],
            follow: ind.evaluation.objectives[1],
            rank: ranking.rank[k],
            valid: ind.evaluation.valid,
            class: d.class(),
            balanced: false,
            descriptors: d,
        });
    }
    out.sort_by(|a, b| {
        a.rank
            .cmp(&b.rank)
            .then(b.rotation.total_cmp(&a.rotation))
            .then(a.id.cmp(&b.id))
    });
    if let Some(id) = balanced(&out) {
        for e in &mut out {
            e.balanced = e.id == id;
        }
    }
    Ok(out)
}

/// The balanced choice among the Pareto front (rank 0, valid, with hinges): the largest
/// product over objectives of value / front maximum (negative values count as 0; an objective
/// whose maximum is not positive is left out), lowest id on a tie. It prefers a body that does
/// both tasks fairly well over one that excels at one: the paper's reason to pick the beyblade.
pub fn balanced(entries: &[FrontEntry]) -> Option<u64> {
    let front: Vec<&FrontEntry> = entries
        .iter()
        .filter(|e| e.rank == 0 && e.valid && e.descriptors.hinges > 0)
        .collect();
    let max = |f: fn(&FrontEntry) -> f64| front.iter().map(|e| f(e)).fold(f64::NEG_INFINITY, f64::max);
    let (mr, mf) = (max(|e| e.rotation), max(|e| e.follow));
    let factor = |v: f64, m: f64| if m > 0.0 { (v / m).max(0.0) } else { 1.0 };
    front
        .iter()
        .map(|e| (factor(e.rotation, mr) * factor(e.follow, mf), e.id))
        .max_by(|a, b| a.0.total_cmp(&b.0).then(b.1.cmp(&a.1)))
        .map(|(_, id)| id)
}

/// The paper's pick (Sect. 4.1-4.2): snakes filtered out of the final population, then
/// [`balanced`] on the Pareto front of the rest. `population` is the whole final population
/// (see [`population`]). Unlike a pick among the front's non-snakes, it finds the
/// population's beyblades and others when the front holds only snakes (the paper-parameter
/// run's case). When the population holds only snakes it is the front's balanced choice.
/// The paper passed over the snake because it rotates about its long axis, and a robot that
/// searches by turning on the spot needs to turn about the vertical. The main job's pick.
pub fn balanced_non_snake(population: &[FrontEntry]) -> Option<u64> {
    let mut others: Vec<FrontEntry> = population
        .iter()
        .filter(|e| e.class != MorphologyClass::Snake && e.valid)
        .cloned()
        .collect();
    let objectives: Vec<Vec<f64>> = others.iter().map(|e| vec![e.rotation, e.follow]).collect();
    let ranking = Ranking::of(&objectives);
    for (e, rank) in others.iter_mut().zip(ranking.rank) {
        e.rank = rank;
    }
    balanced(&others).or_else(|| balanced(population))
}

/// Which phase-1 individual's body phase 2 learns on: `ID`, `balanced` ([`balanced`]) or
/// `non-snake` ([`balanced_non_snake`], the main job's and the sweep's pick).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pick {
    /// This individual.
    Id(u64),
    /// The front's balanced choice.
    Balanced,
    /// The balanced choice among the final population's non-snakes.
    NonSnake,
}

impl std::str::FromStr for Pick {
    type Err = String;

    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "balanced" => Ok(Pick::Balanced),
            "non-snake" => Ok(Pick::NonSnake),
            id => id
                .parse()
                .map(Pick::Id)
                .map_err(|_| format!("expected an individual id, `balanced` or `non-snake`, found `{id}`")),
        }
    }
}

impl std::fmt::Display for Pick {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Pick::Id(id) => write!(f, "{id}"),
            Pick::Balanced => f.write_str("balanced"),
            Pick::NonSnake => f.write_str("non-snake"),
        }
    }
}

impl Pick {
    /// The individual picked in the run of `store`, with its entry in the final population
    /// when the pick is a choice (`balanced`, `non-snake`).
    pub fn resolve(self, store: &RunStore) -> Result<(u64, Option<FrontEntry>)> {
        let choose = match self {
            Pick::Id(id) => return Ok((id, None)),
            Pick::Balanced => balanced,
            Pick::NonSnake => balanced_non_snake,
        };
        let entries = population(store)?;
        let id = choose(&entries).ok_or_else(|| TrainerError::Pick {
            dir: store.dir().display().to_string(),
            problem: PickError::NoneHinged,
        })?;
        let entry = entries
            .into_iter()
            .find(|e| e.id == id)
            .expect("picked from the population");
        Ok((id, Some(entry)))
    }

    /// A line on a chosen individual: `non-snake pick: individual 12 (beyblade, 4 hinges)`.
    pub fn describe(self, e: &FrontEntry) -> String {
        let remark = if self == Pick::NonSnake {
            non_snake_remark(e)
        } else {
            String::new()
        };
        format!(
            "{self} pick: individual {} ({}, {} hinges{remark})",
            e.id, e.class, e.descriptors.hinges
        )
    }
}

/// What the pick line says about a [`balanced_non_snake`] pick beyond its class: where it
/// stands when it is not a non-snake on the Pareto front.
pub fn non_snake_remark(pick: &FrontEntry) -> String {
    if pick.class == MorphologyClass::Snake {
        ": the population holds only snakes".into()
    } else if pick.rank > 0 {
        format!(
            ", rank {} in the population: the non-snakes' balanced choice",
            pick.rank
        )
    } else {
        String::new()
    }
}

/// The robot artifact of a finished phase 2: the body of `pick` (the only pick when `None`),
/// the best brain phase 2 ever evaluated for each task, the default Fig. 3 tree, and provenance.
pub fn export(store: &RunStore, dir: &Path, pick: Option<u64>) -> Result<Artifact> {
    let params = store.params()?;
    let picks = store.learn_picks()?;
    let pick_err = |problem| TrainerError::Pick {
        dir: dir.display().to_string(),
        problem,
    };
    let pick = match (pick, picks.as_slice()) {
        (Some(p), _) if picks.contains(&p) => p,
        (Some(p), _) => return Err(pick_err(PickError::NeverLearned(p))),
        (None, [p]) => *p,
        (None, []) => return Err(pick_err(PickError::NotLearned)),
        (None, several) => return Err(pick_err(PickError::Several(several.to_vec()))),
    };
    let body = body_of(store, &params, pick)?;
    let mut weights = Vec::new();
    let mut learned = serde_yaml::Mapping::new();
    for task in &params.learn.tasks {
        let phase = PhaseName::Learn {
            pick,
            task: task.clone(),
        };
        if !finished(store, &phase, params.learn.generations)? {
            return Err(pick_err(PickError::Unfinished(phase)));
        }
        // The best brain phase 2 ever evaluated, not the final population's best: its
        // tournament survivors are not elitist, and evaluations are deterministic.
        let best = store
            .best_ever(&phase)?
            .expect("finished phases have individuals");
        weights.push((task.clone(), params.brain.develop(&best.brain, &body)));
        learned.insert(
            task.name().into(),
            serde_yaml::to_value(serde_json::json!({
                "individual": best.id,
                "generation": best.generation,
                "fitness": best.evaluation.objectives[0],
            }))
            .expect("plain values convert"),
        );
    }
    let paper = weights.len() == 2;
    let controller = robot_controller(weights, &params);
    let phase1 = store.individual(pick)?;
    let provenance = serde_json::json!({
        "tool": format!("multibrain trainer {}", env!("CARGO_PKG_VERSION")),
        "run": dir.display().to_string(),
        "seed": params.seed,
        "body_individual": pick,
        "body_phase1_objectives": { "rotation": phase1.evaluation.objectives[0], "follow": phase1.evaluation.objectives[1] },
        "evolve_generations": params.evolve.generations,
        "learn_generations": params.learn.generations,
    });
    let mut provenance = serde_yaml::to_value(provenance).expect("plain values convert");
    if let serde_yaml::Value::Mapping(m) = &mut provenance {
        m.insert("brains".into(), serde_yaml::Value::Mapping(learned));
        m.insert(
            "params".into(),
            serde_yaml::to_value(&params).expect("parameters convert"),
        );
    }
    let artifact = Artifact {
        format: if paper {
            robot::artifact::ARTIFACT_FORMAT
        } else {
            robot::artifact::TREE_FORMAT
        },
        body,
        controller,
        physics: params.evaluation.physics.clone(),
        provenance,
    };
    artifact.controller.validate(&artifact.body)?;
    Ok(artifact)
}

/// How an artifact's brains do their tasks, each alone, and the whole controller.
#[derive(Debug, Clone, Serialize)]
pub struct Check {
    /// Simulated seconds of each test.
    pub seconds: f64,
    /// The follow test's target (m).
    pub target: [f64; 2],
    /// Net turn of the rotate brain alone (rad; one full turn is 2 pi).
    pub rotate_net: f64,
    /// Eq. 5's sum of |yaw change| of the rotate brain alone (rad).
    pub rotate_sum: f64,
    /// Net turn of the rotate brain alone as its camera sees it (rad,
    /// [`robot::fitness::sample_camera_headings`]): what the search turns. Far below
    /// `rotate_net` when the core wobbles instead of turning.
    pub rotate_camera: f64,
    /// Follow brain alone: distance covered towards the target along the start-target line (m).
    pub follow_e1: f64,
    /// Follow brain alone: end point's distance from that line (m).
    pub follow_e2: f64,
    /// Follow brain alone: path length (m).
    pub follow_e3: f64,
    /// Follow brain alone: distance to the target at the end (m), and at the start.
    pub follow_distance: [f64; 2],
    /// Follow brain alone: the share of samples at which the camera looked within
    /// [`SIGHT_CONE`] of the target with the core not on its back ([`robot::fitness::in_sight`]).
    pub follow_sight: f64,
    /// The Fig. 3 controller in the one-target scenario (target at (0, 5) m, 90 degrees to
    /// the left of the start heading): the time the target was reached, if it was.
    pub chase_reached: Option<f64>,
    /// The controller's closest approach to that target (m).
    pub chase_closest: f64,
    /// Whether every simulation was valid.
    pub valid: bool,
}

impl std::fmt::Display for Check {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (seconds, target) = (self.seconds, self.target);
        writeln!(
            f,
            "rotate alone, {seconds} s: net turn {:.2} rad ({:.2} turns), sum of |turns| {:.2} rad, camera's net turn {:.2} rad",
            self.rotate_net,
            self.rotate_net / std::f64::consts::TAU,
            self.rotate_sum,
            self.rotate_camera
        )?;
        writeln!(
            f,
            "follow alone, target ({}, {}) m: {:.2} m towards it, {:.2} m off the line, path {:.2} m, distance {:.2} -> {:.2} m, target within {SIGHT_CONE} rad of the camera {:.0} % of the time",
            target[0],
            target[1],
            self.follow_e1,
            self.follow_e2,
            self.follow_e3,
            self.follow_distance[1],
            self.follow_distance[0],
            100.0 * self.follow_sight
        )?;
        match self.chase_reached {
            Some(t) => writeln!(f, "search and chase, target (0, 5) m: reached at {t:.1} s")?,
            None => writeln!(
                f,
                "search and chase, target (0, 5) m: not reached in {seconds} s, closest {:.2} m",
                self.chase_closest
            )?,
        }
        if !self.valid {
            writeln!(
                f,
                "warning: a simulation was declared invalid by the physics guard"
            )?;
        }
        Ok(())
    }
}

/// The cone (rad each side of the camera's direction) `trainer check` counts the target in
/// sight in: the default decision tree's exit from the follow brain.
pub const SIGHT_CONE: f64 = robot::controller::FOLLOW_EXIT;

/// Simulates `artifact`'s `rotate` brain alone, its `follow` brain alone towards `target`, and
/// the whole controller in the one-target scenario, each for `seconds`.
pub fn check(artifact: &Artifact, seconds: f64, target: [f64; 2], sample_period: f64) -> Result<Check> {
    use robot::controller::{FOLLOW, MultiBrain, ROTATE};
    use robot::fitness::{
        follow_target, in_sight, net_rotation, rotation, sample_camera_headings, sample_headings, sample_path,
    };
    use robot::scenario::Scenario;
    let brain = |name: &str| {
        artifact
            .controller
            .brains
            .get(name)
            .cloned()
            .ok_or_else(|| TrainerError::InvalidParams {
                name: "artifact".into(),
                problem: format!("the controller has no `{name}` brain"),
            })
    };
    let physics = &artifact.physics;
    let none = Scenario {
        targets: Vec::new(),
        ..Scenario::one_target()
    };
    let r = robot::simulate(
        &artifact.body,
        &MultiBrain::single(ROTATE, brain(ROTATE)?),
        &none,
        seconds,
        physics,
    )?;
    let headings = sample_headings(&r, sample_period);
    let towards = Scenario {
        targets: vec![target],
        ..Scenario::one_target()
    };
    let f = robot::simulate(
        &artifact.body,
        &MultiBrain::single(FOLLOW, brain(FOLLOW)?),
        &towards,
        seconds,
        physics,
    )?;
    let path = sample_path(&f, sample_period);
    let terms = follow_target(&path, target, &Default::default());
    let end = path.last().copied().unwrap_or([0.0, 0.0]);
    let chase_scenario = Scenario::one_target();
    let c = robot::simulate(
        &artifact.body,
        &artifact.controller,
        &chase_scenario,
        seconds,
        physics,
    )?;
    let t = chase_scenario.targets[0];
    let closest = c
        .samples
        .iter()
        .map(|s| (s.position[0] - t[0]).hypot(s.position[1] - t[1]))
        .fold(f64::INFINITY, f64::min);
    Ok(Check {
        seconds,
        target,
        rotate_net: net_rotation(&headings),
        rotate_sum: rotation(&headings),
        rotate_camera: net_rotation(&sample_camera_headings(&r, sample_period)),
        follow_e1: terms.e1,
        follow_e2: terms.e2,
        follow_e3: terms.e3,
        follow_distance: [
            (end[0] - target[0]).hypot(end[1] - target[1]),
            target[0].hypot(target[1]),
        ],
        follow_sight: in_sight(&f, target, SIGHT_CONE, 0.0, sample_period),
        chase_reached: c.reached.first().copied(),
        chase_closest: closest,
        valid: r.is_valid() && f.is_valid() && c.is_valid(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(id: u64, rotation: f64, follow: f64, class: &str) -> FrontEntry {
        FrontEntry {
            id,
            generation: 0,
            rotation,
            follow,
            rank: 0,
            valid: true,
            class: class.parse().unwrap(),
            balanced: false,
            descriptors: Descriptors {
                modules: 5,
                bricks: 0,
                hinges: 4,
                extent: [1, 1, 1],
                proportion: 1.0,
                branching: 0.0,
                limbs: 1,
                core_arms: 1,
                max_depth: 4,
                symmetry: 0.0,
                radial_symmetry: 0.0,
                coverage: 0.5,
            },
        }
    }

    #[test]
    fn the_main_jobs_pick_passes_over_snakes_unless_there_are_only_snakes() {
        // Products of objective / maximum: over the whole front the snake wins (1.0 * 1.0);
        // among the others the beyblade (0.5 * 1.0) beats the other (1.0 * 0.25).
        let front = [
            entry(1, 10.0, 1.0, "snake"),
            entry(2, 5.0, 0.8, "beyblade"),
            entry(3, 10.0, 0.2, "other"),
        ];
        assert_eq!(balanced(&front), Some(1));
        assert_eq!(balanced_non_snake(&front), Some(2));
        assert_eq!(balanced_non_snake(&front[..1]), Some(1));
        assert_eq!(balanced_non_snake(&[]), None);
    }

    #[test]
    fn with_a_front_of_snakes_the_pick_is_the_front_of_the_populations_other_bodies() {
        let ranked = |id, rotation, follow, class, rank| FrontEntry {
            rank,
            ..entry(id, rotation, follow, class)
        };
        // The paper run's final population (seed 1), rounded: the front is two snakes; the
        // non-snakes 10710, 2165 and 14800 do not dominate one another, and their products of
        // objective / maximum are 1 * 0.004, 0.16 * 1 and 0.71 * 0.18: the beyblade 2165.
        let population = [
            ranked(7100, 114.8, 0.5, "snake", 0),
            ranked(1654, 56.7, 1.39, "snake", 0),
            ranked(10710, 68.45, 0.004, "other", 2),
            ranked(2165, 11.07, 0.901, "beyblade", 3),
            ranked(14800, 48.53, 0.16, "other", 4),
            // Dominated by 2165, so off the non-snakes' front.
            ranked(5, 11.0, 0.9, "beyblade", 4),
        ];
        assert_eq!(balanced(&population), Some(1654));
        assert_eq!(balanced_non_snake(&population), Some(2165));
        // An invalid body is never picked: without 2165, 5 is on the non-snakes' front and
        // wins with 0.16 * 1 (14800: 0.71 * 0.18).
        let mut invalid = population.clone();
        invalid[3].valid = false;
        assert_eq!(balanced_non_snake(&invalid), Some(5));
    }
}
