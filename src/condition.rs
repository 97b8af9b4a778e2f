//! The simulation conditions of Sect. 3.1: which scale (resistance and wake) applies and
//! what the engine holds constant.

use std::fmt;
use std::str::FromStr;

use crate::model::ship::Scale;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Condition {
    /// Constant propeller rate, model resistance and wake (a free-running model test).
    Cprm,
    /// Constant propeller rate, ship resistance and wake.
    Cprs,
    /// Constant steam rate, ship resistance and wake; the shaft follows Eq. (7).
    Csrs,
}

/// What the engine holds constant through a maneuver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EngineControl {
    ConstantRate,
    ConstantSteam,
}

impl Condition {
    pub const ALL: [Condition; 3] = [Condition::Cprm, Condition::Cprs, Condition::Csrs];

    pub fn scale(self) -> Scale {
        match self {
            Condition::Cprm => Scale::Model,
            Condition::Cprs | Condition::Csrs => Scale::Ship,
        }
    }

    pub fn engine_control(self) -> EngineControl {
        match self {
            Condition::Cprm | Condition::Cprs => EngineControl::ConstantRate,
            Condition::Csrs => EngineControl::ConstantSteam,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Condition::Cprm => "CPRM",
            Condition::Cprs => "CPRS",
            Condition::Csrs => "CSRS",
        }
    }

    /// What the condition holds: the engine's control, the resistance and wake's scale.
    pub fn description(self) -> &'static str {
        match self {
            Condition::Cprm => "constant propeller rate, model resistance and wake",
            Condition::Cprs => "constant propeller rate, ship resistance and wake",
            Condition::Csrs => "constant steam rate, ship resistance and wake; Eq. (7)",
        }
    }
}

impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Condition {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, String> {
        Condition::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(text.trim()))
            .ok_or_else(|| format!("unknown condition `{text}`; valid: cprm, cprs, csrs"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_names_case_insensitively() {
        assert_eq!("csrs".parse::<Condition>(), Ok(Condition::Csrs));
        assert_eq!("CPRM".parse::<Condition>(), Ok(Condition::Cprm));
        assert!("xyz".parse::<Condition>().is_err());
        assert_eq!(Condition::Cprs.scale(), Scale::Ship);
        assert_eq!(
            Condition::Csrs.engine_control(),
            EngineControl::ConstantSteam
        );
    }

    #[test]
    fn descriptions_agree_with_the_scale_and_the_engine_control() {
        for c in Condition::ALL {
            let text = c.description();
            let scale = match c.scale() {
                Scale::Model => "model resistance",
                Scale::Ship => "ship resistance",
            };
            let engine = match c.engine_control() {
                EngineControl::ConstantRate => "constant propeller rate",
                EngineControl::ConstantSteam => "constant steam rate",
            };
            assert!(
                text.contains(scale) && text.starts_with(engine),
                "{c}: {text}"
            );
        }
    }
}
