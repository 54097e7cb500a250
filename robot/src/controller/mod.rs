//! The multi-brain controller of the paper's Fig. 3: a user-defined decision tree that picks one
//! of several named CPG brains (or `stop`) from what the robot observes.
//!
//! The trainer's evaluations, the in-process simulator and the ROS node all run this one
//! implementation.

mod decision_tree;
mod multi_brain;

pub use decision_tree::{
    ANY, Condition, DecisionTree, FOLLOW_EXIT, Fig3, HeldTimes, LostTimer, Observation, Righting, STOP,
    TargetObservation, Threshold, Transition, tilt_of,
};
pub use multi_brain::{Brain, ControlOutput, Controller, FOLLOW, MultiBrain, RIGHT, ROTATE};
