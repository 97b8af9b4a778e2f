//! Reading a whole input file under a size limit checked before the read: a file
//! larger than any real ship or orders file, a device or an endless stream
//! (`/dev/zero`) is refused instead of read until memory runs out.

use std::io::Read;
use std::path::Path;

/// The file at `path` as UTF-8 text, refused when it holds more than `limit_bytes`.
/// A regular file's size is checked before anything is read; anything else (a pipe,
/// a device) is read up to one byte past the limit. `what` names the file in the
/// refusal ("ship file").
pub fn read_to_string_bounded(
    path: &Path,
    limit_bytes: u64,
    what: &str,
) -> std::io::Result<String> {
    let file = std::fs::File::open(path)?;
    let meta = file.metadata()?;
    let too_large = || {
        std::io::Error::new(
            std::io::ErrorKind::FileTooLarge,
            format!(
                "larger than {}, the largest {what} Quadrant reads",
                size_text(limit_bytes)
            ),
        )
    };
    if meta.is_dir() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::IsADirectory,
            "is a directory, not a file",
        ));
    }
    if meta.is_file() && meta.len() > limit_bytes {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    file.take(limit_bytes.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit_bytes {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )
    })
}

/// "1 MiB", "4 MiB", "512 KiB", "100 bytes": a limit as `--help` states it.
pub fn size_text(bytes: u64) -> String {
    const KIB: u64 = 1 << 10;
    const MIB: u64 = 1 << 20;
    if bytes >= MIB && bytes.is_multiple_of(MIB) {
        format!("{} MiB", bytes / MIB)
    } else if bytes >= KIB && bytes.is_multiple_of(KIB) {
        format!("{} KiB", bytes / KIB)
    } else {
        format!("{bytes} bytes")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_read_as_stated() {
        assert_eq!(size_text(1 << 20), "1 MiB");
        assert_eq!(size_text(4 << 20), "4 MiB");
        assert_eq!(size_text(512 << 10), "512 KiB");
        assert_eq!(size_text(100), "100 bytes");
    }

    #[test]
    fn a_file_over_the_limit_is_refused_unread() -> std::io::Result<()> {
        let dir = tempfile::tempdir()?;
        let path = dir.path().join("big.toml");
        std::fs::write(&path, "x".repeat(101))?;
        let message = match read_to_string_bounded(&path, 100, "test file") {
            Ok(_) => panic!("read a file over the limit"),
            Err(e) => e.to_string(),
        };
        assert_eq!(
            message,
            "larger than 100 bytes, the largest test file Quadrant reads"
        );
        std::fs::write(&path, "x".repeat(100))?;
        assert_eq!(read_to_string_bounded(&path, 100, "test file")?.len(), 100);
        Ok(())
    }

    #[cfg(unix)]
    #[test]
    fn an_endless_device_stops_at_the_limit() {
        let message = match read_to_string_bounded(Path::new("/dev/zero"), 1 << 20, "ship file") {
            Ok(_) => panic!("read /dev/zero to the end"),
            Err(e) => e.to_string(),
        };
        assert_eq!(
            message,
            "larger than 1 MiB, the largest ship file Quadrant reads"
        );
    }
}
