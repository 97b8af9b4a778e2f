//! The six force mechanisms of Sect. 2.2 by name, as Eqs. (12)-(14) sum them.

use crate::model::Force3;
use crate::model::forces::ForceBreakdown;

/// One mechanism of the breakdown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mechanism {
    IdealFluid,
    HullLifting,
    CrossFlow,
    Resistance,
    Propeller,
    Rudder,
}

impl Mechanism {
    pub const ALL: [Mechanism; 6] = [
        Mechanism::IdealFluid,
        Mechanism::HullLifting,
        Mechanism::CrossFlow,
        Mechanism::Resistance,
        Mechanism::Propeller,
        Mechanism::Rudder,
    ];

    /// The subscript of Eqs. (12)-(14), as in the CSV columns (X_I_kN, ...).
    pub fn subscript(self) -> &'static str {
        match self {
            Mechanism::IdealFluid => "I",
            Mechanism::HullLifting => "HL",
            Mechanism::CrossFlow => "HC",
            Mechanism::Resistance => "RT",
            Mechanism::Propeller => "P",
            Mechanism::Rudder => "R",
        }
    }

    /// The name in legends and readouts.
    pub fn title(self) -> &'static str {
        match self {
            Mechanism::IdealFluid => "Ideal fluid",
            Mechanism::HullLifting => "Hull lifting",
            Mechanism::CrossFlow => "Cross flow",
            Mechanism::Resistance => "Resistance",
            Mechanism::Propeller => "Propeller",
            Mechanism::Rudder => "Rudder",
        }
    }

    /// Its X, Y, N in a breakdown.
    pub fn of(self, forces: &ForceBreakdown) -> Force3 {
        match self {
            Mechanism::IdealFluid => forces.ideal_fluid,
            Mechanism::HullLifting => forces.hull_lifting,
            Mechanism::CrossFlow => forces.cross_flow,
            Mechanism::Resistance => forces.resistance,
            Mechanism::Propeller => forces.propeller,
            Mechanism::Rudder => forces.rudder,
        }
    }

    /// Its place in [`Mechanism::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}
