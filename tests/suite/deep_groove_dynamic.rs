//! The dynamic deep-groove ball bearing (issue 15): the 209-size bearing of
//! `plugins/bearing/tests/deep_groove.rs` (Z = 9, D = 12.7 mm, d_m = 65 mm, f = 0.52,
//! P_d = 15 µm) with every ball and the cage as bodies, on a rigid shaft at 3000 rpm. Its grooves
//! are full on both sides, so an axial load either way loads the balls at ±α; the steady state
//! must equal the Jones–Harris solution of the same scene (`raceway quasistatic --json`, which
//! `deep_groove.rs` checks against Harris' closed forms), and the two thrust directions must
//! mirror each other.

use crate::common;

use raceway_bearing as _;
use std::process::Command;

const SCENE: &str = r#"
name = "209 deep-groove bearing, dynamic"
[simulation]
duration = "4 ms"
method = "dopri5"
rtol = 1e-6
atol = { length = "1e-9 m", velocity = "1e-5 m/s", angular_velocity = "1e-3 rad/s", spin = "1e-2 rad/s" }
[output]
rate = "20 kHz"
[[component]]
type = "rigid_shaft"
name = "shaft"
mass = "0.8 kg"
polar_inertia = "2e-4 kg m^2"
diametral_inertia = "2e-4 kg m^2"
speed = "3000 rpm"
[[component]]
type = "angular_contact_ball_bearing"
name = "dg"
node = "shaft.n0"
geometry = { ball_count = 9, ball_diameter = "12.7 mm", pitch_diameter = "65 mm", radial_clearance = "15 um", inner_conformity = 0.52, outer_conformity = 0.52 }
cage = { inner_diameter = "61 mm", outer_diameter = "70 mm", width = "15 mm", guide_clearance = "0.4 mm", pocket_clearance = "0.2 mm" }
lubricant = { viscosity = "0.033 Pa s", pressure_viscosity = "1.28e-8 1/Pa", density = "980 kg/m^3" }
quasistatic = { load = { axial = "2000 N" } }
[component.dynamics]
strips = 9
damping_ratio = 0.05
traction = { type = "adore" }
film = { type = "hamrock_dowson" }
[[element]]
type = "point_force"
name = "load"
body = "shaft.n0"
force = ["2000 N", "0 N", "0 N"]
"#;

/// Means over the second half of a run of `channels`, with the scene overridden by `sets`.
fn late_means(sets: &[&str], channels: &[&str]) -> Vec<f64> {
    let scene = common::load_with(SCENE, sets);
    let t_end = scene.scene.simulation.duration.value();
    common::channel_means(&scene, channels, 5e-5, 0.5 * t_end)
}

/// The Jones–Harris solution of the scene at its speed (the `quasistatic` JSON's bearing).
fn quasistatic(sets: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dg.toml");
    std::fs::write(&path, SCENE).unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_raceway"));
    cmd.arg("quasistatic").arg(&path).args(["--speed", "3000rpm", "--json"]);
    for s in sets {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["bearings"][0].clone()
}

#[test]
fn axial_load_either_way_matches_jones_harris_and_mirrors() {
    let ch = ["shaft.n0.u_x", "dg.inner_race.ball0.load", "dg.inner_race.ball0.contact_angle"];
    let plus = late_means(&[], &ch);
    let minus = late_means(
        &["load.force=[\"-2000 N\", \"0 N\", \"0 N\"]", "dg.quasistatic.load.axial=\"-2000 N\""],
        &ch,
    );
    let qs = quasistatic(&[]);
    let (qs_ux, qs_q, qs_a) = (
        qs["ring_displacement"]["axial_m"].as_f64().unwrap(),
        qs["balls"][0]["load_inner_n"].as_f64().unwrap(),
        qs["balls"][0]["contact_angle_inner_deg"].as_f64().unwrap().to_radians(),
    );
    println!(
        "+x: u_x {:.4} µm (JH {:.4}), Q {:.3} N (JH {:.3}), α_i {:.4}° (JH {:.4}°); -x: u_x {:.4} µm, Q {:.3} N, α_i {:.4}°",
        plus[0] * 1e6,
        qs_ux * 1e6,
        plus[1],
        qs_q,
        plus[2].to_degrees(),
        qs_a.to_degrees(),
        minus[0] * 1e6,
        minus[1],
        minus[2].to_degrees()
    );
    // the steady state is the Jones–Harris one (the dynamic contact takes K at its own angle and
    // the balls' traction and spin; 0.5 %)
    assert!((plus[0] / qs_ux - 1.0).abs() < 5e-3);
    assert!((plus[1] / qs_q - 1.0).abs() < 5e-3);
    assert!((plus[2] / qs_a - 1.0).abs() < 5e-3);
    // the other thrust direction loads the other groove flanks: the mirror image
    assert!((minus[0] + plus[0]).abs() < 1e-9 * plus[0].abs());
    assert!((minus[1] / plus[1] - 1.0).abs() < 1e-9);
    assert!((minus[2] + plus[2]).abs() < 1e-9 * plus[2].abs());
    // regression (this build, 2026-12-17)
    assert!((plus[0] - 155.0044e-6).abs() < 0.001e-6, "u_x {}", plus[0]);
    assert!((plus[1] - 748.031).abs() < 0.01, "Q {}", plus[1]);
}

#[test]
fn radial_load_with_clearance_settles_at_the_jones_harris_displacement() {
    let sets = [
        "load.force=[\"0 N\", \"-4000 N\", \"0 N\"]",
        "dg.quasistatic.load={radial_y=\"-4000 N\"}",
        "simulation.duration=\"6 ms\"",
    ];
    let m = late_means(&sets, &["shaft.n0.u_x", "shaft.n0.u_y"]);
    let qs = quasistatic(&sets[1..2]);
    let qs_uy = qs["ring_displacement"]["radial_y_m"].as_f64().unwrap();
    println!("u_y {:.4} µm (JH {:.4} µm, ball 0 on +y), u_x {:.3e} m", m[1] * 1e6, qs_uy * 1e6, m[0]);
    // the mean over the ball passes against the solution at one phase: 1 % (the varying
    // compliance swings u_y by ±0.2 %)
    assert!((m[1] / qs_uy - 1.0).abs() < 1e-2);
    // no thrust from a radial load on a deep groove
    assert!(m[0].abs() < 1e-12);
    // regression (this build, 2026-12-17)
    assert!((m[1] + 39.1842e-6).abs() < 0.002e-6, "u_y {}", m[1]);
}
