//! A force element defined only in this test file, registered with typetag and named by its
//! tag from a TOML scene (DESIGN.md idea 2: users bring their own laws from their own crate).
//! Also: a run that fails keeps what it recorded, and says when and where it failed.

use crate::common;

use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, Resolver};
use raceway_core::record::read_npy;
use raceway_core::scene::LoadedScene;
use raceway_core::sim::{RunError, RunOptions, run};
use raceway_core::units::{Damping, Time};
use serde::{Deserialize, Serialize};

/// Linear drag F = −c·v on one body; optionally turns NaN after `poison_after`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct TestLinearDrag {
    body: String,
    coefficient: Damping,
    #[serde(default)]
    poison_after: Option<Time>,
    #[serde(skip)]
    target: Option<BodyRef>,
    #[serde(skip)]
    last: f64,
}

#[typetag::serde(name = "test_linear_drag")]
impl ForceElement for TestLinearDrag {
    fn name(&self) -> Option<&str> {
        Some("drag")
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        self.target = Some(r.body("body", &self.body)?);
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let t = self.target.unwrap();
        let v = ctx.kinematics(t).velocity;
        let mut f = -self.coefficient.value() * v;
        if self.poison_after.is_some_and(|p| ctx.t > p.value()) {
            f = Vec3::new(f64::NAN, 0.0, 0.0);
        }
        self.last = f.x;
        loads.add(t, f, Vec3::zeros());
    }
    fn signals(&self) -> Vec<SignalSpec> {
        vec![SignalSpec::new("force_x", "N")]
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[0] = self.last;
    }
}

fn scene(extra: &str) -> String {
    format!(
        r#"
[simulation]
duration = "2 s"

[output]
rate = "100 Hz"
channels = ["puck.velocity.x", "drag.force_x"]

[[component]]
type = "rigid_body"
name = "puck"
mass = "2 kg"
inertia = ["1 kg m^2", "1 kg m^2", "1 kg m^2"]
velocity = ["3 m/s", "0 m/s", "0 m/s"]

[[element]]
type = "test_linear_drag"
body = "puck"
coefficient = "0.5 N s/m"
{extra}
"#
    )
}

#[test]
fn element_defined_in_a_test_is_loaded_by_its_tag() {
    // Reference: m·v̇ = −c·v ⇒ v(t) = v0·e^(−c t/m). Tolerance 1e-7 relative.
    let s = common::load(&scene(""));
    let dir = tempfile::tempdir().unwrap();
    let summary =
        run(&s, RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None })
            .unwrap();
    assert_eq!(summary.status, "completed");
    let (rows, cols, data) = read_npy(&dir.path().join("channels.npy")).unwrap();
    assert_eq!((rows, cols), (201, 3), "samples at 100 Hz over 2 s plus t = 0; time + 2 channels");
    for r in 0..rows {
        let (t, v, f) = (data[r * cols], data[r * cols + 1], data[r * cols + 2]);
        assert!((t - r as f64 * 0.01).abs() < 1e-12);
        let exact = 3.0 * (-0.25 * t).exp();
        assert!((v - exact).abs() < 1e-7 * exact, "t = {t}: v = {v}, exact {exact}");
        assert!((f + 0.5 * v).abs() < 1e-9, "the published signal is the force at the sample");
    }
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("index.json")).unwrap()).unwrap();
    assert_eq!(index["columns"][2]["name"], "drag.force_x");
    assert_eq!(index["columns"][2]["unit"], "N");
    assert_eq!(index["rows"], 201);
}

#[test]
fn a_nan_stops_the_run_and_keeps_the_record() {
    let s = common::load(&scene("poison_after = \"0.5 s\""));
    let dir = tempfile::tempdir().unwrap();
    let err =
        run(&s, RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None })
            .unwrap_err();
    let RunError::Solver { message, t, .. } = &err else { panic!("expected a solver failure, got {err}") };
    assert!(message.contains("puck.velocity.x") && message.contains("not finite"), "{message}");
    assert!((0.4..=0.6).contains(t), "failed at t = {t}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "failed");
    assert!(summary["message"].as_str().unwrap().contains("puck.velocity.x"));
    let (rows, _, _) = read_npy(&dir.path().join("channels.npy")).unwrap();
    assert!((45..=55).contains(&rows), "samples up to the failure are kept: {rows}");
}

#[test]
fn a_blow_up_names_the_entry_and_its_limit() {
    let push =
        "[[element]]\ntype = \"point_force\"\nbody = \"puck\"\nforce = [\"1e6 N\", \"0 N\", \"0 N\"]\n";
    let text = scene("") + push;
    let s = LoadedScene::from_str(&text, "blow.toml", Default::default(), &[]).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let err =
        run(&s, RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None })
            .unwrap_err();
    let msg = err.to_string();
    // v = F t/m reaches the default 1e4 m/s limit at t ≈ 0.02 s; position stays small.
    assert!(
        msg.contains("blew up") && msg.contains("puck.velocity.x") && msg.contains("1.0000e4 m/s"),
        "{msg}"
    );
}

#[test]
fn a_step_below_the_floor_stops_the_run() {
    // A 1e12 N/m spring needs steps of ~1e-6 s; a 1 ms floor cannot follow it.
    let text = scene("")
        .replace("[simulation]\nduration = \"2 s\"", "[simulation]\nduration = \"2 s\"\nmin_step = \"1 ms\"")
        + "\n[[element]]\ntype = \"spring_damper\"\na = \"ground\"\nb = \"puck\"\nstiffness = { x = \"1e12 N/m\" }\n";
    let s = common::load(&text);
    let dir = tempfile::tempdir().unwrap();
    let msg =
        run(&s, RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None })
            .unwrap_err()
            .to_string();
    assert!(msg.contains("below the floor") && msg.contains("puck."), "{msg}");
}
