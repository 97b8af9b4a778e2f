//! The playback figures: a run at one instant. On the left the ship to scale on its
//! track so far, the ghost run's ship at the same time, the velocity with the drift
//! angle, the rudder at its executed angle, an arrow per mechanism and the total at
//! its centre of action (one force scale, with a bar) and the pivot point. On the
//! right the whole trajectory with a marker and the readout, and the side force and
//! yaw moment of each mechanism against time with the cursor.
//!
//! The app's playback view, `quadrant animate` and the snapshots all draw these
//! figures, so the window and the exported frames are the same picture.

pub mod forces;
pub mod on_ship;
pub mod ship;

use crate::model::ship::Ship;
use crate::playback::{Instant, Mechanism, Readout, instant_at};
use crate::plot::figure::{Axis, Figure, LegendPosition, Panel, Series};
use crate::plot::figures::cursor::cursor_marker;
use crate::plot::figures::{HullOutline, LabelledRun, force_history, style};
use crate::simulation::history::History;
use on_ship::{ForcePicture, draw_on_ship};

pub use forces::{ForceScale, ForceUnits};

/// The longest arrow of a run is this fraction of Lpp.
pub const LONGEST_ARROW_LENGTHS: f64 = 0.6;
/// The ship panel shows this many ship lengths around midship (each way).
pub const VIEW_HALF_LENGTHS: f64 = 0.75;

/// What the playback shows.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaybackOptions {
    pub time_s: f64,
    /// The mechanisms drawn (the total is always drawn; the wind only in wind).
    pub shown: Vec<Mechanism>,
    pub nondimensional: bool,
}

impl PlaybackOptions {
    pub fn at(time_s: f64) -> Self {
        Self {
            time_s,
            shown: Mechanism::WITH_WIND.to_vec(),
            nondimensional: false,
        }
    }

    /// The units of the legend, the scale bar and the time plots.
    pub fn units(&self, ship: &Ship, run: &LabelledRun) -> ForceUnits {
        if self.nondimensional {
            ForceUnits::nondimensional(ship, run.run.setup.approach_speed_m_s)
        } else {
            ForceUnits::Meganewton
        }
    }
}

/// The points of a history up to `time_s`, ending at the interpolated instant.
fn track_until(history: &History, instant: &Instant) -> Vec<[f64; 2]> {
    let mut points: Vec<[f64; 2]> = history
        .samples
        .iter()
        .take_while(|s| s.time_s < instant.time_s)
        .map(|s| [s.state.y0_m, s.state.x0_m])
        .collect();
    points.push([instant.state.y0_m, instant.state.x0_m]);
    points
}

/// The ship panel: the run's ship and forces at the instant, the ghost behind.
fn ship_panel(
    ship: &Ship,
    run: &LabelledRun,
    ghost: Option<&LabelledRun>,
    instant: &Instant,
    options: &PlaybackOptions,
) -> Panel {
    let length_m = ship.hull.length_m;
    let outline = HullOutline::of_ship(ship);
    let units = options.units(ship, run);
    let view = ship::close_up_view(&instant.state);
    let on_view = |points: Vec<[f64; 2]>| ship::mapped(&view, points.into_iter());
    let half = VIEW_HALF_LENGTHS * length_m;
    let (x, y) = ship::close_up_axes(half);
    let mut panel = Panel::new(format!("t = {:.1} s", instant.time_s), x, y);
    panel.equal_scale = true;
    // Under the panel: the arrows and their labels reach any corner of it.
    panel.legend = LegendPosition::Below;
    if let Some(ghost) = ghost
        && let Some(at) = instant_at(&ghost.run.history, instant.time_s)
    {
        panel.series.push(Series {
            label: String::new(),
            points: on_view(track_until(&ghost.run.history, &at)),
            style: style::RunStyle::Ghost.line(1),
        });
        let frame = view * ship::frame_of(&at.state);
        panel.shapes.push(ship::hull_shape(
            &outline,
            &frame,
            style::GHOST.with_alpha(60),
            style::GHOST,
        ));
    }
    panel.series.push(Series {
        label: String::new(),
        points: on_view(track_until(&run.run.history, instant)),
        style: run.style.line(0),
    });
    let frame = view * ship::frame_of(&instant.state);
    panel.shapes.push(ship::hull_shape(
        &outline,
        &frame,
        run.style.color(0).with_alpha(90),
        run.style.color(0),
    ));
    let scale = ForceScale::for_run(&run.run.history, LONGEST_ARROW_LENGTHS * length_m);
    let picture = ForcePicture {
        scale: &scale,
        units,
        shown: &options.shown,
        scale_bar_at: [-0.95 * half, -0.9 * half],
    };
    draw_on_ship(&mut panel, ship, instant, &frame, &picture);
    panel
}

/// The whole trajectory, faint, with the part so far in colour, a marker at the
/// instant and the readout.
fn overview_panel(run: &LabelledRun, instant: &Instant) -> Panel {
    let mut panel = Panel::new("Trajectory", Axis::new("y0 (m)"), Axis::new("x0 (m)"));
    panel.equal_scale = true;
    panel.legend = LegendPosition::None;
    let history = &run.run.history;
    panel.series.push(Series {
        label: String::new(),
        points: history
            .samples
            .iter()
            .map(|s| [s.state.y0_m, s.state.x0_m])
            .collect(),
        style: style::reference(),
    });
    panel.series.push(Series {
        label: String::new(),
        points: track_until(history, instant),
        style: run.style.line(0),
    });
    let marker = cursor_marker(&panel, [instant.state.y0_m, instant.state.x0_m]);
    panel.shapes.push(marker);
    panel.notes = Readout::of(instant)
        .motion
        .into_iter()
        .map(|(label, value)| format!("{label} = {value}"))
        .collect();
    panel
}

/// Y and N of the shown mechanisms and the total against time, with the cursor, in
/// the units of the ship panel's legend.
fn time_panels(
    run: &LabelledRun,
    options: &PlaybackOptions,
    units: ForceUnits,
    time_s: f64,
) -> [Panel; 2] {
    let make = |title: &str, label: &str, pick: &dyn Fn(crate::model::Force3) -> f64| {
        let mut panel = Panel::new(title, Axis::new("t (s)"), Axis::new(label));
        panel.legend = LegendPosition::None;
        panel.reference_lines.push((0.0, style::reference()));
        let shown =
            |s: &Series| s.label == "Total" || options.shown.iter().any(|m| m.title() == s.label);
        panel.series = force_history::component_series(&run.run.history, pick)
            .into_iter()
            .filter(shown)
            .collect();
        if let Some([lo, hi]) = style::y_extent(&panel.series) {
            panel.series.push(style::cursor_line(time_s, lo, hi));
        }
        panel
    };
    let [y_label, n_label] = units.axis_labels();
    [
        make("Side force", y_label, &|f| units.force(f.y_n)),
        make("Yaw moment", n_label, &|f| units.moment(f.n_n_m)),
    ]
}

/// The two playback figures (ship; trajectory and time plots), side by side; none for
/// a run without samples.
pub fn figures(
    ship: &Ship,
    run: &LabelledRun,
    ghost: Option<&LabelledRun>,
    options: &PlaybackOptions,
) -> Vec<Figure> {
    let Some(instant) = instant_at(&run.run.history, options.time_s) else {
        return Vec::new();
    };
    let left = Figure::new(
        format!("Forces in motion: {}", run.label),
        1,
        vec![ship_panel(ship, run, ghost, &instant, options)],
    );
    let units = options.units(ship, run);
    let [side, moment] = time_panels(run, options, units, instant.time_s);
    let right = Figure::new(
        String::new(),
        1,
        vec![overview_panel(run, &instant), side, moment],
    );
    vec![left, right]
}

#[cfg(test)]
mod tests;
