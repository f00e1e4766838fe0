//! Shortened versions of the paper's results (issue 6) for CI; the full runs are one command
//! each in VALIDATION.md. Run with `-- --nocapture` for the measured figures.
//!
//! - Fig. 10, the Table-1 rig: the first critical of the rotor on its linearised bearings near
//!   the measured 3280 rpm, and the resonance of the full dynamic model: at 3300 rpm the disk
//!   whirls several times wider than at 2800 rpm within 0.12 s of the start.
//! - Fig. 13: the varying-compliance frequency of each Table-2 bearing, Z times its cage's
//!   rotation frequency in the coupled run, against the paper's f_VC1 and f_VC2.

use raceway::plot::run_data::RunData;
use raceway_bearing as _;
use raceway_core::analysis::{Whirl, campbell};
use raceway_core::scene::LoadedScene;
use std::path::Path;
use std::process::Command;

fn scene(name: &str) -> String {
    format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// `raceway run SCENE --out DIR --set ...`, asserting success.
fn run(name: &str, dir: &Path, set: &[&str]) -> RunData {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_raceway"));
    cmd.args(["run", &scene(name), "--quiet", "--no-report", "--out"]).arg(dir);
    for s in set {
        cmd.args(["--set", s]);
    }
    let out = cmd.output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    RunData::open(dir).unwrap()
}

/// The asymmetric Table-2 scene with both bearings preloaded by `preload` ("250 N"), run into a
/// sub-directory of `dir` named after it, with `set` besides.
fn run_preloaded(dir: &Path, preload: &str, set: &[&str]) -> RunData {
    let l = format!("left.dynamics.preload=\"{preload}\"");
    let r = format!("right.dynamics.preload=\"{preload}\"");
    let all: Vec<&str> = [l.as_str(), r.as_str()].into_iter().chain(set.iter().copied()).collect();
    run("paper-table2-asymmetric.toml", &dir.join(preload.replace(' ', "")), &all)
}

/// Radius of the forward synchronous (1×) component of the orbit (u_y, u_z) over the samples
/// after `from`: |mean of (u_y + i u_z) e^(−iΩt)|, Ω the constant shaft speed. Free vibration at
/// other frequencies (the start transient) averages out over whole revolutions.
fn synchronous_radius(r: &RunData, node: &str, from: f64, omega: f64) -> f64 {
    let t = r.time();
    let y = r.channel(&format!("{node}.u_y")).unwrap().values;
    let z = r.channel(&format!("{node}.u_z")).unwrap().values;
    let keep: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= from).collect();
    let n = keep.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for &i in &keep {
        let (s, c) = (omega * t[i]).sin_cos();
        // (y + i z)(c − i s)
        re += y[i] * c + z[i] * s;
        im += z[i] * c - y[i] * s;
    }
    (re / n).hypot(im / n)
}

/// The rig's first forward critical on its Jones–Harris-linearised bearings lies within 3 % of
/// the measured 3280 rpm (the paper's simulation: 3300 rpm).
#[test]
fn rig_first_critical_on_linearised_bearings() {
    let loaded = LoadedScene::from_file(Path::new(&scene("paper-table1-rig.toml")), &[]).unwrap();
    let mut model = loaded.build_for_analysis().unwrap();
    let speeds: Vec<f64> = (25..=40).map(|k| 100.0 * k as f64).collect();
    let c = campbell(&mut model, &speeds, 4, &[1.0]).unwrap();
    let first = c.criticals.iter().find(|k| k.whirl == Whirl::Forward).expect("a forward critical");
    eprintln!(
        "measured: rig first forward critical {:.0} rpm ({:.2} Hz)",
        first.speed_rpm, first.frequency_hz
    );
    assert!((first.speed_rpm / 3280.0 - 1.0).abs() < 0.03, "{first:?}");
}

/// Fig. 10 shortened: the full dynamic rig (9 balls and a cage per bearing) started at its
/// static equilibrium, 0.3 s at 3300 and at 2800 rpm. Over the last 0.1 s (the start transient
/// has decayed to e^(−ζω·0.2 s) ≈ 7 %), the synchronous orbit at 3300 rpm is within 25 % of the
/// 356 µm of the steady sweep in VALIDATION.md, and more than three times that at 2800 rpm
/// (the sweep: 4.3 times).
#[test]
fn rig_resonance_near_3300_rpm() {
    let dir = tempfile::tempdir().unwrap();
    let radius = |rpm: f64| {
        let speed = format!("component.0.speed=\"{rpm} rpm\"");
        let r = run(
            "paper-table1-rig.toml",
            &dir.path().join(format!("{rpm}")),
            &[
                &speed,
                "simulation.duration=\"0.3 s\"",
                "output.start=\"0.2 s\"",
                "output.channels=[\"rotor.n4\"]",
            ],
        );
        let omega = rpm * std::f64::consts::PI / 30.0;
        synchronous_radius(&r, "rotor.n4", 0.2, omega)
    };
    let at_resonance = radius(3300.0);
    let below = radius(2800.0);
    eprintln!(
        "measured: rig synchronous orbit radius over 0.2–0.3 s: {:.1} µm at 3300 rpm, {:.1} µm at 2800 rpm",
        at_resonance * 1e6,
        below * 1e6
    );
    assert!((at_resonance / 356e-6 - 1.0).abs() < 0.25, "{at_resonance}");
    assert!(at_resonance > 3.0 * below, "{at_resonance} vs {below}");
}

/// The paper's varying-compliance frequencies (Fig. 13) from the cages of the coupled Table-2
/// system: Z times the cage's mean rotation frequency over 20 ms is within 1 % of
/// f_VC1 = 441 Hz for the 12-ball left bearing at 5400 rpm and of f_VC2 = 436 Hz for the
/// 15-ball right bearing at 4200 rpm. (The lines themselves are small under the 1180 N preload,
/// every ball loaded: see VALIDATION.md for the spectra.)
#[test]
fn table2_cages_give_the_papers_vc_frequencies() {
    let dir = tempfile::tempdir().unwrap();
    for (bearing, z, rpm, paper) in [("left", 12.0, 5400.0, 441.0), ("right", 15.0, 4200.0, 436.0)] {
        let speed = format!("component.0.speed=\"{rpm} rpm\"");
        let r = run(
            "paper-table2-asymmetric.toml",
            &dir.path().join(bearing),
            &[
                &speed,
                "simulation.duration=\"20 ms\"",
                "output.start=\"2 ms\"",
                "output.channels=[\"left.land\",\"right.land\"]",
            ],
        );
        let cage = r.channel(&format!("{bearing}.land.cage_speed")).unwrap().values;
        let f_cage = cage.iter().sum::<f64>() / cage.len() as f64 / (2.0 * std::f64::consts::PI);
        let f_vc = z * f_cage;
        eprintln!(
            "measured: {bearing} at {rpm} rpm: f_VC = {z} × f_cage {f_cage:.3} Hz = {f_vc:.1} Hz (paper {paper} Hz)"
        );
        assert!((f_vc / paper - 1.0).abs() < 0.01, "{f_vc} vs {paper}");
    }
}

/// Fig. 15c shortened: the axial natural frequency of the Table-2 system on its linearised
/// bearings at 10000 rpm rises with the preload (VALIDATION.md: 284 Hz at 250 N, 442 Hz at
/// 1180 N; the paper 226 → 540 Hz), and lies between 200 and 600 Hz.
#[test]
fn table2_axial_frequency_rises_with_preload() {
    let axial = |preload: &str| {
        let o: Vec<_> = ["left", "right"]
            .iter()
            .map(|b| {
                raceway_core::scene::Override::parse(&format!("{b}.dynamics.preload=\"{preload}\"")).unwrap()
            })
            .collect();
        let loaded = LoadedScene::from_file(Path::new(&scene("paper-table2-asymmetric.toml")), &o).unwrap();
        let mut model = loaded.build_for_analysis().unwrap();
        let m = raceway_core::analysis::modal(&mut model, 10000.0 * std::f64::consts::PI / 30.0).unwrap();
        m.modes.iter().find(|x| x.whirl == Whirl::Axial).expect("an axial mode").frequency_hz
    };
    let (low, high) = (axial("250 N"), axial("1180 N"));
    eprintln!("measured: axial natural frequency at 10000 rpm {low:.1} Hz (250 N), {high:.1} Hz (1180 N)");
    assert!(low > 200.0 && high < 600.0 && high > 1.3 * low, "{low} {high}");
}

/// Figs. 16–17 shortened: 20 ms of the coupled Table-2 system at 10000 rpm (recorded after
/// 5 ms) at 250 N and at 1180 N preload. With the larger preload ball 0's inner contact angle
/// and inner slip speed fluctuate less and the left cage's speed fluctuates less (VALIDATION.md,
/// over 0.2 s: 11.0° → 4.2°, 2.61 → 0.61 m/s, 0.97 → 0.03 rad/s).
#[test]
fn table2_balls_and_cage_steadier_with_preload() {
    let dir = tempfile::tempdir().unwrap();
    let spread = |preload: &str| {
        let run = run_preloaded(
            dir.path(),
            preload,
            &[
                "component.0.speed=\"10000 rpm\"",
                "simulation.duration=\"20 ms\"",
                "output.start=\"5 ms\"",
                "output.channels=[\"left.inner_race.ball0\",\"left.land\"]",
            ],
        );
        let range = |n: &str| {
            let v = run.channel(n).unwrap().values;
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                - v.iter().copied().fold(f64::INFINITY, f64::min)
        };
        let w = run.channel("left.land.cage_speed").unwrap().values;
        let m = w.iter().sum::<f64>() / w.len() as f64;
        let sd = (w.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / w.len() as f64).sqrt();
        (
            range("left.inner_race.ball0.contact_angle").to_degrees(),
            range("left.inner_race.ball0.slip_speed"),
            sd,
        )
    };
    let (a_lo, s_lo, w_lo) = spread("250 N");
    let (a_hi, s_hi, w_hi) = spread("1180 N");
    eprintln!(
        "measured: 250 N → 1180 N: inner contact-angle range {a_lo:.2}° → {a_hi:.2}°, inner slip range {s_lo:.3} → {s_hi:.3} m/s, cage speed s.d. {w_lo:.4} → {w_hi:.4} rad/s"
    );
    assert!(a_hi < a_lo && s_hi < s_lo && w_hi < w_lo);
}

/// Figs. 11–12 shortened: the rig at 6400 rpm (above its first critical), 0.15 s. The disk's
/// u_z spectrum over 0.05–0.15 s peaks at the 1× line 106.7 Hz (within 1 %). The first-critical
/// component near 54 Hz is there too, but in our model it is the start transient decaying
/// (ζ = 0.04), not the sustained line of the paper: VALIDATION.md gives that miss, and this
/// test does not assert it.
#[test]
fn rig_above_its_critical_whirls_at_1x() {
    let dir = tempfile::tempdir().unwrap();
    let r = run(
        "paper-table1-rig.toml",
        dir.path(),
        &[
            "component.0.speed=\"6400 rpm\"",
            "simulation.duration=\"0.15 s\"",
            "output.start=\"0.05 s\"",
            "output.channels=[\"rotor.n4\"]",
        ],
    );
    let t = r.time();
    let rate = (t.len() - 1) as f64 / (t[t.len() - 1] - t[0]);
    let u = r.channel("rotor.n4.u_z").unwrap().values;
    let s = raceway_core::analysis::spectrum::amplitude_spectrum(
        &u,
        rate,
        raceway_core::analysis::Window::Hann,
        true,
    )
    .unwrap();
    let p = raceway_core::analysis::peaks(&s, 1, 20.0, 1000.0)[0];
    let low = raceway_core::analysis::peaks(&s, 1, 40.0, 70.0).first().map_or(0.0, |p| p.amplitude);
    eprintln!(
        "measured: rig at 6400 rpm: largest line {:.2} Hz, {:.1} µm; largest line in 40–70 Hz (the decaying start transient) {:.2} µm",
        p.frequency,
        p.amplitude * 1e6,
        low * 1e6
    );
    assert!((p.frequency / (6400.0 / 60.0) - 1.0).abs() < 0.01, "{p:?}");
}

/// Fig. 14 shortened: at 4000 rpm the disk's horizontal amplitude over 0.02–0.06 s falls when
/// the preload of both bearings rises from 250 to 1180 N (the sweep in VALIDATION.md, over
/// 0.04–0.12 s: 0.295 → 0.085 µm).
#[test]
fn table2_horizontal_amplitude_falls_with_preload() {
    let dir = tempfile::tempdir().unwrap();
    let amplitude = |preload: &str| {
        let run = run_preloaded(
            dir.path(),
            preload,
            &[
                "component.0.speed=\"4000 rpm\"",
                "simulation.duration=\"60 ms\"",
                "output.start=\"20 ms\"",
                "output.channels=[\"rotor.n5.u_y\"]",
            ],
        );
        let v = run.channel("rotor.n5.u_y").unwrap().values;
        0.5 * (v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().copied().fold(f64::INFINITY, f64::min))
    };
    let (low, high) = (amplitude("250 N"), amplitude("1180 N"));
    eprintln!(
        "measured: 4000 rpm horizontal amplitude {:.3} µm (250 N), {:.3} µm (1180 N)",
        low * 1e6,
        high * 1e6
    );
    assert!(high < low, "{low} {high}");
}
