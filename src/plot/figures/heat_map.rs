//! The heat map of a sweep's elasticities ([`crate::sensitivity::matrix`]): one row
//! per coefficient, the largest effect on top, one column per characteristic, each
//! cell coloured on a diverging scale centred on 0 (blue negative, red positive).

use crate::plot::color::Color;
use crate::plot::figure::{Axis, Figure, LegendPosition, Panel, Shape};
use crate::sensitivity::matrix::Matrix;
use crate::sensitivity::runs::left_out_summary;

/// The rows a heat map shows unless told otherwise.
pub const DEFAULT_ROWS: usize = 25;
/// The ends of the diverging scale and its middle.
const NEGATIVE: Color = Color::rgb(33, 102, 172);
const POSITIVE: Color = Color::rgb(178, 24, 43);
const NEUTRAL: Color = Color::rgb(247, 247, 247);
/// A cell with no value.
const MISSING: Color = Color::rgb(200, 200, 200);

/// The colour of elasticity `e` on a scale that saturates at `limit`.
pub fn color_of(e: f64, limit: f64) -> Color {
    let t = (e / limit).clamp(-1.0, 1.0);
    let end = if t < 0.0 { NEGATIVE } else { POSITIVE };
    let mix = |a: u8, b: u8| (f64::from(a) + t.abs() * (f64::from(b) - f64::from(a))).round() as u8;
    Color::rgb(
        mix(NEUTRAL.r, end.r),
        mix(NEUTRAL.g, end.g),
        mix(NEUTRAL.b, end.b),
    )
}

/// The scale's end: the largest |elasticity| of the first `rows` rows, rounded up to a
/// round number so that the key reads plainly.
pub fn scale_limit(matrix: &Matrix, rows: usize) -> f64 {
    let largest = matrix
        .rows
        .iter()
        .take(rows)
        .filter_map(|r| r.largest())
        .fold(0.0, f64::max);
    if largest <= 0.0 {
        return 1.0;
    }
    let step = 10f64.powf((largest.log10()).floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * step)
        .find(|limit| *limit >= largest)
        .unwrap_or(10.0 * step)
}

/// The y of the middle of row `index` (0 on top) among `count`, and the x of column
/// `index`: cells are 1 wide and 1 high.
fn row_y(index: usize, count: usize) -> f64 {
    (count - index) as f64
}

fn column_x(index: usize) -> f64 {
    index as f64 + 1.0
}

/// The heat map of `matrix`'s first `rows` rows; `context` names the ship, condition
/// and maneuver.
pub fn figure(matrix: &Matrix, context: &str, rows: usize) -> Figure {
    let shown = &matrix.rows[..rows.max(1).min(matrix.rows.len())];
    let count = shown.len();
    let columns = matrix.characteristics.len();
    let limit = scale_limit(matrix, rows.max(1));
    let mut x = Axis::with_range("", 0.5, columns as f64 + 0.5);
    x.categories = matrix
        .characteristics
        .iter()
        .enumerate()
        .map(|(i, c)| (column_x(i), c.short_label()))
        .collect();
    let mut panel = Panel::new(
        caption(matrix, count, limit),
        x,
        Axis::with_range("", 0.5, count as f64 + 0.5),
    );
    for (index, row) in shown.iter().enumerate() {
        let y = row_y(index, count);
        for (column, e) in row.elasticities.iter().enumerate() {
            let x = column_x(column);
            panel.shapes.push(Shape {
                points: vec![
                    [x - 0.5, y - 0.5],
                    [x + 0.5, y - 0.5],
                    [x + 0.5, y + 0.5],
                    [x - 0.5, y + 0.5],
                ],
                fill: e.map_or(MISSING, |e| color_of(e, limit)),
                outline: None,
            });
        }
        panel
            .y
            .categories
            .push((y, format!("{}  ({})", row.symbol, row.group.title())));
    }
    // The colour key is in the caption: a legend would cover cells.
    panel.legend = LegendPosition::None;
    Figure::new(
        format!("Elasticities of every characteristic: {context}"),
        1,
        vec![panel],
    )
}

/// The perturbation, the scale, and what is not shown.
fn caption(matrix: &Matrix, count: usize, limit: f64) -> String {
    let text = format!(
        "E = (dy/y)/(dc/c) from ±{} % runs: blue negative, white 0, red positive, full colour at |E| = {limit} (grey: not computed); the {count} of {} coefficients with the largest |E|",
        matrix.percent,
        matrix.rows.len()
    );
    text + &left_out_summary(&matrix.left_out)
}

/// The (row, column) of the cell under data point `point` of the map built by
/// [`figure`] with the same `rows`: row indexes [`Matrix::rows`], column
/// [`Matrix::characteristics`].
pub fn cell_at(matrix: &Matrix, rows: usize, point: [f64; 2]) -> Option<(usize, usize)> {
    let count = rows.max(1).min(matrix.rows.len());
    let from_top = count as f64 + 0.5 - point[1];
    let column = point[0] - 0.5;
    if !(from_top >= 0.0 && column >= 0.0) {
        return None;
    }
    let (row, column) = (from_top as usize, column as usize);
    (row < count && column < matrix.characteristics.len()).then_some((row, column))
}

/// The data point in the middle of cell (row, column), which [`cell_at`] maps back.
pub fn cell_point(matrix: &Matrix, rows: usize, row: usize, column: usize) -> [f64; 2] {
    let count = rows.max(1).min(matrix.rows.len());
    [column_x(column), row_y(row, count)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::characteristics::Characteristic;
    use crate::coefficients::Group;
    use crate::condition::Condition;
    use crate::plot::layout::layout;
    use crate::sensitivity::matrix::MatrixRow;

    fn matrix() -> Matrix {
        let row = |symbol: &str, elasticities: Vec<Option<f64>>| MatrixRow {
            key: format!("key.{symbol}"),
            symbol: symbol.into(),
            group: Group::RudderInteraction,
            elasticities,
        };
        Matrix {
            ship_name: "test".into(),
            condition: Condition::Csrs,
            percent: 10.0,
            characteristics: vec![Characteristic::Advance, Characteristic::TacticalDiameter],
            base: vec![900.0, 1200.0],
            rows: vec![
                row("k_LR", vec![Some(-0.34), Some(-0.2)]),
                row("a_0", vec![Some(0.1), None]),
            ],
            left_out: Vec::new(),
            unusable: Vec::new(),
        }
    }

    #[test]
    fn the_scale_diverges_from_white_at_zero() {
        assert_eq!(color_of(0.0, 0.5), NEUTRAL);
        assert_eq!(color_of(-0.5, 0.5), NEGATIVE);
        assert_eq!(color_of(2.0, 0.5), POSITIVE);
        let half = color_of(0.25, 0.5);
        assert_eq!(half.r, 213);
        assert_eq!(half.b, 145);
        // 0.34 rounds up to the limit 0.5.
        assert_eq!(scale_limit(&matrix(), 10), 0.5);
    }

    #[test]
    fn cells_and_clicks_agree() {
        let m = matrix();
        let figure = figure(&m, "test ship", 25);
        let panel = &figure.panels[0];
        assert_eq!(panel.shapes.len(), 4);
        assert_eq!(panel.shapes[0].fill, color_of(-0.34, 0.5));
        assert_eq!(panel.shapes[3].fill, MISSING);
        for (row, column) in [(0, 0), (0, 1), (1, 0), (1, 1)] {
            let point = cell_point(&m, 25, row, column);
            assert_eq!(cell_at(&m, 25, point), Some((row, column)));
        }
        assert_eq!(cell_at(&m, 25, [0.4, 1.0]), None);
        assert_eq!(cell_at(&m, 25, [1.0, 2.6]), None);
        assert_eq!(cell_at(&m, 25, [f64::NAN, 1.0]), None);
        let texts = layout(&figure, 1200, 800).scene.texts().join("|");
        for expected in [
            "advance (m)",
            "tactical diameter (m)",
            "k_LR  (Rudder and interaction)",
        ] {
            assert!(texts.contains(expected), "{expected}: {texts}");
        }
    }
}
