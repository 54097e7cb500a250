//! A rapier world holding one robot on flat ground.
//!
//! Modelling choices (measured; see docs/DECISIONS.md, Physics):
//! - reduced-coordinate multibody joints: the core and the bricks and hinge frames rigidly
//!   attached to it form one rigid body, each hinge servo starts a new body; a body's boxes are
//!   one collider each or one compound collider (`PhysicsConfig::colliders`); adjacent bodies
//!   do not collide; rapier's hidden 0.1 N·m·s/rad multibody damping is
//!   zeroed and the servo armature is added to each hinge degree of freedom;
//! - each hinge is a force-based position motor (stiffness `kp`, damping `kd`, torque bound
//!   `effort`) with hard limits `[-range, range]`; the speed limit acts twice: the set-point
//!   moves towards the commanded angle at most `velocity` rad/s (the ros2_control joint-limiter
//!   convention for position interfaces), and a hinge already at `velocity` that the PD loop
//!   would push faster is switched, for that physics step, to a velocity motor holding the
//!   limit (a governor, as a real servo's back-EMF does);
//! - z is up, gravity -9.81 m/s², friction 1.0 on robot and ground (MuJoCo's default), the robot
//!   starts with its lowest box touching the ground.

use crate::body::{Body, Mat3i, ModuleGeometry};
use crate::controller::TargetObservation;
use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

/// How far (rad) the core's forward axis may point above or below the horizon for the target
/// sensor to see anything (see [`RobotWorld::observe`]).
pub const MAX_CAMERA_TILT: f64 = std::f64::consts::FRAC_PI_4;

/// Numerical settings of the physics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PhysicsConfig {
    /// Control period (s): the controller runs once per period.
    pub control_period: f64,
    /// Physics steps per control period (the physics timestep is `control_period / steps`).
    pub steps_per_control: u32,
    /// Rapier solver iterations (substeps) per physics step; the multibody's mass matrix is
    /// rebuilt for each.
    pub solver_iterations: usize,
    /// Rapier's projected Gauss-Seidel passes within each solver iteration (rapier's default 1;
    /// a missing `pgs_iterations` means 1, what every earlier result was made with).
    pub pgs_iterations: usize,
    /// Coulomb friction coefficient of every surface.
    pub friction: f64,
    /// Whether non-adjacent parts of the robot collide with each other.
    pub self_collision: bool,
    /// The guard: largest speed of any body before the run is declared invalid (m/s).
    pub max_speed: f64,
    /// The guard: deepest ground penetration before the run is declared invalid (m).
    pub max_penetration: f64,
    /// When the guard trips, repeat with twice the physics steps per control period, at most
    /// this many times in a row, before giving up with an invalid result (see [`Refine`]).
    pub refinements: u32,
    /// What a guard trip repeats: the whole run or the last second.
    pub refine: Refine,
    /// Rapier's speculative-contact margin (m): pairs closer than this get contact constraints.
    pub prediction_distance: f64,
    /// Rapier's stabilisation (position-bias) passes per solver iteration.
    pub stabilization_iterations: usize,
    /// Whether rapier's continuous collision detection runs (its automatic CCD of fast bodies).
    pub ccd: bool,
    /// How a rigid link's boxes collide (a missing `colliders` means `boxes`, what every
    /// earlier result was made with).
    pub colliders: Colliders,
}

/// The collision shapes of a rigid link (its mass and inertia are the same either way).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Colliders {
    /// One collider per box: each box touching the ground is a contact manifold of up to
    /// four points.
    Boxes,
    /// One compound collider per link: rapier clusters the manifolds of a link's boxes that
    /// share a contact plane into one of at most four points, so a flat link on the ground is
    /// four contact points, not four per box.
    Compound,
}

/// How [`crate::simulate()`] repeats a run whose guard tripped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Refine {
    /// The whole run again from t = 0 at twice the physics steps (the artifacts of format 1).
    Restart,
    /// Back to the last checkpoint (taken every [`CHECKPOINT_STEPS`] control steps), then
    /// twice the physics steps until one checkpoint interval past the trip, then the
    /// configured step again: a trip costs about a second, not the run.
    Checkpoint,
}

/// Control steps between the checkpoints of [`Refine::Checkpoint`] (1 s at 60 Hz).
pub const CHECKPOINT_STEPS: usize = 60;

/// The settings of the first `PhysicsConfig` (every result before 2026-12-15 was made with it).
const FIRST_SETTINGS: [&str; 8] = [
    "control_period",
    "steps_per_control",
    "solver_iterations",
    "friction",
    "self_collision",
    "max_speed",
    "max_penetration",
    "refinements",
];

/// The settings each revision of `PhysicsConfig` added, oldest first. Before its revision a
/// setting did not exist, and every result was made with its [`PhysicsConfig::legacy`] value
/// (see [`PhysicsConfig::fill_added`]).
pub const REVISIONS: [(&str, &[&str]); 2] = [
    (
        "2026-12-15",
        &["prediction_distance", "stabilization_iterations", "ccd", "refine"],
    ),
    ("2026-12-16", &["pgs_iterations", "colliders"]),
];

impl Default for PhysicsConfig {
    /// Today's settings (since 2026-12-16): one compound collider per link, one solver
    /// iteration of two Gauss-Seidel passes, a 5 mm contact margin, no CCD, local refinement.
    /// Measured against [`PhysicsConfig::dec15`] and [`PhysicsConfig::legacy`] in
    /// docs/RESULTS.md ("Physics").
    fn default() -> Self {
        PhysicsConfig {
            solver_iterations: 1,
            pgs_iterations: 2,
            colliders: Colliders::Compound,
            ..PhysicsConfig::dec15()
        }
    }
}

impl PhysicsConfig {
    /// The default of 2026-12-15 (the paper preset's seed 1, `params/robots/paper/seed-01.yaml`):
    /// two solver iterations, one box collider per box, a 5 mm margin, no CCD, local refinement.
    pub fn dec15() -> Self {
        PhysicsConfig {
            solver_iterations: 2,
            prediction_distance: 0.005,
            ccd: false,
            refine: Refine::Checkpoint,
            ..PhysicsConfig::legacy()
        }
    }

    /// The settings every result before 2026-12-15 was made with (artifact format 1): four
    /// solver iterations, CCD on, a guard trip repeats the whole run.
    pub fn legacy() -> Self {
        PhysicsConfig {
            control_period: 1.0 / 60.0,
            steps_per_control: 1,
            solver_iterations: 4,
            pgs_iterations: 1,
            friction: 1.0,
            self_collision: true,
            max_speed: 5.0,
            max_penetration: 0.01,
            refinements: 2,
            refine: Refine::Restart,
            prediction_distance: 0.02,
            stabilization_iterations: 1,
            ccd: true,
            colliders: Colliders::Boxes,
        }
    }

    /// Gives a complete `physics:` mapping of an earlier revision (every setting of then,
    /// none added since: what run databases and artifacts of then store) the legacy values of
    /// the settings added since (see [`REVISIONS`]), so that it keeps its meaning; returns
    /// whether it did. Any other mapping is left alone: missing keys take today's default.
    pub fn fill_added(map: &mut serde_yaml::Mapping) -> bool {
        let has = |keys: &[&str]| keys.iter().all(|k| map.contains_key(*k));
        let known = REVISIONS.iter().take_while(|(_, keys)| has(keys)).count();
        let later = &REVISIONS[known..];
        let untouched = later
            .iter()
            .flat_map(|(_, keys)| keys.iter())
            .all(|k| !map.contains_key(*k));
        if !has(&FIRST_SETTINGS) || later.is_empty() || !untouched {
            return false;
        }
        let serde_yaml::Value::Mapping(legacy) =
            serde_yaml::to_value(PhysicsConfig::legacy()).expect("plain values")
        else {
            unreachable!("a struct serialises to a mapping")
        };
        for k in later.iter().flat_map(|(_, keys)| keys.iter()) {
            map.insert((*k).into(), legacy[*k].clone());
        }
        true
    }

    /// Parses `text` as a `T` whose physics mapping, at the keys `path` (`["physics"]` in an
    /// artifact, `["evaluation", "physics"]` in experiment parameters), is first given
    /// [`PhysicsConfig::fill_added`]. Parsed from the text itself where nothing was filled in,
    /// so that errors keep their line and column.
    pub fn parse_filled<T: serde::de::DeserializeOwned>(
        text: &str,
        path: &[&str],
    ) -> std::result::Result<T, serde_yaml::Error> {
        let mut value: serde_yaml::Value = yaml_guard::from_str(text)?;
        let filled = match path.iter().try_fold(&mut value, |v, k| v.get_mut(*k)) {
            Some(serde_yaml::Value::Mapping(m)) => PhysicsConfig::fill_added(m),
            _ => false,
        };
        if filled {
            serde_yaml::from_value(value)
        } else {
            yaml_guard::from_str(text)
        }
    }

    /// Checks the numbers: a clear message for a config no simulation can run.
    pub fn validate(&self) -> std::result::Result<(), String> {
        if !(self.control_period.is_finite() && self.control_period >= 1e-4 && self.control_period <= 1.0) {
            return Err(format!(
                "control_period must be 1e-4 to 1 s, found {}",
                self.control_period
            ));
        }
        if !(1..=64).contains(&self.steps_per_control) {
            return Err(format!(
                "steps_per_control must be 1 to 64, found {}",
                self.steps_per_control
            ));
        }
        let iterations =
            (1..=64).contains(&self.solver_iterations) && (1..=64).contains(&self.pgs_iterations);
        if !iterations || self.stabilization_iterations > 64 {
            return Err(
                "solver_iterations and pgs_iterations must be 1 to 64 and stabilization_iterations 0 to 64"
                    .into(),
            );
        }
        if self.refinements > 6 {
            return Err(format!("refinements must be 0 to 6, found {}", self.refinements));
        }
        let finite = [
            self.friction,
            self.max_speed,
            self.max_penetration,
            self.prediction_distance,
        ];
        if !finite.iter().all(|x| x.is_finite() && *x >= 0.0) {
            return Err(
                "friction, max_speed, max_penetration and prediction_distance must be finite and >= 0".into(),
            );
        }
        Ok(())
    }
}

/// A position and heading on the ground plane, and how the robot lies there: `roll` about its
/// forward axis (pi: on its back) and `pitch` about its left axis, applied before the heading.
/// The robot is placed with its lowest box touching the ground.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose2 {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Heading: yaw of the core's front about +z (rad, counter-clockwise from +x).
    #[serde(default)]
    pub heading: f64,
    /// Roll about the core's forward axis (rad; pi lays the robot on its back).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub roll: f64,
    /// Pitch about the core's left axis (rad, positive nose down), after the roll.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub pitch: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl Pose2 {
    /// True when the pose lays the robot flat, its top up (no roll, no pitch).
    pub fn is_level(&self) -> bool {
        self.roll == 0.0 && self.pitch == 0.0
    }
}

/// Why a simulation was stopped as physically meaningless.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Invalid {
    /// A position or velocity became NaN or infinite.
    NonFinite,
    /// A body moved faster than the guard allows (m/s).
    Runaway {
        /// The speed seen.
        speed: f64,
    },
    /// A box went deeper into the ground than the guard allows (m).
    Penetration {
        /// The depth seen.
        depth: f64,
    },
}

/// Everything of a [`RobotWorld`] that changes while it runs, for [`Refine::Checkpoint`].
#[derive(Clone)]
pub struct WorldState {
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    multibody_joints: MultibodyJointSet,
    setpoints: Vec<f64>,
    commands: Vec<f64>,
    angles: Vec<f64>,
    velocities: Vec<f64>,
    time: f64,
}

/// One robot in a rapier world.
pub struct RobotWorld {
    world: PhysicsWorld,
    links: Vec<RigidBodyHandle>,
    joints: Vec<MultibodyJointHandle>,
    robot_colliders: Vec<ColliderHandle>,
    setpoints: Vec<f64>,
    commands: Vec<f64>,
    angles: Vec<f64>,
    velocities: Vec<f64>,
    servo: crate::body::Servo,
    config: PhysicsConfig,
    time: f64,
}

fn v3(p: [f64; 3]) -> Vector {
    Vector::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

fn rot(m: &Mat3i) -> Rotation {
    let c = |j: usize| Vector::new(m[0][j] as f32, m[1][j] as f32, m[2][j] as f32);
    Rotation::from_mat3(&Matrix::from_cols(c(0), c(1), c(2)))
}

/// The height of a collider's lowest point (m): for a compound, of its lowest box (the
/// compound's own bounding box, rotated, lies lower than any of its boxes).
fn lowest_z(collider: &Collider) -> f64 {
    let z = match collider.shape().as_compound() {
        Some(compound) => compound
            .shapes()
            .iter()
            .map(|(part, shape)| shape.compute_aabb(&(collider.position() * part)).mins.z)
            .fold(f32::INFINITY, f32::min),
        None => collider.compute_aabb().mins.z,
    };
    z as f64
}

/// The robot's colliders on their links, as `config.colliders` says; every box keeps its own
/// mass and inertia.
fn robot_colliders(
    world: &mut PhysicsWorld,
    geometry: &ModuleGeometry,
    links: &[RigidBodyHandle],
    link_pose: &[Pose],
    config: &PhysicsConfig,
) -> Vec<ColliderHandle> {
    let friction = config.friction as f32;
    let part = |b: &crate::body::BoxGeom| {
        let local = link_pose[b.link].inverse() * Pose::from_parts(v3(b.center), rot(&b.orientation));
        (local, v3(b.half_size))
    };
    match config.colliders {
        Colliders::Boxes => geometry
            .boxes
            .iter()
            .map(|b| {
                let (local, h) = part(b);
                let collider = ColliderBuilder::cuboid(h.x, h.y, h.z)
                    .position(local)
                    .mass(b.mass as f32)
                    .friction(friction)
                    .build();
                world.insert_collider(collider, Some(links[b.link]))
            })
            .collect(),
        Colliders::Compound => (0..links.len())
            .map(|link| {
                let parts: Vec<_> = geometry.boxes.iter().filter(|b| b.link == link).collect();
                let mut mass = MassProperties::default();
                let mut shapes = Vec::with_capacity(parts.len());
                for b in parts {
                    let (local, h) = part(b);
                    let density = b.mass as f32 / (8.0 * h.x * h.y * h.z);
                    mass += MassProperties::from_cuboid(density, h).transform_by(&local);
                    shapes.push((local, SharedShape::cuboid(h.x, h.y, h.z)));
                }
                let collider = ColliderBuilder::compound(shapes)
                    .mass_properties(mass)
                    .friction(friction)
                    .build();
                world.insert_collider(collider, Some(links[link]))
            })
            .collect(),
    }
}

/// Each hinge as a multibody joint between its parent link and its own, with the servo's
/// limits and position motor; their handles in hinge order.
fn hinge_joints(
    world: &mut PhysicsWorld,
    geometry: &ModuleGeometry,
    links: &[RigidBodyHandle],
    link_pose: &[Pose],
    servo: &crate::body::Servo,
) -> Vec<MultibodyJointHandle> {
    let range = servo.range as f32;
    let mut joints = Vec::with_capacity(geometry.hinges.len());
    for (h, hinge) in geometry.hinges.iter().enumerate() {
        // Joint frame: x along the hinge axis (the slot frame's y), anchored on the axis.
        let frame = Pose::from_parts(
            v3(hinge.anchor),
            rot(&hinge.orientation) * Rotation::from_rotation_z(std::f32::consts::FRAC_PI_2),
        );
        let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(link_pose[hinge.parent_link].inverse() * frame)
            .local_frame2(link_pose[h + 1].inverse() * frame)
            .contacts_enabled(false)
            .limits(JointAxis::AngX, [-range, range])
            .motor_model(JointAxis::AngX, MotorModel::ForceBased)
            .motor_position(JointAxis::AngX, 0.0, servo.kp as f32, servo.kd as f32)
            .motor_max_force(JointAxis::AngX, servo.effort as f32)
            .build();
        let handle = world
            .insert_multibody_joint(links[hinge.parent_link], links[h + 1], joint)
            .expect("a tree of links never closes a loop");
        joints.push(handle);
    }
    joints
}

impl RobotWorld {
    /// Builds the world with `body` standing at `start`.
    pub fn new(body: &Body, start: Pose2, config: &PhysicsConfig) -> Self {
        let geometry = ModuleGeometry::of(body);
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -9.81);
        world.integration_parameters.dt = (config.control_period / config.steps_per_control as f64) as f32;
        let ip = &mut world.integration_parameters;
        ip.num_solver_iterations = config.solver_iterations;
        ip.num_internal_pgs_iterations = config.pgs_iterations;
        ip.normalized_prediction_distance = config.prediction_distance as f32;
        ip.num_internal_stabilization_iterations = config.stabilization_iterations;
        ip.max_ccd_substeps = usize::from(config.ccd);
        let friction = config.friction as f32;
        // Ground: a 200 m x 200 m slab whose top face is z = 0.
        world.insert(
            RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -1.0)),
            ColliderBuilder::cuboid(100.0, 100.0, 1.0).friction(friction),
        );
        let place = if start.is_level() {
            Pose::from_parts(
                Vector::new(start.x as f32, start.y as f32, (-geometry.min_z()) as f32),
                Rotation::from_rotation_z(start.heading as f32),
            )
        } else {
            let lowest = geometry.min_z_tilted(start.roll, start.pitch);
            let tilt =
                Rotation::from_rotation_y(start.pitch as f32) * Rotation::from_rotation_x(start.roll as f32);
            Pose::from_parts(
                Vector::new(start.x as f32, start.y as f32, (-lowest) as f32),
                Rotation::from_rotation_z(start.heading as f32) * tilt,
            )
        };
        let mut links = Vec::with_capacity(geometry.links.len());
        for (origin, orientation) in &geometry.links {
            let pose = place * Pose::from_parts(v3(*origin), rot(orientation));
            let rb = RigidBodyBuilder::dynamic().pose(pose).can_sleep(false).build();
            links.push(world.insert_body(rb));
        }
        let link_pose: Vec<Pose> = geometry
            .links
            .iter()
            .map(|(o, r)| Pose::from_parts(v3(*o), rot(r)))
            .collect();
        let robot_colliders = robot_colliders(&mut world, &geometry, &links, &link_pose, config);
        let servo = *body.servo();
        let joints = hinge_joints(&mut world, &geometry, &links, &link_pose, &servo);
        if let Some(link) = world.multibody_joints.rigid_body_link(links[0]).copied() {
            let mb = world
                .multibody_joints
                .get_multibody_mut(link.multibody)
                .expect("the robot's multibody");
            mb.damping_mut().fill(0.0);
            mb.set_self_contacts_enabled(config.self_collision);
        }
        for &jh in &joints {
            let (mb, link_id) = world.multibody_joints.get_mut(jh).expect("joint just inserted");
            let dof = mb.link(link_id).expect("link").assembly_id();
            mb.armature_mut()[dof] = servo.armature as f32;
        }
        let n = joints.len();
        RobotWorld {
            world,
            links,
            joints,
            robot_colliders,
            setpoints: vec![0.0; n],
            commands: vec![0.0; n],
            angles: vec![0.0; n],
            velocities: vec![0.0; n],
            servo,
            config: config.clone(),
            time: 0.0,
        }
    }

    /// Sets the commanded hinge angles (rad), each as [`crate::body::Servo::clamp_command`]
    /// takes it.
    pub fn command(&mut self, targets: &[f64]) {
        for (c, &t) in self.commands.iter_mut().zip(targets) {
            *c = self.servo.clamp_command(t);
        }
    }

    /// Advances one control period.
    pub fn step(&mut self) {
        let dt = self.config.control_period / self.config.steps_per_control as f64;
        let max_step = self.servo.velocity * dt;
        let (kp, kd, vmax) = (self.servo.kp, self.servo.kd, self.servo.velocity);
        // Damping of the speed governor: full effort against a 10 % overspeed.
        let governor = (self.servo.effort / (0.1 * vmax)) as f32;
        for _ in 0..self.config.steps_per_control {
            for (i, &jh) in self.joints.iter().enumerate() {
                let sp = &mut self.setpoints[i];
                *sp += (self.commands[i] - *sp).clamp(-max_step, max_step);
                let (mb, link_id) = self.world.multibody_joints.get_mut(jh).expect("robot joint");
                let link = mb.link(link_id).expect("robot link");
                let (q, v) = (link.joint.coords()[3] as f64, mb.joint_velocity(link)[0] as f64);
                let push = kp * (*sp - q) - kd * v;
                let data = &mut mb.link_mut(link_id).expect("robot link").joint.data;
                if v.abs() >= vmax && push * v > 0.0 {
                    // At the speed limit and still pushing: hold the speed instead.
                    data.set_motor(JointAxis::AngX, 0.0, (vmax * v.signum()) as f32, 0.0, governor);
                } else {
                    data.set_motor(JointAxis::AngX, *sp as f32, 0.0, kp as f32, kd as f32);
                }
            }
            self.world.step();
        }
        self.time += self.config.control_period;
        for (i, &jh) in self.joints.iter().enumerate() {
            let (mb, link_id) = self.world.multibody_joints.get(jh).expect("robot joint");
            let link = mb.link(link_id).expect("robot link");
            self.angles[i] = link.joint.coords()[3] as f64;
            self.velocities[i] = mb.joint_velocity(link)[0] as f64;
        }
    }

    /// The physics steps per control period from now on (rapier's dt follows).
    pub fn set_steps_per_control(&mut self, steps: u32) {
        self.config.steps_per_control = steps.max(1);
        self.world.integration_parameters.dt =
            (self.config.control_period / self.config.steps_per_control as f64) as f32;
    }

    /// The physics steps per control period in force.
    pub fn steps_per_control(&self) -> u32 {
        self.config.steps_per_control
    }

    /// A copy of the changing state, to go back to with [`RobotWorld::restore`].
    pub fn snapshot(&self) -> WorldState {
        let w = &self.world;
        WorldState {
            islands: w.islands.clone(),
            broad_phase: w.broad_phase.clone(),
            narrow_phase: w.narrow_phase.clone(),
            bodies: w.bodies.clone(),
            colliders: w.colliders.clone(),
            multibody_joints: w.multibody_joints.clone(),
            setpoints: self.setpoints.clone(),
            commands: self.commands.clone(),
            angles: self.angles.clone(),
            velocities: self.velocities.clone(),
            time: self.time,
        }
    }

    /// Goes back to `state`. rapier's pipelines (workspaces only) start afresh, so the steps
    /// after a restore are a deterministic function of the state, though not bit-identical to
    /// the steps first taken from it.
    pub fn restore(&mut self, state: &WorldState) {
        let w = &mut self.world;
        w.islands = state.islands.clone();
        w.broad_phase = state.broad_phase.clone();
        w.narrow_phase = state.narrow_phase.clone();
        w.bodies = state.bodies.clone();
        w.colliders = state.colliders.clone();
        w.multibody_joints = state.multibody_joints.clone();
        w.physics_pipeline = PhysicsPipeline::new();
        w.collision_pipeline = CollisionPipeline::new();
        w.ccd_solver = CCDSolver::new();
        self.setpoints.clone_from(&state.setpoints);
        self.commands.clone_from(&state.commands);
        self.angles.clone_from(&state.angles);
        self.velocities.clone_from(&state.velocities);
        self.time = state.time;
    }

    /// Simulated time since the start (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Core position (m) and orientation as a quaternion `[x, y, z, w]`.
    pub fn core_pose(&self) -> ([f64; 3], [f64; 4]) {
        let p = self.world.bodies[self.links[0]].position();
        let t = p.translation;
        let q = p.rotation;
        (
            [t.x as f64, t.y as f64, t.z as f64],
            [q.x as f64, q.y as f64, q.z as f64, q.w as f64],
        )
    }

    /// Every rigid link's position (m) and orientation `[x, y, z, w]` in the world, in link
    /// order (the core's first, then hinge `h`'s servo at `h + 1`): the frames of the URDF's
    /// links ([`crate::urdf`]).
    pub fn link_poses(&self) -> Vec<([f64; 3], [f64; 4])> {
        self.links
            .iter()
            .map(|&h| {
                let p = self.world.bodies[h].position();
                let (t, q) = (p.translation, p.rotation);
                (
                    [t.x as f64, t.y as f64, t.z as f64],
                    [q.x as f64, q.y as f64, q.z as f64, q.w as f64],
                )
            })
            .collect()
    }

    /// Yaw of the core's forward direction (its front face normal) projected on the ground (rad).
    pub fn forward_yaw(&self) -> f64 {
        let f = self.forward_axis();
        (f.y as f64).atan2(f.x as f64)
    }

    fn forward_axis(&self) -> Vector {
        self.world.bodies[self.links[0]].position().rotation * Vector::X
    }

    /// Measured hinge angles (rad), in hinge order.
    pub fn joint_angles(&self) -> &[f64] {
        &self.angles
    }

    /// Measured hinge speeds (rad/s), in hinge order.
    pub fn joint_velocities(&self) -> &[f64] {
        &self.velocities
    }

    /// The servo set-points after the speed limit (rad).
    pub fn setpoints(&self) -> &[f64] {
        &self.setpoints
    }

    /// Signed angle (rad, positive left) and ground distance (m) from the core to `target` (x, y),
    /// or `None` while the core's forward axis points more than [`MAX_CAMERA_TILT`] above or below
    /// the horizon: a camera there sees sky or floor, and the yaw of a steep axis is noise (a
    /// core standing on its face flips it by pi from one step to the next).
    pub fn observe(&self, target: [f64; 2]) -> Option<TargetObservation> {
        let f = self.forward_axis();
        if (f.x as f64).hypot(f.y as f64) < MAX_CAMERA_TILT.cos() {
            return None;
        }
        let (p, _) = self.core_pose();
        let yaw = (f.y as f64).atan2(f.x as f64);
        Some(TargetObservation {
            angle: crate::math::angle_to([p[0], p[1]], yaw, target),
            distance: (target[0] - p[0]).hypot(target[1] - p[1]),
        })
    }

    /// Each rigid link's mass (kg) and principal moments of inertia (kg m², ascending), in
    /// link order (the core's first).
    pub fn link_masses(&self) -> Vec<(f64, [f64; 3])> {
        self.links
            .iter()
            .map(|&h| {
                let m = self.world.bodies[h].mass_properties().local_mprops;
                let i = m.principal_inertia();
                let mut moments = [i.x as f64, i.y as f64, i.z as f64];
                moments.sort_by(f64::total_cmp);
                (m.mass() as f64, moments)
            })
            .collect()
    }

    /// The guard: `Some` when the state is no longer physically meaningful.
    pub fn check(&self) -> Option<Invalid> {
        let mut worst_speed = 0.0f64;
        for &h in &self.links {
            let rb = &self.world.bodies[h];
            let (p, v, w) = (rb.position(), rb.linvel(), rb.angvel());
            if !(p.is_finite() && v.is_finite() && w.is_finite()) {
                return Some(Invalid::NonFinite);
            }
            worst_speed = worst_speed.max(v.length() as f64);
        }
        if worst_speed > self.config.max_speed {
            return Some(Invalid::Runaway { speed: worst_speed });
        }
        let lowest = self
            .robot_colliders
            .iter()
            .map(|&c| lowest_z(&self.world.colliders[c]))
            .fold(f64::INFINITY, f64::min);
        if -lowest > self.config.max_penetration {
            return Some(Invalid::Penetration { depth: -lowest });
        }
        None
    }
}
