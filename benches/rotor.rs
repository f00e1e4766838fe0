//! Rotordynamic analyses of the paper's Table 2 rotor (scenes/rotor-table2-rigid.toml):
//! a 100-speed Campbell diagram (issue 3 target: under 1 s) and a 200-speed unbalance response
//! (target: under 0.2 s), plus the pieces they are made of.

use criterion::{Criterion, criterion_group, criterion_main};
use raceway_core::analysis::{campbell, linearize, modal, unbalance_response};
use raceway_core::model::Model;
use raceway_core::scene::LoadedScene;
use std::f64::consts::PI;
use std::time::Duration;

fn table2() -> Model {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/rotor-table2-rigid.toml");
    LoadedScene::from_file(std::path::Path::new(path), &[]).expect("scene").build().expect("model")
}

fn analyses(c: &mut Criterion) {
    let mut g = c.benchmark_group("table2_rotor");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let speeds100: Vec<f64> = (0..100).map(|i| 100.0 * i as f64).collect();
    let speeds200: Vec<f64> = (0..200).map(|i| 2000.0 + 40.0 * i as f64).collect();
    let mut m = table2();
    g.bench_function("campbell_100_speeds", |b| b.iter(|| campbell(&mut m, &speeds100, 8, &[1.0]).unwrap()));
    g.bench_function("unbalance_200_speeds", |b| {
        b.iter(|| unbalance_response(&mut m, 5, &speeds200).unwrap())
    });
    g.bench_function("linearize_one_speed", |b| b.iter(|| linearize(&mut m, 5400.0 * PI / 30.0).unwrap()));
    g.bench_function("modal_one_speed", |b| b.iter(|| modal(&mut m, 5400.0 * PI / 30.0).unwrap()));
    g.finish();
}

criterion_group!(benches, analyses);
criterion_main!(benches);
