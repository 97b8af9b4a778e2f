//! The figures of a fit (docs/identification.md): the correlation matrix of the
//! estimates as a heat map on the sensitivity heat map's diverging scale
//! ([`super::heat_map::color_of`], full colour at |rho| = 1), the residuals of each
//! signal against time, and the Nomoto models' heading over the run's.

use crate::identification::estimates::CORRELATION_WARNING;
use crate::identification::fit::Fit;
use crate::identification::nomoto::NomotoFit;
use crate::measured::MeasuredRun;
use crate::plot::color::Color;
use crate::plot::figure::{
    Axis, CellText, Dash, Figure, LegendPosition, LineStyle, Panel, Series, Shape,
};
use crate::units::significant;

use super::heat_map::color_of;
use super::style;

/// The correlation heat map of `keys` (each a row and a column, the first on top).
pub fn correlation_panel(keys: &[String], correlation: &[Vec<f64>]) -> Panel {
    let n = keys.len();
    let mut x = Axis::with_range("", 0.5, n as f64 + 0.5);
    let short: Vec<String> = keys
        .iter()
        .map(|k| k.rsplit('.').next().unwrap_or(k).to_string())
        .collect();
    x.categories = short
        .iter()
        .enumerate()
        .map(|(i, k)| (i as f64 + 1.0, k.clone()))
        .collect();
    // A few short names fit upright under their columns even in the app's narrow
    // panel, and the map keeps the panel's height; more or longer ones slant.
    x.upright_categories = n <= 5 && short.iter().all(|k| k.chars().count() <= 10);
    let mut y = Axis::with_range("", 0.5, n as f64 + 0.5);
    y.categories = short
        .iter()
        .enumerate()
        .map(|(i, k)| ((n - i) as f64, k.clone()))
        .collect();
    let mut panel = Panel::new(
        // Short enough for one line in the app's narrow column: a second line would
        // take the map's rows the height their names need.
        format!("Correlations (blue -1, red +1; warned above {CORRELATION_WARNING})"),
        x,
        y,
    );
    for (row, values) in correlation.iter().enumerate() {
        for (column, rho) in values.iter().enumerate() {
            let (cx, cy) = (column as f64 + 1.0, (n - row) as f64);
            let known = rho.is_finite();
            panel.shapes.push(Shape {
                points: vec![
                    [cx - 0.5, cy - 0.5],
                    [cx + 0.5, cy - 0.5],
                    [cx + 0.5, cy + 0.5],
                    [cx - 0.5, cy + 0.5],
                ],
                fill: if known {
                    color_of(*rho, 1.0)
                } else {
                    Color::rgb(200, 200, 200)
                },
                outline: None,
            });
            if known {
                panel.cell_texts.push(CellText {
                    centre: [cx, cy],
                    size: [1.0, 1.0],
                    text: format!("{rho:+.2}"),
                    color: if rho.abs() > 0.6 {
                        Color::rgb(255, 255, 255)
                    } else {
                        Color::AXIS
                    },
                });
            }
        }
    }
    panel.legend = LegendPosition::None;
    panel
}

/// One panel per fitted signal: its residual (measured - fitted) against time.
pub fn residual_panels(fit: &Fit) -> Vec<Panel> {
    fit.residuals
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let (unit, _) = r.signal.display();
            let mut panel = Panel::new(
                format!(
                    "{} residual: RMS {} {unit} (start {})",
                    r.signal.key(),
                    significant(r.fitted_rms),
                    significant(r.start_rms)
                ),
                Axis::new("t (s)"),
                Axis::new(format!("{} ({unit})", r.signal.key())),
            );
            panel.reference_lines.push((0.0, style::reference()));
            panel.series.push(Series {
                label: String::new(),
                points: r
                    .time_s
                    .iter()
                    .zip(&r.residuals)
                    .map(|(t, v)| [*t, *v])
                    .collect(),
                style: LineStyle {
                    color: Color::series(i),
                    width: 1.2,
                    dash: Dash::Solid,
                },
            });
            panel.legend = LegendPosition::None;
            panel
        })
        .collect()
}

/// The fit's figure: the correlation heat map and the residuals, in `columns`
/// columns (2 for a page, 1 beside another figure in the app).
pub fn fit_figure(fit: &Fit, columns: usize) -> Figure {
    let mut panels = vec![correlation_panel(&fit.correlated_keys, &fit.correlation)];
    panels.extend(residual_panels(fit));
    let mut figure = Figure::new(
        format!(
            "Fit of {} to {} ({})",
            fit.ship_name, fit.measured_label, fit.condition
        ),
        columns.max(1),
        panels,
    );
    figure.caption = fit.warnings.join("; ");
    figure
}

/// The measured heading with the first- and second-order Nomoto models' over it.
pub fn nomoto_figure(run: &MeasuredRun, nomoto: &NomotoFit) -> Figure {
    let deg = |v: &[f64]| -> Vec<[f64; 2]> {
        run.time_s
            .iter()
            .zip(v)
            .map(|(t, y)| [*t, y.to_degrees()])
            .collect()
    };
    let mut panel = Panel::new(
        "Heading: the run and its Nomoto models",
        Axis::new("t (s)"),
        Axis::new("psi (deg)"),
    );
    panel.reference_lines.push((0.0, style::reference()));
    if let Some(h) = &run.heading_rad {
        panel.series.push(Series {
            label: run.label.clone(),
            points: deg(h),
            style: style::measured_line(),
        });
    }
    let index_text = |m: &crate::identification::nomoto::NomotoModel| {
        m.indices
            .iter()
            .map(|(n, i)| {
                let unit = if *n == "K" { "1/s" } else { "s" };
                let digits = if *n == "K" { 4 } else { 1 };
                format!("{n} = {:.*} {unit}", digits, i.value)
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    panel.series.push(Series {
        label: format!("first order: {}", index_text(&nomoto.first)),
        points: deg(&nomoto.first.heading_rad),
        style: LineStyle {
            color: Color::series(0),
            width: style::RUN_WIDTH,
            dash: Dash::Solid,
        },
    });
    if let Some(second) = &nomoto.second {
        // An undetermined model's indices mean nothing: its curve is named so.
        let label = if second.determined() {
            format!("second order: {}", index_text(second))
        } else {
            "second order (its indices not determined)".to_string()
        };
        panel.series.push(Series {
            label,
            points: deg(&second.heading_rad),
            style: LineStyle {
                color: Color::series(1),
                width: style::RUN_WIDTH,
                dash: Dash::LongDash,
            },
        });
    }
    let mut rudder = Panel::new(
        "Rudder angle (+ to port)",
        Axis::new("t (s)"),
        Axis::new("delta (deg)"),
    );
    rudder.series.push(Series {
        label: String::new(),
        points: deg(&run.rudder_rad),
        style: style::measured_line(),
    });
    rudder.legend = LegendPosition::None;
    Figure::new(
        format!("Nomoto indices of {}", run.label),
        1,
        vec![panel, rudder],
    )
}
