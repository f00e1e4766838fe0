//! `raceway plot DIR` on a real run directory: time traces and orbits become valid PNGs, and
//! mistakes (an unknown channel, a missing run directory) are one clear error line.

use std::path::Path;
use std::process::{Command, Output};

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

/// A run directory of the quickstart scene, 50 ms long.
fn quickstart_run() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let scene = format!("{}/scenes/quickstart-jeffcott.toml", env!("CARGO_MANIFEST_DIR"));
    let out = raceway()
        .args(["run", &scene, "--quiet", "--set", "simulation.duration=\"0.05 s\"", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    dir
}

fn plot(dir: &Path, args: &[&str]) -> Output {
    raceway().arg("plot").arg(dir).args(args).output().unwrap()
}

/// A PNG of (at least) `width` × `height` pixels with some bytes of content.
fn check_png(path: &Path, width: u32, height: u32) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!(bytes[..8], PNG_SIGNATURE, "{} is not a PNG", path.display());
    assert_eq!(&bytes[12..16], b"IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    assert_eq!((w, h), (width, height), "{}", path.display());
    assert!(bytes.len() > 20_000, "{} has only {} bytes", path.display(), bytes.len());
}

#[test]
fn time_traces_and_orbits_are_drawn() {
    let run = quickstart_run();
    let dir = run.path();

    // Two traces, one by a prefix of one column, into the default file.
    let out = plot(dir, &["--y", "disk.position.y", "--y", "unbalance.force.z"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("2 time traces") && stderr.contains("251 samples"), "{stderr}");
    check_png(&dir.join("plot.png"), 1100, 680);

    // A time window (seconds, or with a unit) and an explicit file.
    let traces = dir.join("window.png");
    let out = raceway()
        .arg("plot")
        .arg(dir)
        .args(["--y", "disk.position.z", "--from", "0.01", "--to", "30 ms", "-o"])
        .arg(&traces)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("101 samples, t = 10 … 30 ms"), "{stderr}");
    check_png(&traces, 1100, 340);

    // Orbits: the default file, and two side by side.
    let out = plot(dir, &["--orbit", "disk.position.y,disk.position.z"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    check_png(&dir.join("orbit.png"), 640, 640);
    let orbits = dir.join("orbits.png");
    let out = raceway()
        .arg("plot")
        .arg(dir)
        .args([
            "--orbit",
            "disk.position.y,disk.position.z",
            "--orbit",
            "unbalance.force.y, unbalance.force.z",
        ])
        .args(["--from", "0.02", "-o"])
        .arg(&orbits)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("2 orbits"), "{stderr}");
    check_png(&orbits, 1280, 640);
}

#[test]
fn mistakes_are_clear_errors() {
    let run = quickstart_run();
    let dir = run.path();
    let fails = |args: &[&str]| {
        let out = plot(dir, args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        assert!(stderr.starts_with("error: ") && !stderr.contains("panicked"), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "one line: {stderr}");
        stderr
    };

    // An unknown channel is named, with the columns it may have meant.
    let e = fails(&["--y", "disk.position.q"]);
    assert!(e.contains("no channel \"disk.position.q\""), "{e}");
    assert!(e.contains("disk.position.y"), "close matches are listed: {e}");
    let e = fails(&["--orbit", "disk.position.y,cage.centre.z"]);
    assert!(e.contains("\"cage.centre.z\""), "{e}");
    // A prefix of several columns lists them.
    let e = fails(&["--y", "disk.position"]);
    assert!(e.contains("ambiguous") && e.contains("disk.position.x") && e.contains("disk.position.z"), "{e}");
    let e = fails(&["--orbit", "disk.position.y"]);
    assert!(e.contains("X,Y"), "{e}");
    let e = fails(&["--y", "disk.position.y", "--from", "1"]);
    assert!(e.contains("the run covers t = 0 … 0.05 s"), "{e}");
    let e = fails(&["--y", "disk.position.y", "--from", "soon"]);
    assert!(e.contains("--from"), "{e}");
    let e = fails(&["--y", "disk.position.y", "-o", "plot.svg"]);
    assert!(e.contains("only PNG"), "{e}");
    assert!(!dir.join("plot.png").exists(), "nothing is written on an error");

    // Not a run directory.
    let missing = dir.join("no-such-run");
    let out = raceway().arg("plot").arg(&missing).args(["--y", "x"]).output().unwrap();
    let e = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1));
    assert!(e.contains("does not exist") && e.contains("no-such-run"), "{e}");
    let empty = tempfile::tempdir().unwrap();
    let out = raceway().arg("plot").arg(empty.path()).args(["--y", "x"]).output().unwrap();
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("index.json is missing"), "{e}");
    std::fs::write(empty.path().join("index.json"), "{}").unwrap();
    std::fs::write(empty.path().join("channels.npy"), "not numpy").unwrap();
    let out = raceway().arg("plot").arg(empty.path()).args(["--y", "x"]).output().unwrap();
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains("index.json") && !e.contains("panicked"), "{e}");

    // Nothing asked for: a usage error from the argument parser (exit 1: 2 is a failed run).
    let out = plot(dir, &[]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--orbit"));
}
