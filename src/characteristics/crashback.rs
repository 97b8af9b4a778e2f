//! Crashback characteristics: where and when the ship stops (u first reaches 0).

use super::{Characteristic, Value};
use crate::simulation::history::{Component, History};
use crate::units::rad_to_deg;

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CrashbackCharacteristics {
    pub stop_time_s: Option<f64>,
    /// x0 at the stop.
    pub head_reach_m: Option<f64>,
    /// y0 at the stop (positive to starboard).
    pub lateral_deviation_m: Option<f64>,
    /// psi at the stop.
    pub heading_change_rad: Option<f64>,
    /// Distance run along the path up to the stop.
    pub track_reach_m: Option<f64>,
    /// The ship's length, for the reaches in ship lengths (0 where unknown).
    pub length_m: f64,
}

impl CrashbackCharacteristics {
    pub fn of(history: &History, length_m: f64) -> Self {
        let stop = history.crossing(Component::U, 0.0, 0.0);
        let at = |component| stop.and_then(|t| history.value_at(component, t));
        Self {
            stop_time_s: stop,
            head_reach_m: at(Component::X0),
            lateral_deviation_m: at(Component::Y0),
            heading_change_rad: at(Component::Psi),
            track_reach_m: stop.and_then(|t| track_at(history, t)),
            length_m,
        }
    }

    pub fn values(&self) -> Vec<Value> {
        use Characteristic as C;
        vec![
            (C::StopTime, self.stop_time_s),
            (C::HeadReach, self.head_reach_m),
            (C::LateralDeviation, self.lateral_deviation_m),
            (C::HeadingChange, self.heading_change_rad.map(rad_to_deg)),
            (C::TrackReach, self.track_reach_m),
            (C::HeadReachOverLength, self.in_lengths(self.head_reach_m)),
            (C::TrackReachOverLength, self.in_lengths(self.track_reach_m)),
        ]
    }

    fn in_lengths(&self, distance_m: Option<f64>) -> Option<f64> {
        distance_m
            .filter(|_| self.length_m > 0.0)
            .map(|d| d / self.length_m)
    }
}

/// The distance run at `time_s`, linear between samples.
pub(crate) fn track_at(history: &History, time_s: f64) -> Option<f64> {
    let samples = &history.samples;
    let after = samples.partition_point(|s| s.time_s < time_s);
    let b = samples.get(after)?;
    let Some(a) = after.checked_sub(1).and_then(|i| samples.get(i)) else {
        return Some(b.track_m);
    };
    let span = b.time_s - a.time_s;
    let fraction = if span > 0.0 {
        (time_s - a.time_s) / span
    } else {
        1.0
    };
    Some(a.track_m + fraction * (b.track_m - a.track_m))
}
