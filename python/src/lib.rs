//! The native module `raceway._native` of the Python package `raceway-dynamics`.
//!
//! Every function takes a scene as (`path` or `text`, `file`, `dir`, `sets`), loads it as the
//! CLI does (`LoadedScene::from_file` for a path, `from_str` for text, the `--set` overrides in
//! order) and calls the library function the CLI command calls, so that the results are the
//! CLI's bit for bit. Results cross to Python as the CLI's JSON text (floats round-trip exactly)
//! and, for complex mode shapes and responses, as numpy arrays. Errors become the exceptions of
//! `raceway/_errors.py`.

// Name every plugin crate so typetag registers their types in this module.
use raceway_bearing as _;
use raceway_tribology as _;

mod analyses;
mod run;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use raceway_core::scene::{LoadedScene, Override, SceneError};
use std::path::{Path, PathBuf};

/// A scene as Python holds it.
pub(crate) struct SceneSpec {
    pub path: Option<String>,
    pub text: Option<String>,
    pub file: String,
    pub dir: String,
    pub sets: Vec<String>,
}

impl SceneSpec {
    pub fn load(&self) -> Result<LoadedScene, anyhow::Error> {
        let overrides = self
            .sets
            .iter()
            .map(|s| Override::parse(s).map_err(anyhow::Error::msg))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(match (&self.path, &self.text) {
            (Some(p), _) => LoadedScene::from_file(Path::new(p), &overrides)?,
            (None, Some(t)) => LoadedScene::from_str(t, &self.file, PathBuf::from(&self.dir), &overrides)?,
            (None, None) => anyhow::bail!("a scene needs a path or a text"),
        })
    }
}

impl<'a, 'py> FromPyObject<'a, 'py> for SceneSpec {
    type Error = PyErr;
    fn extract(ob: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        Ok(SceneSpec {
            path: ob.getattr("_path")?.extract()?,
            text: ob.getattr("_text")?.extract()?,
            file: ob.getattr("_file")?.extract()?,
            dir: ob.getattr("_dir")?.extract()?,
            sets: ob.getattr("_sets")?.extract()?,
        })
    }
}

/// An instance of a class of `raceway._errors`, as a Python exception.
pub(crate) fn py_error<'py>(py: Python<'py>, class: &str, args: impl pyo3::call::PyCallArgs<'py>) -> PyErr {
    let made = py
        .import("raceway._errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.call1(args).map(|v| v.unbind()));
    match made {
        Ok(v) => PyErr::from_value(v.into_bound(py)),
        Err(e) => e,
    }
}

/// A library error as a Python exception: a scene error as `SceneError` (file, line, key),
/// anything else as `raceway.Error` with the CLI's message.
pub(crate) fn to_py(py: Python<'_>, e: anyhow::Error) -> PyErr {
    if let Some(s) = e.downcast_ref::<SceneError>() {
        return py_error(
            py,
            "_scene_error",
            (s.to_string(), s.file.clone(), s.line, s.key.clone(), s.from_override, s.message.clone()),
        );
    }
    py_error(py, "_error", (format!("{e:#}"),))
}

/// Checks that the scene loads (raises `SceneError` otherwise).
#[pyfunction]
fn check(py: Python<'_>, scene: SceneSpec) -> PyResult<()> {
    scene.load().map(|_| ()).map_err(|e| to_py(py, e))
}

/// The scene table after overrides, as JSON text.
#[pyfunction]
fn table_json(py: Python<'_>, scene: SceneSpec) -> PyResult<String> {
    let l = scene.load().map_err(|e| to_py(py, e))?;
    serde_json::to_string(&l.table).map_err(|e| PyValueError::new_err(e.to_string()))
}

/// What `raceway info` prints.
#[pyfunction]
fn info(py: Python<'_>, scene: SceneSpec) -> PyResult<String> {
    let l = scene.load().map_err(|e| to_py(py, e))?;
    raceway::cli::analyses::info_text(&l).map_err(|e| to_py(py, e))
}

/// A JSON value as TOML text: a whole document for an object (`Scene.from_dict`), an inline
/// value otherwise (`Scene.set` of a number, list or table).
#[pyfunction]
fn json_to_toml(json: &str, document: bool) -> PyResult<String> {
    let v: serde_json::Value =
        serde_json::from_str(json).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let err = |e: &dyn std::fmt::Display| PyValueError::new_err(format!("cannot write as TOML: {e}"));
    if document {
        let t: toml::Table = serde_json::from_value(v).map_err(|e| err(&e))?;
        toml::to_string(&t).map_err(|e| err(&e))
    } else {
        let t: toml::Value = serde_json::from_value(v).map_err(|e| err(&e))?;
        Ok(t.to_string())
    }
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(table_json, m)?)?;
    m.add_function(wrap_pyfunction!(info, m)?)?;
    m.add_function(wrap_pyfunction!(json_to_toml, m)?)?;
    analyses::register(m)?;
    run::register(m)?;
    Ok(())
}
