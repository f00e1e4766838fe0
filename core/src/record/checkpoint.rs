//! Checkpoints: everything a run needs to continue bit for bit where it stopped — the
//! integrator's state at a step boundary ([`SolverState`]), the recorder's position, the
//! counters — in `checkpoint.bin`, versioned and fingerprinted so that a checkpoint of another
//! scene, model or build is refused.
//!
//! Force elements keep no state between right-hand sides that the dynamics depend on (their
//! fields are scratch and the last values for signals, rewritten by every evaluation; the
//! recorder re-evaluates before it reads signals), so the integrator's state is the whole state
//! of a run. An element that ever carries memory across steps (hysteresis, a warm start the
//! result depends on) must add it here.
//!
//! Format (little-endian): the magic `RACEWAY-CHECKPOINT`, a u32 format version, a u64 payload
//! length, the payload, and an FNV-1a 64 checksum of the payload. Written whole (temporary file,
//! fsync, rename), so a kill during the write leaves the previous checkpoint intact.

use super::{fault, run_dir};
use crate::solver::{SolverState, Stats};
use std::io;
use std::path::Path;

const MAGIC: &[u8] = b"RACEWAY-CHECKPOINT";
/// Version of the format; a checkpoint of another version is refused.
pub const FORMAT_VERSION: u32 = 1;

/// FNV-1a, 64 bits: a stable hash for fingerprints and the checksum (no dependency, the same on
/// every platform and build).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// What a checkpoint must match to be resumed: the build, the scene text and the model's state
/// layout.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fingerprint {
    /// raceway version that wrote it.
    pub build: String,
    /// FNV-1a of the resolved scene (`scene.toml`).
    pub scene: u64,
    /// FNV-1a of the state entries' names.
    pub layout: u64,
    /// Number of state entries.
    pub state_len: u64,
}

impl Fingerprint {
    /// The fingerprint of this build for a scene text and a state layout.
    pub fn new(scene_text: &str, names: &[String]) -> Self {
        let mut layout = Vec::new();
        for n in names {
            layout.extend_from_slice(n.as_bytes());
            layout.push(0);
        }
        Fingerprint {
            build: concat!("raceway-core ", env!("CARGO_PKG_VERSION")).to_string(),
            scene: fnv1a(scene_text.as_bytes()),
            layout: fnv1a(&layout),
            state_len: names.len() as u64,
        }
    }

    /// Why a checkpoint with fingerprint `other` cannot continue this run, if it cannot.
    pub fn mismatch(&self, other: &Fingerprint) -> Option<String> {
        if self.build != other.build {
            return Some(format!("it was written by {}, this is {}", other.build, self.build));
        }
        if self.scene != other.scene {
            return Some("it belongs to another scene (scene.toml has changed since it was written)".into());
        }
        if self.state_len != other.state_len || self.layout != other.layout {
            return Some(format!(
                "its model has {} state entries laid out differently from this model's {}",
                other.state_len, self.state_len
            ));
        }
        None
    }
}

/// A run's state at a step boundary.
#[derive(Clone, Debug, PartialEq)]
pub struct Checkpoint {
    /// What it belongs to.
    pub fingerprint: Fingerprint,
    /// The integrator.
    pub solver: SolverState,
    /// Number of the next sample to record.
    pub next_sample: u64,
    /// Rows of `channels.npy` that were durable when it was written.
    pub rows: u64,
    /// Wall time of the integration so far (s).
    pub wall_time_s: f64,
    /// The step guard: the output interval counted and the steps taken in it.
    pub guard: (u64, u64),
}

struct Writer(Vec<u8>);
impl Writer {
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
    }
}

struct Reader<'a>(&'a [u8]);
impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> io::Result<&'a [u8]> {
        if self.0.len() < n {
            return Err(bad("it ends early"));
        }
        let (a, b) = self.0.split_at(n);
        self.0 = b;
        Ok(a)
    }
    fn u64(&mut self) -> io::Result<u64> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> io::Result<f64> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn str(&mut self) -> io::Result<String> {
        let n = self.u64()? as usize;
        String::from_utf8(self.take(n)?.to_vec()).map_err(|_| bad("a name is not UTF-8"))
    }
}

fn bad(why: &str) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, format!("not a usable raceway checkpoint: {why}"))
}

impl Checkpoint {
    fn payload(&self) -> Vec<u8> {
        let mut w = Writer(Vec::new());
        let f = &self.fingerprint;
        w.str(&f.build);
        w.u64(f.scene);
        w.u64(f.layout);
        w.u64(f.state_len);
        let s = &self.solver;
        w.str(&s.method);
        for v in [s.t, s.t_prev, s.h, s.err_old] {
            w.f64(v);
        }
        w.u64(u64::from(s.rejected_last));
        w.u64(s.non_finite.map_or(u64::MAX, |i| i as u64));
        for v in [s.stats.steps, s.stats.rejected, s.stats.rhs_evaluations, self.next_sample, self.rows] {
            w.u64(v);
        }
        w.f64(self.wall_time_s);
        w.u64(self.guard.0);
        w.u64(self.guard.1);
        w.u64(s.arrays.len() as u64);
        for a in &s.arrays {
            w.u64(a.len() as u64);
            for &v in a {
                w.f64(v);
            }
        }
        w.0
    }

    /// The file's bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let payload = self.payload();
        let mut out = Vec::with_capacity(payload.len() + 38);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        out.extend_from_slice(&fnv1a(&payload).to_le_bytes());
        out
    }

    /// Parse a checkpoint file's bytes.
    ///
    /// # Errors
    /// Not a checkpoint, another format version, cut short or corrupted (checksum).
    pub fn from_bytes(bytes: &[u8]) -> io::Result<Self> {
        let mut r = Reader(bytes);
        if r.take(MAGIC.len()).ok() != Some(MAGIC) {
            return Err(bad("it does not start as one"));
        }
        let version = u32::from_le_bytes(r.take(4)?.try_into().expect("4 bytes"));
        if version != FORMAT_VERSION {
            return Err(bad(&format!("its format is version {version}, this build reads {FORMAT_VERSION}")));
        }
        let n = r.u64()? as usize;
        let payload = r.take(n)?;
        if r.u64()? != fnv1a(payload) {
            return Err(bad("its checksum does not match (the file is damaged)"));
        }
        let mut r = Reader(payload);
        let fingerprint =
            Fingerprint { build: r.str()?, scene: r.u64()?, layout: r.u64()?, state_len: r.u64()? };
        let method = r.str()?;
        let (t, t_prev, h, err_old) = (r.f64()?, r.f64()?, r.f64()?, r.f64()?);
        let rejected_last = r.u64()? != 0;
        let non_finite = match r.u64()? {
            u64::MAX => None,
            i => Some(i as usize),
        };
        let stats = Stats { steps: r.u64()?, rejected: r.u64()?, rhs_evaluations: r.u64()? };
        let (next_sample, rows) = (r.u64()?, r.u64()?);
        let wall_time_s = r.f64()?;
        let guard = (r.u64()?, r.u64()?);
        let count = r.u64()? as usize;
        let mut arrays = Vec::with_capacity(count.min(16));
        for _ in 0..count {
            let len = r.u64()? as usize;
            let raw = r.take(len.checked_mul(8).ok_or_else(|| bad("an array is too long"))?)?;
            arrays.push(
                raw.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect(),
            );
        }
        Ok(Checkpoint {
            fingerprint,
            solver: SolverState { method, t, t_prev, h, err_old, rejected_last, non_finite, stats, arrays },
            next_sample,
            rows,
            wall_time_s,
            guard,
        })
    }

    /// Write `path` whole (a kill during the write leaves the previous checkpoint). `count` is
    /// this run's checkpoint number (1-based), for the fault-injection hook.
    pub fn write(&self, path: &Path, count: u64) -> io::Result<()> {
        let bytes = self.to_bytes();
        run_dir::write_atomic_with(path, |f| {
            use std::io::Write;
            if fault::abort_in_checkpoint() == Some(count) {
                f.write_all(&bytes[..bytes.len() / 2])?;
                f.sync_data()?;
                std::process::abort();
            }
            f.write_all(&bytes)
        })
    }

    /// Read `path`.
    ///
    /// # Errors
    /// Unreadable, or not a usable checkpoint ([`Checkpoint::from_bytes`]).
    pub fn read(path: &Path) -> io::Result<Self> {
        Self::from_bytes(&std::fs::read(path)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        Checkpoint {
            fingerprint: Fingerprint::new("[simulation]\nduration = \"1 s\"\n", &["a".into(), "b".into()]),
            solver: SolverState {
                method: "dopri5".into(),
                t: 0.1 + 0.2,
                t_prev: 1.0 / 3.0,
                h: 1e-7,
                err_old: 0.37,
                rejected_last: true,
                non_finite: Some(3),
                stats: Stats { steps: 10, rejected: 2, rhs_evaluations: 73 },
                arrays: vec![vec![1.0, -0.0], vec![f64::MIN_POSITIVE, 2.5e300]],
            },
            next_sample: 17,
            rows: 16,
            wall_time_s: 1.25,
            guard: (4, 9),
        }
    }

    #[test]
    fn round_trips_bit_for_bit() {
        let c = sample();
        let back = Checkpoint::from_bytes(&c.to_bytes()).unwrap();
        assert_eq!(back, c);
        assert_eq!(back.solver.arrays[0][1].to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn damage_and_other_versions_are_refused() {
        let mut b = sample().to_bytes();
        let n = b.len();
        assert!(Checkpoint::from_bytes(&b[..n - 3]).is_err(), "cut short");
        b[40] ^= 1;
        let e = Checkpoint::from_bytes(&b).unwrap_err().to_string();
        assert!(e.contains("checksum"), "{e}");
        let mut v = sample().to_bytes();
        v[MAGIC.len()] = 9;
        assert!(Checkpoint::from_bytes(&v).unwrap_err().to_string().contains("version 9"));
    }

    #[test]
    fn fingerprints_tell_scenes_and_layouts_apart() {
        let a = Fingerprint::new("x = 1", &["a".into()]);
        assert_eq!(a.mismatch(&Fingerprint::new("x = 1", &["a".into()])), None);
        assert!(a.mismatch(&Fingerprint::new("x = 2", &["a".into()])).unwrap().contains("another scene"));
        assert!(a.mismatch(&Fingerprint::new("x = 1", &["b".into()])).unwrap().contains("laid out"));
    }
}
