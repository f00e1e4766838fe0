//! The rotor model plot (issue 15): the shaft sections to scale, disks, bearings, housings,
//! sleeves and supports named, from any scene with a shaft (`raceway info SCENE --plot`,
//! `raceway modal --out`, the run report's rotor section), and the bearings marked on the mode
//! shapes.

use crate::common;

use raceway::plot::rotor_model::{MarkKind, RotorModel};
use raceway_bearing as _;
use raceway_roller as _;
use std::process::Command;

fn scene(name: &str) -> raceway_core::scene::LoadedScene {
    let path = format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"));
    common::load(&std::fs::read_to_string(path).unwrap())
}

#[test]
fn the_spindle_model_has_its_sections_disk_bearings_sleeve_and_spring() {
    let m = RotorModel::of(&scene("spindle-sleeve.toml")).unwrap();
    assert_eq!(m.shafts.len(), 1);
    let s = &m.shafts[0];
    // two segments, Ø50 mm solid, 20 + 480 mm
    assert_eq!(s.sections.len(), 2);
    for (got, want) in s.sections[1].iter().zip([0.02, 0.5, 0.025, 0.0]) {
        assert!((got - want).abs() < 1e-12, "{:?}", s.sections);
    }
    // the Ø100/Ø50 × 60 mm disk on n5 (x = 20 + 4 × 60 mm)
    for (got, want) in s.disks[0].iter().zip([0.26, 0.06, 0.05, 0.025]) {
        assert!((got - want).abs() < 1e-12, "{:?}", s.disks);
    }
    let marks: Vec<(String, f64, MarkKind)> =
        m.marks.iter().map(|k| (k.label.clone(), k.x, k.kind)).collect();
    eprintln!("{marks:?}");
    let find = |l: &str| marks.iter().find(|m| m.0 == l).unwrap_or_else(|| panic!("no mark {l}: {marks:?}"));
    assert_eq!(find("front_1").2, MarkKind::Bearing);
    assert!((find("front_2").1 - 0.02).abs() < 1e-12);
    assert!((find("rear in sleeve").1 - 0.5).abs() < 1e-12);
    assert_eq!(find("sleeve").2, MarkKind::Body);
    assert_eq!(find("sleeve_spring (to ground)").2, MarkKind::Support);
    assert_eq!(m.bearings().len(), 3);
    // the chart holds the shaft, the disk, the symbols and one named marker per mark
    let c = m.chart();
    assert!(c.equal_aspect);
    assert_eq!(c.vlines.len(), marks.len());
    let labels: Vec<&str> = c.series.iter().map(|s| s.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "shaft rotor",
            "disks",
            "bearings",
            "rigid bodies (housings, sleeves)",
            "springs to ground, supports"
        ]
    );
}

#[test]
fn info_plot_writes_the_rotor_model_of_the_bundled_scenes_and_refuses_a_scene_without_a_shaft() {
    let dir = tempfile::tempdir().unwrap();
    for name in [
        "spindle-sleeve.toml",
        "spindle-db-crb.toml",
        "paper-table2-asymmetric.toml",
        "paper-table1-rig.toml",
    ] {
        let png = dir.path().join(format!("{name}.png"));
        let out = Command::new(env!("CARGO_BIN_EXE_raceway"))
            .args(["info", &format!("scenes/{name}"), "--plot"])
            .arg(&png)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap();
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        let bytes = std::fs::read(&png).unwrap();
        assert!(bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000, "{name}: {} bytes", bytes.len());
    }
    let out = Command::new(env!("CARGO_BIN_EXE_raceway"))
        .args(["info", "scenes/quickstart-jeffcott.toml", "--plot"])
        .arg(dir.path().join("none.png"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("the scene has no `shaft` component"), "{err}");
    assert!(!dir.path().join("none.png").exists());
}

#[test]
fn modal_out_marks_the_bearings_on_the_mode_shapes_and_writes_the_rotor_model() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_raceway"))
        .args(["modal", "scenes/spindle-sleeve.toml", "--speed", "12000rpm", "--out"])
        .arg(dir.path())
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["mode_shapes.png", "rotor_model.png"] {
        assert!(std::fs::metadata(dir.path().join(f)).unwrap().len() > 10_000, "{f}");
    }
    // the marks the mode shapes get: each bearing at its node
    let m = RotorModel::of(&scene("spindle-sleeve.toml")).unwrap();
    let charts =
        raceway::plot::rotor_model::mark_bearings(vec![raceway::plot::Chart::default()], &m.bearings());
    let v = &charts[0].vlines;
    assert_eq!(v.len(), 3);
    for ((x, l), (wx, wl)) in v.iter().zip([(0.0, "front_1"), (20.0, "front_2"), (500.0, "rear in sleeve")]) {
        assert!((x - wx).abs() < 1e-9 && l == wl, "{v:?}");
    }
}

#[test]
fn the_run_report_draws_the_rotor_model_and_the_marked_mode_shapes_in_its_rotor_section() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let out = Command::new(env!("CARGO_BIN_EXE_raceway"))
        .args(["run", "scenes/spindle-sleeve.toml", "--duration", "0.2ms", "--quiet", "-o"])
        .arg(&run)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for f in ["rotor_model.png", "mode_shapes.png"] {
        let png = run.join("report").join(f);
        assert!(std::fs::metadata(&png).map(|m| m.len() > 10_000).unwrap_or(false), "no {}", png.display());
    }
    let html = std::fs::read_to_string(run.join("report.html")).unwrap();
    assert!(html.contains("rotor_model.png") && html.contains("The rotor model to scale"), "not in the page");
    assert!(html.contains("axial positions marked"), "no mode shapes in the page");
}
