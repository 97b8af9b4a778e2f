//! The coefficients that together form one physical curve: the terms of the
//! propeller's thrust and torque curves (Eqs. (41)-(44)), the rudder's lift and drag
//! tables (Table 3, Eqs. (55)-(56)) and the cross-flow drag distribution C(x)
//! (Eq. (35)). An uncertainty of such a curve is one of the curve, not of each of its
//! terms: C_T* = const + cos eps + ... nearly cancels near the self-propulsion point,
//! so terms moved independently by P % move the thrust by far more than P %, and can
//! change its sign. A Monte Carlo study scales each curve by one factor.

use super::Coefficient;

/// A curve whose terms are drawn together.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Curve {
    /// C_T*(eps), Eqs. (41), (43): every term, not the fit's switch angle.
    Thrust,
    /// 10 C_Q*(eps), Eqs. (42), (44): every term, not the fit's switch angle.
    Torque,
    /// C_LR0(delta_e), Table 3.
    RudderLift,
    /// C_DR0(delta_e), Table 3.
    RudderDrag,
    /// C(x) = a_0 + a_7 (x/l)^7 + a_8 (x/l)^8 + a_9 (x/l)^9, Eq. (35).
    CrossFlow,
}

impl Curve {
    pub const ALL: [Curve; 5] = [
        Curve::Thrust,
        Curve::Torque,
        Curve::RudderLift,
        Curve::RudderDrag,
        Curve::CrossFlow,
    ];

    /// The curve the coefficient with dotted key `key` is a term of, if any.
    pub fn of(key: &str) -> Option<Curve> {
        let term_of = |prefix: &str| {
            key.strip_prefix(prefix)
                .is_some_and(|term| term != "low_eps_limit_deg")
        };
        if term_of("propeller.CT.") {
            Some(Curve::Thrust)
        } else if term_of("propeller.CQ_times_10.") {
            Some(Curve::Torque)
        } else if key.starts_with("rudder.table.C_LR0[") {
            Some(Curve::RudderLift)
        } else if key.starts_with("rudder.table.C_DR0[") {
            Some(Curve::RudderDrag)
        } else if key.starts_with("cross_flow.") {
            Some(Curve::CrossFlow)
        } else {
            None
        }
    }

    /// A key for the curve as a whole, beside the coefficients' keys (CSV, JSON).
    pub fn key(self) -> &'static str {
        match self {
            Curve::Thrust => "propeller.CT",
            Curve::Torque => "propeller.CQ_times_10",
            Curve::RudderLift => "rudder.table.C_LR0",
            Curve::RudderDrag => "rudder.table.C_DR0",
            Curve::CrossFlow => "cross_flow.C",
        }
    }

    /// The curve's symbol, for tables and legends.
    pub fn symbol(self) -> &'static str {
        match self {
            Curve::Thrust => "C_T* curve",
            Curve::Torque => "10 C_Q* curve",
            Curve::RudderLift => "C_LR0 table",
            Curve::RudderDrag => "C_DR0 table",
            Curve::CrossFlow => "C(x) curve",
        }
    }
}

impl Coefficient {
    /// The curve this coefficient is a term of ([`Curve::of`] its key).
    pub fn curve(&self) -> Option<Curve> {
        Curve::of(&self.key)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coefficients::catalogue;

    #[test]
    fn each_curve_has_its_terms_and_nothing_else() {
        let file = crate::ship::io::bundled_tanker().unwrap_or_else(|e| panic!("{e}"));
        let list = catalogue(&file);
        let members = |curve: Curve| {
            list.iter()
                .filter(|c| c.curve() == Some(curve))
                .map(|c| c.key.as_str())
                .collect::<Vec<_>>()
        };
        assert_eq!(
            members(Curve::Thrust),
            [
                "propeller.CT.const",
                "propeller.CT.cos_eps",
                "propeller.CT.sin_eps",
                "propeller.CT.cos_abs_cos",
                "propeller.CT.sin_abs_sin"
            ]
        );
        assert_eq!(members(Curve::Torque).len(), 5);
        assert_eq!(
            members(Curve::CrossFlow),
            [
                "cross_flow.a0",
                "cross_flow.a7",
                "cross_flow.a8",
                "cross_flow.a9"
            ]
        );
        // The lift table without C_LR0(0) (not in the catalogue), the drag table whole.
        let table = file.rudder.table.C_LR0.len();
        assert_eq!(members(Curve::RudderLift).len(), table - 1);
        assert_eq!(members(Curve::RudderDrag).len(), table);
        assert_eq!(Curve::of("propeller.CT.low_eps_limit_deg"), None);
        assert_eq!(Curve::of("rudder.k_LR"), None);
    }
}
