//! Writing the program's output files so that none destroys what it does not own and none is
//! ever seen half-written.
//!
//! Every command names the files it reads and writes through one [`Files`], which tells them
//! apart by the file itself — device and inode, symbolic links followed; for a file not there
//! yet, its directory's device and inode and its name — so that no spelling (`./c1.json`,
//! `../parts/c1.json`, an absolute path), symbolic link or hard link lets an output replace an
//! input or another output, and nothing read lies inside a report directory that is replaced.
//! Every output path is checked, and its temporary twin created, before any work is done, so
//! a path that cannot be written is refused at once (exit code 2) rather than after a long
//! run. A file ([`OutputFile`]) is written under a unique temporary name beside its target,
//! synced, and renamed over it; a symbolic link is written through (its target is replaced,
//! the link stays). A report directory ([`ReportDir`]) replaces an existing directory only
//! when that holds nothing but an earlier report of this program — every file in it listed by
//! the [`REPORT_MARKER`] file every report carries, with its size and SHA-256, so that a forged
//! marker cannot make a file of the user's look like the program's — and is put in place by one atomic exchange of
//! the two directories, so `--out` holds the old or the new report at every instant.
//! Temporary files and directories are removed on every error, and on SIGINT or SIGTERM by a
//! handler that waits for a rename in progress to finish.

use std::collections::BTreeSet;
use std::ffi::OsString;
use std::fs;
use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard, Once};

use crate::error::InputError;
use anyhow::{Context, Result};

/// The file that marks a directory as a report of this program: its first line is
/// [`MARKER_HEADER`], each further line a file the report wrote: its SHA-256 (hex), its size
/// in bytes and its name, separated by single spaces.
pub const REPORT_MARKER: &str = ".sagittal-report";

/// The first line of [`REPORT_MARKER`].
pub const MARKER_HEADER: &str = "sagittal validate report";

/// The largest marker read: a report lists four files.
const MAX_MARKER_BYTES: u64 = 64 << 10;

/// The suffix of every temporary name, so that a leftover is recognisable.
const TEMP_SUFFIX: &str = ".sagittal-tmp";

/// Temporary paths not yet renamed into place, removed by the interrupt handler. The lock is
/// also held across each rename, so the handler never runs between a check and a swap.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
static HANDLER: Once = Once::new();

fn pending() -> MutexGuard<'static, Vec<PathBuf>> {
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

/// Installs, once, the SIGINT/SIGTERM handler that removes the pending temporary paths and
/// exits with 130 (the shell's code for an interrupted command).
fn install_cleanup() {
    HANDLER.call_once(|| {
        // Another handler already installed (an embedding program) leaves the cleanup to the
        // error paths; a signal would then leave a temporary name behind, never a lost file.
        let _ = ctrlc::set_handler(|| {
            let list = pending();
            for path in list.iter() {
                remove_any(path);
            }
            eprintln!(
                "error: interrupted: temporary files removed; every output not yet written is \
                 left as it was"
            );
            std::process::exit(130);
        });
    });
}

fn remove_any(path: &Path) {
    match fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() => drop(fs::remove_dir_all(path)),
        Ok(_) => drop(fs::remove_file(path)),
        Err(_) => {}
    }
}

/// A temporary path registered for removal; removed when dropped unless renamed away first.
#[derive(Debug)]
struct Pending(PathBuf);

impl Pending {
    /// Creates a temporary path with `create` and registers it, under the lock, so that a
    /// signal arriving at any moment finds it either not yet created or listed.
    fn create(create: impl FnOnce() -> io::Result<PathBuf>) -> io::Result<Pending> {
        install_cleanup();
        let mut list = pending();
        let path = create()?;
        list.push(path.clone());
        Ok(Pending(path))
    }
}

impl Drop for Pending {
    fn drop(&mut self) {
        let mut list = pending();
        list.retain(|p| p != &self.0);
        remove_any(&self.0);
    }
}

/// The directory holding `path` ("." for a bare name).
fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The path that is written for `path`: a symbolic link's final target (written through, so
/// the link stays a link), otherwise `path` itself.
fn written_through(option: &str, path: &Path) -> Result<PathBuf, InputError> {
    match fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => fs::canonicalize(path).map_err(|e| {
            InputError::new(
                option,
                path.display(),
                format!("a symbolic link to an existing path ({e})"),
            )
        }),
        _ => Ok(path.to_path_buf()),
    }
}

/// A file as the file system knows it: device and inode of what a path resolves to (symbolic
/// links followed); for a path with nothing there yet, its directory's and its name.
#[derive(Debug, Clone, PartialEq, Eq)]
enum FileId {
    Existing {
        dev: u64,
        ino: u64,
    },
    New {
        dev: u64,
        ino: u64,
        name: OsString,
    },
    /// Neither the path nor its directory can be looked at: it cannot be written, and is
    /// refused where it is made.
    Unknown,
}

#[cfg(unix)]
fn dev_ino(m: &fs::Metadata) -> (u64, u64) {
    use std::os::unix::fs::MetadataExt;
    (m.dev(), m.ino())
}

impl FileId {
    fn of(path: &Path) -> FileId {
        if let Ok(m) = fs::metadata(path) {
            let (dev, ino) = dev_ino(&m);
            return FileId::Existing { dev, ino };
        }
        // A dangling symbolic link is written through to its target's name.
        let path = fs::read_link(path)
            .map(|t| parent_of(path).join(t))
            .unwrap_or_else(|_| path.to_path_buf());
        match (fs::metadata(parent_of(&path)), path.file_name()) {
            (Ok(m), Some(name)) => {
                let (dev, ino) = dev_ino(&m);
                FileId::New {
                    dev,
                    ino,
                    name: name.to_os_string(),
                }
            }
            _ => FileId::Unknown,
        }
    }
}

/// Where a path leads, for telling whether it lies inside a directory: its canonical path if
/// it exists, else its directory's canonical path and its name.
fn resolved(path: &Path) -> PathBuf {
    if let Ok(p) = fs::canonicalize(path) {
        return p;
    }
    let dir = fs::canonicalize(parent_of(path)).unwrap_or_else(|_| parent_of(path));
    match path.file_name() {
        Some(name) => dir.join(name),
        None => path.to_path_buf(),
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Role {
    Input,
    Output,
    /// A directory replaced whole: nothing read or written may lie inside it.
    Directory,
}

#[derive(Debug)]
struct Entry {
    option: String,
    shown: PathBuf,
    id: FileId,
    resolved: PathBuf,
    role: Role,
}

/// The files one command reads and writes. Each is registered before any work — inputs
/// first — and refused when it names a file registered before in a way that would destroy
/// it: an output that is an input or another output, or a path inside a report directory.
/// Outputs are made only here ([`Files::output`], [`Files::report_dir`],
/// [`Files::replaceable`]), so no command can write a file the set has not checked.
#[derive(Debug, Default)]
pub struct Files {
    entries: Vec<Entry>,
}

impl Files {
    pub fn new() -> Files {
        Files::default()
    }

    fn register(&mut self, option: &str, path: &Path, role: Role) -> Result<(), InputError> {
        let entry = Entry {
            option: option.to_string(),
            shown: path.to_path_buf(),
            id: FileId::of(path),
            resolved: resolved(path),
            role,
        };
        for e in &self.entries {
            let clash = match (e.role, entry.role) {
                (Role::Input, Role::Input) => false,
                (Role::Directory, _) => entry.resolved.starts_with(&e.resolved),
                (_, Role::Directory) => e.resolved.starts_with(&entry.resolved),
                _ => e.id == entry.id && e.id != FileId::Unknown,
            };
            if clash {
                let expected = if e.role == Role::Directory || entry.role == Role::Directory {
                    format!(
                        "a path outside the report directory (it is {} {}, and the directory \
                         is replaced whole)",
                        e.option,
                        e.shown.display()
                    )
                } else {
                    format!(
                        "a file other than {} {} (both name one file)",
                        e.option,
                        e.shown.display()
                    )
                };
                return Err(InputError::new(option, path.display(), expected));
            }
        }
        self.entries.push(entry);
        Ok(())
    }

    /// A file the command reads.
    pub fn input(&mut self, option: &str, path: &Path) -> Result<(), InputError> {
        self.register(option, path, Role::Input)
    }

    /// An output file, checked and its temporary made ([`OutputFile`]).
    pub fn output(&mut self, option: &str, path: &Path) -> Result<OutputFile, InputError> {
        self.register(option, path, Role::Output)?;
        OutputFile::create(option, path)
    }

    /// [`Files::output`] for an optional path.
    pub fn output_if(
        &mut self,
        option: &str,
        path: Option<&Path>,
    ) -> Result<Option<OutputFile>, InputError> {
        path.map(|p| self.output(option, p)).transpose()
    }

    /// A report directory, checked and its temporary made ([`ReportDir`]).
    pub fn report_dir(&mut self, option: &str, path: &Path) -> Result<ReportDir, InputError> {
        // Checked first: a part inside the directory is named as such, not as a foreign file.
        self.register(option, path, Role::Directory)?;
        ReportDir::prepare(option, path)
    }

    /// A file of a set the program keeps in `dir` (the golden files): replaced only when it is
    /// missing or is one of the program's (`ours` recognises its bytes, read within `limit`),
    /// and never through a symbolic link leading out of `dir`, a FIFO or a device. Returns the
    /// output and the earlier file's bytes.
    pub fn replaceable(
        &mut self,
        option: &str,
        dir: &Path,
        path: &Path,
        limit: u64,
        ours: impl Fn(&[u8]) -> Result<(), String>,
    ) -> Result<(OutputFile, Option<Vec<u8>>), InputError> {
        let refuse = |expected: String| InputError::new(option, path.display(), expected);
        // An input named again as this output is said as such, before what the file holds.
        self.register(option, path, Role::Output)?;
        let link = fs::symlink_metadata(path)
            .map(|m| m.file_type().is_symlink())
            .unwrap_or(false);
        if link {
            let inside = fs::canonicalize(dir)
                .ok()
                .zip(fs::canonicalize(path).ok())
                .is_some_and(|(d, p)| p.starts_with(d));
            if !inside {
                return Err(refuse(format!(
                    "a file in {} (this is a symbolic link leading out of it, or to nothing)",
                    dir.display()
                )));
            }
        }
        let earlier = match fs::metadata(path) {
            Err(e) if e.kind() == io::ErrorKind::NotFound => None,
            Err(e) => return Err(refuse(format!("a readable file ({e})"))),
            Ok(_) => {
                let bytes = read_regular(option, path, limit)?;
                ours(&bytes).map_err(|why| {
                    refuse(format!(
                        "one of the program's own files or none ({why}, so it is not replaced)"
                    ))
                })?;
                Some(bytes)
            }
        };
        let output = OutputFile::create(option, path)?;
        Ok((output, earlier))
    }
}

/// Reads a regular file of at most `limit` bytes: a FIFO, device or directory is refused
/// before it is opened (reading one could block for ever or never end), and a file that
/// grows while read is cut at the limit and refused.
pub fn read_regular(option: &str, path: &Path, limit: u64) -> Result<Vec<u8>, InputError> {
    let refuse = |expected: String| InputError::new(option, path.display(), expected);
    let meta = fs::metadata(path).map_err(|e| refuse(format!("a readable file ({e})")))?;
    if !meta.is_file() {
        return Err(refuse(
            "a regular file (not a directory, FIFO or device)".into(),
        ));
    }
    let too_big = |bytes: u64| {
        refuse(format!(
            "a file of at most {limit} bytes (this one has {bytes} or more)"
        ))
    };
    if meta.len() > limit {
        return Err(too_big(meta.len()));
    }
    // Opened without blocking, so that a FIFO put in the file's place since the look above
    // cannot hold the program; what was opened is checked again.
    let file = open_nonblocking(path).map_err(|e| refuse(format!("a readable file ({e})")))?;
    match file.metadata() {
        Ok(m) if m.is_file() => {}
        _ => {
            return Err(refuse(
                "a regular file (not a directory, FIFO or device)".into(),
            ))
        }
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| refuse(format!("a readable file ({e})")))?;
    if bytes.len() as u64 > limit {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> io::Result<fs::File> {
    use std::os::unix::fs::OpenOptionsExt;
    fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> io::Result<fs::File> {
    fs::File::open(path)
}

/// An output file: checked and its temporary twin created when the command starts, written
/// and renamed over the target by [`OutputFile::write_with`] when the work is done. Dropped
/// unwritten, it leaves the target as it was and no temporary behind.
#[derive(Debug)]
pub struct OutputFile {
    option: String,
    /// The path the user gave, for messages.
    shown: PathBuf,
    /// The path replaced: the user's path, or a symbolic link's target.
    target: PathBuf,
    /// A device, FIFO or socket: written by copying into it, never replaced.
    special: bool,
    temp: Pending,
}

impl OutputFile {
    /// Checks that `path` (the value of `option`) can be written and creates its temporary
    /// twin beside it: its directory exists, it is not a directory, and the directory is
    /// writable.
    fn create(option: &str, path: &Path) -> Result<OutputFile, InputError> {
        let target = written_through(option, path)?;
        let dir = parent_of(&target);
        if !dir.is_dir() {
            return Err(InputError::new(
                option,
                path.display(),
                "a file path in an existing directory",
            ));
        }
        let meta = fs::metadata(&target).ok();
        if meta.as_ref().is_some_and(fs::Metadata::is_dir) {
            return Err(InputError::new(
                option,
                path.display(),
                "a file path (this is a directory)",
            ));
        }
        let special = meta.as_ref().is_some_and(|m| !m.is_file());
        // A device or FIFO is written into, not replaced: its temporary lives in the system's
        // temporary directory, never beside a device node.
        let temp_dir = if special { std::env::temp_dir() } else { dir };
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let temp = Pending::create(|| {
            let file = tempfile::Builder::new()
                .prefix(&format!(".{name}."))
                .suffix(TEMP_SUFFIX)
                .disable_cleanup(true)
                .tempfile_in(&temp_dir)?;
            Ok(file.keep().map_err(|e| e.error)?.1)
        })
        .map_err(|e| {
            InputError::new(
                option,
                path.display(),
                format!("a path in a writable directory ({e})"),
            )
        })?;
        Ok(OutputFile {
            option: option.to_string(),
            shown: path.to_path_buf(),
            target,
            special,
            temp,
        })
    }

    /// The path the user gave.
    pub fn path(&self) -> &Path {
        &self.shown
    }

    /// Writes the file: `write` fills the temporary path, which is then synced and renamed
    /// over the target (or, for a device or FIFO, copied into it).
    pub fn write_with(self, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
        write(&self.temp.0).with_context(|| self.context())?;
        self.commit()
    }

    /// Writes `bytes` as the file.
    pub fn write_bytes(self, bytes: &[u8]) -> Result<()> {
        self.write_with(|temp| Ok(fs::write(temp, bytes)?))
    }

    fn context(&self) -> String {
        format!("{} {}", self.option, self.shown.display())
    }

    /// Syncs the temporary file and puts it in place.
    fn commit(self) -> Result<()> {
        let context = self.context();
        fs::File::open(&self.temp.0)
            .and_then(|f| f.sync_all())
            .with_context(|| context.clone())?;
        if self.special {
            let mut into = fs::OpenOptions::new()
                .write(true)
                .open(&self.target)
                .with_context(|| context.clone())?;
            let mut from = fs::File::open(&self.temp.0).with_context(|| context.clone())?;
            io::copy(&mut from, &mut into).with_context(|| context.clone())?;
            into.flush().with_context(|| context.clone())?;
            return Ok(());
        }
        // An existing file keeps its permissions; a new one gets the usual rw-r--r--
        // (the temporary was created owner-only).
        let permissions = match fs::metadata(&self.target) {
            Ok(m) => Some(m.permissions()),
            Err(_) => default_permissions(),
        };
        if let Some(permissions) = permissions {
            fs::set_permissions(&self.temp.0, permissions).with_context(|| context.clone())?;
        }
        let _lock = pending();
        fs::rename(&self.temp.0, &self.target).with_context(|| context.clone())?;
        sync_dir(&parent_of(&self.target));
        Ok(())
    }
}

#[cfg(unix)]
fn default_permissions() -> Option<fs::Permissions> {
    use std::os::unix::fs::PermissionsExt;
    Some(fs::Permissions::from_mode(0o644))
}

/// Elsewhere the temporary's own permissions are the platform's default.
#[cfg(not(unix))]
fn default_permissions() -> Option<fs::Permissions> {
    None
}

/// Makes a rename durable: syncs the directory that holds it. Best effort: a directory that
/// cannot be opened for syncing (some file systems) has still had the rename.
fn sync_dir(dir: &Path) {
    if let Ok(d) = fs::File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Writes a set of files that belong together (the golden files): every file is written and
/// synced under its temporary name before the first is renamed, so a failure while writing
/// leaves every target as it was.
pub fn write_all(files: Vec<(OutputFile, Vec<u8>)>) -> Result<()> {
    let mut written = Vec::new();
    for (file, bytes) in files {
        let context = file.context();
        fs::write(&file.temp.0, &bytes)
            .and_then(|()| fs::File::open(&file.temp.0)?.sync_all())
            .with_context(|| context)?;
        written.push(file);
    }
    for file in written {
        file.commit()?;
    }
    Ok(())
}

/// A report directory on its way to `--out`: checked, and its temporary twin created beside
/// it, before the work; filled and swapped in by [`ReportDir::commit`].
#[derive(Debug)]
pub struct ReportDir {
    option: String,
    /// The path the user gave, for messages.
    shown: PathBuf,
    /// The directory replaced: `--out` canonical, or a symbolic link's target.
    target: PathBuf,
    temp: Pending,
}

impl ReportDir {
    /// Checks `out` and creates the temporary directory beside it. `out` may be missing (it
    /// is created), empty, or an earlier report of this program; anything else is refused,
    /// naming the path, before any work is done.
    fn prepare(option: &str, out: &Path) -> Result<ReportDir, InputError> {
        let refuse = |expected: String| InputError::new(option, out.display(), expected);
        let given = written_through(option, out)?;
        let target = if given.exists() {
            fs::canonicalize(&given).map_err(|e| refuse(format!("a readable directory ({e})")))?
        } else {
            let name = given
                .file_name()
                .ok_or_else(|| refuse("a directory path ending in a name".into()))?;
            let parent = parent_of(&given);
            if !parent.is_dir() {
                return Err(refuse(
                    "a directory path whose parent directory exists".into(),
                ));
            }
            fs::canonicalize(&parent)
                .map_err(|e| refuse(format!("a path in a readable directory ({e})")))?
                .join(name)
        };
        if target.exists() {
            if !target.is_dir() {
                return Err(refuse("a directory (this is a file)".into()));
            }
            if let Ok(cwd) = std::env::current_dir().and_then(fs::canonicalize) {
                if cwd.starts_with(&target) {
                    return Err(refuse(
                        "a directory other than the current one or one holding it (it is \
                         replaced whole)"
                            .into(),
                    ));
                }
            }
            check_owned(&target).map_err(refuse)?;
        }
        let Some(parent) = target.parent() else {
            return Err(refuse("a directory other than the root".into()));
        };
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let temp = Pending::create(|| {
            tempfile::Builder::new()
                .prefix(&format!(".{name}."))
                .suffix(TEMP_SUFFIX)
                .disable_cleanup(true)
                .tempdir_in(parent)
                .map(tempfile::TempDir::keep)
        })
        .map_err(|e| refuse(format!("a path in a writable directory ({e})")))?;
        Ok(ReportDir {
            option: option.to_string(),
            shown: out.to_path_buf(),
            target,
            temp,
        })
    }

    /// Writes `files` (name, contents) and the marker into the temporary directory, syncs
    /// them, and swaps the directory in for `--out`.
    pub fn commit(self, files: &[(&str, Vec<u8>)]) -> Result<()> {
        // The path was checked before the run: a write, sync or rename that fails now is an
        // I/O failure (a full disk, a vanished directory), not bad input — the io::Error stays
        // in the chain, which is what gives it its exit code.
        let unwritable = |e: io::Error| {
            anyhow::Error::new(e).context(format!("{} {}", self.option, self.shown.display()))
        };
        let mut marker = format!("{MARKER_HEADER}\n");
        for (name, bytes) in files {
            write_synced(&self.temp.0.join(name), bytes).map_err(unwritable)?;
            marker.push_str(&format!("{} {} {name}\n", sha256_hex(bytes), bytes.len()));
        }
        write_synced(&self.temp.0.join(REPORT_MARKER), marker.as_bytes()).map_err(unwritable)?;
        sync_dir(&self.temp.0);
        // Between the check at the start and now the directory may have been given other
        // files: checked again, under the lock, right before the swap.
        let _lock = pending();
        if self.target.exists() {
            check_owned(&self.target).map_err(|expected| {
                InputError::new(&self.option, self.shown.display(), expected)
            })?;
            exchange(&self.temp.0, &self.target).map_err(unwritable)?;
            // The temporary name now holds the earlier report; `Pending` removes it.
        } else {
            fs::rename(&self.temp.0, &self.target).map_err(unwritable)?;
        }
        if let Some(parent) = self.target.parent() {
            sync_dir(parent);
        }
        Ok(())
    }
}

fn write_synced(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// The SHA-256 of `bytes`, in lower-case hex.
fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// The SHA-256 of a file, read in pieces (a report's files are megabytes).
fn sha256_of_file(path: &Path) -> io::Result<String> {
    use sha2::{Digest, Sha256};
    let mut hasher = Sha256::new();
    let mut file = open_nonblocking(path)?;
    let mut buffer = vec![0u8; 1 << 16];
    loop {
        let n = file.read(&mut buffer)?;
        if n == 0 {
            break;
        }
        hasher.update(&buffer[..n]);
    }
    Ok(hasher
        .finalize()
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect())
}

/// Whether `dir` may be replaced: it is empty, or holds the marker and nothing but regular
/// files the marker lists, each of the listed size and SHA-256 (a file the program wrote, as
/// it wrote it). The error is the "expected" part of the refusal.
fn check_owned(dir: &Path) -> Result<(), String> {
    let unreadable = |e: io::Error| format!("a readable directory ({e})");
    let mut entries = BTreeSet::new();
    for entry in fs::read_dir(dir).map_err(unreadable)? {
        let entry = entry.map_err(unreadable)?;
        let is_file = entry.file_type().map_err(unreadable)?.is_file();
        entries.insert((entry.file_name().to_string_lossy().into_owned(), is_file));
    }
    if entries.is_empty() {
        return Ok(());
    }
    let foreign = "a new or empty directory, or an earlier sagittal report";
    let no_marker = format!("{foreign} (it has no {REPORT_MARKER} file, so it is not replaced)");
    if !entries.contains(&(REPORT_MARKER.to_string(), true)) {
        return Err(no_marker);
    }
    let marker = read_regular(REPORT_MARKER, &dir.join(REPORT_MARKER), MAX_MARKER_BYTES)
        .ok()
        .and_then(|b| String::from_utf8(b).ok())
        .ok_or(no_marker.clone())?;
    let mut lines = marker.lines();
    if lines.next() != Some(MARKER_HEADER) {
        return Err(no_marker);
    }
    // name → (hash, size)
    let mut listed = std::collections::BTreeMap::new();
    for line in lines {
        let mut fields = line.splitn(3, ' ');
        match (
            fields.next(),
            fields.next().map(str::parse::<u64>),
            fields.next(),
        ) {
            (Some(hash), Some(Ok(size)), Some(name)) if hash.len() == 64 => {
                listed.insert(name, (hash, size));
            }
            _ => {
                return Err(format!(
                    "{foreign} (its {REPORT_MARKER} lists {line:?} without a size and \
                     SHA-256, so it is not replaced)"
                ))
            }
        }
    }
    for (name, is_file) in &entries {
        if name == REPORT_MARKER {
            continue;
        }
        let not_ours = || {
            format!("{foreign} (it holds {name:?}, which no report wrote, so it is not replaced)")
        };
        let Some((hash, size)) = listed.get(name.as_str()) else {
            return Err(not_ours());
        };
        let path = dir.join(name);
        let same_size = fs::symlink_metadata(&path).is_ok_and(|m| m.len() == *size);
        if !is_file || !same_size || sha256_of_file(&path).ok().as_deref() != Some(*hash) {
            return Err(format!(
                "{foreign} (its {name:?} is not the file the report wrote, so it is not \
                 replaced)"
            ));
        }
    }
    Ok(())
}

/// Swaps two directories in one step (Linux's `renameat2` with `RENAME_EXCHANGE`), so that
/// each name holds one of them at every instant. Where the file system cannot exchange, the
/// earlier directory is renamed aside and the new one into place, with the interrupt handler
/// held off between the two renames.
fn exchange(new: &Path, target: &Path) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use std::ffi::CString;
        use std::os::unix::ffi::OsStrExt;
        let a = CString::new(new.as_os_str().as_bytes())?;
        let b = CString::new(target.as_os_str().as_bytes())?;
        // SAFETY: two NUL-terminated paths that outlive the call; the call reads nothing else.
        let rc = unsafe {
            libc::renameat2(
                libc::AT_FDCWD,
                a.as_ptr(),
                libc::AT_FDCWD,
                b.as_ptr(),
                libc::RENAME_EXCHANGE,
            )
        };
        if rc == 0 {
            return Ok(());
        }
        let e = io::Error::last_os_error();
        if !matches!(e.raw_os_error(), Some(libc::EINVAL) | Some(libc::ENOSYS)) {
            return Err(e);
        }
    }
    // Two renames: `target` aside under a name beside `new`, `new` into place, the earlier
    // report into `new`'s name (which the caller removes).
    let aside = new.with_extension("old");
    fs::rename(target, &aside)?;
    if let Err(e) = fs::rename(new, target) {
        let _ = fs::rename(&aside, target);
        return Err(e);
    }
    fs::rename(&aside, new)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_report_replaces_an_earlier_report_and_nothing_else() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("r");
        ReportDir::prepare("--out", &out)
            .unwrap()
            .commit(&[("a.json", b"1".to_vec())])
            .unwrap();
        assert_eq!(names(&out), [REPORT_MARKER, "a.json"]);
        // The earlier report is replaced whole, in one exchange.
        ReportDir::prepare("--out", &out)
            .unwrap()
            .commit(&[("b.json", b"2".to_vec())])
            .unwrap();
        assert_eq!(names(&out), [REPORT_MARKER, "b.json"]);
        assert_eq!(names(root.path()), ["r"], "a temporary was left behind");
        // A file the report did not write makes the directory the user's.
        fs::write(out.join("notes.txt"), "mine").unwrap();
        let e = ReportDir::prepare("--out", &out).unwrap_err();
        assert!(e.to_string().contains("notes.txt"), "{e}");
        assert_eq!(names(root.path()), ["r"]);
        // So does a listed name that is a directory, and a directory without the marker.
        fs::remove_file(out.join("notes.txt")).unwrap();
        fs::create_dir(out.join("b.json.d")).unwrap();
        assert!(ReportDir::prepare("--out", &out).is_err());
        let plain = root.path().join("plain");
        fs::create_dir(&plain).unwrap();
        fs::write(plain.join("report.json"), "{}").unwrap();
        assert!(ReportDir::prepare("--out", &plain).is_err());
    }

    #[test]
    fn a_report_dropped_unwritten_leaves_nothing() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("r");
        let pending = ReportDir::prepare("--out", &out).unwrap();
        assert_eq!(
            names(root.path()).len(),
            1,
            "the temporary exists before the work"
        );
        drop(pending);
        assert!(names(root.path()).is_empty());
    }

    #[test]
    fn a_file_is_replaced_through_its_link_and_not_at_all_on_error() {
        let root = tempfile::tempdir().unwrap();
        let real = root.path().join("real.svg");
        fs::write(&real, "old").unwrap();
        let link = root.path().join("link.svg");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        OutputFile::create("--figure", &link)
            .unwrap()
            .write_bytes(b"new")
            .unwrap();
        assert!(fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        let failed = OutputFile::create("--figure", &real)
            .unwrap()
            .write_with(|_| anyhow::bail!("drawing failed"));
        assert!(failed.is_err());
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        assert_eq!(names(root.path()), ["link.svg", "real.svg"]);
    }

    #[test]
    fn a_set_is_written_whole_or_not_at_all() {
        let root = tempfile::tempdir().unwrap();
        let (a, b) = (root.path().join("a"), root.path().join("b"));
        fs::write(&a, "old a").unwrap();
        let files = vec![
            (OutputFile::create("golden", &a).unwrap(), b"new a".to_vec()),
            (OutputFile::create("golden", &b).unwrap(), b"new b".to_vec()),
        ];
        write_all(files).unwrap();
        assert_eq!(fs::read_to_string(&a).unwrap(), "new a");
        assert_eq!(fs::read_to_string(&b).unwrap(), "new b");
        assert_eq!(names(root.path()), ["a", "b"]);
    }

    #[test]
    fn one_file_named_twice_is_refused_however_it_is_spelled() {
        let root = tempfile::tempdir().unwrap();
        let m = root.path().join("m.csv");
        fs::write(&m, "t").unwrap();
        let refused = |inputs: &[&Path], output: &Path| {
            let mut files = Files::new();
            for i in inputs {
                files.input("--motion", i).unwrap();
            }
            files.output("--csv", output).map(drop)
        };
        // Another spelling, a symbolic link, a hard link.
        let again = root.path().join(".").join("m.csv");
        let e = refused(&[&m], &again).unwrap_err();
        assert!(e.to_string().contains("--motion"), "{e}");
        let link = root.path().join("link");
        std::os::unix::fs::symlink(&m, &link).unwrap();
        assert!(refused(&[&m], &link).is_err());
        let hard = root.path().join("hard");
        fs::hard_link(&m, &hard).unwrap();
        assert!(refused(&[&m], &hard).is_err());
        // Two outputs not there yet, one spelled through "..".
        let x = root.path().join("x");
        let mut files = Files::new();
        files.output("--csv", &x).unwrap();
        let other = root.path().join("sub");
        fs::create_dir(&other).unwrap();
        assert!(files.output("--plot", &other.join("..").join("x")).is_err());
        // A different file is fine, and so is reading one file twice.
        assert!(refused(&[&m, &m], &root.path().join("y")).is_ok());
        // Nothing read may lie in a report directory.
        let mut files = Files::new();
        let dir = root.path().join("r");
        fs::create_dir(&dir).unwrap();
        let part = dir.join("p.json");
        fs::write(&part, "{}").unwrap();
        files.input("PART", &part).unwrap();
        let e = files.report_dir("--out", &dir).unwrap_err();
        assert!(
            e.to_string().contains("outside the report directory"),
            "{e}"
        );
    }

    #[test]
    fn a_forged_marker_deletes_nothing() {
        let root = tempfile::tempdir().unwrap();
        let out = root.path().join("r");
        ReportDir::prepare("--out", &out)
            .unwrap()
            .commit(&[("a.json", b"1".to_vec())])
            .unwrap();
        assert!(ReportDir::prepare("--out", &out).is_ok());
        // A file of the user's listed by name only, or with a made-up hash, or a listed file
        // changed since: each makes the directory the user's.
        let marker = out.join(REPORT_MARKER);
        let written = fs::read_to_string(&marker).unwrap();
        fs::write(out.join("notes.txt"), "mine").unwrap();
        fs::write(&marker, format!("{written}notes.txt\n")).unwrap();
        assert!(ReportDir::prepare("--out", &out).is_err());
        let fake = format!("{} 4 notes.txt\n", "0".repeat(64));
        fs::write(&marker, format!("{written}{fake}")).unwrap();
        assert!(ReportDir::prepare("--out", &out).is_err());
        fs::remove_file(out.join("notes.txt")).unwrap();
        fs::write(&marker, &written).unwrap();
        assert!(ReportDir::prepare("--out", &out).is_ok());
        fs::write(out.join("a.json"), "2").unwrap();
        let e = ReportDir::prepare("--out", &out).unwrap_err();
        assert!(
            e.to_string().contains("not the file the report wrote"),
            "{e}"
        );
        assert_eq!(fs::read_to_string(out.join("a.json")).unwrap(), "2");
    }

    #[test]
    fn a_file_over_the_limit_or_not_regular_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.csv");
        fs::write(&path, "0123456789").unwrap();
        assert_eq!(read_regular("--motion", &path, 10).unwrap().len(), 10);
        assert!(read_regular("--motion", &path, 9).is_err());
        assert!(read_regular("--motion", dir.path(), 9).is_err());
        assert!(read_regular("--motion", Path::new("/dev/zero"), 9).is_err());
    }
}
