//! The trials' report as JSON: the verdicts with their values, limits and margins, the
//! spiral's loop, the pull-out's residual rates, the turning circles' heading marks and
//! the crash stop, in the paper's units.

use serde_json::{Value, json};

use crate::characteristics::pullout::PulloutSide;
use crate::characteristics::spiral::SpiralPoint;
use crate::trials::{Side, TrialsReport, Verdict};
use crate::units::{m_s_to_knots, rad_to_deg};

fn number(value: Option<f64>) -> Value {
    value.map_or(Value::Null, Value::from)
}

fn side_name(side: Option<Side>) -> Value {
    side.map_or(Value::Null, |s| Value::from(s.name()))
}

fn verdict_json(v: &Verdict) -> Value {
    let mut by_side = serde_json::Map::new();
    for (side, value) in &v.by_side {
        by_side.insert(side.name().to_string(), number(*value));
    }
    json!({
        "name": v.criterion.name(),
        "title": v.criterion.title(),
        "value": number(v.value),
        "limit": v.limit,
        "margin": number(v.margin),
        "unit": v.criterion.unit(),
        "pass": v.pass,
        "side": side_name(v.side),
        "by_side": by_side,
    })
}

fn spiral_points(points: &[SpiralPoint]) -> Value {
    points
        .iter()
        .map(|p| {
            json!({
                // The schedule's angles, without their trip through radians.
                "rudder_deg": (rad_to_deg(p.rudder_angle_rad) * 1e9).round() / 1e9,
                "r_deg_s": rad_to_deg(p.yaw_rate_rad_s),
                "r_nondim": p.yaw_rate_nondim,
                "steady": p.steady,
            })
        })
        .collect()
}

fn pullout_side(side: Option<PulloutSide>) -> Value {
    side.map_or(Value::Null, |s| {
        json!({
            "r_steady_deg_s": rad_to_deg(s.steady_yaw_rate_rad_s),
            "r_residual_deg_s": rad_to_deg(s.residual_yaw_rate_rad_s),
            "r_steady_nondim": s.steady_yaw_rate_nondim,
            "r_residual_nondim": s.residual_yaw_rate_nondim,
            "steady": s.steady,
        })
    })
}

fn turning_json(report: &TrialsReport, side: Side) -> Value {
    let t = report.turning(side);
    let marks: Vec<Value> = report
        .heading_marks(side)
        .iter()
        .map(|m| {
            json!({
                "heading_change_deg": m.heading_change_deg,
                "time_s": m.time_s,
                "speed_kn": m_s_to_knots(m.speed_m_s),
            })
        })
        .collect();
    json!({
        "advance_m": number(t.and_then(|t| t.advance_m)),
        "tactical_diameter_m": number(t.and_then(|t| t.tactical_diameter_m.map(f64::abs))),
        "marks": marks,
    })
}

/// The report as `quadrant trials --json` prints it (and the Python package gives it);
/// `speed_source` says where the approach speed came from.
pub fn report_json(report: &TrialsReport, speed_source: &str) -> Value {
    let spiral = &report.spiral;
    let pullout = &report.pullout;
    let stop = report.crash_stop();
    let mut json = json!({
        "ship": report.ship_name,
        "condition": report.condition.name(),
        "crash_stop_condition": report.crash_stop_condition.name(),
        "speed_kn": m_s_to_knots(report.speed_m_s),
        "speed_source": speed_source,
        "L_m": report.length_m,
        "L_over_V_s": report.l_over_v_s,
        "pass": report.pass(),
        "criteria": report.verdicts.iter().map(verdict_json).collect::<Vec<_>>(),
        "spiral": {
            "loop_width_deg": rad_to_deg(spiral.loop_width_rad),
            "loop_height_deg_s": rad_to_deg(spiral.loop_height_rad_s),
            "loop_height_nondim": spiral.loop_height_nondim,
            "neutral_rudder_deg": number(spiral.neutral_rudder_angle_rad.map(rad_to_deg)),
            "unsteady_steps": spiral.unsteady_steps(),
            "first_pass": spiral_points(&spiral.first_pass),
            "second_pass": spiral_points(&spiral.second_pass),
        },
        "pullout": {
            "rudder_deg": crate::trials::PULLOUT_RUDDER_DEG,
            "starboard": pullout_side(pullout.starboard),
            "port": pullout_side(pullout.port),
        },
        "turning": {
            "starboard": turning_json(report, Side::Starboard),
            "port": turning_json(report, Side::Port),
        },
        "stopping": {
            "stop_time_s": number(stop.and_then(|s| s.stop_time_s)),
            "head_reach_m": number(stop.and_then(|s| s.head_reach_m)),
            "track_reach_m": number(stop.and_then(|s| s.track_reach_m)),
        },
    });
    // Only where a trial failed, so that a complete report reads as it always has.
    if !report.failures.is_empty() {
        json["failed"] = report
            .failures
            .iter()
            .map(|(trial, error)| {
                json!({
                    "trial": trial.title(),
                    "cause": error.cause().name(),
                    "message": error.to_string(),
                })
            })
            .collect();
    }
    json
}
