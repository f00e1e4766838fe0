//! The cylindrical roller bearing in scenes (issue 14): `raceway quasistatic --json` of the
//! spindle's rear bearing, the spring element against the quasi-static model on a shaft node,
//! and regression values of the spindle's modes (the bearing in the linear analyses).

use raceway_core::scene::LoadedScene;
use raceway_roller::RollerBearingComponent;
use serde_json::Value;
use std::process::Command;

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_raceway")).args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    out.stdout
}

#[test]
fn quasistatic_json_of_the_spindle_rear_bearing() {
    let v: Value = serde_json::from_slice(&run(&[
        "quasistatic",
        &scene("spindle-db-crb.toml"),
        "--json",
        "--bearing",
        "rear",
    ]))
    .unwrap();
    let b = &v["bearings"][0];
    assert_eq!(b["name"], "rear");
    for k in ["ring_displacement", "stiffness", "cage_speed_rad_s", "rollers"] {
        assert!(!b[k].is_null(), "missing {k}: {b}");
    }
    let rollers = b["rollers"].as_array().unwrap();
    assert_eq!(rollers.len(), 22);
    let f = |r: &Value, k: &str| r[k].as_f64().unwrap();
    assert_eq!(f(&rollers[0], "azimuth_deg"), 0.0);
    // the rollers carry the 150 N radial load (−4 µm clearance: every roller loaded)
    let fy: f64 = rollers.iter().map(|r| f(r, "load_inner_n") * f(r, "azimuth_deg").to_radians().cos()).sum();
    assert!((fy / 150.0 - 1.0).abs() < 1e-8, "{fy}");
    for r in rollers {
        assert_eq!(r["slice_loads_inner_n"].as_array().unwrap().len(), 30);
        // outer = inner + centrifugal force for a flat-on-average roller at 18000 rpm
        assert!((f(r, "load_outer_n") - f(r, "load_inner_n") - f(b, "centrifugal_force_n")).abs() < 1e-6);
        assert_eq!(f(r, "skew_rad"), 0.0);
    }
    // regression (this model, 2026-12-17): roller 0, cage speed, K_yy
    assert!((f(&rollers[0], "load_inner_n") - 167.170).abs() < 1e-3, "{}", rollers[0]);
    assert!((f(b, "cage_speed_rad_s") - 833.029).abs() < 1e-3);
    let kyy = b["stiffness"][1][1].as_f64().unwrap();
    assert!((kyy / 1.5147e9 - 1.0).abs() < 1e-4, "{kyy}");
    // the half-space pressure along the most loaded roller (roller 0 on the load line): its
    // strips carry that roller's inner load, w_i = 2πR p_i²/E′ (2D Hertz) summed over l/30
    let e = &b["edge_pressure"];
    assert_eq!(e["roller"].as_u64(), Some(0));
    let p: Vec<f64> =
        e["pressure_mpa"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap() * 1e6).collect();
    assert_eq!(p.len(), 30);
    assert_eq!(rollers[0]["edge_pressure_mpa"], e["pressure_mpa"]);
    let (r, ep) = (4.5e-3 * (1.0 - 9.0 / 77.5), 208e9 / (1.0 - 0.09));
    let carried: f64 = p.iter().map(|p| 2.0 * std::f64::consts::PI * r * p * p / ep * 9e-3 / 30.0).sum();
    eprintln!(
        "measured: edge pressure peak {:.2} MPa, middle {:.2} MPa, strips carry {carried:.4} N of {:.4} N",
        f(e, "peak_mpa"),
        f(e, "centre_mpa"),
        f(&rollers[0], "load_inner_n")
    );
    assert!((carried / f(&rollers[0], "load_inner_n") - 1.0).abs() < 1e-6, "{carried}");
    // regression (this solver, 2026-12-17): a Lundberg roller below its design load peaks in the middle
    assert!((f(e, "peak_mpa") - 467.88).abs() < 0.01 && f(e, "peak_mpa") == f(e, "centre_mpa"));
}

/// The component's `[[component]]` table `i` of a loaded scene.
fn component(loaded: &LoadedScene, i: usize) -> RollerBearingComponent {
    let mut t = loaded.table["component"][i].as_table().unwrap().clone();
    t.remove("type");
    toml::Value::Table(t).try_into().unwrap()
}

#[test]
fn spring_element_is_the_quasistatic_model_on_its_node() {
    let loaded = LoadedScene::from_file(std::path::Path::new(&scene("gearbox-crb-ball.toml")), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let crb = component(&loaded, 1);
    let model = crb.model().unwrap();
    let mut m = loaded.build().unwrap_or_else(|e| panic!("{e}"));
    let mut y = m.initial_state();
    let o = m.structure.layout.flex_offset[0];
    let q = [-3e-6, -8e-6, -15e-6, 2e-5, -1e-5];
    y[o..o + 5].copy_from_slice(&q);
    let f = m.element_forces(0.0, &y)[0].clone();
    let expect = model.ring_load(&q, 3000.0 * std::f64::consts::PI / 30.0, 0.0, false, |_| ()).force;
    // gravity (consistent FE loads) also acts on u_z and θ_y of the node: compare the other DOFs
    for i in [0, 1, 4] {
        assert!((f[i] - expect[i]).abs() < 1e-9 * expect[2].abs(), "dof {i}: {} vs {}", f[i], expect[i]);
    }
    // the NJ flange (−x thrust) is loaded when the shaft moves −x and pushes it back
    assert!(expect[0] > 100.0, "{expect:?}");
}

#[test]
fn spindle_modes_regression() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    run(&["modal", &scene("spindle-db-crb.toml"), "--speed", "18000rpm", "--out", out]);
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("modes.json")).unwrap()).unwrap();
    let hz: Vec<f64> =
        v["modes"].as_array().unwrap().iter().map(|m| m["frequency_hz"].as_f64().unwrap()).collect();
    // first bending pair at 18000 rpm (this model, 2026-12-17)
    assert!((hz[1] / 778.4608 - 1.0).abs() < 1e-6 && (hz[2] / 810.9285 - 1.0).abs() < 1e-6, "{hz:?}");
}
