//! How much of a run the trajectory and the time histories draw. A turning circle
//! runs up to about 3500 s to its steady state, several circles piled on each other,
//! and its steady tail would dominate the time histories: by default a run is drawn up to
//! 720 deg of heading change. The characteristics are computed from the whole run all
//! the same; only the drawing stops.

use std::borrow::Cow;
use std::f64::consts::PI;

use crate::simulation::history::{Component, History};

/// The heading change a run is drawn up to by default: two full circles.
pub const DEFAULT_HEADING_CHANGE_DEG: f64 = 720.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Extent {
    /// Every sample.
    WholeRun,
    /// Up to the first instant the heading has changed by this much from its start.
    HeadingChange { heading_change_rad: f64 },
}

impl Default for Extent {
    fn default() -> Self {
        Extent::HeadingChange {
            heading_change_rad: DEFAULT_HEADING_CHANGE_DEG.to_radians(),
        }
    }
}

impl Extent {
    /// Where the drawing of `history` ends: the first time |psi - psi(0)| reaches the
    /// limit, or the run's end.
    pub fn end_s(self, history: &History) -> Option<f64> {
        let end = history.last()?.time_s;
        let Extent::HeadingChange { heading_change_rad } = self else {
            return Some(end);
        };
        let psi0 = history.samples.first()?.value(Component::Psi);
        let first = [psi0 + heading_change_rad, psi0 - heading_change_rad]
            .into_iter()
            .filter_map(|level| history.crossing(Component::Psi, level, 0.0))
            .fold(end, f64::min);
        Some(first)
    }

    /// The samples of `history` up to [`Self::end_s`] (all of them where the limit is
    /// never reached).
    pub fn drawn(self, history: &History) -> Cow<'_, History> {
        match self.end_s(history) {
            Some(end) if end < history.duration_s() => Cow::Owned(History {
                samples: history
                    .samples
                    .iter()
                    .take_while(|s| s.time_s <= end)
                    .copied()
                    .collect(),
            }),
            _ => Cow::Borrowed(history),
        }
    }
}

/// Outlines at every 90 deg of heading change where a run turns at least half a
/// circle and at most this far; otherwise at time intervals.
pub const HEADING_OUTLINE_STEP_DEG: f64 = 90.0;
const HEADING_OUTLINES_FROM_RAD: f64 = PI;
const HEADING_OUTLINES_UP_TO_RAD: f64 = 4.0 * PI + 1e-6;

/// The largest |psi - psi(0)| of a history.
pub fn heading_change_rad(history: &History) -> f64 {
    let Some(first) = history.samples.first() else {
        return 0.0;
    };
    let psi0 = first.value(Component::Psi);
    history
        .samples
        .iter()
        .map(|s| (s.value(Component::Psi) - psi0).abs())
        .fold(0.0, f64::max)
}

/// Whether outlines along these histories go by heading: each turns between half a
/// circle and two circles.
pub fn outlines_by_heading<'a>(histories: impl IntoIterator<Item = &'a History>) -> bool {
    let mut any = false;
    for history in histories {
        let change = heading_change_rad(history);
        if !(HEADING_OUTLINES_FROM_RAD..=HEADING_OUTLINES_UP_TO_RAD).contains(&change) {
            return false;
        }
        any = true;
    }
    any
}

/// The times of outlines every `step_rad` of heading change from the start, and the
/// end (a step closer than a quarter step's time to the end gives way to it).
pub fn heading_outline_times_s(history: &History, step_rad: f64) -> Vec<f64> {
    let (Some(first), Some(last)) = (history.samples.first(), history.last()) else {
        return Vec::new();
    };
    let psi0 = first.value(Component::Psi);
    let direction = (last.value(Component::Psi) - psi0).signum();
    let mut times = vec![first.time_s];
    let mut k = 1.0;
    while let Some(t) = history.crossing(
        Component::Psi,
        psi0 + direction * k * step_rad,
        times[times.len() - 1],
    ) {
        times.push(t);
        k += 1.0;
        if k > 1000.0 {
            break;
        }
    }
    let end = last.time_s;
    if times.len() >= 2 {
        let n = times.len();
        let spacing = times[n - 1] - times[n - 2];
        if end - times[n - 1] < 0.25 * spacing {
            times.pop();
        }
    }
    times.push(end);
    times
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::condition::Condition;
    use crate::maneuver::{Maneuver, RunSetup, simulate};
    use crate::model::ship::Ship;
    use crate::ship::io::bundled_tanker;

    fn turning_history() -> History {
        let Ok(file) = bundled_tanker() else {
            panic!("the bundled tanker loads");
        };
        let ship = Ship::from_file(&file);
        let Ok(maneuver) = Maneuver::parse("turning:-35") else {
            panic!("a valid spec");
        };
        match simulate(&ship, &RunSetup::new(&ship, Condition::Csrs, maneuver)) {
            Ok(run) => run.history,
            Err(e) => panic!("{e}"),
        }
    }

    #[test]
    fn a_turn_is_drawn_to_720_deg_and_outlined_every_90_deg() {
        let history = turning_history();
        // The whole run goes on to its steady state, past three and a half circles.
        let whole = heading_change_rad(&history).to_degrees();
        assert!(whole > 1260.0, "{whole}");
        assert_eq!(
            Extent::WholeRun.drawn(&history).samples.len(),
            history.samples.len()
        );
        let drawn = Extent::default().drawn(&history);
        let change = heading_change_rad(&drawn).to_degrees();
        // The last drawn sample lies within one sample (at most 4 s, about 1.5 deg at
        // this yaw rate) before 720 deg.
        assert!((718.0..=720.0).contains(&change), "{change}");
        assert!(outlines_by_heading([drawn.as_ref()]));
        assert!(!outlines_by_heading([&history]));
        let times = heading_outline_times_s(&drawn, HEADING_OUTLINE_STEP_DEG.to_radians());
        // 0, 90, ..., 630 deg and the end (at about 720 deg).
        assert_eq!(times.len(), 9, "{times:?}");
        let psi0 = history.samples[0].state.psi_rad;
        for (k, &t) in times.iter().enumerate().take(8) {
            let psi = drawn.value_at(Component::Psi, t).unwrap_or(f64::NAN);
            let turned = (psi - psi0).abs().to_degrees();
            assert!((turned - 90.0 * k as f64).abs() < 1e-6, "{k}: {turned}");
        }
    }
}
