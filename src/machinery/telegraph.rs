//! The engine telegraph of the live mode: nine notches from full astern to full ahead,
//! each mapped to a steam fraction q* (for the constant-steam condition CSRS, where the
//! turbine of Eqs. (58)-(59) drives the shaft through Eq. (7)) and to a shaft rate (for
//! the constant-rate conditions CPRM and CPRS). The engine reaches a new notch linearly
//! in `ramp_s`. A ship file may set the table (`[telegraph]`, docs/live.md); without
//! one the defaults of [`Telegraph::default_for`] apply.

use std::fmt;

/// A telegraph position, ordered from full astern to full ahead.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Notch {
    FullAstern,
    HalfAstern,
    SlowAstern,
    DeadSlowAstern,
    Stop,
    DeadSlowAhead,
    SlowAhead,
    HalfAhead,
    FullAhead,
}

impl Notch {
    pub const ALL: [Notch; 9] = [
        Notch::FullAstern,
        Notch::HalfAstern,
        Notch::SlowAstern,
        Notch::DeadSlowAstern,
        Notch::Stop,
        Notch::DeadSlowAhead,
        Notch::SlowAhead,
        Notch::HalfAhead,
        Notch::FullAhead,
    ];

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        match self {
            Notch::FullAstern => "full astern",
            Notch::HalfAstern => "half astern",
            Notch::SlowAstern => "slow astern",
            Notch::DeadSlowAstern => "dead slow astern",
            Notch::Stop => "stop",
            Notch::DeadSlowAhead => "dead slow ahead",
            Notch::SlowAhead => "slow ahead",
            Notch::HalfAhead => "half ahead",
            Notch::FullAhead => "full ahead",
        }
    }

    /// The notch `steps` further ahead (negative: astern), held at the ends.
    pub fn moved(self, steps: i32) -> Notch {
        let last = Notch::ALL.len() as i32 - 1;
        let index = (self.index() as i32 + steps).clamp(0, last);
        Notch::ALL[index as usize]
    }
}

impl fmt::Display for Notch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Default fractions of the ahead notches, full to dead slow, for the shaft rate (of
/// the rated rate) and the steam (of rated steam). Propeller torque grows with n^2 and
/// the turbine's torque about with q*, so a steam fraction q* turns the shaft at about
/// sqrt(q*) of its rate at full steam: 0.5, 0.25 and 0.1 give about 0.7, 0.5 and 0.3 of
/// it, the rate fractions. Astern mirrors ahead.
pub const DEFAULT_RATE_FRACTIONS: [f64; 4] = [1.0, 0.7, 0.5, 0.3];
pub const DEFAULT_STEAM_FRACTIONS: [f64; 4] = [1.0, 0.5, 0.25, 0.1];
/// The default time in which the engine reaches a new notch: the paper's crashback
/// swings the steam from ahead to full astern in 27 s.
pub const DEFAULT_RAMP_S: f64 = 27.0;

/// The telegraph table: per notch (in the order of [`Notch::ALL`]) a steam fraction
/// and a shaft rate, and the engine's ramp time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Telegraph {
    pub steam_fraction: [f64; 9],
    pub shaft_rate_rps: [f64; 9],
    pub ramp_s: f64,
}

/// Nine notch values from the four ahead magnitudes (full to dead slow), mirrored
/// astern, with stop at 0.
pub fn mirrored(ahead: [f64; 4]) -> [f64; 9] {
    let [full, half, slow, dead_slow] = ahead;
    [
        -full, -half, -slow, -dead_slow, 0.0, dead_slow, slow, half, full,
    ]
}

impl Telegraph {
    /// The defaults for a shaft rated at `rated_rate_rps`.
    pub fn default_for(rated_rate_rps: f64) -> Self {
        Self {
            steam_fraction: mirrored(DEFAULT_STEAM_FRACTIONS),
            shaft_rate_rps: mirrored(DEFAULT_RATE_FRACTIONS.map(|f| f * rated_rate_rps)),
            ramp_s: DEFAULT_RAMP_S,
        }
    }

    pub fn steam_fraction(&self, notch: Notch) -> f64 {
        self.steam_fraction[notch.index()]
    }

    pub fn shaft_rate_rps(&self, notch: Notch) -> f64 {
        self.shaft_rate_rps[notch.index()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn notches_move_in_order_and_stop_at_the_ends() {
        assert_eq!(Notch::Stop.moved(1), Notch::DeadSlowAhead);
        assert_eq!(Notch::Stop.moved(-4), Notch::FullAstern);
        assert_eq!(Notch::HalfAhead.moved(5), Notch::FullAhead);
        assert_eq!(Notch::SlowAstern.moved(-9), Notch::FullAstern);
        assert_eq!(Notch::FullAhead.to_string(), "full ahead");
    }

    #[test]
    fn the_defaults_mirror_ahead_astern_with_stop_at_zero() {
        let telegraph = Telegraph::default_for(95.0 / 60.0);
        assert_eq!(telegraph.steam_fraction(Notch::FullAstern), -1.0);
        assert_eq!(telegraph.steam_fraction(Notch::HalfAhead), 0.5);
        assert_eq!(telegraph.steam_fraction(Notch::Stop), 0.0);
        assert!((telegraph.shaft_rate_rps(Notch::SlowAhead) - 0.5 * 95.0 / 60.0).abs() < 1e-12);
        assert!(
            (telegraph.shaft_rate_rps(Notch::DeadSlowAstern) + 0.3 * 95.0 / 60.0).abs() < 1e-12
        );
        assert_eq!(telegraph.ramp_s, 27.0);
    }
}
