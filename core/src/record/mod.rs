//! The recorder: channels declared in the scene, sampled at a fixed rate through the
//! integrator's dense output, streamed to `channels.npy` (column 0 is time) with an
//! `index.json` of channel names and units; the run folder that owns those files
//! ([`run_dir`]) and the checkpoints a run resumes from ([`checkpoint`]).

pub mod checkpoint;
pub(crate) mod fault;
mod npy;
pub mod run_dir;

pub use checkpoint::Checkpoint;
pub use npy::{NpyWriter, read_npy};
pub use run_dir::{RunDir, RunDirError};

use crate::model::{Channel, Model};
use serde::Serialize;
use std::io;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Pick channels by exact name or dotted prefix (`disk.position` → x, y, z). Empty request:
/// every state channel.
pub fn select_channels(all: &[Channel], requested: &[String]) -> Result<Vec<Channel>, String> {
    if requested.is_empty() {
        return Ok(all
            .iter()
            .filter(|c| matches!(c.source, crate::model::ChannelSource::State(_)))
            .cloned()
            .collect());
    }
    let mut out: Vec<Channel> = Vec::new();
    for r in requested {
        let prefix = format!("{r}.");
        let matched: Vec<&Channel> =
            all.iter().filter(|c| c.name == *r || c.name.starts_with(&prefix)).collect();
        if matched.is_empty() {
            let stem = r.split('.').next().unwrap_or("");
            let mut near: Vec<&str> =
                all.iter().map(|c| c.name.as_str()).filter(|n| n.starts_with(stem)).take(10).collect();
            if near.is_empty() {
                near = all.iter().map(|c| c.name.as_str()).take(10).collect();
            }
            return Err(format!(
                "no channel `{r}`; channels include {}",
                near.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
            ));
        }
        for c in matched {
            if !out.iter().any(|o| o.name == c.name) {
                out.push(c.clone());
            }
        }
    }
    Ok(out)
}

#[derive(Serialize)]
struct IndexColumn<'a> {
    name: &'a str,
    unit: &'a str,
}

#[derive(Serialize)]
struct Index<'a> {
    file: &'a str,
    layout: &'a str,
    rate_hz: f64,
    rows: u64,
    columns: Vec<IndexColumn<'a>>,
}

/// Samples channels at t_k = start + k/rate and streams them to disk.
#[derive(Debug)]
pub struct Recorder {
    dir: PathBuf,
    channels: Vec<Channel>,
    writer: NpyWriter,
    rate: f64,
    start: f64,
    next: u64,
    row: Vec<f64>,
    y_buf: Vec<f64>,
    sig_buf: Vec<f64>,
    last_flush: Instant,
}

impl Recorder {
    /// Create `channels.npy` and `index.json` in the run folder.
    pub fn create(
        dir: &RunDir,
        channels: Vec<Channel>,
        rate: f64,
        start: f64,
        state_len: usize,
    ) -> io::Result<Self> {
        let writer = NpyWriter::create(dir.create("channels.npy")?, channels.len() + 1)?;
        Self::with_writer(dir, channels, rate, start, state_len, writer, 0)
    }

    /// Continue the `channels.npy` of an interrupted run: its first `rows` rows are kept, and
    /// the next sample is number `next` (both from the checkpoint).
    pub fn resume(
        dir: &RunDir,
        channels: Vec<Channel>,
        (rate, start): (f64, f64),
        state_len: usize,
        (next, rows): (u64, u64),
    ) -> io::Result<Self> {
        let writer = NpyWriter::resume(dir.open_existing("channels.npy")?, channels.len() + 1, rows)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", dir.file("channels.npy").display())))?;
        Self::with_writer(dir, channels, rate, start, state_len, writer, next)
    }

    fn with_writer(
        dir: &RunDir,
        channels: Vec<Channel>,
        rate: f64,
        start: f64,
        state_len: usize,
        writer: NpyWriter,
        next: u64,
    ) -> io::Result<Self> {
        let r = Recorder {
            dir: dir.path().to_path_buf(),
            row: vec![0.0; channels.len() + 1],
            channels,
            writer,
            rate,
            start,
            next,
            y_buf: vec![0.0; state_len],
            sig_buf: Vec::new(),
            last_flush: Instant::now(),
        };
        r.write_index()?;
        Ok(r)
    }

    /// Where the recording stands: (number of the next sample, rows written).
    pub fn position(&self) -> (u64, u64) {
        (self.next, self.writer.rows())
    }

    fn write_index(&self) -> io::Result<()> {
        let mut columns = vec![IndexColumn { name: "time", unit: "s" }];
        columns.extend(self.channels.iter().map(|c| IndexColumn { name: &c.name, unit: &c.unit }));
        let idx = Index {
            file: "channels.npy",
            layout: "rows are samples; column 0 is time",
            rate_hz: self.rate,
            rows: self.writer.rows(),
            columns,
        };
        run_dir::write_atomic(
            &self.dir.join("index.json"),
            (serde_json::to_string_pretty(&idx).map_err(io::Error::other)? + "\n").as_bytes(),
        )
    }

    /// Time of the next sample.
    pub fn next_time(&self) -> f64 {
        self.start + self.next as f64 / self.rate
    }

    /// Record every sample time not yet recorded up to t, using the interpolant `dense` of the
    /// step [t_prev, t].
    pub fn sample(
        &mut self,
        model: &mut Model,
        t_prev: f64,
        t: f64,
        dense: &dyn Fn(f64, &mut [f64]),
    ) -> io::Result<()> {
        loop {
            let ts = self.next_time();
            // accept samples within rounding of the step end
            if ts > t + 1e-12 * t.abs().max(1.0) {
                break;
            }
            let at = ts.clamp(t_prev, t);
            dense(at, &mut self.y_buf);
            self.row[0] = ts;
            model.read_channels(at, &self.y_buf, &self.channels, &mut self.row[1..], &mut self.sig_buf);
            self.writer.push(&self.row)?;
            self.next += 1;
        }
        if self.last_flush.elapsed() > Duration::from_secs(2) {
            self.flush()?;
        }
        Ok(())
    }

    /// Write everything recorded so far to disk (the header and `index.json` count it).
    pub fn flush(&mut self) -> io::Result<()> {
        let written = self.writer.flush();
        // after a failed write the writer has dropped to the rows on disk; say so in the index
        let indexed = self.write_index();
        self.last_flush = Instant::now();
        written.and(indexed)
    }

    /// [`Recorder::flush`] and fsync: before a checkpoint counts the rows.
    pub fn sync(&mut self) -> io::Result<()> {
        self.writer.sync()?;
        self.write_index()?;
        self.last_flush = Instant::now();
        Ok(())
    }

    /// Channel columns plus time.
    pub fn columns(&self) -> usize {
        self.channels.len() + 1
    }

    /// Rows written.
    pub fn rows(&self) -> u64 {
        self.writer.rows()
    }
    /// The recorded channels.
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }
}
