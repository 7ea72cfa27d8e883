//! Atomic file writes: a temporary file in the final folder, renamed into place.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use anyhow::Context;

/// Temporary files being written now (removed by [`remove_temporaries`] on Ctrl-C).
static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// Set once the process is stopping: no new temporary file is created.
static STOPPING: AtomicBool = AtomicBool::new(false);

fn live() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Removes every temporary file this process is writing and refuses new ones: for a Ctrl-C or
/// SIGTERM handler, just before the process exits. Files already renamed into place stay.
pub fn remove_temporaries() {
    STOPPING.store(true, Ordering::SeqCst);
    let mut l = live();
    for p in l.drain(..) {
        let _ = std::fs::remove_file(p);
    }
}

/// Removes temporary files of our own pattern (`.NAME.PID.tmp`) in `dir` left by a process
/// that no longer runs (killed by SIGKILL). Only where `/proc` tells which processes run.
pub fn remove_stale(dir: &Path) {
    let proc = Path::new("/proc");
    if !proc.join("self").exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(inner) = name.strip_prefix('.').and_then(|n| n.strip_suffix(".tmp")) else {
            continue;
        };
        let Some((_, pid)) = inner.rsplit_once('.') else {
            continue;
        };
        if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
            continue;
        }
        if pid != std::process::id().to_string() && !proc.join(pid).exists() {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// A file being written under a temporary name in its final folder; [`AtomicFile::commit`]
/// renames it into place. Dropped without commit (an error, a panic), it removes the
/// temporary file, so no half-written file ever carries the final name.
///
/// A path that already exists and is not a regular file (`/dev/stdout`, a named pipe, a
/// device) is written directly: renaming over it would replace the device or pipe itself.
pub struct AtomicFile {
    /// The temporary file; `None` when writing directly to a special file.
    tmp: Option<PathBuf>,
    path: PathBuf,
    done: bool,
}

/// An existing path that is not a regular file (device, pipe, socket).
fn is_special(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

impl AtomicFile {
    /// Creates `.NAME.PID.tmp` next to `path` (or opens `path` itself if it is a special
    /// file). Errors name `path`, the file the user asked for.
    pub fn create(path: &Path) -> anyhow::Result<(AtomicFile, File)> {
        if is_special(path) {
            let f = std::fs::OpenOptions::new()
                .write(true)
                .truncate(true)
                .open(path)
                .with_context(|| format!("cannot write {}", path.display()))?;
            return Ok((
                AtomicFile {
                    tmp: None,
                    path: path.to_path_buf(),
                    done: false,
                },
                f,
            ));
        }
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
        let mut l = live();
        if STOPPING.load(Ordering::SeqCst) {
            anyhow::bail!("interrupted: {} not written", path.display());
        }
        let f = File::create(&tmp).with_context(|| {
            format!(
                "cannot write {}: cannot create its temporary file {}",
                path.display(),
                tmp.display()
            )
        })?;
        l.push(tmp.clone());
        drop(l);
        Ok((
            AtomicFile {
                tmp: Some(tmp),
                path: path.to_path_buf(),
                done: false,
            },
            f,
        ))
    }

    /// The file the user asked for.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Syncs `f` (the file returned by [`AtomicFile::create`]) to the disk and renames it into
    /// place. A failed sync (disk full, I/O error) is an error naming the final file.
    pub fn commit(mut self, f: File) -> anyhow::Result<()> {
        let synced = f.sync_all();
        drop(f);
        let Some(tmp) = self.tmp.clone() else {
            self.done = true;
            // Devices and pipes may not support fsync: only a regular file must reach the disk.
            return Ok(());
        };
        synced.with_context(|| format!("cannot write {}", self.path.display()))?;
        let mut l = live();
        if STOPPING.load(Ordering::SeqCst) {
            anyhow::bail!("interrupted: {} not written", self.path.display());
        }
        std::fs::rename(&tmp, &self.path)
            .with_context(|| format!("cannot rename to {}", self.path.display()))?;
        l.retain(|p| p != &tmp);
        self.done = true;
        Ok(())
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if let (false, Some(tmp)) = (self.done, &self.tmp) {
            let mut l = live();
            let _ = std::fs::remove_file(tmp);
            l.retain(|p| p != tmp);
        }
    }
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so an
/// interrupted run never leaves a half-written file under the final name.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    let (guard, mut f) = AtomicFile::create(path)?;
    f.write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    guard.commit(f)
}
