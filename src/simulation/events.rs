//! Events: a function of the state whose sign change ends an advance (a zigzag's helm
//! reversal at psi = +-psi_s, a crashback's stop at u = 0). Both integrators locate the
//! root on their step's interpolant and then land on it with [`land_on_event`].

use crate::model::motion::ShipState;
use crate::roots::find_root;

/// A function of the state whose sign change is an event.
pub type EventFn<'e> = dyn FnMut(&ShipState) -> f64 + 'e;

/// Whether an event went from `before` to `after` through zero during a step. A step
/// that starts exactly on a root (the last event) does not count again.
pub(super) fn crosses(before: f64, after: f64) -> bool {
    before != 0.0 && before * after <= 0.0
}

/// The fraction of a step, in [0, 1], at which `along` (the event along the step's
/// interpolant) vanishes; the step's end if no root is found.
pub(super) fn root_fraction(along: impl FnMut(f64) -> f64) -> f64 {
    find_root(along, 0.0, 1.0, 1e-12).unwrap_or(1.0)
}

/// The partial step that lands on, or a hair past, the root of `event` inside a step of
/// length `h`, so that the history shows the crossing. The root was found at fraction
/// `theta` on the step's interpolant; since a partial step and the interpolant differ by
/// the local error, `slope_per_s` (the event's rate along the interpolant), where given,
/// corrects the partial step's length by Newton iterations. `partial_step(h)` takes the
/// integrator's step of length h from the current instant and `end_state` reads the
/// state it ends in. Returns the length and the step.
pub(super) fn land_on_event<S>(
    partial_step: impl Fn(f64) -> S,
    end_state: impl Fn(&S) -> ShipState,
    [h, theta, before]: [f64; 3],
    slope_per_s: Option<f64>,
    event: &mut EventFn<'_>,
) -> (f64, S) {
    let tiny = 1e-9 * h;
    let mut h_event = (theta * h).max(tiny);
    let mut at_event = partial_step(h_event);
    if let Some(slope_per_s) = slope_per_s {
        for _ in 0..4 {
            let miss = event(&end_state(&at_event));
            let correction = miss / slope_per_s;
            if !correction.is_finite() || correction.abs() < tiny {
                break;
            }
            h_event = (h_event - correction).clamp(tiny, h);
            at_event = partial_step(h_event);
        }
    }
    let mut nudge = 1e-3 * tiny;
    while before * event(&end_state(&at_event)) > 0.0 && h_event < h {
        h_event = (h_event + nudge).min(h);
        nudge *= 4.0;
        at_event = partial_step(h_event);
    }
    (h_event, at_event)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A "step" that moves x0 at 2 m/s but misses the interpolant's root by a small
    /// local error, as a real integrator's partial step does.
    fn drift(h: f64) -> f64 {
        2.0 * h + 1e-4 * h * h
    }

    fn at(x0_m: &f64) -> ShipState {
        ShipState {
            x0_m: *x0_m,
            ..ShipState::default()
        }
    }

    #[test]
    fn lands_on_the_root_with_newton_and_just_past_it_without() {
        // The event x0 = 3 m in a step of 4 s: the interpolant puts it at 1.5 s.
        let mut event = |s: &ShipState| s.x0_m - 3.0;
        let before = event(&ShipState::default());
        assert!(crosses(before, drift(4.0) - 3.0));
        let (h, x) = land_on_event(drift, at, [4.0, 0.375, before], Some(2.0), &mut event);
        assert!((x - 3.0).abs() < 1e-9, "{x}");
        assert!((h - 1.499_887_5).abs() < 1e-6, "{h}");
        // Without the correction the step is lengthened until it is past the root.
        let (h, x) = land_on_event(drift, at, [4.0, 0.374, before], None, &mut event);
        assert!((3.0..3.03).contains(&x), "{x}");
        assert!(h > 1.4998 && h < 1.515, "{h}");
    }

    #[test]
    fn a_root_at_the_start_is_no_crossing() {
        assert!(!crosses(0.0, 1.0));
        assert!(crosses(-1.0, 0.0));
        assert!(crosses(1.0, -1.0));
        assert!(!crosses(1.0, 2.0));
        assert_eq!(root_fraction(|s| s - 0.25), 0.25);
        assert_eq!(root_fraction(|s| s + 1.0), 1.0);
    }
}
