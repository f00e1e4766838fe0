//! The run folder: the one owner of a run's output directory.
//!
//! A [`RunDir`] holds an exclusive lock on `DIR/.raceway.lock` for as long as it lives, so a
//! second run into the same folder is refused with a message naming the holder (its pid, host
//! and start time), instead of interleaving rows. A fresh run removes the outputs an earlier run
//! left there (so a killed run never leaves an old `summary.json` beside new channels) and leaves
//! every other file alone. Small files are written whole: under a temporary name created
//! exclusively (`O_EXCL` never follows a symlink), synced, then renamed over the old name (a
//! rename replaces a planted symlink, never its target). Files the run streams into are opened
//! without following symlinks.
//!
//! The lock is advisory (`flock`): it holds between raceway processes on one machine and on
//! file systems that support it; it is released when the process ends, however it ends.

use std::fs::{File, OpenOptions};
use std::io::{self, Read, Write};
use std::path::{Path, PathBuf};

/// The lock file's name.
pub const LOCK_FILE: &str = ".raceway.lock";
/// Space held back while the run writes, given up when the disk fills so that the final
/// summary can still be written.
const RESERVE_FILE: &str = ".raceway.reserve";
const RESERVE_BYTES: usize = 256 * 1024;

/// Every file a run writes into its folder, removed when a fresh run starts there.
pub const OUTPUTS: &[&str] = &[
    "channels.npy",
    "index.json",
    "summary.json",
    "scene.toml",
    "model.json",
    "checkpoint.bin",
    "report.html",
    "metrics.json",
    "spectrum.csv",
];

/// Why a run folder cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// Another process holds the folder.
    #[error(
        "{dir} is in use by another raceway run ({holder}); wait for it to finish or choose another --out"
    )]
    Busy {
        /// the folder
        dir: String,
        /// who holds it, as it wrote itself into the lock file
        holder: String,
    },
    /// A file system error.
    #[error("{what} {path}: {source}")]
    Io {
        /// what was being done
        what: &'static str,
        /// the file
        path: String,
        /// cause
        source: io::Error,
    },
}

/// An output folder locked for one run.
#[derive(Debug)]
pub struct RunDir {
    path: PathBuf,
    _lock: File,
}

/// Open a file for writing without following a symlink at its name.
fn open_nofollow(opts: &mut OpenOptions, path: &Path) -> io::Result<File> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        opts.custom_flags(libc::O_NOFOLLOW);
    }
    opts.open(path)
}

fn io_err<'a>(what: &'static str, path: &'a Path) -> impl FnOnce(io::Error) -> RunDirError + 'a {
    move |source| RunDirError::Io { what, path: path.display().to_string(), source }
}

impl RunDir {
    /// Lock `path` (created if missing) for a run. `fresh`: remove the outputs of an earlier run
    /// ([`OUTPUTS`]); otherwise (a resume) keep them.
    ///
    /// # Errors
    /// The folder is held by another run ([`RunDirError::Busy`]), or cannot be created, locked or
    /// cleared.
    pub fn acquire(path: &Path, fresh: bool) -> Result<RunDir, RunDirError> {
        std::fs::create_dir_all(path).map_err(io_err("cannot create the folder", path))?;
        let lock_path = path.join(LOCK_FILE);
        let mut lock =
            open_nofollow(OpenOptions::new().read(true).write(true).create(true).truncate(false), &lock_path)
                .map_err(io_err("cannot open the lock file", &lock_path))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = lock.read_to_string(&mut holder);
                let holder = holder.trim();
                return Err(RunDirError::Busy {
                    dir: path.display().to_string(),
                    holder: if holder.is_empty() {
                        "a process that has not yet said who it is".into()
                    } else {
                        holder.into()
                    },
                });
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(io_err("cannot lock", &lock_path)(e)),
        }
        let holder = format!("pid {} on {}, started {}", std::process::id(), hostname(), utc_now());
        lock.set_len(0)
            .and_then(|()| lock.write_all(holder.as_bytes()))
            .map_err(io_err("cannot write", &lock_path))?;
        let dir = RunDir { path: path.to_path_buf(), _lock: lock };
        if fresh {
            for name in OUTPUTS {
                dir.remove(name)?;
            }
        }
        // temporary files of writes a kill cut short (ours are `.NAME.PID.tmp`)
        if let Ok(entries) = std::fs::read_dir(path) {
            for e in entries.flatten() {
                let n = e.file_name().to_string_lossy().into_owned();
                if n.starts_with('.')
                    && n.ends_with(".tmp")
                    && OUTPUTS.iter().any(|o| n.starts_with(&format!(".{o}.")))
                {
                    let _ = std::fs::remove_file(e.path());
                }
            }
        }
        // best effort: on a disk already full there is nothing to hold back
        if dir.write_atomic(RESERVE_FILE, &vec![0u8; RESERVE_BYTES]).is_err() {
            let _ = dir.remove(RESERVE_FILE);
        }
        Ok(dir)
    }

    /// Give up the space held back for the last words of a run on a full disk.
    pub fn release_reserve(&self) {
        let _ = self.remove(RESERVE_FILE);
    }

    /// The folder.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The path of a file in the folder.
    pub fn file(&self, name: &str) -> PathBuf {
        self.path.join(name)
    }

    /// Remove `name` if it exists (a symlink is removed, never its target).
    pub fn remove(&self, name: &str) -> Result<(), RunDirError> {
        let p = self.file(name);
        match std::fs::remove_file(&p) {
            Err(e) if e.kind() != io::ErrorKind::NotFound => {
                Err(io_err("cannot remove the stale output", &p)(e))
            }
            _ => Ok(()),
        }
    }

    /// Create `name` anew for streaming (whatever was there, a planted symlink included, is
    /// removed first; the new file is created exclusively).
    pub fn create(&self, name: &str) -> io::Result<File> {
        let p = self.file(name);
        match std::fs::remove_file(&p) {
            Err(e) if e.kind() != io::ErrorKind::NotFound => return Err(e),
            _ => {}
        }
        open_nofollow(OpenOptions::new().read(true).write(true).create_new(true), &p)
    }

    /// Open the existing `name` for reading and writing, not through a symlink (a resume).
    pub fn open_existing(&self, name: &str) -> io::Result<File> {
        open_nofollow(OpenOptions::new().read(true).write(true), &self.file(name))
    }

    /// Write `name` whole: a temporary file created exclusively beside it, synced, renamed.
    pub fn write_atomic(&self, name: &str, bytes: &[u8]) -> io::Result<()> {
        write_atomic(&self.file(name), bytes)
    }
}

/// Write `path` whole: under a temporary name created exclusively beside it (never through a
/// symlink), synced, then renamed over `path`. A partial temporary file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomic_with(path, |f| f.write_all(bytes))
}

/// [`write_atomic`] with the content written by `write`.
pub fn write_atomic_with(path: &Path, write: impl FnOnce(&mut File) -> io::Result<()>) -> io::Result<()> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let _ = std::fs::remove_file(&tmp);
    let result = (|| {
        let mut f = open_nofollow(OpenOptions::new().write(true).create_new(true), &tmp)?;
        write(&mut f)?;
        f.sync_data()?;
        drop(f);
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Bytes free for an unprivileged writer on the file system of `path`, where the platform
/// tells.
pub fn free_space(path: &Path) -> Option<u64> {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let c = std::ffi::CString::new(path.as_os_str().as_bytes()).ok()?;
        let mut st: libc::statvfs = unsafe { std::mem::zeroed() };
        // SAFETY: `c` is a valid NUL-terminated path and `st` a writable statvfs.
        if unsafe { libc::statvfs(c.as_ptr(), &mut st) } != 0 {
            return None;
        }
        #[allow(clippy::unnecessary_cast)] // the field types differ between platforms
        Some(st.f_bavail as u64 * st.f_frsize as u64)
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        None
    }
}

impl Drop for RunDir {
    fn drop(&mut self) {
        self.release_reserve();
    }
}

/// The current time as `2026-12-16 21:40:05 UTC` (civil date from days, Hinnant's algorithm).
fn utc_now() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year}-{month:02}-{day:02} {:02}:{:02}:{:02} UTC", rem / 3600, rem % 3600 / 60, rem % 60)
}

fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "this machine".into())
}

/// Whether an I/O error means the disk (or quota) is full.
pub fn is_disk_full(e: &io::Error) -> bool {
    e.kind() == io::ErrorKind::StorageFull || e.kind() == io::ErrorKind::QuotaExceeded
}

/// A byte count for people: `4.2 GB`, `830 kB`.
pub fn human_bytes(b: f64) -> String {
    match b {
        b if b >= 1e9 => format!("{:.1} GB", b / 1e9),
        b if b >= 1e6 => format!("{:.1} MB", b / 1e6),
        b if b >= 1e3 => format!("{:.0} kB", b / 1e3),
        b => format!("{b:.0} B"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_holder_is_refused_and_named() {
        let d = std::env::temp_dir().join(format!("raceway-rundir-{}", std::process::id()));
        let first = RunDir::acquire(&d, true).unwrap();
        // flock locks belong to the open file description: a second open in the same process
        // conflicts just as another process would.
        let err = RunDir::acquire(&d, true).unwrap_err().to_string();
        assert!(err.contains("in use by another raceway run"), "{err}");
        assert!(err.contains(&format!("pid {}", std::process::id())), "{err}");
        drop(first);
        RunDir::acquire(&d, true).unwrap();
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[cfg(unix)]
    #[test]
    fn planted_symlinks_are_replaced_not_followed() {
        let d = std::env::temp_dir().join(format!("raceway-symlink-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        let victim = d.join("victim.txt");
        std::fs::write(&victim, "keep me").unwrap();
        for name in ["channels.npy", "summary.json"] {
            std::os::unix::fs::symlink(&victim, d.join(name)).unwrap();
        }
        let dir = RunDir::acquire(&d, true).unwrap();
        dir.create("channels.npy").unwrap().write_all(b"new").unwrap();
        std::os::unix::fs::symlink(&victim, d.join("index.json")).unwrap();
        dir.write_atomic("index.json", b"{}").unwrap();
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep me");
        assert!(!std::fs::symlink_metadata(d.join("index.json")).unwrap().file_type().is_symlink());
        std::os::unix::fs::symlink(&victim, d.join("scene.toml")).unwrap();
        assert!(dir.open_existing("scene.toml").is_err(), "a symlink is not opened for writing");
        drop(dir);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_fresh_run_clears_only_its_own_outputs() {
        let d = std::env::temp_dir().join(format!("raceway-stale-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("summary.json"), "{\"status\": \"completed\"}").unwrap();
        std::fs::write(d.join("notes.txt"), "mine").unwrap();
        let dir = RunDir::acquire(&d, true).unwrap();
        assert!(!d.join("summary.json").exists());
        assert!(d.join("notes.txt").exists());
        drop(dir);
        std::fs::write(d.join("summary.json"), "{}").unwrap();
        let _resume = RunDir::acquire(&d, false).unwrap();
        assert!(d.join("summary.json").exists(), "a resume keeps the outputs");
        std::fs::remove_dir_all(&d).unwrap();
    }
}
