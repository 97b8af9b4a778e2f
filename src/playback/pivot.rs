//! The pivot point: the point of the centreline whose lateral velocity v + x r
//! vanishes, x_p = -v / r from midship.

use crate::model::motion::ShipState;

/// Below |r| = 0.01 deg/s the pivot point is undefined: x_p = -v / r would run off
/// to infinity (and flip sides) each time the yaw rate passes zero.
pub const PIVOT_MIN_YAW_RATE_RAD_S: f64 = 0.01 * std::f64::consts::PI / 180.0;

/// x_p = -v / r, positive forward of midship; None where |r| is below the threshold.
pub fn pivot_point_m(state: &ShipState) -> Option<f64> {
    let r = state.r_rad_s;
    (r.abs() >= PIVOT_MIN_YAW_RATE_RAD_S && state.v_m_s.is_finite()).then(|| -state.v_m_s / r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lateral_velocity_vanishes_at_the_pivot_point() {
        let state = ShipState {
            u_m_s: 5.0,
            v_m_s: -1.0,
            r_rad_s: 0.01,
            ..ShipState::default()
        };
        let x = pivot_point_m(&state).unwrap_or(f64::NAN);
        assert!((x - 100.0).abs() < 1e-9);
        assert!((state.v_m_s + x * state.r_rad_s).abs() < 1e-12);
        let slow = ShipState {
            r_rad_s: 0.9 * PIVOT_MIN_YAW_RATE_RAD_S,
            ..state
        };
        assert_eq!(pivot_point_m(&slow), None);
    }
}
