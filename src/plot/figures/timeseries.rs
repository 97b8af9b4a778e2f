//! The time-history figure (as the paper's Figs. 11, 13, 15): rudder angle, heading,
//! yaw rate, speed, drift angle and propeller rate against time, one panel each,
//! stacked, with every run in its own colour.

use crate::model::motion::ShipState;
use crate::plot::figure::{Axis, Figure, LegendPosition, Panel, Series};
use crate::simulation::history::Sample;
use crate::units::{m_s_to_knots, rps_to_rpm};

use super::{LabelledRun, style};

/// One quantity of the figure: its axis label and its value at a sample, in display
/// units.
struct Quantity {
    title: &'static str,
    label: &'static str,
    value: fn(&Sample) -> f64,
    /// Unwrap jumps of 360 deg (angles defined modulo a turn).
    unwrap_degrees: bool,
    /// Draw a zero line (signed quantities; speed and rate keep their own scale).
    zero_line: bool,
}

/// Drift angle beta = atan2(-v, u) (Sect. 1 of the model notes), in (-180, 180] deg.
fn drift_angle_deg(state: &ShipState) -> f64 {
    (-state.v_m_s).atan2(state.u_m_s).to_degrees()
}

const QUANTITIES: [Quantity; 6] = [
    Quantity {
        title: "Rudder angle (+ to port)",
        label: "delta (deg)",
        value: |s| s.rudder_angle_rad.to_degrees(),
        unwrap_degrees: false,
        zero_line: true,
    },
    Quantity {
        title: "Heading (+ to starboard)",
        label: "psi (deg)",
        value: |s| s.state.psi_rad.to_degrees(),
        unwrap_degrees: false,
        zero_line: true,
    },
    Quantity {
        title: "Yaw rate",
        label: "r (deg/s)",
        value: |s| s.state.r_rad_s.to_degrees(),
        unwrap_degrees: false,
        zero_line: true,
    },
    Quantity {
        title: "Speed",
        label: "U (kn)",
        value: |s| m_s_to_knots(s.state.speed_m_s()),
        unwrap_degrees: false,
        zero_line: false,
    },
    Quantity {
        title: "Drift angle",
        label: "beta (deg)",
        value: |s| drift_angle_deg(&s.state),
        unwrap_degrees: true,
        zero_line: true,
    },
    Quantity {
        title: "Propeller rate",
        label: "n (rpm)",
        value: |s| rps_to_rpm(s.state.shaft_rate_rps),
        unwrap_degrees: false,
        zero_line: false,
    },
];

/// Removes jumps of a full turn between consecutive values, so that an angle that
/// passes 180 deg (beta when the ship goes astern) stays continuous.
fn unwrap_degrees(points: &mut [[f64; 2]]) {
    let mut offset = 0.0;
    let mut previous: Option<f64> = None;
    for point in points.iter_mut() {
        let raw = point[1];
        if !raw.is_finite() {
            continue;
        }
        if let Some(before) = previous {
            let jump = raw + offset - before;
            offset -= 360.0 * (jump / 360.0).round();
        }
        point[1] = raw + offset;
        previous = Some(point[1]);
    }
}

/// The six panels, one column. Each run's series has as many points as its history
/// has samples. The legend (run labels) is on the first panel only; no runs give six
/// empty panels.
pub fn figure(runs: &[LabelledRun]) -> Figure {
    let panels = QUANTITIES
        .iter()
        .enumerate()
        .map(|(row, quantity)| {
            let mut panel = Panel::new(
                quantity.title,
                Axis::new("t (s)"),
                Axis::new(quantity.label),
            );
            panel.legend = if row == 0 {
                LegendPosition::TopRight
            } else {
                LegendPosition::None
            };
            if quantity.zero_line {
                panel.reference_lines.push((0.0, style::reference()));
            }
            panel.series = runs
                .iter()
                .enumerate()
                .map(|(i, labelled)| {
                    let mut points: Vec<[f64; 2]> = labelled
                        .drawn_history()
                        .samples
                        .iter()
                        .map(|s| [s.time_s, (quantity.value)(s)])
                        .collect();
                    if quantity.unwrap_degrees {
                        unwrap_degrees(&mut points);
                    }
                    Series {
                        label: if row == 0 {
                            labelled.label.clone()
                        } else {
                            String::new()
                        },
                        points,
                        style: labelled.style.line(i),
                    }
                })
                .collect();
            panel
        })
        .collect();
    Figure::new("Time histories", 1, panels)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::condition::Condition;
    use crate::maneuver::{Maneuver, RunSetup, simulate};
    use crate::plot::color::Color;
    use crate::plot::figure::Dash;
    use crate::plot::figures::RunStyle;
    use crate::plot::figures::test_support::{run_of_states, tanker};

    #[test]
    fn six_panels_one_series_per_run_with_every_sample() {
        let ship = tanker();
        let mut setup = RunSetup::new(
            &ship,
            Condition::Cprm,
            match Maneuver::parse("turning:-35") {
                Ok(m) => m,
                Err(e) => panic!("{e}"),
            },
        );
        setup.duration_s = Some(60.0);
        let run = match simulate(&ship, &setup) {
            Ok(run) => run,
            Err(e) => panic!("{e}"),
        };
        let other = run_of_states(&ship, &[ShipState::default(); 5]);
        let runs = [
            LabelledRun::new("CPRM".to_string(), &run),
            LabelledRun::new("other".to_string(), &other),
        ];
        let figure = figure(&runs);
        assert_eq!(figure.columns, 1);
        // The same runs with the second as a ghost: grey and dashed behind the first.
        let ghosted = [runs[0].clone(), runs[1].clone().with_style(RunStyle::Ghost)];
        for panel in &super::figure(&ghosted).panels {
            assert_eq!(panel.series[0].style, RunStyle::Series.line(0));
            assert_eq!(panel.series[1].style.color, style::GHOST);
            assert_eq!(panel.series[1].style.dash, Dash::ShortDash);
        }
        let labels: Vec<&str> = figure.panels.iter().map(|p| p.y.label.as_str()).collect();
        assert_eq!(
            labels,
            [
                "delta (deg)",
                "psi (deg)",
                "r (deg/s)",
                "U (kn)",
                "beta (deg)",
                "n (rpm)"
            ]
        );
        // 60 s of an adaptive run: steps of a few seconds, sampled at least every 4 s.
        let n = run.history.samples.len();
        assert!(n >= 15, "{n} samples");
        for (row, panel) in figure.panels.iter().enumerate() {
            assert_eq!(panel.x.label, "t (s)");
            assert_eq!(panel.series.len(), 2);
            assert_eq!(panel.series[0].points.len(), n);
            assert_eq!(panel.series[1].points.len(), 5);
            assert_eq!(panel.series[0].style.color, Color::series(0));
            assert_eq!(panel.series[1].style.color, Color::series(1));
            assert_eq!(panel.series[1].style.dash, Dash::Solid);
            if row == 0 {
                assert_eq!(panel.series[0].label, "CPRM");
                assert_ne!(panel.legend, LegendPosition::None);
            } else {
                assert!(panel.series.iter().all(|s| s.label.is_empty()));
                assert_eq!(panel.legend, LegendPosition::None);
            }
        }
        // Starboard helm: delta goes negative (delta > 0 is to port) and psi grows.
        let last = |row: usize| figure.panels[row].series[0].points[n - 1];
        assert!(last(0)[1] < -30.0);
        assert!(last(1)[1] > 0.0);
        assert!((figure.panels[3].series[0].points[0][1] - 15.0).abs() < 1e-9);
        // n in rpm at the model self-propulsion point (about 99 RPM, docs/model.md §12).
        assert!((figure.panels[5].series[0].points[0][1] - 99.1).abs() < 0.5);
        // In a starboard turn the drift angle is positive (beta = atan2(-v, u)).
        assert!(last(4)[1] > 0.0);
    }

    #[test]
    fn drift_angle_stays_continuous_going_astern() {
        let state = |u: f64, v: f64| ShipState {
            u_m_s: u,
            v_m_s: v,
            ..ShipState::default()
        };
        // Astern with the sway reversing: beta passes 180 deg instead of jumping to -180.
        let ship = tanker();
        let run = run_of_states(
            &ship,
            &[
                state(1.0, 0.0),
                state(0.0, -1.0),
                state(-1.0, -0.1),
                state(-1.0, 0.1),
            ],
        );
        let runs = [LabelledRun::new(String::new(), &run)];
        let beta: Vec<f64> = figure(&runs).panels[4].series[0]
            .points
            .iter()
            .map(|p| p[1])
            .collect();
        let expected = [
            0.0,
            90.0,
            180.0 - 0.1f64.atan().to_degrees(),
            180.0 + 0.1f64.atan().to_degrees(),
        ];
        for (b, e) in beta.iter().zip(expected) {
            assert!((b - e).abs() < 1e-9, "{beta:?}");
        }
        assert_eq!(figure(&[]).panels.len(), 6);
    }
}
