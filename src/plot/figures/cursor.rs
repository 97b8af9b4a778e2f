//! The time cursor on the figures of runs: a vertical line at its time in every
//! time-history panel, and the hull where the ship is then on a trajectory (a marker
//! on the playback's small overview).

use super::HullOutline;
use super::playback::ship::{frame_of, hull_shape};
use super::style::{self, CURSOR};
use crate::playback::instant_at;
use crate::plot::figure::{Figure, Panel, Shape};
use crate::simulation::history::History;

/// The marker's half-size as a fraction of the larger side of the panel's data.
const MARKER_FRACTION: f64 = 0.03;

/// A diamond at `at` (panel data), sized to the panel's series.
pub fn cursor_marker(panel: &Panel, at: [f64; 2]) -> Shape {
    let (lo, hi) = panel.series.iter().flat_map(|s| &s.points).fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    let size = MARKER_FRACTION * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1.0);
    let [x, y] = at;
    Shape {
        points: vec![[x + size, y], [x, y + size], [x - size, y], [x, y - size]],
        fill: CURSOR,
        outline: None,
    }
}

/// Draws the cursor at `time_s` as a vertical line across each panel's curves (the
/// time-history figure, whose panels all have time along x).
pub fn mark_time_histories(figure: &mut Figure, time_s: f64) {
    for panel in &mut figure.panels {
        if let Some([lo, hi]) = style::y_extent(&panel.series) {
            panel.series.push(style::cursor_line(time_s, lo, hi));
        }
    }
}

/// Draws the hull where the run of `history` is at `time_s`, in the cursor's colour,
/// on each panel of a trajectory figure (y0 along x, x0 up); nothing for a run without
/// samples.
pub fn mark_trajectory(figure: &mut Figure, outline: &HullOutline, history: &History, time_s: f64) {
    let Some(instant) = instant_at(history, time_s) else {
        return;
    };
    let frame = frame_of(&instant.state);
    for panel in &mut figure.panels {
        panel
            .shapes
            .push(hull_shape(outline, &frame, CURSOR, style::INK));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::figure::{Axis, Series};
    use crate::plot::figures::style::reference;

    #[test]
    fn the_marker_is_sized_to_the_panels_data() {
        let mut panel = Panel::new("", Axis::new("y"), Axis::new("x"));
        panel.series.push(Series {
            label: String::new(),
            points: vec![[0.0, 0.0], [200.0, 1000.0]],
            style: reference(),
        });
        let shape = cursor_marker(&panel, [50.0, 100.0]);
        // 3 % of the larger side, 1000 m.
        assert_eq!(
            shape.points,
            vec![[80.0, 100.0], [50.0, 130.0], [20.0, 100.0], [50.0, 70.0]]
        );
    }
}
