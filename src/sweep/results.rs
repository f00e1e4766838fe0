//! What the components derive from a completed run's record
//! ([`raceway_core::model::Component::run_results`]: the ball bearing's rating life along the
//! run), read from a run directory: the run's `metrics.json` (`components`), the report's
//! declared result tables and curves, and a sweep's `sweep.csv` (one column per number) all
//! take it from here, so the front end names no plugin's key.

use crate::plot::run_data::RunData;
use anyhow::{Context as _, Result, anyhow};
use raceway_core::model::RunRecord;
use raceway_core::scene::LoadedScene;
use serde_json::{Map, Value};
use std::path::Path;

/// Each deriving component's name and its object, or its error as text.
pub type RunResults = Vec<(String, Result<Value, String>)>;

/// The scene of run folder `dir` as it ran: `DIR/scene.toml`, with the directory of the scene
/// file named in `summary` (the parsed `summary.json`) as the base of relative paths.
///
/// # Errors
/// No `scene.toml` (a run folder written before runs kept their scene), or one that does not load.
pub fn load_run_scene(dir: &Path, summary: &Value) -> Result<LoadedScene> {
    let path = dir.join("scene.toml");
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!("cannot read {} (a run folder written before runs kept their scene)", path.display())
    })?;
    let file = summary.get("scene_file").and_then(|v| v.as_str()).unwrap_or("scene");
    let base = Path::new(file).parent().map(Path::to_path_buf).unwrap_or_default();
    let name = format!("{} (as run)", path.display());
    LoadedScene::from_str(&text, &name, base, &[])
        .map_err(|e| anyhow!("{e}"))
        .context("the scene does not load")
}

/// What the components of `loaded` derive from the record `run` (channels by exact name).
pub fn run_results(run: &RunData, loaded: &LoadedScene) -> RunResults {
    let time = run.time();
    let channel = |name: &str| run.columns().iter().position(|c| c.name == name).map(|i| run.column(i));
    loaded.run_results(&RunRecord { time: &time, channel: &channel })
}

/// [`run_results`] of the run directory `dir`, its scene loaded from the folder.
///
/// # Errors
/// An unreadable run directory, summary or scene.
pub fn run_results_in(dir: &Path) -> Result<RunResults> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
    let summary: Value =
        serde_json::from_str(&text).with_context(|| format!("{} is not a run summary", path.display()))?;
    let loaded = load_run_scene(dir, &summary)?;
    Ok(run_results(&RunData::open(dir)?, &loaded))
}

/// The results as one object by component name; an error becomes `{"error": "..."}`.
pub fn results_object(results: &RunResults) -> Value {
    let mut m = Map::new();
    for (name, r) in results {
        let v = match r {
            Ok(v) => v.clone(),
            Err(e) => serde_json::json!({ "error": e }),
        };
        m.insert(name.clone(), v);
    }
    Value::Object(m)
}

/// The numbers of [`results_object`] that are not inside an array, as
/// (`<component>.<key>.<key>`, value) in object order: the columns a sweep adds. `null` is NaN.
pub fn scalar_columns(object: &Value) -> Vec<(String, f64)> {
    fn walk(prefix: &str, v: &Value, out: &mut Vec<(String, f64)>) {
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    let p = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                    walk(&p, x, out);
                }
            }
            Value::Number(n) => out.push((prefix.to_string(), n.as_f64().unwrap_or(f64::NAN))),
            Value::Null => out.push((prefix.to_string(), f64::NAN)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    walk("", object, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalar_columns_flatten_numbers_and_leave_arrays_and_text() {
        let o = serde_json::json!({"left": {"life": {"a": 1.5, "b": null, "note": "x", "along": {"t": [1, 2]}}},
                                   "right": {"error": "bad"}});
        let c = scalar_columns(&o);
        assert_eq!(c.len(), 2);
        assert_eq!(c[0], ("left.life.a".to_string(), 1.5));
        assert_eq!(c[1].0, "left.life.b");
        assert!(c[1].1.is_nan());
    }
}
