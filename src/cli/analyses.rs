//! The rotordynamic commands: `modal`, `campbell`, `unbalance`, `static`, and `info`.

use super::load_scene;
use crate::plot::SavePng;
use crate::plot::results::{campbell_chart, mode_shape_charts};
use crate::plot::rotor_model::{RotorModel, SIZE, mark_bearings, shaft_components};
use crate::plot::save_grid_png;
use anyhow::{Context as _, Result, bail};
use raceway_core::analysis;
use raceway_core::analysis::{CampbellResult, ModalResult, StaticResult, UnbalanceResponse};
use raceway_core::body::FlexibleBody;
use raceway_core::fem::{MassProperties, ShaftMassSummary};
use raceway_core::math::DMatrix;
use raceway_core::model::Model;
use raceway_core::scene::LoadedScene;
use raceway_core::units::AngularVelocity;
use std::path::{Path, PathBuf};

/// Parse "5400rpm" / "5400 rpm" / "90 rev/s" into rpm.
pub fn parse_speed(s: &str) -> Result<f64> {
    let w = AngularVelocity::parse(s).map_err(|e| anyhow::anyhow!("speed `{s}`: {e}"))?;
    Ok(clean_rpm(w.value() * 30.0 / std::f64::consts::PI))
}

/// Undo the rounding of rpm → rad/s → rpm (5400.000000000001 → 5400) at 1e-9 rpm.
fn clean_rpm(rpm: f64) -> f64 {
    (rpm * 1e9).round() / 1e9
}

/// Parse a speed range `START:STOP:STEP UNIT` (e.g. `0:10000:100rpm`) into speeds in rpm.
pub fn parse_speed_range(s: &str) -> Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, c] = parts.as_slice() else {
        bail!("speed range `{s}`: write START:STOP:STEP with a unit after the step, e.g. 0:10000:100rpm");
    };
    let step_q = AngularVelocity::parse(c).map_err(|e| anyhow::anyhow!("speed range `{s}`: step: {e}"))?;
    let unit = c.trim_start_matches(|ch: char| ch.is_ascii_digit() || ".+-eE".contains(ch)).trim();
    let num = |t: &str, what: &str| -> Result<f64> {
        if t.trim().chars().any(|ch| ch.is_alphabetic() && ch != 'e' && ch != 'E') {
            return Ok(AngularVelocity::parse(t)
                .map_err(|e| anyhow::anyhow!("speed range `{s}`: {what}: {e}"))?
                .value());
        }
        Ok(AngularVelocity::parse(&format!("{} {unit}", t.trim()))
            .map_err(|e| anyhow::anyhow!("speed range `{s}`: {what}: {e}"))?
            .value())
    };
    let (lo, hi, step) = (num(a, "start")?, num(b, "stop")?, step_q.value());
    if step.is_nan() || step <= 0.0 {
        bail!("speed range `{s}`: the step must be positive");
    }
    if hi < lo {
        bail!("speed range `{s}`: STOP must not be below START");
    }
    let n = ((hi - lo) / step + 1e-9).floor() as usize + 1;
    if n > 100_000 {
        bail!("speed range `{s}` has {n} speeds; at most 100000");
    }
    let to_rpm = 30.0 / std::f64::consts::PI;
    Ok((0..n).map(|i| clean_rpm((lo + i as f64 * step) * to_rpm)).collect())
}

/// The model the linearised analyses use. A scene error stays a `SceneError` inside the
/// `anyhow::Error` (the Python package raises it as `raceway.SceneError`); its message is the same.
fn analysis_model(loaded: &LoadedScene) -> Result<Model> {
    Ok(loaded.build_for_analysis()?)
}

fn out_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))
}

fn write(path: PathBuf, text: &str) -> Result<()> {
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// The modal analysis `raceway modal` makes: at `speed` ("5400 rpm"), axial modes left out
/// when `lateral`.
pub fn modal_result(loaded: &LoadedScene, speed: &str, lateral: bool) -> Result<ModalResult> {
    let rpm = parse_speed(speed)?;
    let mut model = analysis_model(loaded)?;
    let mut r = analysis::modal(&mut model, rpm * std::f64::consts::PI / 30.0)?;
    r.speed_rpm = rpm;
    if lateral {
        r.modes.retain(|m| m.whirl != analysis::Whirl::Axial);
    }
    Ok(r)
}

/// `raceway modal`.
pub fn modal(
    scene: &Path,
    speed: &str,
    modes: usize,
    json: bool,
    lateral: bool,
    out: Option<&Path>,
    set: &[String],
) -> Result<()> {
    let loaded = load_scene(scene, set)?;
    let r = modal_result(&loaded, speed, lateral)?;
    let rpm = r.speed_rpm;
    if r.rigid_body_roots > 0 {
        eprintln!(
            "note: {} free rigid-body motion(s) (zero eigenvalues) left out of the modes",
            r.rigid_body_roots
        );
    }
    if !r.divergent_roots.is_empty() {
        eprintln!(
            "warning: the operating point is statically unstable: {} divergent root(s), growth rates {:?} 1/s (buckling or negative stiffness?)",
            r.divergent_roots.len(),
            r.divergent_roots
        );
    }
    if json {
        println!("{}", serde_json::to_string_pretty(&r.to_json(modes))?);
    } else {
        println!("modes of {} at {rpm} rpm", scene.display());
        println!("{:>4}  {:>12}  {:>10}  whirl", "mode", "freq (Hz)", "damping");
        for (k, m) in r.modes.iter().take(modes).enumerate() {
            println!(
                "{:>4}  {:>12.4}  {:>10.5}  {}",
                k + 1,
                m.frequency_hz,
                m.damping_ratio,
                m.whirl.as_str()
            );
        }
    }
    if let Some(dir) = out {
        out_dir(dir)?;
        write(dir.join("modes.json"), &(serde_json::to_string_pretty(&r.to_json(modes))? + "\n"))?;
        write(dir.join("mode_shapes.csv"), &r.shapes_csv(modes))?;
        // the bearings marked on the shapes, and the rotor model beside them
        match RotorModel::of(&loaded) {
            Ok(rotor) => {
                let charts = mark_bearings(mode_shape_charts(&r, 6), &rotor.bearings());
                save_grid_png(&dir.join("mode_shapes.png"), &charts, 2, 640, 380)?;
                rotor.chart().save_png(&dir.join("rotor_model.png"), SIZE.0, SIZE.1)?;
                eprintln!(
                    "wrote modes.json, mode_shapes.csv, mode_shapes.png and rotor_model.png in {}",
                    dir.display()
                );
            }
            Err(e) => {
                r.save_png(&dir.join("mode_shapes.png"))?;
                eprintln!(
                    "wrote modes.json, mode_shapes.csv and mode_shapes.png in {} (no rotor model: {e:#})",
                    dir.display()
                );
            }
        }
    }
    Ok(())
}

/// The Campbell diagram `raceway campbell` draws: `speeds` as `START:STOP:STEP UNIT`.
pub fn campbell_result(
    loaded: &LoadedScene,
    speeds: &str,
    modes: usize,
    orders: &[f64],
    max_damping_ratio: f64,
) -> Result<CampbellResult> {
    if max_damping_ratio.is_nan() || max_damping_ratio <= 0.0 {
        bail!(
            "--max-damping-ratio {max_damping_ratio}: give a positive damping ratio (1 keeps every crossing)"
        );
    }
    let speeds = parse_speed_range(speeds)?;
    let mut model = analysis_model(loaded)?;
    Ok(analysis::campbell_with_damping_limit(&mut model, &speeds, modes, orders, max_damping_ratio)?)
}

/// `raceway campbell`.
pub fn campbell(
    scene: &Path,
    speeds: &str,
    modes: usize,
    orders: &[f64],
    max_damping_ratio: f64,
    out: &Path,
    set: &[String],
) -> Result<()> {
    let loaded = load_scene(scene, set)?;
    let started = std::time::Instant::now();
    let c = campbell_result(&loaded, speeds, modes, orders, max_damping_ratio)?;
    let speeds = &c.speeds_rpm;
    out_dir(out)?;
    write(out.join("campbell.csv"), &c.to_csv())?;
    write(out.join("criticals.json"), &(serde_json::to_string_pretty(&c.criticals_json())? + "\n"))?;
    let chart = campbell_chart(&c, &format!("Campbell diagram — {}", scene.display()));
    chart.save_png(&out.join("campbell.png"), 1100, 700)?;
    eprintln!(
        "{} speeds in {:.3} s; critical speeds (rpm): {}; wrote campbell.csv, campbell.png, criticals.json in {}",
        speeds.len(),
        started.elapsed().as_secs_f64(),
        c.criticals.iter().map(|c| format!("{:.1}", c.speed_rpm)).collect::<Vec<_>>().join(", "),
        out.display()
    );
    if !c.damped.is_empty() {
        eprintln!(
            "note: {} crossing(s) with damping ratio ≥ {max_damping_ratio} left out of the critical speeds (listed as damped_crossings): {}",
            c.damped.len(),
            c.damped
                .iter()
                .map(|d| format!("{:.1} rpm (ζ {:.2})", d.speed_rpm, d.damping_ratio))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}

fn resolve_node(model: &Model, node: &str) -> Result<usize> {
    let (names, _) = analysis::modal::node_table(model);
    if let Ok(i) = node.parse::<usize>() {
        if i < names.len() {
            return Ok(i);
        }
        bail!("--node {i}: the model has nodes 0 to {}", names.len().saturating_sub(1));
    }
    names.iter().position(|n| n == node).ok_or_else(|| {
        anyhow::anyhow!(
            "--node `{node}`: give a node index or a name such as `{}`",
            names.first().map_or("rotor.n0", |s| s.as_str())
        )
    })
}

/// The unbalance response `raceway unbalance` writes, at `node` (an index or a name).
pub fn unbalance_result(loaded: &LoadedScene, speeds: &str, node: &str) -> Result<UnbalanceResponse> {
    let speeds = parse_speed_range(speeds)?;
    let mut model = analysis_model(loaded)?;
    let idx = resolve_node(&model, node)?;
    Ok(analysis::unbalance_response(&mut model, idx, &speeds)?)
}

/// `raceway unbalance`.
pub fn unbalance(scene: &Path, speeds: &str, node: &str, out: &Path, set: &[String]) -> Result<()> {
    let loaded = load_scene(scene, set)?;
    let started = std::time::Instant::now();
    let r = unbalance_result(&loaded, speeds, node)?;
    let speeds = &r.speeds_rpm;
    out_dir(out)?;
    write(out.join("response.csv"), &r.to_csv())?;
    r.save_png(&out.join("response.png"))?;
    let y: Vec<f64> = r.y.iter().map(|c| c.norm() * 1e6).collect();
    let (imax, peak) = y.iter().enumerate().fold((0, 0.0), |a, (i, v)| if *v > a.1 { (i, *v) } else { a });
    eprintln!(
        "{} speeds in {:.3} s; peak u_y {:.3} µm at {:.0} rpm; wrote response.csv and response.png in {}",
        speeds.len(),
        started.elapsed().as_secs_f64(),
        peak,
        speeds[imax],
        out.display()
    );
    Ok(())
}

/// The static deflection `raceway static` prints, at `speed`.
pub fn static_result(loaded: &LoadedScene, speed: &str) -> Result<StaticResult> {
    let rpm = parse_speed(speed)?;
    let mut model = analysis_model(loaded)?;
    Ok(analysis::static_deflection(&mut model, rpm * std::f64::consts::PI / 30.0)?)
}

/// The static deflection at `speed`, the object `raceway static --json` prints (with each
/// bearing's state at the solution and the warnings) and the warnings; the Python package's
/// `Scene.static()` calls it too.
pub fn static_of(
    loaded: &LoadedScene,
    speed: &str,
) -> Result<(StaticResult, serde_json::Value, Vec<String>)> {
    let r = static_result(loaded, speed)?;
    let (states, warnings) = super::system_states::bearing_states(loaded, &r)?;
    let v = super::system_states::static_json(&r, &states, &warnings)?;
    Ok((r, v, warnings))
}

/// `raceway static`.
pub fn statics(scene: &Path, speed: &str, json: bool, out: Option<&Path>, set: &[String]) -> Result<()> {
    let loaded = load_scene(scene, set)?;
    let (r, v, warnings) = static_of(&loaded, speed)?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if json {
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{:>12}  {:>10}  {:>12}  {:>12}  {:>12}",
            "node", "x (mm)", "u_x (µm)", "u_y (µm)", "u_z (µm)"
        );
        for ((n, x), d) in r.nodes.iter().zip(&r.x).zip(&r.displacement) {
            println!(
                "{n:>12}  {:>10.3}  {:>12.4}  {:>12.4}  {:>12.4}",
                x * 1e3,
                d[0] * 1e6,
                d[1] * 1e6,
                d[2] * 1e6
            );
        }
        for b in &r.bodies {
            let d = &b.displacement;
            println!(
                "{:>12}  {:>10}  {:>12.4}  {:>12.4}  {:>12.4}",
                b.name,
                "body",
                d[0] * 1e6,
                d[1] * 1e6,
                d[2] * 1e6
            );
        }
        if !r.bearings.is_empty() {
            println!(
                "\n{:>12}  {:>10}  {:>10}  {:>10}  {:>10}  {:>10}",
                "on shaft", "F_x (N)", "F_y (N)", "F_z (N)", "M_y (N m)", "M_z (N m)"
            );
            for b in &r.bearings {
                let (f, m) = (b.force_n, b.moment_n_m);
                println!(
                    "{:>12}  {:>10.2}  {:>10.2}  {:>10.2}  {:>10.3}  {:>10.3}",
                    b.name, f[0], f[1], f[2], m[0], m[1]
                );
            }
        }
    }
    if let Some(dir) = out {
        out_dir(dir)?;
        write(dir.join("static.csv"), &r.to_csv())?;
        r.save_png(&dir.join("static.png"))?;
        eprintln!("wrote static.csv and static.png in {}", dir.display());
    }
    Ok(())
}

/// `raceway info`: bodies, nodes and their positions, mass properties (each flexible body as a
/// rigid body, each shaft alone, its disks), elements, channels.
/// With `plot`, also draws the rotor model there ([`RotorModel`]).
pub fn info(scene: &Path, set: &[String], plot: Option<&Path>) -> Result<()> {
    let loaded = load_scene(scene, set)?;
    print!("{}", info_text(&loaded)?);
    if let Some(path) = plot {
        RotorModel::of(&loaded)?.chart().save_png(path, SIZE.0, SIZE.1)?;
        eprintln!("wrote the rotor model to {}", path.display());
    }
    Ok(())
}

/// What `raceway info` prints, as text.
pub fn info_text(loaded: &LoadedScene) -> Result<String> {
    use std::fmt::Write as _;
    let mut o = String::new();
    // the model a run integrates (a dynamic bearing's balls and cage included)
    let model = loaded.build()?;
    let s = &model.structure;
    for b in &s.rigid {
        writeln!(o, "rigid body {}: mass {:.6} kg", b.name, b.mass)?;
    }
    for f in &s.flex {
        writeln!(
            o,
            "flexible body {}: {} nodes, {} DOF ({} fixed)",
            f.name,
            f.nodes.len(),
            f.dofs(),
            f.fixed.iter().filter(|x| **x).count()
        )?;
        let m = flex_mass_properties(f);
        writeln!(
            o,
            "  as a rigid body (with its disks and attached bodies): mass {:.6} kg, centre of mass x = {:.3} mm; transverse inertia about it {:.6e} kg m^2",
            m.mass,
            m.centre_x * 1e3,
            m.transverse
        )?;
        for n in &f.nodes {
            writeln!(o, "  {}.{:<6} x = {:>10.3} mm", f.name, n.name, n.position.x * 1e3)?;
        }
    }
    for a in &s.attached {
        writeln!(
            o,
            "attached body {} on {}.{}: mass {} kg, polar inertia {:.6e} kg m^2, diametral inertia {:.6e} kg m^2",
            a.name,
            s.flex[a.flex].name,
            s.flex[a.flex].nodes[a.node].name,
            a.mass,
            a.polar_inertia,
            a.diametral_inertia
        )?;
    }
    for (name, m) in shaft_mass_summaries(&loaded.table)? {
        writeln!(o, "shaft {name} alone (no disks): {}", mass_line(&m.shaft))?;
        for (i, d) in m.disks.iter().enumerate() {
            writeln!(
                o,
                "  disk {} on {name}.n{} (x = {:.3} mm): mass {:.6} kg, polar inertia {:.6e} kg m^2, diametral inertia {:.6e} kg m^2",
                d.name.clone().unwrap_or_else(|| format!("disks[{i}]")),
                d.node,
                d.x * 1e3,
                d.disk.mass,
                d.disk.polar,
                d.disk.diametral
            )?;
        }
        if !m.disks.is_empty() {
            writeln!(o, "  shaft {name} with its disks: {}", mass_line(&m.rotor))?;
        }
    }
    for (name, e) in model.element_names.iter().zip(&model.elements) {
        writeln!(o, "element {name} ({})", e.typetag_name())?;
    }
    writeln!(o, "{} state entries; {} recordable channels", s.layout.len(), model.channels().len())?;
    // what the linearised analyses use instead, where it differs (dynamic bearings become their
    // quasi-static equivalents)
    let analysis = analysis_model(loaded)?;
    let differs = analysis.element_names.len() != model.element_names.len()
        || analysis.elements.iter().zip(&model.elements).any(|(a, b)| a.typetag_name() != b.typetag_name());
    if differs {
        writeln!(o, "for modal, campbell, unbalance and static analyses the scene is built with:")?;
        for (name, e) in analysis.element_names.iter().zip(&analysis.elements) {
            writeln!(o, "  element {name} ({})", e.typetag_name())?;
        }
        writeln!(o, "  {} state entries", analysis.structure.layout.len())?;
    }
    Ok(o)
}

/// "mass … kg, centre of mass x = … mm; polar … and transverse … kg m^2 about it".
fn mass_line(m: &MassProperties) -> String {
    format!(
        "mass {:.6} kg, centre of mass x = {:.3} mm; about it: polar inertia {:.6e} kg m^2, transverse inertia {:.6e} kg m^2",
        m.mass,
        m.centre_x * 1e3,
        m.polar,
        m.transverse
    )
}

/// A flexible body's mass, centre of mass and transverse inertia from its mass matrix, into
/// which attached masses and diametral inertias are merged. Its polar inertia is not: the model
/// zeroes G at fixed DOFs, so the shaft's own assembly (`shaft_mass_summaries`) gives that.
fn flex_mass_properties(f: &FlexibleBody) -> MassProperties {
    let x: Vec<f64> = f.nodes.iter().map(|n| n.position.x).collect();
    MassProperties::of_matrices(&f.mass, &DMatrix::zeros(f.dofs(), f.dofs()), &x)
}

/// The mass summary of every `shaft` component of a scene table, by name.
fn shaft_mass_summaries(table: &toml::Table) -> Result<Vec<(String, ShaftMassSummary)>> {
    let mut out = Vec::new();
    for shaft in shaft_components(table)? {
        let summary =
            shaft.mass_summary().map_err(|e| anyhow::anyhow!("shaft {}: {}", shaft.name, e.message))?;
        out.push((shaft.name.clone(), summary));
    }
    Ok(out)
}
