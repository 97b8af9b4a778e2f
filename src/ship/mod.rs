//! The ship file: its schema ([`file`]), reading and writing ([`io`]), physical checks
//! ([`validate`]) and the one conversion into the model's SI ship ([`convert`]).

pub mod convert;
pub mod file;
pub mod io;
pub mod validate;

/// The tanker's ship file, bundled so that the program works from any directory.
pub const TANKER_TOML: &str = include_str!("../../ships/tanker.toml");

/// The container carrier's ship file (estimated coefficients, docs/container.md).
pub const CONTAINER_TOML: &str = include_str!("../../ships/container.toml");
