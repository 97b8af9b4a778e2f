//! The live mode's picture: on the left the chart that follows the ship (north-up or
//! head-up) with its wake, the predicted track at the present orders and the ship's
//! outline to scale; on the right the hull close up, with the rudder at its executed
//! angle, the velocity and drift angle, an arrow for each mechanism and the total at
//! its centre of action and the pivot point, drawn by the playback's functions.

use glam::{DAffine2, DVec2};

use crate::live::LiveRun;
use crate::playback::{Instant, LargestForces, Mechanism};
use crate::plot::figure::{Arrow, Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series};
use crate::plot::figures::playback::forces::{ForceScale, ForceUnits};
use crate::plot::figures::playback::on_ship::{ForcePicture, draw_on_ship};
use crate::plot::figures::playback::ship::{self, mapped};
use crate::plot::figures::playback::{LONGEST_ARROW_LENGTHS, VIEW_HALF_LENGTHS};
use crate::plot::figures::style;
use crate::plot::figures::{HullOutline, environment_note};
use crate::simulation::history::History;

/// The chart's half-widths offered, in metres.
pub const RANGES_M: [f64; 5] = [500.0, 1000.0, 2000.0, 4000.0, 8000.0];

/// What the live picture shows.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveChartOptions {
    /// The ship's heading up instead of north.
    pub head_up: bool,
    /// The chart's half-width around the ship.
    pub range_m: f64,
    /// The mechanisms drawn (the total is always drawn; the wind only in wind).
    pub shown: Vec<Mechanism>,
    pub nondimensional: bool,
}

impl Default for LiveChartOptions {
    fn default() -> Self {
        Self {
            head_up: false,
            range_m: 1000.0,
            shown: Mechanism::WITH_WIND.to_vec(),
            nondimensional: false,
        }
    }
}

/// The drawing's map for the chart: north-up leaves earth axes as they are; head-up
/// turns them about the ship by its heading psi, so that its bow points up and the
/// axes read across and ahead of it, from the ship.
fn view_map(instant: &Instant, head_up: bool) -> DAffine2 {
    if head_up {
        let centre = DVec2::new(instant.state.y0_m, instant.state.x0_m);
        DAffine2::from_angle(instant.state.psi_rad) * DAffine2::from_translation(-centre)
    } else {
        DAffine2::IDENTITY
    }
}

/// The predicted track from the present on.
fn predicted_points(prediction: &History, instant: &Instant) -> impl Iterator<Item = [f64; 2]> {
    std::iter::once([instant.state.y0_m, instant.state.x0_m]).chain(
        prediction
            .samples
            .iter()
            .filter(|s| s.time_s > instant.time_s)
            .map(|s| [s.state.y0_m, s.state.x0_m]),
    )
}

fn axes(head_up: bool, centre: [f64; 2], half: f64) -> (Axis, Axis) {
    if head_up {
        (
            Axis::with_range("across, to starboard (m)", -half, half),
            Axis::with_range("ahead (m)", -half, half),
        )
    } else {
        (
            Axis::with_range("y0 (m)", centre[0] - half, centre[0] + half),
            Axis::with_range("x0 (m)", centre[1] - half, centre[1] + half),
        )
    }
}

/// The chart: wake, predicted track, the ship to scale and a north arrow head-up.
fn chart_panel(
    live: &LiveRun,
    prediction: &History,
    instant: &Instant,
    options: &LiveChartOptions,
    horizon_s: f64,
) -> Panel {
    let ship_data = live.ship();
    let view = view_map(instant, options.head_up);
    let centre = view
        .transform_point2(DVec2::new(instant.state.y0_m, instant.state.x0_m))
        .to_array();
    let half = options.range_m;
    let (x, y) = axes(options.head_up, centre, half);
    let mut panel = Panel::new(
        format!(
            "t = {:.0} s, {}",
            instant.time_s,
            if options.head_up {
                "head-up"
            } else {
                "north-up"
            }
        ),
        x,
        y,
    );
    panel.equal_scale = true;
    panel.legend = LegendPosition::TopRight;
    panel.series.push(Series {
        label: "wake".to_owned(),
        points: mapped(&view, live.track().map(|s| [s.state.y0_m, s.state.x0_m])),
        style: style::RunStyle::Series.line(0),
    });
    panel.series.push(Series {
        label: format!("predicted, {horizon_s:.0} s"),
        points: mapped(&view, predicted_points(prediction, instant)),
        style: LineStyle {
            color: style::CURSOR,
            width: style::RUN_WIDTH,
            dash: Dash::LongDash,
        },
    });
    let frame = view * ship::frame_of(&instant.state);
    let outline = HullOutline::of_ship(ship_data);
    panel.shapes.push(ship::hull_shape(
        &outline,
        &frame,
        style::RunStyle::Series.color(0).with_alpha(160),
        style::INK,
    ));
    let (velocity, _) = ship::velocity_arrow(&instant.state, &frame);
    panel.arrows.push(velocity);
    if options.head_up {
        let north = view.transform_vector2(DVec2::new(0.0, 0.12 * half));
        let from = [centre[0] - 0.85 * half, centre[1] + 0.75 * half];
        panel.arrows.push(Arrow {
            from,
            to: [from[0] + north.x, from[1] + north.y],
            style: LineStyle::solid(style::INK),
            label: "N".to_owned(),
        });
    }
    // The wind and the current in a corner clear of the legend, the north arrow and
    // the tracks; head-up they turn with the axes.
    let corner = quiet_corner(&panel, centre, half, options.head_up);
    environment_note::add_arrows_at(
        &mut panel,
        &ship_data.environment,
        corner,
        0.15 * half,
        &view,
    );
    panel
}

/// Where the environment's arrows and their labels cover the fewest points of the
/// wake and the prediction: the lower left corner, else the lower right, else (north
/// up, where no north arrow stands there) the upper left; the first of the least.
fn quiet_corner(panel: &Panel, centre: [f64; 2], half: f64, head_up: bool) -> [f64; 2] {
    let mut corners = vec![[-0.8, -0.6], [-0.05, -0.6]];
    if !head_up {
        corners.push([-0.8, 0.55]);
    }
    // The two arrows stack down from the corner, their labels to the right.
    let covered = |[fx, fy]: [f64; 2]| {
        let (x, y) = (centre[0] + fx * half, centre[1] + fy * half);
        panel
            .series
            .iter()
            .flat_map(|s| &s.points)
            .filter(|p| {
                (x - 0.1 * half..=x + 0.9 * half).contains(&p[0])
                    && (y - 0.3 * half..=y + 0.12 * half).contains(&p[1])
            })
            .count()
    };
    let mut best = corners[0];
    let mut least = covered(best);
    for &corner in &corners[1..] {
        let n = covered(corner);
        if n < least {
            (best, least) = (corner, n);
        }
    }
    [centre[0] + best[0] * half, centre[1] + best[1] * half]
}

/// The hull close up with its forces, as the playback draws it.
fn hull_panel(
    live: &LiveRun,
    instant: &Instant,
    scale: &ForceScale,
    options: &LiveChartOptions,
) -> Panel {
    let ship_data = live.ship();
    let length_m = ship_data.hull.length_m;
    // Midship at the origin, as the playback's close-up (ship::close_up_view).
    let half = VIEW_HALF_LENGTHS * length_m;
    let (view, x, y) = if options.head_up {
        let (x, y) = axes(true, [0.0, 0.0], half);
        (view_map(instant, true), x, y)
    } else {
        let (x, y) = ship::close_up_axes(half);
        (ship::close_up_view(&instant.state), x, y)
    };
    let mut panel = Panel::new("Forces on the hull", x, y);
    panel.equal_scale = true;
    // Under the panel, as in the playback: the arrows reach any corner.
    panel.legend = LegendPosition::Below;
    let units = if options.nondimensional {
        ForceUnits::nondimensional(ship_data, live.approach_speed_m_s())
    } else {
        ForceUnits::Meganewton
    };
    let frame = view * ship::frame_of(&instant.state);
    let outline = HullOutline::of_ship(ship_data);
    panel.shapes.push(ship::hull_shape(
        &outline,
        &frame,
        style::RunStyle::Series.color(0).with_alpha(90),
        style::RunStyle::Series.color(0),
    ));
    let picture = ForcePicture {
        scale,
        units,
        shown: &options.shown,
        scale_bar_at: [-0.95 * half, -0.9 * half],
    };
    draw_on_ship(&mut panel, ship_data, instant, &frame, &picture);
    panel
}

/// One force scale for the session so far and the prediction: the largest force
/// drawn [`LONGEST_ARROW_LENGTHS`] L long.
pub fn session_scale(live: &LiveRun, prediction: &History) -> ForceScale {
    let longest = LONGEST_ARROW_LENGTHS * live.ship().hull.length_m;
    let largest = LargestForces::of_history(live.wake()).max(LargestForces::of_history(prediction));
    ForceScale::for_largest(largest, longest)
}

/// The live picture: chart and hull, side by side.
pub fn live_figure(
    live: &LiveRun,
    prediction: &History,
    horizon_s: f64,
    scale: &ForceScale,
    options: &LiveChartOptions,
) -> Figure {
    let instant = live.present();
    Figure::new(
        format!("Live: {}, {}", live.ship().name, live.condition()),
        2,
        vec![
            chart_panel(live, prediction, &instant, options, horizon_s),
            hull_panel(live, &instant, scale, options),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::condition::Condition;
    use crate::plot::figures::test_support::{tanker, tanker_file};
    use crate::ship::convert::telegraph;

    #[test]
    fn head_up_puts_the_bow_up_and_the_prediction_ahead() {
        let ship = tanker();
        let speed = ship.approach_speed_m_s;
        let live = LiveRun::start(
            ship,
            crate::model::environment::Environment::CALM_DEEP,
            Condition::Csrs,
            speed,
            telegraph(&tanker_file()),
        );
        let Ok(mut live) = live else {
            panic!("no start");
        };
        live.order_helm_deg(-20.0);
        live.paused = false;
        live.warp = 60.0;
        for _ in 0..60 {
            if let Err(e) = live.advance_wall(0.05) {
                panic!("{e}");
            }
        }
        let prediction = live.prediction(120.0).unwrap_or_default();
        let scale = session_scale(&live, &prediction);
        let options = LiveChartOptions {
            head_up: true,
            ..LiveChartOptions::default()
        };
        let figure = live_figure(&live, &prediction, 120.0, &scale, &options);
        assert_eq!(figure.panels.len(), 2);
        let chart = &figure.panels[0];
        // The ship turned (heading well off north) but head-up its bow points up:
        // the outline's highest point lies on the centre line, L/2 ahead.
        let heading = live.present().state.psi_rad;
        assert!(heading.abs() > 0.5, "{heading}");
        let bow = chart.shapes[0]
            .points
            .iter()
            .fold(
                [0.0, f64::NEG_INFINITY],
                |m, p| if p[1] > m[1] { *p } else { m },
            );
        assert!(bow[0].abs() < 1.0, "{bow:?}");
        assert!(
            (bow[1] - 0.5 * live.ship().hull.length_m).abs() < 0.05 * live.ship().hull.length_m,
            "{bow:?}"
        );
        // The prediction starts at the ship and, with the helm to starboard, bends to
        // starboard (x > 0 head-up) ahead of it.
        let predicted = &chart.series[1].points;
        assert_eq!(predicted[0], [0.0, 0.0]);
        let end = predicted[predicted.len() - 1];
        assert!(end[1] > 300.0 && end[0] > 50.0, "{end:?}");
        // The wake's start lies astern, and to starboard: the turn's centre is there.
        let wake = &chart.series[0].points;
        assert!(wake[0][1] < -500.0 && wake[0][0] > 500.0, "{:?}", wake[0]);
        // The hull panel has an arrow per mechanism and the total.
        let legend = figure.panels[1]
            .series
            .iter()
            .filter(|s| s.points.is_empty())
            .count();
        assert_eq!(legend, Mechanism::ALL.len() + 1);
        // North-up the chart reads earth axes around the ship, and the close-up of
        // the hull metres from midship: its axes stay still while the ship moves.
        let north_up = live_figure(&live, &prediction, 120.0, &scale, &Default::default());
        let state = live.present().state;
        let half = VIEW_HALF_LENGTHS * live.ship().hull.length_m;
        let chart = &north_up.panels[0];
        let x_range = chart.x.range.unwrap_or([f64::NAN; 2]);
        assert!(
            ((x_range[0] + x_range[1]) / 2.0 - state.y0_m).abs() < 1e-6,
            "{x_range:?}"
        );
        let hull = &north_up.panels[1];
        assert_eq!(hull.x.range, Some([-half, half]));
        assert_eq!(hull.y.range, Some([-half, half]));
        assert_eq!(hull.y.label, "north of midship (m)");
        // Midship at the origin: no point of the outline is farther than the bow.
        let length_m = live.ship().hull.length_m;
        let farthest = (hull.shapes[0].points.iter())
            .map(|p| p[0].hypot(p[1]))
            .fold(0.0, f64::max);
        assert!(
            farthest > 0.45 * length_m && farthest < 0.55 * length_m,
            "{farthest}"
        );
        assert!(state.y0_m.hypot(state.x0_m) > 1000.0, "{state:?}");
    }

    #[test]
    fn the_chart_draws_the_wind_and_the_current_in_its_corner_turned_head_up() {
        use crate::model::environment::{Current, Environment, Wind};
        let ship = tanker();
        let speed = ship.approach_speed_m_s;
        let environment = Environment {
            wind: Wind {
                speed_m_s: crate::units::knots_to_m_s(30.0),
                from_rad: 270f64.to_radians(),
            },
            current: Current {
                speed_m_s: crate::units::knots_to_m_s(2.0),
                towards_rad: 180f64.to_radians(),
            },
            ..Environment::CALM_DEEP
        };
        let mut live = LiveRun::start(
            ship,
            Environment::CALM_DEEP,
            Condition::Csrs,
            speed,
            telegraph(&tanker_file()),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let labelled = |live: &LiveRun, options: &LiveChartOptions| -> Vec<Arrow> {
            let prediction = live.prediction(60.0).unwrap_or_default();
            let scale = session_scale(live, &prediction);
            live_figure(live, &prediction, 60.0, &scale, options).panels[0]
                .arrows
                .iter()
                .filter(|a| a.label.starts_with("wind") || a.label.starts_with("current"))
                .cloned()
                .collect()
        };
        let north_up = LiveChartOptions::default();
        assert!(labelled(&live, &north_up).is_empty(), "calm still water");
        live.set_environment(environment)
            .unwrap_or_else(|e| panic!("{e}"));
        let arrows = labelled(&live, &north_up);
        let labels: Vec<&str> = arrows.iter().map(|a| a.label.as_str()).collect();
        assert_eq!(labels, ["current 2.0 kn to 180", "wind 30.0 kn from 270"]);
        // North-up the current sets down the chart and the wind blows to the east,
        // both in the lower left quarter around the ship (at the origin at t = 0).
        let d = |a: &Arrow| [a.to[0] - a.from[0], a.to[1] - a.from[1]];
        let half = north_up.range_m;
        assert!(d(&arrows[0])[1] < -0.1 * half && d(&arrows[0])[0].abs() < 1e-6);
        assert!(d(&arrows[1])[0] > 0.1 * half && d(&arrows[1])[1].abs() < 1e-6);
        for a in &arrows {
            for p in [a.from, a.to] {
                assert!(p[0] < -0.5 * half && p[0] > -half, "{p:?}");
                assert!(p[1] < -0.4 * half && p[1] > -half, "{p:?}");
            }
        }
        // Head-up the arrows turn with the axes: once the ship has turned, the
        // current's south is the chart's south turned by the heading.
        live.order_helm_deg(-35.0);
        live.paused = false;
        live.warp = 60.0;
        for _ in 0..30 {
            live.advance_wall(0.05).unwrap_or_else(|e| panic!("{e}"));
        }
        let head_up = LiveChartOptions {
            head_up: true,
            ..LiveChartOptions::default()
        };
        let turned = labelled(&live, &head_up);
        let psi = live.present().state.psi_rad;
        assert!(psi.abs() > 0.3, "{psi}");
        let expected = DAffine2::from_angle(psi).transform_vector2(DVec2::new(0.0, -1.0));
        let got = DVec2::from(d(&turned[0])).normalize();
        assert!((got - expected).length() < 1e-9, "{got} {expected}");
    }
}
