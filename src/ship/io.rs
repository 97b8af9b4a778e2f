//! Loading and saving ship files. Loading parses and validates, so a
//! [`ShipFile`] obtained here is always usable; saving refuses invalid ships
//! and never leaves a half-written file behind.

use std::path::Path;

use crate::atomic_write::write_atomically;
use crate::bounded_read::read_to_string_bounded;
use crate::ship::file::ShipFile;
use crate::ship::validate::{Violation, validate};
use crate::toml_source::{LocatedError, line_of_key_path, one_line, parse_toml};

/// First line of every saved ship file.
const HEADER: &str =
    "# Quadrant ship file. Units are in the key names; \"bis\" marks the bis system.\n";

/// Why a ship file could not be read, parsed, validated or written. Every
/// variant displays as one line starting with the file name.
#[derive(Debug, thiserror::Error)]
pub enum ShipFileError {
    /// The file could not be read.
    #[error("{}: cannot read ship file: {source}", one_line(path))]
    Read {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// The file could not be written.
    #[error("{}: cannot write ship file: {source}", one_line(path))]
    Write {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// TOML syntax error, or a field missing, unknown or of the wrong type.
    #[error(transparent)]
    Parse(#[from] LocatedError),
    /// The values parse but break a physical rule.
    #[error("{}", render_invalid(origin, *line, violation))]
    Invalid {
        origin: String,
        line: Option<usize>,
        violation: Box<Violation>,
    },
    /// The ship could not be turned into TOML (not expected for any ShipFile).
    #[error(
        "{}: cannot serialize ship file: {}",
        one_line(origin),
        one_line(message)
    )]
    Serialize { origin: String, message: String },
}

fn render_invalid(origin: &str, line: Option<usize>, violation: &Violation) -> String {
    let origin = one_line(origin);
    let violation = violation.to_string();
    let violation = one_line(&violation);
    match line {
        Some(line) => format!("{origin}:{line}: {violation}"),
        None => format!("{origin}: {violation}"),
    }
}

/// Parses and validates ship-file text; `origin` (usually the path) prefixes
/// every error message.
pub fn parse_ship_file(text: &str, origin: &str) -> Result<ShipFile, ShipFileError> {
    let ship: ShipFile = parse_toml(text, origin)?;
    match first_violation(&ship) {
        None => Ok(ship),
        Some(violation) => Err(ShipFileError::Invalid {
            origin: origin.to_owned(),
            line: line_of_key_path(text, &violation.keys, violation.index),
            violation: Box::new(violation),
        }),
    }
}

/// The largest ship file read: the bundled ones are under 20 KiB.
pub const MAX_SHIP_FILE_BYTES: u64 = 1 << 20;

/// Reads, parses and validates the ship file at `path`, refused unread above
/// [`MAX_SHIP_FILE_BYTES`].
pub fn load_ship_file(path: &Path) -> Result<ShipFile, ShipFileError> {
    let origin = path.display().to_string();
    let text =
        read_to_string_bounded(path, MAX_SHIP_FILE_BYTES, "ship file").map_err(|source| {
            ShipFileError::Read {
                path: origin.clone(),
                source,
            }
        })?;
    parse_ship_file(&text, &origin)
}

/// Renders a ship as TOML that [`parse_ship_file`] reads back to an identical
/// value (floats bit for bit).
pub fn ship_file_to_toml(ship: &ShipFile) -> String {
    match try_to_toml(ship) {
        Ok(text) => text,
        // Unreachable for ShipFile's plain fields; keep the output a valid,
        // self-explaining TOML document rather than panic.
        Err(message) => format!("{HEADER}# serialization failed: {}\n", one_line(&message)),
    }
}

fn try_to_toml(ship: &ShipFile) -> Result<String, String> {
    let body = toml::to_string_pretty(ship).map_err(|e| e.to_string())?;
    Ok(format!("{HEADER}\n{body}"))
}

/// Validates `ship` and writes it to `path` atomically: readers see either
/// the old file or the complete new one.
pub fn save_ship_file(ship: &ShipFile, path: &Path) -> Result<(), ShipFileError> {
    let origin = path.display().to_string();
    if let Some(violation) = first_violation(ship) {
        // No line: the text the user would fix is not this file's.
        return Err(ShipFileError::Invalid {
            origin,
            line: None,
            violation: Box::new(violation),
        });
    }
    let text = try_to_toml(ship).map_err(|message| ShipFileError::Serialize {
        origin: origin.clone(),
        message,
    })?;
    write_atomically(path, text.as_bytes()).map_err(|source| ShipFileError::Write {
        path: origin,
        source,
    })
}

/// The first broken rule, if any.
fn first_violation(ship: &ShipFile) -> Option<Violation> {
    validate(ship).err()?.into_iter().next()
}

/// How messages name the tanker file compiled into the program.
pub const BUNDLED_TANKER: &str = "ships/tanker.toml (bundled)";

/// How messages and the app's ship list name the bundled container carrier; its
/// coefficients are estimated, and the name says so.
pub const BUNDLED_CONTAINER: &str = "ships/container.toml (bundled, estimated)";

/// The ship files compiled into the program, as (name, text).
pub const BUNDLED_SHIPS: [(&str, &str); 2] = [
    (BUNDLED_TANKER, crate::ship::TANKER_TOML),
    (BUNDLED_CONTAINER, crate::ship::CONTAINER_TOML),
];

/// The bundled tanker, so that the program works from any directory.
pub fn bundled_tanker() -> Result<ShipFile, ShipFileError> {
    parse_ship_file(crate::ship::TANKER_TOML, BUNDLED_TANKER)
}

/// The bundled ship of that name (one of [`BUNDLED_SHIPS`]), if there is one.
pub fn bundled_ship(name: &str) -> Option<Result<ShipFile, ShipFileError>> {
    BUNDLED_SHIPS
        .iter()
        .find(|(bundled, _)| *bundled == name)
        .map(|(bundled, text)| parse_ship_file(text, bundled))
}
