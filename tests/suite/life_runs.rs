//! The rating life along a run as the front end gives it (issue 16): a dynamic bearing's run
//! writes its reference life into `metrics.json` (`components.<bearing>.life`) and draws the
//! report's `life` section; sweeps over speed and over the axial preload (two keys linked, each
//! its own value) add the life columns to `sweep.csv` and draw them against speed or preload.
//! Regression values: VALIDATION.md, "Rating life and friction (issue 16)".

use std::path::{Path, PathBuf};
use std::process::Command;

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn scene() -> String {
    format!("{}/scenes/bearing-axial-preload.toml", env!("CARGO_MANIFEST_DIR"))
}

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("raceway-life-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run_ok(cmd: &mut Command) {
    let o = cmd.output().expect("raceway runs");
    assert!(
        o.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `sweep.csv` as (header, rows of cells); no quoted commas in these sweeps' numeric columns.
fn csv(dir: &Path) -> Vec<std::collections::BTreeMap<String, String>> {
    let text = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_string).collect();
    lines
        .map(|l| {
            // the label and values columns may hold quoted commas: take the numeric tail by index
            // from the right
            let cells: Vec<&str> = l.split(',').collect();
            let shift = cells.len() - header.len();
            header
                .iter()
                .enumerate()
                .map(|(i, h)| (h.clone(), cells[if i < 3 { i } else { i + shift }].to_string()))
                .collect()
        })
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn a_run_writes_its_life_and_the_report_draws_it() {
    let dir = out_dir("run");
    run_ok(
        raceway()
            .args(["run", &scene(), "--duration", "3 ms", "--set", "output.start=\"1 ms\"", "--out"])
            .arg(&dir),
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    let life = &m["components"]["left"]["life"];
    let run = life["reference_rating_life_mrev"].as_f64().unwrap();
    let quasi = life["quasistatic_reference_rating_life_mrev"].as_f64().unwrap();
    // the quasi-static L10r of 1180 N at 10000 rpm (VALIDATION, the run_life row); the run's
    // within 0.5 % of it (gravity on here), regression values to 1e-4
    assert!(rel(quasi, 18333.2) < 1e-4, "{quasi}");
    assert!(rel(run, 18339.7) < 1e-4, "{run}");
    assert!(rel(life["ratio_to_quasistatic"].as_f64().unwrap(), run / quasi) < 1e-12);
    let along = life["along_run"]["reference_rating_life_mrev"].as_array().unwrap();
    let times = life["along_run"]["time_s"].as_array().unwrap();
    assert_eq!(along.len(), 40);
    assert!(rel(along[39].as_f64().unwrap(), run) < 1e-12);
    assert!((times[39].as_f64().unwrap() - 3e-3).abs() < 1e-9);
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("Rating life along the run"), "no life section");
    assert!(dir.join("report/life_left.png").is_file());
    let _ = std::fs::remove_dir_all(&dir);

    // without the contact loads recorded: no run life, and the reason
    let dir = out_dir("run-unrecorded");
    run_ok(
        raceway()
            .args([
                "run",
                &scene(),
                "--duration",
                "1 ms",
                "--set",
                "output.channels=[\"shaft.n0.u_x\"]",
                "--out",
            ])
            .arg(&dir),
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap()).unwrap();
    let life = &m["components"]["left"]["life"];
    assert!(life["reference_rating_life_mrev"].is_null());
    assert!(life["note"].as_str().unwrap().contains("left.inner_race.ball0.load"), "{life}");
    assert!(life["quasistatic_reference_rating_life_mrev"].as_f64().is_some());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweeps_measure_life_against_speed_and_preload() {
    let dir = out_dir("speed");
    run_ok(
        raceway()
            .args([
                "sweep",
                &scene(),
                "--speeds",
                "2000:10000:8000rpm",
                "--duration",
                "3 ms",
                "--settle",
                "1 ms",
            ])
            .args(["--channels", "shaft.n0.u_x", "--out"])
            .arg(&dir),
    );
    let rows = csv(&dir);
    let l = |r: &std::collections::BTreeMap<String, String>, k: &str| -> f64 {
        r[&format!("left.life.{k}")].parse().unwrap()
    };
    assert_eq!(rows.len(), 2);
    // the life rises with speed here (outer control: the inner contact angle grows)
    assert!(rel(l(&rows[0], "reference_rating_life_mrev"), 14821.3) < 1e-4, "{rows:?}");
    assert!(rel(l(&rows[1], "reference_rating_life_mrev"), 18339.7) < 1e-4, "{rows:?}");
    assert!(rel(l(&rows[0], "quasistatic_reference_rating_life_mrev"), 14827.9) < 1e-4);
    assert!(std::fs::read_to_string(dir.join("report.html")).unwrap().contains("id=\"derived\""));
    assert!(dir.join("report/derived.png").is_file());
    let _ = std::fs::remove_dir_all(&dir);

    let dir = out_dir("preload");
    let vary = r#"preload.force+left.quasistatic.load.axial=["590 N","0 N","0 N"]|590N,["3000 N","0 N","0 N"]|3000N"#;
    run_ok(
        raceway()
            .args([
                "sweep",
                &scene(),
                "--speeds",
                "10000rpm",
                "--vary",
                vary,
                "--duration",
                "3 ms",
                "--settle",
                "1 ms",
            ])
            .args(["--channels", "shaft.n0.u_x", "--out"])
            .arg(&dir),
    );
    let rows = csv(&dir);
    assert!(rel(l(&rows[0], "reference_rating_life_mrev"), 143017.2) < 1e-4, "{rows:?}");
    assert!(rel(l(&rows[1], "reference_rating_life_mrev"), 1325.98) < 1e-4, "{rows:?}");
    assert!(rel(l(&rows[0], "quasistatic_reference_rating_life_mrev"), 141314.5) < 1e-4);
    assert!(rel(l(&rows[1], "quasistatic_reference_rating_life_mrev"), 1323.66) < 1e-4);
    let _ = std::fs::remove_dir_all(&dir);
}
