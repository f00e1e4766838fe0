//! Bearing benchmarks (issue 4 targets): one Jones–Harris solve of the paper's 15-ball Table-2
//! right bearing at speed (1180 N axial, 10000 rpm, outer control; target < 5 ms) and one
//! evaluation of the 5-DOF spring of notes §3.1 with its analytic stiffness (target < 2 µs).

use criterion::{Criterion, criterion_group, criterion_main};
use raceway_bearing::geometry::{BearingGeometry, GeometrySpec};
use raceway_bearing::{JonesHarris, JonesHarrisOptions, Operating, SpringModel};
use raceway_core::units::{Angle, Length};
use raceway_tribology::hertz::HertzMethod;
use std::hint::black_box;

fn right_bearing() -> BearingGeometry {
    let spec = GeometrySpec {
        ball_count: 15,
        ball_diameter: Length::si(12.3e-3),
        pitch_diameter: Length::si(70.004e-3),
        contact_angle: Some(Angle::si(15f64.to_radians())),
        diametral_clearance: None,
        inner_conformity: 0.52,
        outer_conformity: 0.53,
        inner_race_clearance: None,
        outer_race_clearance: None,
    };
    BearingGeometry::new(&spec, None, None, None, None, HertzMethod::Exact).expect("geometry")
}

fn bearing(c: &mut Criterion) {
    let g = right_bearing();
    let jh = JonesHarris::new(g.clone(), 1.0, JonesHarrisOptions::default());
    let op = Operating::axial(1180.0, 10000.0 * std::f64::consts::PI / 30.0);
    c.bench_function("jones_harris_15_balls_10000rpm", |b| b.iter(|| jh.solve(black_box(&op)).unwrap()));
    let spring = SpringModel::new(&g, 1.0);
    let q = [30e-6, 8e-6, -5e-6, 2e-4, -1.5e-4];
    c.bench_function("spring_5dof_with_stiffness_15_balls", |b| {
        b.iter(|| spring.evaluate(black_box(&q), black_box(0.3)))
    });
}

criterion_group!(benches, bearing);
criterion_main!(benches);
