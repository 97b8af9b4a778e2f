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

/// A scalar entry before its range is resolved against a ship.
struct Spec {
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    group: Group,
    equation: &'static str,
    meaning: &'static str,
    rule: Rule,
    get: fn(&ShipFile) -> f64,
    get_mut: fn(&mut ShipFile) -> &mut f64,
}

/// `spec!(group, field.path => "key", "symbol", "unit", "equation", rule, "meaning")`.
macro_rules! spec {
    ($group:expr, $($path:ident).+ => $key:literal, $symbol:literal, $unit:literal,
     $equation:literal, $rule:expr, $meaning:literal) => {
        Spec {
            key: $key,
            symbol: $symbol,
            unit: $unit,
            group: $group,
            equation: $equation,
            meaning: $meaning,
            rule: $rule,
            get: |s: &ShipFile| s.$($path).+,
            get_mut: |s: &mut ShipFile| &mut s.$($path).+,
        }
    };
}

/// Every scalar coefficient, in group and file order.
fn scalars() -> Vec<Spec> {
    use Group::*;
    use Rule::*;
    // Fallback half-widths for a zero reference value, by kind.
    const IDEAL: f64 = 0.1;
    const LIFT: f64 = 1.0;
    const RESIST: f64 = 0.05;
    vec![
        spec!(Approach, approach_speed_kn => "approach_speed_kn",
            "U_0", "kn", "Sect. 3.1", Fixed(0.0, 25.0),
            "Speed of the steady straight run every maneuver starts from."),
        // Table 1.
        spec!(Dimensions, dimensions.Lpp_m => "dimensions.Lpp_m",
            "L_pp", "m", "Eqs. (29)-(35)", Scale(0.5, 1.5),
            "Length between perpendiculars: the hull length L of the forces, the bis length unit."),
        spec!(Dimensions, dimensions.LWL_m => "dimensions.LWL_m",
            "L_WL", "m", "Table 1", Scale(0.5, 1.5),
            "Waterline length; listed for reference, the model does not use it."),
        spec!(Dimensions, dimensions.B_m => "dimensions.B_m",
            "B", "m", "Eqs. (4)-(6)", Scale(0.5, 1.5),
            "Beam; sets the displacement, hence mass and yaw inertia."),
        spec!(Dimensions, dimensions.T_fwd_m => "dimensions.T_fwd_m",
            "T_fwd", "m", "Eqs. (29)-(35)", Scale(0.5, 1.5),
            "Draft forward; the mean draft T scales the hull forces and the displacement."),
        spec!(Dimensions, dimensions.T_aft_m => "dimensions.T_aft_m",
            "T_aft", "m", "Eqs. (29)-(35)", Scale(0.5, 1.5),
            "Draft aft; the mean draft T scales the hull forces and the displacement."),
        spec!(Dimensions, dimensions.Cb => "dimensions.Cb",
            "C_B", "-", "Eqs. (4)-(6)", Fixed(0.4, 1.0),
            "Block coefficient: displacement volume over Lpp B T."),
        spec!(Dimensions, dimensions.LCB_m => "dimensions.LCB_m",
            "LCB", "m", "Eqs. (4)-(6)", LppFraction(-0.05, 0.05),
            "Centre of buoyancy (= centre of gravity x_G), positive forward of midship."),
        spec!(Dimensions, dimensions.kzz_m => "dimensions.kzz_m",
            "k_zz", "m", "Eq. (6)", Scale(0.5, 1.5),
            "Yaw radius of gyration: I_zz = m k_zz²."),
        // Eqs. (18)-(20), bis system.
        spec!(IdealFluid, ideal_fluid.X_ud_bis => "ideal_fluid.X_ud_bis",
            "X_ud''", "-", "Eqs. (18)-(20)", SignKept(3.0, IDEAL),
            "Surge added mass (negative); with Y_vd'' it also sets the Munk moment."),
        spec!(IdealFluid, ideal_fluid.X_vr_bis => "ideal_fluid.X_vr_bis",
            "X_vr''", "-", "Eq. (18)", SignKept(3.0, IDEAL),
            "Surge force from combined sway and yaw, v r."),
        spec!(IdealFluid, ideal_fluid.X_rr_bis => "ideal_fluid.X_rr_bis",
            "X_rr''", "-", "Eq. (18)", SignKept(3.0, IDEAL),
            "Surge force from the square of the yaw rate."),
        spec!(IdealFluid, ideal_fluid.X_vv_bis => "ideal_fluid.X_vv_bis",
            "X_vv''", "-", "Eq. (18)", SignKept(3.0, IDEAL),
            "Surge force from the square of the sway velocity."),
        spec!(IdealFluid, ideal_fluid.Y_vd_bis => "ideal_fluid.Y_vd_bis",
            "Y_vd''", "-", "Eqs. (19)-(20)", SignKept(3.0, IDEAL),
            "Sway added mass (negative); with X_ud'' it also sets the Munk moment."),
        spec!(IdealFluid, ideal_fluid.Y_rd_bis => "ideal_fluid.Y_rd_bis",
            "Y_rd''", "-", "Eq. (19)", SignKept(3.0, IDEAL),
            "Side force per unit yaw acceleration."),
        spec!(IdealFluid, ideal_fluid.N_rd_bis => "ideal_fluid.N_rd_bis",
            "N_rd''", "-", "Eq. (20)", SignKept(3.0, IDEAL),
            "Added moment of inertia in yaw (negative)."),
        spec!(IdealFluid, ideal_fluid.N_vd_bis => "ideal_fluid.N_vd_bis",
            "N_vd''", "-", "Eq. (20)", SignKept(3.0, IDEAL),
            "Yaw moment per unit sway acceleration (and from u r)."),
        // Eqs. (28)-(31).
        spec!(HullLifting, hull_lifting.c => "hull_lifting.c",
            "c", "-", "Eqs. (29)-(30)", SignKept(3.0, LIFT),
            "Lift slope of the hull for the drift part of the angle of attack."),
        spec!(HullLifting, hull_lifting.c_prime => "hull_lifting.c_prime",
            "c'", "-", "Eqs. (29)-(30)", SignKept(3.0, LIFT),
            "Lift slope of the hull for the yaw part of the angle of attack."),
        spec!(HullLifting, hull_lifting.d => "hull_lifting.d",
            "d", "-", "Eqs. (29)-(31)", SignKept(3.0, LIFT),
            "Induced-drag factor of the drift part."),
        spec!(HullLifting, hull_lifting.d_prime => "hull_lifting.d_prime",
            "d'", "-", "Eqs. (29)-(31)", SignKept(3.0, LIFT),
            "Induced-drag factor of the yaw part."),
        spec!(HullLifting, hull_lifting.e => "hull_lifting.e",
            "e", "-", "Eq. (31)", SignKept(3.0, LIFT),
            "Lifting yaw moment slope for drift."),
        spec!(HullLifting, hull_lifting.e_prime => "hull_lifting.e_prime",
            "e'", "-", "Eq. (31)", SignKept(3.0, LIFT),
            "Lifting yaw moment slope for yaw."),
        spec!(HullLifting, hull_lifting.k => "hull_lifting.k",
            "k", "-", "Eqs. (28)-(31)", Fixed(0.0, 1.0),
            "Share of the yaw-induced transverse speed at x = L/2 that counts as angle of attack."),
        // Eqs. (32)-(35).
        spec!(CrossFlow, cross_flow.a0 => "cross_flow.a0",
            "a_0", "-", "Eq. (35)", SignKept(3.0, LIFT),
            "Constant part of the local cross-flow drag coefficient C(x)."),
        spec!(CrossFlow, cross_flow.a7 => "cross_flow.a7",
            "a_7", "-", "Eq. (35)", SignKept(3.0, 5.0),
            "Odd (fore-aft asymmetric) (x/l)^7 term of C(x); couples sway and yaw."),
        spec!(CrossFlow, cross_flow.a8 => "cross_flow.a8",
            "a_8", "-", "Eq. (35)", SignKept(3.0, 5.0),
            "Even (x/l)^8 term of C(x): extra cross-flow drag towards bow and stern."),
        spec!(CrossFlow, cross_flow.a9 => "cross_flow.a9",
            "a_9", "-", "Eq. (35)", SignKept(3.0, 5.0),
            "Odd (x/l)^9 term of C(x); largely cancels the a_7 term."),
        // Eq. (38), bis system.
        spec!(Resistance, resistance.model.R_Tu_bis => "resistance.model.R_Tu_bis",
            "R_Tu'' (model)", "-", "Eq. (38)", SignKept(3.0, RESIST),
            "Linear term of the model-scale resistance polynomial."),
        spec!(Resistance, resistance.model.R_Tuabsu_bis => "resistance.model.R_Tuabsu_bis",
            "R_Tu|u|'' (model)", "-", "Eq. (38)", SignKept(3.0, RESIST),
            "Quadratic (u|u|) term of the model-scale resistance polynomial."),
        spec!(Resistance, resistance.model.R_Tuuu_bis => "resistance.model.R_Tuuu_bis",
            "R_Tuuu'' (model)", "-", "Eq. (38)", SignKept(3.0, RESIST),
            "Cubic term of the model-scale resistance polynomial."),
        spec!(Resistance, resistance.ship.R_Tu_bis => "resistance.ship.R_Tu_bis",
            "R_Tu'' (ship)", "-", "Eq. (38)", SignKept(3.0, RESIST),
            "Linear term of the full-scale resistance polynomial."),
        spec!(Resistance, resistance.ship.R_Tuabsu_bis => "resistance.ship.R_Tuabsu_bis",
            "R_Tu|u|'' (ship)", "-", "Eq. (38)", SignKept(3.0, RESIST),
            "Quadratic (u|u|) term of the full-scale resistance polynomial."),
        spec!(Resistance, resistance.ship.R_Tuuu_bis => "resistance.ship.R_Tuuu_bis",
            "R_Tuuu'' (ship)", "-", "Eq. (38)", SignKept(3.0, RESIST),
            "Cubic term of the full-scale resistance polynomial."),
        // Eqs. (45), (47).
        spec!(WakeThrustDeduction, wake.w_model => "wake.w_model",
            "w (model)", "-", "Eq. (45)", Fixed(0.0, 0.8),
            "Propeller wake fraction at model scale: u_p = (1 - w) u."),
        spec!(WakeThrustDeduction, wake.w_ship => "wake.w_ship",
            "w (ship)", "-", "Eq. (45)", Fixed(0.0, 0.8),
            "Propeller wake fraction at full scale: u_p = (1 - w) u."),
        spec!(WakeThrustDeduction, wake.w_R_model => "wake.w_R_model",
            "w_R (model)", "-", "Eq. (47)", Fixed(0.0, 0.8),
            "Rudder wake fraction at model scale: u_R = (1 - w_R) u."),
        spec!(WakeThrustDeduction, wake.w_R_ship => "wake.w_R_ship",
            "w_R (ship)", "-", "Eq. (47)", Fixed(0.0, 0.8),
            "Rudder wake fraction at full scale: u_R = (1 - w_R) u."),
        spec!(WakeThrustDeduction, wake.t => "wake.t", "t", "-", "Eq. (45)", Fixed(0.0, 0.5),
            "Thrust deduction fraction: the hull feels X_P = (1 - t) T."),
        // Table 1; Eqs. (40)-(46).
        spec!(Propeller, propeller.D_m => "propeller.D_m",
            "D", "m", "Eqs. (40)-(42)", Scale(0.5, 1.5),
            "Propeller diameter: sets the disc area and the blade speed 0.7 pi n D."),
        spec!(Propeller, propeller.P_over_D => "propeller.P_over_D",
            "P/D", "-", "Table 1", Scale(0.5, 1.5),
            "Pitch ratio; listed for reference, the C_T*, C_Q* curves carry its effect."),
        spec!(Propeller, propeller.AE_over_A0 => "propeller.AE_over_A0",
            "A_E/A_0", "-", "Table 1", Scale(0.5, 1.5),
            "Expanded blade area ratio; listed for reference, the model does not use it."),
        spec!(Propeller, propeller.Y_PT_plus => "propeller.Y_PT_plus",
            "Y_PT+", "-", "Eq. (46)", Symmetric(3.0, 0.5),
            "Propeller side force per unit thrust, ahead thrust (T >= 0)."),
        spec!(Propeller, propeller.N_PT_plus_bis => "propeller.N_PT_plus_bis",
            "N_PT+''", "-", "Eq. (46)", Symmetric(3.0, 0.2),
            "Propeller yaw moment per unit thrust and Lpp, ahead thrust (T >= 0)."),
        spec!(Propeller, propeller.Y_PT_minus => "propeller.Y_PT_minus",
            "Y_PT-", "-", "Eq. (46)", Symmetric(3.0, 0.5),
            "Propeller side force per unit thrust, astern thrust (T < 0)."),
        spec!(Propeller, propeller.N_PT_minus_bis => "propeller.N_PT_minus_bis",
            "N_PT-''", "-", "Eq. (46)", Symmetric(3.0, 0.2),
            "Propeller yaw moment per unit thrust and Lpp, astern thrust (T < 0)."),
        spec!(Propeller, propeller.CT.low_eps_limit_deg => "propeller.CT.low_eps_limit_deg",
            "ε_lim (C_T*)", "deg", "Eq. (43)", Fixed(0.0, 45.0),
            "Advance angle up to which the first-quadrant fit of C_T* replaces Eq. (43)."),
        spec!(Propeller, propeller.CT.r#const => "propeller.CT.const",
            "C_T* const", "-", "Eq. (41)", Scale(0.5, 1.5),
            "Constant term of the first-quadrant fit of the thrust coefficient."),
        spec!(Propeller, propeller.CT.cos_eps => "propeller.CT.cos_eps",
            "C_T* cos ε", "-", "Eq. (41)", Scale(0.5, 1.5),
            "cos ε term of the first-quadrant fit of the thrust coefficient."),
        spec!(Propeller, propeller.CT.sin_eps => "propeller.CT.sin_eps",
            "C_T* sin ε", "-", "Eq. (41)", Scale(0.5, 1.5),
            "sin ε term of the first-quadrant fit of the thrust coefficient."),
        spec!(Propeller, propeller.CT.cos_abs_cos => "propeller.CT.cos_abs_cos",
            "A_T", "-", "Eq. (43)", Scale(0.5, 1.5),
            "cos ε|cos ε| term of C_T* outside the first-quadrant fit."),
        spec!(Propeller, propeller.CT.sin_abs_sin => "propeller.CT.sin_abs_sin",
            "-B_T", "-", "Eq. (43)", Scale(0.5, 1.5),
            "sin ε|sin ε| term of C_T* outside the first-quadrant fit."),
        spec!(Propeller, propeller.CQ_times_10.low_eps_limit_deg =>
            "propeller.CQ_times_10.low_eps_limit_deg",
            "ε_lim (10 C_Q*)", "deg", "Eq. (44)", Fixed(0.0, 45.0),
            "Advance angle up to which the first-quadrant fit of 10 C_Q* replaces Eq. (44)."),
        spec!(Propeller, propeller.CQ_times_10.r#const => "propeller.CQ_times_10.const",
            "10 C_Q* const", "-", "Eq. (42)", Scale(0.5, 1.5),
            "Constant term of the first-quadrant fit of ten times the torque coefficient."),
        spec!(Propeller, propeller.CQ_times_10.cos_eps => "propeller.CQ_times_10.cos_eps",
            "10 C_Q* cos ε", "-", "Eq. (42)", Scale(0.5, 1.5),
            "cos ε term of the first-quadrant fit of ten times the torque coefficient."),
        spec!(Propeller, propeller.CQ_times_10.sin_eps => "propeller.CQ_times_10.sin_eps",
            "10 C_Q* sin ε", "-", "Eq. (42)", Scale(0.5, 1.5),
            "sin ε term of the first-quadrant fit of ten times the torque coefficient."),
        spec!(Propeller, propeller.CQ_times_10.cos_abs_cos => "propeller.CQ_times_10.cos_abs_cos",
            "10 A_Q", "-", "Eq. (44)", Scale(0.5, 1.5),
            "cos ε|cos ε| term of 10 C_Q* outside the first-quadrant fit."),
        spec!(Propeller, propeller.CQ_times_10.sin_abs_sin => "propeller.CQ_times_10.sin_abs_sin",
            "-10 B_Q", "-", "Eq. (44)", Scale(0.5, 1.5),
            "sin ε|sin ε| term of 10 C_Q* outside the first-quadrant fit."),
        // Table 1; Eqs. (47)-(57). The C_LR0, C_DR0 entries are added by `catalogue`.
        spec!(RudderInteraction, rudder.A_R_m2 => "rudder.A_R_m2",
            "A_R", "m²", "Eqs. (48)-(49)", Scale(0.5, 1.5),
            "Rudder area, the reference area of the rudder forces."),
        spec!(RudderInteraction, rudder.chord_m => "rudder.chord_m",
            "c_R", "m", "Eq. (54)", Scale(0.5, 1.5),
            "Rudder chord; times the slipstream diameter it bounds the area in the slipstream."),
        spec!(RudderInteraction, rudder.aspect_ratio => "rudder.aspect_ratio",
            "Λ_R", "-", "Table 1", Scale(0.5, 1.5),
            "Rudder aspect ratio; for reference, its effect is in the lift and drag table."),
        spec!(RudderInteraction, rudder.x_R_bis => "rudder.x_R_bis",
            "x_R''", "-", "Eqs. (47), (57)", Fixed(-0.7, -0.3),
            "Position of the rudder force in Lpp, positive forward of midship."),
        spec!(RudderInteraction, rudder.k_HR => "rudder.k_HR",
            "k_HR", "-", "Eq. (47)", Magnitude(2.0, 2.0),
            "Flow straightening by the hull of the transverse velocity at the rudder."),
        spec!(RudderInteraction, rudder.k_PR => "rudder.k_PR",
            "k_PR", "-", "Eq. (52)", Fixed(0.5, 1.0),
            "Slipstream acceleration reached at the rudder: 0.5 at the disc, 1 far behind."),
        spec!(RudderInteraction, rudder.k_LR => "rudder.k_LR",
            "k_LR", "-", "Eq. (55)", Magnitude(2.0, 10.0),
            "Growth of the rudder lift with the velocity ratio u_p/ubar_R."),
        spec!(RudderInteraction, rudder.k_DR => "rudder.k_DR",
            "k_DR", "-", "Eq. (56)", Magnitude(2.0, 5.0),
            "Growth of the rudder drag with the velocity ratio u_p/ubar_R."),
        spec!(RudderInteraction, rudder.k_NR => "rudder.k_NR",
            "k_NR", "-", "Eq. (57)", Fixed(0.0, 1.0),
            "Loss of the rudder yaw moment with the velocity ratio u_p/ubar_R."),
        // Sect. 2.3.
        spec!(SteeringGear, steering_gear.max_angle_deg => "steering_gear.max_angle_deg",
            "δ_max", "deg", "Sect. 2.3", Fixed(10.0, 70.0),
            "Largest rudder angle the gear can reach."),
        spec!(SteeringGear, steering_gear.max_rate_deg_s => "steering_gear.max_rate_deg_s",
            "dδ/dt max", "deg/s", "Sect. 2.3", Fixed(1.0, 5.0),
            "Fastest rate at which the gear turns the rudder."),
        spec!(SteeringGear, steering_gear.T_L_s => "steering_gear.T_L_s",
            "T_L", "s", "Sect. 2.3", Fixed(0.0, 10.0),
            "Delay between a helm order and the start of the rudder motion."),
        // Table 1; Eqs. (7), (58)-(59).
        spec!(Turbine, turbine.P_rated_kW => "turbine.P_rated_kW",
            "P_rated", "kW", "Eqs. (58)-(59)", Scale(0.5, 1.5),
            "Rated power of one shaft's turbine; with the rated rate it fixes the rated torque, the unit of Q*."),
        spec!(Turbine, turbine.n_rated_rpm => "turbine.n_rated_rpm",
            "n_rated", "rpm", "Eqs. (58)-(59)", Scale(0.5, 1.5),
            "Rated propeller rate, the unit of n*."),
        spec!(Turbine, turbine.I_EP_t_m2 => "turbine.I_EP_t_m2",
            "I_EP", "t m²", "Eq. (7)", Scale(0.5, 1.5),
            "Polar moment of inertia of one shaft's engine, shaft and propeller."),
        spec!(Turbine, turbine.a => "turbine.a", "a", "-", "Eqs. (58)-(59)", Fixed(0.0, 0.5),
            "Relative steam rate at which the stalled turbine (n* = 0) gives no torque."),
        spec!(Turbine, turbine.b => "turbine.b", "b", "-", "Eqs. (58)-(59)", Fixed(0.0, 0.5),
            "Relative steam rate at which the turbine at rated rate (n* = 1) gives no torque."),
        spec!(Turbine, turbine.A_f => "turbine.A_f", "A_f", "-", "Eq. (58)", Magnitude(2.0, 3.0),
            "Ahead torque at full steam and zero rate, relative to rated torque."),
        spec!(Turbine, turbine.B_f => "turbine.B_f", "B_f", "-", "Eq. (58)", Magnitude(2.0, 3.0),
            "Ahead torque at full steam and rated rate, relative to rated torque."),
        spec!(Turbine, turbine.A_b => "turbine.A_b", "A_b", "-", "Eq. (59)", Magnitude(2.0, 3.0),
            "Astern torque at full astern steam and zero rate, relative to rated torque."),
        spec!(Turbine, turbine.B_b => "turbine.B_b", "B_b", "-", "Eq. (59)", Magnitude(2.0, 3.0),
            "Astern torque at full astern steam and rated astern rate, relative to rated torque."),
    ]
}

#[cfg(test)]
mod tests {
    use std::collections::{BTreeMap, BTreeSet, HashSet};
    use std::path::Path;

    use super::*;
    use crate::ship::io::load_ship_file;
    use crate::ship::validate::validate;

    fn tanker() -> ShipFile {
        load_ship_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml"))
            .expect("the tanker loads")
    }

    /// Every float leaf of the serialized ship, keyed by dotted path (`key[i]` in arrays).
    fn float_leaves(ship: &ShipFile) -> BTreeMap<String, f64> {
        fn walk(value: &toml::Value, path: &str, out: &mut BTreeMap<String, f64>) {
            match value {
                toml::Value::Float(f) => {
                    out.insert(path.to_owned(), *f);
                }
                toml::Value::Table(table) => {
                    for (key, v) in table {
                        let p = if path.is_empty() {
                            key.clone()
                        } else {
                            format!("{path}.{key}")
                        };
                        walk(v, &p, out);
                    }
                }
                toml::Value::Array(items) => {
                    for (i, v) in items.iter().enumerate() {
                        walk(v, &format!("{path}[{i}]"), out);
                    }
                }
                _ => {}
            }
        }
        let value = toml::Value::try_from(ship).expect("a ship file serializes");
        let mut out = BTreeMap::new();
        walk(&value, "", &mut out);
        out
    }

    fn excluded(key: &str) -> bool {
        key.starts_with("rudder.table.delta_e_deg[") || key == "rudder.table.C_LR0[0]"
    }

    #[test]
    fn covers_every_float_leaf_but_the_documented_exclusions() {
        let ship = tanker();
        let leaves = float_leaves(&ship);
        let expected: BTreeSet<&str> = leaves
            .keys()
            .map(String::as_str)
            .filter(|k| !excluded(k))
            .collect();
        let list = catalogue(&ship);
        let keys: BTreeSet<&str> = list.iter().map(|c| c.key.as_str()).collect();
        assert_eq!(keys, expected);
        // The exclusions are really in the file: 6 angles and C_LR0[0].
        assert_eq!(leaves.len() - expected.len(), 7);
        assert_eq!(list.len(), 90);
    }

    #[test]
    fn get_returns_the_file_value() {
        let ship = tanker();
        let leaves = float_leaves(&ship);
        for c in catalogue(&ship) {
            let leaf = leaves[&c.key];
            assert_eq!(c.get(&ship).to_bits(), leaf.to_bits(), "{}", c.key);
        }
        let list = catalogue(&ship);
        let get = |key: &str| find(&list, key).map(|c| c.get(&ship));
        assert_eq!(get("hull_lifting.c_prime"), Some(0.5));
        assert_eq!(get("resistance.model.R_Tuabsu_bis"), Some(0.04034));
        assert_eq!(get("propeller.CT.cos_eps"), Some(1.02));
        assert_eq!(get("rudder.table.C_LR0[3]"), Some(0.5789));
        assert_eq!(get("rudder.table.C_DR0[0]"), Some(0.0));
        assert_eq!(get("rudder.table.C_LR0[0]"), None);
    }

    #[test]
    fn set_changes_exactly_that_leaf() {
        let ship = tanker();
        let before = float_leaves(&ship);
        for c in catalogue(&ship) {
            let old = c.get(&ship);
            let mid = 0.5 * (c.range.0 + c.range.1);
            let new = if mid == old { c.range.0 } else { mid };
            let mut edited = ship.clone();
            c.set(&mut edited, new);
            assert_eq!(c.get(&edited), new, "{}", c.key);
            let after = float_leaves(&edited);
            assert_eq!(after.len(), before.len());
            for (key, &value) in &before {
                if *key == c.key {
                    assert_eq!(after[key], new, "{key}");
                } else {
                    assert_eq!(
                        after[key].to_bits(),
                        value.to_bits(),
                        "{} moved {key}",
                        c.key
                    );
                }
            }
            // Non-float fields stay too.
            assert_eq!(edited.name, ship.name);
            assert_eq!(edited.propeller.blades, ship.propeller.blades);
            assert_eq!(edited.rudder.in_slipstream, ship.rudder.in_slipstream);
        }
    }

    #[test]
    fn ranges_contain_the_value_and_validate_at_both_ends() {
        let ship = tanker();
        for c in catalogue(&ship) {
            let (lo, hi) = c.range;
            let v = c.get(&ship);
            assert!(lo.is_finite() && hi.is_finite() && lo < hi, "{}", c.key);
            assert!(lo <= v && v <= hi, "{}: {v} outside {lo}..{hi}", c.key);
            // Strictly inside unless the value sits on a physical bound (zero).
            assert!(v == 0.0 || (lo < v && v < hi), "{}: {v} at an end", c.key);
            for end in [lo, hi] {
                let mut edited = ship.clone();
                c.set(&mut edited, end);
                assert!(
                    validate(&edited).is_ok(),
                    "{} = {end}: {:?}",
                    c.key,
                    validate(&edited)
                );
            }
        }
    }

    #[test]
    fn keys_unique_and_groups_in_order() {
        let list = catalogue(&tanker());
        let mut seen = HashSet::new();
        for c in &list {
            assert!(seen.insert(c.key.as_str()), "duplicate {}", c.key);
        }
        let rank = |g: Group| Group::ALL.iter().position(|&x| x == g);
        let ranks: Vec<usize> = list.iter().filter_map(|c| rank(c.group)).collect();
        assert_eq!(ranks.len(), list.len());
        assert!(ranks.windows(2).all(|w| w[0] <= w[1]));
        // Every group has entries, and Group::ALL is the declaration order.
        for (i, g) in Group::ALL.iter().enumerate() {
            assert!(list.iter().any(|c| c.group == *g), "{g:?} empty");
            assert_eq!(*g as usize, i);
        }
        let titles: HashSet<&str> = Group::ALL.iter().map(|g| g.title()).collect();
        assert_eq!(titles.len(), Group::ALL.len());
        assert_eq!(Group::HullLifting.title(), "Hull lifting");
    }

    #[test]
    fn entries_carry_symbol_unit_and_equation() {
        let list = catalogue(&tanker());
        for c in &list {
            assert!(!c.symbol.is_empty() && !c.meaning.is_empty(), "{}", c.key);
            assert!(
                c.equation.starts_with("Eq")
                    || c.equation.starts_with("Sect")
                    || c.equation.starts_with("Table")
            );
            assert!(
                [
                    "m", "-", "kn", "kW", "rpm", "t m²", "deg", "deg/s", "s", "m²"
                ]
                .contains(&c.unit),
                "{}: {}",
                c.key,
                c.unit
            );
        }
        let c = |key: &str| find(&list, key).expect(key);
        assert_eq!(c("hull_lifting.c_prime").symbol, "c'");
        assert_eq!(c("hull_lifting.c_prime").group, Group::HullLifting);
        assert_eq!(
            c("resistance.model.R_Tuabsu_bis").symbol,
            "R_Tu|u|'' (model)"
        );
        assert_eq!(c("rudder.table.C_LR0[2]").symbol, "C_LR0(30°)");
        assert_eq!(c("rudder.table.C_DR0[5]").equation, "Eq. (56)");
        assert_eq!(c("turbine.I_EP_t_m2").unit, "t m²");
        assert_eq!(c("approach_speed_kn").group, Group::Approach);
        assert_eq!(c("rudder.table.C_DR0[0]").group, Group::RudderInteraction);
    }

    #[test]
    fn range_rules() {
        let ship = tanker();
        let list = catalogue(&ship);
        let range = |key: &str| find(&list, key).map(|c| c.range);
        assert_eq!(range("wake.w_model"), Some((0.0, 0.8)));
        assert_eq!(range("dimensions.Cb"), Some((0.4, 1.0)));
        assert_eq!(range("dimensions.Lpp_m"), Some((145.0, 435.0)));
        assert_eq!(range("dimensions.LCB_m"), Some((-14.5, 14.5)));
        let (lo, hi) = range("ideal_fluid.Y_vd_bis").expect("Y_vd");
        assert!((lo + 2.343).abs() < 1e-12 && hi == 0.0);
        let (lo, hi) = range("propeller.Y_PT_minus").expect("Y_PT-");
        assert!((lo + 1.23).abs() < 1e-12 && (hi - 1.23).abs() < 1e-12);
        // The curve fits keep their sign.
        let (lo, hi) = range("propeller.CT.const").expect("const");
        assert!(lo < hi && hi < 0.0);
    }

    #[test]
    fn table_entries_follow_the_table_length() {
        let mut ship = tanker();
        let t = &mut ship.rudder.table;
        t.delta_e_deg.insert(5, 60.0);
        t.C_LR0.insert(5, 0.2);
        t.C_DR0.insert(5, 0.4);
        let list = catalogue(&ship);
        assert_eq!(list.len(), 92);
        let c = find(&list, "rudder.table.C_LR0[6]").expect("last lift entry");
        assert_eq!(c.symbol, "C_LR0(90°)");
        assert_eq!(c.get(&ship), 0.0329);
        // Against a shorter table, a stale entry reads NaN and writes nothing.
        let short = tanker();
        let mut copy = short.clone();
        assert!(c.get(&short).is_nan());
        c.set(&mut copy, 1.0);
        assert_eq!(copy, short);
    }

    #[test]
    fn invalid_ships_still_get_usable_ranges() {
        let mut ship = tanker();
        ship.dimensions.Lpp_m = f64::NAN;
        ship.ideal_fluid.X_ud_bis = 0.0;
        ship.rudder.k_LR = 0.0;
        ship.propeller.Y_PT_plus = 0.0;
        ship.turbine.P_rated_kW = -1.0;
        ship.rudder.table.C_DR0.clear();
        for c in catalogue(&ship) {
            let (lo, hi) = c.range;
            assert!(lo.is_finite() && hi.is_finite() && lo < hi, "{}", c.key);
        }
        let list = catalogue(&ship);
        let range = |key: &str| find(&list, key).map(|c| c.range);
        assert_eq!(range("ideal_fluid.X_ud_bis"), Some((-0.1, 0.1)));
        assert_eq!(range("rudder.k_LR"), Some((0.0, 10.0)));
        assert_eq!(range("propeller.Y_PT_plus"), Some((-0.5, 0.5)));
        assert_eq!(range("rudder.table.C_DR0[0]"), None);
    }
}
