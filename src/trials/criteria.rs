//! The criteria of the IMO Standards for Ship Manoeuvrability (MSC.137(76), Sect. 5.3),
//! their limits as functions of L/V, and the verdict on each (docs/trials.md).

use crate::characteristics::Characteristic;

/// The side a value was measured on, or ahead for the stopping test; both where the
/// two sides tie (a symmetric ship).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    Starboard,
    Port,
    Ahead,
    Both,
}

/// Values of two sides closer than this (relative) tie.
pub const TIE_TOLERANCE: f64 = 1e-6;

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Starboard => "starboard",
            Side::Port => "port",
            Side::Ahead => "ahead",
            Side::Both => "both",
        }
    }
}

/// One criterion of MSC.137 5.3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Criterion {
    /// 35 deg turning circle: advance (x0 at 90 deg heading change) <= 4.5 L.
    Advance,
    /// 35 deg turning circle: tactical diameter (y0 at 180 deg) <= 5 L.
    TacticalDiameter,
    /// 10 deg rudder: distance along the track by 10 deg heading change <= 2.5 L.
    InitialTurningReach,
    /// 10/10 zigzag, first overshoot: <= 10, 5 + 0.5 L/V or 20 deg.
    Zigzag10FirstOvershoot,
    /// 10/10 zigzag, second overshoot: <= 25, 17.5 + 0.75 L/V or 40 deg.
    Zigzag10SecondOvershoot,
    /// 20/20 zigzag, first overshoot: <= 25 deg.
    Zigzag20FirstOvershoot,
    /// Full astern: track reach <= 15 L.
    StoppingTrackReach,
}

/// L/V (s) below which the 10/10 zigzag's limits are fixed at their lowest.
pub const SHORT_L_OVER_V_S: f64 = 10.0;
/// L/V (s) from which they are fixed at their highest.
pub const LONG_L_OVER_V_S: f64 = 30.0;

/// The 10/10 zigzag's first-overshoot limit (deg), MSC.137 5.3.3.1.1.
pub fn zigzag10_first_overshoot_limit_deg(l_over_v_s: f64) -> f64 {
    if l_over_v_s < SHORT_L_OVER_V_S {
        10.0
    } else if l_over_v_s < LONG_L_OVER_V_S {
        5.0 + 0.5 * l_over_v_s
    } else {
        20.0
    }
}

/// The 10/10 zigzag's second-overshoot limit (deg), MSC.137 5.3.3.1.2.
pub fn zigzag10_second_overshoot_limit_deg(l_over_v_s: f64) -> f64 {
    if l_over_v_s < SHORT_L_OVER_V_S {
        25.0
    } else if l_over_v_s < LONG_L_OVER_V_S {
        17.5 + 0.75 * l_over_v_s
    } else {
        40.0
    }
}

impl Criterion {
    pub const ALL: [Criterion; 7] = [
        Criterion::Advance,
        Criterion::TacticalDiameter,
        Criterion::InitialTurningReach,
        Criterion::Zigzag10FirstOvershoot,
        Criterion::Zigzag10SecondOvershoot,
        Criterion::Zigzag20FirstOvershoot,
        Criterion::StoppingTrackReach,
    ];

    /// The name in `trials --json` and CSV.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Advance => "advance_over_L",
            Criterion::TacticalDiameter => "tactical_diameter_over_L",
            Criterion::InitialTurningReach => "initial_turning_reach_over_L",
            Criterion::Zigzag10FirstOvershoot => "zigzag10_first_overshoot_deg",
            Criterion::Zigzag10SecondOvershoot => "zigzag10_second_overshoot_deg",
            Criterion::Zigzag20FirstOvershoot => "zigzag20_first_overshoot_deg",
            Criterion::StoppingTrackReach => "stopping_track_reach_over_L",
        }
    }

    /// In words, with the test it comes from.
    pub fn title(self) -> &'static str {
        match self {
            Criterion::Advance => "advance, 35 deg turn",
            Criterion::TacticalDiameter => "tactical diameter, 35 deg turn",
            Criterion::InitialTurningReach => "initial turning, track to 10 deg heading",
            Criterion::Zigzag10FirstOvershoot => "10/10 zigzag, first overshoot",
            Criterion::Zigzag10SecondOvershoot => "10/10 zigzag, second overshoot",
            Criterion::Zigzag20FirstOvershoot => "20/20 zigzag, first overshoot",
            Criterion::StoppingTrackReach => "crash stop, track reach",
        }
    }

    /// "L" (ship lengths) or "deg".
    pub fn unit(self) -> &'static str {
        match self {
            Criterion::Zigzag10FirstOvershoot
            | Criterion::Zigzag10SecondOvershoot
            | Criterion::Zigzag20FirstOvershoot => "deg",
            _ => "L",
        }
    }

    /// The catalogue's characteristic for this criterion's margin, limit - value in
    /// [`Criterion::unit`], keyed `{name}_margin` (what a sensitivity sweep or a Monte
    /// Carlo study of the trials reports).
    pub fn margin(self) -> Characteristic {
        match self {
            Criterion::Advance => Characteristic::AdvanceMargin,
            Criterion::TacticalDiameter => Characteristic::TacticalDiameterMargin,
            Criterion::InitialTurningReach => Characteristic::InitialTurningReachMargin,
            Criterion::Zigzag10FirstOvershoot => Characteristic::Zigzag10FirstOvershootMargin,
            Criterion::Zigzag10SecondOvershoot => Characteristic::Zigzag10SecondOvershootMargin,
            Criterion::Zigzag20FirstOvershoot => Characteristic::Zigzag20FirstOvershootMargin,
            Criterion::StoppingTrackReach => Characteristic::StoppingTrackReachMargin,
        }
    }

    /// The criterion whose margin `characteristic` is.
    pub fn of_margin(characteristic: Characteristic) -> Option<Criterion> {
        Criterion::ALL
            .into_iter()
            .find(|c| c.margin() == characteristic)
    }

    /// The limit at this L/V (s). Only the 10/10 zigzag's depend on it; the standard's
    /// turning, initial-turning and stopping limits are fixed multiples of L.
    pub fn limit(self, l_over_v_s: f64) -> f64 {
        match self {
            Criterion::Advance => 4.5,
            Criterion::TacticalDiameter => 5.0,
            Criterion::InitialTurningReach => 2.5,
            Criterion::Zigzag10FirstOvershoot => zigzag10_first_overshoot_limit_deg(l_over_v_s),
            Criterion::Zigzag10SecondOvershoot => zigzag10_second_overshoot_limit_deg(l_over_v_s),
            Criterion::Zigzag20FirstOvershoot => 25.0,
            Criterion::StoppingTrackReach => 15.0,
        }
    }
}

/// A criterion judged on the values of every side it was tested on.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    pub criterion: Criterion,
    /// The worst side's value; None if a run never reached the quantity.
    pub value: Option<f64>,
    pub limit: f64,
    /// limit - value: positive when it passes.
    pub margin: Option<f64>,
    pub pass: bool,
    /// The side whose value decided it.
    pub side: Option<Side>,
    /// Each side's value.
    pub by_side: Vec<(Side, Option<f64>)>,
}

impl Verdict {
    /// Judges the sides' values: the criterion holds when it holds on every side, so
    /// the largest value decides; a side without a value fails it.
    pub fn judge(criterion: Criterion, l_over_v_s: f64, by_side: Vec<(Side, Option<f64>)>) -> Self {
        let limit = criterion.limit(l_over_v_s);
        let missing = by_side.iter().any(|(_, v)| v.is_none());
        let worst = by_side
            .iter()
            .filter_map(|&(side, v)| v.map(|v| (side, v)))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        let value = worst.map(|(_, v)| v).filter(|_| !missing);
        let tie = by_side.len() > 1
            && worst.is_some_and(|(_, w)| {
                by_side
                    .iter()
                    .all(|(_, v)| v.is_some_and(|v| (v - w).abs() <= TIE_TOLERANCE * w.abs()))
            });
        let side = if missing {
            by_side.iter().find(|(_, v)| v.is_none()).map(|(s, _)| *s)
        } else if tie {
            Some(Side::Both)
        } else {
            worst.map(|(s, _)| s)
        };
        Self {
            criterion,
            value,
            limit,
            margin: value.map(|v| limit - v),
            pass: value.is_some_and(|v| v <= limit),
            side,
            by_side,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margins_are_keyed_by_the_criterion_name_in_its_unit() {
        let margins: Vec<Characteristic> = Criterion::ALL.iter().map(|c| c.margin()).collect();
        assert_eq!(margins, Characteristic::TRIALS_MARGINS.to_vec());
        for criterion in Criterion::ALL {
            let margin = criterion.margin();
            assert_eq!(margin.key(), format!("{}_margin", criterion.name()));
            assert_eq!(margin.unit(), criterion.unit());
            assert_eq!(Criterion::of_margin(margin), Some(criterion));
        }
        assert_eq!(Criterion::of_margin(Characteristic::Advance), None);
    }

    #[test]
    fn the_worst_side_decides_and_a_missing_value_fails() {
        let v = Verdict::judge(
            Criterion::Advance,
            20.0,
            vec![(Side::Starboard, Some(3.0)), (Side::Port, Some(3.2))],
        );
        assert_eq!(v.value, Some(3.2));
        assert_eq!(v.side, Some(Side::Port));
        assert!(v.pass);
        assert!(v.margin.is_some_and(|m| (m - 1.3).abs() < 1e-12));
        let missing = Verdict::judge(
            Criterion::Zigzag20FirstOvershoot,
            20.0,
            vec![(Side::Starboard, Some(3.0)), (Side::Port, None)],
        );
        assert!(!missing.pass);
        assert_eq!(missing.side, Some(Side::Port));
        assert_eq!(missing.value, None);
        let tie = Verdict::judge(
            Criterion::Advance,
            20.0,
            vec![(Side::Starboard, Some(3.0)), (Side::Port, Some(3.0 + 1e-9))],
        );
        assert_eq!(tie.side, Some(Side::Both));
    }
}
