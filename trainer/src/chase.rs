//! Search and chase, the paper's evaluation (section 4.3, Figs. 8-10), in the in-process
//! simulator.
//!
//! Trial `i` runs the artifact's whole controller in the scenario with the robot's initial
//! heading drawn uniformly from [-pi, pi) and the sensor's noise stream seeded, both from
//! `(seed, i)`; the sensor adds Gaussian noise (`angle_noise` rad, `distance_noise` m).
//!
//! Measures (positions sampled every `sample_period` s from t = 0 until the last target is
//! reached, or the end of the trial):
//! - reached: the time each target was reached; a trial succeeds when all were;
//! - path length: the sum of distances between consecutive samples;
//! - MAE: the mean, over the samples, of the distance from the sample to the ideal straight
//!   path towards the target being chased at that sample (the segment from the start, or the
//!   previous target, to that target).

use crate::error::Result;
use crate::evolution::derive_seed;
use plotters::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use robot::artifact::Artifact;
use robot::math::{path_length, segment_distance, up_z};
use robot::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// How the trials vary and how long they last.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ChaseParams {
    /// Number of trials (the paper: 30).
    pub trials: usize,
    /// Longest trial (s of simulated time).
    pub seconds: f64,
    /// Seed of headings and sensor noise.
    pub seed: u64,
    /// Standard deviation of the angle noise (rad).
    pub angle_noise: f64,
    /// Standard deviation of the distance noise (m).
    pub distance_noise: f64,
    /// Sampling period of the measures (s).
    pub sample_period: f64,
}

impl Default for ChaseParams {
    fn default() -> Self {
        ChaseParams {
            trials: 30,
            seconds: 300.0,
            seed: 1,
            angle_noise: 0.02,
            distance_noise: 0.02,
            sample_period: 0.2,
        }
    }
}

/// One trial's outcome.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Trial {
    /// Trial index.
    pub trial: usize,
    /// Initial heading (rad).
    pub heading: f64,
    /// Time each target was reached (s), in order.
    pub reached: Vec<f64>,
    /// Whether every target was reached.
    pub success: bool,
    /// Path length (m).
    pub length: f64,
    /// Mean absolute deviation from the ideal straight path (m).
    pub mae: f64,
    /// Whether the physics stayed valid.
    pub valid: bool,
    /// Share of the sampled points (those of the MAE) at which the core was upside down
    /// ([`Point::on_its_back`]): a robot on its back runs brains that were learned upright.
    pub upside_down: f64,
    /// Physics steps per control period of the run behind this trial: more than configured
    /// when the guard tripped and `robot::simulate` repeated the whole trial finer, so a
    /// trial is not a prefix of a longer one with the same seed.
    pub physics_steps: u32,
    /// Switches between the controller's states (brains) over the trial's control steps,
    /// up to the last target or the end.
    pub switches: usize,
    /// The sampled points (those of the MAE), for plots and [`write_traces`].
    #[serde(skip)]
    pub trace: Vec<Point>,
    /// Names of the controller's states, indexed by [`Point::state`].
    #[serde(skip)]
    pub states: Vec<String>,
}

/// One sampled point of a trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Simulated time (s).
    pub time: f64,
    /// Core centre on the ground plane (m).
    pub position: [f64; 2],
    /// Yaw of the forward direction (rad).
    pub yaw: f64,
    /// World z of the core's up axis (see [`up_z`]): 1 upright, below 0 on its back.
    pub up_z: f64,
    /// Index of the target being chased.
    pub target: u16,
    /// Index of the active state in [`Trial::states`].
    pub state: u16,
}

impl Point {
    /// Whether the core is on its back: its up axis below the horizon ([`Point::up_z`]
    /// negative), what [`Trial::upside_down`] counts and the chase plots mark.
    pub fn on_its_back(&self) -> bool {
        self.up_z < 0.0
    }
}

/// Mean and standard deviation (population) of some values; zeros when empty.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    /// Mean.
    pub mean: f64,
    /// Standard deviation.
    pub std: f64,
}

/// The mean and (population) standard deviation of `v`.
pub fn spread(v: &[f64]) -> Spread {
    if v.is_empty() {
        return Spread { mean: 0.0, std: 0.0 };
    }
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64;
    Spread {
        mean,
        std: var.sqrt(),
    }
}

/// The median of `v`: its middle value, or the mean of the middle two when `v` has an even
/// length (0 when empty). NaN sorts last, as `f64::total_cmp` orders it.
pub fn median(v: &[f64]) -> f64 {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => 0.0,
        n if n % 2 == 1 => v[n / 2],
        n => (v[n / 2 - 1] + v[n / 2]) / 2.0,
    }
}

/// All trials and their summary.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Chase {
    /// Targets of the scenario (m).
    pub targets: Vec<[f64; 2]>,
    /// The parameters.
    pub params: ChaseParams,
    /// Trials in which every target was reached.
    pub successes: usize,
    /// Per target: trials that reached it.
    pub reached_per_target: Vec<usize>,
    /// MAE over all trials (m).
    pub mae: Spread,
    /// Path length over all trials (m).
    pub length: Spread,
    /// Time to reach the last target, over the successful trials (s).
    pub time: Spread,
    /// Every trial.
    pub trials: Vec<Trial>,
}

/// The trial table, its legend and the summary line.
impl std::fmt::Display for Chase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "{:>5} {:>8} {:>22} {:>9} {:>7} {:>8} {:>8} {:>6}",
            "trial", "heading", "reached at (s)", "length", "MAE", "on back", "switches", "steps"
        )?;
        for t in &self.trials {
            let r: Vec<String> = t.reached.iter().map(|v| format!("{v:.1}")).collect();
            writeln!(
                f,
                "{:>5} {:>8.2} {:>22} {:>9.2} {:>7.3} {:>7.0}% {:>8} {:>6}{}",
                t.trial,
                t.heading,
                if r.is_empty() {
                    "-".to_string()
                } else {
                    r.join(", ")
                },
                t.length,
                t.mae,
                100.0 * t.upside_down,
                t.switches,
                t.physics_steps,
                if t.valid { "" } else { "  (invalid)" }
            )?;
        }
        writeln!(
            f,
            "(on back: share of the trial upside down; switches: changes of brain; steps: physics steps per control period the trial needed)"
        )?;
        writeln!(
            f,
            "{} of {} trials reached every target (per target: {:?}); MAE {:.3} +- {:.3} m; length {:.2} +- {:.2} m; time to the last target {:.1} +- {:.1} s",
            self.successes,
            self.trials.len(),
            self.reached_per_target,
            self.mae.mean,
            self.mae.std,
            self.length.mean,
            self.length.std,
            self.time.mean,
            self.time.std
        )
    }
}

/// A count of trials (1 to 100,000) and their length (more than 0 s, at most
/// [`robot::MAX_DURATION`]): what the chase and the righting trials take.
pub fn check_trials(trials: usize, seconds: f64) -> Result<()> {
    if !(1..=100_000).contains(&trials) {
        return Err(crate::TrainerError::InvalidParams {
            name: "trials".into(),
            problem: format!("must be 1 to 100,000, found {trials}"),
        });
    }
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= robot::MAX_DURATION) {
        return Err(crate::TrainerError::InvalidParams {
            name: "seconds".into(),
            problem: format!(
                "must be more than 0 and at most {} s, found {seconds}",
                robot::MAX_DURATION
            ),
        });
    }
    Ok(())
}

/// Runs the trials (in parallel; the results do not depend on the thread count).
pub fn chase(artifact: &Artifact, scenario: &Scenario, params: &ChaseParams) -> Result<Chase> {
    check_trials(params.trials, params.seconds)?;
    let trials: Vec<Result<Trial>> = (0..params.trials)
        .into_par_iter()
        .map(|i| trial(artifact, scenario, params, i))
        .collect();
    let trials: Vec<Trial> = trials.into_iter().collect::<Result<_>>()?;
    let reached_per_target = (0..scenario.targets.len())
        .map(|k| trials.iter().filter(|t| t.reached.len() > k).count())
        .collect();
    let times: Vec<f64> = trials
        .iter()
        .filter(|t| t.success)
        .filter_map(|t| t.reached.last().copied())
        .collect();
    Ok(Chase {
        targets: scenario.targets.clone(),
        params: params.clone(),
        successes: trials.iter().filter(|t| t.success).count(),
        reached_per_target,
        mae: spread(&trials.iter().map(|t| t.mae).collect::<Vec<_>>()),
        length: spread(&trials.iter().map(|t| t.length).collect::<Vec<_>>()),
        time: spread(&times),
        trials,
    })
}

/// The scenario of trial `i`: `scenario` with the start heading and the sensor's noise seed
/// drawn from `params.seed`, and the noise of `params`.
pub fn trial_scenario(scenario: &Scenario, params: &ChaseParams, i: usize) -> Scenario {
    let mut rng = ChaCha8Rng::seed_from_u64(derive_seed(params.seed, "chase", i as u64));
    let mut s = scenario.clone();
    s.start.heading = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
    s.sensor.angle_noise = params.angle_noise;
    s.sensor.distance_noise = params.distance_noise;
    s.seed = rng.random_range(0..u64::MAX);
    s
}

/// Trial `i` ([`trial_scenario`]): the controller simulated, sampled every
/// `params.sample_period` until the last target is reached.
fn trial(artifact: &Artifact, scenario: &Scenario, params: &ChaseParams, i: usize) -> Result<Trial> {
    let physics = &artifact.physics;
    let s = trial_scenario(scenario, params, i);
    let heading = s.start.heading;
    let traj = robot::simulate(&artifact.body, &artifact.controller, &s, params.seconds, physics)?;
    let mut trace = Vec::new();
    let mut errors = Vec::new();
    for sample in traj.every(params.sample_period) {
        let k = sample.target as usize;
        if k >= s.targets.len() {
            break; // every target reached
        }
        let p = [sample.position[0], sample.position[1]];
        let from = if k == 0 {
            [s.start.x, s.start.y]
        } else {
            s.targets[k - 1]
        };
        errors.push(segment_distance(p, from, s.targets[k]));
        trace.push(Point {
            time: sample.time,
            position: p,
            yaw: sample.yaw,
            up_z: up_z(sample.orientation),
            target: sample.target,
            state: sample.state,
        });
    }
    let length = path_length(trace.iter().map(|p: &Point| p.position));
    let chasing: Vec<u16> = traj
        .samples
        .iter()
        .take_while(|x| (x.target as usize) < s.targets.len())
        .map(|x| x.state)
        .collect();
    let inverted = trace.iter().filter(|p| p.on_its_back()).count();
    Ok(Trial {
        trial: i,
        heading,
        success: traj.reached.len() >= s.targets.len(),
        reached: traj.reached.clone(),
        length,
        mae: spread(&errors).mean,
        valid: traj.is_valid(),
        upside_down: if trace.is_empty() {
            0.0
        } else {
            inverted as f64 / trace.len() as f64
        },
        physics_steps: traj.steps_per_control,
        switches: chasing.windows(2).filter(|w| w[0] != w[1]).count(),
        trace,
        states: traj.states.clone(),
    })
}

/// Writes one CSV per trial into `out`, `trial_NN.csv`, with a row per sampled point:
/// `time,x,y,yaw,up_z,target,state` (s, m, m, rad, the up axis's world z, the index of the
/// target being chased, the state's name).
pub fn write_traces(c: &Chase, out: &Path) -> Result<Vec<PathBuf>> {
    let io = |what: String| move |e| crate::TrainerError::Io { what, source: e };
    std::fs::create_dir_all(out).map_err(io(format!("cannot create {}", out.display())))?;
    let width = c.trials.len().saturating_sub(1).to_string().len().max(2);
    c.trials
        .iter()
        .map(|t| {
            let mut text = String::from("time,x,y,yaw,up_z,target,state\n");
            for p in &t.trace {
                text += &format!(
                    "{:.3},{:.5},{:.5},{:.5},{:.5},{},{}\n",
                    p.time, p.position[0], p.position[1], p.yaw, p.up_z, p.target, t.states[p.state as usize]
                );
            }
            let path = out.join(format!("trial_{:0width$}.csv", t.trial));
            crate::write_atomic(&path, &text)?;
            Ok(path)
        })
        .collect()
}

/// Writes `trajectories.svg` (Fig. 8: every trial's path, the mean path by time and where
/// each trial first turns onto its back), `mae.svg` (Fig. 9) and `length.svg` (Fig. 10) into
/// `out`.
pub fn plots(c: &Chase, out: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(out).map_err(|e| crate::TrainerError::Io {
        what: format!("cannot create {}", out.display()),
        source: e,
    })?;
    let path = out.join("trajectories.svg");
    let e = crate::plot::plot_err(&path);
    let all = c
        .trials
        .iter()
        .flat_map(|t| t.trace.iter().map(|p| &p.position))
        .chain(c.targets.iter())
        .chain([&[0.0, 0.0]]);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in all {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]) + 0.5;
    let (cx, cy) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
    crate::plot::write_svg(&path, (700, 700), |root| {
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!(
                    "{} trials: {} of {} reached every target",
                    c.trials.len(),
                    c.successes,
                    c.trials.len()
                ),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(
                (cx - side / 2.0)..(cx + side / 2.0),
                (cy - side / 2.0)..(cy + side / 2.0),
            )
            .map_err(|x| e(x.to_string()))?;
        chart
            .configure_mesh()
            .x_desc("x (m)")
            .y_desc("y (m)")
            .draw()
            .map_err(|x| e(x.to_string()))?;
        for t in &c.trials {
            chart
                .draw_series(LineSeries::new(
                    t.trace.iter().map(|p| (p.position[0], p.position[1])),
                    BLUE.mix(0.35),
                ))
                .map_err(|x| e(x.to_string()))?;
        }
        let n = c.trials.iter().map(|t| t.trace.len()).max().unwrap_or(0);
        let mean: Vec<(f64, f64)> = (0..n)
            .filter_map(|k| {
                let pts: Vec<[f64; 2]> = c
                    .trials
                    .iter()
                    .filter_map(|t| t.trace.get(k).map(|p| p.position))
                    .collect();
                (!pts.is_empty()).then(|| {
                    let m = pts.len() as f64;
                    (
                        pts.iter().map(|p| p[0]).sum::<f64>() / m,
                        pts.iter().map(|p| p[1]).sum::<f64>() / m,
                    )
                })
            })
            .collect();
        chart
            .draw_series(LineSeries::new(mean, RED.stroke_width(3)))
            .map_err(|x| e(x.to_string()))?
            .label("mean path (by time)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(3)));
        chart
            .draw_series(
                c.targets
                    .iter()
                    .map(|t| Circle::new((t[0], t[1]), 8, GREEN.filled())),
            )
            .map_err(|x| e(x.to_string()))?
            .label("targets")
            .legend(|(x, y)| Circle::new((x + 10, y), 6, GREEN.filled()));
        let flips: Vec<_> = c.trials.iter().filter_map(|t| rollover(&t.trace)).collect();
        if !flips.is_empty() {
            chart
                .draw_series(flips.into_iter().map(|p| Cross::new(p, 6, BLACK.stroke_width(2))))
                .map_err(|x| e(x.to_string()))?
                .label("turned onto its back")
                .legend(|(x, y)| Cross::new((x + 10, y), 5, BLACK.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|x| e(x.to_string()))?;
        Ok(())
    })?;
    let mut files = vec![path.clone()];
    for (name, unit, values) in [
        (
            "mae",
            "MAE (m)",
            c.trials.iter().map(|t| t.mae).collect::<Vec<_>>(),
        ),
        (
            "length",
            "path length (m)",
            c.trials.iter().map(|t| t.length).collect(),
        ),
    ] {
        let path = out.join(format!("{name}.svg"));
        histogram(&path, unit, &values)?;
        files.push(path);
    }
    Ok(files)
}

/// Where a trial first turns onto its back: the first of its sampled points
/// [`Point::on_its_back`].
fn rollover(trace: &[Point]) -> Option<(f64, f64)> {
    let p = trace.iter().find(|p| p.on_its_back())?;
    Some((p.position[0], p.position[1]))
}

/// A histogram of `values` (in `unit`) into `path`, written whole.
pub(crate) fn histogram(path: &Path, unit: &str, values: &[f64]) -> Result<()> {
    let e = crate::plot::plot_err(path);
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let (lo, hi) = if lo.is_finite() && hi > lo {
        (lo, hi)
    } else {
        (lo.min(0.0), lo.max(0.0) + 1.0)
    };
    let bins = 12usize;
    let w = (hi - lo) / bins as f64;
    let mut counts = vec![0u32; bins];
    for v in values {
        counts[(((v - lo) / w) as usize).min(bins - 1)] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1);
    crate::plot::write_svg(path, (700, 420), |root| {
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let s = spread(values);
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!(
                    "{unit}: mean {:.2}, sd {:.2}, {} trials",
                    s.mean,
                    s.std,
                    values.len()
                ),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(40)
            .build_cartesian_2d(lo..hi + 1e-9, 0u32..top + 1)
            .map_err(|x| e(x.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(unit)
            .y_desc("trials")
            .draw()
            .map_err(|x| e(x.to_string()))?;
        chart
            .draw_series(counts.iter().enumerate().map(|(i, &c)| {
                let x0 = lo + i as f64 * w;
                Rectangle::new([(x0, 0), (x0 + w, c)], BLUE.mix(0.6).filled())
            }))
            .map_err(|x| e(x.to_string()))?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_to_the_ideal_segment_by_hand() {
        let (a, b) = ([0.0, 0.0], [0.0, 5.0]);
        assert_eq!(segment_distance([1.0, 2.0], a, b), 1.0); // beside the segment
        assert_eq!(segment_distance([-0.5, 7.0], a, b), 0.5f64.hypot(2.0)); // past its end
        assert_eq!(segment_distance([3.0, -4.0], a, b), 5.0); // behind its start
        assert_eq!(segment_distance([1.0, 1.0], a, a), 2f64.sqrt()); // a point segment
        let s = spread(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!((s.mean, s.std), (2.5, 1.25f64.sqrt()));
        assert_eq!(median(&[4.0, 0.5, 2.5, 1.0]), 1.75); // even: the middle two's mean
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[]), 0.0);
    }

    #[test]
    fn a_trial_turns_over_where_its_up_axis_first_points_down() {
        let at = |x: f64, up_z: f64| Point {
            time: x,
            position: [x, -x],
            yaw: 0.0,
            up_z,
            target: 0,
            state: 0,
        };
        // upright, tilted, on its side (0: not yet on its back), over, then upright again
        let trace = [
            at(0.0, 1.0),
            at(0.2, 0.3),
            at(0.4, 0.0),
            at(0.6, -0.2),
            at(0.8, 0.9),
        ];
        assert_eq!(rollover(&trace), Some((0.6, -0.6)));
        assert_eq!(rollover(&trace[..3]), None);
        assert_eq!(rollover(&[]), None);
    }

    #[test]
    fn up_axis_by_hand() {
        let about = |axis: [f64; 3], angle: f64| {
            let s = (angle / 2.0).sin();
            [axis[0] * s, axis[1] * s, axis[2] * s, (angle / 2.0).cos()]
        };
        let pi = std::f64::consts::PI;
        let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        close(up_z([0.0, 0.0, 0.0, 1.0]), 1.0); // level
        close(up_z(about([0.0, 0.0, 1.0], 2.0)), 1.0); // any yaw stays level
        // Tilted by an angle about a horizontal axis, the up axis's z is its cosine.
        close(up_z(about([1.0, 0.0, 0.0], 0.4 * pi)), (0.4 * pi).cos()); // 72 degrees: 0.31
        close(up_z(about([1.0, 0.0, 0.0], 0.6 * pi)), (0.6 * pi).cos()); // 108 degrees: -0.31
        close(up_z(about([0.0, 1.0, 0.0], pi)), -1.0); // on its back
        close(up_z(about([0.6, 0.8, 0.0], 0.9 * pi)), (0.9 * pi).cos()); // a tilted axis
        // About a tilted axis at 45 degrees from the vertical, turned half round: on its side.
        let h = 0.5f64.sqrt();
        close(up_z(about([h, 0.0, h], pi)), 0.0);
    }
}
