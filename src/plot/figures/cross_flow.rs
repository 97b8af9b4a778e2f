//! Fig. 8: the local cross-flow drag coefficient C(x/l) of Eq. (35) along the hull,
//! with its mean over the length.

use crate::force_curves;
use crate::model::ship::Ship;
use crate::plot::figure::{Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series};

use super::style;

/// Fig. 8: C(x/l) solid over x/l = -1 (aft end) .. 1 (forward end), and its mean
/// a0 + a8/9 as a dashed horizontal line (a series, so that the legend names it).
pub fn fig8(ship: &Ship) -> Figure {
    let curve = force_curves::local_drag_coefficient(ship);
    let mut panel = Panel::new(
        "Local cross-flow drag coefficient C(x/l) = a0 + a7 (x/l)^7 + a8 (x/l)^8 + a9 (x/l)^9",
        Axis::with_range("x/l (-1 aft end, +1 forward end)", -1.0, 1.0),
        Axis::new("C(x/l)"),
    );
    panel.series.push(Series {
        label: "C(x/l), Eq. (35)".to_string(),
        points: curve
            .points
            .iter()
            .map(|p| [p.x_over_l, p.drag_coefficient])
            .collect(),
        style: style::total(),
    });
    panel.series.push(Series {
        label: format!("mean a0 + a8/9 = {:.3}", curve.mean),
        points: vec![[-1.0, curve.mean], [1.0, curve.mean]],
        style: LineStyle {
            color: style::INK,
            width: style::COMPONENT_WIDTH,
            dash: Dash::LongDash,
        },
    });
    panel.reference_lines.push((0.0, style::reference()));
    panel.legend = LegendPosition::TopRight;
    Figure::new(
        format!(
            "Fig. 8  Local drag coefficient of the cross flow: {}",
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
    fn curve_and_labelled_mean() {
        let figure = fig8(&tanker());
        let panel = &figure.panels[0];
        assert_eq!(panel.x.range, Some([-1.0, 1.0]));
        assert!(panel.x.label.starts_with("x/l"));
        assert_eq!(panel.series.len(), 2);
        let curve = &panel.series[0];
        assert_eq!(curve.style.dash, Dash::Solid);
        assert_eq!(curve.points.len(), 201);
        assert!((curve.points[0][1] - 4.847).abs() < 1e-9);
        let mean = &panel.series[1];
        assert_eq!(mean.style.dash, Dash::LongDash);
        assert_eq!(mean.label, "mean a0 + a8/9 = 0.565");
        assert_eq!(mean.points.len(), 2);
        assert!(mean.points.iter().all(|p| (p[1] - 0.564_556).abs() < 1e-6));
    }
}
