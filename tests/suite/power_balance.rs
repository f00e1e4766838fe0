//! Power loss of the dynamic ball bearing in a time run (issue 16): the energy balance
//! drive work = Σ contact losses + Δ(kinetic + potential energy) over a short run of
//! `scenes/bearing-axial-preload.toml` (Table-2 left bearing, 1180 N preload, 10000 rpm, gravity,
//! ADORE traction, films, damping), integrated by Simpson's rule on dense-output samples. Run with
//! `-- --nocapture` to see the figures (VALIDATION.md, issue 16).

use crate::common;

use raceway_bearing::component::bearings_in;
use raceway_bearing::rating_life::{LifeSpec, bearing_life, contact_load_channels, run_reference_life};
use raceway_core::scene::{LoadedScene, Override};

const SCENE: &str = "scenes/bearing-axial-preload.toml";

fn scene(sets: &[&str]) -> LoadedScene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE);
    let text = std::fs::read_to_string(&path).expect("scene file");
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_str(&text, SCENE, path.parent().unwrap().to_path_buf(), &o)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Composite Simpson's rule of equally spaced samples (an even number of intervals; an odd one
/// takes its last interval by the trapezoid rule).
fn simpson(y: &[f64], h: f64) -> f64 {
    let n = y.len() - 1;
    let even = n - n % 2;
    let mut s = 0.0;
    for k in (0..even).step_by(2) {
        s += h / 3.0 * (y[k] + 4.0 * y[k + 1] + y[k + 2]);
    }
    if even < n {
        s += 0.5 * h * (y[n - 1] + y[n]);
    }
    s
}

/// The run's samples of the named channels and of the model's energy.
struct Record {
    channels: Vec<Vec<f64>>,
    energy: Vec<f64>,
}

fn record(loaded: &LoadedScene, names: &[&str], dt: f64) -> Record {
    let model = loaded.build().unwrap();
    let all = model.channels();
    let sel: Vec<_> = names
        .iter()
        .map(|n| all.iter().find(|c| c.name == *n).unwrap_or_else(|| panic!("no channel {n}")).clone())
        .collect();
    drop(model);
    let mut rec = Record { channels: vec![Vec::new(); names.len()], energy: Vec::new() };
    let mut out = vec![0.0; sel.len()];
    let mut buf = Vec::new();
    common::integrate(loaded, dt, |t, y, m| {
        m.read_channels(t, y, &sel, &mut out, &mut buf);
        for (c, v) in rec.channels.iter_mut().zip(&out) {
            c.push(*v);
        }
        let e = m.energy(t, y);
        rec.energy.push(e.kinetic + e.potential);
    });
    rec
}

/// Issue 16 "Show": the drive work equals the contact losses plus the change of the mechanical
/// energy within 1 % over 3 ms (half a shaft revolution) from the Jones–Harris start, and the
/// bearing's totals are the sums of its elements' signals (the heat split too).
#[test]
fn drive_power_equals_losses_plus_energy_change() {
    let loaded = scene(&["simulation.duration=\"3 ms\"", "simulation.rtol=1e-8"]);
    let names = [
        "left.power.drive",
        "left.power.loss",
        "left.power.drive_torque",
        "left.inner_race.power_loss",
        "left.outer_race.power_loss",
        "left.pockets.power_loss",
        "left.land.power_loss",
        "left.inner_race.drive_power",
        "left.inner_race.friction_torque",
        "left.inner_race.rolling_power",
        "left.outer_race.rolling_power",
        "shaft.spin_speed",
        "left.power.heat_inner_ring",
        "left.power.heat_outer_ring",
        "left.power.heat_balls",
        "left.power.heat_oil",
    ];
    let dt = 2e-6;
    let r = record(&loaded, &names, dt);
    let c = &r.channels;
    for k in 0..c[0].len() {
        let v: Vec<f64> = c.iter().map(|ch| ch[k]).collect();
        let parts = v[3] + v[4] + v[5] + v[6];
        assert!((v[1] - parts).abs() <= 1e-12 * parts.abs().max(1.0), "loss = Σ parts at sample {k}");
        assert!((v[0] - v[7]).abs() <= 1e-12 * v[0].abs().max(1.0), "outer-guided: drive via the race");
        // the drive's torque (about the tilted spin axis) is near the balls' torque on the inner
        // ring about x, reversed; its power is torque × Ω
        assert!((v[2] + v[8]).abs() < 1e-2 * v[8].abs().max(1e-3), "drive torque at {k}");
        assert!((v[0] - v[2] * v[11]).abs() < 1e-9 * v[0].abs().max(1e-3), "drive power at {k}");
        // the heat split (default ring share 0.5) sums to the loss
        let tol = 1e-12 * parts.abs().max(1.0);
        assert!((v[12] + v[13] + v[14] + v[15] - v[1]).abs() <= tol, "heat = loss at {k}");
        assert!((v[12] - 0.5 * v[3]).abs() <= tol && (v[13] - 0.5 * v[4]).abs() <= tol);
        assert!((v[15] - v[5] - v[6]).abs() <= tol, "pockets and land heat the oil");
    }
    let drive = simpson(&c[0], dt);
    let loss = simpson(&c[1], dt);
    let parts: Vec<f64> = (3..7).map(|i| simpson(&c[i], dt)).collect();
    let de = r.energy.last().unwrap() - r.energy[0];
    let t = dt * (c[0].len() - 1) as f64;
    let residual = drive - loss - de;
    let rolling = (simpson(&c[9], dt) + simpson(&c[10], dt)) / t;
    eprintln!(
        "measured over {:.1} ms: drive {:.5} J ({:.3} W mean), losses {:.5} J (inner race {:.5}, outer race {:.5}, pockets {:.5}, land {:.5}), ΔE {:.5} J, residual {:.3e} J = {:.3} % of the drive; rolling-resistance estimate {rolling:.2} W (not in the model's forces)",
        t * 1e3,
        drive,
        drive / t,
        loss,
        parts[0],
        parts[1],
        parts[2],
        parts[3],
        de,
        residual,
        100.0 * residual / drive
    );
    assert!(drive > 0.0 && loss > 0.0, "the drive feeds a lossy bearing");
    assert!(residual.abs() < 0.01 * drive, "energy balance misses by {:.3} %", 100.0 * residual / drive);
}

/// Issue 16 "Along a time run": the reference life from the run's recorded contact loads
/// (`run_reference_life`) against the quasi-static one at the same operating point. Pure axial
/// preload at 10000 rpm without gravity, from the Jones–Harris start: the balls' loads stay at
/// their quasi-static values but for the dynamics' small fluctuation, so the lives agree within
/// 0.5 % (measured 1.0012; the 2 % load tolerance of `dynamic_bearing.rs` would allow 6 %).
#[test]
fn run_life_at_steady_state_is_the_quasi_static_life() {
    let loaded = scene(&[
        "simulation.duration=\"3 ms\"",
        "gravity.acceleration=[\"0 m/s^2\", \"0 m/s^2\", \"0 m/s^2\"]",
    ]);
    let b = &bearings_in(&loaded).unwrap()[0].component;
    let g = b.geometry().unwrap();
    let z = g.ball_count;
    let (inner, outer) = contact_load_channels("left", z);
    let names: Vec<&str> = inner.iter().chain(&outer).map(String::as_str).collect();
    let r = record(&loaded, &names, 1e-5);
    // after the first millisecond
    let from = r.channels[0].len() / 3;
    let hist: Vec<&[f64]> = r.channels.iter().map(|c| &c[from..]).collect();
    let spec = LifeSpec::default();
    let run = run_reference_life(&g, &hist[..z], &hist[z..], &spec).unwrap();
    let w = 10000.0 * std::f64::consts::PI / 30.0;
    let sol = b.jones_harris().unwrap().solve(&b.operating(w).unwrap()).unwrap();
    let quasi = bearing_life(&g, &sol, &spec).unwrap().reference;
    let ratio = run.life_mrev / quasi.life_mrev;
    eprintln!(
        "measured: run L10r {:.0} Mrev (Q_e inner {:.2} N, outer {:.2} N), quasi-static {:.0} Mrev ({:.2}, {:.2} N), ratio {ratio:.4}",
        run.life_mrev,
        run.inner.equivalent_load_n,
        run.outer.equivalent_load_n,
        quasi.life_mrev,
        quasi.inner.equivalent_load_n,
        quasi.outer.equivalent_load_n
    );
    assert!((ratio - 1.0).abs() < 0.005, "run/quasi-static life {ratio}");
}
