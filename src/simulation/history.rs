//! The recorded time history of a run, with cubic Hermite interpolation between
//! samples (each sample carries the state and its derivative), so that crossings and
//! extremes are located between steps rather than rounded to them. An instant where
//! the derivative jumps (a shaft-rate ramp's start or end) may appear twice, with the
//! derivative from either side.

use crate::model::forces::ForceBreakdown;
pub use crate::model::motion::Component;
use crate::model::motion::{STATE_LEN, ShipState};
use crate::roots::find_root;

/// One instant of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub time_s: f64,
    pub state: ShipState,
    /// d(state)/dt at this instant.
    pub rate: [f64; STATE_LEN],
    pub rudder_angle_rad: f64,
    /// The steam fraction q* where the turbine drives the shaft.
    pub steam_fraction: Option<f64>,
    pub engine_torque_n_m: f64,
    pub forces: ForceBreakdown,
    /// Distance run through the water since t = 0.
    pub track_m: f64,
}

impl Sample {
    pub fn value(&self, component: Component) -> f64 {
        self.state.to_array()[component as usize]
    }

    pub fn value_rate(&self, component: Component) -> f64 {
        self.rate[component as usize]
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    pub samples: Vec<Sample>,
}

/// Cubic Hermite interpolation of one component on [t0, t1].
fn hermite(a: &Sample, b: &Sample, component: Component, time_s: f64) -> f64 {
    let h = b.time_s - a.time_s;
    if h <= 0.0 {
        return b.value(component);
    }
    let s = ((time_s - a.time_s) / h).clamp(0.0, 1.0);
    let (y0, y1) = (a.value(component), b.value(component));
    let (d0, d1) = (a.value_rate(component) * h, b.value_rate(component) * h);
    let s2 = s * s;
    let s3 = s2 * s;
    (2.0 * s3 - 3.0 * s2 + 1.0) * y0
        + (s3 - 2.0 * s2 + s) * d0
        + (-2.0 * s3 + 3.0 * s2) * y1
        + (s3 - s2) * d1
}

impl History {
    pub fn last(&self) -> Option<&Sample> {
        self.samples.last()
    }

    pub fn duration_s(&self) -> f64 {
        self.samples.last().map_or(0.0, |s| s.time_s)
    }

    /// The index of the segment [i, i + 1] holding `time_s` (clamped to the ends).
    fn segment_index(&self, time_s: f64) -> usize {
        let n = self.samples.len();
        let after = self.samples.partition_point(|s| s.time_s <= time_s);
        after.clamp(1, n.max(2) - 1) - 1
    }

    /// One component at any time within the run.
    pub fn value_at(&self, component: Component, time_s: f64) -> Option<f64> {
        match self.samples.len() {
            0 => None,
            1 => Some(self.samples[0].value(component)),
            _ => {
                let i = self.segment_index(time_s);
                Some(hermite(
                    &self.samples[i],
                    &self.samples[i + 1],
                    component,
                    time_s,
                ))
            }
        }
    }

    /// The first time after `after_s` at which `component` passes `level`.
    pub fn crossing(&self, component: Component, level: f64, after_s: f64) -> Option<f64> {
        let start = self.samples.partition_point(|s| s.time_s <= after_s);
        let first = start.max(1);
        for i in first..self.samples.len() {
            let (a, b) = (&self.samples[i - 1], &self.samples[i]);
            let from = a.time_s.max(after_s);
            let f = |t: f64| hermite(a, b, component, t) - level;
            let (f_from, f_to) = (f(from), f(b.time_s));
            if f_to == 0.0 {
                return Some(b.time_s);
            }
            if f_from * f_to < 0.0 {
                return find_root(f, from, b.time_s, 1e-9);
            }
        }
        None
    }

    /// The largest |component| over [from_s, to_s] on the interpolant.
    pub fn max_abs(&self, component: Component, from_s: f64, to_s: f64) -> Option<f64> {
        self.extreme(component, from_s, to_s, f64::abs)
            .map(f64::abs)
    }

    /// The value of `component` where its magnitude is largest over [from_s, to_s], on
    /// the interpolant (signed).
    pub fn extreme_abs(&self, component: Component, from_s: f64, to_s: f64) -> Option<f64> {
        self.extreme(component, from_s, to_s, f64::abs)
    }

    /// The largest value of `component` over [from_s, to_s] on the interpolant.
    pub fn max_value(&self, component: Component, from_s: f64, to_s: f64) -> Option<f64> {
        self.extreme(component, from_s, to_s, |value| value)
    }

    /// The value of `component` that maximises `key` over [from_s, to_s]. The candidates
    /// are the interval's ends, the samples within it, and the turning points of each
    /// segment's cubic, so that a peak between two samples is not cut off.
    fn extreme(
        &self,
        component: Component,
        from_s: f64,
        to_s: f64,
        key: impl Fn(f64) -> f64,
    ) -> Option<f64> {
        if from_s > to_s {
            return None;
        }
        let mut best: Option<f64> = None;
        let mut offer = |value: f64| {
            if best.is_none_or(|b| key(value) > key(b)) {
                best = Some(value);
            }
        };
        offer(self.value_at(component, from_s)?);
        offer(self.value_at(component, to_s)?);
        let first = self.samples.partition_point(|s| s.time_s <= from_s);
        for i in first.max(1)..self.samples.len() {
            let (a, b) = (&self.samples[i - 1], &self.samples[i]);
            if a.time_s >= to_s {
                break;
            }
            if b.time_s <= to_s {
                offer(b.value(component));
            }
            for fraction in hermite_turning_points(a, b, component)
                .into_iter()
                .flatten()
            {
                let time_s = a.time_s + fraction * (b.time_s - a.time_s);
                if time_s >= from_s && time_s <= to_s {
                    offer(hermite(a, b, component, time_s));
                }
            }
        }
        best
    }
}

/// The fractions in (0, 1) of the segment [a, b] where its cubic Hermite interpolant of
/// `component` has zero slope: the roots of the quadratic derivative.
fn hermite_turning_points(a: &Sample, b: &Sample, component: Component) -> [Option<f64>; 2] {
    let h = b.time_s - a.time_s;
    if h <= 0.0 {
        return [None, None];
    }
    let (y0, y1) = (a.value(component), b.value(component));
    let (d0, d1) = (a.value_rate(component) * h, b.value_rate(component) * h);
    // d/ds of the interpolant: qa s^2 + qb s + qc.
    let qa = 6.0 * (y0 - y1) + 3.0 * (d0 + d1);
    let qb = 6.0 * (y1 - y0) - 4.0 * d0 - 2.0 * d1;
    let qc = d0;
    let inside = |s: f64| (s > 0.0 && s < 1.0).then_some(s);
    if qa == 0.0 {
        return [if qb != 0.0 { inside(-qc / qb) } else { None }, None];
    }
    let discriminant = qb * qb - 4.0 * qa * qc;
    if discriminant < 0.0 {
        return [None, None];
    }
    // The cancellation-free pair of roots.
    let q = -0.5 * (qb + discriminant.sqrt().copysign(qb));
    let second = if q != 0.0 { inside(qc / q) } else { None };
    [inside(q / qa), second]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples of psi = sin(t) with exact derivatives.
    fn sine_history(step: f64, end: f64) -> History {
        let n = (end / step) as usize;
        let samples = (0..=n)
            .map(|i| {
                let t = i as f64 * step;
                let state = ShipState {
                    psi_rad: t.sin(),
                    ..ShipState::default()
                };
                let mut rate = [0.0; STATE_LEN];
                rate[Component::Psi as usize] = t.cos();
                Sample {
                    time_s: t,
                    state,
                    rate,
                    rudder_angle_rad: 0.0,
                    steam_fraction: None,
                    engine_torque_n_m: 0.0,
                    forces: ForceBreakdown::default(),
                    track_m: 0.0,
                }
            })
            .collect();
        History { samples }
    }

    #[test]
    fn hermite_crossings_are_accurate_between_samples() {
        let history = sine_history(0.25, 10.0);
        let t = history
            .crossing(Component::Psi, 0.5, 0.0)
            .unwrap_or(f64::NAN);
        assert!((t - 0.5f64.asin()).abs() < 1e-5, "{t}");
        let t = history
            .crossing(Component::Psi, 0.0, 1.0)
            .unwrap_or(f64::NAN);
        assert!((t - std::f64::consts::PI).abs() < 1e-5, "{t}");
        let v = history.value_at(Component::Psi, 2.1).unwrap_or(f64::NAN);
        assert!((v - 2.1f64.sin()).abs() < 1e-5);
        assert_eq!(history.crossing(Component::Psi, 2.0, 0.0), None);
        // The peak lies between samples (pi/2 is no multiple of 0.25): the interpolant's
        // turning point finds it to 1e-5 (the cubic's error, h^4/384), where the samples
        // alone miss it by 2.5e-3.
        let peak = history
            .max_abs(Component::Psi, 0.0, 3.0)
            .unwrap_or(f64::NAN);
        assert!((peak - 1.0).abs() < 1e-5, "{peak}");
        let trough = history
            .extreme_abs(Component::Psi, 3.0, 6.0)
            .unwrap_or(f64::NAN);
        assert!((trough + 1.0).abs() < 1e-5, "{trough}");
        let highest = history
            .max_value(Component::Psi, 3.0, 9.0)
            .unwrap_or(f64::NAN);
        assert!((highest - 1.0).abs() < 1e-5, "{highest}");
        // Over an interval without a turning point, the larger end.
        let end = history
            .max_value(Component::Psi, 0.1, 0.3)
            .unwrap_or(f64::NAN);
        assert!((end - 0.3f64.sin()).abs() < 1e-5, "{end}");
    }
}
