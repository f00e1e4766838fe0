//! Life and friction benchmarks (issue 16: life and friction add under 5 % to a quasi-static
//! solve).
//!
//! `life_friction/{solve,life,friction}`: one Jones–Harris solve of the Table-2 left bearing
//! (12 balls, 1180 N axial, 5400 rpm, outer control), then the rating lives
//! (`rating_life::bearing_life`) and the friction (`friction_loss::bearing_friction`, ADORE
//! traction, 6 × 12 clustered ellipse points per spinning contact) at that solution. A printed line gives the
//! ratios (life + friction)/solve, from the fastest of 8 alternating rounds.
//!
//! Run `cargo bench --bench life_friction` (add `-- --quick` for a short run).

use criterion::{Criterion, criterion_group, criterion_main};
use raceway_bearing::dynamics::Guide;
use raceway_bearing::friction_loss::{FrictionSpec, bearing_friction};
use raceway_bearing::geometry::{BearingGeometry, GeometrySpec};
use raceway_bearing::rating_life::{LifeSpec, bearing_life};
use raceway_bearing::{JonesHarris, JonesHarrisOptions, Operating};
use raceway_tribology::hertz::HertzMethod;
use raceway_tribology::traction::{Adore, AdoreParams};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Instant;

fn left_bearing() -> BearingGeometry {
    let spec: GeometrySpec = toml::from_str(
        "ball_count = 12\nball_diameter = \"12.3 mm\"\npitch_diameter = \"65.004 mm\"\n\
         contact_angle = \"15 deg\"\ninner_conformity = 0.52\nouter_conformity = 0.53\n",
    )
    .expect("Table-2 left geometry");
    BearingGeometry::new(&spec, None, None, None, None, HertzMethod::Exact).expect("Table-2 geometry")
}

fn mean_seconds(n: usize, mut f: impl FnMut()) -> f64 {
    let t = Instant::now();
    for _ in 0..n {
        f();
    }
    t.elapsed().as_secs_f64() / n as f64
}

fn bench(c: &mut Criterion) {
    let g = left_bearing();
    let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions::default());
    let op = Operating::axial(1180.0, 5400.0 * PI / 30.0);
    let s = jh.solve(&op).expect("Jones–Harris solve");
    let law = Adore::new(AdoreParams::default()).expect("ADORE");
    let (life_spec, friction_spec) = (LifeSpec::default(), FrictionSpec::default());
    let mut group = c.benchmark_group("life_friction");
    group.bench_function("solve", |b| b.iter(|| black_box(jh.solve(black_box(&op)).unwrap())));
    group.bench_function("life", |b| {
        b.iter(|| black_box(bearing_life(&g, black_box(&s), &life_spec).unwrap()))
    });
    group.bench_function("friction", |b| {
        b.iter(|| black_box(bearing_friction(&g, black_box(&s), &friction_spec, &law, Guide::Outer).unwrap()))
    });
    group.finish();
    // the ratio line: the three timed in alternation, 8 rounds, the fastest round of each, so
    // that a shared machine's changing load falls on all three alike
    let (mut solve, mut life, mut friction) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..8 {
        solve = solve.min(mean_seconds(10, || {
            black_box(jh.solve(&op).unwrap());
        }));
        life = life.min(mean_seconds(1000, || {
            black_box(bearing_life(&g, &s, &life_spec).unwrap());
        }));
        friction = friction.min(mean_seconds(100, || {
            black_box(bearing_friction(&g, &s, &friction_spec, &law, Guide::Outer).unwrap());
        }));
    }
    println!(
        "life_friction: solve {:.3} ms, life {:.2} µs ({:.2} %), friction {:.1} µs ({:.2} %), together {:.2} % of a solve",
        solve * 1e3,
        life * 1e6,
        100.0 * life / solve,
        friction * 1e6,
        100.0 * friction / solve,
        100.0 * (life + friction) / solve
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
