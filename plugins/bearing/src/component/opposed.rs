//! The tandem mistake between separate bearings: a preloaded angular-contact bearing needs a
//! bearing on its shaft that carries thrust the other way (or a deep-groove bearing, which
//! carries both), else the preload pushes the shaft off axially (`static` would settle far off,
//! a run blows up). Checked over the whole scene after the build (`Component::check_scene`):
//! every `angular_contact_ball_bearing` and every bearing a `ball_bearing_set` expands into,
//! grouped by shaft (the body of the node, `rotor` of `rotor.n3`).
//!
//! Another support named on the shaft's nodes (any other component or element naming
//! `SHAFT.…`, except gravity, unbalances and point forces) is taken to hold the shaft axially,
//! so the check then says nothing; a preload made by a spring on a sleeve is not a bearing
//! preload and is not checked here.

use super::{BallBearingComponent, BearingSetComponent};
use crate::prepared::Preload;
use raceway_core::model::BuildError;

/// (name, node, thrust sense, deep groove) of every ball bearing of the scene.
fn scene_bearings(scene: &toml::Table) -> Vec<(String, String, f64, bool)> {
    let mut out = Vec::new();
    let list = scene.get("component").and_then(toml::Value::as_array).cloned().unwrap_or_default();
    for v in list {
        let Some(mut t) = v.as_table().cloned() else { continue };
        let kind = t.remove("type").and_then(|k| k.as_str().map(str::to_string));
        let bearings = match kind.as_deref() {
            Some("angular_contact_ball_bearing") => {
                toml::Value::Table(t).try_into::<BallBearingComponent>().map(|c| vec![c]).unwrap_or_default()
            }
            Some("ball_bearing_set") => toml::Value::Table(t)
                .try_into::<BearingSetComponent>()
                .ok()
                .and_then(|s| s.bearings(None).ok())
                .unwrap_or_default(),
            _ => continue,
        };
        for c in bearings {
            let Some(node) = c.node.clone() else { continue };
            let deep = c.geometry.radial_clearance.is_some();
            out.push((c.name.clone(), node, c.thrust_direction.sense(), deep));
        }
    }
    out
}

/// Whether any other component or element names a node of `shaft` (an axial support the
/// check cannot judge).
fn other_support(scene: &toml::Table, shaft: &str) -> bool {
    fn names(v: &toml::Value, prefix: &str) -> bool {
        match v {
            toml::Value::String(s) => s.starts_with(prefix),
            toml::Value::Array(a) => a.iter().any(|x| names(x, prefix)),
            toml::Value::Table(t) => t.values().any(|x| names(x, prefix)),
            _ => false,
        }
    }
    let prefix = format!("{shaft}.");
    let skip = ["angular_contact_ball_bearing", "ball_bearing_set", "gravity", "unbalance", "point_force"];
    ["component", "element"].iter().any(|list| {
        scene.get(*list).and_then(toml::Value::as_array).into_iter().flatten().any(|v| {
            let kind = v.get("type").and_then(toml::Value::as_str).unwrap_or_default();
            !skip.contains(&kind) && names(v, &prefix)
        })
    })
}

impl BallBearingComponent {
    /// The tandem check of this bearing (module docs).
    pub(super) fn check_opposed(&self, scene: &toml::Table) -> Result<(), BuildError> {
        let preloaded =
            !matches!(self.preload(), Ok(Preload::None) | Err(_)) || self.spring.preload_shift.is_some();
        let (Some(node), false) = (&self.node, self.geometry.radial_clearance.is_some()) else {
            return Ok(());
        };
        if !preloaded {
            return Ok(());
        }
        let Some((shaft, _)) = node.rsplit_once('.') else { return Ok(()) };
        let sense = self.thrust_direction.sense();
        let on_shaft: Vec<_> = scene_bearings(scene)
            .into_iter()
            .filter(|(_, n, _, _)| n.rsplit_once('.').map(|p| p.0) == Some(shaft))
            .collect();
        if on_shaft.iter().any(|(_, _, s, deep)| *s != sense || *deep) || other_support(scene, shaft) {
            return Ok(());
        }
        let (dir, against) = if sense > 0.0 { ("+x", "-x") } else { ("-x", "+x") };
        let list: Vec<_> = on_shaft.iter().map(|(n, _, _, _)| format!("`{n}`")).collect();
        Err(BuildError::at(
            "preload",
            format!(
                "bearing `{}` is preloaded, but every ball bearing on shaft `{shaft}` ({}) carries thrust towards {dir} \
                 only: nothing holds the shaft towards {against}, so the preload has nothing to push against (the \
                 shaft would slide off axially). One of {} would need `thrust_direction = \"{against}\"` (mounted \
                 against it), or drop the preload",
                self.name,
                list.join(", "),
                list.join(", ")
            ),
        ))
    }
}
