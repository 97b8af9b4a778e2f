//! Classical fourth-order Runge-Kutta with a fixed step: the reference integrator.
//! Each step ends on the next control breakpoint if that comes first, and an event is
//! located on the step's cubic Hermite interpolant.

use super::events::{self, EventFn};
use super::{SimulationError, Simulator};
use crate::model::motion::{self, STATE_LEN, ShipState};

/// A step's end state as an array, for the stages' arithmetic.
type StateArray = [f64; STATE_LEN];

impl Simulator<'_> {
    /// One classical RK4 step of length h from the current instant (not committed).
    fn rk4(&self, h: f64) -> StateArray {
        let t = self.time_s;
        let y = self.state.to_array();
        let k1 = self.derivative.rate;
        let shifted = |k: &StateArray, factor: f64| {
            let mut out = y;
            for (o, ki) in out.iter_mut().zip(k) {
                *o += factor * ki;
            }
            ShipState::from_array(&out)
        };
        let middle = t + 0.5 * h;
        let stage = |time_s: f64, state: &ShipState| {
            let controls = self.controls.at_in_piece(time_s, middle);
            motion::derivative(self.ship, self.scale, state, &controls).rate
        };
        let k2 = stage(middle, &shifted(&k1, 0.5 * h));
        let k3 = stage(middle, &shifted(&k2, 0.5 * h));
        let k4 = stage(t + h, &shifted(&k3, h));
        let mut out = y;
        for i in 0..STATE_LEN {
            out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    }

    /// Commits a fixed step that ends at `end_time_s` in `next`.
    fn commit(&mut self, end_time_s: f64, next: StateArray) -> Result<(), SimulationError> {
        let h = end_time_s - self.time_s;
        let previous_speed = self.state.speed_m_s();
        self.time_s = end_time_s;
        self.state = ShipState::from_array(&next);
        self.controls.apply_due(self.time_s);
        self.derivative = self.derivative_at(self.time_s, &self.state);
        // Trapezoidal distance run; at the reference's short steps its error is far
        // below the plotted resolution.
        self.track_m += 0.5 * h * (previous_speed + self.state.speed_m_s());
        self.check_finite()?;
        self.record();
        Ok(())
    }

    /// One fixed RK4 step toward `limit`, stopping at a sign change of `event`;
    /// returns whether it did.
    pub(super) fn rk4_step(
        &mut self,
        step_s: f64,
        limit: f64,
        event: Option<&mut EventFn<'_>>,
    ) -> Result<bool, SimulationError> {
        let room = limit - self.time_s;
        let (h, end_time_s) = if step_s >= room {
            (room, limit)
        } else {
            (step_s, self.time_s + step_s)
        };
        let next = self.rk4(h);
        let Some(g) = event else {
            self.commit(end_time_s, next)?;
            return Ok(false);
        };
        let before = g(&self.state);
        if !events::crosses(before, g(&ShipState::from_array(&next))) {
            self.commit(end_time_s, next)?;
            return Ok(false);
        }
        let theta = self.locate(h, next, g);
        let (h_event, at_event) = events::land_on_event(
            |h| self.rk4(h),
            ShipState::from_array,
            [h, theta, before],
            None,
            g,
        );
        self.commit(self.time_s + h_event, at_event)?;
        Ok(true)
    }

    /// The fraction of an RK4 step of length h that ends at `next` at which `event`
    /// vanishes, on the step's cubic Hermite interpolant.
    fn locate(&self, h: f64, next: StateArray, event: &mut EventFn<'_>) -> f64 {
        let y0 = self.state.to_array();
        let f0 = self.derivative.rate;
        let f1 = self
            .derivative_at(self.time_s + h, &ShipState::from_array(&next))
            .rate;
        let along = |s: f64| {
            let (s2, s3) = (s * s, s * s * s);
            let mut out = [0.0; STATE_LEN];
            for i in 0..STATE_LEN {
                out[i] = (2.0 * s3 - 3.0 * s2 + 1.0) * y0[i]
                    + (s3 - 2.0 * s2 + s) * h * f0[i]
                    + (-2.0 * s3 + 3.0 * s2) * next[i]
                    + (s3 - s2) * h * f1[i];
            }
            ShipState::from_array(&out)
        };
        events::root_fraction(|s| event(&along(s)))
    }
}
