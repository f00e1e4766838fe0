//! `raceway sweep` and `raceway merge` as a user meets them: the quickstart Jeffcott rotor and a
//! rigid shaft on springs swept over speed, the 1× unbalance line found at the running speed,
//! results independent of the thread count, shards merged into the bytes of an unsharded sweep,
//! and clear errors for bad grids, scenes without speeds and broken merges.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn raceway() -> Command {
    Command::new(env!("CARGO_BIN_EXE_raceway"))
}

fn quickstart() -> String {
    format!("{}/scenes/quickstart-jeffcott.toml", env!("CARGO_MANIFEST_DIR"))
}

/// A rigid shaft (one node, spinning polar inertia) on springs to ground with an unbalance that
/// takes the shaft's speed: the speed is a top-level key of a component. No gravity, so the only
/// transient is the start of the unbalance (natural frequency 50.3 Hz, ζ = 0.063).
const RIGID_SHAFT: &str = r#"
name = "rigid shaft on springs"
[simulation]
duration = "1 s"
rtol = 1e-8
[output]
rate = "2 kHz"
channels = ["shaft.n0.u_y", "shaft.n0.u_z", "unbalance.force"]
[[component]]
type = "rigid_shaft"
name = "shaft"
mass = "1 kg"
polar_inertia = "2e-3 kg m^2"
diametral_inertia = "1e-3 kg m^2"
speed = { from = "0 rpm", to = "3000 rpm", duration = "1 s" }
fixed = ["u_x", "theta_y", "theta_z"]
[[element]]
type = "spring_damper"
name = "bearing"
a = "ground"
b = "shaft.n0"
stiffness = { y = "1e5 N/m", z = "1e5 N/m" }
damping = { y = "40 N s/m", z = "40 N s/m" }
[[element]]
type = "unbalance"
name = "unbalance"
body = "shaft.n0"
mass_eccentricity = "10 g mm"
"#;

const NO_SPEED: &str = r#"
[simulation]
duration = "0.1 s"
[[component]]
type = "rigid_body"
name = "disk"
mass = "1 kg"
inertia = ["1 kg m^2", "1 kg m^2", "1 kg m^2"]
[[element]]
type = "gravity"
"#;

fn sweep(scene: &str, out: &Path, extra: &[&str]) -> Output {
    let o = raceway().arg("sweep").arg(scene).arg("--out").arg(out).args(extra).output().unwrap();
    assert!(
        !String::from_utf8_lossy(&o.stderr).contains("panicked"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn ok(o: &Output) -> String {
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{stderr}");
    stderr
}

fn failed(o: &Output) -> String {
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "one line: {stderr}");
    stderr
}

/// `sweep.csv` as (header, rows of fields).
fn csv(dir: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let mut lines = text.lines().map(|l| l.split(',').map(str::to_string).collect::<Vec<_>>());
    let header = lines.next().unwrap();
    (header, lines.collect())
}

fn column(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<f64> {
    let i = header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[i].parse().unwrap()).collect()
}

fn json(path: PathBuf) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

const SPEEDS: &str = "6000:9000:750rpm";
const QUICK: [&str; 6] = ["--speeds", SPEEDS, "--duration", "0.3 s", "--settle", "0.1 s"];

#[test]
fn quickstart_sweep_finds_the_unbalance_line_at_the_running_speed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("sweep");
    let stderr = ok(&sweep(&quickstart(), &out, &[&QUICK[..], &["-j", "1"]].concat()));
    assert!(stderr.contains("sweep of 5 cases (5 speeds)"), "{stderr}");
    let (header, rows) = csv(&out);
    assert_eq!(rows.len(), 5);
    assert_eq!(&header[..4], ["case", "label", "speed_rpm", "status"]);
    // one worker: the cases run fastest speed first (the costliest first), yet sweep.csv keeps
    // the grid's order
    let order: Vec<&str> = stderr
        .lines()
        .filter_map(|l| l.split("] case ").nth(1))
        .filter_map(|rest| rest.split_whitespace().next())
        .collect();
    assert_eq!(order, ["4", "3", "2", "1", "0"], "{stderr}");
    assert_eq!(header.len(), 4 + 5 * 9, "5 channels × (mean, amplitude, rms, 3 peaks × 2)");
    let speeds = column(&header, &rows, "speed_rpm");
    assert_eq!(speeds, [6000.0, 6750.0, 7500.0, 8250.0, 9000.0]);
    assert!(rows.iter().all(|r| r[3] == "completed"));
    for channel in ["disk.position.y", "disk.position.z", "unbalance.force.y"] {
        let f1 = column(&header, &rows, &format!("{channel}.peak1_hz"));
        for (f, n) in f1.iter().zip(&speeds) {
            let expected = n / 60.0;
            assert!(
                (f - expected).abs() < 0.01 * expected,
                "{channel} at {n} rpm: dominant {f} Hz, 1× is {expected}"
            );
        }
    }
    // the unbalance force is m e Ω² exactly: its half peak-to-peak amplitude and RMS follow
    let amplitude = column(&header, &rows, "unbalance.force.y.amplitude");
    let rms = column(&header, &rows, "unbalance.force.y.rms");
    for ((a, r), n) in amplitude.iter().zip(&rms).zip(&speeds) {
        let w = n * std::f64::consts::PI / 30.0;
        let me_w2 = 26.1e-6 * w * w;
        assert!((a - me_w2).abs() < 1e-3 * me_w2, "{a} against {me_w2}");
        assert!((r - me_w2 / 2f64.sqrt()).abs() < 1e-2 * me_w2, "{r} against {me_w2}/√2");
    }
    // the speed went to the unbalance element, not to the disk's initial angular velocity
    let meta = json(out.join("sweep.json"));
    assert_eq!(meta["speed_keys"], serde_json::json!(["element.1.speed"]));
    assert_eq!(meta["waterfall"]["name"], "disk.position.y", "the first channel that moves");
    assert_eq!(meta["cases"].as_array().unwrap().len(), 5);
    assert_eq!(meta["settle"], "0.1 s");
    let case = &meta["cases"][2];
    assert_eq!((case["dir"].as_str().unwrap(), case["status"].as_str().unwrap()), ("2_7500rpm", "completed"));
    let summary = json(out.join("cases/2_7500rpm/summary.json"));
    assert_eq!(summary["scene"]["element"][1]["speed"], "7500 rpm");
    assert_eq!(summary["scene"]["output"]["start"], "0.1 s");
    assert_eq!(summary["t_end"], 0.3);
    // per-case spectra, and the waterfall on one grid
    let spectrum = std::fs::read_to_string(out.join("cases/2_7500rpm/spectrum.csv")).unwrap();
    assert!(spectrum.starts_with("frequency_hz,disk.position.x,disk.position.y,"), "{}", &spectrum[..80]);
    let bins = spectrum.lines().count() - 1;
    let (shape, w) = raceway::sweep::files::read_npy(&out.join("waterfall.npy")).unwrap();
    assert_eq!(shape, [5, bins]);
    let (_, f) = raceway::sweep::files::read_npy(&out.join("waterfall_frequencies.npy")).unwrap();
    let (_, s) = raceway::sweep::files::read_npy(&out.join("waterfall_speeds.npy")).unwrap();
    assert_eq!(s, speeds);
    assert_eq!(f.len(), bins);
    // each row peaks at its 1× line (within a bin: 1001 samples at 5 kHz)
    for (row, n) in w.chunks(bins).zip(&speeds) {
        let k = (0..bins).max_by(|&a, &b| row[a].total_cmp(&row[b])).unwrap();
        assert!((f[k] - n / 60.0).abs() <= f[1], "{n} rpm: waterfall peak at {} Hz", f[k]);
    }
    assert!(std::fs::metadata(out.join("waterfall.png")).unwrap().len() > 10_000);
}

#[test]
fn results_do_not_depend_on_threads_and_shards_merge_to_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let d = |n: &str| dir.path().join(n);
    let args = [
        &QUICK[..],
        &["--vary", "disk.mass=0.8kg,1.6 kg", "--channels", "disk.position.y,unbalance.force.y"],
    ]
    .concat();
    ok(&sweep(&quickstart(), &d("j1"), &[&args[..], &["--jobs", "1"]].concat()));
    ok(&sweep(&quickstart(), &d("j2"), &[&args[..], &["--jobs", "2"]].concat()));
    let stderr = ok(&sweep(&quickstart(), &d("s1"), &[&args[..], &["--shard", "1/2"]].concat()));
    assert!(stderr.contains("shard 1/2: 5 of the 10 cases"), "{stderr}");
    ok(&sweep(&quickstart(), &d("s2"), &[&args[..], &["--shard", "2/2", "--jobs", "1"]].concat()));
    assert!(d("s1/shard.json").exists() && !d("s1/sweep.csv").exists());
    assert!(d("s1/cases/0_6000rpm_disk.mass=0.8kg/spectrum.csv").exists());
    assert!(!d("s1/cases/1_6750rpm_disk.mass=0.8kg").exists(), "shard 1/2 runs the even cases");
    let merged = raceway().arg("merge").arg(d("merged")).arg(d("s2")).arg(d("s1")).output().unwrap();
    let stderr = ok(&merged);
    assert!(stderr.contains("merged 2 shard directories, 10 cases"), "{stderr}");

    let read = |dir: &str, f: &str| std::fs::read(d(dir).join(f)).unwrap();
    assert_eq!(read("j1", "sweep.csv"), read("j2", "sweep.csv"), "--jobs 1 and --jobs 2");
    for f in ["sweep.csv", "sweep.json", "waterfall.npy", "waterfall_frequencies.npy", "waterfall_speeds.npy"]
    {
        assert_eq!(read("j2", f), read("merged", f), "{f}: merged shards against one run");
        assert_eq!(read("j1", f), read("j2", f), "{f}: --jobs 1 against --jobs 2");
    }
    assert!(!d("merged/shard.json").exists());
    assert!(!String::from_utf8_lossy(&read("merged", "sweep.json")).contains("shard"));
    assert!(d("merged/cases/9_9000rpm_disk.mass=1.6kg/channels.npy").exists());
    // the sweep and the merge write the same report; a shard writes none
    assert!(!d("s1/report.html").exists());
    assert_eq!(read("j2", "report.html"), read("merged", "report.html"));
    assert_eq!(read("j2", "report/amplitude.png"), read("merged", "report/amplitude.png"));
    let r = raceway::report::sweep::write_sweep_report(&d("merged"), None).unwrap();
    assert_eq!(r.failed, 0);
    // one peak per mass and channel, each at a speed of the grid, the largest amplitude of its mass
    assert_eq!(r.peaks.len(), 4);
    let (header, rows) = csv(&d("merged"));
    let amp = column(&header, &rows, "disk.position.y.amplitude");
    for p in r.peaks.iter().filter(|p| p.channel == "disk.position.y") {
        let mass = p.group.strip_prefix("disk.mass=").unwrap();
        let best = rows.iter().zip(&amp).filter(|(r, _)| r[3] == mass).map(|(_, a)| *a).fold(0.0, f64::max);
        assert_eq!(p.amplitude, best, "{p:?}");
    }
    // order tracking: 1× and 2× for each mass (no bearings in this scene); the 1× amplitude at
    // its peak speed is the unbalance line of that case's spectrum (its first peak in sweep.csv)
    assert_eq!(r.orders.len(), 4, "{:?}", r.orders);
    let peak1 = column(&header, &rows, "disk.position.y.peak1_amplitude");
    let speed = column(&header, &rows, "speed_rpm");
    for o in r.orders.iter().filter(|o| o.label == "1×") {
        let mass = o.group.strip_prefix("disk.mass=").unwrap();
        let i = (0..rows.len()).find(|&i| rows[i][3] == mass && speed[i] == o.speed_rpm).unwrap();
        assert!((o.amplitude / peak1[i] - 1.0).abs() < 0.05, "{o:?} vs {}", peak1[i]);
    }
    assert!(d("merged/report/orders.png").exists());
    let html = String::from_utf8(read("merged", "report.html")).unwrap();
    assert!(html.contains("waterfall.png") && html.contains("disk.mass=1.6 kg"), "{html}");

    let (header, rows) = csv(&d("merged"));
    assert_eq!(&header[..5], ["case", "label", "speed_rpm", "disk.mass", "status"]);
    assert_eq!(header.len(), 5 + 2 * 9);
    assert_eq!(rows.len(), 10);
    assert_eq!(rows[7][..4], ["7", "7500rpm_disk.mass=1.6kg", "7500", "1.6 kg"]);
    let meta = json(d("merged/sweep.json"));
    assert_eq!(meta["varies"][0]["values"], serde_json::json!(["0.8kg", "1.6 kg"]));
    assert_eq!(meta["channels"][1]["unit"], "N");

    // broken merges
    let merge = |dirs: &[&str]| {
        let mut c = raceway();
        c.arg("merge").arg(d("bad"));
        for x in dirs {
            c.arg(d(x));
        }
        c.output().unwrap()
    };
    let e = failed(&merge(&["s1"]));
    assert!(e.contains("5 of the 10 cases are in no shard directory") && e.contains("shard 2/2"), "{e}");
    let e = failed(&merge(&["s1", "s1"]));
    assert!(e.contains("shard 1/2 is given twice"), "{e}");
    let e = failed(&merge(&["s1", "j1"]));
    assert!(e.contains("has no shard.json"), "{e}");
    // a shard of a split in 3 holds cases of both shards of the split in 2
    ok(&sweep(&quickstart(), &d("t1"), &[&args[..], &["--shard", "1/3"]].concat()));
    let e = failed(&merge(&["s1", "t1"]));
    assert!(e.contains("is shard 1/3 but") && e.contains("shard 1/2"), "{e}");
    // a case claimed by two directories
    std::fs::create_dir_all(d("dup")).unwrap();
    let mut shard: serde_json::Value = json(d("s1/shard.json"));
    shard["shard"]["index"] = 2.into(); // claims to be shard 2/2, with the cases of 1/2
    std::fs::write(d("dup/shard.json"), shard.to_string()).unwrap();
    let e = failed(&merge(&["s1", "dup"]));
    assert!(e.contains("case 0 (6000rpm_disk.mass=0.8kg) is in two shard directories"), "{e}");
    // shards of another sweep
    ok(&sweep(
        &quickstart(),
        &d("o2"),
        &[&args[..], &["--shard", "2/2", "--set", "shaft.stiffness.y=\"2e5 N/m\""]].concat(),
    ));
    let e = failed(&merge(&["s1", "o2"]));
    assert!(e.contains("shards of different sweeps") && e.contains("`sets`"), "{e}");
}

#[test]
fn a_component_speed_and_its_ramp_are_swept() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("rigid_shaft.toml");
    std::fs::write(&scene, RIGID_SHAFT).unwrap();
    let out = dir.path().join("out");
    let o = sweep(
        scene.to_str().unwrap(),
        &out,
        &["--speeds", "100:150:25Hz", "--duration", "0.3 s", "--settle", "0.1 s", "--jobs", "2"],
    );
    ok(&o);
    let (header, rows) = csv(&out);
    let speeds = column(&header, &rows, "speed_rpm");
    assert_eq!(speeds, [6000.0, 7500.0, 9000.0], "Hz grid, end included");
    for channel in ["shaft.n0.u_y", "shaft.n0.u_z", "unbalance.force.z"] {
        for (f, n) in column(&header, &rows, &format!("{channel}.peak1_hz")).iter().zip(&speeds) {
            assert!((f - n / 60.0).abs() < 0.01 * n / 60.0, "{channel} at {n} rpm: dominant {f} Hz");
        }
    }
    let meta = json(out.join("sweep.json"));
    assert_eq!(meta["speed_keys"], serde_json::json!(["component.0.speed"]));
    let summary = json(out.join("cases/1_7500rpm/summary.json"));
    assert_eq!(summary["scene"]["component"][0]["speed"], "7500 rpm", "the ramp became the constant");
}

#[test]
fn bad_grids_and_scenes_without_speeds_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "10:5:1rpm"]));
    assert!(e.contains("speed grid `10:5:1rpm`") && e.contains("below the start"), "{e}");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "2000:10000:100"]));
    assert!(e.contains("has no unit") && e.contains("2000:10000:100rpm"), "{e}");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "5400"]));
    assert!(e.contains("has no unit"), "{e}");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "1:5:1 N"]));
    assert!(e.contains("expected an angular speed"), "{e}");
    let scene = dir.path().join("no_speed.toml");
    std::fs::write(&scene, NO_SPEED).unwrap();
    let e = failed(&sweep(scene.to_str().unwrap(), &out, &["--speeds", "1000:2000:500rpm"]));
    assert!(e.contains("no_speed.toml: the scene has no speed to sweep"), "{e}");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "3000rpm", "--channels", "disk.position"]));
    assert!(e.contains("`disk.position` is ambiguous"), "{e}");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "3000rpm", "--vary", "disk.mass=1kg,5N"]));
    assert!(e.contains("case 1 (3000rpm_disk.mass=5N)") && e.contains("expected a mass"), "{e}");
    let e = failed(&sweep(&quickstart(), &out, &["--speeds", "3000rpm", "--shard", "0/2"]));
    assert!(e.contains("K must be between 1 and N"), "{e}");
    assert!(!out.exists(), "nothing is written before the sweep is known to be valid");
}
