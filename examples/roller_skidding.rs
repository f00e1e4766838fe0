//! Cage slip (skidding) of the dynamic roller bearing against radial load at speed (issue 14
//! "Show"): `scenes/crb-dynamic.toml` at 10000 rpm under radial loads from 2000 N down to 50 N,
//! each run 4 ms from the quasi-static state; the cage slip 1 − ω_c/ω_c,kin is the mean over the
//! last half (ω_c,kin = ω_i (1 − γ)/2). Writes `skidding.csv` and `skidding.png` into the folder
//! given (default `out/roller-skidding`):
//!
//!   cargo run --example roller_skidding -- out/roller-skidding

#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../tests/support/roller_skid.rs"]
mod roller_skid;

use raceway::plot::Chart;
use roller_skid::cage_slip;
use std::path::PathBuf;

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
    Chart::new(
        "Cage slip of the dynamic NU 208-like bearing at 10000 rpm",
        "radial load (N)",
        "cage slip (%)",
    )
    .line("1 − ω_c/ω_c,kin", loads.to_vec(), slips.clone())
    .points("runs", loads.to_vec(), slips)
    .save_png(&dir.join("skidding.png"), 900, 560)
    .expect("png");
    println!("wrote {}", dir.join("skidding.png").display());
}
