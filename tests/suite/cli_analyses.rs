//! The rotordynamic commands as scripts use them (issue 3's CLI contract): the JSON shape of
//! `raceway modal --json`, the files of `campbell` and `unbalance`, and clear errors.

use std::process::Command;

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn modal_json_has_the_contracted_shape() {
    let out = raceway()
        .args(["modal", &scene("rotor-table2-rigid.toml"), "--speed", "5400rpm", "--modes", "4", "--json"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_object().unwrap().len(), 2, "exactly speed_rpm and modes: {v}");
    assert!((v["speed_rpm"].as_f64().unwrap() - 5400.0).abs() < 1e-9);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 4);
    let mut last = 0.0;
    for m in modes {
        let o = m.as_object().unwrap();
        assert_eq!(o.len(), 3, "{m}");
        let f = o["frequency_hz"].as_f64().unwrap();
        assert!(f >= last, "sorted by frequency");
        last = f;
        assert!(o["damping_ratio"].as_f64().unwrap().is_finite());
        assert!(["forward", "backward", "axial", "mixed"].contains(&o["whirl"].as_str().unwrap()));
    }
    // the first bending pair splits into backward below and forward above 448 Hz at speed
    assert_eq!(modes[0]["whirl"], "backward");
    assert_eq!(modes[1]["whirl"], "forward");
    assert!((modes[0]["frequency_hz"].as_f64().unwrap() - 448.0).abs() < 3.0);
}

#[test]
fn campbell_writes_csv_png_and_criticals() {
    let dir = tempfile::tempdir().unwrap();
    let out = raceway()
        .args([
            "campbell",
            &scene("rotor-rig-355.toml"),
            "--speeds",
            "2000:5000:100rpm",
            "--modes",
            "4",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let csv = std::fs::read_to_string(dir.path().join("campbell.csv")).unwrap();
    assert_eq!(csv.lines().count(), 32, "header + 31 speeds");
    assert!(csv.starts_with("speed_rpm,mode1_hz,mode1_damping_ratio,mode1_whirl"));
    let c: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("criticals.json")).unwrap()).unwrap();
    let speeds = c["critical_speeds_rpm"].as_array().unwrap();
    assert_eq!(speeds.len(), 1, "{c}");
    assert!((speeds[0].as_f64().unwrap() - 3309.0).abs() < 20.0);
    let png = std::fs::read(dir.path().join("campbell.png")).unwrap();
    assert_eq!(&png[..4], b"\x89PNG");
}

#[test]
fn unbalance_writes_response_csv_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let out = raceway()
        .args([
            "unbalance",
            &scene("rotor-rig-355.toml"),
            "--speeds",
            "2000:5000:50rpm",
            "--node",
            "10",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let csv = std::fs::read_to_string(dir.path().join("response.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), "speed_rpm,amplitude_y_m,phase_y_deg,amplitude_z_m,phase_z_deg");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 61);
    let peak = rows.iter().max_by(|a, b| a[1].total_cmp(&b[1])).unwrap();
    assert!((peak[0] - 3300.0).abs() <= 50.0, "peak at {} rpm", peak[0]);
    assert!(std::fs::read(dir.path().join("response.png")).unwrap().starts_with(b"\x89PNG"));
    // by name too
    let out = raceway()
        .args([
            "unbalance",
            &scene("rotor-rig-355.toml"),
            "--speeds",
            "3000:3100:100rpm",
            "--node",
            "rotor.n10",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success());
}

#[test]
fn analysis_errors_are_one_clear_line() {
    for (args, words) in [
        (vec!["modal", "QUICK", "--speed", "5400"], "angular speed"),
        (vec!["campbell", "RIG", "--speeds", "0:100", "--out", "/tmp/x"], "START:STOP:STEP"),
        (
            vec!["campbell", "RIG", "--speeds", "100:0:10rpm", "--out", "/tmp/x"],
            "STOP must not be below START",
        ),
        (
            vec!["unbalance", "RIG", "--speeds", "0:100:10rpm", "--node", "99", "--out", "/tmp/x"],
            "nodes 0 to 20",
        ),
        (vec!["modal", "QUICK", "--speed", "5400rpm"], "free rigid bodies"),
    ] {
        let args: Vec<String> = args
            .iter()
            .map(|a| match *a {
                "QUICK" => scene("quickstart-jeffcott.toml"),
                "RIG" => scene("rotor-rig-355.toml"),
                s => s.to_string(),
            })
            .collect();
        let out = raceway().args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.starts_with("error: ") && err.contains(words), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}
