//! Crash-safe file replacement: write a temporary file next to the target,
//! flush it to disk, then rename it over the target, so readers never see a
//! truncated file.

use std::io::Write;
use std::path::Path;

use tempfile::NamedTempFile;

/// Replaces the contents of `path` with `bytes` atomically. The temporary
/// file lives in the target's directory because a rename cannot cross file
/// systems. An existing target keeps its permissions.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = parent_dir(path);
    let mut tmp = NamedTempFile::new_in(dir)?;
    tmp.write_all(bytes)?;
    match std::fs::metadata(path) {
        Ok(meta) => tmp.as_file().set_permissions(meta.permissions())?,
        Err(_) => set_new_file_permissions(tmp.as_file())?,
    }
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    sync_dir(dir);
    Ok(())
}

/// A new file is readable by all, like one made by an editor (the temporary file
/// starts private).
fn set_new_file_permissions(file: &std::fs::File) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        file.set_permissions(std::fs::Permissions::from_mode(0o644))
    }
    #[cfg(not(unix))]
    {
        let _ = file;
        Ok(())
    }
}

/// The directory holding `path`; `.` for a bare file name.
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    }
}

/// Makes the rename itself durable. Best effort: some platforms and file
/// systems cannot sync a directory, and the data is already safely written.
fn sync_dir(dir: &Path) {
    #[cfg(unix)]
    if let Ok(d) = std::fs::File::open(dir) {
        let _ = d.sync_all();
    }
    #[cfg(not(unix))]
    let _ = dir;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parent_of_bare_name_is_current_dir() {
        assert_eq!(parent_dir(Path::new("ship.toml")), Path::new("."));
        assert_eq!(parent_dir(Path::new("ships/ship.toml")), Path::new("ships"));
        assert_eq!(parent_dir(Path::new("/ship.toml")), Path::new("/"));
    }

    #[test]
    fn writes_and_replaces() -> std::io::Result<()> {
        let dir = tempfile::tempdir()?;
        let path = dir.path().join("out.txt");
        write_atomically(&path, b"first")?;
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&path)?.permissions().mode() & 0o777;
            assert_eq!(mode, 0o644);
        }
        write_atomically(&path, b"second")?;
        assert_eq!(std::fs::read(&path)?, b"second");
        // Only the target remains: no temporary files left behind.
        assert_eq!(std::fs::read_dir(dir.path())?.count(), 1);
        Ok(())
    }

    #[test]
    fn missing_directory_is_an_error() {
        let dir = match tempfile::tempdir() {
            Ok(d) => d,
            Err(e) => panic!("tempdir: {e}"),
        };
        let path = dir.path().join("no/such/dir/out.txt");
        assert!(write_atomically(&path, b"x").is_err());
    }
}
