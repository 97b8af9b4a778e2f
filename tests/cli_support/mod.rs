//! Running the `quadrant` binary from the command-line tests, and the check that an
//! error is one line on stderr.

#![allow(dead_code, reason = "each test crate uses the part it needs")]

use std::path::Path;

use assert_cmd::Command;

/// The binary, run in `dir`.
pub fn quadrant_in(dir: &Path) -> Command {
    let mut command = Command::cargo_bin("quadrant").unwrap();
    command.current_dir(dir);
    command
}

/// The binary, run in the repository (where `ships/` and `assets/` are).
pub fn quadrant() -> Command {
    quadrant_in(Path::new(env!("CARGO_MANIFEST_DIR")))
}

/// Runs in `dir` and returns (status code, stdout, stderr).
pub fn output_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out = quadrant_in(dir).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs in the repository and returns (status code, stdout, stderr).
pub fn output(args: &[&str]) -> (i32, String, String) {
    output_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// Fails unless the command (run in `dir`, or the repository) failed with exactly one
/// line on stderr containing `needle`, and no panic; returns that line.
pub fn one_line_error(args: &[&str], dir: Option<&Path>, needle: &str) -> String {
    let (code, stdout, stderr) = match dir {
        Some(dir) => output_in(dir, args),
        None => output(args),
    };
    assert_ne!(code, 0, "{args:?} succeeded: {stdout}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert!(stderr.contains(needle), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

/// [`one_line_error`] in the repository, with nothing on stdout.
pub fn assert_one_line_error(args: &[&str], needle: &str) {
    let (_, stdout, _) = output(args);
    one_line_error(args, None, needle);
    assert!(stdout.is_empty(), "{stdout}");
}

/// Like [`one_line_error`] in `dir`, but the command is killed, and the test fails,
/// if it has not ended within `limit_s`: a check that must come before the work
/// (hours of it) shows by ending at all.
pub fn quick_one_line_error(args: &[&str], dir: &Path, limit_s: u64, needle: &str) -> String {
    let out = quadrant_in(dir)
        .args(args)
        .timeout(std::time::Duration::from_secs(limit_s))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.code().is_some_and(|c| c != 0),
        "{args:?}: not refused within {limit_s} s ({:?}): {stderr}",
        out.status
    );
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert!(stderr.contains(needle), "{args:?}: {stderr}");
    stderr
}

/// The bundled tanker's file, copied into `dir` as `name`.
pub fn tanker_copy(dir: &Path, name: &str) -> std::path::PathBuf {
    let path = dir.join(name);
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("ships/tanker.toml"),
        &path,
    )
    .unwrap();
    path
}
