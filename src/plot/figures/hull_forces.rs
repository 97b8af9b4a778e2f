//! Figs. 5-7: the hull's steady side force and yaw moment split by mechanism (pure
//! drift, pure yaw) and by cross-flow polynomial term (zero forward speed), from the
//! curves of [`crate::force_curves`].

use crate::force_curves::{
    self, CrossFlowTermCurves, HullForceCurves, HullForcePoint, MechanismShares,
};
use crate::model::ship::Ship;
use crate::plot::color::Color;
use crate::plot::figure::{Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series};

use super::style;

/// Picks one mechanism's share.
type Share = fn(&MechanismShares) -> f64;

/// The paper's line styles (Sect. 2.2.2-2.2.4): ideal fluid long-dashed, lifting
/// short-dashed, cross flow dash-dotted, total solid.
const MECHANISMS: [(&str, Dash, Share); 3] = [
    ("Ideal fluid effects", Dash::LongDash, |s| s.ideal_fluid),
    ("Lifting effects", Dash::ShortDash, |s| s.lifting),
    ("Cross flow effects", Dash::DashDot, |s| s.cross_flow),
];

/// Series ideal fluid, lifting, cross flow and total of one coefficient.
fn mechanism_series(
    curves: &HullForceCurves,
    pick: fn(&HullForcePoint) -> MechanismShares,
) -> Vec<Series> {
    let points_of = |value: &dyn Fn(&MechanismShares) -> f64| -> Vec<[f64; 2]> {
        curves
            .points
            .iter()
            .map(|p| [p.angle_deg, value(&pick(p))])
            .collect()
    };
    let mut series: Vec<Series> = MECHANISMS
        .iter()
        .map(|(label, dash, value)| Series {
            label: (*label).to_string(),
            points: points_of(value),
            style: style::component(*dash),
        })
        .collect();
    series.push(Series {
        label: "Total".to_string(),
        points: points_of(&MechanismShares::total),
        style: style::total(),
    });
    series
}

/// The 0..180 deg axis of Figs. 5-7 (the paper ticks it every 30 deg).
fn angle_axis(label: &str) -> Axis {
    Axis::with_range(label, 0.0, 180.0).with_tick_step(30.0)
}

/// A panel with a zero line; the legend only where asked (the paper's common legend).
fn panel(title: &str, x: &str, y: &str, series: Vec<Series>, legend: LegendPosition) -> Panel {
    let mut panel = Panel::new(title, angle_axis(x), Axis::new(y));
    panel.series = series;
    panel.reference_lines.push((0.0, style::reference()));
    panel.legend = legend;
    panel
}

/// Side force (top) and yaw moment (bottom) by mechanism.
fn mechanism_figure(title: String, curves: &HullForceCurves, x: &str, speed: &str) -> Figure {
    let side = panel(
        "Side force",
        x,
        &format!("Y' = 2 Y / (rho {speed}^2 L T)"),
        mechanism_series(curves, |p| p.side_force),
        LegendPosition::TopRight,
    );
    let moment = panel(
        "Yaw moment",
        x,
        &format!("N' = 2 N / (rho {speed}^2 L^2 T)"),
        mechanism_series(curves, |p| p.yaw_moment),
        LegendPosition::None,
    );
    Figure::new(title, 1, vec![side, moment])
}

/// Fig. 5: side force and yaw moment from pure drift, beta = atan2(-v, u) = 0..180 deg.
pub fn fig5(ship: &Ship) -> Figure {
    mechanism_figure(
        format!(
            "Fig. 5  Side force and yaw moment from pure drift: {}",
            ship.name
        ),
        &force_curves::pure_drift(ship),
        "drift angle beta (deg)",
        "U",
    )
}

/// Fig. 6: side force and yaw moment from pure yaw, gamma = atan(r l / u) = 0..180 deg.
pub fn fig6(ship: &Ship) -> Figure {
    mechanism_figure(
        format!(
            "Fig. 6  Side force and yaw moment from pure yaw: {}",
            ship.name
        ),
        &force_curves::pure_yaw(ship),
        "yaw rate angle gamma = atan(r l / u) (deg)",
        "V",
    )
}

/// Styles of the four terms a0, a7, a8, a9 of Eq. (35) in Fig. 7.
fn term_style(index: usize) -> LineStyle {
    let dash = [Dash::LongDash, Dash::ShortDash, Dash::DashDot, Dash::Dotted];
    LineStyle {
        color: Color::series(index),
        width: style::COMPONENT_WIDTH,
        dash: dash[index % dash.len()],
    }
}

/// Series of each term and the total of one coefficient of Fig. 7.
fn term_series(curves: &CrossFlowTermCurves, moment: bool) -> Vec<Series> {
    let term = |p: &force_curves::CrossFlowTermPoint, i: usize| {
        if moment {
            p.yaw_moment_terms[i]
        } else {
            p.side_force_terms[i]
        }
    };
    let mut series: Vec<Series> = (0..curves.coefficients.len())
        .map(|i| Series {
            label: format!("a{} = {:.3}", curves.exponents[i], curves.coefficients[i]),
            points: curves
                .points
                .iter()
                .map(|p| [p.theta_deg, term(p, i)])
                .collect(),
            style: term_style(i),
        })
        .collect();
    series.push(Series {
        label: "Total".to_string(),
        points: curves
            .points
            .iter()
            .map(|p| {
                let total = if moment {
                    p.yaw_moment_total()
                } else {
                    p.side_force_total()
                };
                [p.theta_deg, total]
            })
            .collect(),
        style: style::total(),
    });
    series
}

/// Fig. 7: side force and yaw moment from pure cross flow at zero forward speed,
/// theta = atan(r l / v) = 0..180 deg, with each term of C(x) (Eq. (35)) shown.
pub fn fig7(ship: &Ship) -> Figure {
    let curves = force_curves::zero_speed_cross_flow(ship);
    let x = "theta = atan(r l / v) (deg), u = 0";
    let side = panel(
        "Side force",
        x,
        "Y' = 2 Y / (rho V^2 L T)",
        term_series(&curves, false),
        LegendPosition::TopRight,
    );
    let moment = panel(
        "Yaw moment",
        x,
        "N' = 2 N / (rho V^2 L^2 T)",
        term_series(&curves, true),
        LegendPosition::None,
    );
    Figure::new(
        format!(
            "Fig. 7  Side force and yaw moment from pure cross flow at zero forward speed: {}",
            ship.name
        ),
        1,
        vec![side, moment],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::figures::test_support::tanker;

    fn y_at(series: &Series, x: f64) -> f64 {
        match series.points.iter().find(|p| p[0] == x) {
            Some(p) => p[1],
            None => panic!("{} has no point at {x}", series.label),
        }
    }

    #[test]
    fn fig5_panels_styles_and_beam_on_total() {
        let figure = fig5(&tanker());
        assert_eq!(figure.panels.len(), 2);
        let [side, moment] = [&figure.panels[0], &figure.panels[1]];
        assert_eq!(side.title, "Side force");
        assert_eq!(moment.title, "Yaw moment");
        for panel in [side, moment] {
            assert_eq!(panel.series.len(), 4);
            assert_eq!(panel.x.range, Some([0.0, 180.0]));
            assert_eq!(panel.reference_lines.len(), 1);
            let dashes: Vec<Dash> = panel.series.iter().map(|s| s.style.dash).collect();
            assert_eq!(
                dashes,
                [Dash::LongDash, Dash::ShortDash, Dash::DashDot, Dash::Solid]
            );
            assert!(panel.series.iter().all(|s| s.points.len() == 181));
            assert!(panel.series[3].style.width > panel.series[0].style.width);
        }
        assert_eq!(side.legend, LegendPosition::TopRight);
        assert_eq!(moment.legend, LegendPosition::None);
        let total = &side.series[3];
        assert_eq!(total.label, "Total");
        // a0 + a8/9 = 0.5646 at beta = 90 deg, all from cross flow.
        assert!((y_at(total, 90.0) - 0.5646).abs() < 1e-3);
        assert!((y_at(&side.series[2], 90.0) - 0.5646).abs() < 1e-3);
        // The Munk moment (long dashes) dominates N' at moderate drift.
        let munk = y_at(&moment.series[0], 45.0);
        assert!((munk - 0.0933).abs() < 1e-3, "{munk}");
    }

    #[test]
    fn fig6_moment_at_gamma_90() {
        let figure = fig6(&tanker());
        let total = &figure.panels[1].series[3];
        assert!((y_at(total, 90.0) + 0.16).abs() < 1e-3);
        assert!(figure.panels[0].y.label.contains("V^2"));
    }

    #[test]
    fn fig7_has_four_terms_and_a_total() {
        let figure = fig7(&tanker());
        for panel in &figure.panels {
            let labels: Vec<&str> = panel.series.iter().map(|s| s.label.as_str()).collect();
            assert_eq!(
                labels,
                [
                    "a0 = 0.207",
                    "a7 = 5.310",
                    "a8 = 3.218",
                    "a9 = -6.732",
                    "Total"
                ]
            );
            // Pairwise distinguishable styles.
            for (i, a) in panel.series.iter().enumerate() {
                for b in &panel.series[i + 1..] {
                    assert!(a.style != b.style, "{} and {}", a.label, b.label);
                }
            }
            // The plotted total is the sum of the plotted terms.
            for k in 0..181 {
                let sum: f64 = panel.series[..4].iter().map(|s| s.points[k][1]).sum();
                assert!((sum - panel.series[4].points[k][1]).abs() < 1e-12);
            }
        }
        // Pure sway: Y' = -(a0 + a8/9).
        assert!((figure.panels[0].series[4].points[0][1] + 0.5646).abs() < 1e-3);
    }
}
