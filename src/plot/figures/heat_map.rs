//! The heat map of a sweep's elasticities ([`crate::sensitivity::matrix`]): one row
//! per coefficient, the largest effect on top, one column per characteristic, each
//! cell coloured on a diverging scale centred on 0 (blue negative, red positive) that
//! ends at a robust maximum of the shown |E| ([`scale_limit`]), with its E printed
//! where it fits.

use crate::monte_carlo::statistics::percentile;
use crate::plot::color::Color;
use crate::plot::figure::{Axis, CellText, Figure, LegendPosition, Panel, Shape};
use crate::sensitivity::matrix::Matrix;
use crate::sensitivity::runs::{SweepRuns, left_out_summary};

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

/// The percentile of the shown |E| at which the scale ends: a few outlying cells
/// saturate rather than wash every other cell out to white.
pub const SCALE_PERCENTILE: f64 = 95.0;

/// The scale's end: the [`SCALE_PERCENTILE`] % percentile of |E| over the computed
/// cells of the first `rows` rows, rounded up to two significant digits; 1 where
/// every shown E is 0 or none is computed.
pub fn scale_limit(matrix: &Matrix, rows: usize) -> f64 {
    let mut magnitudes: Vec<f64> = matrix
        .rows
        .iter()
        .take(rows)
        .flat_map(|r| r.elasticities.iter().flatten().map(|e| e.abs()))
        .filter(|e| e.is_finite())
        .collect();
    magnitudes.sort_by(f64::total_cmp);
    let robust = percentile(&magnitudes, SCALE_PERCENTILE).unwrap_or(0.0);
    if robust <= 0.0 {
        return 1.0;
    }
    // Dividing by an exact power of ten prints as the two digits (0.33, not 0.330..01).
    let digits = 1 - robust.log10().floor() as i32;
    if digits >= 0 {
        (robust * 10f64.powi(digits)).ceil() / 10f64.powi(digits)
    } else {
        (robust / 10f64.powi(-digits)).ceil() * 10f64.powi(-digits)
    }
}

/// The largest |E| of the first `rows` rows, for the key.
fn largest(matrix: &Matrix, rows: usize) -> f64 {
    matrix
        .rows
        .iter()
        .take(rows)
        .filter_map(|r| r.largest())
        .fold(0.0, f64::max)
}

/// An elasticity as a cell prints it: two decimals below 10, fewer above.
pub fn format_elasticity(e: f64) -> String {
    match e.abs() {
        a if a < 10.0 => format!("{e:.2}"),
        a if a < 100.0 => format!("{e:.1}"),
        _ => format!("{e:.0}"),
    }
}

/// The colour of a cell's text: white on the strong colours, dark on the pale ones.
fn text_color(e: f64, limit: f64) -> Color {
    if (e / limit).abs() > 0.6 {
        Color::rgb(255, 255, 255)
    } else {
        Color::AXIS
    }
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
        caption(matrix, count, limit, largest(matrix, rows.max(1))),
        x,
        Axis::with_range("", 0.5, count as f64 + 0.5),
    );
    for (index, row) in shown.iter().enumerate() {
        let y = row_y(index, count);
        for (column, e) in row.elasticities.iter().enumerate() {
            let x = column_x(column);
            if let Some(e) = e {
                panel.cell_texts.push(CellText {
                    centre: [x, y],
                    size: [1.0, 1.0],
                    text: format_elasticity(*e),
                    color: text_color(*e, limit),
                });
            }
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

/// The scale's key in words: "full colour at |E| >= 1.7, the 95 % percentile of the
/// shown |E| (largest 6.9)".
pub fn scale_text(limit: f64, largest: f64) -> String {
    format!(
        "full colour at |E| >= {limit}, the {SCALE_PERCENTILE} % percentile of the |E| shown (largest {})",
        format_elasticity(largest)
    )
}

/// The perturbation, the scale, and what is not shown.
fn caption(matrix: &Matrix, count: usize, limit: f64, largest: f64) -> String {
    let text = format!(
        "E = (dy/y)/(dc/c) from ±{} % runs: blue negative, white 0, red positive, {} (grey: not computed); the {count} of {} coefficients with the largest |E|",
        matrix.percent,
        scale_text(limit, largest),
        matrix.rows.len()
    );
    text + &left_out_summary(&matrix.left_out)
}

/// The largest |E| of the rows a map of `rows` rows shows, for a key.
pub fn shown_largest(matrix: &Matrix, rows: usize) -> f64 {
    largest(matrix, rows.max(1))
}

/// What the pointer over cell (row, column) of the map of `rows` rows shows: the
/// coefficient and the characteristic, E, and each side's change of the coefficient
/// with its run's value of the characteristic.
pub fn cell_hover(
    matrix: &Matrix,
    runs: &SweepRuns,
    rows: usize,
    point: [f64; 2],
) -> Option<String> {
    let (row, column) = cell_at(matrix, rows, point)?;
    let matrix_row = matrix.rows.get(row)?;
    let characteristic = *matrix.characteristics.get(column)?;
    let base = *matrix.base.get(column)?;
    let coefficient = runs.coefficients.iter().find(|c| c.key == matrix_row.key)?;
    let index = runs
        .characteristics
        .iter()
        .position(|c| *c == characteristic)?;
    let unit = characteristic.unit();
    let e = matrix_row
        .elasticities
        .get(column)
        .copied()
        .flatten()
        .map_or("not computed".to_owned(), format_elasticity);
    let mut text = format!(
        "{} x {}\nE = {e}\nfile value {} = {}: {} = {base:.4} {unit}",
        matrix_row.symbol,
        characteristic.title(),
        matrix_row.symbol,
        coefficient.base_value,
        characteristic.title(),
    );
    for (sign, side) in [("-", &coefficient.minus), ("+", &coefficient.plus)] {
        let value = match &side.outcome {
            Ok(values) => match values.get(index).copied().flatten() {
                Some(v) => format!("{v:.4} {unit} ({:+.2} %)", (v - base) / base.abs() * 100.0),
                None => "not reached".to_owned(),
            },
            Err(failure) => format!("no value: {failure}"),
        };
        text += &format!(
            "\n{sign}{} %: {} = {:.6}, run gives {value}",
            matrix.percent, matrix_row.symbol, side.coefficient_value
        );
    }
    Some(text)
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
        // |E| = 0.1, 0.2, 0.34: the 95 % percentile, 0.2 + 0.9 (0.34 - 0.2) = 0.326,
        // rounds up to two digits.
        assert_eq!(scale_limit(&matrix(), 10), 0.33);
    }

    #[test]
    fn cells_and_clicks_agree() {
        let m = matrix();
        let figure = figure(&m, "test ship", 25);
        let panel = &figure.panels[0];
        assert_eq!(panel.shapes.len(), 4);
        assert_eq!(panel.shapes[0].fill, color_of(-0.34, 0.33));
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

    #[test]
    fn the_scale_comes_from_the_matrix() {
        // Forty cells of |E| = 0.1 .. 2.0 and one outlier at 40: the scale ends at the
        // 95 % percentile of the 41, not at the outlier and not at a fixed value.
        let mut m = matrix();
        m.characteristics = vec![Characteristic::Advance];
        m.rows = (1..=40)
            .map(|i| MatrixRow {
                key: format!("key.{i}"),
                symbol: format!("c{i}"),
                group: Group::HullLifting,
                elasticities: vec![Some(if i % 2 == 0 { 0.05 } else { -0.05 } * f64::from(i))],
            })
            .collect();
        m.rows.insert(
            0,
            MatrixRow {
                key: "key.outlier".into(),
                symbol: "outlier".into(),
                group: Group::HullLifting,
                elasticities: vec![Some(40.0)],
            },
        );
        // Sorted |E|: 0.05, 0.10, ..., 2.00, 40; rank 0.95 * 40 = 38: 1.95, which
        // rounds up to two digits.
        assert_eq!(scale_limit(&m, 50), 2.0);
        // Ten times the matrix, ten times the scale.
        for row in &mut m.rows {
            for e in row.elasticities.iter_mut().flatten() {
                *e *= 10.0;
            }
        }
        assert_eq!(scale_limit(&m, 50), 20.0);
        // The key names the scale's end and the largest |E|.
        let figure = figure(&m, "test ship", 50);
        let title = &figure.panels[0].title;
        assert!(
            title.contains(
                "full colour at |E| >= 20, the 95 % percentile of the |E| shown (largest 400)"
            ),
            "{title}"
        );
        // Nothing computed: a scale of 1.
        m.rows.iter_mut().for_each(|r| r.elasticities = vec![None]);
        assert_eq!(scale_limit(&m, 50), 1.0);
    }

    #[test]
    fn each_cell_prints_its_elasticity_where_it_fits() {
        let m = matrix();
        let big = layout(&figure(&m, "test ship", 25), 1200, 800)
            .scene
            .texts()
            .join("|");
        for expected in ["-0.34", "-0.20", "0.10"] {
            assert!(big.contains(expected), "{expected}: {big}");
        }
        // Two hundred rows in 800 px leave each row too low for its text: none drawn.
        let mut many = m.clone();
        many.rows = (0..200).map(|_| m.rows[0].clone()).collect();
        let small = layout(&figure(&many, "test ship", 200), 1200, 800)
            .scene
            .texts()
            .join("|");
        assert!(!small.contains("-0.34"), "{small}");
        let tall = layout(&figure(&many, "test ship", 25), 1200, 1600)
            .scene
            .texts()
            .join("|");
        assert!(tall.contains("-0.34"), "{tall}");
        assert_eq!(format_elasticity(12.345), "12.3");
        assert_eq!(format_elasticity(-0.005), "-0.01");
    }

    #[test]
    fn the_hover_names_the_cell_its_elasticity_and_both_runs() {
        use crate::sensitivity::runs::{Perturbed, SweepRuns, SweptCoefficient};
        let m = matrix();
        let runs = SweepRuns {
            ship_name: "test".into(),
            condition: Condition::Csrs,
            percent: 10.0,
            characteristics: m.characteristics.clone(),
            base: vec![Some(900.0), Some(1200.0)],
            coefficients: vec![SweptCoefficient {
                key: "key.k_LR".into(),
                symbol: "k_LR".into(),
                group: Group::RudderInteraction,
                base_value: 5.3,
                minus: Perturbed {
                    coefficient_value: 4.77,
                    outcome: Ok(vec![Some(930.6), Some(1224.0)]),
                },
                plus: Perturbed {
                    coefficient_value: 5.83,
                    outcome: Ok(vec![Some(869.4), Some(1176.0)]),
                },
            }],
            left_out: Vec::new(),
        };
        let point = cell_point(&m, 25, 0, 0);
        let text = cell_hover(&m, &runs, 25, point).unwrap_or_default();
        assert_eq!(
            text,
            "k_LR x advance\nE = -0.34\nfile value k_LR = 5.3: advance = 900.0000 m\n\
             -10 %: k_LR = 4.770000, run gives 930.6000 m (+3.40 %)\n\
             +10 %: k_LR = 5.830000, run gives 869.4000 m (-3.40 %)"
        );
        // Outside the cells: no hover of the map's own.
        assert_eq!(cell_hover(&m, &runs, 25, [0.2, 0.2]), None);
    }
}
