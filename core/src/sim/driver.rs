//! The integration loop of a run, fresh or resumed: step, guard against a crawling integration
//! (`simulation.max_steps` per output interval), sample, report progress, checkpoint every
//! `output.checkpoint` of wall time, stop cleanly on request, and leave a true `summary.json`
//! however the run ends (completed, failed, interrupted, or stopped by a full disk).

use super::{OutputEstimate, Progress, RunError, RunSummary, checkpoint_interval};
use crate::model::Model;
use crate::record::checkpoint::Fingerprint;
use crate::record::run_dir::{human_bytes, is_disk_full};
use crate::record::{Checkpoint, Recorder, RunDir};
use crate::scene::LoadedScene;
use crate::solver::{Integrator, SolverError};
use std::io;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Write `summary.json` whole; on a full disk, give up the folder's reserve and try once more.
pub(super) fn write_summary(dir: &RunDir, summary: &RunSummary) -> io::Result<()> {
    let text = serde_json::to_string_pretty(summary).map_err(io::Error::other)? + "\n";
    match dir.write_atomic("summary.json", text.as_bytes()) {
        Err(e) if is_disk_full(&e) => {
            dir.release_reserve();
            dir.write_atomic("summary.json", text.as_bytes())
        }
        r => r,
    }
}

/// How the loop ended.
enum Ending {
    Completed,
    Interrupted,
    Solver(String),
    Output(io::Error),
}

/// One run's loop and its folder.
pub(super) struct Driver {
    dir: RunDir,
    model: Model,
    summary: RunSummary,
    fingerprint: Fingerprint,
    rate: f64,
    max_steps: u64,
    checkpoint_every: Duration,
    checkpoints: u64,
    wall_before: f64,
    /// (output interval, steps taken in it)
    guard: (u64, u64),
}

impl Driver {
    pub(super) fn new(
        dir: RunDir,
        model: Model,
        summary: RunSummary,
        fingerprint: Fingerprint,
        scene: &LoadedScene,
    ) -> Self {
        Driver {
            dir,
            model,
            wall_before: summary.wall_time_s,
            summary,
            fingerprint,
            rate: scene.scene.output.rate.value(),
            max_steps: scene.scene.simulation.max_steps,
            checkpoint_every: checkpoint_interval(scene),
            checkpoints: 0,
            guard: (0, 0),
        }
    }

    /// Continue the counters of the run a checkpoint was taken from.
    pub(super) fn restore_counters(&mut self, c: &Checkpoint) {
        self.wall_before = c.wall_time_s;
        self.guard = c.guard;
        self.summary.checkpoint_t = Some(c.solver.t);
        self.summary.solver = c.solver.stats;
        self.summary.t_reached = c.solver.t;
    }

    fn dir_name(&self) -> String {
        self.dir.path().display().to_string()
    }

    /// Record the ending in `summary.json` (best effort: the error returned says what matters).
    fn conclude(&mut self, status: &str, message: Option<String>, resumable: bool) {
        self.summary.status = status.into();
        self.summary.message = message;
        self.summary.resumable = resumable;
        let _ = write_summary(&self.dir, &self.summary);
    }

    /// The integrator could not start (a non-finite force at t = 0, a state beyond its limits).
    pub(super) fn fail_at_start(&mut self, e: SolverError) -> RunError {
        let l = &self.model.structure.layout;
        let message = e.describe(&l.names, &l.units);
        self.conclude("failed", Some(message.clone()), false);
        RunError::Solver { message, t: 0.0, dir: self.dir_name(), summary: Box::new(self.summary.clone()) }
    }

    /// The disk has no room for the rest of the run (or a record could not be written): a
    /// failed run that resumes once there is room.
    pub(super) fn no_space(&mut self, message: String) -> RunError {
        self.conclude("failed", Some(message.clone()), true);
        RunError::Output {
            message,
            t: self.summary.t_reached,
            dir: self.dir_name(),
            summary: Box::new(self.summary.clone()),
        }
    }

    /// A record could not be written; `rows` are on disk and load.
    pub(super) fn output_failed(&mut self, e: &io::Error, estimate: &OutputEstimate) -> RunError {
        self.output_failed_at(e, estimate, self.summary.samples)
    }

    fn output_failed_at(&mut self, e: &io::Error, estimate: &OutputEstimate, rows: u64) -> RunError {
        let npy = self.dir.file("channels.npy");
        let resume = match self.summary.checkpoint_t {
            Some(t) => format!("from its last checkpoint (t = {t:.6e} s)"),
            None => "from its start (no checkpoint was written)".into(),
        };
        let message = if is_disk_full(e) {
            format!(
                "the disk is full: cannot write {} ({rows} rows, {} written; the run needs about {} more); \
                 what is on disk loads with numpy; free space, then `raceway resume {}` continues {resume}",
                npy.display(),
                human_bytes(128.0 + rows as f64 * estimate.columns as f64 * 8.0),
                human_bytes(estimate.remaining(rows)),
                self.dir_name()
            )
        } else {
            format!(
                "cannot write the records in {}: {e}; `raceway resume {}` continues {resume}",
                self.dir_name(),
                self.dir_name()
            )
        };
        self.summary.samples = rows;
        self.dir.release_reserve();
        self.no_space(message)
    }

    /// Write a checkpoint at the integrator's current step (the records synced first).
    fn checkpoint(
        &mut self,
        integ: &Integrator,
        recorder: &mut Recorder,
        started: Instant,
    ) -> io::Result<()> {
        recorder.sync()?;
        self.checkpoints += 1;
        let (next_sample, rows) = recorder.position();
        let wall = self.wall_before + started.elapsed().as_secs_f64();
        let c = Checkpoint {
            fingerprint: self.fingerprint.clone(),
            solver: integ.snapshot(),
            next_sample,
            rows,
            wall_time_s: wall,
            guard: self.guard,
        };
        c.write(&self.dir.file("checkpoint.bin"), self.checkpoints)?;
        self.summary.checkpoint_t = Some(integ.t());
        self.summary.samples = rows;
        self.summary.wall_time_s = wall;
        write_summary(&self.dir, &self.summary)
    }

    fn crawl_message(&self, integ: &Integrator) -> String {
        let l = &self.model.structure.layout;
        let fastest: Vec<String> =
            integ.fastest_entries(3).into_iter().map(|i| format!("`{}`", l.names[i])).collect();
        let interval = 1.0 / self.rate;
        let covered = integ.t() - self.guard.0 as f64 * interval;
        format!(
            "at t = {:.6e} s the run took more than {} steps within one output interval of {interval:.3e} s \
             (mean step {:.3e} s): it is crawling{}; make what drives them less stiff, or raise simulation.max_steps",
            integ.t(),
            self.max_steps,
            covered / self.guard.1 as f64,
            if fastest.is_empty() {
                String::new()
            } else {
                format!(", fastest-varying entries {}", fastest.join(", "))
            }
        )
    }

    /// Integrate to the end time (or until stopped), recording and checkpointing.
    pub(super) fn run(
        mut self,
        mut integ: Integrator,
        mut recorder: Recorder,
        sample_start: bool,
        mut progress: Option<&mut dyn FnMut(Progress)>,
        stop: Option<&AtomicBool>,
        estimate: &OutputEstimate,
    ) -> Result<RunSummary, RunError> {
        let t_end = self.summary.t_end;
        let started = Instant::now();
        let mut last_report = Instant::now();
        let mut last_checkpoint = Instant::now();
        let mut ending = Ending::Completed;
        if sample_start {
            let y = integ.y().to_vec();
            if let Err(e) =
                recorder.sample(&mut self.model, 0.0, 0.0, &|_, out: &mut [f64]| out.copy_from_slice(&y))
            {
                ending = Ending::Output(e);
            }
        }
        while matches!(ending, Ending::Completed) && integ.t() < t_end {
            if stop.is_some_and(|s| s.load(Ordering::Relaxed)) {
                ending = Ending::Interrupted;
                break;
            }
            let step = integ.step(&mut self.model, t_end);
            self.summary.solver = integ.stats();
            self.summary.t_reached = integ.t();
            if let Err(e) = step {
                let l = &self.model.structure.layout;
                ending = Ending::Solver(e.describe(&l.names, &l.units));
                break;
            }
            let window = (integ.t() * self.rate) as u64;
            if window != self.guard.0 {
                self.guard = (window, 0);
            }
            self.guard.1 += 1;
            if self.guard.1 > self.max_steps {
                ending = Ending::Solver(self.crawl_message(&integ));
                break;
            }
            let (tp, t) = (integ.t_prev(), integ.t());
            if let Err(e) = recorder.sample(&mut self.model, tp, t, &|ts, o: &mut [f64]| integ.dense(ts, o)) {
                ending = Ending::Output(e);
                break;
            }
            if let Some(cb) = progress.as_mut()
                && last_report.elapsed() > Duration::from_millis(100)
            {
                cb(Progress { t, t_end, wall: started.elapsed(), stats: integ.stats() });
                last_report = Instant::now();
            }
            if last_checkpoint.elapsed() >= self.checkpoint_every {
                if let Err(e) = self.checkpoint(&integ, &mut recorder, started) {
                    ending = Ending::Output(e);
                    break;
                }
                last_checkpoint = Instant::now();
            }
        }
        if let Some(cb) = progress.as_mut() {
            cb(Progress { t: integ.t(), t_end, wall: started.elapsed(), stats: integ.stats() });
        }
        self.summary.wall_time_s = self.wall_before + started.elapsed().as_secs_f64();
        let dir = self.dir_name();
        match ending {
            Ending::Completed => {
                if let Err(e) = recorder.flush() {
                    let rows = recorder.position().1;
                    return Err(self.output_failed_at(&e, estimate, rows));
                }
                self.summary.samples = recorder.position().1;
                let _ = self.dir.remove("checkpoint.bin");
                self.summary.status = "completed".into();
                self.summary.message = None;
                self.summary.resumable = false;
                write_summary(&self.dir, &self.summary).map_err(|source| RunError::Io {
                    dir: self.dir.file("summary.json").display().to_string(),
                    source,
                })?;
                Ok(self.summary)
            }
            Ending::Interrupted => {
                if let Err(e) = self.checkpoint(&integ, &mut recorder, started) {
                    let rows = recorder.position().1;
                    return Err(self.output_failed_at(&e, estimate, rows));
                }
                let t = integ.t();
                self.conclude("interrupted", Some(format!("interrupted at t = {t:.6e} s")), true);
                Err(RunError::Interrupted { t, dir, summary: Box::new(self.summary) })
            }
            Ending::Solver(message) => {
                let _ = recorder.flush();
                self.summary.samples = recorder.position().1;
                let _ = self.dir.remove("checkpoint.bin");
                self.conclude("failed", Some(message.clone()), false);
                Err(RunError::Solver {
                    message,
                    t: self.summary.t_reached,
                    dir,
                    summary: Box::new(self.summary),
                })
            }
            Ending::Output(e) => {
                self.dir.release_reserve();
                let _ = recorder.flush();
                let rows = recorder.position().1;
                Err(self.output_failed_at(&e, estimate, rows))
            }
        }
    }
}
