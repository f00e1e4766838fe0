//! Helpers shared by the integration tests: build a model from scene text and integrate it
//! with the scene's own options, sampling through dense output.
#![allow(dead_code)]

use raceway_core::model::Model;
use raceway_core::scene::{LoadedScene, Override};
use raceway_core::sim::make_integrator;

/// Load scene text (panics with the scene error, which is what a test wants to see).
pub fn load(text: &str) -> LoadedScene {
    LoadedScene::from_str(text, "test.toml", std::path::PathBuf::new(), &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// Load with `--set` overrides.
pub fn load_with(text: &str, sets: &[&str]) -> LoadedScene {
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_str(text, "test.toml", std::path::PathBuf::new(), &o).unwrap_or_else(|e| panic!("{e}"))
}

/// Integrate a loaded scene to its duration; call `f(t, y, model)` at every sample time
/// `k·dt` (dense output). Returns the model and the final state.
pub fn integrate(
    scene: &LoadedScene,
    dt: f64,
    f: impl FnMut(f64, &[f64], &mut Model),
) -> (Model, Vec<f64>, raceway_core::solver::Stats) {
    let model = scene.build().unwrap_or_else(|e| panic!("{e}"));
    integrate_model(scene, model, dt, f)
}

/// As [`integrate`], for a model already built (e.g. with displacement hints).
pub fn integrate_model(
    scene: &LoadedScene,
    mut model: Model,
    dt: f64,
    mut f: impl FnMut(f64, &[f64], &mut Model),
) -> (Model, Vec<f64>, raceway_core::solver::Stats) {
    let y0 = model.initial_state();
    let t_end = scene.scene.simulation.duration.value();
    let mut integ = make_integrator(&mut model, &scene.scene.simulation, &y0).expect("start");
    let mut k = 0u64;
    let mut y = vec![0.0; y0.len()];
    f(0.0, &y0, &mut model);
    k += 1;
    while integ.t() < t_end {
        integ.step(&mut model, t_end).unwrap_or_else(|e| panic!("{e}"));
        while (k as f64) * dt <= integ.t() * (1.0 + 1e-14) {
            let ts = k as f64 * dt;
            integ.dense(ts, &mut y);
            f(ts, &y, &mut model);
            k += 1;
        }
    }
    let stats = integ.stats();
    (model, integ.y().to_vec(), stats)
}

/// Integrate a loaded scene, sampling every `dt`, and hand `f(t, values)` the named channels at
/// every sample from `from` (s) on. Returns the integrator's statistics.
pub fn sample_channels<S: AsRef<str>>(
    scene: &LoadedScene,
    names: &[S],
    dt: f64,
    from: f64,
    mut f: impl FnMut(f64, &[f64]),
) -> raceway_core::solver::Stats {
    let model = scene.build().unwrap_or_else(|e| panic!("{e}"));
    let specs: Vec<_> = names
        .iter()
        .map(|n| {
            let n = n.as_ref();
            model.channels().iter().find(|c| c.name == n).unwrap_or_else(|| panic!("no channel {n}")).clone()
        })
        .collect();
    let (mut out, mut buf) = (vec![0.0; names.len()], Vec::new());
    let (_, _, stats) = integrate_model(scene, model, dt, |t, y, m| {
        if t >= from {
            m.read_channels(t, y, &specs, &mut out, &mut buf);
            f(t, &out);
        }
    });
    stats
}

/// Means of the named channels over the samples (every `dt`) from `from` (s) on.
pub fn channel_means<S: AsRef<str>>(scene: &LoadedScene, names: &[S], dt: f64, from: f64) -> Vec<f64> {
    let (mut sums, mut count) = (vec![0.0; names.len()], 0usize);
    sample_channels(scene, names, dt, from, |_, v| {
        sums.iter_mut().zip(v).for_each(|(s, v)| *s += v);
        count += 1;
    });
    sums.iter().map(|s| s / count as f64).collect()
}

/// Integrate a loaded scene and return the largest relative change of its total mechanical
/// energy from the start (sampled every `dt`), with the integrator's statistics.
pub fn energy_drift(scene: &LoadedScene, dt: f64) -> (f64, f64, raceway_core::solver::Stats) {
    let mut e0 = f64::NAN;
    let mut worst: f64 = 0.0;
    let (_, _, stats) = integrate(scene, dt, |t, y, m| {
        let e = m.energy(t, y);
        let total = e.kinetic + e.potential;
        if e0.is_nan() {
            e0 = total;
        }
        worst = worst.max((total - e0).abs() / e0.abs());
    });
    (worst, e0, stats)
}

/// Least-squares fit of a·cos(ωt) + b·sin(ωt) + c to samples; returns (a, b, c).
pub fn fit_harmonic(t: &[f64], x: &[f64], w: f64) -> (f64, f64, f64) {
    // normal equations of a 3×3 system
    let mut m = [[0.0f64; 3]; 3];
    let mut r = [0.0f64; 3];
    for (&ti, &xi) in t.iter().zip(x) {
        let basis = [(w * ti).cos(), (w * ti).sin(), 1.0];
        for i in 0..3 {
            r[i] += basis[i] * xi;
            for j in 0..3 {
                m[i][j] += basis[i] * basis[j];
            }
        }
    }
    let mm = nalgebra::Matrix3::from_fn(|i, j| m[i][j]);
    let s = mm.lu().solve(&nalgebra::Vector3::new(r[0], r[1], r[2])).expect("well-posed fit");
    (s[0], s[1], s[2])
}
