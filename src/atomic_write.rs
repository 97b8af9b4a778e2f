//! Crash-safe file replacement: write a temporary file next to the target,
//! flush it to disk, then rename it over the target, so readers never see a
//! truncated file.

use std::io::Write;
use std::path::Path;

use tempfile::NamedTempFile;

/// Replaces the contents of `path` with `bytes` atomically. The temporary
/// file lives in the target's directory because a rename cannot cross file
/// systems. An existing target keeps its permissions. An error says what went
/// wrong without naming the temporary file, which the user never asked for.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    Staged::new(path, bytes)?.commit()
}

/// A replacement written and synced beside its target but not yet renamed over it:
/// a command with several outputs stages them all and commits them only when every
/// one was staged, so a failure leaves each existing file as it was. Dropped
/// uncommitted, the temporary file is removed.
pub struct Staged {
    tmp: NamedTempFile,
    path: std::path::PathBuf,
}

impl Staged {
    /// Writes `bytes` to a temporary file in the directory of `path`, with the
    /// permissions of an existing target, and syncs it.
    pub fn new(path: &Path, bytes: &[u8]) -> std::io::Result<Self> {
        let dir = parent_dir(path);
        let mut tmp = NamedTempFile::new_in(dir).map_err(without_path)?;
        tmp.write_all(bytes).map_err(without_path)?;
        match std::fs::metadata(path) {
            Ok(meta) => tmp.as_file().set_permissions(meta.permissions()),
            Err(_) => set_new_file_permissions(tmp.as_file()),
        }
        .map_err(without_path)?;
        tmp.as_file().sync_all().map_err(without_path)?;
        Ok(Self {
            tmp,
            path: path.to_path_buf(),
        })
    }

    /// Renames the staged file over its target.
    pub fn commit(self) -> std::io::Result<()> {
        let dir = parent_dir(&self.path).to_path_buf();
        self.tmp
            .persist(&self.path)
            .map_err(|e| without_path(e.error))?;
        sync_dir(&dir);
        Ok(())
    }
}

/// Whether a file could be created in the directory of `path`: a temporary file is
/// made there and removed at once.
pub fn check_creatable(path: &Path) -> std::io::Result<()> {
    NamedTempFile::new_in(parent_dir(path))
        .map(drop)
        .map_err(without_path)
}

/// The error without the temporary file's path that `tempfile` appends to its
/// message ("... at path \"/dir/.tmpXXXXXX\""): the user asked for another file.
fn without_path(error: std::io::Error) -> std::io::Error {
    if error.raw_os_error().is_some() {
        return error;
    }
    let message = error.to_string();
    match message.split_once(" at path ") {
        Some((cause, _)) => std::io::Error::new(error.kind(), cause.to_string()),
        None => error,
    }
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
        let _unused = file;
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

/// Makes the rename itself durable, as far as the platform allows. By now the data
/// is synced and renamed into place, so a failure here is not reported: it would call
/// a written file unwritten, and some file systems cannot sync a directory at all.
fn sync_dir(dir: &Path) {
    #[cfg(unix)]
    if let Ok(d) = std::fs::File::open(dir) {
        d.sync_all().ok();
    }
    #[cfg(not(unix))]
    let _unused = dir;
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
    fn an_error_names_no_temporary_file() {
        let dir = match tempfile::tempdir() {
            Ok(d) => d,
            Err(e) => panic!("{e}"),
        };
        let path = dir.path().join("missing-dir").join("x.png");
        let message = match write_atomically(&path, b"data") {
            Ok(()) => panic!("wrote into a missing directory"),
            Err(e) => e.to_string(),
        };
        assert_eq!(message, "No such file or directory (os error 2)");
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
    fn a_staged_file_changes_nothing_until_committed() -> std::io::Result<()> {
        let dir = tempfile::tempdir()?;
        let path = dir.path().join("out.txt");
        std::fs::write(&path, b"old")?;
        let staged = Staged::new(&path, b"new")?;
        assert_eq!(std::fs::read(&path)?, b"old");
        drop(staged);
        assert_eq!(std::fs::read(&path)?, b"old");
        assert_eq!(
            std::fs::read_dir(dir.path())?.count(),
            1,
            "temporary file left"
        );
        Staged::new(&path, b"new")?.commit()?;
        assert_eq!(std::fs::read(&path)?, b"new");
        check_creatable(&path)?;
        assert!(check_creatable(&dir.path().join("none/x.txt")).is_err());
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
