//! The trajectory figure (as the paper's Figs. 14, 16, 20, 22): each run's track of
//! midship in earth axes, x0 up and y0 to the right, with the hull's outline drawn to
//! scale at fixed time intervals and at the end of the run.

use std::f64::consts::FRAC_PI_2;

use crate::body_frame::{body_to_drawing, place};
use crate::model::ship::Ship;
use crate::plot::color::Color;
use crate::plot::figure::{Axis, Figure, LegendPosition, LineStyle, Panel, Series, Shape};
use crate::simulation::history::{Component, History};

use super::LabelledRun;
use super::extent::{HEADING_OUTLINE_STEP_DEG, heading_outline_times_s, outlines_by_heading};

/// Outline spacings to choose from, in seconds; beyond the last, multiples of 1800 s.
const NICE_INTERVALS_S: [f64; 22] = [
    1.0, 2.0, 3.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0, 90.0, 120.0, 180.0, 240.0, 300.0,
    360.0, 450.0, 600.0, 900.0, 1200.0, 1800.0, 2400.0,
];
/// At most this many intervals along the longest run.
const MAX_INTERVALS: f64 = 12.0;

/// The waterline outline drawn on trajectories: length Lpp and beam B.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HullOutline {
    pub length_m: f64,
    pub beam_m: f64,
}

impl HullOutline {
    /// Lpp and B of the ship (Tables 1 and 2).
    pub fn of_ship(ship: &Ship) -> Self {
        Self {
            length_m: ship.hull.length_m,
            beam_m: ship.beam_m,
        }
    }

    /// The outline in body axes (x forward, y to starboard, origin at midship): a
    /// transom stern with chamfered corners, parallel sides, and a bow rounded as a
    /// quarter ellipse over the forward 30 % of the length. A simple polygon,
    /// clockwise seen from above (port side first, from the stern to the stem).
    pub fn body_polygon(&self) -> Vec<[f64; 2]> {
        let (l, b) = (self.length_m, 0.5 * self.beam_m);
        let stern = -0.5 * l;
        let shoulder = 0.2 * l;
        let bow_length = 0.5 * l - shoulder;
        const BOW_STEPS: usize = 10;
        let mut points = vec![[stern, -0.7 * b], [stern + 0.03 * l, -b], [shoulder, -b]];
        // Port side of the bow from the shoulder to the stem ...
        for i in 1..BOW_STEPS {
            let t = FRAC_PI_2 * i as f64 / BOW_STEPS as f64;
            points.push([shoulder + bow_length * t.sin(), -b * t.cos()]);
        }
        points.push([0.5 * l, 0.0]);
        // ... and back down the starboard side.
        for i in (1..BOW_STEPS).rev() {
            let t = FRAC_PI_2 * i as f64 / BOW_STEPS as f64;
            points.push([shoulder + bow_length * t.sin(), b * t.cos()]);
        }
        points.extend([[shoulder, b], [stern + 0.03 * l, b], [stern, 0.7 * b]]);
        points
    }

    /// The outline placed with midship at (x0, y0) and heading psi, Eqs. (1)-(2), in
    /// plot coordinates [y0, x0] (y0 to the right, x0 up).
    pub fn placed(&self, x0_m: f64, y0_m: f64, psi_rad: f64) -> Vec<[f64; 2]> {
        let frame = body_to_drawing(x0_m, y0_m, psi_rad);
        self.body_polygon()
            .into_iter()
            .map(|point| place(&frame, point))
            .collect()
    }
}

/// The spacing of outlines along the tracks: the smallest "nice" interval giving at
/// most 12 intervals over the longest run (so about 8-12 outlines).
pub fn outline_interval_s(longest_run_s: f64) -> Option<f64> {
    if !(longest_run_s.is_finite() && longest_run_s > 0.0) {
        return None;
    }
    let wanted = longest_run_s / MAX_INTERVALS;
    let interval = NICE_INTERVALS_S
        .iter()
        .copied()
        .find(|&s| s >= wanted)
        .unwrap_or_else(|| (wanted / 1800.0).ceil() * 1800.0);
    Some(interval)
}

/// Times of a run's outlines: every `interval` from t = 0, and the end (a multiple
/// closer than a quarter interval to the end gives way to it).
pub fn outline_times_s(history: &History, interval_s: Option<f64>) -> Vec<f64> {
    let (Some(first), Some(last)) = (history.samples.first(), history.last()) else {
        return Vec::new();
    };
    let (start, end) = (first.time_s, last.time_s);
    let mut times = Vec::new();
    if let Some(step) = interval_s.filter(|s| *s > 0.0 && s.is_finite()) {
        let mut k = 0.0;
        loop {
            let t = start + k * step;
            if t > end - 0.25 * step {
                break;
            }
            times.push(t);
            k += 1.0;
        }
    }
    times.push(end);
    times
}

/// The outlines of one run, filled with `fill` and edged in `color`.
fn run_outlines(
    history: &History,
    outline: &HullOutline,
    times_s: &[f64],
    fill: Color,
    color: Color,
) -> Vec<Shape> {
    times_s
        .iter()
        .filter_map(|&t| {
            let x0 = history.value_at(Component::X0, t)?;
            let y0 = history.value_at(Component::Y0, t)?;
            let psi = history.value_at(Component::Psi, t)?;
            Some(Shape {
                points: outline.placed(x0, y0, psi),
                fill,
                outline: Some(LineStyle {
                    width: 1.0,
                    ..LineStyle::solid(color)
                }),
            })
        })
        .collect()
}

/// The trajectory figure of `runs`, outlines drawn with `outline`. No runs: an
/// empty panel.
pub fn figure(runs: &[LabelledRun], outline: HullOutline) -> Figure {
    let mut panel = Panel::new("Trajectory", Axis::new("y0 (m)"), Axis::new("x0 (m)"));
    panel.equal_scale = true;
    panel.legend = LegendPosition::TopLeft;
    let drawn: Vec<_> = runs.iter().map(LabelledRun::drawn_history).collect();
    let by_heading = outlines_by_heading(drawn.iter().map(|h| h.as_ref()));
    let longest = drawn.iter().map(|h| h.duration_s()).fold(0.0, f64::max);
    let interval = outline_interval_s(longest);
    let step_rad = HEADING_OUTLINE_STEP_DEG.to_radians();
    for (i, (labelled, history)) in runs.iter().zip(&drawn).enumerate() {
        let history = history.as_ref();
        let series = Series {
            label: labelled.label.clone(),
            points: history
                .samples
                .iter()
                .map(|s| [s.state.y0_m, s.state.x0_m])
                .collect(),
            style: labelled.style.line(i),
        };
        let times_s = history.samples.iter().map(|s| s.time_s).collect();
        panel.push_timed_series(series, times_s);
        let (fill, color) = (labelled.style.outline_fill(i), labelled.style.color(i));
        let times = if by_heading {
            heading_outline_times_s(history, step_rad)
        } else {
            outline_times_s(history, interval)
        };
        panel
            .shapes
            .extend(run_outlines(history, &outline, &times, fill, color));
    }
    let title = match interval {
        _ if by_heading => format!(
            "Trajectories (ship outlines every {HEADING_OUTLINE_STEP_DEG} deg of heading change and at the end)"
        ),
        Some(s) => format!("Trajectories (ship outlines every {s} s and at the end)"),
        None => "Trajectories".to_string(),
    };
    Figure::new(title, 1, vec![panel])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::motion::ShipState;
    use crate::plot::figures::style;
    use crate::plot::figures::test_support::{run_of_states, tanker};

    const TANKER: HullOutline = HullOutline {
        length_m: 290.0,
        beam_m: 47.5,
    };

    fn extent(points: &[[f64; 2]], axis: usize) -> [f64; 2] {
        points
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], p| {
                [lo.min(p[axis]), hi.max(p[axis])]
            })
    }

    #[test]
    fn outline_is_lpp_by_beam_with_the_bow_forward() {
        let body = TANKER.body_polygon();
        assert_eq!(extent(&body, 0), [-145.0, 145.0]);
        assert_eq!(extent(&body, 1), [-23.75, 23.75]);
        // The stem is the only point at the forward end, on the centreline.
        let stem: Vec<&[f64; 2]> = body.iter().filter(|p| p[0] == 145.0).collect();
        assert_eq!(stem, [&[145.0, 0.0]]);
        // Square-ish stern: a transom of 70 % of the beam.
        let transom: Vec<&[f64; 2]> = body.iter().filter(|p| p[0] == -145.0).collect();
        assert_eq!(transom.len(), 2);
        assert_eq!(HullOutline::of_ship(&tanker()), TANKER);
    }

    #[test]
    fn heading_90_puts_the_bow_to_the_right() {
        // psi = 90 deg (to starboard): the bow points along +y0, to the right.
        let placed = TANKER.placed(100.0, 200.0, FRAC_PI_2);
        let [y_lo, y_hi] = extent(&placed, 0);
        let [x_lo, x_hi] = extent(&placed, 1);
        assert!((y_hi - (200.0 + 145.0)).abs() < 1e-9 && (y_lo - (200.0 - 145.0)).abs() < 1e-9);
        assert!((x_hi - (100.0 + 23.75)).abs() < 1e-9 && (x_lo - (100.0 - 23.75)).abs() < 1e-9);
        let stem = TANKER.placed(100.0, 200.0, FRAC_PI_2)[12];
        assert!((stem[0] - 345.0).abs() < 1e-9 && (stem[1] - 100.0).abs() < 1e-9);
        // Port side (y < 0 in body axes) is then toward +x0, i.e. up.
        let port_shoulder = TANKER.placed(0.0, 0.0, FRAC_PI_2)[2];
        assert!((port_shoulder[1] - 23.75).abs() < 1e-9);
        // psi = 0: the bow points up (+x0).
        let ahead = TANKER.placed(0.0, 0.0, 0.0);
        assert_eq!(extent(&ahead, 1), [-145.0, 145.0]);
        assert_eq!(ahead[12], [0.0, 145.0]);
    }

    #[test]
    fn figure_tracks_and_outlines_of_a_run() {
        let ship = tanker();
        // A ship moving to starboard at heading 90 deg for 600 s, sampled each second.
        let states: Vec<ShipState> = (0..=600)
            .map(|t| ShipState {
                x0_m: 0.0,
                y0_m: 5.0 * t as f64,
                psi_rad: FRAC_PI_2,
                u_m_s: 5.0,
                ..ShipState::default()
            })
            .collect();
        let run = run_of_states(&ship, &states);
        let runs = [LabelledRun::new("run A".to_string(), &run)];
        let figure = figure(&runs, TANKER);
        let panel = &figure.panels[0];
        assert!(panel.equal_scale);
        assert_eq!(panel.x.label, "y0 (m)");
        assert_eq!(panel.y.label, "x0 (m)");
        assert_eq!(panel.series.len(), 1);
        assert_eq!(panel.series[0].label, "run A");
        assert_eq!(panel.series[0].points.len(), 601);
        assert_eq!(panel.series[0].points[600], [3000.0, 0.0]);
        // 600 s / 12 = 50 s -> every 60 s: t = 0, 60, ..., 540, and the end.
        assert_eq!(panel.shapes.len(), 11);
        let last = &panel.shapes[10];
        let [y_lo, y_hi] = extent(&last.points, 0);
        assert!((y_hi - 3145.0).abs() < 1e-6 && (y_lo - 2855.0).abs() < 1e-6);
        assert_eq!(
            last.fill,
            Color::series(0).with_alpha(style::OUTLINE_FILL_ALPHA)
        );
        assert!(last.fill.a < 255);
        // As a ghost: grey and dashed, its outlines fainter and edged in grey.
        let ghost = [runs[0].clone().with_style(super::super::RunStyle::Ghost)];
        let ghosted = super::figure(&ghost, TANKER);
        let panel = &ghosted.panels[0];
        assert_eq!(panel.series[0].style.color, style::GHOST);
        assert_eq!(
            panel.series[0].style.dash,
            crate::plot::figure::Dash::ShortDash
        );
        let last = &panel.shapes[10];
        assert_eq!(
            last.fill,
            style::GHOST.with_alpha(style::OUTLINE_FILL_ALPHA / 2)
        );
        assert_eq!(last.outline.as_ref().map(|o| o.color), Some(style::GHOST));
    }

    #[test]
    fn outline_spacing_gives_8_to_12_intervals() {
        for duration in [60.0, 100.0, 333.0, 700.0, 1000.0, 2500.0, 9000.0, 50_000.0] {
            let step = outline_interval_s(duration).unwrap_or(f64::NAN);
            let intervals = duration / step;
            assert!((8.0..=12.0).contains(&intervals), "{duration}: {step}");
        }
        assert_eq!(outline_interval_s(0.0), None);
        assert_eq!(outline_interval_s(f64::NAN), None);
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        let ship = tanker();
        let empty = figure(&[], TANKER);
        assert_eq!(empty.panels.len(), 1);
        assert!(empty.panels[0].series.is_empty() && empty.panels[0].shapes.is_empty());
        let single = run_of_states(&ship, &[ShipState::default()]);
        let none = run_of_states(&ship, &[]);
        let runs = [
            LabelledRun::new("one sample".to_string(), &single),
            LabelledRun::new("no samples".to_string(), &none),
        ];
        let f = figure(&runs, TANKER);
        assert_eq!(f.panels[0].series.len(), 2);
        assert_eq!(f.panels[0].shapes.len(), 1);
    }
}
