//! One simulation run from a loaded scene: build the model, integrate to the end time while
//! the recorder samples through dense output, and write `summary.json` whatever happens (a
//! failed run keeps everything recorded up to the failure).
//!
//! The run folder ([`crate::record::RunDir`]) is locked for the run and holds, besides the
//! records, the scene that ran (`scene.toml`, after every override, runnable as it is), the
//! summary (`status = "running"` from the start) and the last checkpoint (`checkpoint.bin`,
//! every `output.checkpoint` of wall time and when the run is interrupted), from which
//! [`resume`] continues bit for bit. The loop itself is in `driver.rs`; the estimates made
//! before a run starts (output size, free disk) in `preflight.rs`.

mod driver;
mod preflight;

pub use preflight::OutputEstimate;

use crate::model::{BuildPurpose, Model, ModelDeclarations};
use crate::record::checkpoint::Fingerprint;
use crate::record::{Checkpoint, Recorder, RunDir, RunDirError, select_channels};
use crate::scene::{DEFAULT_MIN_STEP, LoadedScene, Method, SceneError, SimulationOptions};
use crate::solver::{Dopri5, Dopri5Options, Integrator, Rk4, SolverError, Stats};
use driver::Driver;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// Progress report handed to the caller's callback.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// simulated time reached (s)
    pub t: f64,
    /// end time (s)
    pub t_end: f64,
    /// wall time so far
    pub wall: Duration,
    /// solver counters
    pub stats: Stats,
}

/// Options of a run.
pub struct RunOptions<'a> {
    /// Output directory (created).
    pub out_dir: PathBuf,
    /// Override of the scene's duration (s).
    pub duration: Option<f64>,
    /// Called about ten times a second with the progress.
    pub progress: Option<&'a mut dyn FnMut(Progress)>,
    /// When set (by a signal handler, a GUI, Python's Ctrl-C), the run finishes its step,
    /// checkpoints and stops with [`RunError::Interrupted`].
    pub stop: Option<&'a AtomicBool>,
}

impl RunOptions<'_> {
    /// Run into `out_dir` for the scene's duration, with no progress callback and no stop flag.
    pub fn new(out_dir: impl Into<PathBuf>) -> Self {
        RunOptions { out_dir: out_dir.into(), duration: None, progress: None, stop: None }
    }
}

/// What `summary.json` holds.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RunSummary {
    /// "running" (also what a killed run leaves), "completed", "failed" or "interrupted".
    pub status: String,
    /// Failure message, if any.
    pub message: Option<String>,
    /// Whether `raceway resume` can continue the run: a run interrupted, killed, or stopped by a
    /// full disk; not one that completed or whose integration failed (it would fail again).
    #[serde(default)]
    pub resumable: bool,
    /// Simulated time of the last checkpoint (s), if one was written.
    #[serde(default)]
    pub checkpoint_t: Option<f64>,
    /// How many times the run was resumed.
    #[serde(default)]
    pub resumes: u32,
    /// Scene file.
    pub scene_file: String,
    /// Scene name.
    pub scene_name: Option<String>,
    /// The scene table after overrides.
    pub scene: serde_json::Value,
    /// Integration options in force.
    pub options: serde_json::Value,
    /// Simulated end time asked for (s).
    pub t_end: f64,
    /// Simulated time reached (s).
    pub t_reached: f64,
    /// Solver counters.
    pub solver: Stats,
    /// Wall time of the integration (s).
    pub wall_time_s: f64,
    /// Samples written.
    pub samples: u64,
    /// Channels written (besides time).
    pub channels: usize,
    /// Number of state entries.
    pub state_len: usize,
}

/// Why a run did not complete.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The scene is wrong.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// Output could not be written.
    #[error("cannot write output in {dir}: {source}")]
    Io {
        /// output directory
        dir: String,
        /// cause
        source: std::io::Error,
    },
    /// The run folder is held by another run, or cannot be set up.
    #[error(transparent)]
    Folder(#[from] RunDirError),
    /// The folder holds no run that can be resumed.
    #[error("{0}")]
    NotResumable(String),
    /// The run was interrupted (a stop request); its checkpoint resumes it.
    #[error(
        "interrupted at t = {t:.6e} s; everything so far is kept in {dir}; continue with `raceway resume {dir}`"
    )]
    Interrupted {
        /// time reached
        t: f64,
        /// output directory
        dir: String,
        /// the summary written
        summary: Box<RunSummary>,
    },
    /// The records could not be written (a full disk); what was written loads, and the run
    /// resumes from its last checkpoint once there is room.
    #[error("{message}")]
    Output {
        /// what failed, naming the file and the bytes needed
        message: String,
        /// time reached
        t: f64,
        /// output directory
        dir: String,
        /// the summary written
        summary: Box<RunSummary>,
    },
    /// The integration stopped; the summary (also on disk) says where.
    #[error("{message}\n  everything recorded up to t = {t:.6e} s is kept in {dir}")]
    Solver {
        /// description naming the body and DOF
        message: String,
        /// time reached
        t: f64,
        /// output directory
        dir: String,
        /// the summary written
        summary: Box<RunSummary>,
    },
}

/// Absolute tolerance and blow-up limit of every state entry, from the scene options.
pub fn tolerances(model: &Model, sim: &SimulationOptions) -> (Vec<f64>, Vec<f64>) {
    let classes = &model.structure.layout.classes;
    (classes.iter().map(|&c| sim.atol.of(c)).collect(), classes.iter().map(|&c| sim.limits.of(c)).collect())
}

/// Create the integrator the options ask for, starting at (0, y0).
pub fn make_integrator(
    model: &mut Model,
    sim: &SimulationOptions,
    y0: &[f64],
) -> Result<Integrator, SolverError> {
    let (atol, limits) = tolerances(model, sim);
    Ok(match sim.method {
        Method::Dopri5 => Integrator::Dopri5(Box::new(Dopri5::new(
            model,
            0.0,
            y0,
            Dopri5Options {
                rtol: sim.rtol,
                atol,
                limits,
                h0: sim.step.map(|h| h.value()),
                h_max: sim.max_step.map_or(f64::INFINITY, |h| h.value()),
                h_min: sim.min_step.map_or(DEFAULT_MIN_STEP, |h| h.value()),
            },
        )?)),
        Method::Rk4 => {
            Integrator::Rk4(Box::new(Rk4::new(model, 0.0, y0, sim.step.map_or(1e-5, |h| h.value()), limits)?))
        }
    })
}

/// The model a run integrates and its initial state: the scene's initial state, or the static
/// equilibrium it asks for (with free bodies, solved on the quasi-static equivalent and the model
/// rebuilt there). `model` is the scene's simulation build.
pub fn start(scene: &LoadedScene, mut model: Model) -> Result<(Model, Vec<f64>), SceneError> {
    let sim = &scene.scene.simulation;
    let y0 = match sim.initial_state {
        crate::scene::InitialState::AsGiven => model.initial_state(),
        crate::scene::InitialState::StaticEquilibrium if !model.structure.rigid.is_empty() => {
            // Free bodies (a dynamic bearing's balls and cage): solve the equilibrium of the
            // quasi-static equivalent, then rebuild with the flexible bodies there (components
            // place their own bodies for it, e.g. balls for their ring's displacement).
            let w0 = model.structure.speeds.first().map_or(0.0, |p| p.at(0.0).speed);
            let mut quasi = scene.build_for(BuildPurpose::Analysis, &[])?;
            let y = crate::analysis::static_equilibrium(&mut quasi, w0, false).map_err(|e| {
                scene.error(
                    "simulation.initial_state",
                    format!("cannot start from the static equilibrium (of the quasi-static model): {e}"),
                )
            })?;
            model = scene.build_at(BuildPurpose::Simulation, &quasi, &y)?;
            model.initial_state()
        }
        crate::scene::InitialState::StaticEquilibrium => {
            // the analysis sets every speed profile constant: keep the scene's and restore them
            let speeds = model.structure.speeds.clone();
            let w0 = speeds.first().map_or(0.0, |p| p.at(0.0).speed);
            let y = crate::analysis::static_equilibrium(&mut model, w0, false).map_err(|e| {
                scene.error(
                    "simulation.initial_state",
                    format!("cannot start from the static equilibrium: {e}"),
                )
            });
            model.structure.speeds = speeds;
            y?
        }
    };
    Ok((model, y0))
}

impl RunError {
    /// The summary the run left on disk, for a run that started.
    pub fn summary(&self) -> Option<&RunSummary> {
        match self {
            RunError::Interrupted { summary, .. }
            | RunError::Output { summary, .. }
            | RunError::Solver { summary, .. } => Some(summary),
            _ => None,
        }
    }
}

/// The scene table as it runs: overrides applied, and the duration of `duration` if given.
fn resolved_table(scene: &LoadedScene, duration: Option<f64>) -> toml::Table {
    let mut table = scene.table.clone();
    if let Some(d) = duration
        && let Some(toml::Value::Table(sim)) = table.get_mut("simulation")
    {
        sim.insert("duration".into(), toml::Value::String(format!("{d} s")));
    }
    table
}

/// Run a loaded scene to its end time in a fresh run folder.
///
/// Scene mistakes (including a model that cannot be built or started, and outputs beyond the
/// scene's caps) are reported before the folder is touched; a folder held by another run is
/// refused; the outputs of an earlier run there are removed.
pub fn run(scene: &LoadedScene, opts: RunOptions) -> Result<RunSummary, RunError> {
    let sim = &scene.scene.simulation;
    let out = &scene.scene.output;
    let t_end = opts.duration.unwrap_or(sim.duration.value());
    if !(t_end > 0.0 && t_end.is_finite()) {
        return Err(scene.error("simulation.duration", "the duration must be positive").into());
    }
    let model = scene.build()?;
    let channels =
        select_channels(&model.channels(), &out.channels).map_err(|m| scene.error("output.channels", m))?;
    let estimate = OutputEstimate::new(out, t_end, channels.len() + 1);
    estimate.check_cap(scene)?;
    let (model, y0) = start(scene, model)?;
    let table = resolved_table(scene, opts.duration);
    let scene_text =
        toml::to_string(&table).map_err(|e| scene.error("", format!("cannot write the scene back: {e}")))?;

    let dir = RunDir::acquire(&opts.out_dir, true)?;
    let summary = RunSummary {
        status: "running".into(),
        message: None,
        resumable: true,
        checkpoint_t: None,
        resumes: 0,
        scene_file: scene.file.clone(),
        scene_name: scene.scene.name.clone(),
        scene: serde_json::to_value(&table).unwrap_or_default(),
        options: serde_json::to_value(sim).unwrap_or_default(),
        t_end,
        t_reached: 0.0,
        solver: Stats::default(),
        wall_time_s: 0.0,
        samples: 0,
        channels: channels.len(),
        state_len: model.state_len(),
    };
    let io =
        |e: std::io::Error, name: &str| RunError::Io { dir: dir.file(name).display().to_string(), source: e };
    dir.write_atomic("scene.toml", scene_text.as_bytes()).map_err(|e| io(e, "scene.toml"))?;
    let declared =
        ModelDeclarations { version: ModelDeclarations::VERSION, components: model.declarations.clone() };
    let declared = serde_json::to_vec_pretty(&declared).expect("declarations serialise");
    dir.write_atomic("model.json", &declared).map_err(|e| io(e, "model.json"))?;
    driver::write_summary(&dir, &summary).map_err(|e| io(e, "summary.json"))?;
    let mut model = model;
    let integ = make_integrator(&mut model, sim, &y0);
    let space = estimate.check_space(&dir, 0);
    let recorder = space.as_ref().ok().map(|()| {
        Recorder::create(
            &dir,
            channels,
            out.rate.value(),
            out.start.map_or(0.0, |t| t.value()),
            model.state_len(),
        )
    });
    let fingerprint = Fingerprint::new(&scene_text, &model.structure.layout.names);
    let mut d = Driver::new(dir, model, summary, fingerprint, scene);
    space.map_err(|m| d.no_space(m))?;
    let integ = integ.map_err(|e| d.fail_at_start(e))?;
    let recorder = recorder.expect("made when there is space").map_err(|e| d.output_failed(&e, &estimate))?;
    d.run(integ, recorder, true, opts.progress, opts.stop, &estimate)
}

/// Options of a resumed run.
#[derive(Default)]
pub struct ResumeOptions<'a> {
    /// Called about ten times a second with the progress.
    pub progress: Option<&'a mut dyn FnMut(Progress)>,
    /// Stop request, as for [`RunOptions::stop`].
    pub stop: Option<&'a AtomicBool>,
}

/// Read `DIR/summary.json`.
///
/// # Errors
/// It is missing or is not a run summary.
pub fn read_summary(dir: &Path) -> Result<RunSummary, String> {
    let p = dir.join("summary.json");
    let text = std::fs::read_to_string(&p)
        .map_err(|e| format!("{} holds no run ({}: {e})", dir.display(), p.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{} is not a run summary: {e}", p.display()))
}

/// Continue the run in `dir` (killed, interrupted, or stopped by a full disk) from its last
/// checkpoint, or from its start when it wrote none. The records it then writes are bit for bit
/// those of an uninterrupted run. A completed run is left as it is and its summary returned.
///
/// # Errors
/// The folder is held by another run, holds no resumable run (a failed integration would fail
/// again), its scene no longer loads, or its checkpoint belongs to another scene or build.
pub fn resume(dir: &Path, opts: ResumeOptions) -> Result<RunSummary, RunError> {
    let folder = RunDir::acquire(dir, false)?;
    let previous = read_summary(dir).map_err(RunError::NotResumable)?;
    match previous.status.as_str() {
        "completed" => return Ok(previous),
        _ if !previous.resumable => {
            return Err(RunError::NotResumable(format!(
                "the run in {} {} and cannot be resumed ({}): change the scene and start a new run",
                dir.display(),
                previous.status,
                previous.message.as_deref().unwrap_or("no message")
            )));
        }
        _ => {}
    }
    let scene_path = dir.join("scene.toml");
    let scene_text = std::fs::read_to_string(&scene_path)
        .map_err(|e| RunError::NotResumable(format!("cannot read {}: {e}", scene_path.display())))?;
    let scene =
        LoadedScene::from_str(&scene_text, &scene_path.display().to_string(), dir.to_path_buf(), &[])?;
    let sim = &scene.scene.simulation;
    let out = &scene.scene.output;
    let model = scene.build()?;
    let channels =
        select_channels(&model.channels(), &out.channels).map_err(|m| scene.error("output.channels", m))?;
    let (mut model, y0) = start(&scene, model)?;
    let estimate = OutputEstimate::new(out, previous.t_end, channels.len() + 1);
    let fingerprint = Fingerprint::new(&scene_text, &model.structure.layout.names);
    let checkpoint = match Checkpoint::read(&folder.file("checkpoint.bin")) {
        Ok(c) => Some(c),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => {
            return Err(RunError::NotResumable(format!("{}: {e}", folder.file("checkpoint.bin").display())));
        }
    };
    if let Some(c) = &checkpoint
        && let Some(why) = fingerprint.mismatch(&c.fingerprint)
    {
        return Err(RunError::NotResumable(format!(
            "the checkpoint in {} cannot continue this run: {why}",
            dir.display()
        )));
    }
    let mut summary = previous;
    summary.status = "running".into();
    summary.message = None;
    summary.resumes += 1;
    let integ = make_integrator(&mut model, sim, &y0);
    let rows = checkpoint.as_ref().map_or(0, |c| c.rows);
    let space = estimate.check_space(&folder, rows);
    let rate_start = (out.rate.value(), out.start.map_or(0.0, |t| t.value()));
    let recorder = space.as_ref().ok().map(|()| match &checkpoint {
        Some(c) => {
            Recorder::resume(&folder, channels, rate_start, model.state_len(), (c.next_sample, c.rows))
        }
        None => Recorder::create(&folder, channels, rate_start.0, rate_start.1, model.state_len()),
    });
    let mut d = Driver::new(folder, model, summary, fingerprint, &scene);
    space.map_err(|m| d.no_space(m))?;
    let mut integ = integ.map_err(|e| d.fail_at_start(e))?;
    if let Some(c) = &checkpoint {
        integ.restore(&c.solver).map_err(RunError::NotResumable)?;
        d.restore_counters(c);
    }
    let recorder = recorder.expect("made when there is space").map_err(|e| d.output_failed(&e, &estimate))?;
    d.run(integ, recorder, checkpoint.is_none(), opts.progress, opts.stop, &estimate)
}

/// How long a run waits between checkpoints.
fn checkpoint_interval(scene: &LoadedScene) -> Duration {
    Duration::from_secs_f64(scene.scene.output.checkpoint.value().clamp(1e-3, 1e9))
}
