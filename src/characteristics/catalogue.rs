//! The catalogue of maneuver characteristics: each one's key (as in `run --json` and
//! the reference tables' CSV), its title in words, the paper's symbol and its unit.
//! Maneuvers report their values keyed by [`Characteristic`]; the command line, JSON,
//! CSV, the app's views and the sensitivity sweep all read names from here.

/// One characteristic of Table 4 (zigzag), Table 5 (turning circle), a crashback, or
/// one of the standard trials' maneuvers. `docs/model.md` and `docs/trials.md` define
/// each.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Characteristic {
    // Table 4.
    TimeToFirstExecute,
    FirstExecuteToCheck,
    CheckToZeroHeading,
    ReachTime,
    SecondExecuteToCheck,
    ZigzagPeriod,
    FirstOvershoot,
    SecondOvershoot,
    LargestLateralDeviation,
    LargestYawRateToFirstCheck,
    LargestYawRateToSecondCheck,
    // Table 5.
    Advance,
    Transfer,
    MaxAdvance,
    TacticalDiameter,
    TimeTo90,
    TimeTo180,
    MaxTransfer,
    SteadyRadius,
    SteadyDrift,
    SteadyYawRate,
    SteadySpeed,
    SteadySpeedRatio,
    // Crashback.
    StopTime,
    HeadReach,
    LateralDeviation,
    HeadingChange,
    TrackReach,
    HeadReachOverLength,
    TrackReachOverLength,
    // Initial turning.
    InitialTurningTime,
    InitialTurningTrack,
    InitialTurningTrackOverLength,
    InitialTurningAdvance,
    // Direct spiral.
    SpiralLoopWidth,
    SpiralLoopHeight,
    SpiralLoopHeightNondimensional,
    SpiralNeutralRudderAngle,
    // Reverse spiral.
    ReverseSpiralNeutralRudderAngle,
    // Pull-out.
    PulloutStarboardSteadyYawRate,
    PulloutStarboardResidualYawRate,
    PulloutPortSteadyYawRate,
    PulloutPortResidualYawRate,
    // The margins of the MSC.137 criteria (limit - value; positive passes).
    AdvanceMargin,
    TacticalDiameterMargin,
    InitialTurningReachMargin,
    Zigzag10FirstOvershootMargin,
    Zigzag10SecondOvershootMargin,
    Zigzag20FirstOvershootMargin,
    StoppingTrackReachMargin,
}

/// What the catalogue says of one characteristic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Entry {
    /// The key in JSON and CSV, e.g. `alpha_01_deg`.
    pub key: &'static str,
    /// In words, e.g. "first overshoot".
    pub title: &'static str,
    /// The paper's symbol, e.g. `alpha_01`; empty where the paper has none.
    pub symbol: &'static str,
    /// The unit of the reported value: "s", "deg", "m", "deg/s", "kn", "L" (ship
    /// lengths) or "-".
    pub unit: &'static str,
}

const fn entry(
    key: &'static str,
    title: &'static str,
    symbol: &'static str,
    unit: &'static str,
) -> Entry {
    Entry {
        key,
        title,
        symbol,
        unit,
    }
}

/// The entries of [`Characteristic::TRIALS_MARGINS`], in its order: each keyed by its
/// criterion's `trials --json` name and `_margin`, in the criterion's unit.
const MARGIN_ENTRIES: [Entry; 7] = [
    entry(
        "advance_over_L_margin",
        "MSC.137 margin: advance, 35 deg turn",
        "",
        "L",
    ),
    entry(
        "tactical_diameter_over_L_margin",
        "MSC.137 margin: tactical diameter, 35 deg turn",
        "",
        "L",
    ),
    entry(
        "initial_turning_reach_over_L_margin",
        "MSC.137 margin: initial turning, track to 10 deg heading",
        "",
        "L",
    ),
    entry(
        "zigzag10_first_overshoot_deg_margin",
        "MSC.137 margin: 10/10 zigzag, first overshoot",
        "",
        "deg",
    ),
    entry(
        "zigzag10_second_overshoot_deg_margin",
        "MSC.137 margin: 10/10 zigzag, second overshoot",
        "",
        "deg",
    ),
    entry(
        "zigzag20_first_overshoot_deg_margin",
        "MSC.137 margin: 20/20 zigzag, first overshoot",
        "",
        "deg",
    ),
    entry(
        "stopping_track_reach_over_L_margin",
        "MSC.137 margin: crash stop, track reach",
        "",
        "L",
    ),
];

/// The entry of a criterion's margin (any other characteristic gets the first; only
/// margins are passed).
fn margin_entry(margin: Characteristic) -> Entry {
    let index = Characteristic::TRIALS_MARGINS
        .iter()
        .position(|m| *m == margin)
        .unwrap_or(0);
    MARGIN_ENTRIES[index]
}

impl Characteristic {
    /// The margins of the MSC.137 criteria, limit - value in the criterion's unit
    /// (positive: it passes), in the order of `trials::Criterion::ALL`: the
    /// characteristics of the trials as a study's subject (`study::StudySubject`).
    pub const TRIALS_MARGINS: [Characteristic; 7] = [
        Characteristic::AdvanceMargin,
        Characteristic::TacticalDiameterMargin,
        Characteristic::InitialTurningReachMargin,
        Characteristic::Zigzag10FirstOvershootMargin,
        Characteristic::Zigzag10SecondOvershootMargin,
        Characteristic::Zigzag20FirstOvershootMargin,
        Characteristic::StoppingTrackReachMargin,
    ];

    /// Every characteristic: Table 4's, then Table 5's, then the crashback's, each in
    /// its table's column order, then the trials' maneuvers' in their report order,
    /// then the margins of the trials' criteria.
    pub const ALL: [Characteristic; 50] = [
        Characteristic::TimeToFirstExecute,
        Characteristic::FirstExecuteToCheck,
        Characteristic::CheckToZeroHeading,
        Characteristic::ReachTime,
        Characteristic::SecondExecuteToCheck,
        Characteristic::ZigzagPeriod,
        Characteristic::FirstOvershoot,
        Characteristic::SecondOvershoot,
        Characteristic::LargestLateralDeviation,
        Characteristic::LargestYawRateToFirstCheck,
        Characteristic::LargestYawRateToSecondCheck,
        Characteristic::Advance,
        Characteristic::Transfer,
        Characteristic::MaxAdvance,
        Characteristic::TacticalDiameter,
        Characteristic::TimeTo90,
        Characteristic::TimeTo180,
        Characteristic::MaxTransfer,
        Characteristic::SteadyRadius,
        Characteristic::SteadyDrift,
        Characteristic::SteadyYawRate,
        Characteristic::SteadySpeed,
        Characteristic::SteadySpeedRatio,
        Characteristic::StopTime,
        Characteristic::HeadReach,
        Characteristic::LateralDeviation,
        Characteristic::HeadingChange,
        Characteristic::TrackReach,
        Characteristic::HeadReachOverLength,
        Characteristic::TrackReachOverLength,
        Characteristic::InitialTurningTime,
        Characteristic::InitialTurningTrack,
        Characteristic::InitialTurningTrackOverLength,
        Characteristic::InitialTurningAdvance,
        Characteristic::SpiralLoopWidth,
        Characteristic::SpiralLoopHeight,
        Characteristic::SpiralLoopHeightNondimensional,
        Characteristic::SpiralNeutralRudderAngle,
        Characteristic::ReverseSpiralNeutralRudderAngle,
        Characteristic::PulloutStarboardSteadyYawRate,
        Characteristic::PulloutStarboardResidualYawRate,
        Characteristic::PulloutPortSteadyYawRate,
        Characteristic::PulloutPortResidualYawRate,
        Characteristic::AdvanceMargin,
        Characteristic::TacticalDiameterMargin,
        Characteristic::InitialTurningReachMargin,
        Characteristic::Zigzag10FirstOvershootMargin,
        Characteristic::Zigzag10SecondOvershootMargin,
        Characteristic::Zigzag20FirstOvershootMargin,
        Characteristic::StoppingTrackReachMargin,
    ];

    pub fn entry(self) -> Entry {
        use Characteristic as C;
        match self {
            C::TimeToFirstExecute => entry("T_a_s", "time to first execute", "T_a", "s"),
            C::FirstExecuteToCheck => entry("T_b1_s", "first execute to first check", "T_b1", "s"),
            C::CheckToZeroHeading => entry("T_c_s", "first check to zero heading", "T_c", "s"),
            C::ReachTime => entry("T_r_s", "reach time", "T_r", "s"),
            C::SecondExecuteToCheck => {
                entry("T_b2_s", "second execute to second check", "T_b2", "s")
            }
            C::ZigzagPeriod => entry("T_s", "zigzag period", "T", "s"),
            C::FirstOvershoot => entry("alpha_01_deg", "first overshoot", "alpha_01", "deg"),
            C::SecondOvershoot => entry("alpha_02_deg", "second overshoot", "alpha_02", "deg"),
            C::LargestLateralDeviation => {
                entry("y0_max_m", "largest lateral deviation", "y0_max", "m")
            }
            C::LargestYawRateToFirstCheck => entry(
                "r_max1_deg_s",
                "largest yaw rate to first check",
                "r_max1",
                "deg/s",
            ),
            C::LargestYawRateToSecondCheck => entry(
                "r_max2_deg_s",
                "largest yaw rate to second check",
                "r_max2",
                "deg/s",
            ),
            C::Advance => entry("advance_m", "advance", "", "m"),
            C::Transfer => entry("transfer_m", "transfer", "", "m"),
            C::MaxAdvance => entry("max_advance_m", "maximum advance", "", "m"),
            C::TacticalDiameter => entry("tactical_diameter_m", "tactical diameter", "", "m"),
            C::TimeTo90 => entry("t90_s", "time to 90 deg heading", "", "s"),
            C::TimeTo180 => entry("t180_s", "time to 180 deg heading", "", "s"),
            C::MaxTransfer => entry("max_transfer_m", "maximum transfer", "", "m"),
            C::SteadyRadius => entry("R_steady_m", "steady turning radius", "", "m"),
            C::SteadyDrift => entry("beta_steady_deg", "steady drift angle", "", "deg"),
            C::SteadyYawRate => entry("r_steady_deg_s", "steady yaw rate", "", "deg/s"),
            C::SteadySpeed => entry("U_steady_kn", "steady speed", "", "kn"),
            C::SteadySpeedRatio => entry("U_over_U0", "steady speed over approach speed", "", "-"),
            C::StopTime => entry("stop_time_s", "stop time", "", "s"),
            C::HeadReach => entry("head_reach_m", "head reach", "", "m"),
            C::LateralDeviation => entry(
                "lateral_deviation_m",
                "lateral deviation at the stop",
                "",
                "m",
            ),
            C::HeadingChange => entry(
                "heading_change_deg",
                "heading change at the stop",
                "",
                "deg",
            ),
            C::TrackReach => entry("track_reach_m", "track reach", "", "m"),
            C::HeadReachOverLength => entry(
                "head_reach_over_L",
                "stopping head reach in ship lengths",
                "",
                "L",
            ),
            C::TrackReachOverLength => entry(
                "track_reach_over_L",
                "stopping track reach in ship lengths",
                "",
                "L",
            ),
            C::InitialTurningTime => entry(
                "initial_turning_time_s",
                "initial turning: time to the heading change",
                "",
                "s",
            ),
            C::InitialTurningTrack => entry(
                "initial_turning_track_m",
                "initial turning: distance along the track",
                "",
                "m",
            ),
            C::InitialTurningTrackOverLength => entry(
                "initial_turning_reach_over_L",
                "initial turning: distance along the track in ship lengths",
                "",
                "L",
            ),
            C::InitialTurningAdvance => entry(
                "initial_turning_advance_m",
                "initial turning: advance",
                "",
                "m",
            ),
            C::SpiralLoopWidth => entry("spiral_loop_width_deg", "spiral loop width", "", "deg"),
            C::SpiralLoopHeight => entry(
                "spiral_loop_height_deg_s",
                "spiral loop height",
                "",
                "deg/s",
            ),
            C::SpiralLoopHeightNondimensional => entry(
                "spiral_loop_height_nondim",
                "spiral loop height in r' = r L / U",
                "",
                "-",
            ),
            C::SpiralNeutralRudderAngle => entry(
                "spiral_neutral_rudder_deg",
                "neutral rudder angle of the direct spiral",
                "delta_0",
                "deg",
            ),
            C::ReverseSpiralNeutralRudderAngle => entry(
                "reverse_spiral_neutral_rudder_deg",
                "neutral rudder angle of the reverse spiral",
                "",
                "deg",
            ),
            C::PulloutStarboardSteadyYawRate => entry(
                "pullout_starboard_r_steady_deg_s",
                "pull-out: steady yaw rate of the starboard turn",
                "",
                "deg/s",
            ),
            C::PulloutStarboardResidualYawRate => entry(
                "pullout_starboard_r_residual_deg_s",
                "pull-out: residual yaw rate after the starboard turn",
                "",
                "deg/s",
            ),
            C::PulloutPortSteadyYawRate => entry(
                "pullout_port_r_steady_deg_s",
                "pull-out: steady yaw rate of the port turn",
                "",
                "deg/s",
            ),
            C::PulloutPortResidualYawRate => entry(
                "pullout_port_r_residual_deg_s",
                "pull-out: residual yaw rate after the port turn",
                "",
                "deg/s",
            ),
            C::AdvanceMargin
            | C::TacticalDiameterMargin
            | C::InitialTurningReachMargin
            | C::Zigzag10FirstOvershootMargin
            | C::Zigzag10SecondOvershootMargin
            | C::Zigzag20FirstOvershootMargin
            | C::StoppingTrackReachMargin => margin_entry(self),
        }
    }

    /// The key in JSON and CSV, e.g. `tactical_diameter_m`.
    pub fn key(self) -> &'static str {
        self.entry().key
    }

    pub fn title(self) -> &'static str {
        self.entry().title
    }

    pub fn symbol(self) -> &'static str {
        self.entry().symbol
    }

    pub fn unit(self) -> &'static str {
        self.entry().unit
    }

    /// The title with the symbol, e.g. "first overshoot alpha_01", "tactical diameter".
    pub fn quantity(self) -> String {
        match self.symbol() {
            "" => self.title().to_string(),
            symbol => format!("{} {symbol}", self.title()),
        }
    }

    /// The title with the symbol and the unit, for axes and tables, e.g. "first
    /// overshoot alpha_01 (deg)" or "tactical diameter (m)".
    pub fn label(self) -> String {
        format!("{} ({})", self.quantity(), self.unit())
    }

    /// The symbol (or the title where there is none) with the unit, for a table's
    /// column head, e.g. "alpha_01 (deg)", "tactical diameter (m)".
    pub fn short_label(self) -> String {
        let Entry {
            title,
            symbol,
            unit,
            ..
        } = self.entry();
        match symbol {
            "" => format!("{title} ({unit})"),
            _ => format!("{symbol} ({unit})"),
        }
    }

    /// The characteristic with this key (exact spelling).
    pub fn from_key(key: &str) -> Option<Characteristic> {
        Characteristic::ALL.into_iter().find(|c| c.key() == key)
    }
}

impl std::fmt::Display for Characteristic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.key())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_unique_and_round_trip() {
        for c in Characteristic::ALL {
            assert_eq!(Characteristic::from_key(c.key()), Some(c));
            let same: Vec<_> = Characteristic::ALL
                .iter()
                .filter(|d| d.key() == c.key() || d.title() == c.title())
                .collect();
            assert_eq!(same.len(), 1, "{c}");
            assert!(!c.unit().is_empty(), "{c}");
        }
        assert_eq!(Characteristic::from_key("nonsense"), None);
    }

    #[test]
    fn labels_carry_the_symbol_and_unit() {
        assert_eq!(
            Characteristic::FirstOvershoot.label(),
            "first overshoot alpha_01 (deg)"
        );
        assert_eq!(
            Characteristic::TacticalDiameter.label(),
            "tactical diameter (m)"
        );
        assert_eq!(Characteristic::TimeToFirstExecute.short_label(), "T_a (s)");
        assert_eq!(Characteristic::HeadReach.short_label(), "head reach (m)");
        assert_eq!(Characteristic::SteadySpeed.key(), "U_steady_kn");
    }
}
