//! `quadrant spp`: the self-propulsion point.

use serde::Serialize;

use super::{ShipArgs, to_json};
use quadrant::self_propulsion::self_propulsion_point;
use quadrant::units::{m_s_to_knots, rps_to_rpm};

#[derive(Debug, clap::Args)]
pub struct SppArgs {
    #[command(flatten)]
    ship: ShipArgs,
    /// Simulation condition: cprm, cprs or csrs.
    #[arg(long, value_parser = super::parse_condition)]
    condition: quadrant::condition::Condition,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct SppReport {
    condition: String,
    speed_kn: f64,
    n_rpm: f64,
    steam_fraction: f64,
    power_fraction: f64,
    power_fraction_of_one_turbine: f64,
    propellers: u32,
    thrust_kn: f64,
    torque_knm: f64,
}

pub fn run(args: SppArgs) -> Result<String, String> {
    let ship = args.ship.load()?;
    let speed = args.ship.approach_speed_m_s(&ship);
    let point = self_propulsion_point(&ship, args.condition, speed).map_err(|e| e.to_string())?;
    let report = SppReport {
        condition: args.condition.to_string(),
        speed_kn: m_s_to_knots(speed),
        n_rpm: rps_to_rpm(point.shaft_rate_rps),
        steam_fraction: point.steam_fraction,
        power_fraction: point.power_fraction,
        power_fraction_of_one_turbine: point.power_fraction_of_one_turbine,
        propellers: ship.propeller.count,
        thrust_kn: point.thrust_n * 1e-3,
        torque_knm: point.propeller_torque_n_m * 1e-3,
    };
    if args.json {
        return to_json(&report);
    }
    let mut out = String::new();
    out.push_str(&format!(
        "{} self-propulsion point, {} at {:.2} kn",
        ship.name, report.condition, report.speed_kn
    ));
    out.push('\n');
    out.push_str(&format!("  propeller rate   {:8.2} RPM", report.n_rpm));
    out.push('\n');
    out.push_str(&format!(
        "  steam            {:8.3} of rated",
        report.steam_fraction
    ));
    out.push('\n');
    out.push_str(&format!(
        "  power            {:8.3} of rated",
        report.power_fraction
    ));
    out.push('\n');
    if report.propellers > 1 {
        out.push_str(&format!(
            "                   {:8.3} of one turbine's rated power (the paper's count)",
            report.power_fraction_of_one_turbine
        ));
        out.push('\n');
    }
    let each = if report.propellers > 1 {
        format!(" (each of {})", report.propellers)
    } else {
        String::new()
    };
    out.push_str(&format!(
        "  thrust           {:8.1} kN{each}",
        report.thrust_kn
    ));
    out.push('\n');
    out.push_str(&format!(
        "  torque           {:8.1} kN m{each}",
        report.torque_knm
    ));
    out.push('\n');
    Ok(out)
}
