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
    // Between the points the curve follows the file's reading: the tanker's cubic,
    // above the straight line at 10 deg.
    let (lift10, _) = tanker().rudder.table.coefficients(10f64.to_radians());
    assert!(lift10 > 0.2401 * 10.0 / 15.0, "C_LR0(10) = {lift10}");
    close(
        find(10.0)[0].lift_coefficient,
        lift10 * 3.65,
        1e-12,
        "C_LR(10)",
    );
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
