//! What a run will write, estimated before it starts: the number of samples (rate × recorded
//! time), the bytes of `channels.npy`, checked against the scene's cap (`output.max_size`) and
//! against the free space of the disk, so a run that could never finish is refused at once, not
//! after hours.

use crate::record::RunDir;
use crate::record::run_dir::{free_space, human_bytes};
use crate::scene::{LoadedScene, OutputOptions, SceneError};

/// Bytes of the NPY header of `channels.npy`.
const HEADER: f64 = 128.0;
/// Room kept beside the records for the summary, index, scene and checkpoint.
const SMALL_FILES: f64 = 1e6;

/// The size of a run's records.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputEstimate {
    /// Samples the run records.
    pub samples: f64,
    /// Columns of `channels.npy` (time included).
    pub columns: usize,
    /// Bytes of `channels.npy` at the end.
    pub bytes: f64,
    /// The scene's cap.
    cap: f64,
    rate: f64,
    duration: f64,
}

impl OutputEstimate {
    /// The records of a run of `t_end` seconds with `columns` columns.
    pub fn new(out: &OutputOptions, t_end: f64, columns: usize) -> Self {
        let start = out.start.map_or(0.0, |t| t.value());
        let recorded = (t_end - start).max(0.0);
        let samples = (recorded * out.rate.value()).floor() + 1.0;
        OutputEstimate {
            samples,
            columns,
            bytes: HEADER + samples * columns as f64 * 8.0,
            cap: out.max_size.0,
            rate: out.rate.value(),
            duration: recorded,
        }
    }

    /// Bytes still to write once `rows` rows are on disk.
    pub fn remaining(&self, rows: u64) -> f64 {
        (self.bytes - HEADER - rows as f64 * self.columns as f64 * 8.0).max(0.0)
    }

    /// Refuse a run whose records exceed `output.max_size`.
    pub fn check_cap(&self, scene: &LoadedScene) -> Result<(), SceneError> {
        if self.bytes <= self.cap {
            return Ok(());
        }
        let key = if scene.table.get("output").and_then(|o| o.get("rate")).is_some() {
            "output.rate"
        } else {
            "output"
        };
        Err(scene.error(
            key,
            format!(
                "at {} Hz over {} s the run would record {:.3e} samples of {} columns, {} (limit output.max_size = {}): lower output.rate, record fewer channels or a shorter time, or raise output.max_size",
                self.rate,
                self.duration,
                self.samples,
                self.columns,
                human_bytes(self.bytes),
                human_bytes(self.cap)
            ),
        ))
    }

    /// Refuse to start (or resume, with `rows` written) when the disk of `dir` has less room
    /// than the rest of the records need.
    pub fn check_space(&self, dir: &RunDir, rows: u64) -> Result<(), String> {
        let need = self.remaining(rows) + SMALL_FILES;
        match free_space(dir.path()) {
            Some(free) if (free as f64) < need => Err(format!(
                "not enough disk for {}: the run needs about {} more, {} are free",
                dir.file("channels.npy").display(),
                human_bytes(need),
                human_bytes(free as f64)
            )),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::{Frequency, Time};

    #[test]
    fn counts_samples_from_the_recording_start() {
        let mut out = OutputOptions { rate: Frequency::si(1000.0), ..OutputOptions::default() };
        let e = OutputEstimate::new(&out, 1.0, 3);
        assert_eq!(e.samples, 1001.0);
        assert_eq!(e.bytes, 128.0 + 1001.0 * 24.0);
        assert_eq!(e.remaining(1), 1000.0 * 24.0);
        out.start = Some(Time::si(0.5));
        assert_eq!(OutputEstimate::new(&out, 1.0, 3).samples, 501.0);
    }
}
