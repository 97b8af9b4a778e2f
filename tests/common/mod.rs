//! Shared by the integration tests: the bundled tanker.
#![allow(dead_code)]

use quadrant::model::ship::Ship;
use quadrant::ship::file::ShipFile;
use quadrant::ship::io::load_ship_file;

pub fn tanker_file() -> ShipFile {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml");
    match load_ship_file(&path) {
        Ok(file) => file,
        Err(e) => panic!("{e}"),
    }
}

pub fn tanker() -> Ship {
    Ship::from_file(&tanker_file())
}

pub fn assert_close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what}: {actual} is not within {tolerance} of {expected}"
    );
}
