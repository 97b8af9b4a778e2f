//! The app's views and the figures they show. The ghost (the file's values) is drawn
//! in grey behind the edited run.

use crate::maneuver::ManeuverRun;
use crate::plot::color::Color;
use crate::plot::figure::{Dash, Figure};
use crate::plot::figures::{FigureName, LabelledRun, build};
use crate::ship::Ship;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum View {
    Trajectory,
    Time,
    Forces,
    CrossFlow,
    Propulsion,
    Characteristics,
    Sensitivity,
}

impl View {
    pub const ALL: [View; 7] = [
        View::Trajectory,
        View::Time,
        View::Forces,
        View::CrossFlow,
        View::Propulsion,
        View::Characteristics,
        View::Sensitivity,
    ];

    /// The name the command line uses (`--view`).
    pub fn name(self) -> &'static str {
        match self {
            View::Trajectory => "trajectory",
            View::Time => "time",
            View::Forces => "forces",
            View::CrossFlow => "crossflow",
            View::Propulsion => "propulsion",
            View::Characteristics => "characteristics",
            View::Sensitivity => "sensitivity",
        }
    }

    pub fn title(self) -> &'static str {
        match self {
            View::Trajectory => "Trajectory",
            View::Time => "Time histories",
            View::Forces => "Hull forces",
            View::CrossFlow => "Cross flow",
            View::Propulsion => "Propeller and rudder",
            View::Characteristics => "Characteristics",
            View::Sensitivity => "Sensitivity",
        }
    }
}

impl std::str::FromStr for View {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, String> {
        View::ALL
            .into_iter()
            .find(|v| v.name().eq_ignore_ascii_case(text.trim()))
            .ok_or_else(|| {
                let names: Vec<_> = View::ALL.iter().map(|v| v.name()).collect();
                format!("unknown view `{text}`; valid: {}", names.join(", "))
            })
    }
}

/// Which of Figs. 5-7 the hull-forces view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HullFigure {
    Drift,
    Yaw,
    CrossFlow,
}

pub const GHOST_LABEL: &str = "file values";
const GHOST: Color = Color::rgb(150, 150, 150);

/// Greys out everything drawn in `color` (the ghost run's colour) and dashes its lines.
fn grey_out(figure: &mut Figure, color: Color) {
    for panel in &mut figure.panels {
        for series in &mut panel.series {
            if series.style.color == color {
                series.style.color = GHOST;
                series.style.dash = Dash::ShortDash;
            }
        }
        for shape in &mut panel.shapes {
            if shape.fill.r == color.r && shape.fill.g == color.g && shape.fill.b == color.b {
                shape.fill = GHOST.with_alpha(shape.fill.a / 2);
                if let Some(outline) = &mut shape.outline {
                    outline.color = GHOST;
                }
            }
        }
    }
}

/// The figures of a plot view (several are drawn side by side).
pub fn figures(
    view: View,
    hull: HullFigure,
    ship: &Ship,
    file_ship: &Ship,
    label: &str,
    current: Option<&ManeuverRun>,
    ghost: Option<&ManeuverRun>,
) -> Vec<Figure> {
    let mut runs = Vec::new();
    if let Some(run) = current {
        runs.push(LabelledRun::new(label, run));
    }
    let ghost_index = runs.len();
    if let Some(run) = ghost {
        runs.push(LabelledRun::new(GHOST_LABEL, run));
    }
    let with_ghost = |name: FigureName| {
        let mut figure = build(name, ship, &runs);
        if ghost.is_some() {
            grey_out(&mut figure, Color::series(ghost_index));
        }
        figure
    };
    match view {
        View::Trajectory => vec![with_ghost(FigureName::Trajectory)],
        View::Time => vec![with_ghost(FigureName::Timeseries)],
        View::Forces => {
            let name = match hull {
                HullFigure::Drift => FigureName::Fig5,
                HullFigure::Yaw => FigureName::Fig6,
                HullFigure::CrossFlow => FigureName::Fig7,
            };
            vec![with_file_total(
                build(name, ship, &[]),
                build(name, file_ship, &[]),
            )]
        }
        View::CrossFlow => vec![with_file_total(
            build(FigureName::Fig8, ship, &[]),
            build(FigureName::Fig8, file_ship, &[]),
        )],
        View::Propulsion => vec![
            with_file_total(
                build(FigureName::Fig9, ship, &[]),
                build(FigureName::Fig9, file_ship, &[]),
            ),
            with_file_total(
                build(FigureName::Fig10, ship, &[]),
                build(FigureName::Fig10, file_ship, &[]),
            ),
        ],
        // The sensitivity explorer builds its own chart from its sweep.
        View::Characteristics | View::Sensitivity => Vec::new(),
    }
}

/// Adds the file's solid curves (totals and characteristics) in grey behind the edited
/// ones, so a coefficient change shows against where it started.
fn with_file_total(mut edited: Figure, file: Figure) -> Figure {
    for (panel, base) in edited.panels.iter_mut().zip(file.panels) {
        let mut ghosts: Vec<_> = base
            .series
            .into_iter()
            .filter(|s| s.style.dash == Dash::Solid && !s.label.is_empty())
            .map(|mut s| {
                s.style.color = GHOST;
                s.style.dash = Dash::ShortDash;
                s.label = format!("{} ({GHOST_LABEL})", s.label);
                s
            })
            .collect();
        // Behind the edited curves; identical curves then simply hide the ghost.
        ghosts.append(&mut panel.series);
        panel.series = ghosts;
    }
    edited
}
