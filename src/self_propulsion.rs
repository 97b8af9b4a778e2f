//! The self-propulsion point: the propeller rate that balances the surge force in steady
//! straight motion, and the steam rate whose engine torque balances the propeller's.

use std::f64::consts::PI;

use thiserror::Error;

use crate::condition::Condition;
use crate::model::Velocity;
use crate::model::forces::{self, ForceInputs};
use crate::model::ship::Ship;
use crate::roots::find_root;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfPropulsionPoint {
    pub speed_m_s: f64,
    pub shaft_rate_rps: f64,
    /// Thrust and torque of one propeller (and shaft).
    pub thrust_n: f64,
    pub propeller_torque_n_m: f64,
    /// q* whose engine torque equals the propeller torque at this rate, Eq. (58).
    pub steam_fraction: f64,
    /// Delivered power as a fraction of the rated power, all shafts together.
    pub power_fraction: f64,
    /// The power of all shafts as a fraction of one turbine's rated power: the paper's
    /// count for the twin-screw container carrier ("30% rated power" at 28% steam,
    /// Sect. 3.3). Equal to `power_fraction` for one shaft.
    pub power_fraction_of_one_turbine: f64,
}

#[derive(Debug, Error, Clone, PartialEq)]
pub enum SelfPropulsionError {
    #[error("no propeller rate up to {max_rpm:.0} RPM balances the resistance at {speed_kn:.2} kn")]
    NoRate { speed_kn: f64, max_rpm: f64 },
    #[error("the turbine cannot deliver the propeller torque at {rpm:.1} RPM with any steam rate")]
    NoSteam { rpm: f64 },
}

/// Steady straight motion at speed u and shaft rate n, rudder amidships.
fn straight_ahead(speed_m_s: f64, shaft_rate_rps: f64) -> ForceInputs {
    ForceInputs {
        velocity: Velocity {
            u_m_s: speed_m_s,
            v_m_s: 0.0,
            r_rad_s: 0.0,
        },
        shaft_rate_rps,
        rudder_angle_rad: 0.0,
    }
}

/// Solves X(u, n) = 0 for n >= 0 at the given speed, then Eq. (58) for the steam rate.
pub fn self_propulsion_point(
    ship: &Ship,
    condition: Condition,
    speed_m_s: f64,
) -> Result<SelfPropulsionPoint, SelfPropulsionError> {
    let rated = ship.turbine.rated_rate_rps;
    let surge = |n: f64| {
        forces::evaluate(ship, condition.scale(), &straight_ahead(speed_m_s, n))
            .total()
            .x_n
    };
    // Widen the bracket up to ten times the rated rate before giving up.
    let mut upper = rated;
    while surge(upper) < 0.0 && upper < 10.0 * rated {
        upper *= 1.5;
    }
    let tolerance = 1e-12 * rated;
    let shaft_rate_rps = if speed_m_s == 0.0 {
        0.0
    } else {
        find_root(surge, 0.0, upper, tolerance).ok_or(SelfPropulsionError::NoRate {
            speed_kn: crate::units::m_s_to_knots(speed_m_s),
            max_rpm: crate::units::rps_to_rpm(upper),
        })?
    };
    let inputs = straight_ahead(speed_m_s, shaft_rate_rps);
    let state = forces::evaluate(ship, condition.scale(), &inputs).propeller_state;
    let steam_fraction = ship
        .turbine
        .steam_fraction_for(state.torque_n_m, shaft_rate_rps)
        .ok_or(SelfPropulsionError::NoSteam {
            rpm: crate::units::rps_to_rpm(shaft_rate_rps),
        })?;
    let shaft_power_w = 2.0 * PI * shaft_rate_rps * state.torque_n_m;
    Ok(SelfPropulsionPoint {
        speed_m_s,
        shaft_rate_rps,
        thrust_n: state.thrust_n,
        propeller_torque_n_m: state.torque_n_m,
        steam_fraction,
        // Each shaft delivers 2 pi n Q against its own turbine's rating.
        power_fraction: shaft_power_w / ship.turbine.rated_power_w,
        power_fraction_of_one_turbine: f64::from(ship.propeller.count) * shaft_power_w
            / ship.turbine.rated_power_w,
    })
}
