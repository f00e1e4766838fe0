//! Runs and sweeps in a worker thread while the calling thread, without the GIL, watches for
//! Ctrl-C (Python's signal check every 50 ms sets the library's stop flag, as the CLI's signal
//! handler does) and hands the progress to a Python callable.

use crate::{SceneSpec, py_error, to_py};
use numpy::ndarray::Array1;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use raceway::sweep::{self, Event, RunConfig, SweepSpec};
use raceway_core::sim::{self, RunError, RunOptions};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How often the waiting thread checks for Ctrl-C and reports progress.
const POLL: Duration = Duration::from_millis(50);

/// Runs `work` in a thread; meanwhile checks Python's signals and calls `progress(fraction,
/// message)` with what `work` last put in the shared cell. Returns what `work` returned and the
/// Python error (KeyboardInterrupt, or one raised by `progress`) that stopped it, if any.
fn supervise<T: Send>(
    py: Python<'_>,
    progress: Option<&Py<PyAny>>,
    work: impl FnOnce(&AtomicBool, &Mutex<Option<(f64, String)>>) -> T + Send,
) -> (T, Option<PyErr>) {
    let stop = AtomicBool::new(false);
    let shared = Mutex::new(None);
    py.detach(|| {
        std::thread::scope(|s| {
            let handle = s.spawn(|| work(&stop, &shared));
            let mut raised = None;
            while !handle.is_finished() {
                std::thread::sleep(POLL);
                if raised.is_some() {
                    continue;
                }
                let now = shared.lock().unwrap_or_else(|e| e.into_inner()).take();
                Python::attach(|py| {
                    let mut r = py.check_signals();
                    if let (Ok(()), Some(cb), Some((f, m))) = (&r, progress, now) {
                        r = cb.call1(py, (f, m)).map(|_| ());
                    }
                    if let Err(e) = r {
                        stop.store(true, Ordering::SeqCst);
                        raised = Some(e);
                    }
                });
            }
            let out = handle.join().unwrap_or_else(|p| std::panic::resume_unwind(p));
            (out, raised)
        })
    })
}

/// The entry named in a solver message (its first `…` quote), as `RunFailed.state_entry`.
fn named_entry(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(message[start..start + len].to_string())
}

/// `raceway run`: integrates the scene into `out`, writes `metrics.json` as the CLI does, and
/// returns the summary JSON. A failure raises `RunFailed`, an interruption `RunInterrupted`.
#[pyfunction]
#[pyo3(signature = (scene, out, duration=None, progress=None))]
fn run(
    py: Python<'_>,
    scene: SceneSpec,
    out: String,
    duration: Option<String>,
    progress: Option<Py<PyAny>>,
) -> PyResult<String> {
    let duration =
        duration.as_deref().map(raceway::cli::parse_duration).transpose().map_err(|e| to_py(py, e))?;
    let loaded = scene.load().map_err(|e| to_py(py, e))?;
    drop(loaded); // the scene is checked here; the worker loads its own copy
    let out_dir = PathBuf::from(&out);
    let (result, raised) = supervise(py, progress.as_ref(), |stop, shared| {
        let loaded = scene.load().map_err(|e| RunError::NotResumable(format!("{e:#}")))?;
        let mut cb = |p: sim::Progress| {
            let msg = format!("t = {:.4} / {:.4} s  steps {}", p.t, p.t_end, p.stats.steps);
            *shared.lock().unwrap_or_else(|e| e.into_inner()) = Some((p.t / p.t_end, msg));
        };
        let options =
            RunOptions { out_dir: out_dir.clone(), duration, progress: Some(&mut cb), stop: Some(stop) };
        let r = sim::run(&loaded, options);
        if r.is_ok()
            && let Err(e) = raceway::report::metrics::write_metrics(&out_dir)
        {
            eprintln!("warning: no metrics.json: {e:#}");
        }
        r
    });
    match result {
        Ok(summary) => Ok(serde_json::to_string(&summary).expect("a summary serialises")),
        Err(RunError::Interrupted { t, dir, summary }) => {
            let cause = raised.map(|e| e.to_string());
            Err(py_error(
                py,
                "_interrupted",
                (
                    format!("interrupted at t = {t:.6e} s; resume with `raceway resume {dir}`"),
                    t,
                    dir,
                    serde_json::to_string(&summary).ok(),
                    cause,
                ),
            ))
        }
        Err(
            RunError::Solver { message, t, dir, summary } | RunError::Output { message, t, dir, summary },
        ) => {
            let entry = named_entry(&message);
            Err(py_error(py, "_run_failed", (message, t, dir, entry, serde_json::to_string(&summary).ok())))
        }
        Err(RunError::Scene(e)) => Err(to_py(py, e.into())),
        Err(e) => Err(py_error(py, "_error", (format!("cannot run {}: {e}", scene.file),))),
    }
}

/// `metrics.json`'s content for a run folder (what `raceway run` writes), as JSON text.
#[pyfunction]
fn metrics(py: Python<'_>, dir: &str) -> PyResult<String> {
    let v = raceway::report::metrics::run_metrics(Path::new(dir)).map_err(|e| to_py(py, e))?;
    Ok(v.to_string())
}

/// The Hann amplitude spectrum (mean removed) of a channel of a run folder, as a sweep takes it.
#[pyfunction]
#[allow(clippy::type_complexity)]
fn spectrum<'py>(
    py: Python<'py>,
    dir: &str,
    channel: &str,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
    let mut a = sweep::metrics::analyse(Path::new(dir), &[channel.to_string()]).map_err(|e| to_py(py, e))?;
    let s = a.spectra.remove(0);
    Ok((Array1::from(s.frequencies).into_pyarray(py), Array1::from(s.amplitudes).into_pyarray(py)))
}

/// `raceway sweep SCENE --out OUT ...` with the scene file `path` (the Python scene's own
/// file, or its text written out). Returns JSON {cases, failed: [[index, label, message]], files}.
#[pyfunction]
#[pyo3(signature = (path, sets, out, speeds, varies, duration=None, settle=None, channels=vec![], waterfall=None, jobs=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn sweep_run(
    py: Python<'_>,
    path: String,
    sets: Vec<String>,
    out: String,
    speeds: String,
    varies: Vec<String>,
    duration: Option<String>,
    settle: Option<String>,
    channels: Vec<String>,
    waterfall: Option<String>,
    jobs: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<String> {
    let spec = SweepSpec { scene: path.into(), speeds, varies, sets, duration, settle, channels, waterfall };
    let planned = sweep::plan(&spec).map_err(|e| to_py(py, e))?;
    let total = planned.plan.cases.len();
    let (result, raised) = supervise(py, progress.as_ref(), |stop, shared| {
        let report = |e: Event| {
            if let Event::Finished { done, total, .. } = e {
                *shared.lock().unwrap_or_else(|e| e.into_inner()) =
                    Some((done as f64 / total as f64, format!("{done}/{total} cases")));
            }
        };
        let config = RunConfig {
            out: PathBuf::from(&out),
            jobs,
            shard: None,
            resume: false,
            stop: Some(stop),
            report: &report,
        };
        sweep::run(&planned, &config)
    });
    if let Some(e) = raised {
        return Err(e);
    }
    let o = result.map_err(|e| to_py(py, e))?;
    if o.interrupted > 0 {
        return Err(py_error(
            py,
            "_error",
            (format!("the sweep was interrupted: {} of {total} cases unfinished", o.interrupted),),
        ));
    }
    Ok(serde_json::json!({"cases": o.cases, "failed": o.failed, "files": o.files}).to_string())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(metrics, m)?)?;
    m.add_function(wrap_pyfunction!(spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_run, m)?)?;
    Ok(())
}
