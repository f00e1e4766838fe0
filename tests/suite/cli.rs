//! The `raceway` binary as a user meets it: the quickstart runs, writes its files, obeys
//! `--duration` and `--set`, and a bad scene gives one clear line and a failing exit code.

use std::process::Command;

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn quickstart_runs_and_writes_its_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let out = raceway()
        .args(["run", &scene("quickstart-jeffcott.toml"), "--out"])
        .arg(dir.path())
        .args(["--duration", "0.2 s", "--set", "output.rate=\"1 kHz\""])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("completed t = 0.2 s"), "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "completed");
    assert_eq!(summary["samples"], 201);
    assert!(summary["solver"]["steps"].as_u64().unwrap() > 10);
    assert!(summary["solver"]["rhs_evaluations"].as_u64().unwrap() > 60);
    assert!(summary["wall_time_s"].as_f64().unwrap() >= 0.0);
    assert_eq!(summary["scene"]["output"]["rate"], "1 kHz", "the summary echoes the scene after --set");
    let (rows, cols, _) = raceway_core::record::read_npy(&dir.path().join("channels.npy")).unwrap();
    assert_eq!((rows, cols), (201, 6));
}

#[test]
fn a_bad_scene_fails_with_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(scene("quickstart-jeffcott.toml"))
        .unwrap()
        .replace("mass = \"0.8158 kg\"", "mass = 0.8158");
    std::fs::write(&bad, text).unwrap();
    let out = raceway().arg("run").arg(&bad).arg("--out").arg(dir.path().join("o")).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert!(
        stderr.contains("bad.toml:")
            && stderr.contains("`component[0].mass`")
            && stderr.contains("bare number"),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1, "one line, no backtrace: {stderr}");
    assert!(!stderr.contains("panicked"));
}

#[test]
fn help_explains_the_run_command() {
    let out = raceway().arg("--help").output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(text.contains("run") && text.contains("quickstart"), "{text}");
    let out = raceway().args(["run", "--help"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("--set") && text.contains("--duration") && text.contains("channels.npy"), "{text}");
}

/// `raceway bench` runs the scene for the given time and reports its solver figures as JSON:
/// the simulated time asked for, speeds consistent with the wall time, and counts that add up
/// (a DOPRI5 step costs 6 right-hand sides, plus one at the start), one right-hand side timed
/// alone with its breakdown by element; nothing is left on disk.
#[test]
fn bench_reports_the_solver_figures() {
    let out = raceway()
        .args(["bench", &scene("quickstart-jeffcott.toml"), "--duration", "0.1 s", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k} in {r}"));
    assert!((f("simulated_s") - 0.1).abs() < 1e-12, "{r}");
    assert!((f("simulated_per_wall") * f("wall_s") / f("simulated_s") - 1.0).abs() < 1e-9);
    let (steps, rejected, rhs) = (f("steps"), f("rejected"), f("rhs_evaluations"));
    assert!(steps > 10.0 && rhs >= 6.0 * (steps + rejected), "{r}");
    assert!((f("mean_step_s") * steps - 0.1).abs() < 1e-9);
    // one right-hand side alone, and its breakdown: every element by name, then the rest,
    // adding up to the whole
    let alone = f("rhs_alone_us");
    assert!(alone > 0.0, "{r}");
    let parts = r["rhs_breakdown_us"].as_array().unwrap();
    let names: Vec<&str> = parts.iter().map(|p| p[0].as_str().unwrap()).collect();
    assert_eq!(names.last(), Some(&"everything else"), "{r}");
    assert!(names.len() >= 2, "{r}");
    let sum: f64 = parts.iter().map(|p| p[1].as_f64().unwrap()).sum();
    assert!(sum >= 0.99 * alone, "the breakdown {sum} µs should cover the {alone} µs: {r}");
    let text = raceway()
        .args(["bench", &scene("quickstart-jeffcott.toml"), "--duration", "0.01 s"])
        .output()
        .unwrap();
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(t.contains("simulated s per wall s") && t.contains("right-hand sides"), "{t}");
    let bad =
        raceway().args(["bench", &scene("quickstart-jeffcott.toml"), "--duration", "0 s"]).output().unwrap();
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--duration"));
}

/// `raceway info` lists the model a run integrates: a dynamic bearing's balls and cage and its
/// contact elements; and, apart, the quasi-static equivalents the linearised analyses use.
#[test]
fn info_lists_the_run_model_and_the_analysis_equivalents() {
    let out = raceway().args(["info", &scene("paper-table2-asymmetric.toml")]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let t = String::from_utf8_lossy(&out.stdout);
    for line in [
        "rigid body left_ball0:",
        "rigid body right_ball14:",
        "rigid body right_cage:",
        "element left.inner_race (ball_race_contact)",
        "element right.land (cage_land_contact)",
        "flexible body rotor: 11 nodes",
        "for modal, campbell, unbalance and static analyses the scene is built with:",
        "  element left (ball_bearing_quasistatic)",
    ] {
        assert!(t.contains(line), "no `{line}` in:\n{t}");
    }
    // a scene without dynamic bearings has no second list
    let q = raceway().args(["info", &scene("quickstart-jeffcott.toml")]).output().unwrap();
    assert!(!String::from_utf8_lossy(&q.stdout).contains("analyses the scene is built with"));
}
