//! What a report needs to know of the scene a run was made from: the scene rebuilt from
//! `summary.json` (its table after overrides), the rotor node to show, the spin-speed profiles,
//! the ball bearings with their geometry, and the first bending mode from a modal analysis.

use super::toml_text::to_toml;
use anyhow::{Context as _, Result, anyhow};
use raceway_bearing::BearingGeometry;
use raceway_bearing::component::bearings_in;
use raceway_core::analysis::{self, Whirl};
use raceway_core::joint::SpeedProfile;
use raceway_core::scene::LoadedScene;
use std::path::Path;

/// A rotor node whose displacements the report shows, and why it was chosen.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorNode {
    /// Channel prefix of the node, `rotor.n5`.
    pub node: String,
    /// The flexible body it belongs to, `rotor`.
    pub body: String,
    /// Why this node: `the disk of shaft \`rotor\``.
    pub what: String,
}

/// A ball bearing of the scene.
#[derive(Clone, Debug)]
pub struct Bearing {
    /// Component name (the prefix of its channels).
    pub name: String,
    /// Body of the node carrying the inner ring (`rotor` for `rotor.n1`).
    pub body: Option<String>,
    /// Dynamic (balls and cage as bodies) rather than the 5-DOF spring.
    pub dynamic: bool,
    /// Checked geometry.
    pub geometry: BearingGeometry,
}

/// The scene of a run, as far as it could be rebuilt.
#[derive(Debug, Default)]
pub struct SceneInfo {
    /// The scene as it ran; `None` when it could not be rebuilt (see `problems`).
    pub loaded: Option<LoadedScene>,
    /// Why parts of the scene are unknown.
    pub problems: Vec<String>,
    /// Rotor nodes to try, best first.
    pub rotor_candidates: Vec<RotorNode>,
    /// Spin-speed profile of each body that has one (`shaft`, `rigid_shaft`, ...).
    pub speeds: Vec<(String, SpeedProfile)>,
    /// The `angular_contact_ball_bearing` components.
    pub bearings: Vec<Bearing>,
}

impl SceneInfo {
    /// Rebuilds the scene from `summary` (the parsed `summary.json`): its `scene` table is
    /// written back as TOML and loaded with the scene file's directory as base. Nothing fails:
    /// what cannot be known is listed in `problems`.
    pub fn from_summary(summary: Option<&serde_json::Value>) -> Self {
        let mut info = SceneInfo::default();
        let Some(summary) = summary else {
            info.problems.push("summary.json is missing or unreadable: the scene is unknown".into());
            return info;
        };
        match load(summary) {
            Ok(l) => {
                info.read(&l);
                info.loaded = Some(l);
            }
            Err(e) => info.problems.push(format!("the scene cannot be rebuilt from summary.json: {e:#}")),
        }
        info
    }

    fn read(&mut self, loaded: &LoadedScene) {
        let components =
            loaded.table.get("component").and_then(|v| v.as_array()).cloned().unwrap_or_default();
        let mut with_disks = Vec::new();
        let mut rigid = Vec::new();
        let mut bare = Vec::new();
        for (i, c) in components.iter().enumerate() {
            let Some(t) = c.as_table() else { continue };
            let ty = t.get("type").and_then(|v| v.as_str()).unwrap_or("");
            let Some(name) = t.get("name").and_then(|v| v.as_str()) else { continue };
            if let Some(s) = t.get("speed") {
                match s.clone().try_into::<SpeedProfile>() {
                    Ok(p) => self.speeds.push((name.to_string(), p)),
                    Err(e) => self.problems.push(format!("component[{i}].speed: {}", e.message())),
                }
            }
            match ty {
                "shaft" => {
                    let disks = t.get("disks").and_then(|v| v.as_array()).cloned().unwrap_or_default();
                    let mut found = false;
                    for (k, d) in disks.iter().enumerate() {
                        let node =
                            d.get("node").and_then(|v| v.as_integer()).and_then(|n| usize::try_from(n).ok());
                        let node = node.or_else(|| {
                            let at = d.get("at")?.as_str()?;
                            node_at(loaded, name, at)
                        });
                        if let Some(n) = node {
                            let label = d
                                .get("name")
                                .and_then(|v| v.as_str())
                                .map(|s| format!(" `{s}`"))
                                .unwrap_or_default();
                            with_disks.push(RotorNode {
                                node: format!("{name}.n{n}"),
                                body: name.to_string(),
                                what: format!("node of disk {k}{label} of shaft `{name}`"),
                            });
                            found = true;
                        }
                    }
                    if !found {
                        let elements: i64 = t
                            .get("segments")
                            .and_then(|v| v.as_array())
                            .map(|s| s.iter().filter_map(|g| g.get("elements")?.as_integer()).sum())
                            .unwrap_or(0);
                        bare.push(RotorNode {
                            node: format!("{name}.n{}", elements.max(0) / 2),
                            body: name.to_string(),
                            what: format!("mid-span node of shaft `{name}` (it has no disk)"),
                        });
                    }
                }
                "rigid_shaft" => rigid.push(RotorNode {
                    node: format!("{name}.n0"),
                    body: name.to_string(),
                    what: format!("node of the rigid shaft `{name}`"),
                }),
                _ => {}
            }
        }
        self.rotor_candidates = with_disks.into_iter().chain(rigid).chain(bare).collect();
        match bearings_in(loaded) {
            Ok(list) => {
                for b in list {
                    match b.component.geometry() {
                        Ok(geometry) => self.bearings.push(Bearing {
                            name: b.component.name.clone(),
                            body: b
                                .component
                                .node
                                .as_deref()
                                .and_then(|n| n.rsplit_once('.'))
                                .map(|(b, _)| b.to_string()),
                            dynamic: b.component.dynamics.is_some(),
                            geometry,
                        }),
                        Err(e) => {
                            self.problems.push(format!("bearing `{}`: {}", b.component.name, e.message))
                        }
                    }
                }
            }
            Err(e) => self.problems.push(format!("the bearings cannot be read: {e}")),
        }
    }

    /// The speed profile of body `name`, if it has one.
    pub fn speed_of(&self, name: &str) -> Option<SpeedProfile> {
        self.speeds.iter().find(|(n, _)| n == name).map(|(_, p)| *p)
    }
}

/// The node of shaft `shaft` at axial position `at` (a length such as "250 mm"), from the built
/// model's node positions (within 1 µm).
fn node_at(loaded: &LoadedScene, shaft: &str, at: &str) -> Option<usize> {
    let x = raceway_core::units::Length::parse(at).ok()?.value();
    let model = loaded.build().ok()?;
    let body = model.structure.flex.iter().find(|f| f.name == shaft)?;
    body.nodes.iter().position(|n| (n.position.x - x).abs() <= 1e-6)
}

/// The scene of `summary.json` as it ran.
fn load(summary: &serde_json::Value) -> Result<LoadedScene> {
    let table = summary
        .get("scene")
        .and_then(|v| v.as_object())
        .ok_or_else(|| anyhow!("it holds no `scene` table"))?;
    let text = to_toml(table)?;
    let file = summary.get("scene_file").and_then(|v| v.as_str()).unwrap_or("scene");
    let dir = Path::new(file).parent().map(Path::to_path_buf).unwrap_or_default();
    let name = format!("{file} (as run, from summary.json)");
    LoadedScene::from_str(&text, &name, dir, &[])
        .map_err(|e| anyhow!("{e}"))
        .context("the scene does not load")
}

/// The first bending mode of a rotor.
#[derive(Clone, Debug, PartialEq)]
pub struct Bending {
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Whirl at the speed of the analysis.
    pub whirl: Whirl,
    /// Its rank among the modes (1-based).
    pub rank: usize,
}

/// Share of a mode's lateral motion along `body` that a straight line (a rigid-body motion)
/// leaves unexplained, above which the mode counts as bending.
const BENDING_SHARE: f64 = 0.05;

/// The lowest bending mode of `body` (or of every flexible body when `None`) at `omega`
/// (rad/s): the lowest non-axial mode whose lateral shape along the body is not a straight line
/// (cylindrical and conical rigid-body modes on soft supports are skipped). The scene is built
/// for analysis, so dynamic bearings count as their Jones–Harris equivalents. `Err` says why
/// there is none: the analysis refuses the scene (other free rigid bodies), the rotor is a
/// single node, or no mode bends.
pub fn first_bending(loaded: &LoadedScene, omega: f64, body: Option<&str>) -> Result<Bending, String> {
    let mut model =
        loaded.build_for_analysis().map_err(|e| format!("the scene does not build for analysis: {e}"))?;
    let result = analysis::modal(&mut model, omega)
        .map_err(|e| format!("the modal analysis refuses the scene: {e}"))?;
    let idx: Vec<usize> = (0..result.nodes.len())
        .filter(|&i| body.is_none_or(|b| result.nodes[i].strip_prefix(b).is_some_and(|r| r.starts_with('.'))))
        .collect();
    let what = body.map_or("the rotor".to_string(), |b| format!("`{b}`"));
    if idx.len() < 3 {
        return Err(format!("{what} has {} node(s): a rigid rotor has no bending modes", idx.len()));
    }
    for (k, m) in result.modes.iter().enumerate() {
        if m.whirl == Whirl::Axial || m.frequency_hz <= 0.0 {
            continue;
        }
        let x: Vec<f64> = idx.iter().map(|&i| result.node_x[i]).collect();
        let mut unexplained = 0.0;
        let mut total = 0.0;
        for c in [1, 2] {
            for part in [0, 1] {
                let u: Vec<f64> = idx
                    .iter()
                    .map(|&i| {
                        let z = m.shape[i][c];
                        if part == 0 { z.re } else { z.im }
                    })
                    .collect();
                let (r, t) = line_residual(&x, &u);
                unexplained += r;
                total += t;
            }
        }
        if total > 0.0 && unexplained / total > BENDING_SHARE {
            return Ok(Bending { frequency_hz: m.frequency_hz, whirl: m.whirl, rank: k + 1 });
        }
    }
    Err(format!("no mode of {what} bends among the {} modes found", result.modes.len()))
}

/// Σ of the squared residuals of the least-squares line through (x, u), and Σ u².
fn line_residual(x: &[f64], u: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let (mx, mu) = (x.iter().sum::<f64>() / n, u.iter().sum::<f64>() / n);
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let sxu: f64 = x.iter().zip(u).map(|(a, b)| (a - mx) * (b - mu)).sum();
    let slope = if sxx > 0.0 { sxu / sxx } else { 0.0 };
    let r = x.iter().zip(u).map(|(a, b)| (b - mu - slope * (a - mx)).powi(2)).sum();
    (r, u.iter().map(|b| b * b).sum())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn summary_of(scene: &str, set: &[&str]) -> serde_json::Value {
        let path = format!("{}/scenes/{scene}", env!("CARGO_MANIFEST_DIR"));
        let overrides: Vec<_> =
            set.iter().map(|s| raceway_core::scene::Override::parse(s).unwrap()).collect();
        let l = LoadedScene::from_file(Path::new(&path), &overrides).unwrap();
        serde_json::json!({ "scene": serde_json::to_value(&l.table).unwrap(), "scene_file": path })
    }

    #[test]
    fn finds_the_disk_node_speeds_and_bearings() {
        let s = summary_of("rotor-table2-ball-bearings.toml", &[]);
        let info = SceneInfo::from_summary(Some(&s));
        assert!(info.problems.is_empty(), "{:?}", info.problems);
        assert_eq!(info.rotor_candidates[0].node, "rotor.n5");
        assert_eq!(
            info.speed_of("rotor"),
            Some(SpeedProfile::constant(5400.0 * std::f64::consts::PI / 30.0))
        );
        let names: Vec<_> =
            info.bearings.iter().map(|b| (b.name.as_str(), b.body.as_deref(), b.dynamic)).collect();
        assert_eq!(names, [("left", Some("rotor"), false), ("right", Some("rotor"), false)]);
        let b =
            first_bending(info.loaded.as_ref().unwrap(), 5400.0 * std::f64::consts::PI / 30.0, Some("rotor"))
                .unwrap();
        assert!(b.frequency_hz > 50.0 && b.frequency_hz < 1000.0, "{b:?}");
    }

    #[test]
    fn a_rigid_shaft_with_a_dynamic_bearing() {
        let s = summary_of("bearing-axial-preload.toml", &["simulation.duration=\"2 ms\""]);
        let info = SceneInfo::from_summary(Some(&s));
        assert!(info.problems.is_empty(), "{:?}", info.problems);
        assert_eq!(info.rotor_candidates[0].node, "shaft.n0");
        assert!(info.bearings[0].dynamic);
        assert_eq!(info.bearings[0].geometry.ball_count, 12);
        // built for analysis the bearing is its Jones–Harris equivalent, and the shaft one node
        let e = first_bending(info.loaded.as_ref().unwrap(), 1000.0, Some("shaft")).unwrap_err();
        assert!(e.contains("1 node(s)") && e.contains("no bending modes"), "{e}");
        let none = SceneInfo::from_summary(None);
        assert!(none.loaded.is_none() && !none.problems.is_empty());
    }

    #[test]
    fn a_straight_line_leaves_no_residual() {
        let x = [0.0, 1.0, 2.0, 3.0];
        let (r, t) = line_residual(&x, &[1.0, 3.0, 5.0, 7.0]);
        assert!(r < 1e-24 && t == 84.0);
        let (r, _) = line_residual(&x, &[0.0, 1.0, 1.0, 0.0]);
        assert!((r - 1.0).abs() < 1e-12, "{r}");
    }
}
