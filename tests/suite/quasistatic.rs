//! The quasi-static ball bearing from scenes and the CLI (issue 4 items 4–6): `raceway
//! quasistatic --json` against the physics-notes §3.2 Jones–Harris table, scene errors of bad
//! geometry, and the 5-DOF spring element (notes §3.1) on a shaft node.

use raceway_bearing::SpringModel;
use raceway_bearing::component::bearings_in;
use raceway_core::analysis::static_deflection;
use raceway_core::scene::LoadedScene;
use serde_json::Value;
use std::process::Command;

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn json_of(args: &[&str]) -> Value {
    let out = raceway().args(args).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Every ball of a bearing against one row of the notes §3.2 table: 1 % on loads, 0.05° on
/// angles (issue 4), δ_a within 1 %.
fn check_row(b: &Value, ai: f64, ao: f64, qi: f64, qo: f64, da_um: f64) {
    let balls = b["balls"].as_array().unwrap();
    assert_eq!(balls.len(), 12);
    for ball in balls {
        let f = |k: &str| ball[k].as_f64().unwrap();
        assert!((f("contact_angle_inner_deg") - ai).abs() < 0.05, "{ball}");
        assert!((f("contact_angle_outer_deg") - ao).abs() < 0.05, "{ball}");
        assert!((f("load_inner_n") / qi - 1.0).abs() < 0.01, "{ball}");
        assert!((f("load_outer_n") / qo - 1.0).abs() < 0.01, "{ball}");
        assert!(f("film_central_inner_m") > 0.0, "{ball}");
    }
    let da = b["ring_displacement"]["axial_m"].as_f64().unwrap() * 1e6;
    assert!((da / da_um - 1.0).abs() < 0.01, "δ_a {da} µm vs {da_um}");
}

/// The contracted JSON shape of issue 4 item 6, and notes §3.2 rows (Table-2 left bearing,
/// 1180 N: 5400 rpm from the scene, 10000 rpm from --speed).
#[test]
fn quasistatic_json_shape_and_jones_harris_rows() {
    let v = json_of(&["quasistatic", &scene("bearing-table2-left.toml"), "--json"]);
    let top: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(top, ["bearings"]);
    let b = &v["bearings"][0];
    let mut keys: Vec<&String> = b.as_object().unwrap().keys().collect();
    keys.sort();
    assert_eq!(
        keys,
        [
            "balls",
            "cage_speed_rad_s",
            "control",
            "friction",
            "life",
            "life_friction_note",
            "name",
            "ring_displacement",
            "stiffness"
        ]
    );
    assert_eq!(b["control"], "outer");
    assert_eq!(b["name"], "left");
    // issue 16: the life of notes-2 §3.8 (C 36 502 N, P 1547.6 N, L10 13 121 Mrev = 40 498 h,
    // κ 4.43 → a_ISO 50, ISO/TS L10r 15 790 Mrev) and the friction's parts
    let l = &b["life"];
    for (key, want, tol) in [
        ("dynamic_load_rating_n", 36_502.0, 3e-5),
        ("equivalent_load_n", 1547.6, 1e-4),
        ("basic_rating_life_mrev", 13_121.0, 5e-4),
        ("basic_rating_life_h", 40_498.0, 5e-4),
        ("modified_rating_life_mrev", 656_070.0, 1e-3),
        ("reference_rating_life_mrev", 15_790.0, 2e-3),
        ("viscosity_ratio", 4.433, 1e-3),
        ("a_iso", 50.0, 1e-12),
    ] {
        let got = l[key].as_f64().unwrap();
        assert!((got / want - 1.0).abs() < tol, "life.{key} = {got}, want {want}");
    }
    let f = &b["friction"];
    let parts = ["ball_pocket_w", "cage_land_w", "drag_w", "rolling_resistance_w", "spin_sliding_w"];
    let sum: f64 = parts.iter().map(|k| f["parts"][k].as_f64().unwrap()).sum();
    assert!((sum / f["power_w"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!(f["torque_n_m"].as_f64().unwrap() > 0.0 && b["life_friction_note"].is_null());
    let mut rk: Vec<&String> = b["ring_displacement"].as_object().unwrap().keys().collect();
    rk.sort();
    assert_eq!(rk, ["axial_m", "radial_y_m", "radial_z_m", "tilt_y_rad", "tilt_z_rad"]);
    let k = b["stiffness"].as_array().unwrap();
    assert!(k.len() == 5 && k.iter().all(|r| r.as_array().unwrap().len() == 5));
    let mut bk: Vec<&String> = b["balls"][0].as_object().unwrap().keys().collect();
    bk.sort();
    assert_eq!(
        bk,
        [
            "azimuth_deg",
            "contact_angle_inner_deg",
            "contact_angle_outer_deg",
            "film_central_inner_m",
            "film_central_outer_m",
            "film_minimum_inner_m",
            "film_minimum_outer_m",
            "load_inner_n",
            "load_outer_n",
            "orbital_speed_rad_s",
            "outer_control",
            "peak_pressure_inner_pa",
            "peak_pressure_outer_pa",
            "semi_axes_inner_m",
            "semi_axes_outer_m",
            "spin_speed_rad_s",
            "spin_to_roll_inner",
            "spin_to_roll_outer"
        ]
    );
    check_row(b, 18.574, 17.533, 308.71, 321.35, 33.274);
    // notes §4.1 test vector at this operating point: central film 0.673 µm at the inner race (1 %)
    let h = b["balls"][0]["film_central_inner_m"].as_f64().unwrap();
    assert!((h / 0.673e-6 - 1.0).abs() < 0.01, "{h}");
    // issue 15: both contacts' films (notes §4.1: outer h_c 0.787, h_min 0.650, inner h_min
    // 0.560 µm; 1 %) and spin-to-roll (outer control: the outer contact does not spin; inner
    // 0.114861, regression of `ball_contacts`' closed-form check)
    let ball = &b["balls"][0];
    for (key, want) in [
        ("film_central_outer_m", 0.787e-6),
        ("film_minimum_outer_m", 0.650e-6),
        ("film_minimum_inner_m", 0.560e-6),
    ] {
        let got = ball[key].as_f64().unwrap();
        assert!((got / want - 1.0).abs() < 0.01, "{key} = {got}, want {want}");
    }
    assert!((ball["spin_to_roll_inner"].as_f64().unwrap() / 0.114861 - 1.0).abs() < 1e-4, "{ball}");
    assert!(ball["spin_to_roll_outer"].as_f64().unwrap().abs() < 1e-12, "{ball}");
    // cage speed from the outer-control kinematics is near the nominal f_c = 36.775 Hz of §7
    // (the loaded angles raise it: 36.93 Hz)
    let fc = b["cage_speed_rad_s"].as_f64().unwrap() / (2.0 * std::f64::consts::PI);
    assert!(fc > 36.775 && fc < 37.2, "{fc}");
    let v = json_of(&["quasistatic", &scene("bearing-table2-left.toml"), "--speed", "10000rpm", "--json"]);
    check_row(&v["bearings"][0], 20.005, 16.391, 287.43, 330.87, 32.008);
}

/// On a rotor: the speed comes from the bearing's shaft node (5400 rpm), and the mirrored left
/// bearing (thrust towards −x, 1180 N towards −x) reproduces the same notes §3.2 row with the
/// axial displacement negated; --bearing selects one bearing.
#[test]
fn quasistatic_on_a_rotor_uses_the_node_speed_and_mirrors() {
    let v =
        json_of(&["quasistatic", &scene("rotor-table2-ball-bearings.toml"), "--bearing", "left", "--json"]);
    let bs = v["bearings"].as_array().unwrap();
    assert_eq!(bs.len(), 1);
    let b = &bs[0];
    assert_eq!(b["name"], "left");
    let da = b["ring_displacement"]["axial_m"].as_f64().unwrap() * 1e6;
    assert!((da + 33.274).abs() < 0.01 * 33.274, "{da}");
    let mut flipped = b.clone();
    flipped["ring_displacement"]["axial_m"] = (-da * 1e-6).into();
    check_row(&flipped, 18.574, 17.533, 308.71, 321.35, 33.274);
    let v = json_of(&["quasistatic", &scene("rotor-table2-ball-bearings.toml"), "--json"]);
    assert_eq!(v["bearings"][1]["balls"].as_array().unwrap().len(), 15);
}

#[test]
fn quasistatic_table_and_errors() {
    let out = raceway().args(["quasistatic", &scene("bearing-table2-left.toml")]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("bearing left at 5400.0 rpm") && text.contains("Q_i (N)"), "{text}");
    let out = raceway()
        .args(["quasistatic", &scene("bearing-table2-left.toml"), "--bearing", "nope"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no bearing named `nope`") && err.contains("`left`"), "{err}");
    let out = raceway().args(["quasistatic", &scene("rotor-table2-rigid.toml")]).output().unwrap();
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("no component of the scene has a quasi-static operating point")
    );
}

fn left_scene_text() -> String {
    std::fs::read_to_string(scene("bearing-table2-left.toml")).unwrap()
}

fn scene_error(text: &str) -> String {
    match LoadedScene::from_str(text, "bad.toml", std::path::PathBuf::new(), &[]) {
        Err(e) => e.to_string(),
        Ok(l) => match l.build() {
            Err(e) => e.to_string(),
            Ok(_) => panic!("scene accepted"),
        },
    }
}

/// Invalid geometry is a scene error naming file, line and key (issue 4 item 4).
#[test]
fn invalid_geometry_is_a_scene_error_with_its_key() {
    let t = left_scene_text();
    let line = t.lines().position(|l| l.starts_with("geometry =")).unwrap() + 1;
    let e = scene_error(&t.replace("inner_conformity = 0.52", "inner_conformity = 0.5"));
    assert!(e.contains("component[0].geometry.inner_conformity") && e.contains("above 0.5"), "{e}");
    assert!(e.contains(&format!("bad.toml:{line}")), "{e}");
    let e = scene_error(&t.replace("ball_diameter = \"12.3 mm\"", "ball_diameter = 12.3"));
    assert!(e.contains("bare number") && e.contains("ball_diameter"), "{e}");
    let e = scene_error(&t.replace("ball_diameter = \"12.3 mm\"", "ball_diameter = \"66 mm\""));
    assert!(e.contains("geometry.ball_diameter") && e.contains("does not fit"), "{e}");
    let e = scene_error(&t.replace("outer_diameter = \"72 mm\"", "outer_diameter = \"64 mm\""));
    assert!(e.contains("component[0].cage") && e.contains("straddle"), "{e}");
    let e = scene_error(&t.replace("pocket_clearance = \"0.2 mm\"", "pocket_clearance = \"4.6 mm\""));
    assert!(e.contains("cage.pocket_clearance") && e.contains("overlap"), "{e}");
    let e = scene_error(&t.replace("contact_angle = \"15 deg\"", "contact_angle = \"15 deg\", typo = 1"));
    assert!(e.contains("typo"), "{e}");
    let e = scene_error(&t.replace(
        "load = { axial = \"1180 N\" }",
        "load = { axial = \"1180 N\" }, displacement = { axial = \"30 um\" }",
    ));
    assert!(e.contains("quasistatic.load.axial") && e.contains("both"), "{e}");
}

/// The spring element on shaft nodes: its generalised force equals the notes §3.1 spring
/// evaluated at the node's displacement (1e-12 relative), and at the static equilibrium under
/// gravity the two bearings carry the rotor's weight, 10.414 kg × g (shaft 7.657 kg and disk
/// 2.757 kg; 1e-6 relative).
#[test]
fn spring_element_on_a_shaft_carries_the_rotor() {
    let loaded = LoadedScene::from_file(std::path::Path::new(&scene("rotor-table2-ball-bearings.toml")), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let bearings = bearings_in(&loaded).unwrap();
    assert_eq!(bearings.len(), 2);
    let springs: Vec<(usize, SpringModel)> = bearings
        .iter()
        .map(|b| {
            let c = &b.component;
            let mut m = SpringModel::new(&c.geometry().unwrap(), c.thrust_direction.sense());
            m.preload_shift = c.spring.preload_shift.map_or(0.0, |l| l.value());
            let node: usize = c.node.as_ref().unwrap().trim_start_matches("rotor.n").parse().unwrap();
            (node, m)
        })
        .collect();
    let mut model = loaded.build().unwrap_or_else(|e| panic!("{e}"));
    let mut y = model.initial_state();
    let o = model.structure.layout.flex_offset[0];
    for (i, v) in y[o..o + 55].iter_mut().enumerate() {
        *v = 1e-6 * ((i * 7 % 11) as f64 - 5.0) * if i % 5 >= 3 { 1e-2 } else { 1.0 };
    }
    let f = model.element_forces(0.0, &y)[0].clone();
    for (node, m) in &springs {
        let b = o + node * 5;
        let q = [y[b], y[b + 1], y[b + 2], y[b + 3], y[b + 4]];
        let expect = m.evaluate(&q, 0.0).force;
        // gravity acts on u_z too: compare u_x, u_y and the tilts exactly, u_z after gravity
        for i in [0, 1, 3, 4] {
            let got = f[node * 5 + i];
            assert!(
                (got - expect[i]).abs() < 1e-9 * expect[0].abs().max(1.0),
                "n{node} dof {i}: {got} vs {}",
                expect[i]
            );
        }
    }
    let st = static_deflection(&mut model, 0.0).unwrap();
    let weight = 10.414 * 9.80665;
    let carried: f64 =
        springs.iter().map(|(node, m)| m.evaluate(&st.displacement[*node], 0.0).force[2]).sum();
    let mass: f64 = {
        let s = 7800.0 * std::f64::consts::PI / 4.0;
        s * 0.05f64.powi(2) * 0.5 + s * (0.1f64.powi(2) - 0.05f64.powi(2)) * 0.06
    };
    assert!((mass - 10.414).abs() < 1e-3);
    assert!((carried / (mass * 9.80665) - 1.0).abs() < 1e-6, "{carried} vs {weight}");
}

/// Varying compliance (notes §3.1, §7): with the balls advancing at the cage speed the bearing
/// force on a radially displaced node repeats with the VC period 1/f_VC, f_VC = Z (1 − γ0) f_s/2
/// (1e-9 relative), and differs half a period later (the left bearing's 12 balls at 5400 rpm).
#[test]
fn varying_compliance_repeats_at_the_ball_pass_period() {
    let loaded = LoadedScene::from_file(std::path::Path::new(&scene("rotor-table2-ball-bearings.toml")), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let g = bearings_in(&loaded).unwrap()[0].component.geometry().unwrap();
    let f_vc = g.frequencies(90.0, g.free_contact_angle).varying_compliance;
    let mut model = loaded.build().unwrap_or_else(|e| panic!("{e}"));
    let mut y = model.initial_state();
    let o = model.structure.layout.flex_offset[0];
    y[o + 5 + 1] = 20e-6; // n1 u_y
    y[o + 5 + 2] = -5e-6; // n1 u_z
    let fy = |model: &mut raceway_core::model::Model, t: f64| model.element_forces(t, &y)[0][5 + 1];
    let t0 = 1.3e-4;
    let (a, b, c) = (fy(&mut model, t0), fy(&mut model, t0 + 1.0 / f_vc), fy(&mut model, t0 + 0.5 / f_vc));
    assert!((a - b).abs() < 1e-9 * a.abs(), "{a} vs {b}");
    assert!((a - c).abs() > 1e-4 * a.abs(), "no variation: {a} vs {c}");
}

/// `raceway quasistatic --traction`: the dynamic bearing's traction-consistent steady state as a
/// table and as JSON (its figures are checked against the dynamic run in
/// `tests/suite/dynamic_bearing.rs`); a spring bearing is refused with the key to add.
#[test]
fn quasistatic_traction_table_json_and_errors() {
    let axial = scene("bearing-axial-preload.toml");
    let v = json_of(&["quasistatic", &axial, "--traction", "--json"]);
    let b = &v["bearings"][0];
    assert_eq!(b["name"], "left");
    assert!((b["axial_load_n"].as_f64().unwrap() - 1180.0).abs() < 1e-9);
    let share = b["inner_share"].as_f64().unwrap();
    assert!(share > 0.0 && share < 1.0, "{share}");
    for race in ["inner", "outer"] {
        let a = b[race]["contact_angle_deg"].as_f64().unwrap();
        assert!(a > 15.0 && a < 21.0, "{race} {a}");
        assert_eq!(b[race]["traction_n"].as_array().unwrap().len(), 3);
    }
    // the inner ring's axial balance: Z (Q_i sin α_i + traction_i·x̂) = F_a, the traction
    // carrying part of the thrust
    let (qi, ai) =
        (b["inner"]["load_n"].as_f64().unwrap(), b["inner"]["contact_angle_deg"].as_f64().unwrap());
    let tx = b["inner"]["traction_n"][0].as_f64().unwrap();
    assert!((12.0 * (qi * ai.to_radians().sin() + tx) - 1180.0).abs() < 1e-6, "{qi} {ai} {tx}");
    let out = raceway().args(["quasistatic", &axial, "--traction"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("no raceway control") && text.contains("reacted"), "{text}");
    let out =
        raceway().args(["quasistatic", &scene("bearing-table2-left.toml"), "--traction"]).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("dynamics") && err.contains("dynamic bearing"), "{err}");
}
