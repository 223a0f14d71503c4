//! A successful trial as the continual learner's trial hands it over, before it is kept: in a
//! file of its own so that the learner, which keeps it, and the trial, which makes it, do not
//! import each other.

use crate::env::Odometry;
use crate::replay::Experience;

/// A successful trial, before it is kept: its decisions, and the robot's odometry at each
/// where the task reports it and loops are erased or detours cut.
pub(super) struct Success {
    pub memory: Vec<Experience>,
    pub poses: Vec<Odometry>,
}
