//! Maneuver specifications as the command line writes them: `zigzag:20/20`,
//! `turning:-35`, `crashback:0`, `orders:FILE`. Angles in degrees at this edge.

use std::path::Path;

use super::crashback::Crashback;
use super::orders::OrderSchedule;
use super::turning::Turning;
use super::zigzag::Zigzag;

#[derive(Debug, Clone, PartialEq)]
pub enum Maneuver {
    Zigzag(Zigzag),
    Turning(Turning),
    Crashback(Crashback),
    Orders(OrderSchedule),
}

const EXPECTED: &str = "expected zigzag:DELTA/PSI (degrees, e.g. zigzag:20/20), turning:DELTA (e.g. turning:-35, negative is starboard), crashback:DELTA (e.g. crashback:0) or orders:FILE";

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
            Maneuver::Crashback(c) => c.rudder_angle_rad.abs(),
            Maneuver::Orders(o) => o.max_helm_rad(),
        }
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
        ] {
            let message = Maneuver::parse(bad).err().unwrap_or_default();
            assert!(message.contains(bad), "{bad}: {message}");
        }
        assert!(Maneuver::parse("crashback:nan").is_err());
    }
}
