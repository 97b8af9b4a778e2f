use super::*;
use crate::condition::Condition;
use crate::maneuver::{Maneuver, RunSetup, simulate};
use crate::plot::figures::test_support::tanker;

fn turn() -> crate::maneuver::ManeuverRun {
    let ship = tanker();
    let mut setup = RunSetup::new(
        &ship,
        Condition::Csrs,
        Maneuver::parse("turning:-35").unwrap_or_else(|e| panic!("{e}")),
    );
    setup.duration_s = Some(900.0);
    simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_ship_panel_draws_each_shown_mechanism_and_the_pivot_point() {
    let ship = tanker();
    let run = turn();
    let labelled = LabelledRun::new("turn", &run);
    let ghost = LabelledRun::new("ghost", &run).with_style(style::RunStyle::Ghost);
    let figures = figures(&ship, &labelled, Some(&ghost), &PlaybackOptions::at(800.0));
    assert_eq!(figures.len(), 2);
    let panel = &figures[0].panels[0];
    assert_eq!(panel.title, "t = 800.0 s");
    // Ghost and ship outlines and the pivot point's diamond.
    assert_eq!(panel.shapes.len(), 3);
    let pivot = panel
        .labels
        .iter()
        .find(|l| l.text.starts_with("pivot point"))
        .map(|l| l.text.clone());
    // In the steady turn the pivot point is well forward (about 129 m at 1500 s).
    let x_p: f64 = pivot
        .as_deref()
        .and_then(|t| {
            t.trim_start_matches("pivot point ")
                .trim_end_matches(" m")
                .parse()
                .ok()
        })
        .unwrap_or(f64::NAN);
    assert!(x_p > 110.0 && x_p < 145.0, "{pivot:?}");
    let legend: Vec<&str> = panel
        .series
        .iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| s.label.as_str())
        .collect();
    assert_eq!(legend.len(), 7);
    assert!(legend[5].starts_with("Rudder: X "), "{legend:?}");
    assert!(legend[6].starts_with("Total: "), "{legend:?}");
    // The view is centred on midship, 0.75 L each way.
    let instant = instant_at(&run.history, 800.0).unwrap_or_else(|| panic!("empty"));
    assert_eq!(
        panel.x.range,
        Some([instant.state.y0_m - 217.5, instant.state.y0_m + 217.5])
    );
    // Hiding all but the rudder leaves its arrow, the total's, velocity and scale bar.
    let options = PlaybackOptions {
        shown: vec![Mechanism::Rudder],
        ..PlaybackOptions::at(800.0)
    };
    let only_rudder = figures_for(&ship, &labelled, &options);
    assert_eq!(only_rudder[0].panels[0].arrows.len(), 4);
    // The time panels keep the rudder and the total, and the cursor.
    assert_eq!(only_rudder[1].panels[1].series.len(), 3);
    // Nondimensional: the same arrows, written as coefficients.
    let options = PlaybackOptions {
        nondimensional: true,
        ..PlaybackOptions::at(800.0)
    };
    let coefficients = figures_for(&ship, &labelled, &options);
    let (dimensional, scaled) = (
        &figures[0].panels[0].arrows,
        &coefficients[0].panels[0].arrows,
    );
    let n = dimensional.len();
    assert_eq!(scaled.len(), n);
    assert_eq!(scaled[..n - 1], dimensional[..n - 1]);
    assert!(
        dimensional[n - 1].label.ends_with(" kN"),
        "{}",
        dimensional[n - 1].label
    );
    assert!(
        scaled[n - 1].label.ends_with("(X', Y')"),
        "{}",
        scaled[n - 1].label
    );
    assert!(
        coefficients[0].panels[0]
            .series
            .iter()
            .any(|s| s.label.contains("Y' "))
    );
}

fn figures_for(ship: &Ship, run: &LabelledRun, options: &PlaybackOptions) -> Vec<Figure> {
    figures(ship, run, None, options)
}

#[test]
fn the_readout_follows_the_instant() {
    let ship = tanker();
    let run = turn();
    let labelled = LabelledRun::new("turn", &run);
    let figures = figures(&ship, &labelled, None, &PlaybackOptions::at(1e9));
    // Clamped to the end of the run.
    assert_eq!(figures[0].panels[0].title, "t = 900.0 s");
    let notes = &figures[1].panels[0].notes;
    assert_eq!(notes[0], "t = 900.0 s");
    assert!(
        notes.iter().any(|n| n.starts_with("delta = -35.0 deg")),
        "{notes:?}"
    );
}
