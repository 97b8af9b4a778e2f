//! The data behind the paper's force-breakdown figures (Figs. 5-10), computed from a
//! ship's current coefficients. Pure functions of a [`Ship`]; the plot front end
//! (`crate::plot`) draws them, this module knows nothing about drawing.
//!
//! Figs. 5-7 show the hull's steady hydrodynamic forces only: no propeller, no rudder,
//! no resistance and no inertia terms (m u r). Forces are made dimensionless with the
//! stagnation pressure of the resultant speed V, Y' = Y / ((rho/2) V^2 L T) and
//! N' = N / ((rho/2) V^2 L^2 T), with L = Lpp and T the mean draft. Every mechanism is
//! homogeneous of degree two in (u, v, r l), so the coefficients do not depend on the
//! speed chosen; the ship's approach speed is used.
//!
//! Angles are computed in radians and reported in degrees (fields named `_deg`),
//! because these curves exist to be displayed against the paper's axes.

use std::f64::consts::PI;

use crate::model::ship::Ship;

pub mod rudder_table;
use crate::model::{Force3, Velocity};

/// Step of the angle grids of Figs. 5, 6, 7, 9 and 10.
pub const ANGLE_STEP_DEG: f64 = 1.0;
/// Number of intervals of the x/l grid of Fig. 8 over -1..1.
pub const DRAG_COEFFICIENT_INTERVALS: usize = 200;
/// The ratio u_p / ubar_R at which Fig. 10 shows the rudder coefficients, Eqs. (55)-(56).
pub const FIG10_SLIPSTREAM_RATIO: f64 = 0.5;

/// Shares of one dimensionless force coefficient by mechanism (Figs. 5 and 6).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MechanismShares {
    /// Velocity terms of Eqs. (19)-(20): X_ud u r in Y; N_vd u r + (Y_vd - X_ud) u v in N.
    pub ideal_fluid: f64,
    /// Eqs. (30)-(31).
    pub lifting: f64,
    /// Eqs. (32)-(33).
    pub cross_flow: f64,
}

impl MechanismShares {
    pub fn total(&self) -> f64 {
        self.ideal_fluid + self.lifting + self.cross_flow
    }
}

/// One angle of Fig. 5 (drift angle beta) or Fig. 6 (yaw-rate angle gamma).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullForcePoint {
    pub angle_deg: f64,
    /// Y' = Y / ((rho/2) V^2 L T).
    pub side_force: MechanismShares,
    /// N' = N / ((rho/2) V^2 L^2 T).
    pub yaw_moment: MechanismShares,
}

/// Sampled curves of Fig. 5 or Fig. 6, in increasing angle from 0 to 180 deg.
#[derive(Debug, Clone, PartialEq)]
pub struct HullForceCurves {
    pub points: Vec<HullForcePoint>,
}

/// One angle theta = atan(r l / v) of Fig. 7 (u = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossFlowTermPoint {
    pub theta_deg: f64,
    /// Y' of each term a_k (x/l)^k of Eq. (35), in the order of
    /// [`crate::model::cross_flow::TERM_EXPONENTS`] (a0, a7, a8, a9).
    pub side_force_terms: [f64; 4],
    /// N' of each term, same order.
    pub yaw_moment_terms: [f64; 4],
}

impl CrossFlowTermPoint {
    pub fn side_force_total(&self) -> f64 {
        self.side_force_terms.iter().sum()
    }

    pub fn yaw_moment_total(&self) -> f64 {
        self.yaw_moment_terms.iter().sum()
    }
}

/// Sampled curves of Fig. 7, theta from 0 to 180 deg.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossFlowTermCurves {
    /// a0, a7, a8, a9 of Eq. (35), for the legend.
    pub coefficients: [f64; 4],
    /// Their exponents 0, 7, 8, 9.
    pub exponents: [i32; 4],
    pub points: Vec<CrossFlowTermPoint>,
}

/// One station of Fig. 8.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DragCoefficientPoint {
    /// x/l, +1 at the forward end (x forward, l = L/2).
    pub x_over_l: f64,
    /// C(x/l) of Eq. (35).
    pub drag_coefficient: f64,
}

/// Fig. 8: the local cross-flow drag coefficient along the hull and its mean.
#[derive(Debug, Clone, PartialEq)]
pub struct DragCoefficientCurve {
    pub points: Vec<DragCoefficientPoint>,
    /// The mean over the length, a0 + a8/9.
    pub mean: f64,
}

/// One advance angle of Fig. 9.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropellerPoint {
    /// eps of Eq. (40), -180..180 deg.
    pub eps_deg: f64,
    /// C_T*(eps), Eqs. (41), (43).
    pub thrust_coefficient: f64,
    /// 10 C_Q*(eps), Eqs. (42), (44), as the paper plots it.
    pub torque_coefficient_times_10: f64,
}

/// Fig. 9, eps from -180 to 180 deg. Where the composite fit of Eqs. (43)-(44) jumps
/// (at eps = 0 and at the end of the first-quadrant fit), two points share the same
/// eps: the limit from below, then the value there (and the limit from above if it
/// differs), so that the drawn curve steps vertically.
#[derive(Debug, Clone, PartialEq)]
pub struct PropellerCurves {
    pub points: Vec<PropellerPoint>,
}

/// One effective rudder angle of Fig. 10.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RudderPoint {
    /// delta_e, 0..180 deg.
    pub delta_e_deg: f64,
    /// C_LR = (1 + k_LR ratio) C_LR0(delta_e), Eq. (55).
    pub lift_coefficient: f64,
    /// C_DR = (1 + k_DR ratio) C_DR0(delta_e), Eq. (56).
    pub drag_coefficient: f64,
}

/// Fig. 10 at u_p / ubar_R = [`FIG10_SLIPSTREAM_RATIO`]. Every breakpoint of the
/// rudder table (and its mirror image 180 deg - delta_e) is a sample; where the
/// mirrored table jumps (lift at 90 deg) both one-sided values are given.
#[derive(Debug, Clone, PartialEq)]
pub struct RudderCurves {
    pub slipstream_ratio: f64,
    pub points: Vec<RudderPoint>,
}

/// The speed V of Figs. 5-7: the approach speed, or 1 m/s if that is not positive.
fn reference_speed_m_s(ship: &Ship) -> f64 {
    let u = ship.approach_speed_m_s;
    if u.is_finite() && u > 0.0 { u } else { 1.0 }
}

/// The 0..180 deg grid of Figs. 5-7 and 10, in degrees.
fn half_circle_deg() -> impl Iterator<Item = f64> {
    let steps = (180.0 / ANGLE_STEP_DEG).round() as usize;
    (0..=steps).map(|i| i as f64 * ANGLE_STEP_DEG)
}

/// (rho/2) V^2 L T and (rho/2) V^2 L^2 T.
fn scales(ship: &Ship, speed_m_s: f64) -> (f64, f64) {
    let side = ship.hull.dynamic_area_factor() * speed_m_s * speed_m_s;
    (side, side * ship.hull.length_m)
}

/// The hull's steady forces by mechanism at one velocity, made dimensionless.
fn hull_point(ship: &Ship, angle_deg: f64, velocity: Velocity, speed_m_s: f64) -> HullForcePoint {
    let (side, moment) = scales(ship, speed_m_s);
    let ideal = ship.ideal_fluid.velocity_forces(velocity);
    let lifting = ship.hull_lifting.forces(velocity, ship.hull);
    let cross = ship.cross_flow.forces(velocity, ship.hull);
    let shares = |pick: fn(&Force3) -> f64, scale: f64| MechanismShares {
        ideal_fluid: pick(&ideal) / scale,
        lifting: pick(&lifting) / scale,
        cross_flow: pick(&cross) / scale,
    };
    HullForcePoint {
        angle_deg,
        side_force: shares(|f| f.y_n, side),
        yaw_moment: shares(|f| f.n_n_m, moment),
    }
}

/// Fig. 5, pure drift: u = U cos beta, v = -U sin beta, r = 0, beta = 0..180 deg
/// (beta = atan2(-v, u), so beta > 0 is drift to port). The ideal-fluid part of Y is
/// zero here and that of N is the Munk moment (Y_vd - X_ud) u v of Eq. (20).
pub fn pure_drift(ship: &Ship) -> HullForceCurves {
    let speed = reference_speed_m_s(ship);
    let points = half_circle_deg()
        .map(|beta_deg| {
            let (sin_b, cos_b) = beta_deg.to_radians().sin_cos();
            let velocity = Velocity {
                u_m_s: speed * cos_b,
                v_m_s: -speed * sin_b,
                r_rad_s: 0.0,
            };
            hull_point(ship, beta_deg, velocity, speed)
        })
        .collect();
    HullForceCurves { points }
}

/// Fig. 6, pure yaw: u = V cos gamma, r l = V sin gamma, v = 0, gamma = 0..180 deg,
/// l = L/2. The ideal-fluid parts are X_ud u r in Y (Eq. (19)) and N_vd u r in N
/// (Eq. (20)).
pub fn pure_yaw(ship: &Ship) -> HullForceCurves {
    let speed = reference_speed_m_s(ship);
    let half_length = ship.hull.half_length_m();
    let points = half_circle_deg()
        .map(|gamma_deg| {
            let (sin_g, cos_g) = gamma_deg.to_radians().sin_cos();
            let velocity = Velocity {
                u_m_s: speed * cos_g,
                v_m_s: 0.0,
                r_rad_s: speed * sin_g / half_length,
            };
            hull_point(ship, gamma_deg, velocity, speed)
        })
        .collect();
    HullForceCurves { points }
}

/// Fig. 7, cross flow at zero forward speed: u = 0, v = V cos theta,
/// r l = V sin theta, theta = atan(r l / v) = 0..180 deg; each term of Eq. (35)
/// separately (Eqs. (32)-(33) are linear in the a_k).
pub fn zero_speed_cross_flow(ship: &Ship) -> CrossFlowTermCurves {
    let speed = reference_speed_m_s(ship);
    let half_length = ship.hull.half_length_m();
    let (side, moment) = scales(ship, speed);
    let points = half_circle_deg()
        .map(|theta_deg| {
            let (sin_t, cos_t) = theta_deg.to_radians().sin_cos();
            let velocity = Velocity {
                u_m_s: 0.0,
                v_m_s: speed * cos_t,
                r_rad_s: speed * sin_t / half_length,
            };
            let terms = ship.cross_flow.term_forces(velocity, ship.hull);
            CrossFlowTermPoint {
                theta_deg,
                side_force_terms: terms.map(|f| f.y_n / side),
                yaw_moment_terms: terms.map(|f| f.n_n_m / moment),
            }
        })
        .collect();
    CrossFlowTermCurves {
        coefficients: ship.cross_flow.coefficients,
        exponents: crate::model::cross_flow::TERM_EXPONENTS,
        points,
    }
}

/// Fig. 8: C(x/l) of Eq. (35) over x/l = -1..1 and its mean a0 + a8/9.
pub fn local_drag_coefficient(ship: &Ship) -> DragCoefficientCurve {
    let n = DRAG_COEFFICIENT_INTERVALS;
    let points = (0..=n)
        .map(|i| {
            let x_over_l = 2.0 * i as f64 / n as f64 - 1.0;
            DragCoefficientPoint {
                x_over_l,
                drag_coefficient: ship.cross_flow.local_drag_coefficient(x_over_l),
            }
        })
        .collect();
    DragCoefficientCurve {
        points,
        mean: ship.cross_flow.mean_drag_coefficient(),
    }
}

/// Fig. 9: C_T* and 10 C_Q* of Eqs. (41)-(44) for eps = -180..180 deg.
pub fn propeller_characteristics(ship: &Ship) -> PropellerCurves {
    let thrust = ship.propeller.thrust_coefficient;
    let torque = ship.propeller.torque_coefficient;
    let steps = (180.0 / ANGLE_STEP_DEG).round() as i64;
    let grid: Vec<Abscissa> = (-steps..=steps)
        .map(|i| Abscissa::degrees(i as f64 * ANGLE_STEP_DEG))
        .collect();
    // The composite fit switches forms at eps = 0 and at the fits' upper limits.
    let breaks = [0.0, thrust.low_eps_limit_rad, torque.low_eps_limit_rad].map(Abscissa::radians);
    let points = sample_with_breaks(&grid, &breaks, |eps| {
        [thrust.value(eps), 10.0 * torque.value(eps)]
    })
    .into_iter()
    .map(|(eps, [ct, cq10])| PropellerPoint {
        eps_deg: eps,
        thrust_coefficient: ct,
        torque_coefficient_times_10: cq10,
    })
    .collect();
    PropellerCurves { points }
}

/// Fig. 10: C_LR and C_DR of Eqs. (55)-(56) at u_p / ubar_R = 1/2 for
/// delta_e = 0..180 deg: (1 + k_LR/2) C_LR0 and (1 + k_DR/2) C_DR0.
pub fn rudder_characteristics(ship: &Ship) -> RudderCurves {
    let rudder = &ship.rudder;
    let ratio = FIG10_SLIPSTREAM_RATIO;
    let lift_factor = 1.0 + rudder.k_lr * ratio;
    let drag_factor = 1.0 + rudder.k_dr * ratio;
    let grid: Vec<Abscissa> = half_circle_deg().map(Abscissa::degrees).collect();
    // Table breakpoints and their mirror images for flow from astern.
    let breaks: Vec<Abscissa> = rudder
        .table
        .angles_rad()
        .iter()
        .flat_map(|&b| [b, PI - b])
        .map(Abscissa::radians)
        .collect();
    let points = sample_with_breaks(&grid, &breaks, |delta_e| {
        let (lift, drag) = rudder.table.coefficients(delta_e);
        [lift_factor * lift, drag_factor * drag]
    })
    .into_iter()
    .map(|(delta_e, [lift, drag])| RudderPoint {
        delta_e_deg: delta_e,
        lift_coefficient: lift,
        drag_coefficient: drag,
    })
    .collect();
    RudderCurves {
        slipstream_ratio: ratio,
        points,
    }
}

/// Whether two samples differ enough to show as a step.
fn differs<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
    a.iter()
        .zip(b)
        .any(|(x, y)| (x - y).abs() > 1e-9 * x.abs().max(y.abs()).max(1.0))
}

/// An abscissa as displayed (degrees, say) and as evaluated (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Abscissa {
    display: f64,
    argument: f64,
}

impl Abscissa {
    fn degrees(angle_deg: f64) -> Self {
        Self {
            display: angle_deg,
            argument: angle_deg.to_radians(),
        }
    }

    fn radians(angle_rad: f64) -> Self {
        Self {
            display: angle_rad.to_degrees(),
            argument: angle_rad,
        }
    }
}

/// Samples `f` on `grid` (ascending) and exactly at each break inside the grid's
/// span. Where `f` jumps at a break, its one-sided limits (evaluated one ulp away)
/// are added at the break's abscissa, so that a polyline through the result shows
/// the step instead of a slanted segment. Returns (displayed x, f) in ascending x.
fn sample_with_breaks<const N: usize>(
    grid: &[Abscissa],
    breaks: &[Abscissa],
    f: impl Fn(f64) -> [f64; N],
) -> Vec<(f64, [f64; N])> {
    let finite = |a: &Abscissa| a.display.is_finite() && a.argument.is_finite();
    let mut xs: Vec<(Abscissa, bool)> = grid
        .iter()
        .filter(|a| finite(a))
        .map(|a| (*a, false))
        .collect();
    let (Some(first), Some(last)) = (
        xs.iter().map(|(a, _)| a.argument).reduce(f64::min),
        xs.iter().map(|(a, _)| a.argument).reduce(f64::max),
    ) else {
        return Vec::new();
    };
    xs.extend(
        breaks
            .iter()
            .filter(|b| finite(b) && b.argument >= first && b.argument <= last)
            .map(|b| (*b, true)),
    );
    xs.sort_by(|a, b| a.0.argument.total_cmp(&b.0.argument));
    // Points within rounding of each other merge; a break wins over a grid point.
    xs.dedup_by(|later, earlier| {
        if (later.0.argument - earlier.0.argument).abs() > 1e-12 {
            return false;
        }
        if later.1 && !earlier.1 {
            *earlier = *later;
        }
        true
    });
    let mut out = Vec::with_capacity(xs.len() + 2 * breaks.len());
    for (x, is_break) in xs {
        let value = f(x.argument);
        if is_break && x.argument > first {
            let below = f(x.argument.next_down());
            if differs(&below, &value) {
                out.push((x.display, below));
            }
        }
        out.push((x.display, value));
        if is_break && x.argument < last {
            let above = f(x.argument.next_up());
            if differs(&above, &value) {
                out.push((x.display, above));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests;
