//! The time cursor of a run's playback: where it stands, whether it plays and how
//! fast (simulated seconds per second), single steps, and clamping to a run's length
//! when the run changes.

/// Simulated seconds per second of the speed choices.
pub const SPEEDS: [f64; 7] = [1.0, 2.0, 5.0, 10.0, 30.0, 60.0, 120.0];
/// One single step, in simulated seconds.
pub const STEP_S: f64 = 1.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeCursor {
    pub time_s: f64,
    pub playing: bool,
    /// Simulated seconds per second of real time.
    pub speed: f64,
}

impl Default for TimeCursor {
    fn default() -> Self {
        Self {
            time_s: 0.0,
            playing: false,
            speed: 10.0,
        }
    }
}

impl TimeCursor {
    /// Moves on by `dt_s` of real time while playing; stops at the run's end.
    pub fn advance(&mut self, dt_s: f64, duration_s: f64) {
        if !self.playing || !dt_s.is_finite() || dt_s <= 0.0 {
            return;
        }
        self.time_s += self.speed * dt_s;
        if self.time_s >= duration_s {
            self.time_s = duration_s.max(0.0);
            self.playing = false;
        }
    }

    /// Play or pause; playing from the end starts again at the beginning.
    pub fn toggle(&mut self, duration_s: f64) {
        self.playing = !self.playing;
        if self.playing && self.time_s >= duration_s {
            self.time_s = 0.0;
        }
    }

    /// One step forward (+1) or back (-1), paused.
    pub fn step(&mut self, direction: f64, duration_s: f64) {
        self.playing = false;
        self.time_s += direction.signum() * STEP_S;
        self.clamp(duration_s);
    }

    /// Keeps the cursor within [0, duration] (a new run may be shorter).
    pub fn clamp(&mut self, duration_s: f64) {
        let end = if duration_s.is_finite() {
            duration_s.max(0.0)
        } else {
            0.0
        };
        self.time_s = if self.time_s.is_finite() {
            self.time_s.clamp(0.0, end)
        } else {
            0.0
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plays_steps_and_stays_within_the_run() {
        let mut cursor = TimeCursor::default();
        cursor.advance(1.0, 100.0);
        assert_eq!(cursor.time_s, 0.0, "paused");
        cursor.toggle(100.0);
        cursor.advance(0.5, 100.0);
        assert_eq!(cursor.time_s, 5.0);
        cursor.speed = 120.0;
        cursor.advance(1.0, 100.0);
        assert_eq!((cursor.time_s, cursor.playing), (100.0, false));
        cursor.toggle(100.0);
        assert_eq!((cursor.time_s, cursor.playing), (0.0, true));
        cursor.step(-1.0, 100.0);
        assert_eq!((cursor.time_s, cursor.playing), (0.0, false));
        cursor.step(1.0, 100.0);
        assert_eq!(cursor.time_s, 1.0);
        cursor.time_s = 80.0;
        cursor.clamp(60.0);
        assert_eq!(cursor.time_s, 60.0);
    }
}
