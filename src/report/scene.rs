//! What a report needs to know of the scene a run was made from: the scene as it ran (the run
//! folder's `scene.toml`, after every override), the rotor node to show, the spin-speed
//! profiles, what the components declared (the run folder's `model.json`, else the declarations
//! of the scene's model built again), and the rotor's lateral and bending modes from a modal
//! analysis.

use anyhow::Result;
use raceway_core::analysis::{self, Whirl};
use raceway_core::joint::SpeedProfile;
use raceway_core::model::{Declarations, ModelDeclarations};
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
    /// What the components declared, in scene order.
    pub declarations: Vec<Declarations>,
}

impl SceneInfo {
    /// Loads the scene of the run folder `dir`: its `scene.toml` (the scene as it ran), with the
    /// directory of the scene file named in `summary` (the parsed `summary.json`) as the base of
    /// relative paths. Nothing fails: what cannot be known is listed in `problems`.
    pub fn from_run(dir: &Path, summary: Option<&serde_json::Value>) -> Self {
        let mut info = SceneInfo::default();
        let Some(summary) = summary else {
            info.problems.push("summary.json is missing or unreadable: the scene is unknown".into());
            return info;
        };
        match crate::sweep::results::load_run_scene(dir, summary) {
            Ok(l) => {
                info.read(&l);
                info.loaded = Some(l);
            }
            Err(e) => info.problems.push(format!("the scene cannot be rebuilt: {e:#}")),
        }
        info.declarations = match declared(dir) {
            Some(Ok(d)) => d.components,
            Some(Err(e)) => {
                info.problems.push(format!("{}: {e}", dir.join("model.json").display()));
                Vec::new()
            }
            // a run folder written before runs kept their declarations: the scene's own
            None => match info.loaded.as_ref().map(LoadedScene::build) {
                Some(Ok(m)) => m.declarations,
                Some(Err(e)) => {
                    info.problems.push(format!("the scene does not build: {e}"));
                    Vec::new()
                }
                None => Vec::new(),
            },
        };
        info
    }

    /// The declarations of the component named `name`.
    pub fn declared(&self, name: &str) -> Option<&Declarations> {
        self.declarations.iter().find(|d| d.name == name)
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

/// The run folder's `model.json`, if it has one.
pub(crate) fn declared(dir: &Path) -> Option<Result<ModelDeclarations, String>> {
    let text = std::fs::read_to_string(dir.join("model.json")).ok()?;
    Some(serde_json::from_str(&text).map_err(|e| format!("not a model declaration: {e}")))
}

/// A mode of the rotor marked on the spectra.
#[derive(Clone, Debug, PartialEq)]
pub struct Bending {
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Whirl at the speed of the analysis.
    pub whirl: Whirl,
    /// Its rank among the modes (1-based).
    pub rank: usize,
}

/// The rotor's modes a spectrum marks: the first lateral pair and the first bending mode.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorModes {
    /// The lowest lateral (non-axial) mode and, when the next lateral mode lies within
    /// [`PAIR_SPREAD`] of it, its partner (the backward and forward whirl of one mode at speed).
    pub lateral: Vec<Bending>,
    /// The first bending mode (forward member of its pair when the pair is split by speed), or
    /// why there is none.
    pub bending: Result<Bending, String>,
}

/// Share of a mode's lateral motion along `body` that a straight line (a rigid-body motion)
/// leaves unexplained, above which the mode counts as bending.
const BENDING_SHARE: f64 = 0.05;

/// Largest relative distance of two lateral modes that count as one pair (backward and forward
/// whirl split by the gyroscopic effect).
const PAIR_SPREAD: f64 = 0.15;

/// The rotor's lateral and bending modes of `body` (or of every flexible body when `None`) at
/// `omega` (rad/s). The first bending mode is the lowest non-axial mode whose lateral shape
/// along the body is not a straight line (cylindrical and conical rigid-body modes on soft
/// supports are skipped); at speed its pair splits into backward and forward whirl, and the
/// forward one (the one unbalance excites) is taken. The scene is built for analysis, so
/// dynamic bearings count as their Jones–Harris equivalents. `Err` says why the analysis gives
/// nothing (it refuses the scene, other free rigid bodies); `bending`'s `Err` why no mode bends
/// (the rotor is a single node, or no mode bends).
pub fn rotor_modes(loaded: &LoadedScene, omega: f64, body: Option<&str>) -> Result<RotorModes, String> {
    let mut model =
        loaded.build_for_analysis().map_err(|e| format!("the scene does not build for analysis: {e}"))?;
    let result = analysis::modal(&mut model, omega)
        .map_err(|e| format!("the modal analysis refuses the scene: {e}"))?;
    let lateral_modes: Vec<(usize, &analysis::Mode)> = (result.modes.iter().enumerate())
        .filter(|(_, m)| m.whirl != Whirl::Axial && m.frequency_hz > 0.0)
        .collect();
    let line = |(k, m): (usize, &analysis::Mode)| Bending {
        frequency_hz: m.frequency_hz,
        whirl: m.whirl,
        rank: k + 1,
    };
    let pair = |i: usize| -> Vec<Bending> {
        let mut v = vec![line(lateral_modes[i])];
        if let Some(&next) = lateral_modes.get(i + 1)
            && next.1.frequency_hz <= lateral_modes[i].1.frequency_hz * (1.0 + PAIR_SPREAD)
        {
            v.push(line(next));
        }
        v
    };
    let lateral = if lateral_modes.is_empty() { vec![] } else { pair(0) };
    let idx: Vec<usize> = (0..result.nodes.len())
        .filter(|&i| body.is_none_or(|b| result.nodes[i].strip_prefix(b).is_some_and(|r| r.starts_with('.'))))
        .collect();
    let what = body.map_or("the rotor".to_string(), |b| format!("`{b}`"));
    let bends = |m: &analysis::Mode| {
        let x: Vec<f64> = idx.iter().map(|&i| result.node_x[i]).collect();
        let (mut unexplained, mut total) = (0.0, 0.0);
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
        total > 0.0 && unexplained / total > BENDING_SHARE
    };
    let bending = if idx.len() < 3 {
        Err(format!("{what} has {} node(s): a rigid rotor has no bending modes", idx.len()))
    } else {
        match lateral_modes.iter().position(|(_, m)| bends(m)) {
            Some(i) => {
                let p = pair(i);
                let forward = p.iter().find(|b| b.whirl == Whirl::Forward).unwrap_or(&p[0]);
                Ok(forward.clone())
            }
            None => Err(format!("no mode of {what} bends among the {} modes found", result.modes.len())),
        }
    };
    Ok(RotorModes { lateral, bending })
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

    /// A run folder holding the scene's `scene.toml` (after `set`) and its summary.
    fn run_of(scene: &str, set: &[&str]) -> (tempfile::TempDir, serde_json::Value) {
        let path = format!("{}/scenes/{scene}", env!("CARGO_MANIFEST_DIR"));
        let overrides: Vec<_> =
            set.iter().map(|s| raceway_core::scene::Override::parse(s).unwrap()).collect();
        let l = LoadedScene::from_file(Path::new(&path), &overrides).unwrap();
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("scene.toml"), toml::to_string(&l.table).unwrap()).unwrap();
        (dir, serde_json::json!({ "scene_file": path }))
    }

    #[test]
    fn finds_the_disk_node_speeds_and_bearings() {
        let (d, s) = run_of("rotor-table2-ball-bearings.toml", &[]);
        let info = SceneInfo::from_run(d.path(), Some(&s));
        assert!(info.problems.is_empty(), "{:?}", info.problems);
        assert_eq!(info.rotor_candidates[0].node, "rotor.n5");
        assert_eq!(
            info.speed_of("rotor"),
            Some(SpeedProfile::constant(5400.0 * std::f64::consts::PI / 30.0))
        );
        // no model.json: the declarations of the scene's model
        let names: Vec<_> = info.declarations.iter().map(|d| (d.name.as_str(), d.body.as_deref())).collect();
        assert_eq!(names, [("left", Some("rotor")), ("right", Some("rotor"))]);
        let sections: Vec<_> = info.declarations[0].sections.iter().map(|s| s.id.as_str()).collect();
        assert_eq!(sections, ["bearing-force-spectrum"], "a spring bearing has no balls or cage");
        let modes =
            rotor_modes(info.loaded.as_ref().unwrap(), 5400.0 * std::f64::consts::PI / 30.0, Some("rotor"))
                .unwrap();
        let b = modes.bending.unwrap();
        assert!(b.frequency_hz > 50.0 && b.frequency_hz < 1000.0, "{b:?}");
    }

    #[test]
    fn a_rigid_shaft_with_a_dynamic_bearing() {
        let (d, s) = run_of("bearing-axial-preload.toml", &["simulation.duration=\"2 ms\""]);
        let info = SceneInfo::from_run(d.path(), Some(&s));
        assert!(info.problems.is_empty(), "{:?}", info.problems);
        assert_eq!(info.rotor_candidates[0].node, "shaft.n0");
        let left = info.declared("left").unwrap();
        // a dynamic bearing of 12 balls declares per-ball groups
        assert!(left.groups.iter().any(|g| g.channels.len() == 12), "{left:?}");
        // built for analysis the bearing is its Jones–Harris equivalent, and the shaft one node
        let e =
            rotor_modes(info.loaded.as_ref().unwrap(), 1000.0, Some("shaft")).unwrap().bending.unwrap_err();
        assert!(e.contains("1 node(s)") && e.contains("no bending modes"), "{e}");
        let none = SceneInfo::from_run(d.path(), None);
        assert!(none.loaded.is_none() && !none.problems.is_empty());
        let gone = tempfile::tempdir().unwrap();
        let none = SceneInfo::from_run(gone.path(), Some(&s));
        assert!(none.problems[0].contains("scene.toml"), "{:?}", none.problems);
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
