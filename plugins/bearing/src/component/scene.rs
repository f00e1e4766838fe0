//! The scene reader of bearings: the `angular_contact_ball_bearing` tables of a loaded scene as
//! components (for `raceway quasistatic`, reports and tests, which need the bearing without a
//! model).

use super::BallBearingComponent;
use raceway_core::scene::{LoadedScene, SceneError};

/// A bearing of a scene, with the scene key of its table.
#[derive(Clone, Debug)]
pub struct SceneBearing {
    /// Scene key, e.g. `component[2]`.
    pub key: String,
    /// The component.
    pub component: BallBearingComponent,
}

/// The `angular_contact_ball_bearing` components of a loaded scene, in scene order, with their
/// geometry checked (errors carry the file, line and key).
pub fn bearings_in(loaded: &LoadedScene) -> Result<Vec<SceneBearing>, SceneError> {
    let mut out = Vec::new();
    let Some(list) = loaded.table.get("component").and_then(toml::Value::as_array) else {
        return Ok(out);
    };
    for (i, v) in list.iter().enumerate() {
        let key = format!("component[{i}]");
        let Some(t) = v.as_table() else { continue };
        if t.get("type").and_then(toml::Value::as_str) != Some("angular_contact_ball_bearing") {
            continue;
        }
        let mut t = t.clone();
        t.remove("type");
        let component: BallBearingComponent =
            toml::Value::Table(t).try_into().map_err(|e: toml::de::Error| loaded.error(&key, e.message()))?;
        component
            .geometry()
            .and_then(|g| component.check_life_friction(&g))
            .and_then(|_| component.operating(0.0))
            .map_err(|e| loaded.error(&format!("{key}.{}", e.key), e.message))?;
        out.push(SceneBearing { key, component });
    }
    Ok(out)
}
