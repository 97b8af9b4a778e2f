//! Maneuver specifications as the command line writes them: `zigzag:20/20`,
//! `zigzag:10/10:port`, `turning:-35`, `initial-turning:10`, `crashback:0`,
//! `spiral:25`, `reverse-spiral:0.6`, `pullout:20`, `orders:FILE`. Angles in degrees
//! at this edge.

use std::path::Path;

use super::crashback::Crashback;
use super::initial_turning::InitialTurning;
use super::orders::OrderSchedule;
use super::pullout::Pullout;
use super::reverse_spiral::ReverseSpiral;
use super::spiral::Spiral;
use super::turning::Turning;
use super::zigzag::Zigzag;

#[derive(Debug, Clone, PartialEq)]
pub enum Maneuver {
    Zigzag(Zigzag),
    Turning(Turning),
    InitialTurning(InitialTurning),
    Crashback(Crashback),
    Spiral(Spiral),
    ReverseSpiral(ReverseSpiral),
    Pullout(Pullout),
    Orders(OrderSchedule),
}

const EXPECTED: &str = "expected zigzag:DELTA/PSI[:port] (degrees, e.g. zigzag:20/20 or zigzag:10/10:port), turning:DELTA (e.g. turning:-35, negative is starboard), initial-turning:DELTA[/PSI] (e.g. initial-turning:-10), crashback:DELTA (e.g. crashback:0), spiral:DELTA_MAX (e.g. spiral:25), reverse-spiral:R'_MAX (e.g. reverse-spiral:0.6), pullout:DELTA (e.g. pullout:20) or orders:FILE";

fn angle(text: &str, what: &str, spec: &str) -> Result<f64, String> {
    let value: f64 = text.trim().parse().map_err(|_| {
        format!("invalid maneuver `{spec}`: {what} `{text}` is not a number; {EXPECTED}")
    })?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("invalid maneuver `{spec}`: {what} must be finite"))
    }
}

impl Maneuver {
    /// Parses a specification; `orders:FILE` reads the file.
    pub fn parse(spec: &str) -> Result<Self, String> {
        let (kind, argument) = spec
            .split_once(':')
            .ok_or_else(|| format!("invalid maneuver `{spec}`: {EXPECTED}"))?;
        match kind.trim().to_ascii_lowercase().as_str() {
            "zigzag" => {
                let (argument, side) = match argument.split_once(':') {
                    Some((angles, side)) => (angles, Some(side.trim().to_ascii_lowercase())),
                    None => (argument, None),
                };
                let port_first = match side.as_deref() {
                    None | Some("starboard") => false,
                    Some("port") => true,
                    Some(other) => {
                        return Err(format!(
                            "invalid maneuver `{spec}`: the first side `{other}` is neither port nor starboard; {EXPECTED}"
                        ));
                    }
                };
                let (delta, psi) = argument
                    .split_once('/')
                    .ok_or_else(|| format!("invalid maneuver `{spec}`: {EXPECTED}"))?;
                let delta_deg = angle(delta, "rudder angle", spec)?;
                let psi_deg = angle(psi, "heading switch", spec)?;
                if !(delta_deg > 0.0 && delta_deg <= 90.0) {
                    return Err(format!(
                        "invalid maneuver `{spec}`: zigzag rudder angle must be in (0, 90] deg, got {delta_deg}"
                    ));
                }
                if !(psi_deg > 0.0 && psi_deg < 180.0) {
                    return Err(format!(
                        "invalid maneuver `{spec}`: zigzag heading switch must be in (0, 180) deg, got {psi_deg}"
                    ));
                }
                Ok(Maneuver::Zigzag(Zigzag {
                    rudder_angle_rad: delta_deg.to_radians(),
                    heading_switch_rad: psi_deg.to_radians(),
                    port_first,
                }))
            }
            "initial-turning" => {
                let (delta, psi) = match argument.split_once('/') {
                    Some((delta, psi)) => (delta, Some(psi)),
                    None => (argument, None),
                };
                let rudder_angle_rad = rudder(delta, spec)?;
                let heading_change_deg = match psi {
                    Some(psi) => angle(psi, "heading change", spec)?,
                    None => rudder_angle_rad.abs().to_degrees(),
                };
                if rudder_angle_rad == 0.0
                    || !(heading_change_deg > 0.0 && heading_change_deg < 180.0)
                {
                    return Err(format!(
                        "invalid maneuver `{spec}`: initial turning needs a rudder angle other than 0 and a heading change in (0, 180) deg"
                    ));
                }
                Ok(Maneuver::InitialTurning(InitialTurning {
                    rudder_angle_rad,
                    heading_change_rad: heading_change_deg.to_radians(),
                }))
            }
            "spiral" => {
                let max = rudder(argument, spec)?.abs();
                if max < 1f64.to_radians() {
                    return Err(format!(
                        "invalid maneuver `{spec}`: the spiral's largest rudder angle must be at least 1 deg"
                    ));
                }
                Ok(Maneuver::Spiral(Spiral {
                    max_rudder_angle_rad: max,
                }))
            }
            "reverse-spiral" => {
                let max = angle(argument, "largest r'", spec)?.abs();
                if !(max > 0.0 && max <= 2.0) {
                    return Err(format!(
                        "invalid maneuver `{spec}`: the reverse spiral's largest r' = r L / U must be in (0, 2], got {max}"
                    ));
                }
                Ok(Maneuver::ReverseSpiral(ReverseSpiral {
                    max_yaw_rate_nondim: max,
                }))
            }
            "pullout" | "pull-out" => {
                let delta = rudder(argument, spec)?.abs();
                if delta == 0.0 {
                    return Err(format!(
                        "invalid maneuver `{spec}`: a pull-out starts from a turn: give a rudder angle other than 0"
                    ));
                }
                Ok(Maneuver::Pullout(Pullout {
                    rudder_angle_rad: delta,
                }))
            }
            "turning" => Ok(Maneuver::Turning(Turning {
                rudder_angle_rad: rudder(argument, spec)?,
            })),
            "crashback" => Ok(Maneuver::Crashback(Crashback {
                rudder_angle_rad: rudder(argument, spec)?,
            })),
            "orders" => {
                let path = argument.trim();
                if path.is_empty() {
                    return Err(format!(
                        "invalid maneuver `{spec}`: orders needs a file, e.g. orders:ships/orders.toml"
                    ));
                }
                OrderSchedule::load(Path::new(path))
                    .map(Maneuver::Orders)
                    .map_err(|e| e.to_string())
            }
            _ => Err(format!(
                "invalid maneuver `{spec}`: unknown kind `{kind}`; {EXPECTED}"
            )),
        }
    }

    /// The largest rudder angle the maneuver orders.
    pub fn max_helm_rad(&self) -> f64 {
        match self {
            Maneuver::Zigzag(z) => z.rudder_angle_rad,
            Maneuver::Turning(t) => t.rudder_angle_rad.abs(),
            Maneuver::InitialTurning(t) => t.rudder_angle_rad.abs(),
            Maneuver::Crashback(c) => c.rudder_angle_rad.abs(),
            Maneuver::Spiral(s) => s.max_rudder_angle_rad,
            // The controller stays within the gear's limit by itself.
            Maneuver::ReverseSpiral(_) => 0.0,
            Maneuver::Pullout(p) => p.rudder_angle_rad,
            Maneuver::Orders(o) => o.max_helm_rad(),
        }
    }

    /// A specification that parses back to this maneuver (orders name their file).
    pub fn label(&self) -> String {
        let deg = |rad: f64| {
            let d = rad.to_degrees();
            let rounded = (d * 1e6).round() / 1e6;
            format!("{rounded}")
        };
        match self {
            Maneuver::Zigzag(z) => format!(
                "zigzag:{}/{}{}",
                deg(z.rudder_angle_rad),
                deg(z.heading_switch_rad),
                if z.port_first { ":port" } else { "" }
            ),
            Maneuver::Turning(t) => format!("turning:{}", deg(t.rudder_angle_rad)),
            Maneuver::InitialTurning(t) => format!(
                "initial-turning:{}/{}",
                deg(t.rudder_angle_rad),
                deg(t.heading_change_rad)
            ),
            Maneuver::Crashback(c) => format!("crashback:{}", deg(c.rudder_angle_rad)),
            Maneuver::Spiral(s) => format!("spiral:{}", deg(s.max_rudder_angle_rad)),
            Maneuver::ReverseSpiral(s) => format!("reverse-spiral:{}", s.max_yaw_rate_nondim),
            Maneuver::Pullout(p) => format!("pullout:{}", deg(p.rudder_angle_rad)),
            Maneuver::Orders(o) => format!("orders:{}", o.origin),
        }
    }

    /// Whether the maneuver holds orders until the ship is steady (spirals, pull-out).
    pub fn holds_steady_states(&self) -> bool {
        matches!(
            self,
            Maneuver::Spiral(_) | Maneuver::ReverseSpiral(_) | Maneuver::Pullout(_)
        )
    }
}

fn rudder(text: &str, spec: &str) -> Result<f64, String> {
    let delta_deg = angle(text, "rudder angle", spec)?;
    if delta_deg.abs() > 90.0 {
        return Err(format!(
            "invalid maneuver `{spec}`: rudder angle must be within -90..90 deg, got {delta_deg}"
        ));
    }
    Ok(delta_deg.to_radians())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_each_kind() {
        let Ok(Maneuver::Zigzag(z)) = Maneuver::parse("zigzag:20/10") else {
            panic!("zigzag did not parse");
        };
        assert!((z.rudder_angle_rad - 20f64.to_radians()).abs() < 1e-15);
        assert!((z.heading_switch_rad - 10f64.to_radians()).abs() < 1e-15);
        assert!(!z.port_first);
        let Ok(Maneuver::Zigzag(port)) = Maneuver::parse("zigzag:10/10:port") else {
            panic!("the port-first zigzag did not parse");
        };
        assert!(port.port_first);
        assert_eq!(port.first_side(), -1.0);
        assert_eq!(
            Maneuver::parse("initial-turning:-10"),
            Ok(Maneuver::InitialTurning(InitialTurning {
                rudder_angle_rad: (-10f64).to_radians(),
                heading_change_rad: 10f64.to_radians(),
            }))
        );
        assert_eq!(
            Maneuver::parse("spiral:25"),
            Ok(Maneuver::Spiral(Spiral {
                max_rudder_angle_rad: 25f64.to_radians()
            }))
        );
        assert_eq!(
            Maneuver::parse("reverse-spiral:0.6"),
            Ok(Maneuver::ReverseSpiral(ReverseSpiral {
                max_yaw_rate_nondim: 0.6
            }))
        );
        assert_eq!(
            Maneuver::parse("pullout:20"),
            Ok(Maneuver::Pullout(Pullout {
                rudder_angle_rad: 20f64.to_radians()
            }))
        );
        assert_eq!(
            Maneuver::parse("turning:-35"),
            Ok(Maneuver::Turning(Turning {
                rudder_angle_rad: (-35f64).to_radians()
            }))
        );
        assert_eq!(
            Maneuver::parse("crashback:0"),
            Ok(Maneuver::Crashback(Crashback {
                rudder_angle_rad: 0.0
            }))
        );
    }

    #[test]
    fn rejects_bad_specs_with_a_hint() {
        for bad in [
            "zigzag",
            "zigzag:20",
            "zigzag:0/10",
            "turning:abc",
            "turning:120",
            "spin:3",
            "orders:",
            "zigzag:10/10:aft",
            "initial-turning:0",
            "spiral:0.5",
            "reverse-spiral:5",
            "pullout:0",
        ] {
            let message = Maneuver::parse(bad).err().unwrap_or_default();
            assert!(message.contains(bad), "{bad}: {message}");
        }
        assert!(Maneuver::parse("crashback:nan").is_err());
    }
}
