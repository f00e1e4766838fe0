//! One simulation run from a loaded scene: build the model, integrate to the end time while
//! the recorder samples through dense output, and write `summary.json` whatever happens (a
//! failed run keeps everything recorded up to the failure).

use crate::model::{BuildPurpose, Model};
use crate::record::{Recorder, select_channels};
use crate::scene::{LoadedScene, Method, SceneError, SimulationOptions};
use crate::solver::{Dopri5, Dopri5Options, Integrator, Rk4, SolverError, Stats};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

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
}

/// What `summary.json` holds.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    /// "completed" or "failed".
    pub status: String,
    /// Failure message, if any.
    pub message: Option<String>,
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
                h_min: sim.min_step.map_or(0.0, |h| h.value()),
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
            model = scene.build_for(BuildPurpose::Simulation, &quasi.flex_displacements(&y))?;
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

/// Run a loaded scene to its end time.
pub fn run(scene: &LoadedScene, opts: RunOptions) -> Result<RunSummary, RunError> {
    let model = scene.build()?;
    let sim = &scene.scene.simulation;
    let out = &scene.scene.output;
    let t_end = opts.duration.unwrap_or(sim.duration.value());
    if t_end.is_nan() || t_end <= 0.0 {
        return Err(scene.error("simulation.duration", "the duration must be positive").into());
    }
    let channels =
        select_channels(&model.channels(), &out.channels).map_err(|m| scene.error("output.channels", m))?;
    let io_err = |dir: &Path| {
        let dir = dir.display().to_string();
        move |source| RunError::Io { dir: dir.clone(), source }
    };
    let dir = opts.out_dir.clone();
    let mut recorder = Recorder::create(
        &dir,
        channels,
        out.rate.value(),
        out.start.map_or(0.0, |t| t.value()),
        model.state_len(),
    )
    .map_err(io_err(&dir))?;

    let (mut model, y0) = start(scene, model)?;
    let started = Instant::now();
    let names = model.structure.layout.names.clone();
    let units = model.structure.layout.units.clone();
    let mut summary = RunSummary {
        status: "running".into(),
        message: None,
        scene_file: scene.file.clone(),
        scene_name: scene.scene.name.clone(),
        scene: serde_json::to_value(&scene.table).unwrap_or_default(),
        options: serde_json::to_value(sim).unwrap_or_default(),
        t_end,
        t_reached: 0.0,
        solver: Stats::default(),
        wall_time_s: 0.0,
        samples: 0,
        channels: recorder.channels().len(),
        state_len: model.state_len(),
    };
    let mut progress = opts.progress;
    let mut last_report = Instant::now();
    let result: Result<(), SolverError> = (|| {
        let mut integ = make_integrator(&mut model, sim, &y0)?;
        // the sample at t = 0 (if recording starts there)
        {
            let y = integ.y().to_vec();
            recorder
                .sample(&mut model, 0.0, 0.0, &|_, out: &mut [f64]| out.copy_from_slice(&y))
                .map_err(|_| SolverError::NonFinite { t: 0.0, index: 0 })?;
        }
        while integ.t() < t_end {
            let step = integ.step(&mut model, t_end);
            summary.solver = integ.stats();
            summary.t_reached = integ.t();
            step?;
            let (tp, t) = (integ.t_prev(), integ.t());
            if let Err(e) = recorder.sample(&mut model, tp, t, &|ts, o: &mut [f64]| integ.dense(ts, o)) {
                summary.message = Some(format!("cannot write samples: {e}"));
                break;
            }
            if let Some(cb) = progress.as_mut()
                && last_report.elapsed() > Duration::from_millis(100)
            {
                cb(Progress { t, t_end, wall: started.elapsed(), stats: integ.stats() });
                last_report = Instant::now();
            }
        }
        if let Some(cb) = progress.as_mut() {
            cb(Progress { t: integ.t(), t_end, wall: started.elapsed(), stats: integ.stats() });
        }
        Ok(())
    })();
    summary.wall_time_s = started.elapsed().as_secs_f64();
    recorder.flush().map_err(io_err(&dir))?;
    summary.samples = recorder.rows();
    let failure = match (&result, &summary.message) {
        (Err(e), _) => Some(e.describe(&names, &units)),
        (Ok(()), Some(m)) => Some(m.clone()),
        _ => None,
    };
    summary.status = if failure.is_some() { "failed" } else { "completed" }.into();
    summary.message = failure.clone();
    let text = serde_json::to_string_pretty(&summary).expect("summary serialises") + "\n";
    std::fs::write(dir.join("summary.json"), text).map_err(io_err(&dir))?;
    match failure {
        Some(message) => Err(RunError::Solver {
            message,
            t: summary.t_reached,
            dir: dir.display().to_string(),
            summary: Box::new(summary),
        }),
        None => Ok(summary),
    }
}
