//! `raceway quasistatic`: the Jones–Harris quasi-static equilibrium (physics-notes §3.2) of every
//! `angular_contact_ball_bearing` of a scene at its `quasistatic` operating point, printed as a
//! table or as JSON:
//!
//! {"bearings": [{"name", "ring_displacement": {"axial_m", "radial_y_m", "radial_z_m",
//! "tilt_y_rad", "tilt_z_rad"}, "stiffness": 5×5, "cage_speed_rad_s", "balls": [{"azimuth_deg",
//! "load_inner_n", "load_outer_n", "contact_angle_inner_deg", "contact_angle_outer_deg",
//! "orbital_speed_rad_s", "spin_speed_rad_s", "film_central_inner_m"}]}]}
//!
//! With `--traction`, a dynamic bearing under a pure axial load is solved instead without a
//! raceway-control hypothesis, its friction from the scene's traction law
//! (`raceway_bearing::traction_equilibrium`), JSON {"bearings": [{"name", "shaft_speed_rad_s",
//! "axial_load_n", "ring_axial_displacement_m", "orbital_speed_rad_s",
//! "ball_angular_velocity_rad_s": [axial, radial, tangential], "pitch_angle_deg",
//! "gyroscopic_moment_n_m", "inner_share", "inner": {...}, "outer": {...}}]} with per contact
//! "load_n", "contact_angle_deg", "traction_n" and "moment_n_m" (axial, radial, tangential
//! components on the ball). β and M_g have Jones–Harris' signs; the pitch and the share are null
//! at rest.
//!
//! The speed is `--speed`, else the bearing's `quasistatic.speed`, else its node's shaft speed,
//! else 0. `film_central_inner_m` is the Hamrock–Dowson central film (notes §4.1) at the inner
//! contact, null for an unloaded ball.

use super::load_scene;
use anyhow::{Result, bail};
use raceway_bearing::QuasiStaticSolution;
use raceway_bearing::component::{SceneBearing, bearings_in};
use raceway_bearing::traction_equilibrium::{TractionContact, TractionEquilibrium};
use raceway_core::model::Model;
use raceway_core::scene::LoadedScene;
use raceway_core::units::AngularVelocity;
use serde_json::{Value, json};
use std::path::Path;

fn bearing_json(name: &str, s: &QuasiStaticSolution) -> Value {
    let q = s.ring_displacement;
    json!({
        "name": name,
        "ring_displacement": {
            "axial_m": q[0], "radial_y_m": q[1], "radial_z_m": q[2], "tilt_y_rad": q[3], "tilt_z_rad": q[4]
        },
        "stiffness": s.stiffness.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
        "cage_speed_rad_s": s.cage_speed,
        "balls": s.balls.iter().map(|b| json!({
            "azimuth_deg": b.azimuth.to_degrees(),
            "load_inner_n": b.load_inner,
            "load_outer_n": b.load_outer,
            "contact_angle_inner_deg": b.contact_angle_inner.to_degrees(),
            "contact_angle_outer_deg": b.contact_angle_outer.to_degrees(),
            "orbital_speed_rad_s": b.orbital_speed,
            "spin_speed_rad_s": b.spin_speed,
            "film_central_inner_m": b.film_central_inner,
        })).collect::<Vec<_>>(),
    })
}

fn print_table(name: &str, s: &QuasiStaticSolution) {
    let q = s.ring_displacement;
    println!(
        "bearing {name} at {:.1} rpm: cage {:.3} rad/s ({:.3} Hz)",
        s.shaft_speed * 30.0 / std::f64::consts::PI,
        s.cage_speed,
        s.cage_speed / (2.0 * std::f64::consts::PI)
    );
    println!(
        "  ring displacement: axial {:.4} µm, radial y {:.4} µm, z {:.4} µm, tilt y {:.4e} rad, z {:.4e} rad",
        q[0] * 1e6,
        q[1] * 1e6,
        q[2] * 1e6,
        q[3],
        q[4]
    );
    println!(
        "  {:>8} {:>10} {:>10} {:>9} {:>9} {:>12} {:>12} {:>9} {:>9}",
        "ψ (deg)",
        "Q_i (N)",
        "Q_o (N)",
        "α_i (°)",
        "α_o (°)",
        "ω_m (rad/s)",
        "ω_B (rad/s)",
        "p_i (GPa)",
        "control"
    );
    for b in &s.balls {
        println!(
            "  {:>8.2} {:>10.3} {:>10.3} {:>9.3} {:>9.3} {:>12.3} {:>12.3} {:>9.3} {:>9}",
            b.azimuth.to_degrees(),
            b.load_inner,
            b.load_outer,
            b.contact_angle_inner.to_degrees(),
            b.contact_angle_outer.to_degrees(),
            b.orbital_speed,
            b.spin_speed,
            b.peak_pressure_inner * 1e-9,
            if b.outer_control { "outer" } else { "inner" }
        );
    }
    println!("  stiffness (N/m, N/rad, N m/rad; order u_x, u_y, u_z, θ_y, θ_z):");
    for r in &s.stiffness {
        println!("    {}", r.iter().map(|v| format!("{v:>12.4e}")).collect::<Vec<_>>().join(" "));
    }
}

fn contact_json(c: &TractionContact) -> Value {
    json!({
        "load_n": c.load,
        "contact_angle_deg": c.contact_angle.to_degrees(),
        "traction_n": c.traction,
        "moment_n_m": c.moment,
    })
}

fn traction_json(name: &str, t: &TractionEquilibrium) -> Value {
    json!({
        "name": name,
        "shaft_speed_rad_s": t.shaft_speed,
        "axial_load_n": t.axial_load,
        "ring_axial_displacement_m": t.ring_displacement,
        "orbital_speed_rad_s": t.orbital_speed,
        "ball_angular_velocity_rad_s": t.ball_angular_velocity,
        "pitch_angle_deg": t.pitch_angle.map(f64::to_degrees),
        "gyroscopic_moment_n_m": t.gyroscopic_moment,
        "inner_share": t.inner_share,
        "inner": contact_json(&t.inner),
        "outer": contact_json(&t.outer),
    })
}

fn print_traction(name: &str, t: &TractionEquilibrium) {
    println!(
        "bearing {name} at {:.1} rpm, {:.1} N axial, friction from the traction law (no raceway control):",
        t.shaft_speed * 30.0 / std::f64::consts::PI,
        t.axial_load
    );
    let pitch =
        t.pitch_angle.map_or("none (the ball does not spin)".into(), |b| format!("{:.3}°", b.to_degrees()));
    println!(
        "  cage {:.3} rad/s; ring axial displacement {:.4} µm; ball Ω (axial, radial, tangential) {:.2}, {:.2}, {:.2} rad/s, spin-axis pitch β {pitch}",
        t.orbital_speed,
        t.ring_displacement * 1e6,
        t.ball_angular_velocity[0],
        t.ball_angular_velocity[1],
        t.ball_angular_velocity[2],
    );
    match t.inner_share {
        Some(share) => println!(
            "  gyroscopic moment M_g {:.4e} N m, reacted {:.1} % at the inner contact and {:.1} % at the outer",
            t.gyroscopic_moment,
            100.0 * share,
            100.0 * (1.0 - share)
        ),
        None => println!("  no gyroscopic moment (at rest)"),
    }
    for (race, c) in [("inner", &t.inner), ("outer", &t.outer)] {
        println!(
            "  {race}: Q {:.3} N, α {:.4}°, traction (axial, radial, tangential) {:.4}, {:.4}, {:.4} N",
            c.load,
            c.contact_angle.to_degrees(),
            c.traction[0],
            c.traction[1],
            c.traction[2]
        );
    }
}

/// The node's shaft speed (rad/s) at t = 0, if the bearing sits on a spinning node.
fn node_speed(model: &Option<Model>, b: &SceneBearing) -> Option<f64> {
    let (m, node) = (model.as_ref()?, b.component.node.as_ref()?);
    let r = m.structure.find(node)?;
    let p = m.structure.speed_of(r)?;
    Some(m.structure.speeds[p].at(0.0).speed)
}

/// `raceway quasistatic`.
pub fn quasistatic(
    scene: &Path,
    bearing: Option<&str>,
    speed: Option<&str>,
    json: bool,
    traction: bool,
    set: &[String],
) -> Result<()> {
    let out = quasistatic_of(&load_scene(scene, set)?, bearing, speed, json, traction)?;
    if json {
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}

/// The solutions `raceway quasistatic --json` prints (tables printed instead unless `json`).
pub fn quasistatic_of(
    loaded: &LoadedScene,
    bearing: Option<&str>,
    speed: Option<&str>,
    json: bool,
    traction: bool,
) -> Result<Value> {
    let all = bearings_in(loaded).map_err(|e| anyhow::anyhow!("{e}"))?;
    if all.is_empty() {
        bail!("{}: the scene has no `angular_contact_ball_bearing` component", loaded.file);
    }
    let chosen: Vec<&SceneBearing> = match bearing {
        Some(n) => {
            let v: Vec<_> = all.iter().filter(|b| b.component.name == n).collect();
            if v.is_empty() {
                let names: Vec<_> = all.iter().map(|b| format!("`{}`", b.component.name)).collect();
                bail!("no bearing named `{n}`: the scene's bearings are {}", names.join(", "));
            }
            v
        }
        None => all.iter().collect(),
    };
    let cli_speed = match speed {
        Some(s) => {
            Some(AngularVelocity::parse(s).map_err(|e| anyhow::anyhow!("--speed `{s}`: {e}"))?.value())
        }
        None => None,
    };
    let needs_model = cli_speed.is_none()
        && chosen.iter().any(|b| b.component.quasistatic.speed.is_none() && b.component.node.is_some());
    let model = if needs_model { Some(loaded.build().map_err(|e| anyhow::anyhow!("{e}"))?) } else { None };
    let mut out = Vec::new();
    for b in chosen {
        let c = &b.component;
        let w = cli_speed
            .or(c.quasistatic.speed.map(|s| s.value()))
            .or_else(|| node_speed(&model, b))
            .unwrap_or(0.0);
        if traction {
            let t = c
                .traction_equilibrium(w)
                .map_err(|e| anyhow::anyhow!("{}", loaded.error(&b.key, e.to_string())))?;
            if json {
                out.push(traction_json(&c.name, &t));
            } else {
                print_traction(&c.name, &t);
            }
            continue;
        }
        let jh = c.jones_harris().map_err(|e| anyhow::anyhow!("{}", loaded.error(&b.key, e.to_string())))?;
        let op = c.operating(w).map_err(|e| anyhow::anyhow!("{}", loaded.error(&b.key, e.to_string())))?;
        let s = jh.solve(&op).map_err(|e| anyhow::anyhow!("bearing `{}`: {e}", c.name))?;
        if json {
            out.push(bearing_json(&c.name, &s));
        } else {
            print_table(&c.name, &s);
        }
    }
    Ok(json!({ "bearings": out }))
}
