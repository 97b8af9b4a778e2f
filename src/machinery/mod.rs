//! The machinery of Sect. 2.3: steering gear and steam turbine.

pub mod steering_gear;
pub mod turbine;
