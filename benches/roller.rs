//! The cylindrical roller bearing (issue 14 "Benchmarks"): one quasi-static solve of the
//! `scenes/crb-dynamic.toml` bearing (2000 N radial, 3000 rpm), against one Jones–Harris solve of
//! the dynamic ball bearing scene's bearing as the baseline; one right-hand side of the dynamic
//! roller bearing scene (14 rollers × 2 contacts × 10 slices), against one of the dynamic ball
//! bearing scene `scenes/bearing-axial-preload.toml` (12 balls × 2 contacts × 9 strips) as the
//! baseline. Per roller and per slice: divide by 14 and by 280. Run with
//! `cargo bench --bench roller`.

use criterion::{Criterion, criterion_group, criterion_main};
use raceway_core::scene::LoadedScene;
use raceway_roller::RollerBearingComponent;
use std::hint::black_box;
use std::path::Path;

// the facade registers every plugin's types, as the CLI does
use raceway as _;

fn load(name: &str) -> LoadedScene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(name);
    let text = std::fs::read_to_string(&path).expect("scene");
    LoadedScene::from_str(&text, name, path.parent().unwrap().to_path_buf(), &[]).expect("loads")
}

fn roller(c: &mut Criterion) {
    let crb = load("crb-dynamic.toml");
    let mut t = crb.table["component"][1].as_table().unwrap().clone();
    t.remove("type");
    let comp: RollerBearingComponent = toml::Value::Table(t).try_into().unwrap();
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    let ball = load("bearing-axial-preload.toml");
    let b = &raceway_bearing::component::bearings_in(&ball).unwrap()[0].component;
    let jh = b.jones_harris().unwrap();
    let op = b.operating(10000.0 * std::f64::consts::PI / 30.0).unwrap();
    let mut g = c.benchmark_group("roller");
    g.bench_function("quasistatic_solve/ball_jones_harris_baseline", |bch| {
        bch.iter(|| black_box(jh.solve(&op).unwrap()))
    });
    g.bench_function("quasistatic_solve/roller_14x10", |bch| bch.iter(|| black_box(comp.solve(w).unwrap())));
    for (name, scene) in [("rhs/ball_dynamic_baseline", &ball), ("rhs/roller_dynamic_14x2x10", &crb)] {
        let mut model = scene.build().unwrap();
        let y = model.initial_state();
        let mut dy = vec![0.0; y.len()];
        g.bench_function(name, |bch| {
            bch.iter(|| {
                model.rhs(0.0, &y, &mut dy);
                black_box(dy[0])
            })
        });
    }
    g.finish();
}

criterion_group!(benches, roller);
criterion_main!(benches);
