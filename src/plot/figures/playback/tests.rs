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
    // Midship is the origin, north up, 0.75 L each way: the track so far (the ship's
    // series, after the ghost's) ends there, at the present position.
    assert_eq!(panel.x.range, Some([-217.5, 217.5]));
    assert_eq!(panel.y.range, Some([-217.5, 217.5]));
    assert_eq!(panel.x.label, "east of midship (m)");
    let track = &panel.series[1].points;
    let present = track.last().copied().unwrap_or([f64::NAN; 2]);
    assert!(
        present[0].abs() < 1e-9 && present[1].abs() < 1e-9,
        "{present:?}"
    );
    // 800 s into the turn the ship is far from where it started: the track's start
    // is drawn that far from midship, and the panel's numbers stay those of the
    // close-up.
    let instant = instant_at(&run.history, 800.0).unwrap_or_else(|| panic!("empty"));
    let start = track.first().copied().unwrap_or([f64::NAN; 2]);
    assert!((start[0] + instant.state.y0_m).abs() < 1e-6, "{start:?}");
    assert!((start[1] + instant.state.x0_m).abs() < 1e-6, "{start:?}");
    assert!(instant.state.y0_m.hypot(instant.state.x0_m) > 500.0);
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
        dimensional[n - 1].label.ends_with(" MN"),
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

/// The value at `time_s` of the series `label` of a time panel (linear between points).
fn series_at(panel: &Panel, label: &str, time_s: f64) -> f64 {
    let points = &panel
        .series
        .iter()
        .find(|s| s.label == label)
        .unwrap_or_else(|| panic!("no series {label}"))
        .points;
    let i = points
        .partition_point(|p| p[0] <= time_s)
        .clamp(1, points.len() - 1);
    let (a, b) = (points[i - 1], points[i]);
    a[1] + (b[1] - a[1]) * (time_s - a[0]) / (b[0] - a[0])
}

/// The number after `key` in a legend text such as "Rudder: X -0.12, Y 1.23 MN, ...".
fn legend_value(text: &str, key: &str) -> f64 {
    let at = text
        .find(key)
        .unwrap_or_else(|| panic!("{key} not in {text}"))
        + key.len();
    text[at..]
        .split([',', ' '])
        .find(|w| !w.is_empty())
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no number after {key} in {text}"))
}

#[test]
fn legend_scale_bar_and_time_plots_share_their_units() {
    let ship = tanker();
    let run = turn();
    let labelled = LabelledRun::new("turn", &run);
    let t = 300.0;
    for nondimensional in [false, true] {
        let options = PlaybackOptions {
            nondimensional,
            ..PlaybackOptions::at(t)
        };
        let figures = figures_for(&ship, &labelled, &options);
        let ship_panel = &figures[0].panels[0];
        let [side, moment] = [&figures[1].panels[1], &figures[1].panels[2]];
        let legend = |title: &str| {
            ship_panel
                .series
                .iter()
                .find(|s| s.label.starts_with(&format!("{title}: ")))
                .map(|s| s.label.clone())
                .unwrap_or_else(|| panic!("no legend for {title}"))
        };
        let bar = ship_panel
            .arrows
            .last()
            .map(|a| a.label.clone())
            .unwrap_or_default();
        let (y_key, n_key) = if nondimensional {
            assert!(
                side.y.label.starts_with("Y' = Y / (rho/2 U0^2 L T)"),
                "{}",
                side.y.label
            );
            assert!(moment.y.label.starts_with("N' = N / (rho/2 U0^2 L^2 T)"));
            assert!(bar.ends_with("(X', Y')"), "{bar}");
            ("Y' ", "N' ")
        } else {
            assert_eq!(side.y.label, "Y (MN)");
            assert_eq!(moment.y.label, "N (MN m)");
            assert!(bar.ends_with(" MN"), "{bar}");
            ("Y ", "N ")
        };
        // The legend's Y and N are the time plots' values at the cursor, to the
        // legend's printed precision.
        for title in ["Rudder", "Propeller", "Total"] {
            let text = legend(title);
            let precision = if nondimensional { 5e-5 } else { 5e-3 };
            let y = legend_value(&text, y_key);
            assert!(
                (series_at(side, title, t) - y).abs() <= precision,
                "{text}: {} against {y}",
                series_at(side, title, t)
            );
            let n = legend_value(&text, n_key);
            let precision = if nondimensional { 5e-5 } else { 5e-2 };
            assert!(
                (series_at(moment, title, t) - n).abs() <= precision,
                "{text}"
            );
        }
    }
    // The coefficients are the forces over rho/2 U0^2 L T (and L^2 T for N).
    let units = ForceUnits::nondimensional(&ship, run.setup.approach_speed_m_s);
    let ForceUnits::Nondimensional { force_n, length_m } = units else {
        panic!("{units:?}");
    };
    let dimensional = figures_for(&ship, &labelled, &PlaybackOptions::at(t));
    let scaled = figures_for(
        &ship,
        &labelled,
        &PlaybackOptions {
            nondimensional: true,
            ..PlaybackOptions::at(t)
        },
    );
    let y_mn = series_at(&dimensional[1].panels[1], "Total", t);
    let y_nondim = series_at(&scaled[1].panels[1], "Total", t);
    assert!(
        (y_mn * 1e6 / force_n - y_nondim).abs() < 1e-9,
        "{y_mn} {y_nondim}"
    );
    let n_mn = series_at(&dimensional[1].panels[2], "Total", t);
    let n_nondim = series_at(&scaled[1].panels[2], "Total", t);
    assert!((n_mn * 1e6 / (force_n * length_m) - n_nondim).abs() < 1e-9);
}

#[test]
fn the_ship_panels_scale_stays_whatever_is_hidden() {
    let ship = tanker();
    let run = turn();
    let labelled = LabelledRun::new("turn", &run);
    let place = |shown: Vec<Mechanism>, t: f64| {
        let options = PlaybackOptions {
            shown,
            ..PlaybackOptions::at(t)
        };
        let figures = figures_for(&ship, &labelled, &options);
        crate::plot::layout::layout_row_scaled(&figures, 1000, 690, Some(1.0)).panels[0]
    };
    let all = place(Mechanism::ALL.to_vec(), 300.0);
    let width = |p: &crate::plot::layout::PanelLayout| p.x_range[1] - p.x_range[0];
    for shown in [
        vec![],
        vec![Mechanism::Rudder],
        vec![Mechanism::Propeller, Mechanism::CrossFlow],
    ] {
        let some = place(shown.clone(), 300.0);
        assert_eq!(some.rect, all.rect, "{shown:?}");
        assert_eq!(width(&some), width(&all), "{shown:?}");
    }
    // And over the run: the same metres per pixel at every instant.
    for t in [0.0, 120.0, 600.0, 900.0] {
        let later = place(Mechanism::ALL.to_vec(), t);
        assert_eq!(later.rect, all.rect, "t = {t}");
        assert!((width(&later) - width(&all)).abs() < 1e-9, "t = {t}");
    }
}

#[test]
fn a_straight_run_prints_no_centre_of_action() {
    // At t = 0 of the turn the ship runs straight: its forces are next to nothing but
    // resistance and thrust, and no mechanism is labelled with a centre beyond the hull.
    let ship = tanker();
    let run = turn();
    let labelled = LabelledRun::new("turn", &run);
    let figures = figures_for(&ship, &labelled, &PlaybackOptions::at(0.0));
    let labels: Vec<&str> = figures[0].panels[0]
        .labels
        .iter()
        .map(|l| l.text.as_str())
        .collect();
    assert!(
        labels.iter().all(|l| !l.contains("acts beyond the hull")),
        "{labels:?}"
    );
}

/// The ship panel's legend lines (the series without points that have a label).
fn legend_of(figures: &[Figure]) -> Vec<String> {
    figures[0].panels[0]
        .series
        .iter()
        .filter(|s| s.points.is_empty() && !s.label.is_empty())
        .map(|s| s.label.clone())
        .collect()
}

#[test]
fn the_wind_is_a_mechanism_of_its_own_in_wind_and_absent_in_calm() {
    use crate::model::environment::{Environment, Wind};
    let calm_ship = tanker();
    let run = turn();
    let options = PlaybackOptions::at(300.0);
    let calm = legend_of(&figures(
        &calm_ship,
        &LabelledRun::new("turn", &run),
        None,
        &options,
    ));
    assert_eq!(calm.len(), 7, "{calm:?}");
    assert!(calm.iter().all(|l| !l.starts_with("Wind")), "{calm:?}");
    // 30 kn on the beam from the west.
    let environment = Environment {
        wind: Wind {
            speed_m_s: crate::units::knots_to_m_s(30.0),
            from_rad: 270f64.to_radians(),
        },
        ..Environment::CALM_DEEP
    };
    let ship = calm_ship
        .in_environment(environment)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut setup = RunSetup::new(
        &ship,
        Condition::Csrs,
        Maneuver::parse("turning:-35").unwrap_or_else(|e| panic!("{e}")),
    );
    setup.duration_s = Some(900.0);
    let windy_run = simulate(&ship, &setup).unwrap_or_else(|e| panic!("{e}"));
    let labelled = LabelledRun::new("turn", &windy_run);
    let figures = figures(&ship, &labelled, None, &options);
    let windy = legend_of(&figures);
    assert_eq!(windy.len(), 8, "{windy:?}");
    assert!(windy[6].starts_with("Wind: X "), "{windy:?}");
    assert!(windy[7].starts_with("Total: "), "{windy:?}");
    // Its arrow is drawn in the wind's colour, and the total includes it: the
    // legend's total is the sum of the seven.
    let wind_style = forces::arrow_style(Some(Mechanism::Wind));
    assert!(
        figures[0].panels[0]
            .arrows
            .iter()
            .any(|a| a.style == wind_style),
        "no wind arrow"
    );
    let instant = instant_at(&windy_run.history, 300.0).unwrap_or_else(|| panic!("empty"));
    let wind = instant.forces.get(Mechanism::Wind);
    assert!(wind.x_n.hypot(wind.y_n) > 1e5, "{wind:?}");
    let y = |text: &str| legend_value(text, "Y");
    let sum: f64 = windy[..7].iter().map(|l| y(l)).sum();
    assert!((sum - y(&windy[7])).abs() < 0.05, "{windy:?}");
    // Hidden, it keeps its legend line, greyed.
    let hidden = PlaybackOptions {
        shown: Mechanism::ALL.to_vec(),
        ..options
    };
    let legend = legend_of(&super::figures(&ship, &labelled, None, &hidden));
    assert_eq!(legend[6], "Wind: hidden");
}
