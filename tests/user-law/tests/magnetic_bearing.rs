//! The plugin contract from outside the plugin crates (issue 13): this crate's
//! `user_magnetic_bearing` declares its signal groups, its report section and its speed key,
//! and the unchanged front end draws the section (`raceway::report`) and sweeps the key
//! (`raceway::sweep`).

use raceway_core::scene::LoadedScene;
use raceway_core::sim::{RunOptions, run};
use std::path::Path;

// Name the crate so that its typetag registrations are linked in.
use raceway_user_law as _;

/// A 2 kg rigid rotor held by the magnetic bearing under gravity, spinning at `speed`.
fn scene(speed: &str) -> String {
    format!(
        r#"
name = "rotor on a toy magnetic bearing"
[simulation]
duration = "100 ms"
[output]
rate = "5 kHz"
channels = ["shaft", "amb"]
[[component]]
type = "rigid_shaft"
name = "shaft"
mass = "2 kg"
polar_inertia = "2e-3 kg m^2"
diametral_inertia = "1e-2 kg m^2"
speed = "{speed}"
fixed = ["u_x", "theta_y", "theta_z"]
[[component]]
type = "user_magnetic_bearing"
name = "amb"
node = "shaft.n0"
stiffness = "1e6 N/m"
damping = "400 N s/m"
rotating_damping = "20 N s/m"
rotor_speed = "{speed}"
air_gap = "0.5 mm"
force_per_amp = 50.0
[[element]]
type = "gravity"
"#
    )
}

fn write_scene(dir: &Path, speed: &str) -> std::path::PathBuf {
    let p = dir.join("amb.toml");
    std::fs::write(&p, scene(speed)).unwrap();
    p
}

#[test]
fn the_report_draws_the_plugins_own_section() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_scene(tmp.path(), "3000 rpm");
    let loaded = LoadedScene::from_file(&file, &[]).unwrap();
    let out = tmp.path().join("run");
    run(&loaded, RunOptions::new(&out)).unwrap();
    let declared: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("model.json")).unwrap()).unwrap();
    assert_eq!(declared["components"][0]["name"], "amb");
    assert_eq!(declared["components"][0]["sections"][0]["id"], "magnetic-bearing");

    let s = raceway::report::write_report(&out).unwrap();
    let sec = s.section("magnetic-bearing").expect("the declared section is in the report");
    assert!(sec.drawn, "{sec:?}");
    let html = std::fs::read_to_string(&s.html).unwrap();
    assert!(html.contains("<code>amb</code> (user magnetic bearing)"), "sub-heading of the component");
    assert!(html.contains("nominal air gap 500.0 µm"), "the declared limit in the caption");
    assert!(s.images.iter().any(|p| p.ends_with("report/magnetic-bearing_amb.png")), "{:?}", s.images);
    // the statistics table holds the static offset: u_z = −W k/(k² + (c_r Ω)²), u_y = −c_r Ω u_z/k
    let (k, cr, w, weight) = (1e6, 20.0, 3000.0 * std::f64::consts::PI / 30.0, 2.0 * 9.80665);
    let uz = -weight * k / (k * k + (cr * w).powi(2));
    let uy = -cr * w * uz / k;
    let data = raceway::plot::run_data::RunData::open(&out).unwrap();
    let last = |name: &str| *data.channel(name).unwrap().values.last().unwrap();
    let (gy, gz) = (last("amb.gap.y"), last("amb.gap.z"));
    assert!((gz - uz).abs() < 1e-3 * uz.abs(), "u_z {gz} against {uz}");
    assert!((gy - uy).abs() < 2e-3 * uy.abs(), "u_y {gy} against {uy}");
    // the others' sections are not there: the scene has no ball bearing
    assert!(s.section("balls").is_none() && s.section("cage").is_none());
}

#[test]
fn the_sweep_sets_the_plugins_declared_speed_key() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_scene(tmp.path(), "1000 rpm");
    let spec = raceway::sweep::SweepSpec {
        scene: file,
        speeds: "1000:3000:2000 rpm".into(),
        channels: vec!["amb.gap.y".into()],
        duration: Some("100 ms".into()),
        settle: Some("80 ms".into()),
        ..Default::default()
    };
    let sweep = raceway::sweep::plan(&spec).unwrap();
    assert_eq!(sweep.plan.speed_keys, ["component.0.speed", "component.1.rotor_speed"]);
    let out = tmp.path().join("sweep");
    let config = raceway::sweep::RunConfig {
        out: out.clone(),
        jobs: Some(1),
        shard: None,
        resume: false,
        stop: None,
        report: &|_| {},
    };
    let outcome = raceway::sweep::run(&sweep, &config).unwrap();
    assert!(outcome.failed.is_empty(), "{:?}", outcome.failed);
    // each case ran its own speed in the plugin's key
    for (case, rpm) in sweep.plan.cases.iter().zip(["1000 rpm", "3000 rpm"]) {
        let at = out.join("cases").join(&case.dir).join("scene.toml");
        let t: toml::Table = toml::from_str(&std::fs::read_to_string(&at).unwrap()).unwrap();
        assert_eq!(t["component"][1]["rotor_speed"].as_str(), Some(rpm), "{}", at.display());
    }
    // and the measured mean offset in y grows with the speed as c_r Ω u_z / k predicts (3×)
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = head.iter().position(|h| *h == "amb.gap.y.mean").unwrap();
    let means: Vec<f64> = lines.map(|l| l.split(',').nth(at).unwrap().parse().unwrap()).collect();
    let ratio = means[1] / means[0];
    assert!((ratio - 3.0).abs() < 0.01, "{means:?}: ratio {ratio}");
}
