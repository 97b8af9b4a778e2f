//! The machinery of Sect. 2.3: steering gear and steam turbine; and the live mode's
//! engine telegraph.

pub mod steering_gear;
pub mod telegraph;
pub mod turbine;
