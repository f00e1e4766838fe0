//! `raceway::report::write_report` on run directories made by the binary: a dynamic bearing on a
//! rigid shaft (every section drawn) and a rotor on spring bearings (they declare no ball or cage
//! sections, so the page has none; the modal analysis gives the bending line).

use std::path::Path;
use std::process::Command;

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Runs `raceway run SCENE --out DIR --set ...`, asserting success.
fn run(scene_name: &str, dir: &Path, set: &[&str]) {
    let mut cmd = raceway();
    cmd.args(["run", &scene(scene_name), "--quiet", "--out"]).arg(dir);
    for s in set {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// A PNG: signature, an IHDR chunk of a plausible size first, an IEND chunk last.
fn check_png(path: &Path) {
    let b = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(b[..8], [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a], "{} is not a PNG", path.display());
    assert_eq!(&b[12..16], b"IHDR", "{}", path.display());
    let w = u32::from_be_bytes(b[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(b[20..24].try_into().unwrap());
    assert!((100..=8000).contains(&w) && (100..=8000).contains(&h), "{}: {w}×{h}", path.display());
    assert_eq!(&b[b.len() - 8..b.len() - 4], b"IEND", "{} is cut short", path.display());
    assert!(b.len() > 5000, "{} has only {} bytes", path.display(), b.len());
}

/// Every image the page refers to exists and is a PNG; every PNG written is referred to.
fn check_images(html: &str, dir: &Path, images: &[std::path::PathBuf]) {
    let refs: Vec<&str> = html.split("<img src=\"").skip(1).filter_map(|s| s.split('"').next()).collect();
    assert!(!refs.is_empty());
    for r in &refs {
        assert!(!r.starts_with('/'), "{r} is not a relative path");
        check_png(&dir.join(r));
    }
    for p in images {
        let rel = p.strip_prefix(dir).unwrap().to_string_lossy().replace('\\', "/");
        assert!(refs.contains(&rel.as_str()), "{rel} is not in the page");
    }
}

#[test]
fn dynamic_bearing_run_gets_every_section() {
    let dir = tempfile::tempdir().unwrap();
    run(
        "bearing-axial-preload.toml",
        dir.path(),
        &["simulation.duration=\"2 ms\"", "output.channels=[\"left\",\"shaft\"]"],
    );
    let s = raceway::report::write_report(dir.path()).unwrap();
    assert_eq!(s.html, dir.path().join("report.html"));
    let html = std::fs::read_to_string(&s.html).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    // run facts
    for fact in [
        "Table 2 left bearing, dynamic",
        "bearing-axial-preload.toml",
        "completed",
        "2 ms",
        "steps",
        "wall time",
    ] {
        assert!(html.contains(fact), "the facts lack {fact:?}");
    }
    // every section, drawn
    for id in ["rotor", "lateral-spectrum", "bearing-force-spectrum", "axial-spectrum", "balls", "cage"] {
        assert!(html.contains(&format!("<h2 id=\"{id}\">")), "no section {id}");
        let sec = s.section(id).unwrap();
        assert!(sec.drawn, "{id} not drawn: {:?}", sec.note);
    }
    assert!(html.contains("Orbit of <code>shaft.n0</code>"));
    assert!(html.contains("left.outer_race.force.y"));
    // lines: 1×, 2× at 10000 rpm, f_VC of the 12 balls at their operating contact angles (issue
    // 15: not the free 15°): Z times the cage speed of `raceway quasistatic` at that speed, which
    // lies between the pure-rolling cage frequencies (f_s/2)(1 − D cos α/d_m) at the inner and
    // the outer operating angle; no bending line, and why
    assert!((s.shaft_speed_hz.unwrap() - 10_000.0 / 60.0).abs() < 1e-9);
    let line = |l: &str| s.lines.iter().find(|x| x.label == l).map(|x| x.frequency_hz);
    assert!((line("2×").unwrap() - 2.0 * 10_000.0 / 60.0).abs() < 1e-9);
    let out = raceway()
        .args(["quasistatic", &scene("bearing-axial-preload.toml"), "--speed", "10000rpm", "--json"])
        .output()
        .unwrap();
    let q: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let b = &q["bearings"][0];
    let f_vc = 12.0 * b["cage_speed_rad_s"].as_f64().unwrap() / std::f64::consts::TAU;
    assert!((line("f_VC").unwrap() - f_vc).abs() < 1e-9 * f_vc, "{:?}", s.lines);
    let rolling = |key: &str| {
        let alpha = b["balls"][0][key].as_f64().unwrap().to_radians();
        12.0 * 0.5 * (10_000.0 / 60.0) * (1.0 - 12.3 * alpha.cos() / 65.004)
    };
    let (a, c) = (rolling("contact_angle_inner_deg"), rolling("contact_angle_outer_deg"));
    assert!(f_vc > a.min(c) * 0.999 && f_vc < a.max(c) * 1.001, "{f_vc} not within [{a}, {c}]");
    let free = 12.0 * 0.5 * (10_000.0 / 60.0) * (1.0 - 12.3 * 15f64.to_radians().cos() / 65.004);
    assert!(f_vc > free * 1.002, "the operating angle ({f_vc} Hz) is above the free one ({free} Hz)");
    // regression: 12 × 430.931 rad/s / 2π (Jones–Harris, outer control, at 10000 rpm)
    assert!((f_vc - 823.017).abs() < 0.01, "{f_vc}");
    assert!(line("1st bending").is_none());
    // built for analysis the balls are the bearing's equivalent; the rigid shaft is one node
    assert!(
        html.contains("no bending line") && html.contains("a rigid rotor has no bending modes"),
        "the page says why"
    );
    assert!(html.contains("f_VC") && html.contains("BPFI"));
    check_images(&html, dir.path(), &s.images);
    let names: Vec<String> =
        s.images.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    for f in [
        "rotor_orbit.png",
        "rotor_traces.png",
        "spectrum_lateral.png",
        "spectrum_left_outer_race_force_y.png",
        "spectrum_axial.png",
        "balls_left.png",
        "cage_left.png",
    ] {
        assert!(names.iter().any(|n| n == f), "{f} not written: {names:?}");
    }
    // The ball and cage sections are now the bearing's declarations drawn by the generic
    // section kinds; their numbers are those the report gave when it named the ball bearing's
    // channels itself (regression values from that report, same scene and options).
    for number in [
        "inner 19.55°, outer 16.75°",
        "α0 = 15.00°",
        "19.5775",
        "66.3480",
        "16.7745",
        "72.5482",
        "excursion of the cage centre 0.6 µm",
        "radial guide clearance 200.0 µm",
        "mean cage speed 429.50 rad/s, RMS fluctuation 2.744 rad/s",
        "kinematic at α0: 427.90 rad/s (the mean is 1.0037 of it)",
        "largest land eccentricity ratio 0.003",
    ] {
        assert!(html.contains(number), "the report lacks {number:?}");
    }
    // at a constant speed there is no run-up; everything else is drawn
    assert_eq!(html.matches("<strong>Absent</strong>").count(), 1, "only the run-up is absent");
    assert!(s.section("run-up").unwrap().note.as_deref().unwrap().contains("not a ramp"));
}

#[test]
fn rotor_on_spring_bearings_reports_absent_bearing_sections() {
    let dir = tempfile::tempdir().unwrap();
    run(
        "rotor-table2-ball-bearings.toml",
        dir.path(),
        &["simulation.duration=\"20 ms\"", "output.channels=[\"rotor.n5\",\"left.force\",\"right.force\"]"],
    );
    let s = raceway::report::write_report(dir.path()).unwrap();
    let html = std::fs::read_to_string(&s.html).unwrap();
    for id in ["rotor", "lateral-spectrum", "bearing-force-spectrum", "axial-spectrum"] {
        assert!(s.section(id).unwrap().drawn, "{id}: {:?}", s.section(id));
    }
    // spring bearings declare no balls or cage: those sections are not in the page
    for id in ["balls", "cage"] {
        assert!(s.section(id).is_none(), "{id}: {:?}", s.section(id));
        assert!(!html.contains(&format!("<h2 id=\"{id}\">")), "the page has a {id} section");
    }
    assert!(html.contains("Orbit of <code>rotor.n5</code>") && html.contains("disk 0"));
    // 5400 rpm, both bearings' f_VC and the first bending mode of the modal analysis
    assert!((s.shaft_speed_hz.unwrap() - 90.0).abs() < 1e-9);
    let labels: Vec<&str> = s.lines.iter().map(|l| l.label.as_str()).collect();
    for l in ["1×", "2×", "f_VC left", "f_VC right", "1st bending"] {
        assert!(labels.contains(&l), "{l} not marked: {labels:?}");
    }
    let bending = s.lines.iter().find(|l| l.label == "1st bending").unwrap();
    assert!(bending.frequency_hz > 100.0 && bending.frequency_hz < 2000.0, "{bending:?}");
    // the first lateral pair, split by speed, both marked; the bending line is its forward member
    // (issue 15: not the backward one). Regression values: `raceway modal --speed 5400rpm`.
    let at = |l: &str| s.lines.iter().find(|x| x.label == l).map(|x| x.frequency_hz).unwrap();
    assert!((at("1st lateral bw") - 466.391).abs() < 0.01 && (at("1st lateral fw") - 467.567).abs() < 0.01);
    assert!(
        (bending.frequency_hz - 467.567).abs() < 0.01 && bending.what.contains("forward whirl"),
        "{bending:?}"
    );
    check_images(&html, dir.path(), &s.images);

    // A run without bearing or rotor channels: only the facts and lines are left.
    let bare = tempfile::tempdir().unwrap();
    run(
        "rotor-table2-ball-bearings.toml",
        bare.path(),
        &["simulation.duration=\"2 ms\"", "output.channels=[\"rotor.n1.u_y\"]"],
    );
    let s = raceway::report::write_report(bare.path()).unwrap();
    let html = std::fs::read_to_string(&s.html).unwrap();
    for sec in &s.sections {
        assert!(!sec.drawn, "{} drawn", sec.id);
        assert!(sec.note.is_some(), "{} gives no reason", sec.id);
    }
    assert!(html.contains("rotor.n5.u_y") && html.contains("did not record"), "{html}");
    assert_eq!(html.matches("<strong>Absent</strong>").count(), 5);
    assert!(s.images.is_empty());
}

#[test]
fn not_a_run_directory_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let e = format!("{:#}", raceway::report::write_report(dir.path()).unwrap_err());
    assert!(e.contains("index.json is missing"), "{e}");
}

#[test]
fn run_writes_its_report_unless_told_not_to() {
    let dir = tempfile::tempdir().unwrap();
    let with = dir.path().join("with");
    let out = raceway()
        .args([
            "run",
            &scene("rotor-table2-ball-bearings.toml"),
            "--quiet",
            "--set",
            "simulation.duration=\"5 ms\"",
            "--out",
        ])
        .arg(&with)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("report.html"));
    let html = std::fs::read_to_string(with.join("report.html")).unwrap();
    assert!(html.contains("<img src=\"report/"), "the page shows plots");
    let without = dir.path().join("without");
    let out = raceway()
        .args(["run", &scene("rotor-table2-ball-bearings.toml"), "--quiet", "--no-report"])
        .args(["--set", "simulation.duration=\"5 ms\"", "--out"])
        .arg(&without)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(without.join("channels.npy").exists() && !without.join("report.html").exists());
    // `raceway report` writes it afterwards
    let out = raceway().arg("report").arg(&without).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(without.join("report.html").exists());
}

/// A run whose shaft speed is a ramp gets the run-up section: amplitude against speed drawn,
/// its data in report/runup.csv, the peak in the summary at a speed inside the ramp.
#[test]
fn a_ramp_gets_a_run_up_diagram() {
    let dir = tempfile::tempdir().unwrap();
    run(
        "rotor-table2-ball-bearings.toml",
        dir.path(),
        &[
            "simulation.duration=\"0.6 s\"",
            "component.0.speed={ from = \"3000 rpm\", to = \"6000 rpm\", duration = \"0.6 s\" }",
            "output.channels=[\"rotor.n5\"]",
        ],
    );
    let s = raceway::report::write_report(dir.path()).unwrap();
    assert!(s.section("run-up").unwrap().drawn, "{:?}", s.section("run-up"));
    let p = s.run_up_peak.clone().unwrap();
    assert!(p.speed_rpm > 3000.0 && p.speed_rpm < 6000.0, "{p:?}");
    assert!(p.amplitude > 0.0 && p.amplitude >= 0.99 * p.amplitude_y.max(p.amplitude_z), "{p:?}");
    let csv = std::fs::read_to_string(dir.path().join("report/runup.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert!(rows[0].starts_with("speed_rpm,") && rows.len() > 10, "{} rows", rows.len());
    let speeds: Vec<f64> = rows[1..].iter().map(|r| r.split(',').next().unwrap().parse().unwrap()).collect();
    assert!(speeds.windows(2).all(|w| w[1] > w[0]), "speeds rise along the ramp");
    let html = std::fs::read_to_string(&s.html).unwrap();
    assert!(html.contains("report/runup.png") && html.contains("Peak orbit radius"));
}

/// The coupled Table-2 scene (dynamic bearings on the FE rotor): the report marks each bearing's
/// f_VC and the first bending mode, from a modal analysis of the scene with its bearings
/// linearised (VALIDATION.md: 462–466 Hz).
#[test]
fn coupled_scene_report_marks_the_bending_mode() {
    let dir = tempfile::tempdir().unwrap();
    run(
        "paper-table2-asymmetric.toml",
        dir.path(),
        &["simulation.duration=\"2 ms\"", "output.channels=[\"rotor.n5\"]"],
    );
    let s = raceway::report::write_report(dir.path()).unwrap();
    let line = |l: &str| s.lines.iter().find(|x| x.label == l).map(|x| x.frequency_hz);
    let bending = line("1st bending").expect("the bending line");
    assert!(bending > 440.0 && bending < 490.0, "{bending}");
    // the forward member of the pair 463.70 (bw) / 465.77 (fw) Hz (`raceway modal --speed 5400rpm`)
    assert!((bending - 465.773).abs() < 0.01, "{bending}");
    assert!(line("f_VC left").is_some() && line("f_VC right").is_some(), "{:?}", s.lines);
}
