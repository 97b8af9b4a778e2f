//! Figs. 9 and 10: the four-quadrant propeller characteristics (Eqs. (40)-(44)) and
//! the rudder's lift and drag coefficients (Eqs. (55)-(56), Table 3).

use crate::force_curves;
use crate::model::ship::Ship;
use crate::plot::figure::{Axis, Dash, Figure, LegendPosition, Panel, Series};

use super::style;

/// Quadrant boundaries of eps = atan2(u_p, 0.7 pi n D), Eq. (40): I 0..90 (ahead,
/// propeller ahead), II 90..180 (ahead, propeller astern), III -180..-90 (astern,
/// propeller astern), IV -90..0 (astern, propeller ahead).
const QUADRANT_BOUNDARIES_DEG: [f64; 3] = [-90.0, 0.0, 90.0];

/// Adds unlabelled vertical lines at `xs` spanning the panel's data.
fn add_vertical_lines(panel: &mut Panel, xs: &[f64]) {
    let [lo, hi] = style::y_extent(&panel.series).unwrap_or([-1.0, 1.0]);
    let lines: Vec<Series> = xs
        .iter()
        .map(|&x| style::vertical_line(x, lo.min(0.0), hi.max(0.0)))
        .collect();
    // Behind the curves: drawn first.
    panel.series.splice(0..0, lines);
}

/// Fig. 9: C_T* and 10 C_Q* against eps from -180 to 180 deg.
pub fn fig9(ship: &Ship) -> Figure {
    let curves = force_curves::propeller_characteristics(ship);
    let mut panel = Panel::new(
        "Propeller thrust and torque, quadrants III | IV | I | II",
        Axis::with_range(
            "advance angle eps = atan(u_p / 0.7 pi n D) (deg)",
            -180.0,
            180.0,
        )
        .with_tick_step(45.0),
        Axis::new("C_T*, 10 C_Q*"),
    );
    panel.series.push(Series {
        label: "C_T* (thrust)".to_string(),
        points: curves
            .points
            .iter()
            .map(|p| [p.eps_deg, p.thrust_coefficient])
            .collect(),
        style: style::total(),
    });
    panel.series.push(Series {
        label: "10 C_Q* (torque)".to_string(),
        points: curves
            .points
            .iter()
            .map(|p| [p.eps_deg, p.torque_coefficient_times_10])
            .collect(),
        style: style::component(Dash::LongDash),
    });
    add_vertical_lines(&mut panel, &QUADRANT_BOUNDARIES_DEG);
    panel.reference_lines.push((0.0, style::reference()));
    panel.legend = LegendPosition::TopRight;
    Figure::new(
        format!(
            "Fig. 9  Thrust and torque characteristics of the propeller: {}",
            ship.name
        ),
        1,
        vec![panel],
    )
}

/// Fig. 10: C_LR and C_DR against delta_e = 0..180 deg at u_p / ubar_R = 1/2;
/// beyond 90 deg the flow comes from astern (mirrored table).
pub fn fig10(ship: &Ship) -> Figure {
    let curves = force_curves::rudder_characteristics(ship);
    let mut panel = Panel::new(
        format!(
            "Rudder lift and drag at u_p / ubar_R = {}",
            curves.slipstream_ratio
        ),
        Axis::with_range("effective rudder angle delta_e (deg)", 0.0, 180.0).with_tick_step(30.0),
        Axis::new("C_LR, C_DR"),
    );
    panel.series.push(Series {
        label: "C_LR (lift)".to_string(),
        points: curves
            .points
            .iter()
            .map(|p| [p.delta_e_deg, p.lift_coefficient])
            .collect(),
        style: style::total(),
    });
    panel.series.push(Series {
        label: "C_DR (drag)".to_string(),
        points: curves
            .points
            .iter()
            .map(|p| [p.delta_e_deg, p.drag_coefficient])
            .collect(),
        style: style::component(Dash::LongDash),
    });
    add_vertical_lines(&mut panel, &[90.0]);
    panel.reference_lines.push((0.0, style::reference()));
    panel.legend = LegendPosition::TopRight;
    Figure::new(
        format!(
            "Fig. 10  Lift and drag characteristics of the rudder: {}",
            ship.name
        ),
        1,
        vec![panel],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::figures::test_support::tanker;

    #[test]
    fn fig9_curves_and_quadrant_lines() {
        let figure = fig9(&tanker());
        let panel = &figure.panels[0];
        assert_eq!(panel.x.range, Some([-180.0, 180.0]));
        let (lines, curves) = panel.series.split_at(3);
        for (line, x) in lines.iter().zip(QUADRANT_BOUNDARIES_DEG) {
            assert!(line.label.is_empty());
            assert!(line.points.iter().all(|p| p[0] == x));
            // Spans the curves' extent (10 C_Q* reaches -0.824 and 0.824).
            assert!(line.points[0][1] <= -0.82 && line.points[1][1] >= 0.82);
        }
        assert_eq!(curves[0].label.split(' ').next(), Some("C_T*"));
        assert_eq!(curves[0].points.len(), 363);
        // C_T*(0) = 0.187 (after the limit from below, 0.099, at the same eps).
        let at_zero: Vec<f64> = curves[0]
            .points
            .iter()
            .filter(|p| p[0] == 0.0)
            .map(|p| p[1])
            .collect();
        assert_eq!(at_zero.len(), 2);
        assert!((at_zero[1] - 0.187).abs() < 1e-12);
        assert!((at_zero[0] - 0.099).abs() < 1e-12);
    }

    #[test]
    fn fig10_curves_at_half_slipstream() {
        let figure = fig10(&tanker());
        let panel = &figure.panels[0];
        assert_eq!(panel.x.range, Some([0.0, 180.0]));
        assert!(panel.title.contains("0.5"));
        let lift = &panel.series[1];
        assert_eq!(lift.label, "C_LR (lift)");
        let at_15 = lift.points.iter().find(|p| (p[0] - 15.0).abs() < 1e-9);
        let value = at_15.map_or(f64::NAN, |p| p[1]);
        assert!((value - 0.2401 * (1.0 + 5.3 / 2.0)).abs() < 1e-12);
        // The vertical line at 90 deg spans the lift's range down to about -2.11.
        assert!(panel.series[0].points[0][1] < -2.1);
    }
}
