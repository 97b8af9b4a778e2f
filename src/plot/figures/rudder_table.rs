//! The rudder table read two ways: Table 3's points with the straight lines and the
//! shape-preserving cubic through them (docs/model.md §9, Sect. 2.2.7 of the paper).

use crate::force_curves::rudder_table::{RudderTableReadings, TablePoint, rudder_table_readings};
use crate::model::rudder::TableReading;
use crate::model::ship::Ship;
use crate::plot::color::Color;
use crate::plot::figure::{Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series, Shape};

use super::style;

/// The cubic's colour, apart from the ink of the straight lines.
const CUBIC: Color = Color::rgb(200, 60, 30);
/// Half the width of a point's diamond, in degrees; its height follows the panel's
/// y range so that it looks square on a panel a quarter higher than wide (two
/// panels side by side at 1280x800).
const MARK_HALF_WIDTH_DEG: f64 = 1.1;

/// The figure: C_LR0 and C_DR0 against delta_e = 0..90 deg, a panel each.
pub fn figure(ship: &Ship) -> Figure {
    let readings = rudder_table_readings(ship);
    let lift = panel(&readings, "C_LR0 (lift)", 1);
    let drag = panel(&readings, "C_DR0 (drag)", 2);
    let used = match readings.ship_reading {
        TableReading::Linear => "linear",
        TableReading::Pchip => "pchip",
    };
    Figure::new(
        format!(
            "Table 3 read between its points: {} (its file reads {used})",
            ship.name
        ),
        2,
        vec![lift, drag],
    )
}

fn panel(readings: &RudderTableReadings, name: &str, column: usize) -> Panel {
    let values = |points: &[TablePoint]| -> Vec<[f64; 2]> {
        points.iter().map(|p| [p[0], p[column]]).collect()
    };
    let top = readings
        .linear
        .iter()
        .chain(&readings.pchip)
        .map(|p| p[column])
        .fold(0.0f64, f64::max);
    // A round top a little above the data, so that the diamonds fit.
    let y_max = (top * 1.1 / 0.05).ceil() * 0.05;
    let mut panel = Panel::new(
        format!("{name}: Table 3's points (diamonds) and two readings"),
        Axis::with_range("effective rudder angle delta_e (deg)", 0.0, 90.0).with_tick_step(15.0),
        Axis::with_range(name, 0.0, y_max.max(0.05)),
    );
    panel.series.push(Series {
        label: "linear (straight lines)".to_string(),
        points: values(&readings.linear),
        style: style::component(Dash::LongDash),
    });
    panel.series.push(Series {
        label: "pchip (Fritsch and Carlson 1980)".to_string(),
        points: values(&readings.pchip),
        style: LineStyle {
            width: style::TOTAL_WIDTH,
            ..LineStyle::solid(CUBIC)
        },
    });
    let half_height = MARK_HALF_WIDTH_DEG * y_max.max(0.05) / 90.0 * 0.8;
    for p in &readings.points {
        let [x, y] = [p[0], p[column]];
        panel.shapes.push(Shape {
            points: vec![
                [x - MARK_HALF_WIDTH_DEG, y],
                [x, y + half_height],
                [x + MARK_HALF_WIDTH_DEG, y],
                [x, y - half_height],
            ],
            fill: style::INK,
            outline: None,
        });
    }
    // Both curves rise from the origin: the top left is free.
    panel.legend = LegendPosition::TopLeft;
    panel
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::figures::test_support::tanker;

    #[test]
    fn two_panels_with_both_readings_and_six_points() {
        let figure = figure(&tanker());
        assert_eq!(figure.columns, 2);
        assert_eq!(figure.panels.len(), 2);
        for panel in &figure.panels {
            assert_eq!(panel.series.len(), 2);
            assert_eq!(panel.shapes.len(), 6);
            assert_eq!(panel.x.range, Some([0.0, 90.0]));
            let [linear, cubic] = [&panel.series[0], &panel.series[1]];
            assert!(linear.label.starts_with("linear") && cubic.label.starts_with("pchip"));
            assert_eq!(linear.points.len(), cubic.points.len());
            // The curves share their ends and differ inside.
            assert_eq!(linear.points[0], cubic.points[0]);
            assert!(linear.points.iter().zip(&cubic.points).any(|(a, b)| a != b));
        }
        // Lift tops at 45 deg, 0.5789; the range ends above it.
        let lift = &figure.panels[0];
        assert!(
            lift.y
                .range
                .is_some_and(|[_, top]| top > 0.5789 && top <= 0.7)
        );
    }
}
