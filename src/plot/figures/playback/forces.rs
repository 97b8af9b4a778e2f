//! The force arrows of an instant in the drawing's earth axes: one scale for all of
//! them, a scale bar, the mark of a centre of action beyond the hull and the curved
//! arrow of a moment without side force.

use std::f64::consts::PI;

use glam::DAffine2;

use crate::body_frame::place;
use crate::model::Force3;
use crate::playback::{ActionPoint, ForceArrow, Mechanism, MechanismForces};
use crate::plot::figure::{Arrow, Label, LineStyle, Series};
use crate::plot::figures::style;
use crate::simulation::history::History;

/// How forces are written: in kN (and kN m), or as coefficients on the approach
/// speed, X' = X / (rho/2 U0^2 L T) and N' = N / (rho/2 U0^2 L^2 T) (the
/// normalisation of Figs. 5-7 with U0 fixed, so the arrows keep their lengths).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForceUnits {
    Kilonewton,
    Nondimensional { force_n: f64, length_m: f64 },
}

impl ForceUnits {
    /// rho/2 U0^2 L T of a ship at its approach speed.
    pub fn nondimensional(ship: &crate::model::ship::Ship, approach_speed_m_s: f64) -> Self {
        let h = ship.hull;
        ForceUnits::Nondimensional {
            force_n: 0.5
                * h.water_density_kg_m3
                * approach_speed_m_s.powi(2)
                * h.length_m
                * h.draft_m,
            length_m: h.length_m,
        }
    }

    /// X, Y, N as written, with their units' names.
    pub fn write(self, f: Force3) -> String {
        match self {
            ForceUnits::Kilonewton => format!(
                "X {:.0}, Y {:.0} kN, N {:.0} kN m",
                f.x_n * 1e-3,
                f.y_n * 1e-3,
                f.n_n_m * 1e-3
            ),
            ForceUnits::Nondimensional { force_n, length_m } => format!(
                "X' {:.4}, Y' {:.4}, N' {:.4}",
                f.x_n / force_n,
                f.y_n / force_n,
                f.n_n_m / (force_n * length_m)
            ),
        }
    }

    /// A force in these units, with its unit.
    pub fn force_text(self, force_n: f64) -> String {
        match self {
            ForceUnits::Kilonewton => format!("{:.0} kN", force_n * 1e-3),
            ForceUnits::Nondimensional { force_n: f, .. } => format!("{:.3} (X', Y')", force_n / f),
        }
    }
}

/// One length per newton for every arrow of a run, and the force of the scale bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceScale {
    pub metres_per_newton: f64,
    pub bar_n: f64,
}

impl ForceScale {
    /// The largest force (|(X, Y)| of any mechanism or the total, at any sample)
    /// drawn `longest_m` long; the bar a round force (1, 2 or 5 times a power of 10 kN)
    /// near a quarter of that.
    pub fn for_run(history: &History, longest_m: f64) -> Self {
        let largest = history
            .samples
            .iter()
            .flat_map(|s| {
                let f = MechanismForces::of_sample(s);
                let total = f.total();
                f.0.into_iter().chain([total])
            })
            .map(|f| f.x_n.hypot(f.y_n))
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
            .max(1.0);
        Self {
            metres_per_newton: longest_m / largest,
            bar_n: round_force(0.25 * largest),
        }
    }
}

/// 1, 2 or 5 times a power of ten, at most `force_n` (at least 1 N).
fn round_force(force_n: f64) -> f64 {
    let power = 10f64.powf(force_n.max(1.0).log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * power)
        .find(|v| *v <= force_n)
        .unwrap_or(power)
}

/// What a set of force arrows draws.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ArrowDrawing {
    pub arrows: Vec<Arrow>,
    pub series: Vec<Series>,
    pub labels: Vec<Label>,
}

/// The style of an arrow: its mechanism's, or the total's.
pub fn arrow_style(mechanism: Option<Mechanism>) -> LineStyle {
    let mut line = mechanism.map_or_else(style::total, style::mechanism);
    // Arrows read better solid; the dashes stay in the time plots' legend.
    line.dash = crate::plot::figure::Dash::Solid;
    line.width *= 1.2;
    line
}

/// Every arrow at its centre of action, placed by `frame`; a couple as a curved
/// arrow around midship; a point beyond the hull marked with its true x.
pub fn draw_arrows(
    arrows: &[ForceArrow],
    frame: &DAffine2,
    scale: &ForceScale,
    length_m: f64,
    units: ForceUnits,
) -> ArrowDrawing {
    let mut out = ArrowDrawing::default();
    // Marks beyond the same end stack away from the hull, one line each.
    let mut beyond = [0usize; 2];
    for arrow in arrows {
        let line = arrow_style(arrow.mechanism);
        let [tail, head] = arrow.body_segment(scale.metres_per_newton);
        if tail != head {
            out.arrows.push(Arrow {
                from: place(frame, tail),
                to: place(frame, head),
                style: line,
                label: String::new(),
            });
        }
        match arrow.point {
            ActionPoint::BeyondHull { x_m, drawn_at_m } => {
                let end = usize::from(x_m > 0.0);
                let offset = 0.12 + 0.07 * beyond[end] as f64;
                beyond[end] += 1;
                out.labels.push(Label {
                    // Beside the hull's end, to port, clear of the velocity's label.
                    at: place(frame, [drawn_at_m, -offset * length_m]),
                    text: format!("{} acts beyond the hull: x = {x_m:.0} m", arrow.title()),
                });
            }
            ActionPoint::Couple if arrow.force.n_n_m != 0.0 => {
                let (series, head, label) = couple(arrow, frame, length_m, line, units);
                out.series.push(series);
                out.arrows.push(head);
                out.labels.push(label);
            }
            _ => {}
        }
    }
    out
}

/// A moment N as a three-quarter circle about midship, turning the way N turns the
/// ship (N > 0: bow to starboard), with its head as a short arrow.
fn couple(
    arrow: &ForceArrow,
    frame: &DAffine2,
    length_m: f64,
    line: LineStyle,
    units: ForceUnits,
) -> (Series, Arrow, Label) {
    let radius = 0.12 * length_m;
    let sign = arrow.force.n_n_m.signum();
    const STEPS: usize = 24;
    let body: Vec<[f64; 2]> = (0..=STEPS)
        .map(|i| {
            let angle = sign * (-0.75 * PI + 1.5 * PI * i as f64 / STEPS as f64);
            [radius * angle.cos(), radius * angle.sin()]
        })
        .collect();
    let points: Vec<[f64; 2]> = body.iter().map(|p| place(frame, *p)).collect();
    let n = points.len();
    let head = Arrow {
        from: points[n - 2],
        to: points[n - 1],
        style: line,
        label: String::new(),
    };
    let text = match units {
        ForceUnits::Kilonewton => {
            format!("{}: N {:.0} kN m", arrow.title(), arrow.force.n_n_m * 1e-3)
        }
        ForceUnits::Nondimensional { force_n, length_m } => format!(
            "{}: N' {:.4}",
            arrow.title(),
            arrow.force.n_n_m / (force_n * length_m)
        ),
    };
    let label = Label {
        at: place(frame, [0.0, 1.1 * radius]),
        text,
    };
    (
        Series {
            label: String::new(),
            points,
            style: line,
        },
        head,
        label,
    )
}

/// The scale bar: `bar_n` as a horizontal arrow from `at` (drawing coordinates).
pub fn scale_bar(scale: &ForceScale, at: [f64; 2], units: ForceUnits) -> Arrow {
    Arrow {
        from: at,
        to: [at[0] + scale.bar_n * scale.metres_per_newton, at[1]],
        style: LineStyle {
            width: 2.0,
            ..LineStyle::solid(style::INK)
        },
        label: format!("scale {}", units.force_text(scale.bar_n)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_forces_are_one_two_or_five_times_a_power_of_ten() {
        assert_eq!(round_force(730_000.0), 500_000.0);
        assert_eq!(round_force(2_100.0), 2_000.0);
        assert_eq!(round_force(1_999.0), 1_000.0);
        assert_eq!(round_force(0.2), 1.0);
    }
}
