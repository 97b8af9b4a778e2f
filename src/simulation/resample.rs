//! A history resampled at a fixed interval, for users who plot the CSV elsewhere: the
//! adaptive integrator's samples are up to [`super::MAX_SAMPLE_INTERVAL_S`] apart and
//! uneven. The state at each new instant comes from the history's cubic Hermite
//! interpolant; the forces are evaluated again at that state (Eqs. (12)-(14)), under
//! the controls of that instant.

use thiserror::Error;

use super::history::{Component, History, Sample};
use crate::model::motion::{self, Controls, STATE_LEN, ShaftDrive, ShipState};
use crate::model::ship::{Scale, Ship};

/// The shortest interval offered: far below any time scale of a ship's motion.
pub const MIN_INTERVAL_S: f64 = 0.01;

/// The most rows a resampled history may have (a CSV of about 500 MB).
pub const MAX_ROWS: usize = 1_000_000;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum ResampleError {
    #[error("the sample interval must be a number of seconds from {MIN_INTERVAL_S}, not {0}")]
    Interval(f64),
    #[error(
        "a sample every {interval_s} s over {duration_s} s gives {rows} rows, more than {MAX_ROWS}: use an interval of at least {shortest_s} s"
    )]
    TooManyRows {
        interval_s: f64,
        duration_s: f64,
        rows: usize,
        shortest_s: f64,
    },
    #[error("the history is empty")]
    Empty,
}

/// The instants of the run where something happens: where the rudder's rate changes
/// (a helm order, the rudder reaching its ordered angle, so every helm reversal and
/// check of a zigzag), where the history records an instant twice (an engine ramp's
/// start or end), and the end of the run (where a crashback stops).
pub fn event_times(history: &History) -> Vec<f64> {
    let samples = &history.samples;
    let rudder_rate = |a: &Sample, b: &Sample| {
        let h = b.time_s - a.time_s;
        (h > 0.0).then(|| (b.rudder_angle_rad - a.rudder_angle_rad) / h)
    };
    let mut times = Vec::new();
    let mut previous_rate: Option<f64> = None;
    for pair in samples.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        match rudder_rate(a, b) {
            None => times.push(a.time_s),
            Some(rate) => {
                if previous_rate.is_some_and(|p| (p - rate).abs() > 1e-9) {
                    times.push(a.time_s);
                }
                previous_rate = Some(rate);
            }
        }
    }
    if let Some(last) = samples.last() {
        times.push(last.time_s);
    }
    times.dedup();
    times
}

/// Every multiple of `interval_s` within the run, and (if `with_events`) the
/// [`event_times`], in order.
pub fn sample_times(
    history: &History,
    interval_s: f64,
    with_events: bool,
) -> Result<Vec<f64>, ResampleError> {
    if !(interval_s >= MIN_INTERVAL_S && interval_s.is_finite()) {
        return Err(ResampleError::Interval(interval_s));
    }
    let duration_s = history.last().ok_or(ResampleError::Empty)?.time_s;
    // A grid time within a nanosecond of the end counts as the end.
    let steps = (duration_s / interval_s + 1e-9).floor();
    let rows = steps as usize + 1;
    if rows > MAX_ROWS {
        return Err(ResampleError::TooManyRows {
            interval_s,
            duration_s,
            rows,
            shortest_s: (duration_s / (MAX_ROWS - 1) as f64 * 100.0).ceil() / 100.0,
        });
    }
    let mut times: Vec<f64> = (0..rows).map(|k| k as f64 * interval_s).collect();
    if with_events {
        times.extend(event_times(history));
        times.sort_by(f64::total_cmp);
        times.dedup_by(|later, earlier| (*later - *earlier).abs() < 1e-9);
    }
    Ok(times)
}

/// The history at `times` (within the run): each state on the cubic Hermite
/// interpolant, its derivative and forces evaluated at that state. An instant that is
/// already a sample keeps it as recorded.
pub fn resample(history: &History, ship: &Ship, scale: Scale, times: &[f64]) -> History {
    let samples = times
        .iter()
        .filter_map(|&time_s| sample_at(history, ship, scale, time_s))
        .collect();
    History { samples }
}

fn sample_at(history: &History, ship: &Ship, scale: Scale, time_s: f64) -> Option<Sample> {
    let samples = &history.samples;
    let after = samples.partition_point(|s| s.time_s <= time_s);
    // A recorded instant (the later copy of one recorded twice).
    if after > 0 && samples[after - 1].time_s == time_s {
        return Some(samples[after - 1]);
    }
    let (a, b) = match (samples.get(after.wrapping_sub(1)), samples.get(after)) {
        (Some(a), Some(b)) => (a, b),
        _ => return None,
    };
    let mut state = [0.0; STATE_LEN];
    for (i, value) in state.iter_mut().enumerate() {
        *value = history.value_at(COMPONENTS[i], time_s)?;
    }
    let state = ShipState::from_array(&state);
    let fraction = (time_s - a.time_s) / (b.time_s - a.time_s);
    let lerp = |x: f64, y: f64| x + fraction * (y - x);
    // Every control breakpoint is a sample, so between two samples the rudder and the
    // steam move linearly and the shaft's prescribed acceleration is constant.
    let steam_fraction = match (a.steam_fraction, b.steam_fraction) {
        (Some(qa), Some(qb)) => Some(lerp(qa, qb)),
        _ => None,
    };
    let shaft = match steam_fraction {
        Some(steam_fraction) => ShaftDrive::Steam { steam_fraction },
        None => ShaftDrive::Rate {
            shaft_acceleration_rps2: a.value_rate(Component::ShaftRate),
        },
    };
    let controls = Controls {
        rudder_angle_rad: lerp(a.rudder_angle_rad, b.rudder_angle_rad),
        shaft,
    };
    let derivative = motion::derivative(ship, scale, &state, &controls);
    Some(Sample {
        time_s,
        state,
        rate: derivative.rate,
        rudder_angle_rad: controls.rudder_angle_rad,
        steam_fraction,
        engine_torque_n_m: derivative.engine_torque_n_m,
        forces: derivative.forces,
        track_m: track_at(a, b, time_s),
    })
}

const COMPONENTS: [Component; STATE_LEN] = [
    Component::X0,
    Component::Y0,
    Component::Psi,
    Component::U,
    Component::V,
    Component::R,
    Component::ShaftRate,
];

/// The distance run, on the cubic Hermite whose slopes are the two samples' speeds.
fn track_at(a: &Sample, b: &Sample, time_s: f64) -> f64 {
    let h = b.time_s - a.time_s;
    let s = (time_s - a.time_s) / h;
    let (y0, y1) = (a.track_m, b.track_m);
    let (d0, d1) = (a.state.speed_m_s() * h, b.state.speed_m_s() * h);
    let (s2, s3) = (s * s, s * s * s);
    (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * d0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * d1
}
