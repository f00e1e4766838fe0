//! A traction law defined outside the plugin crates (this crate's `user_linear`) is found by
//! its tag, deserialised with units into `Box<dyn TractionLaw>`, and used from a scene file.

use raceway_core::record::read_npy;
use raceway_core::scene::LoadedScene;
use raceway_core::sim::{RunOptions, run};
use raceway_tribology::traction::{TractionInput, TractionLaw};
use serde::Deserialize;

// Name the crate so that its typetag registrations are linked in (DESIGN.md idea 2).
use raceway_user_law as _;

#[derive(Deserialize)]
struct Holder {
    traction: Box<dyn TractionLaw>,
}

fn input(vx: f64, vy: f64) -> TractionInput {
    TractionInput { slip_velocity: [vx, vy], entrainment_speed: 2.0, pressure: 1e9, film_thickness: 1e-7 }
}

#[test]
fn user_law_deserialises_from_a_toml_table_and_evaluates() {
    // slope 100 s/km = 0.1 s/m: μ⃗ = −0.1·v, so v = (3, −4) m/s gives (−0.3, 0.4) (exact, 1e-15).
    let h: Holder = toml::from_str(r#"traction = { type = "user_linear", slope = "100 s/km" }"#)
        .unwrap_or_else(|e| panic!("{e}"));
    let mu = h.traction.coefficient(&input(3.0, -4.0));
    assert!((mu[0] + 0.3).abs() < 1e-15 && (mu[1] - 0.4).abs() < 1e-15, "{mu:?}");
    let h: Holder =
        toml::from_str(r#"traction = { type = "user_linear", slope = "0.1 s/m", max_mu = 0.2 }"#).unwrap();
    let mu = h.traction.coefficient(&input(3.0, -4.0));
    assert!((mu[0] + 0.12).abs() < 1e-15 && (mu[1] - 0.16).abs() < 1e-15, "saturated at 0.2: {mu:?}");
    // The built-in laws are still there next to the user's.
    let h: Holder = toml::from_str(r#"traction = { type = "coulomb", mu = 0.1 }"#).unwrap();
    assert_eq!(h.traction.coefficient(&input(0.0, 1.0)), [0.0, -0.1]);
}

#[test]
fn user_law_parameters_are_checked() {
    let err = |s: &str| toml::from_str::<Holder>(s).err().expect(s).to_string();
    assert!(err(r#"traction = { type = "user_linear", slope = 0.1 }"#).contains("bare number"));
    assert!(
        err(r#"traction = { type = "user_linear", slope = "0.1 m/s" }"#)
            .contains("expected an inverse speed")
    );
    assert!(
        err(r#"traction = { type = "user_linear", slope = "0.1 s/m", gain = 2 }"#).contains("unknown field")
    );
}

const SCENE: &str = r#"
[simulation]
duration = "2 s"

[output]
rate = "100 Hz"
channels = ["puck.velocity.x", "puck.velocity.y"]

[[component]]
type = "rigid_body"
name = "puck"
mass = "2 kg"
inertia = ["1 kg m^2", "1 kg m^2", "1 kg m^2"]
velocity = ["3 m/s", "-4 m/s", "0 m/s"]

[[element]]
type = "user_sliding_puck"
body = "puck"
normal_load = "10 N"
traction = { type = "user_linear", slope = "0.1 s/m" }
"#;

#[test]
fn user_law_is_used_from_a_scene_file() {
    // Reference: m·v̇ = N·μ⃗ = −slope·N·v ⇒ v(t) = v0·e^(−slope·N·t/m), rate 0.1·10/2 = 0.5 1/s.
    // Tolerance 1e-7 relative (the engine's default tolerances; tests/suite/custom_element.rs).
    let s = LoadedScene::from_str(SCENE, "user-law.toml", Default::default(), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let dir = tempfile::tempdir().unwrap();
    let summary =
        run(&s, RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None })
            .unwrap();
    assert_eq!(summary.status, "completed");
    let (rows, cols, data) = read_npy(&dir.path().join("channels.npy")).unwrap();
    assert_eq!((rows, cols), (201, 3));
    for r in 0..rows {
        let (t, vx, vy) = (data[r * cols], data[r * cols + 1], data[r * cols + 2]);
        let decay = (-0.5 * t).exp();
        assert!((vx - 3.0 * decay).abs() < 1e-7 * 3.0 * decay, "t = {t}: v_x = {vx}");
        assert!((vy + 4.0 * decay).abs() < 1e-7 * 4.0 * decay, "t = {t}: v_y = {vy}");
    }
}

#[test]
fn a_mistake_in_the_user_law_is_a_scene_error_with_its_line() {
    let text = SCENE.replace(r#"slope = "0.1 s/m""#, r#"slope = 0.1"#);
    let e = LoadedScene::from_str(&text, "user-law.toml", Default::default(), &[])
        .and_then(|s| s.build().map(|_| s))
        .expect_err("a bare slope must be refused");
    let msg = e.to_string();
    assert!(msg.contains("user-law.toml:") && msg.contains("bare number"), "{msg}");
}
