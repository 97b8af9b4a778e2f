//! The tornado chart of a coefficient sensitivity sweep ([`crate::sensitivity`]): one
//! row per coefficient, ranked by |elasticity| with the largest on top, with the
//! change of the characteristic in % for the coefficient at -p % (upper bar) and at
//! +p % (lower bar), and the elasticity beside its name.

use crate::plot::color::Color;
use crate::plot::figure::{Axis, Figure, LegendPosition, LineStyle, Panel, Series, Shape};
use crate::sensitivity::runs::left_out_summary;
use crate::sensitivity::{SensitivityRow, Sweep};

use super::style;

/// The rows a chart shows unless told otherwise.
pub const DEFAULT_BARS: usize = 20;
/// The colours of the -p % and +p % bars.
pub const MINUS_COLOR: Color = Color::SERIES[0];
pub const PLUS_COLOR: Color = Color::SERIES[1];
/// Half the height of a row taken by one bar (rows are 1 apart), and the gap at the
/// row's middle between its two bars.
const BAR_HEIGHT: f64 = 0.38;
const BAR_GAP: f64 = 0.02;

/// The rows drawn: the first `bars` of the sweep with an elasticity (both sides).
fn shown(sweep: &Sweep, bars: usize) -> Vec<&SensitivityRow> {
    sweep
        .rows
        .iter()
        .filter(|row| row.elasticity(sweep.base, sweep.percent).is_some())
        .take(bars)
        .collect()
}

/// The y of the middle of shown row `index` (0 on top) among `count` rows.
fn row_y(index: usize, count: usize) -> f64 {
    (count - index) as f64
}

/// A bar from 0 to `change` between heights `y0` and `y1`.
fn bar(change: f64, y0: f64, y1: f64, fill: Color) -> Shape {
    Shape {
        points: vec![[0.0, y0], [change, y0], [change, y1], [0.0, y1]],
        fill,
        outline: None,
    }
}

/// A legend entry with no line: a short thick stroke in the bar's colour.
fn legend_swatch(label: String, color: Color) -> Series {
    Series {
        label,
        points: Vec::new(),
        style: LineStyle {
            width: 10.0,
            ..LineStyle::solid(color)
        },
    }
}

/// The tornado chart of `sweep`, its largest `bars` effects shown; `context` names the
/// ship, condition and maneuver in the title (e.g. "HSVA tanker, CSRS, turning:-35").
/// The caption under the title gives the base value and sums up the rows left out.
pub fn figure(sweep: &Sweep, context: &str, bars: usize) -> Figure {
    let rows = shown(sweep, bars.max(1));
    let count = rows.len();
    let p = sweep.percent;
    // Without its unit: the axis is in %.
    let quantity = sweep.characteristic.quantity();
    let mut panel = Panel::new(
        caption(sweep, count),
        Axis::new(format!("change of {quantity} (%)")),
        Axis::with_range("", 0.5, count as f64 + 0.5),
    );
    for (index, row) in rows.iter().enumerate() {
        let y = row_y(index, count);
        if let Some(change) = row.minus.change_percent(sweep.base) {
            panel
                .shapes
                .push(bar(change, y + BAR_GAP, y + BAR_HEIGHT, MINUS_COLOR));
        }
        if let Some(change) = row.plus.change_percent(sweep.base) {
            panel
                .shapes
                .push(bar(change, y - BAR_HEIGHT, y - BAR_GAP, PLUS_COLOR));
        }
        let elasticity = row.elasticity(sweep.base, p).unwrap_or(f64::NAN);
        panel.y.categories.push((
            y,
            format!(
                "{}  ({})  E = {elasticity:+.3}",
                row.symbol,
                row.group.title()
            ),
        ));
    }
    // The zero line across all rows, behind nothing: bars start on it.
    panel.series.push(Series {
        label: String::new(),
        points: vec![[0.0, 0.5], [0.0, count as f64 + 0.5]],
        style: style::total(),
    });
    panel
        .series
        .push(legend_swatch(format!("coefficient -{p} %"), MINUS_COLOR));
    panel
        .series
        .push(legend_swatch(format!("coefficient +{p} %"), PLUS_COLOR));
    panel.legend = LegendPosition::BottomRight;
    Figure::new(
        format!("Sensitivity of the {quantity}: {context}"),
        1,
        vec![panel],
    )
}

/// Base value, the ranking rule, how many rows are drawn, what the others amount to,
/// how many rows lack a side, and what was not swept.
fn caption(sweep: &Sweep, count: usize) -> String {
    let effects: Vec<f64> = sweep
        .rows
        .iter()
        .filter_map(|row| row.elasticity(sweep.base, sweep.percent))
        .map(f64::abs)
        .collect();
    let unit = sweep.characteristic.unit();
    let unit = if unit == "-" {
        String::new()
    } else {
        format!(" {unit}")
    };
    let mut text = format!(
        "unperturbed {:.4}{unit}; each coefficient moved by ±{} %, ranked by |elasticity| E = (dy/y)/(dc/c); the largest {count} of {}",
        sweep.base,
        sweep.percent,
        sweep.rows.len()
    );
    if let Some(largest) = effects.iter().skip(count).copied().reduce(f64::max) {
        text += &format!(
            "; the other {} have |E| at most {largest:.3}",
            effects.len() - count
        );
    }
    let failed = sweep.rows.len() - effects.len();
    if failed > 0 {
        text += &format!("; {failed} not computable");
    }
    text + &left_out_summary(&sweep.left_out)
}

/// The row under data point `point` of the chart built by [`figure`] with the same
/// `bars` (a click on a bar or its label selects that coefficient).
pub fn row_at(sweep: &Sweep, bars: usize, point: [f64; 2]) -> Option<&SensitivityRow> {
    let rows = shown(sweep, bars.max(1));
    let from_top = rows.len() as f64 + 0.5 - point[1];
    if from_top.is_nan() || from_top < 0.0 {
        return None;
    }
    rows.get(from_top as usize).copied()
}

/// The data point in the middle of the bar of the row ranked `rank` (0 the largest
/// effect) in the chart built by [`figure`] with the same `bars`: its -p % bar, or its
/// +p % bar where the other is missing. [`row_at`] maps it back to the row.
pub fn bar_point(sweep: &Sweep, bars: usize, rank: usize) -> Option<[f64; 2]> {
    let rows = shown(sweep, bars.max(1));
    let row = rows.get(rank)?;
    let y = row_y(rank, rows.len());
    let middle = 0.5 * (BAR_GAP + BAR_HEIGHT);
    match row.minus.change_percent(sweep.base) {
        Some(change) => Some([0.5 * change, y + middle]),
        None => Some([0.5 * row.plus.change_percent(sweep.base)?, y - middle]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::characteristics::Characteristic;
    use crate::coefficients::Group;
    use crate::condition::Condition;
    use crate::plot::layout::layout;
    use crate::sensitivity::Side;
    use crate::sensitivity::runs::{LeftOut, LeftOutReason, RunFailure};

    fn row(
        symbol: &str,
        minus: Result<f64, RunFailure>,
        plus: Result<f64, RunFailure>,
    ) -> SensitivityRow {
        SensitivityRow {
            key: format!("key.{symbol}"),
            symbol: symbol.to_string(),
            group: Group::RudderInteraction,
            base_value: 1.0,
            minus: Side {
                coefficient_value: 0.9,
                characteristic: minus,
            },
            plus: Side {
                coefficient_value: 1.1,
                characteristic: plus,
            },
        }
    }

    fn invalid() -> RunFailure {
        RunFailure::InvalidShip("invalid".into())
    }

    /// Base 200: changes of -10/+5 % (elasticity 0.75), +2/-1 % (-0.15), 0.5/failed %
    /// (none), and one failed row; one coefficient at 0 left out.
    fn sweep() -> Sweep {
        Sweep {
            ship_name: "test".into(),
            condition: Condition::Csrs,
            characteristic: Characteristic::TacticalDiameter,
            percent: 10.0,
            base: 200.0,
            rows: vec![
                row("k_LR", Ok(180.0), Ok(210.0)),
                row("X_vv''", Ok(204.0), Ok(198.0)),
                row("L_WL", Ok(201.0), Err(invalid())),
                row("bad", Err(invalid()), Err(invalid())),
            ],
            left_out: vec![LeftOut {
                key: "rudder.table.C_DR0[0]".into(),
                symbol: "C_DR0(0°)".into(),
                reason: LeftOutReason::Zero,
            }],
        }
    }

    #[test]
    fn bars_are_the_changes_in_percent_largest_on_top() {
        let sweep = sweep();
        let figure = figure(&sweep, "test ship", 2);
        let panel = &figure.panels[0];
        // Two rows shown, each with two bars: k_LR on top (y = 2).
        assert_eq!(panel.shapes.len(), 4);
        let extent = |shape: &Shape| {
            let xs: Vec<f64> = shape.points.iter().map(|p| p[0]).collect();
            let ys: Vec<f64> = shape.points.iter().map(|p| p[1]).collect();
            let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
            let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            (min(&xs), max(&xs), min(&ys), max(&ys))
        };
        let (x0, x1, y0, y1) = extent(&panel.shapes[0]);
        assert_eq!((x0, x1), (-10.0, 0.0));
        assert!(y0 > 2.0 && y1 < 2.5, "{y0} {y1}");
        assert_eq!(panel.shapes[0].fill, MINUS_COLOR);
        let (x0, x1, y0, y1) = extent(&panel.shapes[1]);
        assert_eq!((x0, x1), (0.0, 5.0));
        assert!(y0 > 1.5 && y1 < 2.0, "{y0} {y1}");
        assert_eq!(panel.shapes[1].fill, PLUS_COLOR);
        assert_eq!(extent(&panel.shapes[2]).1, 2.0);
        assert_eq!(
            panel.y.categories,
            vec![
                (
                    2.0,
                    "k_LR  (Rudder and interaction)  E = +0.750".to_string()
                ),
                (
                    1.0,
                    "X_vv''  (Rudder and interaction)  E = -0.150".to_string()
                ),
            ]
        );
        assert!(figure.title.contains("tactical diameter") && figure.title.contains("test ship"));
        assert_eq!(
            panel.title,
            "unperturbed 200.0000 m; each coefficient moved by ±10 %, ranked by |elasticity| \
             E = (dy/y)/(dc/c); the largest 2 of 4; 2 not computable; 1 at 0 not swept"
        );
    }

    #[test]
    fn the_middle_of_a_bar_finds_its_row_again() {
        let sweep = sweep();
        for (rank, key) in ["key.k_LR", "key.X_vv''"].into_iter().enumerate() {
            let point = bar_point(&sweep, 20, rank).unwrap();
            assert_eq!(row_at(&sweep, 20, point).map(|r| r.key.as_str()), Some(key));
        }
        // L_WL has one side only: no elasticity, no bar.
        assert_eq!(bar_point(&sweep, 20, 2), None);
    }

    #[test]
    fn a_point_on_a_row_finds_its_coefficient() {
        let sweep = sweep();
        let key = |y: f64| row_at(&sweep, 20, [3.0, y]).map(|r| r.key.as_str());
        // Two shown rows: k_LR at y = 2, X_vv at 1.
        assert_eq!(key(2.3), Some("key.k_LR"));
        assert_eq!(key(1.6), Some("key.k_LR"));
        assert_eq!(key(1.4), Some("key.X_vv''"));
        assert_eq!(key(0.7), Some("key.X_vv''"));
        assert_eq!(key(0.4), None);
        assert_eq!(key(2.6), None);
        assert_eq!(key(f64::NAN), None);
    }

    #[test]
    fn layout_labels_the_rows_with_their_symbols() {
        let placed = layout(&figure(&sweep(), "test ship", 20), 1200, 800);
        let texts = placed.scene.texts();
        for expected in [
            "k_LR  (Rudder and interaction)  E = +0.750",
            "X_vv''  (Rudder and interaction)  E = -0.150",
            "coefficient -10 %",
            "coefficient +10 %",
            "change of tactical diameter (%)",
        ] {
            assert!(texts.contains(&expected), "{expected} missing: {texts:?}");
        }
        // No numeric y tick labels beside the categories.
        assert!(!texts.contains(&"1.5"), "{texts:?}");
        // The plot starts right of the widest label.
        let rect = placed.panels[0].rect;
        assert!(rect.left > 200.0, "{}", rect.left);
    }

    #[test]
    fn the_svg_names_every_bar_and_draws_two_colours() {
        let placed = layout(&figure(&sweep(), "test ship", 20), 1200, 800);
        let svg = crate::plot::svg::to_svg(&placed.scene);
        let document = match roxmltree::Document::parse(&svg) {
            Ok(d) => d,
            Err(e) => panic!("{e}"),
        };
        let texts: Vec<String> = document
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(str::to_string))
            .collect();
        for symbol in ["k_LR", "X_vv''"] {
            let label = format!("{symbol}  (Rudder and interaction)");
            assert!(
                texts.iter().any(|t| t.starts_with(&label)),
                "{label} missing: {texts:?}"
            );
        }
        assert!(
            !texts
                .iter()
                .any(|t| t.starts_with("bad") || t.starts_with("L_WL")),
            "{texts:?}"
        );
        // Four bars in the two colours (no elasticity, no bars for L_WL and bad).
        let fills: Vec<&str> = document
            .descendants()
            .filter(|n| n.has_tag_name("polygon"))
            .filter_map(|n| n.attribute("fill"))
            .collect();
        let count = |color: Color| fills.iter().filter(|f| **f == color.hex()).count();
        assert_eq!((count(MINUS_COLOR), count(PLUS_COLOR)), (2, 2), "{fills:?}");
    }
}
