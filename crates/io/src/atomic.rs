//! Writing outputs: a reader never sees a half-written regular file.
//!
//! Mesh writers, the `.emq` writer and the CLI all write through
//! [`write_atomic`]. For a regular file (or a new one) the bytes go to a
//! temporary file in the target's own directory (so the final rename stays on
//! one file system), the file is flushed and fsynced, then renamed over the
//! target, and the directory is fsynced where the platform allows it. On any
//! error, or if the writing closure panics, the temporary file is removed and
//! the target is untouched.
//!
//! Other outputs are streamed, never renamed over:
//! - `-` is standard output;
//! - a path that is a symbolic link is written through to its target (the link
//!   stays), atomically when the target is a regular file;
//! - an existing target that is not a regular file (a FIFO, `/dev/stdout`, a
//!   character device) is opened and written directly, so a reader may see a
//!   partial stream if the write fails midway.
//!
//! [`set_overwrite`] makes every later write refuse an existing file or
//! directory (`--no-clobber`; streams are still written); the final check and
//! the creation are one step (a hard link of the finished temporary file), so
//! a file created meanwhile is not replaced.
//!
//! The replaced file gets default permissions for a new file; its old
//! permissions are not copied.

use std::fs::{self, File, OpenOptions};
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use crate::error::{IoError, Result};

/// Distinguishes temporary files of concurrent writes within one process.
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Set by [`set_overwrite`]`(Overwrite::Refuse)`.
static REFUSE_EXISTING: AtomicBool = AtomicBool::new(false);

/// What a write does with a target that exists.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Overwrite {
    /// Replace it (the default).
    Replace,
    /// Refuse, with an error naming the file (`--no-clobber`).
    Refuse,
}

/// Sets the policy for every later write of this process: a front end's
/// `--no-clobber`.
pub fn set_overwrite(policy: Overwrite) {
    REFUSE_EXISTING.store(policy == Overwrite::Refuse, Ordering::Relaxed);
}

/// The error for a target the policy protects.
fn exists(path: &Path) -> IoError {
    IoError::Io {
        path: path.to_path_buf(),
        source: std::io::Error::new(
            std::io::ErrorKind::AlreadyExists,
            "the file exists and overwriting is refused (--no-clobber)",
        ),
    }
}

/// Follows symbolic links from `path` to the file they name (which may not
/// exist yet); at most 40 links, as Linux allows.
fn through_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut current = path.to_path_buf();
    for _ in 0..40 {
        match fs::symlink_metadata(&current) {
            Ok(m) if m.file_type().is_symlink() => {
                let target = fs::read_link(&current)?;
                current = match current.parent() {
                    Some(dir) if target.is_relative() => dir.join(target),
                    _ => target,
                };
            }
            _ => return Ok(current),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// Writes to an open stream: no temporary file, no rename.
fn write_stream<T, F>(path: &Path, file: File, write: F) -> Result<T>
where
    F: FnOnce(&mut BufWriter<File>) -> std::io::Result<T>,
{
    let io_err = |source| IoError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut writer = BufWriter::with_capacity(1 << 16, file);
    let value = write(&mut writer).map_err(io_err)?;
    writer.into_inner().map_err(|e| io_err(e.into_error()))?;
    Ok(value)
}

/// Standard output as a file of its own (a duplicate of its descriptor).
#[cfg(unix)]
fn standard_output() -> std::io::Result<File> {
    use std::io::Write;
    use std::os::fd::AsFd;
    let out = std::io::stdout();
    out.lock().flush()?;
    Ok(File::from(out.as_fd().try_clone_to_owned()?))
}

#[cfg(not(unix))]
fn standard_output() -> std::io::Result<File> {
    Err(std::io::Error::new(
        std::io::ErrorKind::Unsupported,
        "writing to standard output (-) needs a Unix system",
    ))
}

/// Writes `path` atomically with the bytes that `write` produces.
///
/// `write` receives a buffered writer (which also implements `Seek`, for
/// formats that patch a header after the body). Whatever it returns besides
/// `Ok` aborts the write: the temporary file is deleted and the error is
/// returned with `path` attached. On success the closure's value is returned.
///
/// ```
/// # let dir = std::env::temp_dir();
/// # let path = dir.join(format!("empiq-io-doc-{}.txt", std::process::id()));
/// empiq_io::atomic::write_atomic(&path, |w| {
///     use std::io::Write;
///     writeln!(w, "hello")
/// })?;
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello\n");
/// # std::fs::remove_file(&path).unwrap();
/// # Ok::<(), empiq_io::IoError>(())
/// ```
pub fn write_atomic<T, F>(path: impl AsRef<Path>, write: F) -> Result<T>
where
    F: FnOnce(&mut BufWriter<File>) -> std::io::Result<T>,
{
    let given = path.as_ref();
    let given_err = |source| IoError::Io {
        path: given.to_path_buf(),
        source,
    };
    if crate::is_standard_stream(given) {
        return write_stream(given, standard_output().map_err(given_err)?, write);
    }
    let refuse = REFUSE_EXISTING.load(Ordering::Relaxed);
    let target = through_links(given).map_err(given_err)?;
    if let Ok(m) = fs::metadata(&target) {
        if !m.is_file() && !m.is_dir() {
            let file = OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(given_err)?;
            return write_stream(given, file, write);
        }
        if refuse {
            return Err(exists(given));
        }
    }
    let path = target.as_path();
    let io_err = |source| IoError::Io {
        path: path.to_path_buf(),
        source,
    };
    let file_name = path.file_name().ok_or_else(|| {
        io_err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "the path has no file name",
        ))
    })?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };

    let (file, temp) = create_temp(&dir, file_name).map_err(|source| IoError::Io {
        path: dir.clone(),
        source,
    })?;
    let guard = TempGuard {
        path: Some(temp.clone()),
    };

    let mut writer = BufWriter::with_capacity(1 << 16, file);
    let value = write(&mut writer).map_err(io_err)?;
    let file = writer.into_inner().map_err(|e| io_err(e.into_error()))?;
    file.sync_all().map_err(io_err)?;
    drop(file);
    if refuse {
        // Creates the name only if it is still free; the temporary name goes.
        fs::hard_link(&temp, path).map_err(|e| {
            if e.kind() == std::io::ErrorKind::AlreadyExists {
                exists(given)
            } else {
                io_err(e)
            }
        })?;
    } else {
        fs::rename(&temp, path).map_err(io_err)?;
        guard.disarm();
    }
    sync_dir(&dir);
    Ok(value)
}

/// Writes `bytes` to `path` through [`write_atomic`]: the same atomic
/// replacement, `-` for standard output, links written through and
/// `--no-clobber` honoured.
pub fn write_bytes(path: impl AsRef<Path>, bytes: &[u8]) -> Result<()> {
    write_atomic(path, |w| std::io::Write::write_all(w, bytes))
}

/// Creates a fresh temporary file `.<name>.<pid>.<n>.tmp` beside the target.
fn create_temp(dir: &Path, file_name: &std::ffi::OsStr) -> std::io::Result<(File, PathBuf)> {
    let mut last_err = None;
    for _ in 0..16 {
        let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
        let mut name = std::ffi::OsString::from(".");
        name.push(file_name);
        name.push(format!(".{}.{n}.tmp", std::process::id()));
        let temp = dir.join(name);
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(file) => return Ok((file, temp)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last_err = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last_err.unwrap_or_else(|| std::io::Error::other("could not create a temporary file")))
}

/// Makes the rename durable. Best effort: not every platform can open a directory.
fn sync_dir(dir: &Path) {
    if let Ok(d) = File::open(dir) {
        let _ = d.sync_all();
    }
}

/// Removes the temporary file unless the write completed (also on panic).
struct TempGuard {
    path: Option<PathBuf>,
}

impl TempGuard {
    fn disarm(mut self) {
        self.path = None;
    }
}

impl Drop for TempGuard {
    fn drop(&mut self) {
        if let Some(p) = self.path.take() {
            let _ = fs::remove_file(p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn scratch_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("empiq-io-atomic-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn replaces_the_target_and_leaves_no_temp() {
        let dir = scratch_dir("ok");
        let target = dir.join("mesh.obj");
        fs::write(&target, "old").unwrap();
        let n = write_atomic(&target, |w| {
            w.write_all(b"new contents")?;
            Ok(42)
        })
        .unwrap();
        assert_eq!(n, 42);
        assert_eq!(fs::read_to_string(&target).unwrap(), "new contents");
        assert_eq!(entries(&dir), vec!["mesh.obj".to_string()]);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn failure_keeps_the_old_file_and_removes_the_temp() {
        let dir = scratch_dir("fail");
        let target = dir.join("mesh.ply");
        fs::write(&target, "old").unwrap();
        let err = write_atomic(&target, |w| {
            w.write_all(b"partial")?;
            w.flush()?;
            Err::<(), _>(std::io::Error::other("disk on fire"))
        })
        .unwrap_err();
        assert!(matches!(err, IoError::Io { .. }), "{err:?}");
        let msg = err.to_string();
        assert!(
            msg.contains("mesh.ply") && msg.contains("disk on fire"),
            "{msg}"
        );
        assert_eq!(fs::read_to_string(&target).unwrap(), "old");
        assert_eq!(entries(&dir), vec!["mesh.ply".to_string()]);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn panic_in_the_closure_removes_the_temp() {
        let dir = scratch_dir("panic");
        let target = dir.join("x.off");
        let r = std::panic::catch_unwind(|| {
            let _ = write_atomic(&target, |w| -> std::io::Result<()> {
                w.write_all(b"abc")?;
                panic!("boom")
            });
        });
        assert!(r.is_err());
        assert!(entries(&dir).is_empty(), "{:?}", entries(&dir));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn missing_directory_is_an_io_error_naming_it() {
        let dir = scratch_dir("missing");
        let target = dir.join("no/such/dir/out.obj");
        let err = write_atomic(&target, |w| w.write_all(b"x")).unwrap_err();
        assert!(matches!(err, IoError::Io { .. }));
        assert!(err.to_string().contains("no/such/dir"), "{err}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_symlink_is_written_through_and_stays_a_link() {
        let dir = scratch_dir("link");
        let target = dir.join("real.txt");
        fs::write(&target, "old").unwrap();
        let link = dir.join("link.txt");
        std::os::unix::fs::symlink("real.txt", &link).unwrap();
        write_atomic(&link, |w| w.write_all(b"new")).unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&target).unwrap(), "new");
        // A dangling link creates its target.
        let dangling = dir.join("dangling.txt");
        std::os::unix::fs::symlink("made.txt", &dangling).unwrap();
        write_atomic(&dangling, |w| w.write_all(b"made")).unwrap();
        assert_eq!(fs::read_to_string(dir.join("made.txt")).unwrap(), "made");
        let mut names = entries(&dir);
        names.sort();
        assert_eq!(names, ["dangling.txt", "link.txt", "made.txt", "real.txt"]);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_streamed_into_not_replaced() {
        let dir = scratch_dir("fifo");
        let fifo = dir.join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if !made.is_ok_and(|s| s.success()) {
            eprintln!("notice: mkfifo is not available; skipped");
            return;
        }
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
        };
        write_atomic(&fifo, |w| w.write_all(b"streamed")).unwrap();
        assert_eq!(reader.join().unwrap(), "streamed");
        use std::os::unix::fs::FileTypeExt;
        assert!(fs::metadata(&fifo).unwrap().file_type().is_fifo());
        assert_eq!(entries(&dir), ["pipe"]);
        fs::remove_dir_all(&dir).unwrap();
    }
}
