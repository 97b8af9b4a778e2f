//! The checks of the ship file's `[telegraph]` table: a ramp time >= 0, ahead notches
//! positive and astern ones negative, each side growing from dead slow to full, steam
//! fractions within rated steam (|q*| <= 1) and rates within what an orders file takes
//! (|n| <= 1000 RPM), so that a recorded session always replays.

use super::{Checker, Range};
use crate::ship::file::{ShipFile, TelegraphNotchesFile};

const MAX_RPM: f64 = 1000.0;

impl Checker {
    pub(super) fn telegraph(&mut self, ship: &ShipFile) {
        let Some(table) = &ship.telegraph else {
            return;
        };
        if let Some(ramp_s) = table.ramp_s {
            self.num(&["telegraph", "ramp_s"], ramp_s, Range::NonNegative);
        }
        if let Some(steam) = &table.steam_fraction {
            self.notches("steam_fraction", steam, 1.0, "steam fraction");
        }
        if let Some(rpm) = &table.rpm {
            self.notches("rpm", rpm, MAX_RPM, "RPM");
        }
    }

    fn notches(
        &mut self,
        table: &'static str,
        notches: &TelegraphNotchesFile,
        limit: f64,
        what: &str,
    ) {
        let entries = notches.entries();
        for (i, (key, v)) in entries.iter().enumerate() {
            let ahead = i >= 4;
            let side = if ahead { "> 0 (ahead)" } else { "< 0 (astern)" };
            let signed = if ahead { *v > 0.0 } else { *v < 0.0 };
            if !(v.is_finite() && signed && v.abs() <= limit) {
                self.push(
                    &["telegraph", table, key],
                    None,
                    format!("{v:?}"),
                    format!("value {v:?} is out of range"),
                    format!("expected a {what} {side} with magnitude at most {limit}"),
                );
                continue;
            }
            // Each side grows from dead slow (next to stop) to full.
            let inner = if ahead { i.checked_sub(1) } else { Some(i + 1) };
            if let Some(j) = inner.filter(|&j| (j >= 4) == ahead)
                && v.abs() < entries[j].1.abs()
            {
                self.push(
                    &["telegraph", table, key],
                    None,
                    format!("{v:?}"),
                    format!(
                        "value {v:?} is smaller than {} = {:?}",
                        entries[j].0, entries[j].1
                    ),
                    "expected magnitudes that grow from dead slow to full".to_owned(),
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::machinery::telegraph::Notch;
    use crate::ship::convert::telegraph as telegraph_of;
    use crate::ship::io::parse_ship_file;

    const TABLE: &str = "\n[telegraph]\nramp_s = 12.0\nrpm = { full_ahead = 90.0, half_ahead = 70.0, slow_ahead = 50.0, dead_slow_ahead = 30.0, dead_slow_astern = -30.0, slow_astern = -50.0, half_astern = -60.0, full_astern = -70.0 }\n";

    fn with_table(table: &str) -> String {
        format!("{}{table}", crate::ship::TANKER_TOML)
    }

    #[test]
    fn a_table_in_the_ship_file_sets_the_telegraph() {
        let file = parse_ship_file(&with_table(TABLE), "t.toml").map_err(|e| e.to_string());
        let Ok(file) = file else {
            panic!("{file:?}");
        };
        let telegraph = telegraph_of(&file);
        assert_eq!(telegraph.ramp_s, 12.0);
        assert!((telegraph.shaft_rate_rps(Notch::HalfAstern) + 1.0).abs() < 1e-12);
        assert_eq!(telegraph.shaft_rate_rps(Notch::Stop), 0.0);
        // The steam fractions keep their defaults.
        assert_eq!(telegraph.steam_fraction(Notch::SlowAhead), 0.25);
        // Without a table, the defaults for the tanker's 95 RPM.
        let plain = parse_ship_file(crate::ship::TANKER_TOML, "t.toml").map_err(|e| e.to_string());
        let Ok(plain) = plain else {
            panic!("{plain:?}");
        };
        let defaults = telegraph_of(&plain);
        assert!((defaults.shaft_rate_rps(Notch::FullAhead) - 95.0 / 60.0).abs() < 1e-12);
        assert_eq!(defaults.ramp_s, 27.0);
    }

    #[test]
    fn bad_values_are_named_by_file_line_and_field() {
        let lines = crate::ship::TANKER_TOML.lines().count();
        let cases = [
            (
                TABLE.replace("half_ahead = 70.0", "half_ahead = -70.0"),
                lines + 4,
                "telegraph.rpm.half_ahead",
                "> 0 (ahead)",
            ),
            (
                TABLE.replace("half_astern = -60.0", "half_astern = -40.0"),
                lines + 4,
                "telegraph.rpm.half_astern",
                "smaller than slow_astern",
            ),
            (
                TABLE.replace("ramp_s = 12.0", "ramp_s = -1.0"),
                lines + 3,
                "telegraph.ramp_s",
                ">= 0",
            ),
            (
                TABLE.replace("rpm = {", "steam_fraction = {"),
                lines + 4,
                "telegraph.steam_fraction.full_astern",
                "magnitude at most 1",
            ),
        ];
        for (table, line, field, why) in cases {
            let message = parse_ship_file(&with_table(&table), "t.toml")
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert!(message.starts_with(&format!("t.toml:{line}")), "{message}");
            assert!(message.contains(field), "{message}");
            assert!(message.contains(why), "{message}");
        }
    }
}
