//! The files a command writes (CSV, PNG, SVG, GIF, the trials report), as one plan:
//! each output is checked when the command starts, before the first simulation
//! (its directory takes a new file, it is no file the command reads, no other output
//! names it), its bytes are kept until the command has made them all, and only then
//! are they written. A failed command therefore leaves every existing file as it was.
//!
//! `-` is standard output. A path naming something other than a regular file (a
//! device, a pipe, `/dev/stdout`) is written directly, never renamed over; a regular
//! file is replaced atomically (`atomic_write`), through a symbolic link to it rather
//! than over the link.

use std::fs::{File, Metadata};
use std::io::Write;
use std::path::{Path, PathBuf};

use quadrant::atomic_write::{Staged, check_creatable};

/// A planned output, to hand its bytes to [`Outputs::set`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Output(usize);

/// Where an output's bytes go.
enum Target {
    Stdout,
    /// A device or pipe, opened when planned.
    Direct(File),
    /// A regular file (or none yet) at this resolved path, replaced atomically.
    Replace(PathBuf),
}

struct Planned {
    flag: &'static str,
    shown: String,
    target: Target,
    /// The file's identity when it exists, to tell it from the others.
    meta: Option<Metadata>,
    bytes: Option<Vec<u8>>,
}

/// A file the command reads, that no output may replace.
struct Input {
    flag: &'static str,
    what: &'static str,
    path: PathBuf,
    meta: Metadata,
}

/// The command's inputs and outputs.
#[derive(Default)]
pub struct Outputs {
    inputs: Vec<Input>,
    planned: Vec<Planned>,
    /// The argument whose text goes to standard output (`--json`), if one does.
    stdout_text: Option<&'static str>,
}

impl Outputs {
    pub fn new() -> Self {
        Self::default()
    }

    /// Records a file the command reads (`--ship`, an orders file), so that no output
    /// replaces it. A file that cannot be opened is left to its reader to report.
    pub fn input(&mut self, flag: &'static str, what: &'static str, path: Option<&Path>) {
        if let Some(path) = path
            && let Ok(meta) = std::fs::metadata(path)
        {
            self.inputs.push(Input {
                flag,
                what,
                path: path.to_path_buf(),
                meta,
            });
        }
    }

    /// The command prints `flag`'s text (`--json`) on standard output, which an
    /// output named `-` may then not share.
    pub fn text_to_stdout(&mut self, flag: &'static str) -> Result<(), String> {
        if let Some(other) = self
            .planned
            .iter()
            .find(|p| matches!(p.target, Target::Stdout))
        {
            return Err(both_stdout(other.flag, flag));
        }
        self.stdout_text = Some(flag);
        Ok(())
    }

    /// Plans the output `flag` names, if given, and checks it now.
    pub fn plan(
        &mut self,
        flag: &'static str,
        path: Option<&Path>,
    ) -> Result<Option<Output>, String> {
        let Some(path) = path else {
            return Ok(None);
        };
        let shown = path.display().to_string();
        let fail = |message: String| format!("{flag} {shown}: {message}");
        let (target, meta) = if path == Path::new("-") {
            (Target::Stdout, None)
        } else {
            match std::fs::metadata(path) {
                Ok(meta) => (existing_target(path, &meta).map_err(fail)?, Some(meta)),
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                    check_creatable(path).map_err(|e| fail(format!("cannot write: {e}")))?;
                    (Target::Replace(resolved_new(path)), None)
                }
                Err(e) => return Err(fail(format!("cannot write: {e}"))),
            }
        };
        if let Some(meta) = &meta
            && let Some(input) = self.inputs.iter().find(|i| same_file(&i.meta, meta))
        {
            return Err(fail(format!(
                "is the {} this command reads ({} {}); name another file",
                input.what,
                input.flag,
                input.path.display()
            )));
        }
        if matches!(target, Target::Stdout) {
            if let Some(text) = self.stdout_text {
                return Err(both_stdout(flag, text));
            }
            if let Some(other) = self
                .planned
                .iter()
                .find(|p| matches!(p.target, Target::Stdout))
            {
                return Err(both_stdout(other.flag, flag));
            }
        }
        if let Some(other) = self
            .planned
            .iter()
            .find(|p| same_target(p, &target, meta.as_ref()))
        {
            return Err(fail(format!(
                "is also the file of {}; give each output its own file",
                other.flag
            )));
        }
        self.planned.push(Planned {
            flag,
            shown,
            target,
            meta,
            bytes: None,
        });
        Ok(Some(Output(self.planned.len() - 1)))
    }

    /// The bytes of a planned output, written at [`Outputs::commit`].
    pub fn set(&mut self, output: Output, bytes: Vec<u8>) {
        if let Some(planned) = self.planned.get_mut(output.0) {
            planned.bytes = Some(bytes);
        }
    }

    /// Writes every output given its bytes: the regular files are first staged
    /// beside their targets, so that a full disk changes none of them; then the
    /// devices, pipes and standard output are written and the staged files renamed
    /// into place. Returns `summary`, the command's text, or nothing when standard
    /// output carried a file.
    pub fn commit(self, summary: String) -> Result<String, String> {
        let mut staged = Vec::new();
        for planned in &self.planned {
            if let (Target::Replace(path), Some(bytes)) = (&planned.target, &planned.bytes) {
                let stage = Staged::new(path, bytes).map_err(|e| planned.cannot_write(&e))?;
                staged.push((planned, stage));
            }
        }
        let mut to_stdout = false;
        for planned in &self.planned {
            let Some(bytes) = &planned.bytes else {
                continue;
            };
            match &planned.target {
                Target::Stdout => {
                    to_stdout = true;
                    write_stdout(bytes).map_err(|e| planned.cannot_write(&e))?;
                }
                Target::Direct(file) => {
                    let mut file = file;
                    file.write_all(bytes)
                        .and_then(|()| file.flush())
                        .map_err(|e| planned.cannot_write(&e))?;
                }
                Target::Replace(_) => {}
            }
        }
        for (planned, stage) in staged {
            stage.commit().map_err(|e| planned.cannot_write(&e))?;
        }
        Ok(if to_stdout { String::new() } else { summary })
    }
}

impl Planned {
    fn cannot_write(&self, error: &std::io::Error) -> String {
        format!("{} {}: cannot write: {error}", self.flag, self.shown)
    }
}

fn both_stdout(first: &str, second: &str) -> String {
    format!("{first} and {second} both write to standard output; send one of them to a file")
}

/// The target of an existing `path`: standard output itself when it is the file
/// standard output already writes (`/dev/stdout` redirected to a file), a device or
/// pipe written directly, or a regular file replaced at its resolved path.
fn existing_target(path: &Path, meta: &Metadata) -> Result<Target, String> {
    if meta.is_dir() {
        return Err("is a directory; give a file name".into());
    }
    if stdout_meta().is_some_and(|out| same_file(&out, meta)) {
        return Ok(Target::Stdout);
    }
    if !meta.is_file() {
        return std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .map(Target::Direct)
            .map_err(|e| format!("cannot write: {e}"));
    }
    if meta.permissions().readonly() {
        return Err("the file is read-only".into());
    }
    let resolved = std::fs::canonicalize(path).map_err(|e| format!("cannot write: {e}"))?;
    check_creatable(&resolved).map_err(|e| format!("cannot write: {e}"))?;
    Ok(Target::Replace(resolved))
}

/// A new file's path with its directory resolved, to compare it with the others.
fn resolved_new(path: &Path) -> PathBuf {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    match (std::fs::canonicalize(parent), path.file_name()) {
        (Ok(dir), Some(name)) => dir.join(name),
        _ => path.to_path_buf(),
    }
}

fn same_target(planned: &Planned, target: &Target, meta: Option<&Metadata>) -> bool {
    match (&planned.target, target) {
        (Target::Replace(a), Target::Replace(b)) => a == b,
        _ => matches!((&planned.meta, meta), (Some(a), Some(b)) if same_file(a, b)),
    }
}

#[cfg(unix)]
fn same_file(a: &Metadata, b: &Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    a.dev() == b.dev() && a.ino() == b.ino()
}

#[cfg(not(unix))]
fn same_file(_: &Metadata, _: &Metadata) -> bool {
    false
}

/// What standard output is open on.
#[cfg(unix)]
fn stdout_meta() -> Option<Metadata> {
    use std::os::fd::AsFd;
    let fd = std::io::stdout().as_fd().try_clone_to_owned().ok()?;
    File::from(fd).metadata().ok()
}

#[cfg(not(unix))]
fn stdout_meta() -> Option<Metadata> {
    None
}

/// Writes to standard output; a reader that stopped early (`| head -1`) is no error.
fn write_stdout(bytes: &[u8]) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other,
    }
}
