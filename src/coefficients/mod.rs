//! The catalogue of every numeric coefficient of a [`ShipFile`]: its key in the file,
//! the paper's symbol, unit, group (as in Tables 1 and 3), the equation it enters, a
//! one-line meaning and a physically sensible slider range. Each entry reads and writes
//! its value in a ship file, for the slider panel and for sensitivity sweeps.
//!
//! Left out: the non-numeric fields (`name`, `estimated`, `propeller.count`,
//! `propeller.rotation`, `propeller.blades`, `rudder.in_slipstream`), the rudder table's
//! angles `rudder.table.delta_e_deg` (moving one can break their order) and
//! `rudder.table.C_LR0[0]` (no lift at 0 deg).

use crate::ship::file::ShipFile;

pub mod curves;
pub mod edits;
mod scalars;
use scalars::scalars;

pub use curves::Curve;

/// The paper's grouping of the coefficients, in catalogue order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Group {
    /// The approach speed of every maneuver (Sect. 3.1).
    Approach,
    /// Main dimensions, Table 1.
    Dimensions,
    /// Eqs. (18)-(20).
    IdealFluid,
    /// Eqs. (28)-(31).
    HullLifting,
    /// Eqs. (32)-(35).
    CrossFlow,
    /// Eq. (38), model and ship condition.
    Resistance,
    /// Eqs. (45) and (47).
    WakeThrustDeduction,
    /// Diameter, side force (46) and the C_T*, 10 C_Q* curves (41)-(44).
    Propeller,
    /// Rudder geometry, interaction factors and the C_LR0, C_DR0 table, Eqs. (47)-(57).
    RudderInteraction,
    /// Sect. 2.3.
    SteeringGear,
    /// Eqs. (7), (58)-(59).
    Turbine,
}

impl Group {
    /// Every group, in catalogue order.
    pub const ALL: [Group; 11] = [
        Group::Approach,
        Group::Dimensions,
        Group::IdealFluid,
        Group::HullLifting,
        Group::CrossFlow,
        Group::Resistance,
        Group::WakeThrustDeduction,
        Group::Propeller,
        Group::RudderInteraction,
        Group::SteeringGear,
        Group::Turbine,
    ];

    /// The name the command line uses, e.g. `hull_lifting` (`--groups`).
    pub fn key(self) -> &'static str {
        match self {
            Group::Approach => "approach",
            Group::Dimensions => "dimensions",
            Group::IdealFluid => "ideal_fluid",
            Group::HullLifting => "hull_lifting",
            Group::CrossFlow => "cross_flow",
            Group::Resistance => "resistance",
            Group::WakeThrustDeduction => "wake",
            Group::Propeller => "propeller",
            Group::RudderInteraction => "rudder",
            Group::SteeringGear => "steering_gear",
            Group::Turbine => "turbine",
        }
    }

    /// The group named `key` ([`Group::key`]).
    pub fn from_key(key: &str) -> Option<Group> {
        Group::ALL.into_iter().find(|g| g.key() == key.trim())
    }

    /// Heading for the slider panel, e.g. "Hull lifting".
    pub fn title(self) -> &'static str {
        match self {
            Group::Approach => "Approach",
            Group::Dimensions => "Dimensions",
            Group::IdealFluid => "Ideal fluid",
            Group::HullLifting => "Hull lifting",
            Group::CrossFlow => "Cross flow",
            Group::Resistance => "Resistance",
            Group::WakeThrustDeduction => "Wake and thrust deduction",
            Group::Propeller => "Propeller",
            Group::RudderInteraction => "Rudder and interaction",
            Group::SteeringGear => "Steering gear",
            Group::Turbine => "Turbine",
        }
    }
}

/// One numeric coefficient of a ship file.
#[derive(Debug, Clone)]
pub struct Coefficient {
    /// Dotted path in the ship file, e.g. `hull_lifting.c_prime`, `rudder.table.C_LR0[3]`.
    pub key: String,
    /// The paper's symbol, e.g. "c'", "R_Tu|u|'' (model)", "C_LR0(30°)".
    pub symbol: String,
    /// "-" for dimensionless values (bis values included).
    pub unit: &'static str,
    pub group: Group,
    /// Where it enters the model, e.g. "Eq. (30)".
    pub equation: &'static str,
    /// One sentence of physical meaning, for a tooltip.
    pub meaning: &'static str,
    /// Slider range (min < max), built from the ship given to [`catalogue`]; it
    /// contains that ship's value.
    pub range: (f64, f64),
    accessor: Accessor,
}

impl Coefficient {
    /// The value in `ship`; NaN for a table entry past the end of its table.
    pub fn get(&self, ship: &ShipFile) -> f64 {
        match self.accessor {
            Accessor::Scalar { get, .. } => get(ship),
            Accessor::Table { column, index } => {
                column.values(ship).get(index).copied().unwrap_or(f64::NAN)
            }
        }
    }

    /// Writes `value` into `ship` (unchecked: validate afterwards); a table entry past
    /// the end of its table is left alone.
    pub fn set(&self, ship: &mut ShipFile, value: f64) {
        match self.accessor {
            Accessor::Scalar { get_mut, .. } => *get_mut(ship) = value,
            Accessor::Table { column, index } => {
                if let Some(slot) = column.values_mut(ship).get_mut(index) {
                    *slot = value;
                }
            }
        }
    }
}

/// The catalogue of `ship`'s coefficients in [`Group::ALL`] order (file order within a
/// group). The table entries follow the rudder table's length, and the ranges are built
/// from `ship`'s values: build it once from the ship as loaded, not from an edited copy.
pub fn catalogue(ship: &ShipFile) -> Vec<Coefficient> {
    let lpp_m = ship.dimensions.Lpp_m;
    let mut list: Vec<Coefficient> = scalars()
        .into_iter()
        .map(|spec| {
            let value = (spec.get)(ship);
            Coefficient {
                key: spec.key.to_owned(),
                symbol: spec.symbol.to_owned(),
                unit: spec.unit,
                group: spec.group,
                equation: spec.equation,
                meaning: spec.meaning,
                range: spec.rule.range(value, lpp_m),
                accessor: Accessor::Scalar {
                    get: spec.get,
                    get_mut: spec.get_mut,
                },
            }
        })
        .collect();
    for column in [Column::Lift, Column::Drag] {
        let first = match column {
            Column::Lift => 1,
            Column::Drag => 0,
        };
        for index in first..column.values(ship).len() {
            let accessor = Accessor::Table { column, index };
            let angle = ship.rudder.table.delta_e_deg.get(index);
            let symbol = match angle {
                Some(angle) => format!("{}({angle}°)", column.name()),
                None => format!("{}[{index}]", column.name()),
            };
            let (equation, meaning) = match column {
                Column::Lift => (
                    "Eq. (55)",
                    "Rudder lift coefficient at this effective rudder angle, with no \
                     slipstream speed-up (u_p/ubar_R = 0).",
                ),
                Column::Drag => (
                    "Eq. (56)",
                    "Rudder drag coefficient at this effective rudder angle, with no \
                     slipstream speed-up (u_p/ubar_R = 0).",
                ),
            };
            let value = column.values(ship).get(index).copied().unwrap_or(f64::NAN);
            list.push(Coefficient {
                key: format!("rudder.table.{}[{index}]", column.name()),
                symbol,
                unit: "-",
                group: Group::RudderInteraction,
                equation,
                meaning,
                range: Rule::Fixed(0.0, 1.2).range(value, lpp_m),
                accessor,
            });
        }
    }
    // Stable: keeps file order within each group and puts the table after the rudder.
    list.sort_by_key(|c| c.group);
    list
}

/// The entry with this dotted key.
pub fn find<'a>(catalogue: &'a [Coefficient], key: &str) -> Option<&'a Coefficient> {
    catalogue.iter().find(|c| c.key == key)
}

#[derive(Debug, Clone, Copy)]
enum Accessor {
    Scalar {
        get: fn(&ShipFile) -> f64,
        get_mut: fn(&mut ShipFile) -> &mut f64,
    },
    Table {
        column: Column,
        index: usize,
    },
}

/// A column of the rudder table (Table 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Column {
    Lift,
    Drag,
}

impl Column {
    fn name(self) -> &'static str {
        match self {
            Column::Lift => "C_LR0",
            Column::Drag => "C_DR0",
        }
    }

    fn values(self, ship: &ShipFile) -> &[f64] {
        let table = &ship.rudder.table;
        match self {
            Column::Lift => &table.C_LR0,
            Column::Drag => &table.C_DR0,
        }
    }

    fn values_mut(self, ship: &mut ShipFile) -> &mut [f64] {
        let table = &mut ship.rudder.table;
        match self {
            Column::Lift => &mut table.C_LR0,
            Column::Drag => &mut table.C_DR0,
        }
    }
}

/// How a slider range follows from the reference value x. Every range is widened to
/// contain x, and a degenerate one (possible only for an invalid ship) becomes x +- 1.
#[derive(Debug, Clone, Copy)]
enum Rule {
    /// lo x .. hi x (sign kept): geometry, plant ratings, curve-fit coefficients.
    Scale(f64, f64),
    /// A fixed physical interval: fractions, angles, positions.
    Fixed(f64, f64),
    /// 0 .. f x with the sign of x; +- z when x = 0. Hydrodynamic coefficients.
    SignKept(f64, f64),
    /// 0 .. f |x|; 0 .. z when x = 0. Non-negative factors.
    Magnitude(f64, f64),
    /// -f |x| .. f |x|; +- z when x = 0. Coefficients whose sign may change.
    Symmetric(f64, f64),
    /// lo Lpp .. hi Lpp: longitudinal positions in metres.
    LppFraction(f64, f64),
}

impl Rule {
    fn range(self, x: f64, lpp_m: f64) -> (f64, f64) {
        let (a, b) = match self {
            Rule::Scale(lo, hi) => (lo * x, hi * x),
            Rule::Fixed(lo, hi) => (lo, hi),
            Rule::SignKept(_, z) if x == 0.0 => (-z, z),
            Rule::SignKept(f, _) => (0.0, f * x),
            Rule::Magnitude(_, z) if x == 0.0 => (0.0, z),
            Rule::Magnitude(f, _) => (0.0, f * x.abs()),
            Rule::Symmetric(_, z) if x == 0.0 => (-z, z),
            Rule::Symmetric(f, _) => (-f * x.abs(), f * x.abs()),
            Rule::LppFraction(lo, hi) => (lo * lpp_m, hi * lpp_m),
        };
        let (mut lo, mut hi) = (a.min(b), a.max(b));
        if x.is_finite() {
            lo = lo.min(x);
            hi = hi.max(x);
        }
        if lo.is_finite() && hi.is_finite() && lo < hi {
            (lo, hi)
        } else if x.is_finite() {
            (x - 1.0, x + 1.0)
        } else {
            (0.0, 1.0)
        }
    }
}

#[cfg(test)]
mod tests;
