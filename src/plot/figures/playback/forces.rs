//! The force arrows of an instant in the drawing's earth axes: one scale for all of
//! them, a scale bar, the mark of a centre of action beyond the hull and the curved
//! arrow of a moment without side force.

use std::f64::consts::PI;

use glam::DAffine2;

use crate::body_frame::place;
use crate::model::Force3;
use crate::playback::{ActionPoint, ForceArrow, LargestForces, Mechanism, Significance};
use crate::plot::figure::{Arrow, Label, LineStyle, Series};
use crate::plot::figures::style;
use crate::simulation::history::History;

/// How forces are written, in the legend, on the scale bar and on the time plots
/// alike: in MN (and MN m), or as coefficients on the approach speed,
/// X' = X / (rho/2 U0^2 L T) and N' = N / (rho/2 U0^2 L^2 T) (the normalisation of
/// Figs. 5-7 with U0 fixed, so the arrows keep their lengths).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForceUnits {
    Meganewton,
    Nondimensional { force_n: f64, length_m: f64 },
}

/// The decimals that write a round value (1, 2 or 5 times a power of ten) exactly.
fn decimals_of(value: f64) -> usize {
    let power = value.abs().log10().floor();
    if power.is_finite() {
        (-power).clamp(0.0, 9.0) as usize
    } else {
        0
    }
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

    /// A force (N) in these units.
    pub fn force(self, force_n: f64) -> f64 {
        match self {
            ForceUnits::Meganewton => force_n * 1e-6,
            ForceUnits::Nondimensional { force_n: f, .. } => force_n / f,
        }
    }

    /// A moment (N m) in these units.
    pub fn moment(self, moment_n_m: f64) -> f64 {
        match self {
            ForceUnits::Meganewton => moment_n_m * 1e-6,
            ForceUnits::Nondimensional { force_n, length_m } => moment_n_m / (force_n * length_m),
        }
    }

    /// The time plots' axis labels for Y and N.
    pub fn axis_labels(self) -> [&'static str; 2] {
        match self {
            ForceUnits::Meganewton => ["Y (MN)", "N (MN m)"],
            ForceUnits::Nondimensional { .. } => {
                ["Y' = Y / (rho/2 U0^2 L T)", "N' = N / (rho/2 U0^2 L^2 T)"]
            }
        }
    }

    /// X, Y, N as written, with their units' names.
    pub fn write(self, f: Force3) -> String {
        let (x, y, n) = (self.force(f.x_n), self.force(f.y_n), self.moment(f.n_n_m));
        match self {
            ForceUnits::Meganewton => format!("X {x:.2}, Y {y:.2} MN, N {n:.1} MN m"),
            ForceUnits::Nondimensional { .. } => format!("X' {x:.4}, Y' {y:.4}, N' {n:.4}"),
        }
    }

    /// A moment alone, as written (a couple's label).
    pub fn write_moment(self, moment_n_m: f64) -> String {
        let n = self.moment(moment_n_m);
        match self {
            ForceUnits::Meganewton => format!("N {n:.1} MN m"),
            ForceUnits::Nondimensional { .. } => format!("N' {n:.4}"),
        }
    }

    /// The scale bar's force: 1, 2 or 5 times a power of ten in these units, at most
    /// `force_n` (N), as newtons.
    pub fn round_force_n(self, force_n: f64) -> f64 {
        let unit = self.force(1.0);
        round_value(force_n * unit) / unit
    }

    /// A round force (from [`ForceUnits::round_force_n`]) with its unit.
    pub fn force_text(self, force_n: f64) -> String {
        let value = self.force(force_n);
        let decimals = decimals_of(value);
        match self {
            ForceUnits::Meganewton => format!("{value:.decimals$} MN"),
            ForceUnits::Nondimensional { .. } => format!("{value:.decimals$} (X', Y')"),
        }
    }
}

/// One length per newton for every arrow of a run, and what is worth drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceScale {
    pub metres_per_newton: f64,
    /// The run's largest force and moment, which set the scale, the bar and the
    /// significance of a side force.
    pub largest: LargestForces,
}

impl ForceScale {
    /// The largest force (|(X, Y)| of any mechanism or the total, at any sample)
    /// drawn `longest_m` long.
    pub fn for_run(history: &History, longest_m: f64) -> Self {
        Self::for_largest(LargestForces::of_history(history), longest_m)
    }

    pub fn for_largest(largest: LargestForces, longest_m: f64) -> Self {
        Self {
            metres_per_newton: longest_m / largest.force_n.max(1.0),
            largest,
        }
    }

    /// The scale bar's force: round in `units`, near a quarter of the largest.
    pub fn bar_n(&self, units: ForceUnits) -> f64 {
        units.round_force_n(0.25 * self.largest.force_n.max(1.0))
    }

    /// Which side forces get a centre of action and which moments a curved arrow.
    pub fn significance(&self) -> Significance {
        Significance::of_largest(self.largest)
    }
}

/// 1, 2 or 5 times a power of ten, at most `value` (a positive value; 1 otherwise).
fn round_value(value: f64) -> f64 {
    if !(value > 0.0 && value.is_finite()) {
        return 1.0;
    }
    let power = 10f64.powf(value.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * power)
        .find(|v| *v <= value * (1.0 + 1e-12))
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
/// arrow around midship; a point beyond the hull named with its true x, the label at
/// the hull's end (the layout sets it beside the hull, with a leader).
pub fn draw_arrows(
    arrows: &[ForceArrow],
    frame: &DAffine2,
    scale: &ForceScale,
    length_m: f64,
    units: ForceUnits,
) -> ArrowDrawing {
    let mut out = ArrowDrawing::default();
    // Couples on circles of their own, the first innermost.
    let mut couples = 0usize;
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
                out.labels.push(Label {
                    at: place(frame, [drawn_at_m, 0.0]),
                    text: format!("{} acts beyond the hull: x = {x_m:.0} m", arrow.title()),
                });
            }
            ActionPoint::Couple => {
                let radius_m =
                    (COUPLE_RADIUS_LENGTHS + COUPLE_SPACING_LENGTHS * couples as f64) * length_m;
                couples += 1;
                let head_m = COUPLE_HEAD_LENGTHS * length_m;
                let (series, head, label) = couple(arrow, frame, radius_m, head_m, line, units);
                out.series.push(series);
                out.arrows.push(head);
                out.labels.push(label);
            }
            _ => {}
        }
    }
    out
}

/// The first couple's circle, as a fraction of Lpp; each further couple's circle is
/// wider by [`COUPLE_SPACING_LENGTHS`].
pub const COUPLE_RADIUS_LENGTHS: f64 = 0.12;
pub const COUPLE_SPACING_LENGTHS: f64 = 0.04;
/// Its head's length, as a fraction of Lpp: long enough for a full arrow head at the
/// ship panel's scale.
pub const COUPLE_HEAD_LENGTHS: f64 = 0.06;

/// A moment N as a three-quarter circle about midship, turning the way N turns the
/// ship (N > 0: bow to starboard), its head a full arrow over the circle's end.
fn couple(
    arrow: &ForceArrow,
    frame: &DAffine2,
    radius: f64,
    head_m: f64,
    line: LineStyle,
    units: ForceUnits,
) -> (Series, Arrow, Label) {
    let sign = arrow.force.n_n_m.signum();
    const STEPS: usize = 24;
    let at = |angle: f64| [radius * angle.cos(), radius * angle.sin()];
    let angle_of = |i: usize| sign * (-0.75 * PI + 1.5 * PI * i as f64 / STEPS as f64);
    let end_angle = angle_of(STEPS);
    // The head spans the circle's last stretch, as a chord; the line stops where the
    // head starts.
    let head_start = end_angle - sign * head_m / radius;
    let mut body: Vec<[f64; 2]> = (0..=STEPS)
        .map(angle_of)
        .take_while(|a| sign * (head_start - a) > 0.0)
        .map(at)
        .collect();
    body.push(at(head_start));
    let (from, end) = (at(head_start), at(end_angle));
    let head = Arrow {
        from: place(frame, from),
        to: place(frame, end),
        style: line,
        label: String::new(),
    };
    let label = Label {
        at: place(frame, at(0.5 * PI)),
        text: format!(
            "{}: {}",
            arrow.title(),
            units.write_moment(arrow.force.n_n_m)
        ),
    };
    (
        Series {
            label: String::new(),
            points: body.iter().map(|p| place(frame, *p)).collect(),
            style: line,
        },
        head,
        label,
    )
}

/// The scale bar: a round force in `units` as a horizontal arrow from `at` (drawing
/// coordinates), written in the same units as the legend and the time plots.
pub fn scale_bar(scale: &ForceScale, at: [f64; 2], units: ForceUnits) -> Arrow {
    let bar_n = scale.bar_n(units);
    Arrow {
        from: at,
        to: [at[0] + bar_n * scale.metres_per_newton, at[1]],
        style: LineStyle {
            width: 2.0,
            ..LineStyle::solid(style::INK)
        },
        label: format!("scale {}", units.force_text(bar_n)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body_frame::body_to_drawing;

    #[test]
    fn a_couple_has_a_full_head_turning_the_way_n_turns_the_ship() {
        let length_m = 300.0;
        let frame = body_to_drawing(0.0, 0.0, 0.0);
        let scale = ForceScale::for_largest(
            LargestForces {
                force_n: 1e6,
                moment_n_m: 1e8,
            },
            0.6 * length_m,
        );
        for n in [5e7, -5e7] {
            let arrow = ForceArrow::new(
                None,
                Force3::new(0.0, 0.0, n),
                length_m,
                scale.significance(),
            );
            assert_eq!(arrow.point, ActionPoint::Couple);
            let drawing = draw_arrows(&[arrow], &frame, &scale, length_m, ForceUnits::Meganewton);
            assert_eq!(
                drawing.arrows.len(),
                1,
                "no straight arrow for a pure moment"
            );
            let head = &drawing.arrows[0];
            let d = [head.to[0] - head.from[0], head.to[1] - head.from[1]];
            let length = d[0].hypot(d[1]);
            // A chord of the head's arc: close to its 0.06 L.
            assert!(
                length > 0.058 * length_m && length <= 0.06 * length_m,
                "{length}"
            );
            // N > 0 turns the bow to starboard: clockwise seen from above, north up
            // and east right, so the circle ends at the stern's starboard quarter
            // heading aft and to port (in the drawing: west and south).
            let r = COUPLE_RADIUS_LENGTHS * length_m;
            let end = [r * (0.75 * PI).sin() * n.signum(), r * (0.75 * PI).cos()];
            assert!((head.to[0] - end[0]).abs() < 1e-9 && (head.to[1] - end[1]).abs() < 1e-9);
            let expected = if n > 0.0 { [-1.0, -1.0] } else { [1.0, -1.0] };
            let cos = (d[0] * expected[0] + d[1] * expected[1]) / (length * 2f64.sqrt());
            assert!(cos > 0.95, "N {n}: head along {d:?}");
            assert_eq!(
                drawing.labels[0].text,
                format!("Total: N {:.1} MN m", n * 1e-6)
            );
            // The line ends where the head begins.
            let line = &drawing.series[0].points;
            assert_eq!(line[line.len() - 1], head.from);
        }
    }

    #[test]
    fn scale_bars_are_round_in_the_units_they_are_written_in() {
        assert_eq!(round_value(0.73), 0.5);
        assert_eq!(round_value(2_100.0), 2_000.0);
        assert_eq!(round_value(1_999.0), 1_000.0);
        assert_eq!(round_value(0.2), 0.2);
        let mn = ForceUnits::Meganewton;
        assert_eq!(mn.round_force_n(730_000.0), 500_000.0);
        assert_eq!(mn.force_text(500_000.0), "0.5 MN");
        assert_eq!(mn.force_text(2e6), "2 MN");
        assert_eq!(mn.force_text(2e3), "0.002 MN");
        // rho/2 U0^2 L T = 1e8 N: 3.7 MN is 0.037, the bar 0.02 of it.
        let coefficients = ForceUnits::Nondimensional {
            force_n: 1e8,
            length_m: 300.0,
        };
        let bar = coefficients.round_force_n(3.7e6);
        assert!((bar - 2e6).abs() < 1e-3, "{bar}");
        assert_eq!(coefficients.force_text(bar), "0.02 (X', Y')");
        assert_eq!(
            coefficients.write(Force3::new(-1e6, 2e6, 3e8)),
            "X' -0.0100, Y' 0.0200, N' 0.0100"
        );
        assert_eq!(
            mn.write(Force3::new(-1e6, 2.346e6, 3e8)),
            "X -1.00, Y 2.35 MN, N 300.0 MN m"
        );
    }
}
