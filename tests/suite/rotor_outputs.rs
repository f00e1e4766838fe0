//! What the rotordynamic commands report (issue 18): critical speeds without heavily damped
//! roots, each crossing with its damping ratio; the mass properties of `raceway info` against a
//! hand computation; lateral modes only; a rotor free to slide axially in `modal`.

use crate::common;

use raceway_core::analysis::{
    MAX_CRITICAL_DAMPING_RATIO, Whirl, campbell, campbell_with_damping_limit, modal, static_deflection,
};
use raceway_core::fem::ShaftComponent;
use std::f64::consts::PI;
use std::process::Command;

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

/// The Table-1 rig rotor (355 mm, 10 mm shaft, 72 mm disk) on soft, damped supports: k = 2e4 N/m
/// and c = 100 N s/m at each end, `u_x` held at the left. Its conical and translational modes are
/// nearly critically damped at low speed and cross 1× at ≈ 25 rpm; the translational mode's
/// crossing near 1670 rpm is the critical speed.
fn soft_rotor(elements: usize) -> String {
    format!(
        r#"
[simulation]
duration = "1 s"

[[component]]
type = "shaft"
name = "rotor"
material = {{ youngs_modulus = "211 GPa", poisson_ratio = 0.3, density = "7950 kg/m^3" }}
speed = "3000 rpm"
segments = [{{ length = "355 mm", outer_diameter = "10 mm", elements = {elements} }}]
disks = [{{ at = "177.5 mm", outer_diameter = "72 mm", inner_diameter = "10 mm", width = "25.7 mm" }}]
supports = [
  {{ name = "left", node = 0, fixed = ["u_x"], stiffness = {{ yy = "2e4 N/m", zz = "2e4 N/m" }}, damping = {{ yy = "100 N s/m", zz = "100 N s/m" }} }},
  {{ name = "right", node = {elements}, stiffness = {{ yy = "2e4 N/m", zz = "2e4 N/m" }}, damping = {{ yy = "100 N s/m", zz = "100 N s/m" }} }},
]
"#
    )
}

#[test]
fn heavily_damped_crossings_are_not_critical_speeds() {
    let mut model = common::load(&soft_rotor(8)).build().unwrap();
    let speeds: Vec<f64> = (0..=40).map(|i| 50.0 * i as f64).collect();
    let c = campbell(&mut model, &speeds, 6, &[1.0]).unwrap();
    assert_eq!(c.max_damping_ratio, MAX_CRITICAL_DAMPING_RATIO);
    for k in &c.damped {
        eprintln!(
            "measured: damped crossing {:.2} rpm, {:.4} Hz, ζ {:.4}, {:?}",
            k.speed_rpm, k.frequency_hz, k.damping_ratio, k.whirl
        );
    }
    // the roots near ζ = 1 cross 1× in the first speed step, and are listed apart
    assert!(!c.damped.is_empty(), "the over-damped roots cross 1× at low speed");
    for k in &c.damped {
        assert!(k.damping_ratio >= 0.5 && k.speed_rpm < 50.0, "{k:?}");
    }
    let first = c.criticals.first().expect("a critical speed");
    eprintln!(
        "measured: first critical {:.3} rpm, ζ {:.5}, mode {}",
        first.speed_rpm, first.damping_ratio, first.mode
    );
    // regression value of this model (8 elements; 20 elements give 1674.5 rpm)
    assert!((first.speed_rpm - 1674.5).abs() < 2.0, "{first:?}");
    assert_eq!(first.whirl, Whirl::Forward);
    assert!(c.criticals.iter().chain(&c.backward).chain(&c.other).all(|k| k.damping_ratio < 0.5));
    // the damping ratio of a crossing is the mode's there (interpolated between speeds)
    let at = modal(&mut model, first.speed_rpm * PI / 30.0).unwrap();
    let mode = &at.modes[first.mode - 1];
    assert!((mode.frequency_hz - first.frequency_hz).abs() < 1e-3 * first.frequency_hz, "{mode:?}");
    assert!(
        (mode.damping_ratio - first.damping_ratio).abs() < 1e-3,
        "{} vs {}",
        mode.damping_ratio,
        first.damping_ratio
    );
    assert!(first.damping_ratio > 0.1, "the supports damp this mode too: {first:?}");

    // a limit of 1 keeps every crossing: the over-damped roots come first again
    let all = campbell_with_damping_limit(&mut model, &speeds, 6, &[1.0], 1.0).unwrap();
    assert!(all.damped.is_empty());
    assert!(
        all.criticals[0].speed_rpm < 50.0 && all.criticals[0].damping_ratio > 0.98,
        "{:?}",
        all.criticals[0]
    );
    assert!(all.criticals.iter().any(|k| (k.speed_rpm - first.speed_rpm).abs() < 1e-9));
}

#[test]
fn criticals_json_gives_damping_ratios_and_the_cli_can_keep_damped_crossings() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("soft.toml");
    std::fs::write(&scene, soft_rotor(6)).unwrap();
    let read = |out: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join("criticals.json")).unwrap()).unwrap()
    };
    let run = |extra: &[&str], out: &std::path::Path| {
        let o = raceway()
            .arg("campbell")
            .arg(&scene)
            .args(["--speeds", "0:2000:100rpm", "--modes", "6", "--out"])
            .arg(out)
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stderr).to_string()
    };
    let (a, b) = (dir.path().join("default"), dir.path().join("all"));
    let note = run(&[], &a);
    assert!(note.contains("damping ratio ≥ 0.5 left out"), "{note}");
    let c = read(&a);
    assert_eq!(c["max_damping_ratio"], 0.5);
    let speeds = c["critical_speeds_rpm"].as_array().unwrap();
    assert!(speeds[0].as_f64().unwrap() > 1000.0, "{c}");
    let damped = c["damped_crossings"].as_array().unwrap();
    assert!(!damped.is_empty(), "{c}");
    for k in damped.iter().chain(c["crossings"].as_array().unwrap()) {
        for field in ["speed_rpm", "frequency_hz", "mode", "order", "whirl", "damping_ratio"] {
            assert!(k.get(field).is_some(), "{field} in {k}");
        }
    }
    run(&["--max-damping-ratio", "1"], &b);
    let c = read(&b);
    assert!(c["damped_crossings"].as_array().unwrap().is_empty());
    assert!(c["critical_speeds_rpm"][0].as_f64().unwrap() < 100.0, "{c}");
}

/// A uniform steel shaft (0.5 m, 50 mm, 10 elements) with a disk by mass properties on node 8.
const SHAFT_AND_DISK: &str = r#"
[simulation]
duration = "1 s"

[[component]]
type = "shaft"
name = "rotor"
material = { youngs_modulus = "208 GPa", poisson_ratio = 0.3, density = "7800 kg/m^3" }
segments = [{ length = "500 mm", outer_diameter = "50 mm", elements = 10 }]
disks = [{ name = "impeller", node = 8, mass = "2 kg", polar_inertia = "0.01 kg m^2", diametral_inertia = "0.006 kg m^2" }]
supports = [{ node = 0, fixed = ["u_x", "u_y", "u_z"] }, { node = 10, fixed = ["u_y", "u_z"] }]
"#;

/// Hand computation: a solid cylinder m = ρπd²L/4, I_p = m d²/8, I_t = m (L²/12 + d²/16) about
/// its middle; the disk adds m_d, I_p,d, I_d,d and m_d (x_d − x_c)² (parallel axes).
fn hand() -> ([f64; 4], [f64; 4]) {
    let (rho, l, d) = (7800.0, 0.5, 0.05);
    let m = rho * PI * d * d / 4.0 * l;
    let shaft = [m, 0.25, m * d * d / 8.0, m * (l * l / 12.0 + d * d / 16.0)];
    let (md, xd) = (2.0, 0.4);
    let total = m + md;
    let xc = (m * 0.25 + md * xd) / total;
    let it = shaft[3] + m * (0.25 - xc).powi(2) + 0.006 + md * (xd - xc).powi(2);
    (shaft, [total, xc, shaft[2] + 0.01, it])
}

#[test]
fn mass_properties_match_the_hand_computation() {
    let table: toml::Table = toml::from_str(SHAFT_AND_DISK).unwrap();
    let mut c = table["component"][0].as_table().unwrap().clone();
    c.remove("type");
    let shaft: ShaftComponent = toml::Value::Table(c).try_into().unwrap();
    let s = shaft.mass_summary().unwrap();
    let (bare, rotor) = hand();
    for (got, want, what) in [(s.shaft, bare, "shaft"), (s.rotor, rotor, "shaft and disk")] {
        let got = [got.mass, got.centre_x, got.polar, got.transverse];
        eprintln!("measured: {what}: {got:?}, hand {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= 1e-12 * w.abs(), "{what}: {got:?} vs {want:?}");
        }
    }
    assert_eq!(s.disks.len(), 1);
    let d = &s.disks[0];
    assert_eq!((d.name.as_deref(), d.node), (Some("impeller"), 8));
    assert!(
        (d.x - 0.4).abs() < 1e-12 && d.disk.mass == 2.0 && d.disk.polar == 0.01 && d.disk.diametral == 0.006
    );
}

#[test]
fn info_prints_the_mass_properties() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("rotor.toml");
    std::fs::write(&scene, SHAFT_AND_DISK).unwrap();
    let o = raceway().arg("info").arg(&scene).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let (bare, rotor) = hand();
    let line = |m: [f64; 4]| {
        format!(
            "mass {:.6} kg, centre of mass x = {:.3} mm; about it: polar inertia {:.6e} kg m^2, transverse inertia {:.6e} kg m^2",
            m[0],
            m[1] * 1e3,
            m[2],
            m[3]
        )
    };
    for want in [
        format!(
            "flexible body rotor: 11 nodes, 55 DOF (5 fixed)\n  as a rigid body (with its disks and attached bodies): mass {:.6} kg, centre of mass x = {:.3} mm; transverse inertia about it {:.6e} kg m^2",
            rotor[0],
            rotor[1] * 1e3,
            rotor[3]
        ),
        format!("shaft rotor alone (no disks): {}", line(bare)),
        "disk impeller on rotor.n8 (x = 400.000 mm): mass 2.000000 kg, polar inertia 1.000000e-2 kg m^2, diametral inertia 6.000000e-3 kg m^2".into(),
        format!("shaft rotor with its disks: {}", line(rotor)),
    ] {
        assert!(text.contains(&want), "info should print\n{want}\n---\n{text}");
    }
}

/// A short shaft held axially at one end by a soft axial spring: its first axial mode lies
/// among the first lateral ones.
const AXIAL: &str = r#"
[simulation]
duration = "1 s"

[[component]]
type = "shaft"
name = "rotor"
material = "steel"
speed = "1000 rpm"
segments = [{ length = "300 mm", outer_diameter = "30 mm", elements = 6 }]
supports = [
  { node = 0, stiffness = { xx = "1e5 N/m", yy = "1e7 N/m", zz = "1e7 N/m" } },
  { node = 6, stiffness = { yy = "1e7 N/m", zz = "1e7 N/m" } },
]

[[element]]
type = "gravity"
"#;

#[test]
fn modal_lateral_leaves_out_axial_modes() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("axial.toml");
    std::fs::write(&scene, AXIAL).unwrap();
    let modes = |extra: &[&str]| -> Vec<serde_json::Value> {
        let o = raceway()
            .arg("modal")
            .arg(&scene)
            .args(["--speed", "1000rpm", "--modes", "6", "--json"])
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["modes"].as_array().unwrap().clone()
    };
    let all = modes(&[]);
    let lateral = modes(&["--lateral"]);
    let axial = |m: &serde_json::Value| m["whirl"] == "axial";
    assert!(all.iter().any(axial), "the soft axial spring puts an axial mode among the first six: {all:?}");
    assert_eq!(lateral.len(), 6);
    assert!(!lateral.iter().any(axial), "{lateral:?}");
    // the lateral modes are the same, in the same order
    let expect: Vec<_> = all.iter().filter(|m| !axial(m)).collect();
    for (a, b) in expect.iter().zip(&lateral) {
        assert_eq!(a["frequency_hz"], b["frequency_hz"]);
    }
}

#[test]
fn a_rotor_free_to_slide_axially_has_a_rigid_body_root_in_modal() {
    // no `u_x` held, gravity on: modal counts the axial slide as a rigid-body root, like the
    // lateral ones of a free-free rotor, and the lateral modes are those with `u_x` held
    let free = AXIAL.replace("xx = \"1e5 N/m\", ", "");
    let mut model = common::load(&free).build().unwrap();
    let r = modal(&mut model, 1000.0 * PI / 30.0).unwrap();
    assert_eq!(r.rigid_body_roots, 1);
    assert!(r.divergent_roots.is_empty());
    let held = AXIAL.replace("xx = \"1e5 N/m\", ", "").replace("node = 0, ", "node = 0, fixed = [\"u_x\"], ");
    let mut model_held = common::load(&held).build().unwrap();
    let h = modal(&mut model_held, 1000.0 * PI / 30.0).unwrap();
    assert_eq!(h.rigid_body_roots, 0);
    let lateral = |r: &raceway_core::analysis::ModalResult| -> Vec<f64> {
        r.modes.iter().filter(|m| m.whirl != Whirl::Axial).map(|m| m.frequency_hz).take(8).collect()
    };
    let (a, b) = (lateral(&r), lateral(&h));
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() <= 1e-7 * y, "{a:?} vs {b:?}");
    }
    // the static deflection of a rotor free to slide stays undetermined: refused, naming u_x
    let err = static_deflection(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("free rigid-body motion") && err.contains("u_x"), "{err}");
    // a load along the free motion has no equilibrium: refused in modal too
    let pushed = format!(
        "{free}\n[[element]]\ntype = \"point_force\"\nbody = \"rotor.n3\"\nforce = [\"10 N\", \"0 N\", \"0 N\"]\n"
    );
    let mut model = common::load(&pushed).build().unwrap();
    let err = modal(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("free rigid-body motion") && err.contains("u_x"), "{err}");
}
