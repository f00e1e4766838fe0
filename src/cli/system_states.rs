//! `raceway static --json`'s bearing states: each bearing's quasi-static state at the system's
//! static solution (the components asked through `LoadedScene::operating_points_at` with the
//! solution's node and rigid-body displacements) and their warnings. A component that answers
//! at the solution marks its JSON `"at_system_solution": true` and lists `"warnings"`; a bearing
//! set answers with `"set": [...]`, one object per bearing; components that do not (other
//! plugins) are left out, so `bearings[].quasistatic` is null for them.

use anyhow::Result;
use raceway_core::analysis::StaticResult;
use raceway_core::scene::LoadedScene;
use serde_json::Value;

/// Each bearing's state JSON by bearing name.
pub type BearingStates = Vec<(String, Value)>;

/// The states by bearing name, and every warning as "bearing `NAME`: ...".
pub fn bearing_states(loaded: &LoadedScene, r: &StaticResult) -> Result<(BearingStates, Vec<String>)> {
    let solution = |name: &str| -> Option<[f64; 5]> {
        if let Some(i) = r.nodes.iter().position(|n| n == name) {
            return Some(r.displacement[i]);
        }
        let b = r.bodies.iter().find(|b| b.name == name)?;
        let d = b.displacement;
        Some([d[0], d[1], d[2], d[4], d[5]])
    };
    let omega = r.speed_rpm * std::f64::consts::PI / 30.0;
    let reports = loaded
        .operating_points_at(Some(omega), false, None, Some(&solution))
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut states = Vec::new();
    for rep in reports {
        let list = match rep.json.get("set").and_then(Value::as_array) {
            Some(set) => set.clone(),
            None => vec![rep.json],
        };
        states.extend(
            list.into_iter()
                .filter(|j| j["at_system_solution"] == Value::Bool(true))
                .filter_map(|j| Some((j.get("name")?.as_str()?.to_string(), j))),
        );
    }
    let warnings = states
        .iter()
        .flat_map(|(name, j)| {
            j["warnings"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .map(move |w| format!("bearing `{name}`: {w}"))
        })
        .collect();
    Ok((states, warnings))
}

/// The static result as JSON with `bearings[].quasistatic` (null where no state) and `warnings`.
pub fn static_json(r: &StaticResult, states: &[(String, Value)], warnings: &[String]) -> Result<Value> {
    let mut v = serde_json::to_value(r)?;
    if let Some(list) = v.get_mut("bearings").and_then(Value::as_array_mut) {
        for b in list {
            let name = b["name"].as_str().unwrap_or_default().to_string();
            b["quasistatic"] =
                states.iter().find(|(n, _)| *n == name).map_or(Value::Null, |(_, j)| j.clone());
        }
    }
    v["warnings"] = warnings.iter().map(|w| Value::String(w.clone())).collect();
    Ok(v)
}
