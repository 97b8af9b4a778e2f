//! A ship in SI units, built from its [`file::ShipFile`], and the derived quantities the
//! model needs (mass, yaw inertia, dimensional derivatives).

pub mod file;
pub mod io;
pub mod validate;

use crate::machinery::steering_gear::SteeringGear;
use crate::machinery::turbine::Turbine;
use crate::model::HullGeometry;
use crate::model::cross_flow::CrossFlow;
use crate::model::hull_lifting::HullLifting;
use crate::model::ideal_fluid::IdealFluid;
use crate::model::propeller::Propeller;
use crate::model::resistance::Resistance;
use crate::model::rudder::Rudder;
use crate::units::{GRAVITY_M_S2, WATER_DENSITY_KG_M3, knots_to_m_s};
use file::ShipFile;

/// The tanker's ship file, bundled so that the program works from any directory.
pub const TANKER_TOML: &str = include_str!("../../ships/tanker.toml");

/// The container carrier's ship file (estimated coefficients, docs/container.md).
pub const CONTAINER_TOML: &str = include_str!("../../ships/container.toml");

/// Which resistance and wake apply: the model's (towing tank) or the ship's
/// (extrapolated to full scale), Sect. 3.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    Model,
    Ship,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ship {
    pub name: String,
    pub estimated: bool,
    pub approach_speed_m_s: f64,
    pub hull: HullGeometry,
    /// Beam B, for drawing the ship's outline to scale.
    pub beam_m: f64,
    pub gravity_m_s2: f64,
    /// m = rho Cb Lpp B T.
    pub mass_kg: f64,
    /// I_zz = m kzz^2.
    pub yaw_inertia_kg_m2: f64,
    /// x_G = LCB, positive forward of midship.
    pub x_g_m: f64,
    pub ideal_fluid: IdealFluid,
    pub hull_lifting: HullLifting,
    pub cross_flow: CrossFlow,
    pub resistance_model: Resistance,
    pub resistance_ship: Resistance,
    pub wake_model: f64,
    pub wake_ship: f64,
    pub rudder_wake_model: f64,
    pub rudder_wake_ship: f64,
    pub thrust_deduction: f64,
    pub propeller: Propeller,
    pub rudder: Rudder,
    pub steering_gear: SteeringGear,
    pub turbine: Turbine,
}

impl Ship {
    /// The SI ship of a (validated) ship file.
    pub fn from_file(file: &ShipFile) -> Self {
        let d = &file.dimensions;
        let draft_m = 0.5 * (d.T_fwd_m + d.T_aft_m);
        let mass_kg = WATER_DENSITY_KG_M3 * d.Cb * d.Lpp_m * d.B_m * draft_m;
        Self {
            name: file.name.clone(),
            estimated: file.estimated,
            approach_speed_m_s: knots_to_m_s(file.approach_speed_kn),
            hull: HullGeometry {
                length_m: d.Lpp_m,
                draft_m,
                water_density_kg_m3: WATER_DENSITY_KG_M3,
            },
            beam_m: d.B_m,
            gravity_m_s2: GRAVITY_M_S2,
            mass_kg,
            yaw_inertia_kg_m2: mass_kg * d.kzz_m * d.kzz_m,
            x_g_m: d.LCB_m,
            ideal_fluid: IdealFluid::from_bis(&file.ideal_fluid, mass_kg, d.Lpp_m),
            hull_lifting: file.hull_lifting,
            cross_flow: CrossFlow::from(&file.cross_flow),
            resistance_model: Resistance::from(&file.resistance.model),
            resistance_ship: Resistance::from(&file.resistance.ship),
            wake_model: file.wake.w_model,
            wake_ship: file.wake.w_ship,
            rudder_wake_model: file.wake.w_R_model,
            rudder_wake_ship: file.wake.w_R_ship,
            thrust_deduction: file.wake.t,
            propeller: Propeller::from(&file.propeller),
            rudder: Rudder::from_file(&file.rudder, d.Lpp_m),
            steering_gear: SteeringGear::from(&file.steering_gear),
            turbine: Turbine::from(&file.turbine),
        }
    }

    pub fn resistance(&self, scale: Scale) -> &Resistance {
        match scale {
            Scale::Model => &self.resistance_model,
            Scale::Ship => &self.resistance_ship,
        }
    }

    /// (w, w_R) at the given scale.
    pub fn wake(&self, scale: Scale) -> (f64, f64) {
        match scale {
            Scale::Model => (self.wake_model, self.rudder_wake_model),
            Scale::Ship => (self.wake_ship, self.rudder_wake_ship),
        }
    }
}
