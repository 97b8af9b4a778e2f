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

use crate::model::{Force3, Velocity};
use crate::model::ship::Ship;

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
        .delta_e_rad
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
mod tests {
    use super::*;
    use crate::ship::file::ShipFile;
    use crate::ship::io::load_ship_file;

    fn tanker_file() -> ShipFile {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml");
        match load_ship_file(&path) {
            Ok(file) => file,
            Err(e) => panic!("{e}"),
        }
    }

    fn tanker() -> Ship {
        Ship::from_file(&tanker_file())
    }

    fn close(actual: f64, expected: f64, tolerance: f64, what: &str) {
        assert!(
            (actual - expected).abs() <= tolerance,
            "{what}: {actual} is not within {tolerance} of {expected}"
        );
    }

    fn at(curves: &HullForceCurves, angle_deg: f64) -> HullForcePoint {
        match curves.points.iter().find(|p| p.angle_deg == angle_deg) {
            Some(p) => *p,
            None => panic!("no sample at {angle_deg} deg"),
        }
    }

    #[test]
    fn grids_span_the_paper_axes() {
        let ship = tanker();
        let drift = pure_drift(&ship);
        assert_eq!(drift.points.len(), 181);
        assert_eq!(drift.points[0].angle_deg, 0.0);
        assert_eq!(drift.points[180].angle_deg, 180.0);
        assert_eq!(pure_yaw(&ship).points.len(), 181);
        assert_eq!(zero_speed_cross_flow(&ship).points.len(), 181);
        let c = local_drag_coefficient(&ship);
        assert_eq!(c.points.len(), 201);
        assert_eq!(c.points[0].x_over_l, -1.0);
        assert_eq!(c.points[100].x_over_l, 0.0);
        assert_eq!(c.points[200].x_over_l, 1.0);
    }

    #[test]
    fn fig5_beam_on_drift_is_the_mean_drag_coefficient() {
        let ship = tanker();
        let p = at(&pure_drift(&ship), 90.0);
        // a0 + a8/9 = 0.207 + 3.218/9, from cross flow alone.
        let mean = 0.207 + 3.218 / 9.0;
        close(p.side_force.total(), 0.5646, 1e-4, "Y' total at 90 deg");
        close(p.side_force.total(), mean, 1e-12, "Y' total at 90 deg");
        close(
            p.side_force.cross_flow,
            p.side_force.total(),
            1e-12,
            "Y' cross flow",
        );
        close(p.side_force.lifting, 0.0, 1e-12, "Y' lifting at 90 deg");
        close(p.side_force.ideal_fluid, 0.0, 1e-12, "Y' ideal at 90 deg");
        // The moment at beam-on drift comes from the odd terms a7, a9 only:
        // N' = -(l/L)^2 (2 a7/9 + 2 a9/11) with v|v| = -V^2.
        let n = 0.25 * (2.0 * 5.31 / 9.0 + 2.0 * -6.732 / 11.0);
        close(p.yaw_moment.cross_flow, n, 1e-12, "N' cross flow at 90 deg");
        close(p.yaw_moment.total(), n, 1e-12, "N' total at 90 deg");
    }

    #[test]
    fn fig5_ideal_fluid_moment_is_the_munk_moment() {
        let file = tanker_file();
        let ship = Ship::from_file(&file);
        let d = &file.dimensions;
        let p = at(&pure_drift(&ship), 30.0);
        // N = (Y_vd - X_ud) u v with u = U cos b, v = -U sin b, m = rho Cb L B T:
        // N' = -(Y_vd'' - X_ud'') (2 Cb B / L) cos b sin b.
        let (sin_b, cos_b) = 30f64.to_radians().sin_cos();
        let munk = -(-0.781 + 0.0737) * (2.0 * d.Cb * d.B_m / d.Lpp_m) * cos_b * sin_b;
        close(
            p.yaw_moment.ideal_fluid,
            munk,
            1e-12,
            "Munk moment at 30 deg",
        );
        // By hand: 0.7073 * (2 * 0.805 * 47.5 / 290) * cos 30 sin 30 = 0.08077.
        close(
            p.yaw_moment.ideal_fluid,
            0.08077,
            1e-5,
            "Munk moment by hand",
        );
        close(
            p.side_force.ideal_fluid,
            0.0,
            1e-15,
            "no ideal-fluid Y in drift",
        );
        // Lifting by hand, Eqs. (30)-(31) with w = U sin b, q = U^2, D = d U sin b:
        // Y' = c cos^2 b sin b (1 + d sin^2 b), N' = -e cos^2 b sin b (1 + d sin^2 b).
        let brace = 1.0 + sin_b * sin_b;
        close(
            p.side_force.lifting,
            0.24 * cos_b * cos_b * sin_b * brace,
            1e-12,
            "Y' HL",
        );
        close(
            p.yaw_moment.lifting,
            -0.064 * cos_b * cos_b * sin_b * brace,
            1e-12,
            "N' HL",
        );
        // Cross flow: Y' = sin^2 b (a0 + a8/9).
        close(
            p.side_force.cross_flow,
            sin_b * sin_b * (0.207 + 3.218 / 9.0),
            1e-12,
            "Y' HC",
        );
    }

    #[test]
    fn fig5_moderate_drift_matches_the_paper() {
        // As the paper's Fig. 5 shows (docs/figures.md): near beta = 30-60 deg, the total
        // Y' is about 0.25-0.51 and N' about 0.05.
        let curves = pure_drift(&tanker());
        for beta in [30.0, 45.0, 60.0] {
            let p = at(&curves, beta);
            let y = p.side_force.total();
            let n = p.yaw_moment.total();
            assert!((0.25..=0.52).contains(&y), "Y' at {beta} deg = {y}");
            assert!((0.04..=0.06).contains(&n), "N' at {beta} deg = {n}");
        }
        // By hand, Y' = c cos^2 b sin b (1 + sin^2 b) + (a0 + a8/9) sin^2 b:
        // 30 deg: 0.1125 + 0.1411; 60 deg: 0.0909 + 0.4234.
        close(
            at(&curves, 30.0).side_force.total(),
            0.25364,
            1e-4,
            "Y' at 30 deg",
        );
        close(
            at(&curves, 60.0).side_force.total(),
            0.51435,
            1e-4,
            "Y' at 60 deg",
        );
        // Worked at 45 deg: Y' = 0.1273 + 0.2823, N' = 0.0933 - 0.0339 - 0.0055.
        let p = at(&curves, 45.0);
        close(p.side_force.total(), 0.40955, 1e-4, "Y' at 45 deg");
        close(p.yaw_moment.total(), 0.05382, 1e-4, "N' at 45 deg");
    }

    #[test]
    fn fig6_pure_yaw_at_zero_speed_is_cross_flow() {
        let file = tanker_file();
        let ship = Ship::from_file(&file);
        let curves = pure_yaw(&ship);
        let p = at(&curves, 90.0);
        // N' = -(l/L)^2 (a0/2 + a8/6) = -0.25 (0.1035 + 0.53633) = -0.15996.
        close(p.yaw_moment.total(), -0.15996, 1e-4, "N' at 90 deg");
        close(
            p.yaw_moment.total(),
            p.yaw_moment.cross_flow,
            1e-12,
            "cross flow only",
        );
        // Y' = -(l/L) (a7/5 + a9/6) = +0.0300 (the weak coupling of odd terms).
        close(
            p.side_force.total(),
            -0.5 * (5.31 / 5.0 - 6.732 / 6.0),
            1e-12,
            "Y'",
        );
        // The ideal fluid at 45 deg: X_ud'' m u r / ((rho/2) V^2 L T) with r l = u,
        // = X_ud'' (2 Cb B / L) (L / l) cos g sin g, and N_vd'' likewise times 1.
        let d = &file.dimensions;
        let mass_ratio = 2.0 * d.Cb * d.B_m / d.Lpp_m;
        let p = at(&curves, 45.0);
        close(
            p.side_force.ideal_fluid,
            -0.0737 * mass_ratio,
            1e-12,
            "Y' ideal",
        );
        close(
            p.yaw_moment.ideal_fluid,
            -0.0357 * mass_ratio,
            1e-12,
            "N' ideal",
        );
        // Nothing at gamma = 0 (straight ahead, no resistance in this figure).
        let p = at(&curves, 0.0);
        assert_eq!(p.side_force.total(), 0.0);
        assert_eq!(p.yaw_moment.total(), 0.0);
    }

    #[test]
    fn fig7_terms_sum_to_the_total() {
        let ship = tanker();
        let curves = zero_speed_cross_flow(&ship);
        assert_eq!(curves.coefficients, [0.207, 5.31, 3.218, -6.732]);
        assert_eq!(curves.exponents, [0, 7, 8, 9]);
        let side = ship.hull.dynamic_area_factor() * ship.approach_speed_m_s.powi(2);
        for p in &curves.points {
            let (sin_t, cos_t) = p.theta_deg.to_radians().sin_cos();
            let velocity = Velocity {
                u_m_s: 0.0,
                v_m_s: ship.approach_speed_m_s * cos_t,
                r_rad_s: ship.approach_speed_m_s * sin_t / ship.hull.half_length_m(),
            };
            let f = ship.cross_flow.forces(velocity, ship.hull);
            let what = format!("theta {}", p.theta_deg);
            close(p.side_force_total(), f.y_n / side, 1e-12, &what);
            close(
                p.yaw_moment_total(),
                f.n_n_m / (side * ship.hull.length_m),
                1e-12,
                &what,
            );
        }
        // Pure sway (theta = 0): Y' = -(a0 + a8/9), each even term its own share.
        let p = curves.points[0];
        close(p.side_force_total(), -0.564_556, 1e-6, "Y' at 0 deg");
        close(p.side_force_terms[0], -0.207, 1e-12, "a0 share");
        close(p.side_force_terms[2], -3.218 / 9.0, 1e-12, "a8 share");
        close(p.side_force_terms[1], 0.0, 1e-12, "a7 share");
        // Pure yaw (theta = 90 deg) agrees with Fig. 6 at gamma = 90 deg.
        close(curves.points[90].yaw_moment_total(), -0.15996, 1e-4, "N'");
        // The odd terms largely cancel: their N' shares at theta = 0 are
        // -(1/4)(2 a7/9) and -(1/4)(2 a9/11).
        close(
            p.yaw_moment_terms[1],
            -0.25 * 2.0 * 5.31 / 9.0,
            1e-12,
            "a7 N'",
        );
        close(
            p.yaw_moment_terms[3],
            -0.25 * 2.0 * -6.732 / 11.0,
            1e-12,
            "a9 N'",
        );
    }

    #[test]
    fn fig8_local_coefficient_and_mean() {
        let c = local_drag_coefficient(&tanker());
        close(c.mean, 0.564_556, 1e-6, "mean");
        // Ends: stern (x/l = -1) 0.207 - 5.31 + 3.218 + 6.732, bow 0.207 + 5.31 + 3.218 - 6.732.
        close(c.points[0].drag_coefficient, 4.847, 1e-12, "C(-1)");
        close(c.points[200].drag_coefficient, 2.003, 1e-12, "C(1)");
        close(c.points[100].drag_coefficient, 0.207, 1e-12, "C(0)");
        // The trapezoidal mean of the samples approaches a0 + a8/9.
        let h = 2.0 / DRAG_COEFFICIENT_INTERVALS as f64;
        let sum: f64 = c
            .points
            .windows(2)
            .map(|w| 0.5 * h * (w[0].drag_coefficient + w[1].drag_coefficient))
            .sum();
        close(sum / 2.0, c.mean, 2e-3, "trapezoidal mean");
    }

    #[test]
    fn fig9_propeller_curves() {
        let curves = propeller_characteristics(&tanker());
        let points = &curves.points;
        assert_eq!(points[0].eps_deg, -180.0);
        close(points[points.len() - 1].eps_deg, 180.0, 1e-12, "last eps");
        // 361 grid points plus the limit from below at eps = 0 and at 21 deg.
        assert_eq!(points.len(), 363);
        assert!(points.windows(2).all(|w| w[0].eps_deg <= w[1].eps_deg));
        let at_zero: Vec<&PropellerPoint> = points.iter().filter(|p| p.eps_deg == 0.0).collect();
        assert_eq!(at_zero.len(), 2);
        // From below, the four-quadrant form; at eps = 0 the first-quadrant fit.
        close(at_zero[0].thrust_coefficient, 0.099, 1e-12, "C_T*(0-)");
        close(at_zero[1].thrust_coefficient, 0.187, 1e-12, "C_T*(0)");
        close(
            at_zero[1].torque_coefficient_times_10,
            0.207,
            1e-12,
            "10 C_Q*(0)",
        );
        let value = |deg: f64| match points.iter().rev().find(|p| (p.eps_deg - deg).abs() < 1e-9) {
            Some(p) => p.thrust_coefficient,
            None => panic!("no sample at {deg}"),
        };
        close(value(90.0), -0.671, 1e-12, "C_T*(90)");
        close(value(-90.0), 0.671, 1e-12, "C_T*(-90)");
        close(value(180.0), -0.099, 1e-12, "C_T*(180)");
        close(value(-180.0), -0.099, 1e-12, "C_T*(-180)");
    }

    #[test]
    fn fig10_rudder_curves_at_half_slipstream() {
        let curves = rudder_characteristics(&tanker());
        assert_eq!(curves.slipstream_ratio, 0.5);
        let points = &curves.points;
        assert!(
            points
                .windows(2)
                .all(|w| w[0].delta_e_deg <= w[1].delta_e_deg)
        );
        let find = |deg: f64| -> Vec<RudderPoint> {
            points
                .iter()
                .filter(|p| (p.delta_e_deg - deg).abs() < 1e-9)
                .copied()
                .collect()
        };
        let p15 = find(15.0);
        assert_eq!(p15.len(), 1);
        close(
            p15[0].lift_coefficient,
            0.2401 * (1.0 + 5.3 / 2.0),
            1e-12,
            "C_LR(15)",
        );
        close(
            p15[0].drag_coefficient,
            0.0428 * (1.0 + 2.5 / 2.0),
            1e-12,
            "C_DR(15)",
        );
        // Every table breakpoint and its mirror image is sampled.
        for b in [0.0, 15.0, 30.0, 45.0, 50.0, 90.0] {
            assert!(!find(b).is_empty(), "breakpoint {b}");
            assert!(!find(180.0 - b).is_empty(), "mirror {}", 180.0 - b);
        }
        let p45 = find(45.0);
        close(p45[0].lift_coefficient, 0.5789 * 3.65, 1e-12, "stall peak");
        // Lift jumps sign at 90 deg (flow from astern): both values are there.
        let p90 = find(90.0);
        assert_eq!(p90.len(), 2);
        close(p90[0].lift_coefficient, 0.0329 * 3.65, 1e-12, "C_LR(90-)");
        close(p90[1].lift_coefficient, -0.0329 * 3.65, 1e-12, "C_LR(90+)");
        close(p90[0].drag_coefficient, 0.5096 * 2.25, 1e-12, "C_DR(90)");
        let p135 = find(135.0);
        close(p135[0].lift_coefficient, -0.5789 * 3.65, 1e-12, "C_LR(135)");
        let p180 = find(180.0);
        close(p180[0].lift_coefficient, 0.0, 1e-12, "C_LR(180)");
        close(p180[0].drag_coefficient, 0.0, 1e-12, "C_DR(180)");
    }

    #[test]
    fn breaks_outside_the_grid_and_empty_grids_are_harmless() {
        let plain = |x: f64| Abscissa {
            display: x,
            argument: x,
        };
        let out = sample_with_breaks(&[], &[plain(0.0)], |x| [x]);
        assert!(out.is_empty());
        let grid = [plain(0.0), plain(1.0)];
        let out = sample_with_breaks(&grid, &[plain(5.0), plain(f64::NAN)], |x| [x]);
        assert_eq!(out, vec![(0.0, [0.0]), (1.0, [1.0])]);
        // A step at 0.5: below, at, and (equal to at) above.
        let step = |x: f64| [if x < 0.5 { 0.0 } else { 1.0 }];
        let out = sample_with_breaks(&grid, &[plain(0.5)], step);
        assert_eq!(
            out,
            vec![(0.0, [0.0]), (0.5, [0.0]), (0.5, [1.0]), (1.0, [1.0])]
        );
    }
}
