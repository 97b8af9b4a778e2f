//! A run replayed instant by instant: the state and each mechanism's force at any
//! time (interpolated on the history), where each force acts along the hull, the
//! pivot point and a readout. No drawing: the plot engine's playback figure and the
//! animation build on this, and so can any other front end.

pub mod arrows;
pub mod centre_of_action;
pub mod instant;
pub mod mechanism;
pub mod pivot;
pub mod readout;

pub use arrows::{ForceArrow, force_arrows};
pub use centre_of_action::{ActionPoint, LargestForces, Significance, centre_of_action};
pub use instant::{Instant, MechanismForces, instant_at};
pub use mechanism::Mechanism;
pub use pivot::{PIVOT_MIN_YAW_RATE_RAD_S, pivot_point_m};
pub use readout::Readout;
