//! Loading a large scene file (issue 12 item 7): a generated ~1 MB scene of 3000-odd rigid
//! bodies and springs, parsed, indexed for line numbers, deserialised and checked
//! (`LoadedScene::from_str`; the model is not built). Target: under 0.5 s. Before the line index
//! was a binary search, a 0.9 MB file took 54 s.

use criterion::{Criterion, criterion_group, criterion_main};
use raceway_core::scene::LoadedScene;
use std::path::PathBuf;
use std::time::Duration;

#[path = "../tests/suite/support/large_scene.rs"]
mod large_scene;

// the facade registers every plugin's types, as the CLI does
use raceway as _;

fn load_large(c: &mut Criterion) {
    let (text, links) = large_scene::chain_scene(1 << 20);
    let mut g = c.benchmark_group("scene_loading");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.bench_function(format!("load_1MiB_{links}_links"), |b| {
        b.iter(|| LoadedScene::from_str(&text, "generated.toml", PathBuf::new(), &[]).expect("loads"))
    });
    g.finish();
}

criterion_group!(benches, load_large);
criterion_main!(benches);
