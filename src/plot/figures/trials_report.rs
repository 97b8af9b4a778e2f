//! The one-page trials report (docs/trials.md), in the spirit of the wheelhouse poster
//! of IMO A.601: the verdict on each MSC.137 criterion as bars of the value against its
//! limit, the turning circles to both sides with the time and speed at 90, 180, 270 and
//! 360 deg of heading change, the zigzags, the stopping track and the direct spiral's
//! two passes.

use crate::maneuver::ManeuverRun;
use crate::plot::color::Color;
use crate::plot::figure::{
    Arrow, Axis, Dash, Figure, LegendPosition, LineStyle, Panel, Series, Shape,
};
use crate::trials::{Criterion, Side, Trial, TrialsReport, Verdict};
use crate::units::{m_s_to_knots, rad_to_deg};

use super::style;

pub const PASS_COLOR: Color = Color::rgb(46, 139, 67);
pub const FAIL_COLOR: Color = Color::rgb(200, 45, 45);
/// Half the height of a verdict bar (rows are 1 apart).
const BAR_HALF_HEIGHT: f64 = 0.3;

/// The colour of a verdict.
pub fn verdict_color(pass: bool) -> Color {
    if pass { PASS_COLOR } else { FAIL_COLOR }
}

/// A few words for a criterion's row.
fn short_title(criterion: Criterion) -> &'static str {
    match criterion {
        Criterion::Advance => "advance",
        Criterion::TacticalDiameter => "tactical diameter",
        Criterion::InitialTurningReach => "initial turning",
        Criterion::Zigzag10FirstOvershoot => "10/10 1st overshoot",
        Criterion::Zigzag10SecondOvershoot => "10/10 2nd overshoot",
        Criterion::Zigzag20FirstOvershoot => "20/20 1st overshoot",
        Criterion::StoppingTrackReach => "stopping track",
    }
}

/// The row text of a verdict: what, value against limit, verdict and deciding side.
pub fn verdict_text(v: &Verdict) -> String {
    let value = v.value.map_or("-".to_string(), |x| format!("{x:.2}"));
    let side = match v.side {
        Some(Side::Ahead) | None => String::new(),
        Some(side) => format!(", {}", side.name()),
    };
    format!(
        "{} {value} / {:.1} {}: {}{side}",
        short_title(v.criterion),
        v.limit,
        v.criterion.unit(),
        if v.pass { "pass" } else { "FAIL" }
    )
}

/// The verdicts as bars of value / limit in %, green passing, red failing, against a
/// line at 100 %.
pub fn verdict_panel(report: &TrialsReport) -> Panel {
    let count = report.verdicts.len();
    let widest = report
        .verdicts
        .iter()
        .filter_map(|v| v.value.map(|x| 100.0 * x / v.limit))
        .fold(100.0, f64::max);
    let passed = report.verdicts.iter().filter(|v| v.pass).count();
    let mut panel = Panel::new(
        format!(
            "Verdict: {}, {passed} of {count} hold",
            if report.pass() { "PASS" } else { "FAIL" },
        ),
        Axis::with_range(
            "value in % of the limit",
            0.0,
            (widest * 1.1 / 50.0).ceil() * 50.0,
        )
        .with_tick_step(50.0),
        Axis::with_range("", 0.5, count as f64 + 0.5),
    );
    for (i, v) in report.verdicts.iter().enumerate() {
        let y = (count - i) as f64;
        let percent = v.value.map_or(0.0, |x| 100.0 * x / v.limit);
        panel.shapes.push(Shape {
            points: vec![
                [0.0, y - BAR_HALF_HEIGHT],
                [percent, y - BAR_HALF_HEIGHT],
                [percent, y + BAR_HALF_HEIGHT],
                [0.0, y + BAR_HALF_HEIGHT],
            ],
            fill: verdict_color(v.pass).with_alpha(200),
            outline: None,
        });
        panel.y.categories.push((y, verdict_text(v)));
    }
    panel.series.push(Series {
        label: "limit".into(),
        points: vec![[100.0, 0.5], [100.0, count as f64 + 0.5]],
        style: LineStyle {
            width: 2.5,
            ..LineStyle::solid(style::INK)
        },
    });
    panel.legend = LegendPosition::None;
    panel
}

fn track(run: &ManeuverRun, label: String, style: LineStyle) -> Series {
    Series {
        label,
        points: run
            .history
            .samples
            .iter()
            .map(|s| [s.state.y0_m, s.state.x0_m])
            .collect(),
        style,
    }
}

fn line(index: usize) -> LineStyle {
    LineStyle {
        width: style::RUN_WIDTH,
        ..LineStyle::solid(Color::series(index))
    }
}

/// Both turning circles, with the poster's times and speeds.
pub fn turning_panel(report: &TrialsReport) -> Panel {
    let l = report.length_m;
    let mut title = "35 deg turning circles".to_string();
    for side in [Side::Starboard, Side::Port] {
        if let Some(t) = report.turning(side) {
            let of = |d: Option<f64>| d.map_or("-".into(), |d| format!("{:.2} L", d.abs() / l));
            title.push_str(&format!(
                "; {}: AD {}, TD {}",
                side.name(),
                of(t.advance_m),
                of(t.tactical_diameter_m)
            ));
        }
    }
    // Room above the circles for the legend with the poster's times and speeds.
    let (low, high) = [Trial::TurningStarboard, Trial::TurningPort]
        .iter()
        .filter_map(|&t| report.run(t))
        .flat_map(|r| r.history.samples.iter().map(|s| s.state.x0_m))
        .fold((0.0f64, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    let span = (high - low).max(l);
    let mut panel = Panel::new(
        title,
        Axis::new("y0 (m)"),
        Axis::with_range("x0 (m)", low - 0.15 * span, high + 1.2 * span),
    );
    panel.equal_scale = true;
    panel.legend = LegendPosition::TopLeft;
    for (i, (side, trial)) in [
        (Side::Starboard, Trial::TurningStarboard),
        (Side::Port, Trial::TurningPort),
    ]
    .into_iter()
    .enumerate()
    {
        let Some(run) = report.run(trial) else {
            continue;
        };
        // One full circle and a little more: the steady turn after it adds nothing.
        let end = report
            .heading_marks(side)
            .last()
            .map_or(f64::INFINITY, |m| m.time_s);
        let mut series = track(run, format!("to {}:", side.name()), line(i));
        let keep = run
            .history
            .samples
            .iter()
            .filter(|s| s.time_s <= end)
            .count()
            + 1;
        series.points.truncate(keep);
        panel.series.push(series);
        // The poster's times and speeds as legend lines under the side's entry.
        let marks = report.heading_marks(side);
        for pair in marks.chunks(2) {
            let text: Vec<String> = pair
                .iter()
                .map(|m| {
                    format!(
                        "{:.0}° {:.0} s {:.1} kn",
                        m.heading_change_deg,
                        m.time_s,
                        m_s_to_knots(m.speed_m_s)
                    )
                })
                .collect();
            panel.series.push(Series {
                label: format!("   {}", text.join(",  ")),
                points: Vec::new(),
                style: LineStyle::solid(Color::WHITE.with_alpha(0)),
            });
        }
        for mark in marks {
            let h = &run.history;
            use crate::simulation::history::Component as C;
            let (Some(x), Some(y)) = (
                h.value_at(C::X0, mark.time_s),
                h.value_at(C::Y0, mark.time_s),
            ) else {
                continue;
            };
            // The label above the mark, the 360 deg one (near the start) below it.
            let up = if mark.heading_change_deg >= 360.0 {
                -1.0
            } else {
                1.0
            };
            panel.arrows.push(Arrow {
                from: [y, x + up * 0.35 * l],
                to: [y, x],
                style: LineStyle {
                    width: 1.2,
                    ..LineStyle::solid(Color::series(i))
                },
                label: format!("{:.0}°", mark.heading_change_deg),
            });
        }
    }
    panel
}

/// Heading and rudder angle of one zigzag's two runs against time.
pub fn zigzag_panel(report: &TrialsReport, degrees: f64, trials: [Trial; 2]) -> Panel {
    let largest = trials
        .iter()
        .filter_map(|&t| report.run(t))
        .flat_map(|r| {
            r.history
                .samples
                .iter()
                .map(|s| rad_to_deg(s.state.psi_rad).abs())
        })
        .fold(degrees, f64::max);
    let top = (1.1 * largest / degrees).ceil() * degrees;
    let mut panel = Panel::new(
        format!("{degrees:.0}/{degrees:.0} zigzags: heading (solid), rudder (dashed, + port)"),
        Axis::new("t (s)"),
        // Room under the curves for the legend.
        Axis::with_range("psi, delta (deg)", -top - 0.9 * degrees - 0.3 * top, top)
            .with_tick_step(degrees),
    );
    panel.legend = LegendPosition::BottomLeft;
    for (i, trial) in trials.into_iter().enumerate() {
        let Some(run) = report.run(trial) else {
            continue;
        };
        let samples = &run.history.samples;
        panel.series.push(Series {
            label: trial.title().to_string(),
            points: samples
                .iter()
                .map(|s| [s.time_s, rad_to_deg(s.state.psi_rad)])
                .collect(),
            style: line(i),
        });
        panel.series.push(Series {
            label: String::new(),
            points: samples
                .iter()
                .map(|s| [s.time_s, rad_to_deg(s.rudder_angle_rad)])
                .collect(),
            style: LineStyle {
                width: 1.4,
                ..LineStyle::dashed(Color::series(i), Dash::ShortDash)
            },
        });
    }
    panel.reference_lines.push((0.0, style::reference()));
    panel
}

/// The crash stop's track, with its time and reach.
pub fn stopping_panel(report: &TrialsReport) -> Panel {
    let stop = report.crash_stop();
    let title = match stop.and_then(|s| s.stop_time_s.zip(s.track_reach_m)) {
        Some((t, reach)) => format!(
            "Crash stop ({}): stopped after {t:.0} s, track reach {reach:.0} m = {:.2} L",
            report.crash_stop_condition,
            reach / report.length_m
        ),
        None => "Crash stop: the ship did not stop".to_string(),
    };
    let mut panel = Panel::new(title, Axis::new("y0 (m)"), Axis::new("x0 (m)"));
    panel.equal_scale = true;
    panel.legend = LegendPosition::None;
    if let Some(run) = report.run(Trial::CrashStop) {
        panel.series.push(track(run, "crash stop".into(), line(2)));
    }
    panel
}

/// The direct spiral: steady r' against the rudder angle on both passes.
pub fn spiral_panel(report: &TrialsReport) -> Panel {
    let s = &report.spiral;
    let neutral = s
        .neutral_rudder_angle_rad
        .map_or("-".into(), |n| format!("{:.2}", rad_to_deg(n)));
    let mut panel = Panel::new(
        format!(
            "Direct spiral: loop width {:.2} deg, height r' {:.3}, neutral rudder {neutral} deg",
            rad_to_deg(s.loop_width_rad),
            s.loop_height_nondim
        ),
        {
            let max = s
                .first_pass
                .iter()
                .map(|p| rad_to_deg(p.rudder_angle_rad).abs())
                .fold(5.0, f64::max);
            Axis::with_range("rudder angle delta (deg, + port)", -max, max).with_tick_step(5.0)
        },
        Axis::new("steady r' = r L / U (+ starboard)"),
    );
    panel.legend = LegendPosition::TopRight;
    let points = |pass: &[crate::characteristics::spiral::SpiralPoint]| {
        pass.iter()
            .map(|p| [rad_to_deg(p.rudder_angle_rad), p.yaw_rate_nondim])
            .collect()
    };
    panel.series.push(Series {
        label: "first pass, starboard to port".into(),
        points: points(&s.first_pass),
        style: line(0),
    });
    panel.series.push(Series {
        label: "second pass, port to starboard".into(),
        points: points(&s.second_pass),
        style: LineStyle {
            width: style::RUN_WIDTH,
            ..LineStyle::dashed(Color::series(1), Dash::LongDash)
        },
    });
    panel.reference_lines.push((0.0, style::reference()));
    panel
}

/// The whole page; the ship, condition and speed in the title.
pub fn figure(report: &TrialsReport) -> Figure {
    let panels = vec![
        verdict_panel(report),
        turning_panel(report),
        spiral_panel(report),
        zigzag_panel(
            report,
            10.0,
            [Trial::Zigzag10Starboard, Trial::Zigzag10Port],
        ),
        zigzag_panel(
            report,
            20.0,
            [Trial::Zigzag20Starboard, Trial::Zigzag20Port],
        ),
        stopping_panel(report),
    ];
    Figure::new(
        format!(
            "Standard manoeuvring trials (IMO MSC.137): {}, {}, {:.1} kn, L = {:.0} m, L/V = {:.1} s",
            report.ship_name,
            report.condition,
            m_s_to_knots(report.speed_m_s),
            report.length_m,
            report.l_over_v_s
        ),
        3,
        panels,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::condition::Condition;
    use crate::plot::figures::test_support::tanker;
    use crate::trials::run_trials;

    #[test]
    fn the_page_has_the_verdicts_and_names_ship_condition_and_speed() {
        let ship = tanker();
        let report = match run_trials(&ship, Condition::Csrs, ship.approach_speed_m_s) {
            Ok(r) => r,
            Err(e) => panic!("{e}"),
        };
        let page = figure(&report);
        assert_eq!(page.panels.len(), 6);
        assert!(page.title.contains("HSVA tanker"), "{}", page.title);
        assert!(page.title.contains("CSRS, 15.0 kn"), "{}", page.title);
        let verdicts = &page.panels[0];
        assert_eq!(verdicts.title, "Verdict: PASS, 7 of 7 hold");
        assert_eq!(verdicts.y.categories.len(), 7);
        assert_eq!(
            verdicts.y.categories[0].1,
            "advance 3.34 / 4.5 L: pass, port"
        );
        assert!(
            verdicts
                .shapes
                .iter()
                .all(|s| s.fill == PASS_COLOR.with_alpha(200))
        );
        // The advance bar reaches 3.3395 / 4.5 = 74.2 % of its limit.
        let right = verdicts.shapes[0].points[1][0];
        assert!((right - 74.21).abs() < 0.05, "{right}");
        // Four marks on each turning circle, and both spiral passes.
        assert_eq!(page.panels[1].arrows.len(), 8);
        assert_eq!(page.panels[1].arrows[0].label, "90°");
        assert_eq!(page.panels[2].series[0].points.len(), 19);
        assert_eq!(page.panels[2].series[1].points.len(), 19);
    }
}
