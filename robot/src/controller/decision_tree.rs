//! Decision trees over observations, as data.
//!
//! A tree is a start state and an ordered list of transitions. A state is the name of a brain
//! or [`STOP`]. Every control step the first transition whose `from` is the current state and
//! whose condition holds fires; a transition may also mark the current target as reached,
//! which moves the scenario on to the next target.
//!
//! YAML form (Fig. 3, the default, with hysteresis on the angle):
//! ```yaml
//! initial: rotate
//! transitions:
//!   - { from: rotate, to: follow, when: { angle_below: 0.2 } }
//!   - { from: follow, to: stop, when: { distance_below: 0.3 }, reached: true }
//!   - { from: follow, to: rotate, when: { any: [ { angle_above: 0.8 }, { lost_for: 1.0 } ] } }
//!   - { from: stop, to: rotate, when: { not: all_reached } }
//! ```

use serde::{Deserialize, Serialize};

/// The state name that holds every hinge at its neutral angle.
pub const STOP: &str = "stop";

/// The `from` of a transition that leaves every state but the one it enters.
pub const ANY: &str = "any";

/// What the sensors say about the current target.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TargetObservation {
    /// Signed angle from the robot's forward direction to the target (rad, positive left).
    pub angle: f64,
    /// Distance from the core to the target on the ground plane (m).
    pub distance: f64,
}

/// Everything the decision tree may look at in one control step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Observation {
    /// The current target, when it is visible.
    pub target: Option<TargetObservation>,
    /// Seconds since the target was last visible (0 while visible; the time since the start if never).
    pub lost_for: f64,
    /// True once every target of the scenario has been reached.
    pub all_reached: bool,
    /// Angle between the core's up axis and the world's vertical (rad): 0 upright, pi on its
    /// back (from the IMU's orientation; [`tilt_of`]).
    #[serde(default)]
    pub tilt: f64,
}

/// The tilt of an orientation `[x, y, z, w]`: the angle between the body's up axis and the
/// world's vertical (rad, 0 to pi).
pub fn tilt_of(orientation: [f64; 4]) -> f64 {
    crate::math::up_z(orientation).clamp(-1.0, 1.0).acos()
}

/// The `lost_for` of an [`Observation`]: seconds since the target was last seen, counted in
/// control periods (the in-process sensor and the controller node both keep one).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LostTimer(f64);

impl LostTimer {
    /// One control period of `dt` s in which the target was `seen` or not; the new count.
    pub fn update(&mut self, seen: bool, dt: f64) -> f64 {
        if seen {
            self.0 = 0.0;
        } else {
            self.0 += dt;
        }
        self.0
    }
}

/// A condition on an [`Observation`] and the time spent in the current state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Condition {
    /// Always true.
    Always,
    /// The target is visible.
    Visible,
    /// The target is visible and `|angle|` is below the value (rad).
    AngleBelow(f64),
    /// The target is visible and `|angle|` is above the value (rad).
    AngleAbove(f64),
    /// The target is visible and closer than the value (m).
    DistanceBelow(f64),
    /// The target has not been seen for longer than the value (s).
    LostFor(f64),
    /// More than the value (s) spent in the current state.
    TimeInStateAbove(f64),
    /// Every target has been reached.
    AllReached,
    /// The core is tilted more than the value from upright (rad; more than pi/2: on its back).
    TiltAbove(f64),
    /// The core is tilted less than the value from upright (rad).
    TiltBelow(f64),
    /// `when` has held at every control step of the last `seconds` in the current state,
    /// this one included (allowed only as a transition's whole condition).
    HeldFor {
        /// How long (s).
        seconds: f64,
        /// What must hold.
        when: Box<Condition>,
    },
    /// All of the conditions hold.
    All(Vec<Condition>),
    /// At least one of the conditions holds.
    Any(Vec<Condition>),
    /// The condition does not hold.
    Not(Box<Condition>),
}

impl Condition {
    /// Evaluates the condition; a [`Condition::HeldFor`] holds when its `when` holds (the
    /// controller times it: [`DecisionTree::fire`]).
    pub fn holds(&self, obs: &Observation, time_in_state: f64) -> bool {
        match self {
            Condition::Always => true,
            Condition::Visible => obs.target.is_some(),
            Condition::AngleBelow(v) => obs.target.is_some_and(|t| t.angle.abs() < *v),
            Condition::AngleAbove(v) => obs.target.is_some_and(|t| t.angle.abs() > *v),
            Condition::DistanceBelow(v) => obs.target.is_some_and(|t| t.distance < *v),
            Condition::LostFor(v) => obs.target.is_none() && obs.lost_for > *v,
            Condition::TimeInStateAbove(v) => time_in_state > *v,
            Condition::AllReached => obs.all_reached,
            Condition::TiltAbove(v) => obs.tilt > *v,
            Condition::TiltBelow(v) => obs.tilt < *v,
            Condition::HeldFor { when, .. } => when.holds(obs, time_in_state),
            Condition::All(cs) => cs.iter().all(|c| c.holds(obs, time_in_state)),
            Condition::Any(cs) => cs.iter().any(|c| c.holds(obs, time_in_state)),
            Condition::Not(c) => !c.holds(obs, time_in_state),
        }
    }

    /// True when a [`Condition::HeldFor`] sits inside this condition (not at its top).
    fn nests_held_for(&self) -> bool {
        let inner = |c: &Condition| matches!(c, Condition::HeldFor { .. }) || c.nests_held_for();
        match self {
            Condition::All(cs) | Condition::Any(cs) => cs.iter().any(inner),
            Condition::Not(c) | Condition::HeldFor { when: c, .. } => inner(c),
            _ => false,
        }
    }

    /// Calls `f` on every number of the condition, in order, with its kind's YAML name.
    fn each_number(&mut self, f: &mut dyn FnMut(&'static str, &mut f64)) {
        match self {
            Condition::AngleBelow(v) => f("angle_below", v),
            Condition::AngleAbove(v) => f("angle_above", v),
            Condition::DistanceBelow(v) => f("distance_below", v),
            Condition::LostFor(v) => f("lost_for", v),
            Condition::TimeInStateAbove(v) => f("time_in_state_above", v),
            Condition::TiltAbove(v) => f("tilt_above", v),
            Condition::TiltBelow(v) => f("tilt_below", v),
            Condition::HeldFor { seconds, when } => {
                f("held_for", seconds);
                when.each_number(f)
            }
            Condition::All(cs) | Condition::Any(cs) => cs.iter_mut().for_each(|c| c.each_number(f)),
            Condition::Not(c) => c.each_number(f),
            Condition::Always | Condition::Visible | Condition::AllReached => {}
        }
    }
}

/// One number of a tree's conditions, under a name that a ROS 2 parameter can take.
#[derive(Debug, Clone, PartialEq)]
pub struct Threshold {
    /// `FROM_to_TO.KIND`, e.g. `rotate_to_follow.angle_below`; a second number of the same kind
    /// in one transition is `KIND_2`, and a second transition between the same states `FROM_to_TO_2`.
    pub name: String,
    /// The condition's kind (`angle_below`, `lost_for`, ...): its unit and meaning.
    pub kind: &'static str,
    /// Its value.
    pub value: f64,
}

/// `base`, or `base_N` for its Nth use in `seen` (which records it).
fn numbered(seen: &mut Vec<String>, base: String) -> String {
    let n = seen.iter().filter(|s| **s == base).count();
    seen.push(base.clone());
    if n == 0 { base } else { format!("{base}_{}", n + 1) }
}

/// One edge of the tree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Transition {
    /// State the edge leaves (a brain name or `stop`).
    pub from: String,
    /// State the edge enters.
    pub to: String,
    /// When it fires.
    #[serde(with = "serde_yaml::with::singleton_map_recursive")]
    pub when: Condition,
    /// Firing it marks the current target as reached.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub reached: bool,
}

/// A decision tree: a start state and ordered transitions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DecisionTree {
    /// The state at the start.
    pub initial: String,
    /// Tried in order; the first that leaves the current state and holds fires.
    pub transitions: Vec<Transition>,
}

/// The default Fig. 3 tree's exit from `follow`: the target more than this far (rad) from the
/// camera's direction.
pub const FOLLOW_EXIT: f64 = 0.8;

/// The thresholds of the Fig. 3 tree ([`DecisionTree::fig3`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fig3 {
    /// Follow once the target is within this angle of the camera's direction (rad).
    pub enter: f64,
    /// Back to rotating once the target is more than this far from it (rad).
    pub exit: f64,
    /// Back to rotating once the target has been out of sight this long (s).
    pub lost: f64,
    /// Stop, the target reached, closer than this (m).
    pub reach: f64,
}

impl Default for Fig3 {
    /// The paper's: enter 0.2 rad, exit [`FOLLOW_EXIT`], lost 1 s, reach 0.3 m.
    fn default() -> Self {
        Fig3 {
            enter: 0.2,
            exit: FOLLOW_EXIT,
            lost: 1.0,
            reach: 0.3,
        }
    }
}

/// The thresholds of the righting edges ([`DecisionTree::with_righting`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Righting {
    /// Right the robot, from any state, once its core is tilted more than this (rad).
    pub over: f64,
    /// Back to searching once it has been tilted less than this (rad) ...
    pub level: f64,
    /// ... for longer than this (s).
    pub settle: f64,
}

impl Default for Righting {
    /// Over at 1.75 rad (100 degrees: past lying on its side), level below 0.6 rad (34
    /// degrees) for 1 s.
    fn default() -> Self {
        Righting {
            over: 1.75,
            level: 0.6,
            settle: 1.0,
        }
    }
}

impl DecisionTree {
    /// The righting edges of the state `right`: from any state to it when the core is tilted
    /// more than `over`, and from it back to `initial` (the search) once the core has been
    /// tilted less than `level` for `settle` seconds.
    pub fn righting_edges(right: &str, initial: &str, thresholds: Righting) -> [Transition; 2] {
        let Righting { over, level, settle } = thresholds;
        let over = Transition {
            from: ANY.into(),
            to: right.into(),
            when: Condition::TiltAbove(over),
            reached: false,
        };
        let back = Transition {
            from: right.into(),
            to: initial.into(),
            when: Condition::HeldFor {
                seconds: settle,
                when: Box::new(Condition::TiltBelow(level)),
            },
            reached: false,
        };
        [over, back]
    }

    /// This tree with `edges` for the state `name` in place of the edges that entered or left
    /// it: the edges from [`ANY`] first (tried before every other edge, in their order), the
    /// others after every other edge.
    pub fn with_edges(mut self, name: &str, edges: &[Transition]) -> Self {
        self.transitions.retain(|t| t.from != name && t.to != name);
        let (first, last): (Vec<Transition>, Vec<Transition>) =
            edges.iter().cloned().partition(|t| t.from == ANY);
        self.transitions.splice(0..0, first);
        self.transitions.extend(last);
        self
    }

    /// This tree with a righting brain: [`DecisionTree::righting_edges`] of `right` back to the
    /// initial state, by [`DecisionTree::with_edges`] (the edge into it tried before every
    /// other edge).
    pub fn with_righting(self, right: &str, thresholds: Righting) -> Self {
        let edges = Self::righting_edges(right, &self.initial, thresholds);
        self.with_edges(right, &edges)
    }

    /// The paper's Fig. 3 with hysteresis: rotate until `|angle| < enter` (rad), then follow;
    /// back to rotate when `|angle| > exit` or the target is lost for `lost` seconds; stop when
    /// closer than `reach` (m), which marks the target reached; rotate again while targets remain.
    pub fn fig3(rotate: &str, follow: &str, thresholds: Fig3) -> Self {
        let Fig3 {
            enter,
            exit,
            lost,
            reach,
        } = thresholds;
        let t = |from: &str, to: &str, when, reached| Transition {
            from: from.into(),
            to: to.into(),
            when,
            reached,
        };
        DecisionTree {
            initial: rotate.into(),
            transitions: vec![
                t(rotate, follow, Condition::AngleBelow(enter), false),
                t(follow, STOP, Condition::DistanceBelow(reach), true),
                t(
                    follow,
                    rotate,
                    Condition::Any(vec![Condition::AngleAbove(exit), Condition::LostFor(lost)]),
                    false,
                ),
                t(
                    STOP,
                    rotate,
                    Condition::Not(Box::new(Condition::AllReached)),
                    false,
                ),
            ],
        }
    }

    /// A tree that runs one brain for ever.
    pub fn single(brain: &str) -> Self {
        DecisionTree {
            initial: brain.into(),
            transitions: Vec::new(),
        }
    }

    /// Checks every state name against `brains` (plus `stop`, and `any` as a `from`), that a
    /// `held_for` is a whole condition, and every number for finiteness.
    pub fn validate<'a>(&self, brains: impl Iterator<Item = &'a str> + Clone) -> Result<(), String> {
        let known = |s: &str| s == STOP || brains.clone().any(|b| b == s);
        if !known(&self.initial) {
            return Err(format!(
                "initial state `{}` is not a brain or `stop`",
                self.initial
            ));
        }
        for (i, t) in self.transitions.iter().enumerate() {
            if !(known(&t.from) || t.from == ANY) {
                let from = &t.from;
                return Err(format!(
                    "transitions[{i}]: state `{from}` is not a brain, `stop` or `any`"
                ));
            }
            if !known(&t.to) {
                let to = &t.to;
                return Err(format!("transitions[{i}]: state `{to}` is not a brain or `stop`"));
            }
            if t.when.nests_held_for() {
                return Err(format!(
                    "transitions[{i}]: `held_for` must be the transition's whole condition"
                ));
            }
        }
        if let Some(t) = self.thresholds().iter().find(|t| !t.value.is_finite()) {
            return Err(format!("{} is {}, not a finite number", t.name, t.value));
        }
        Ok(())
    }

    /// Calls `f` on every number of every condition, in order, with its [`Threshold`] name and kind.
    fn each_threshold(&mut self, mut f: impl FnMut(String, &'static str, &mut f64)) {
        let mut edges: Vec<String> = Vec::new();
        for t in &mut self.transitions {
            let edge = numbered(&mut edges, format!("{}_to_{}", t.from, t.to));
            let mut kinds: Vec<String> = Vec::new();
            t.when.each_number(&mut |kind, v| {
                let name = numbered(&mut kinds, kind.to_string());
                f(format!("{edge}.{name}"), kind, v)
            });
        }
    }

    /// Every number of the tree's conditions, named ([`Threshold`]), in transition order.
    pub fn thresholds(&self) -> Vec<Threshold> {
        let mut out = Vec::new();
        self.clone().each_threshold(|name, kind, v| {
            out.push(Threshold {
                name,
                kind,
                value: *v,
            })
        });
        out
    }

    /// Sets the threshold `name` (as [`DecisionTree::thresholds`] names it) to `value`;
    /// false when the tree has none of that name.
    pub fn set_threshold(&mut self, name: &str, value: f64) -> bool {
        let mut found = false;
        self.each_threshold(|n, _, v| {
            if n == name {
                *v = value;
                found = true;
            }
        });
        found
    }

    /// The transition that fires from `state` in a control step of `dt` s, if any: the first
    /// that leaves `state` (its `from` is `state`, or `any` and its `to` is not `state`) and
    /// holds. A `held_for` condition fires at the step at which its `when` has held for its
    /// seconds (to within [`HELD_SLACK`], so that 60 steps of 1/60 s are 1 s), timed in `held`
    /// (reset when a state is entered).
    pub fn fire(
        &self,
        state: &str,
        obs: &Observation,
        time_in_state: f64,
        held: &mut HeldTimes,
        dt: f64,
    ) -> Option<&Transition> {
        held.0.resize(self.transitions.len(), 0.0);
        self.transitions.iter().zip(&mut held.0).find_map(|(t, held)| {
            let leaves = t.from == state || (t.from == ANY && t.to != state);
            let fires = leaves
                && match &t.when {
                    Condition::HeldFor { seconds, when } => {
                        *held = if when.holds(obs, time_in_state) {
                            *held + dt
                        } else {
                            0.0
                        };
                        *held >= *seconds - HELD_SLACK
                    }
                    when => when.holds(obs, time_in_state),
                };
            fires.then_some(t)
        })
    }
}

/// The tolerance (s) of a `held_for` time against its seconds: sums of control periods are
/// not exact.
pub const HELD_SLACK: f64 = 1e-6;

/// How long each transition's [`Condition::HeldFor`] has held in the current state: the
/// memory a running tree keeps for them ([`DecisionTree::fire`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HeldTimes(Vec<f64>);

impl HeldTimes {
    /// Forgets every time (a state was entered).
    pub fn reset(&mut self) {
        self.0.fill(0.0);
    }
}
