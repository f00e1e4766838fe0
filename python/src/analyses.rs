//! The rotordynamic analyses and the quasi-static bearing solution, through the functions the
//! CLI commands call (`raceway::cli::analyses`, `raceway::cli::quasistatic`).

use crate::{SceneSpec, to_py};
use numpy::ndarray::{Array1, Array3};
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray3};
use pyo3::prelude::*;
use raceway::cli::analyses::{campbell_result, modal_result, static_of, unbalance_result};
use raceway::cli::quasistatic::quasistatic_of;
use serde_json::json;

fn pretty(v: &serde_json::Value) -> String {
    serde_json::to_string_pretty(v).expect("JSON of numbers and strings")
}

/// Modal analysis: (the JSON `raceway modal --json` prints, shapes (modes, nodes, 5) complex,
/// details JSON {nodes, node_x, eigenvalues [[re, im]], rigid_body_roots, divergent_roots}).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn modal<'py>(
    py: Python<'py>,
    scene: SceneSpec,
    speed: &str,
    modes: usize,
    lateral: bool,
) -> PyResult<(String, Bound<'py, PyArray3<Complex64>>, String)> {
    let r = py
        .detach(|| scene.load().and_then(|l| modal_result(&l, speed, lateral)))
        .map_err(|e| to_py(py, e))?;
    let kept: Vec<_> = r.modes.iter().take(modes).collect();
    let n = r.nodes.len();
    let mut shapes = Array3::<Complex64>::zeros((kept.len(), n, 5));
    for (k, m) in kept.iter().enumerate() {
        for (i, s) in m.shape.iter().enumerate().take(n) {
            for (j, v) in s.iter().enumerate() {
                shapes[[k, i, j]] = *v;
            }
        }
    }
    let details = json!({
        "nodes": r.nodes,
        "node_x": r.node_x,
        "eigenvalues": kept.iter().map(|m| [m.eigenvalue.re, m.eigenvalue.im]).collect::<Vec<_>>(),
        "rigid_body_roots": r.rigid_body_roots,
        "divergent_roots": r.divergent_roots,
    });
    Ok((pretty(&r.to_json(modes)), shapes.into_pyarray(py), details.to_string()))
}

/// Campbell diagram: (campbell.csv text, criticals.json text, JSON {speeds_rpm, frequency_hz,
/// damping_ratio, whirl} with one row per speed).
#[pyfunction]
fn campbell(
    py: Python<'_>,
    scene: SceneSpec,
    speeds: &str,
    modes: usize,
    orders: Vec<f64>,
    max_damping_ratio: f64,
) -> PyResult<(String, String, String)> {
    let c = py
        .detach(|| scene.load().and_then(|l| campbell_result(&l, speeds, modes, &orders, max_damping_ratio)))
        .map_err(|e| to_py(py, e))?;
    let rows =
        |f: &dyn Fn(&raceway_core::analysis::Mode) -> serde_json::Value| -> Vec<Vec<serde_json::Value>> {
            c.points.iter().map(|p| p.modes.iter().take(c.modes).map(f).collect()).collect()
        };
    let table = json!({
        "speeds_rpm": c.speeds_rpm,
        "frequency_hz": rows(&|m| json!(m.frequency_hz)),
        "damping_ratio": rows(&|m| json!(m.damping_ratio)),
        "whirl": rows(&|m| json!(m.whirl.as_str())),
    });
    Ok((c.to_csv(), pretty(&c.criticals_json()) + "\n", table.to_string()))
}

/// Unbalance response: (response.csv text, node name, speeds (rpm), u_y, u_z complex (m)).
#[pyfunction]
#[allow(clippy::type_complexity)]
fn unbalance<'py>(
    py: Python<'py>,
    scene: SceneSpec,
    speeds: &str,
    node: &str,
) -> PyResult<(
    String,
    String,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<Complex64>>,
    Bound<'py, PyArray1<Complex64>>,
)> {
    let r = py
        .detach(|| scene.load().and_then(|l| unbalance_result(&l, speeds, node)))
        .map_err(|e| to_py(py, e))?;
    Ok((
        r.to_csv(),
        r.node.clone(),
        Array1::from(r.speeds_rpm.clone()).into_pyarray(py),
        Array1::from(r.y.clone()).into_pyarray(py),
        Array1::from(r.z.clone()).into_pyarray(py),
    ))
}

/// Static deflection: (the JSON `raceway static --json` prints, static.csv text).
#[pyfunction]
fn statics(py: Python<'_>, scene: SceneSpec, speed: &str) -> PyResult<(String, String)> {
    let (r, v, _) =
        py.detach(|| scene.load().and_then(|l| static_of(&l, speed))).map_err(|e| to_py(py, e))?;
    let text = serde_json::to_string_pretty(&v).map_err(|e| to_py(py, e.into()))?;
    Ok((text, r.to_csv()))
}

/// Quasi-static bearing equilibrium: the JSON `raceway quasistatic --json` prints.
#[pyfunction]
#[pyo3(signature = (scene, bearing=None, speed=None, traction=false))]
fn quasistatic(
    py: Python<'_>,
    scene: SceneSpec,
    bearing: Option<String>,
    speed: Option<String>,
    traction: bool,
) -> PyResult<String> {
    let v = py
        .detach(|| {
            scene.load().and_then(|l| quasistatic_of(&l, bearing.as_deref(), speed.as_deref(), traction))
        })
        .map_err(|e| to_py(py, e))?;
    Ok(pretty(&v))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(modal, m)?)?;
    m.add_function(wrap_pyfunction!(campbell, m)?)?;
    m.add_function(wrap_pyfunction!(unbalance, m)?)?;
    m.add_function(wrap_pyfunction!(statics, m)?)?;
    m.add_function(wrap_pyfunction!(quasistatic, m)?)?;
    Ok(())
}
