//! Integrator overhead on small systems.
//!
//! - `dopri5_step/oscillator`: one accepted DOPRI5 step of a bare linear oscillator
//!   (x'' = −x, an `OdeSystem` with a trivial right-hand side): the cost of the integrator
//!   itself — 6 stages, error norm, step control, dense-output coefficients, projection hook.
//! - `dopri5_step/rigid_body_spring`: one accepted step of a model built by the engine from a
//!   scene: one tumbling rigid body on an undamped spring_damper to ground (13 states), at
//!   the scene's tolerances. Undamped, so the motion is periodic and the step size stationary
//!   however many iterations criterion asks for.
//! - `dopri5_step/quickstart`: one accepted step of `scenes/quickstart-jeffcott.toml` at its own
//!   tolerances (rtol 1e-8).
//! - `rhs/quickstart`: one `Model::rhs` evaluation of the quickstart scene.
//!
//! Throughput is one step (or one evaluation) per iteration, so criterion prints steps/s.
//! Run `cargo bench --bench integrator` (add `-- --quick` for a short run).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use raceway_core::model::Model;
use raceway_core::scene::LoadedScene;
use raceway_core::sim::tolerances;
use raceway_core::solver::{Dopri5, Dopri5Options, OdeSystem};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

const QUICKSTART: &str = include_str!("../scenes/quickstart-jeffcott.toml");

/// One rigid body (a 1 kg disk-like body) on an undamped spring to ground, translating and
/// spinning: ω about the symmetry axis plus a small tumble, so every term of the rigid-body
/// right-hand side works.
const SPRING_BODY: &str = r#"
[simulation]
duration = "1 s"
rtol = 1e-8

[[component]]
type = "rigid_body"
name = "body"
mass = "1 kg"
inertia = ["2e-3 kg m^2", "1.2e-3 kg m^2", "1e-3 kg m^2"]
velocity = ["0 m/s", "0.1 m/s", "0 m/s"]
angular_velocity = ["100 rad/s", "1 rad/s", "0 rad/s"]

[[element]]
type = "spring_damper"
a = "ground"
b = "body"
stiffness = { x = "1e5 N/m", y = "1e5 N/m", z = "2e5 N/m" }
"#;

fn load(text: &str, name: &str) -> LoadedScene {
    LoadedScene::from_str(text, name, PathBuf::new(), &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// A model and DOPRI5 options at the scene's own tolerances.
fn model_and_options(scene: &LoadedScene) -> (Model, Dopri5Options, Vec<f64>) {
    let model = scene.build().unwrap_or_else(|e| panic!("{e}"));
    let sim = &scene.scene.simulation;
    let (atol, limits) = tolerances(&model, sim);
    let y0 = model.initial_state();
    let mut opts = Dopri5Options::uniform(y0.len(), sim.rtol, 0.0);
    opts.atol = atol;
    opts.limits = limits;
    (model, opts, y0)
}

/// x'' = −x as a first-order system.
struct Oscillator;

impl OdeSystem for Oscillator {
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
}

/// Time `iters` accepted steps of a fresh integrator (created outside the timed region), so
/// every sample integrates the same trajectory from its start.
fn time_steps<S: OdeSystem>(sys: &mut S, y0: &[f64], opts: &Dopri5Options, iters: u64) -> Duration {
    let mut ode = Dopri5::new(sys, 0.0, y0, opts.clone()).expect("initial state is valid");
    let start = Instant::now();
    for _ in 0..iters {
        ode.step(sys, f64::INFINITY).expect("step");
    }
    let elapsed = start.elapsed();
    black_box(ode.y());
    elapsed
}

/// Print the step statistics of a short run once, so the timings can be read per step and per
/// right-hand side.
fn report_stats<S: OdeSystem>(name: &str, sys: &mut S, y0: &[f64], opts: &Dopri5Options) {
    let mut ode = Dopri5::new(sys, 0.0, y0, opts.clone()).expect("initial state is valid");
    for _ in 0..10_000 {
        ode.step(sys, f64::INFINITY).expect("step");
    }
    let s = ode.stats();
    eprintln!(
        "{name}: {} accepted, {} rejected steps, {:.2} rhs per accepted step, mean h = {:.3e} s",
        s.steps,
        s.rejected,
        s.rhs_evaluations as f64 / s.steps as f64,
        ode.t() / s.steps as f64
    );
}

fn dopri5_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("dopri5_step");
    g.throughput(Throughput::Elements(1));

    let osc_opts = Dopri5Options::uniform(2, 1e-8, 1e-10);
    let osc_y0 = [1.0, 0.0];
    report_stats("oscillator", &mut Oscillator, &osc_y0, &osc_opts);
    g.bench_function("oscillator", |b| {
        b.iter_custom(|iters| time_steps(&mut Oscillator, &osc_y0, &osc_opts, iters))
    });

    let (mut model, opts, y0) = model_and_options(&load(SPRING_BODY, "spring_body"));
    report_stats("rigid_body_spring", &mut model, &y0, &opts);
    g.bench_function("rigid_body_spring", |b| {
        b.iter_custom(|iters| time_steps(&mut model, &y0, &opts, iters))
    });

    let (mut model, opts, y0) = model_and_options(&load(QUICKSTART, "quickstart-jeffcott.toml"));
    report_stats("quickstart", &mut model, &y0, &opts);
    g.bench_function("quickstart", |b| b.iter_custom(|iters| time_steps(&mut model, &y0, &opts, iters)));
    g.finish();
}

fn rhs(c: &mut Criterion) {
    let mut g = c.benchmark_group("rhs");
    g.throughput(Throughput::Elements(1));
    let (mut model, _, y0) = model_and_options(&load(QUICKSTART, "quickstart-jeffcott.toml"));
    // A state off the initial one: displaced and moving, at a time where the unbalance has turned.
    let mut y = y0;
    y[0] += 1e-6;
    y[1] += 2e-5;
    y[8] -= 1e-3;
    let mut dy = vec![0.0; y.len()];
    g.bench_function("quickstart", |b| {
        b.iter(|| {
            model.rhs(black_box(3.7e-3), black_box(&y), &mut dy);
            black_box(&dy);
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2));
    targets = dopri5_step, rhs
}
criterion_main!(benches);
