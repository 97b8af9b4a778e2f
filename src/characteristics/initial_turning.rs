//! Initial-turning characteristics (MSC.137 5.3.1.2): when the heading has changed by
//! the maneuver's angle, the time, the distance run along the track (the standard's
//! "distance travelled"), that distance in ship lengths, and the advance (x0).

use super::crashback::track_at;
use super::{Characteristic, Value};
use crate::maneuver::initial_turning::InitialTurning;
use crate::simulation::history::{Component, History};

#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct InitialTurningCharacteristics {
    pub time_s: Option<f64>,
    pub track_m: Option<f64>,
    pub advance_m: Option<f64>,
    pub length_m: f64,
}

impl InitialTurningCharacteristics {
    pub fn of(history: &History, turning: &InitialTurning, length_m: f64) -> Self {
        let time_s = history.crossing(Component::Psi, turning.final_heading_rad(), 0.0);
        Self {
            time_s,
            track_m: time_s.and_then(|t| track_at(history, t)),
            advance_m: time_s.and_then(|t| history.value_at(Component::X0, t)),
            length_m,
        }
    }

    pub fn values(&self) -> Vec<Value> {
        use Characteristic as C;
        let over_length = self
            .track_m
            .filter(|_| self.length_m > 0.0)
            .map(|d| d / self.length_m);
        vec![
            (C::InitialTurningTime, self.time_s),
            (C::InitialTurningTrack, self.track_m),
            (C::InitialTurningTrackOverLength, over_length),
            (C::InitialTurningAdvance, self.advance_m),
        ]
    }
}
