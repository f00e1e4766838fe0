//! Cage slip (skidding) of the dynamic roller bearing against radial load at speed (issue 14
//! "Show"): `scenes/crb-dynamic.toml` at 10000 rpm under radial loads from 2000 N down to 50 N,
//! each run 4 ms from the quasi-static state; the cage slip 1 − ω_c/ω_c,kin is the mean over the
//! last half (ω_c,kin = ω_i (1 − γ)/2). Writes `skidding.csv` and `skidding.png` into the folder
//! given (default `out/roller-skidding`):
//!
//!   cargo run --example roller_skidding -- out/roller-skidding

#[path = "../tests/common/mod.rs"]
mod common;

use raceway::plot::Chart;
use raceway_core::scene::{LoadedScene, Override};
use std::path::{Path, PathBuf};

const RPM: f64 = 10000.0;

fn cage_slip(load: f64, ms: f64) -> f64 {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/crb-dynamic.toml");
    let text = std::fs::read_to_string(&path).expect("scene");
    let sets = [
        format!("shaft.speed=\"{RPM} rpm\""),
        format!("crb.quasistatic.load.radial_y=\"{} N\"", -load),
        format!("load.force=[\"0 N\", \"{} N\", \"0 N\"]", -load),
        format!("simulation.duration=\"{ms} ms\""),
    ];
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    let loaded = LoadedScene::from_str(&text, "crb-dynamic.toml", PathBuf::new(), &o).expect("scene");
    let model = loaded.build().expect("build");
    let ch = model.channels().iter().find(|c| c.name == "crb.pockets.cage_speed").expect("channel").clone();
    drop(model);
    let (mut sum, mut n) = (0.0, 0.0);
    let mut out = [0.0];
    let mut buf = Vec::new();
    common::integrate(&loaded, 5e-5, |t, y, m| {
        if t >= 0.5e-3 * ms {
            m.read_channels(t, y, std::slice::from_ref(&ch), &mut out, &mut buf);
            sum += out[0];
            n += 1.0;
        }
    });
    let gamma = 11.0 / 60.0;
    let kinematic = 0.5 * RPM * std::f64::consts::PI / 30.0 * (1.0 - gamma);
    1.0 - sum / n / kinematic
}

fn main() {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "out/roller-skidding".into()));
    std::fs::create_dir_all(&dir).expect("output folder");
    let loads = [2000.0, 1000.0, 500.0, 200.0, 100.0, 50.0];
    let mut csv = String::from("radial_load_n,cage_slip\n");
    let mut slips = Vec::new();
    for &f in &loads {
        let s = cage_slip(f, 4.0);
        println!("{f:7.0} N  cage slip {:.3} %", 100.0 * s);
        csv.push_str(&format!("{f},{s:.6e}\n"));
        slips.push(100.0 * s);
    }
    std::fs::write(dir.join("skidding.csv"), csv).expect("csv");
    Chart::new("Cage slip of the dynamic NU 208-like bearing at 10000 rpm", "radial load (N)", "cage slip (%)")
        .line("1 − ω_c/ω_c,kin", loads.to_vec(), slips.clone())
        .points("runs", loads.to_vec(), slips)
        .save_png(&dir.join("skidding.png"), 900, 560)
        .expect("png");
    println!("wrote {}", dir.join("skidding.png").display());
}
