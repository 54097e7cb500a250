//! Experiment parameters: one YAML file per experiment (presets in `params/`).
//!
//! Every section and key is optional (defaults are the paper's Table 1 where it has a value);
//! unknown keys are errors with their line and column, out-of-range values are errors naming
//! the key (`evolve.population`, `neat.max_weight`...).

use crate::encoding::{BodyEncoding, BrainEncoding};
use crate::error::{Result, TrainerError};
use crate::phase::Task;
use crate::task::{Lying, Measure, TaskRun, TaskSpec};
use evo::neat::NeatParams;
use robot::controller::{ANY, DecisionTree, FOLLOW, Fig3, RIGHT, ROTATE, Righting, STOP};
use robot::fitness::FollowParams;
use robot::physics::PhysicsConfig;
use serde::{Deserialize, Deserializer, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The most individuals, offspring or generations a phase may have.
pub const MAX_COUNT: usize = 100_000;

/// The quick preset (`params/quick.yaml`), built in: the default of `trainer run` and of the
/// main job.
pub const QUICK: &str = include_str!("../../params/quick.yaml");

/// A whole experiment: both phases, the evaluation and the encodings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ExperimentParams {
    /// Seed of every random draw of the run.
    pub seed: u64,
    /// How an individual is evaluated.
    pub evaluation: EvaluationParams,
    /// Phase 1: body and brain evolved for both objectives with NSGA-II.
    pub evolve: PhaseParams,
    /// Phase 2: one brain per task learned on the chosen body, tournament survivors.
    pub learn: PhaseParams,
    /// NEAT mutation parameters (both genomes, both phases).
    pub neat: NeatParams,
    /// Body development.
    pub body: BodyEncoding,
    /// Brain development (HyperNEAT).
    pub brain: BrainEncoding,
    /// Tasks declared beside the built-in `rotate`, `follow` and `right` ([`ExperimentParams::task`]),
    /// by name (also their brains'). Absent: none.
    #[serde(
        skip_serializing_if = "BTreeMap::is_empty",
        deserialize_with = "declared_tasks"
    )]
    pub tasks: BTreeMap<Task, TaskSpec>,
}

/// `tasks:` read as a mapping that names no built-in task (the error is placed at the name;
/// a name twice is refused as every YAML mapping's duplicate key is).
fn declared_tasks<'de, D: Deserializer<'de>>(
    d: D,
) -> std::result::Result<BTreeMap<Task, TaskSpec>, D::Error> {
    struct Tasks;
    impl<'de> serde::de::Visitor<'de> for Tasks {
        type Value = BTreeMap<Task, TaskSpec>;

        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a mapping from task names to their declarations")
        }

        fn visit_map<A: serde::de::MapAccess<'de>>(
            self,
            mut map: A,
        ) -> std::result::Result<Self::Value, A::Error> {
            use serde::de::Error;
            let mut out = BTreeMap::new();
            while let Some(name) = map.next_key::<Task>()? {
                if Task::built_in().contains(&name) {
                    return Err(A::Error::custom(format!(
                        "tasks.{name}: `{name}` is a built-in task (its settings are under evaluation)"
                    )));
                }
                let spec = map.next_value::<TaskSpec>()?;
                out.insert(name, spec);
            }
            Ok(out)
        }
    }
    d.deserialize_map(Tasks)
}

/// `learn.tasks:` read as a list that names no task twice (the error is placed at the list).
fn task_list<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<Vec<Task>, D::Error> {
    use serde::de::Error;
    let tasks = Vec::<Task>::deserialize(d)?;
    match tasks.iter().enumerate().find(|(k, t)| tasks[..*k].contains(t)) {
        Some((_, twice)) => Err(D::Error::custom(format!(
            "learn.tasks: `{twice}` is listed twice"
        ))),
        None => Ok(tasks),
    }
}

impl Default for ExperimentParams {
    fn default() -> Self {
        ExperimentParams {
            seed: 1,
            evaluation: EvaluationParams::default(),
            evolve: PhaseParams {
                generations: 300,
                ..PhaseParams::default()
            },
            learn: PhaseParams::default(),
            neat: NeatParams::default(),
            body: BodyEncoding::default(),
            brain: BrainEncoding::default(),
            tasks: BTreeMap::new(),
        }
    }
}

/// Sizes of one phase (Table 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PhaseParams {
    /// mu: individuals kept every generation.
    pub population: usize,
    /// lambda: children made every generation.
    pub offspring: usize,
    /// Generations after the initial population.
    pub generations: u32,
    /// Individuals per tournament (parent selection; phase 2 survivor selection too).
    pub tournament: usize,
    /// Phase 2's tasks, learned in this order on the picked body: the paper's `rotate` and
    /// `follow` (the Fig. 3 tree's brains) first, then any others with tree edges (`right`, or
    /// a task declared under `tasks:`). Only under `learn`. Absent: the paper's two.
    #[serde(skip_serializing_if = "is_paper", deserialize_with = "task_list")]
    pub tasks: Vec<Task>,
    /// How a brain is searched: the paper's CPPN (absent), or `cma`, CMA-ES on the CPG
    /// vector itself ([`crate::direct`]), which `trainer extend` runs; only under `learn`.
    #[serde(skip_serializing_if = "BrainSearch::is_cppn")]
    pub search: BrainSearch,
}

/// How a task's brain is searched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BrainSearch {
    /// NEAT evolves the brain CPPN (HyperNEAT) that gives the CPG weights: the paper's.
    #[default]
    Cppn,
    /// CMA-ES on the CPG weight vector, for the budget the CPPN's phase would have.
    Cma,
}

impl BrainSearch {
    fn is_cppn(&self) -> bool {
        *self == BrainSearch::Cppn
    }
}

/// True for the paper's two tasks.
fn is_paper(tasks: &[Task]) -> bool {
    tasks == Task::paper().as_slice()
}

impl Default for PhaseParams {
    fn default() -> Self {
        PhaseParams {
            population: 100,
            offspring: 50,
            generations: 200,
            tournament: 2,
            tasks: Task::paper(),
            search: BrainSearch::Cppn,
        }
    }
}

/// How the rotation objective adds up yaw changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotationMeasure {
    /// Eq. 5 as printed: the sum of |yaw change|; wobbling counts.
    Sum,
    /// |sum of yaw changes|: the net turn in one direction.
    Net,
}

/// What the heading o(t) of Eq. 5 is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeadingMeasure {
    /// The forward yaw at the start plus the turns about the world vertical between samples
    /// ([`robot::fitness::sample_headings`]); a wobbling core scores turns its camera never made.
    #[default]
    Twist,
    /// The yaw of the camera (the core's forward axis) while it looks within 60 degrees of level
    /// ([`robot::fitness::sample_camera_headings`]): what the search of the chase turns.
    Camera,
}

impl HeadingMeasure {
    fn is_twist(&self) -> bool {
        *self == HeadingMeasure::Twist
    }
}

/// The evaluation: one simulation per individual and task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EvaluationParams {
    /// Simulated seconds per evaluation (Table 1: 50).
    pub duration: f64,
    /// Yaw and position are sampled every this many seconds for the fitness functions.
    pub sample_period: f64,
    /// Rotation objective: `sum` (Eq. 5) or `net`.
    pub rotation: RotationMeasure,
    /// The heading o(t) the rotation objective adds up: `twist` (the default) or `camera`.
    #[serde(skip_serializing_if = "HeadingMeasure::is_twist")]
    pub heading: HeadingMeasure,
    /// Counts a turn for the rotation objective only while the core's up axis has a world z
    /// of at least this (1 upright, 0 on its side, below 0 on its back) at both samples around
    /// it ([`robot::fitness::upright_headings`]), and with `sight` the target counts as seen
    /// only while the core is that upright. Absent (the paper): every turn counts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub upright: Option<f64>,
    /// Where the target is (m); the robot starts at the origin facing +x, so the default
    /// target straight ahead is what the follow brain meets after the rotate brain has
    /// turned the camera towards it.
    pub target: [f64; 2],
    /// Steering exponent `p` (Fig. 2) of brains that see the target: phase 1's brain and the
    /// follow brain. The rotate brain runs without steering.
    pub steering: f64,
    /// Eq. 6's parameters.
    pub follow: FollowParams,
    /// Scales a positive follow objective of phase 2's follow task by the share of samples at
    /// which the camera sees the target within this many rad of where it looks, with the core
    /// as upright as `upright` asks ([`robot::fitness::in_sight`]), so a follow brain that
    /// walks to the target while its camera swings away, or on its back, scores less. Phase 1
    /// keeps Eq. 6 alone (its one brain must turn too). Absent (the paper): Eq. 6 alone.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sight: Option<f64>,
    /// Evaluates phase 2's follow brain as the chase runs it: in the default Fig. 3 tree
    /// beside the rotate brain phase 2 learned first (the best it ever evaluated, the one the
    /// robot artifact takes), towards a target here (m) instead of `target`; Eq. 6 and `sight`
    /// measure towards it. A target behind the start ([-5, 0]) makes every evaluation begin
    /// with a half turn and a switch to the follow brain on a turning body, off centre, as in
    /// the chase. Phase 1 and the rotate task are unchanged. Absent (the paper): the follow
    /// brain alone.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub chase_target: Option<[f64; 2]>,
    /// With `chase_target`, phase 2's follow task also runs the follow brain alone from rest
    /// towards `target` (as without `chase_target`), and its objective is the lower of the two
    /// simulations' (each measured towards its own target): a follow brain must walk to the
    /// target from a standstill as well as after the rotate brain's turn. Absent or false:
    /// the one simulation `chase_target` says.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub follow_alone: bool,
    /// The righting task (`trainer extend --task right`). Absent: its defaults.
    #[serde(skip_serializing_if = "RightingParams::is_default")]
    pub righting: RightingParams,
    /// Physics settings.
    pub physics: PhysicsConfig,
}

/// The righting task: the robot starts on its back ([`robot::scenario::Scenario::on_its_back`])
/// in `poses` seeded poses, each run for `duration` s, and scores the lowest
/// [`robot::fitness::righting`] of them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RightingParams {
    /// Simulated seconds per pose (the chase asks for a robot upright within 10 s).
    pub duration: f64,
    /// Start poses per evaluation (seeds 0 to `poses - 1`).
    pub poses: u32,
    /// How far (rad) a pose is turned from lying flat on its back, in roll and in pitch each.
    pub spread: f64,
}

impl Default for RightingParams {
    /// 10 s, 3 poses, turned by up to [`robot::scenario::ON_ITS_BACK_SPREAD`].
    fn default() -> Self {
        RightingParams {
            duration: 10.0,
            poses: 3,
            spread: robot::scenario::ON_ITS_BACK_SPREAD,
        }
    }
}

impl RightingParams {
    fn is_default(&self) -> bool {
        *self == RightingParams::default()
    }

    /// Checks every value; the error names the key.
    fn validate(&self) -> Result<()> {
        check_duration("evaluation.righting.duration", self.duration)?;
        let lying = Lying {
            roll: std::f64::consts::PI,
            spread: self.spread,
            poses: self.poses,
        };
        match lying.problem() {
            Some((field, problem)) => invalid(&format!("evaluation.righting.{field}"), problem),
            None => Ok(()),
        }
    }
}

/// A simulated length `name`: more than 0 and at most [`robot::MAX_DURATION`] s.
fn check_duration(name: &str, seconds: f64) -> Result<()> {
    let longest = robot::MAX_DURATION;
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= longest) {
        return invalid(
            name,
            format!("must be more than 0 and at most {longest} s, found {seconds}"),
        );
    }
    Ok(())
}

/// The error for `name`'s value: `problem` says what is wrong and what is allowed.
fn invalid(name: &str, problem: String) -> Result<()> {
    Err(TrainerError::InvalidParams {
        name: name.to_string(),
        problem,
    })
}

impl EvaluationParams {
    /// These parameters without what only phase 2's follow task reads (`sight`,
    /// `chase_target`, `follow_alone`): what phase 1 and the rotate task are computed from.
    pub fn without_follow_only(&self) -> EvaluationParams {
        EvaluationParams {
            sight: None,
            chase_target: None,
            follow_alone: false,
            ..self.clone()
        }
    }

    /// Checks every value; the error names the key.
    pub fn validate(&self) -> Result<()> {
        self.righting.validate()?;
        check_duration("evaluation.duration", self.duration)?;
        if !(self.sample_period.is_finite()
            && self.sample_period >= 1e-3
            && self.sample_period <= self.duration)
        {
            return invalid(
                "evaluation.sample_period",
                format!("must be 0.001 s to the duration, found {}", self.sample_period),
            );
        }
        if let Some(min) = self.upright.filter(|m| !(-1.0..=1.0).contains(m)) {
            return invalid(
                "evaluation.upright",
                format!("must be -1 to 1 (the cosine of the core's tilt), found {min}"),
            );
        }
        for (name, point) in [("target", Some(self.target)), ("chase_target", self.chase_target)] {
            if let Some(p) = point.filter(|p| !p.iter().all(|v| v.is_finite()) || *p == [0.0, 0.0]) {
                return invalid(
                    &format!("evaluation.{name}"),
                    format!("must be a finite point away from the start, found {p:?}"),
                );
            }
        }
        if !(self.steering.is_finite() && self.steering >= 0.0) {
            return invalid(
                "evaluation.steering",
                format!("must be finite and >= 0, found {}", self.steering),
            );
        }
        let f = &self.follow;
        if !(f.p1.is_finite() && f.p1 >= 0.0 && f.epsilon.is_finite() && f.epsilon > 0.0) {
            return invalid(
                "evaluation.follow",
                "p1 must be >= 0 and epsilon > 0, both finite".into(),
            );
        }
        if let Some(cone) = self.sight.filter(|c| !(*c > 0.0 && *c <= std::f64::consts::PI)) {
            return invalid(
                "evaluation.sight",
                format!("must be more than 0 and at most pi rad (half the camera's cone), found {cone}"),
            );
        }
        if self.follow_alone && self.chase_target.is_none() {
            return invalid(
                "evaluation.follow_alone",
                "needs evaluation.chase_target (without it the follow brain already runs alone)".into(),
            );
        }
        if let Err(problem) = self.physics.validate() {
            return invalid("evaluation.physics", problem);
        }
        Ok(())
    }
}

impl Default for EvaluationParams {
    fn default() -> Self {
        EvaluationParams {
            duration: 50.0,
            sample_period: 0.2,
            rotation: RotationMeasure::Sum,
            heading: HeadingMeasure::Twist,
            upright: None,
            sight: None,
            chase_target: None,
            follow_alone: false,
            target: [5.0, 0.0],
            steering: 1.0,
            follow: FollowParams::default(),
            righting: RightingParams::default(),
            physics: PhysicsConfig::default(),
        }
    }
}

impl ExperimentParams {
    /// Reads and checks a parameter file.
    pub fn load(path: &Path) -> Result<Self> {
        let text = yaml_guard::read(path).map_err(|e| TrainerError::Io {
            what: format!("cannot read parameter file {}", path.display()),
            source: e,
        })?;
        Self::from_yaml(&text).map_err(|e| match e {
            TrainerError::Params(m) => TrainerError::Params(format!("{}: {m}", path.display())),
            e => e,
        })
    }

    /// Parses and checks parameters from YAML.
    ///
    /// A complete `physics:` block of an earlier revision (as run databases stored it) gets the
    /// values then of the settings added since (`PhysicsConfig::fill_added`).
    pub fn from_yaml(text: &str) -> Result<Self> {
        let bad = |e: serde_yaml::Error| TrainerError::Params(e.to_string());
        let p: ExperimentParams =
            PhysicsConfig::parse_filled(text, &["evaluation", "physics"]).map_err(bad)?;
        p.validate().map_err(|e| match e {
            TrainerError::InvalidParams { name, problem } => {
                let problem = match line_of(text, &name) {
                    Some(line) => format!("{problem} (line {line})"),
                    None => problem,
                };
                TrainerError::InvalidParams { name, problem }
            }
            e => e,
        })?;
        Ok(p)
    }

    /// The parameters as YAML (stored in every run).
    pub fn to_yaml(&self) -> String {
        serde_yaml::to_string(self).expect("parameters always serialise")
    }

    /// Checks every value; the error names the key.
    pub fn validate(&self) -> Result<()> {
        for (phase, p) in [("evolve", &self.evolve), ("learn", &self.learn)] {
            // Sane ranges, checked before any work: a population is held in memory whole, and
            // every generation is stored.
            for (key, value) in [
                ("population", p.population),
                ("offspring", p.offspring),
                ("generations", p.generations as usize),
            ] {
                if value > MAX_COUNT {
                    return invalid(
                        &format!("{phase}.{key}"),
                        format!("must be at most {MAX_COUNT}, found {value}"),
                    );
                }
            }
            if p.population < 2 {
                return invalid(
                    &format!("{phase}.population"),
                    format!("must be at least 2, found {}", p.population),
                );
            }
            if p.offspring < 1 {
                return invalid(&format!("{phase}.offspring"), "must be at least 1".into());
            }
            if p.tournament < 1 || p.tournament > p.population {
                return invalid(
                    &format!("{phase}.tournament"),
                    format!(
                        "must be in 1..={} (the population), found {}",
                        p.population, p.tournament
                    ),
                );
            }
        }
        self.evaluation.validate()?;
        self.validate_tasks()?;
        self.neat.validate()?;
        self.body.validate()?;
        self.brain.validate()
    }

    /// The declaration of `task`: the built-in three from `evaluation`, else the one under
    /// `tasks:`. `rotate` is Eq. 5 (`rotation`) at rest, blind, for `evaluation.duration`;
    /// `follow` Eq. 6 (`sight` with `evaluation.sight`) alone towards `evaluation.target`,
    /// or with `evaluation.chase_target` in the tree towards that (and with
    /// `evaluation.follow_alone` alone as well, after the tree); `right` the righting measure
    /// on its back in `evaluation.righting`'s poses, with the righting edges of
    /// [`Righting::default`].
    pub fn task(&self, task: &Task) -> Option<TaskSpec> {
        let ev = &self.evaluation;
        let spec = |measure, duration, runs, edges| TaskSpec {
            measure,
            duration,
            runs,
            edges,
        };
        match task.name() {
            ROTATE => Some(spec(
                Measure::Rotation,
                ev.duration,
                vec![TaskRun::default()],
                vec![],
            )),
            FOLLOW => {
                let alone = TaskRun {
                    target: Some(ev.target),
                    ..TaskRun::default()
                };
                let runs = match ev.chase_target {
                    None => vec![alone],
                    Some(target) => {
                        let tree = TaskRun {
                            target: Some(target),
                            tree: true,
                            ..TaskRun::default()
                        };
                        if ev.follow_alone {
                            vec![tree, alone]
                        } else {
                            vec![tree]
                        }
                    }
                };
                let measure = if ev.sight.is_some() {
                    Measure::Sight
                } else {
                    Measure::Follow
                };
                Some(spec(measure, ev.duration, runs, vec![]))
            }
            RIGHT => {
                let lying = Lying {
                    roll: std::f64::consts::PI,
                    spread: ev.righting.spread,
                    poses: ev.righting.poses,
                };
                let runs = vec![TaskRun {
                    lying: Some(lying),
                    ..TaskRun::default()
                }];
                let edges = DecisionTree::righting_edges(RIGHT, ROTATE, Righting::default());
                Some(spec(
                    Measure::Righting,
                    ev.righting.duration,
                    runs,
                    edges.to_vec(),
                ))
            }
            _ => self.tasks.get(task).cloned(),
        }
    }

    /// Checks the declared tasks and `learn.tasks`: the paper's two first, every task known,
    /// each further one with edges between the tree's states; the error names the key.
    fn validate_tasks(&self) -> Result<()> {
        for (name, spec) in &self.tasks {
            check_duration(&format!("tasks.{name}.duration"), spec.duration)?;
            if let Some((key, problem)) = spec.problems(name).into_iter().next() {
                return invalid(&key, problem);
            }
            if spec.measure == Measure::Sight && self.evaluation.sight.is_none() {
                let problem = "the `sight` measure needs evaluation.sight (the camera's half cone)";
                return invalid(&format!("tasks.{name}.measure"), problem.into());
            }
        }
        if !self.evolve.search.is_cppn() {
            let problem = "phase 1 evolves bodies and brains by their CPPNs; `cma` is for learn.search";
            return invalid("evolve.search", problem.into());
        }
        if !is_paper(&self.evolve.tasks) {
            let problem = "phase 1 evolves for its two objectives; phase 2's tasks are learn.tasks";
            return invalid("evolve.tasks", problem.into());
        }
        let tasks = &self.learn.tasks;
        if tasks.get(..2) != Some(&Task::paper()[..]) {
            return invalid(
                "learn.tasks",
                format!(
                    "must begin with rotate, follow (the Fig. 3 tree that the others join), found [{}]",
                    tasks.iter().map(Task::name).collect::<Vec<_>>().join(", ")
                ),
            );
        }
        let mut tree = DecisionTree::fig3(ROTATE, FOLLOW, Fig3::default());
        for task in &tasks[2..] {
            let declared = self.tasks.keys().map(Task::name).collect::<Vec<_>>().join(", ");
            let Some(spec) = self.task(task) else {
                return invalid(
                    "learn.tasks",
                    format!("`{task}` is not a task (built in: rotate, follow, right; declared: {declared})"),
                );
            };
            if spec.edges.is_empty() {
                let problem = "a task after the paper's two joins the tree by its edges, and it has none";
                return invalid(&format!("tasks.{task}.edges"), problem.into());
            }
            self.check_states(task, &spec, tasks)?;
            tree = tree.with_edges(task.name(), &spec.edges);
        }
        tree.validate(tasks.iter().map(Task::name))
            .or_else(|problem| invalid("learn.tasks", format!("the tree they make: {problem}")))
    }

    /// Every state `spec`'s edges name is one of `brains`, `stop`, or (as a `from`) `any`.
    fn check_states(&self, task: &Task, spec: &TaskSpec, brains: &[Task]) -> Result<()> {
        let names: Vec<&str> = brains.iter().map(Task::name).collect();
        for (k, edge) in spec.edges.iter().enumerate() {
            for (end, state) in [("from", &edge.from), ("to", &edge.to)] {
                let any = end == "from" && state == ANY;
                if !(any || state == STOP || names.contains(&state.as_str())) {
                    return invalid(
                        &format!("tasks.{task}.edges[{k}].{end}"),
                        format!(
                            "`{state}` is no state of the tree: its brains are {names:?} (learn.tasks), and `stop`"
                        ),
                    );
                }
            }
        }
        Ok(())
    }
}

/// The line (from 1) of the key path `key` (`a.b[2].c`) in the YAML `text`: a top-level name
/// unindented, each further name on its parent's line (flow style) or in its block below, an
/// index the item of the block list under its name; the deepest found.
fn line_of(text: &str, key: &str) -> Option<usize> {
    let lines: Vec<&str> = text.lines().map(|l| l.split(" #").next().unwrap_or(l)).collect();
    let raw = |l: &str| l.len() - l.trim_start().len();
    let item = |l: &str| l.trim_start().starts_with("- ");
    let skip = |l: &str| l.trim().is_empty() || l.trim_start().starts_with('#');
    let inside =
        |l: &str, parent: &str| raw(l) > raw(parent) || (!item(parent) && item(l) && raw(l) == raw(parent));
    let has = |l: &str, name: &str| {
        l.match_indices(&format!("{name}:"))
            .any(|(i, _)| i == 0 || l[..i].ends_with([' ', '{', ',', '-']))
    };
    // The line `p` and the lines of its block (the unindented lines for none).
    let block = |p: Option<usize>| -> Vec<usize> {
        let Some(p) = p else {
            return (0..lines.len())
                .filter(|&l| !skip(lines[l]) && raw(lines[l]) == 0)
                .collect();
        };
        let below = (p + 1..lines.len()).filter(|&l| !skip(lines[l]));
        std::iter::once(p)
            .chain(below.take_while(|&l| inside(lines[l], lines[p])))
            .collect()
    };
    let mut at = None;
    for part in key.split('.') {
        let (name, index) = match part.split_once('[') {
            Some((n, k)) => (n, k.trim_end_matches(']').parse::<usize>().ok()),
            None => (part, None),
        };
        let Some(l) = block(at).into_iter().find(|&l| has(lines[l], name)) else {
            break;
        };
        at = Some(l);
        let items: Vec<usize> = block(Some(l))
            .into_iter()
            .skip(1)
            .filter(|&i| item(lines[i]))
            .collect();
        let level = items.first().map(|&i| raw(lines[i]));
        let items: Vec<usize> = items
            .into_iter()
            .filter(|&i| Some(raw(lines[i])) == level)
            .collect();
        if let Some(&i) = index.and_then(|k| items.get(k)) {
            at = Some(i);
        }
    }
    at.map(|l| l + 1)
}

#[cfg(test)]
mod tests {
    use super::{ExperimentParams, HeadingMeasure, RotationMeasure};
    use crate::phase::Task;
    use robot::physics::PhysicsConfig;

    /// A task declared in YAML: on its side, with its edges, learned after the paper's two.
    const SIDE: &str = "seed: 1
learn:
  tasks: [rotate, follow, side]
tasks:
  side:
    measure: righting
    duration: 10.0
    runs:
      - lying: { roll: 1.5708, spread: 0.35, poses: 3 }
    edges:
      - { from: rotate, to: side, when: { tilt_above: 1.2 } }
      - { from: side, to: rotate, when: { tilt_below: 0.6 } }
";

    fn refusal(text: &str) -> String {
        ExperimentParams::from_yaml(text).unwrap_err().to_string()
    }

    #[test]
    fn a_task_declared_in_yaml_reads_and_stores_and_the_presets_store_no_tasks() {
        let p = ExperimentParams::from_yaml(SIDE).unwrap();
        let side = Task::new("side").unwrap();
        assert_eq!(p.learn.tasks, vec![Task::rotate(), Task::follow(), side.clone()]);
        assert_eq!(p.task(&side).as_ref(), p.tasks.get(&side));
        assert_eq!(p.task(&side).unwrap().runs[0].lying.as_ref().unwrap().poses, 3);
        assert_eq!(ExperimentParams::from_yaml(&p.to_yaml()).unwrap(), p);
        // The presets' stored text names no tasks: runs stored before tasks were data compare equal.
        let quick = ExperimentParams::from_yaml(super::QUICK).unwrap();
        assert!(!quick.to_yaml().contains("tasks"), "{}", quick.to_yaml());
        assert_eq!(quick.learn.tasks, Task::paper());
    }

    #[test]
    fn a_wrong_task_is_refused_with_its_key_and_line() {
        let e = refusal(&SIDE.replace("measure: righting", "measure: speed"));
        assert!(
            e.contains("unknown variant `speed`") && e.contains("line 6"),
            "{e}"
        );
        let twice = format!("{SIDE}  side:\n    measure: righting\n    duration: 5.0\n    runs: [{{}}]\n");
        let e = refusal(&twice);
        assert!(e.contains("duplicate entry with key \"side\" at line 5"), "{e}");
        let e = refusal(&SIDE.replace("  side:\n    measure", "  right:\n    measure"));
        assert!(
            e.contains("`right` is a built-in task") && e.contains("line 5"),
            "{e}"
        );
        // A tree state with no brain, an unknown or repeated task, the paper's two not first.
        let e = refusal(&SIDE.replace("to: rotate, when: { tilt_below", "to: walk, when: { tilt_below"));
        assert!(
            e.contains("`tasks.side.edges[1].to`") && e.contains("`walk` is no state"),
            "{e}"
        );
        assert!(e.contains("(line 12)"), "{e}");
        let e = refusal(&SIDE.replace("[rotate, follow, side]", "[rotate, follow, swim]"));
        assert!(
            e.contains("`learn.tasks`") && e.contains("`swim` is not a task") && e.contains("(line 3)"),
            "{e}"
        );
        let e = refusal(&SIDE.replace("[rotate, follow, side]", "[rotate, follow, side, side]"));
        assert!(
            e.contains("`side` is listed twice") && e.contains("line 3"),
            "{e}"
        );
        let e = refusal(&SIDE.replace("[rotate, follow, side]", "[follow, rotate, side]"));
        assert!(e.contains("must begin with rotate, follow (the Fig. 3 tree that the others join), found [follow, rotate, side] (line 3)"), "{e}");
        // A measure towards a target with none; a bad pose count; no edges to join the tree by.
        let e = refusal(&SIDE.replace("measure: righting", "measure: follow"));
        assert!(
            e.contains("`tasks.side.runs[0].target`") && e.contains("(line 9)"),
            "{e}"
        );
        let e = refusal(&SIDE.replace("poses: 3", "poses: 0"));
        assert!(
            e.contains("`tasks.side.runs[0].lying.poses`") && e.contains("(line 9)"),
            "{e}"
        );
        let no_edges = SIDE.split("    edges:").next().unwrap();
        let e = refusal(no_edges);
        assert!(e.contains("`tasks.side.edges`") && e.contains("has none"), "{e}");
        let e = refusal(&SIDE.replace("measure: righting", "measure: sight").replace(
            "lying: { roll: 1.5708, spread: 0.35, poses: 3 }",
            "target: [1.0, 0.0]",
        ));
        assert!(
            e.contains("needs evaluation.sight") && e.contains("(line 6)"),
            "{e}"
        );
        // A key the parameters already had gets its line too.
        let e = refusal("seed: 1\nlearn:\n  population: 1\n");
        assert!(e.contains("`learn.population`") && e.contains("(line 3)"), "{e}");
    }

    #[test]
    fn every_experiment_file_in_params_reads_and_the_quick_candidates_differ_from_quick_as_said() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../params");
        let mut read = 0;
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if name.ends_with(".yaml") && name != "controller_node.yaml" {
                let text = std::fs::read_to_string(&path).unwrap();
                ExperimentParams::from_yaml(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
                read += 1;
            }
        }
        assert!(read >= 9, "{read} files");
        // The quick candidates: today's default physics, the camera's upright heading, and
        // (sight) the target-in-sight share or (chase) a chase target; nothing else differs
        // from the quick preset of before 2026-12-18.
        let mut quick = ExperimentParams::from_yaml(include_str!("../../params/quick_legacy.yaml")).unwrap();
        quick.evaluation.physics = PhysicsConfig::default();
        quick.evaluation.heading = HeadingMeasure::Camera;
        quick.evaluation.upright = Some(0.0);
        let camera = ExperimentParams::from_yaml(include_str!("../../params/quick_camera.yaml")).unwrap();
        assert_eq!(camera, quick);
        quick.evaluation.sight = Some(0.8);
        let sight = ExperimentParams::from_yaml(include_str!("../../params/quick_sight.yaml")).unwrap();
        assert_eq!(sight, quick);
        // (chase) the camera candidate with the follow brain learned beside the rotate brain.
        quick.evaluation.sight = None;
        quick.evaluation.chase_target = Some([-5.0, 0.0]);
        let chase = ExperimentParams::from_yaml(include_str!("../../params/quick_chase.yaml")).unwrap();
        assert_eq!(chase, quick);
        // (chase + alone) and the follow brain alone as well: the quick preset since 2026-12-18.
        quick.evaluation.follow_alone = true;
        assert_eq!(ExperimentParams::from_yaml(super::QUICK).unwrap(), quick);
    }

    fn physics_of(block: &str) -> PhysicsConfig {
        let text = format!("{}evaluation:\n  physics: {block}\n", "seed: 1\n");
        ExperimentParams::from_yaml(&text).unwrap().evaluation.physics
    }

    #[test]
    fn a_physics_block_of_before_2026_12_15_keeps_its_meaning() {
        // What a run database of then stored: every setting of then, none added since.
        let then = "{ control_period: 0.016666666666666666, steps_per_control: 1, solver_iterations: 4, \
                    friction: 1.0, self_collision: true, max_speed: 5.0, max_penetration: 0.01, refinements: 2 }";
        assert_eq!(physics_of(then), PhysicsConfig::legacy());
        // And what one of 2026-12-15 stored (no `pgs_iterations`, no `colliders`).
        let dec15 = "{ control_period: 0.016666666666666666, steps_per_control: 1, solver_iterations: 2, \
                     friction: 1.0, self_collision: true, max_speed: 5.0, max_penetration: 0.01, refinements: 2, \
                     refine: checkpoint, prediction_distance: 0.005, stabilization_iterations: 1, ccd: false }";
        assert_eq!(physics_of(dec15), PhysicsConfig::dec15());
        // A partial block is today's default with those changes; no block at all is the default.
        let four = PhysicsConfig {
            steps_per_control: 4,
            ..PhysicsConfig::default()
        };
        assert_eq!(physics_of("{ steps_per_control: 4 }"), four);
        let none = ExperimentParams::from_yaml("seed: 1\n").unwrap();
        assert_eq!(none.evaluation.physics, PhysicsConfig::default());
        // The presets that pin the legacy physics do get it.
        for preset in [
            include_str!("../../params/quick_legacy.yaml"),
            include_str!("../../params/smoke.yaml"),
        ] {
            assert_eq!(
                ExperimentParams::from_yaml(preset).unwrap().evaluation.physics,
                PhysicsConfig::legacy()
            );
        }
        // The literal paper reading takes today's default; its 2026-12-15 twin that day's.
        let paper = |text| ExperimentParams::from_yaml(text).unwrap().evaluation.physics;
        assert_eq!(
            paper(include_str!("../../params/paper_literal.yaml")),
            PhysicsConfig::default()
        );
        assert_eq!(
            paper(include_str!("../../params/paper_dec15.yaml")),
            PhysicsConfig::dec15()
        );
        // The upright candidate is the literal paper reading with only `evaluation.upright` set.
        let upright = ExperimentParams::from_yaml(include_str!("../../params/paper_upright.yaml")).unwrap();
        let mut literal =
            ExperimentParams::from_yaml(include_str!("../../params/paper_literal.yaml")).unwrap();
        assert_eq!(literal.evaluation.upright, None);
        literal.evaluation.upright = Some(0.0);
        assert_eq!(upright, literal);
        // The "upright + net" candidate adds only the net turn.
        let net = ExperimentParams::from_yaml(include_str!("../../params/paper_upright_net.yaml")).unwrap();
        literal.evaluation.rotation = RotationMeasure::Net;
        assert_eq!(net, literal);
        // The "camera" candidate adds only the camera's heading, which is stored by name.
        let camera = ExperimentParams::from_yaml(include_str!("../../params/paper_camera.yaml")).unwrap();
        literal.evaluation.heading = HeadingMeasure::Camera;
        assert_eq!(camera, literal);
        let stored = serde_yaml::to_string(&camera.evaluation).unwrap();
        assert!(stored.contains("heading: camera"), "{stored}");
        // The default heading is not written, so the runs stored before it existed compare equal.
        assert!(
            !serde_yaml::to_string(&net.evaluation)
                .unwrap()
                .contains("heading")
        );
        // The "sight" candidate adds the target-in-sight share of the follow objective.
        let sight = ExperimentParams::from_yaml(include_str!("../../params/paper_sight.yaml")).unwrap();
        literal.evaluation.sight = Some(0.8);
        assert_eq!(sight, literal);
        assert!(!stored.contains("sight"), "{stored}");
        // The "chase" candidate is "camera" with a chase target, which runs before it never store.
        let chase = ExperimentParams::from_yaml(include_str!("../../params/paper_chase.yaml")).unwrap();
        literal.evaluation.sight = None;
        literal.evaluation.chase_target = Some([-5.0, 0.0]);
        assert_eq!(chase, literal);
        assert!(!stored.contains("chase_target"), "{stored}");
        // "chase + alone" adds the follow brain alone, also never stored before it existed.
        let alone = ExperimentParams::from_yaml(include_str!("../../params/paper_chase_alone.yaml")).unwrap();
        literal.evaluation.follow_alone = true;
        assert_eq!(alone, literal);
        assert!(!stored.contains("follow_alone"), "{stored}");
        // ... and with CPG weights up to 3 rad/s, the quick preset's range: the paper preset
        // since 2026-12-18.
        let w3 = ExperimentParams::from_yaml(include_str!("../../params/paper.yaml")).unwrap();
        literal.brain.weight_scale = 3.0;
        assert_eq!(w3, literal);
        let chase_stored = serde_yaml::to_string(&chase.evaluation).unwrap();
        assert!(!chase_stored.contains("follow_alone"), "{chase_stored}");
        // A bad value still names its place.
        let e = ExperimentParams::from_yaml("seed: 1\nevaluation:\n  physics: { ccd: 3 }\n").unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
    }
}
