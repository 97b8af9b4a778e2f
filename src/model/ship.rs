//! The assembled ship the simulation integrates: mass and inertia, wake and resistance
//! by scale, and one parameter set per force mechanism, all in SI units. It knows
//! nothing of the ship file, which the file format's `convert` turns into one.

use crate::machinery::steering_gear::SteeringGear;
use crate::machinery::turbine::Turbine;

use super::HullGeometry;
use super::cross_flow::CrossFlow;
use super::hull_lifting::HullLifting;
use super::ideal_fluid::IdealFluid;
use super::propeller::Propeller;
use super::resistance::Resistance;
use super::rudder::Rudder;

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
    /// R_T of Eq. (38) at the given scale.
    pub fn resistance(&self, scale: Scale) -> &Resistance {
        match scale {
            Scale::Model => &self.resistance_model,
            Scale::Ship => &self.resistance_ship,
        }
    }

    /// (w, w_R) of Eqs. (45) and (47) at the given scale.
    pub fn wake(&self, scale: Scale) -> (f64, f64) {
        match scale {
            Scale::Model => (self.wake_model, self.rudder_wake_model),
            Scale::Ship => (self.wake_ship, self.rudder_wake_ship),
        }
    }
}
