//! Cage slip (skidding) of the dynamic roller bearing against radial load at speed (issue 14
//! "Show"): `scenes/crb-dynamic.toml` at 10000 rpm under radial loads from 2000 N down to 50 N,
//! each run 4 ms from the quasi-static state; the cage slip 1 − ω_c/ω_c,kin is the mean over the
//! last half (ω_c,kin = ω_i (1 − γ)/2), for the scene's roller-guided cage and for the same cage
//! riding on the outer ring's ribs (`roller_skid::OUTER_LAND`). Writes `skidding.csv` and
//! `skidding.png` into the folder given (default `out/roller-skidding`), and the cage slip
//! against time of two 40 ms runs (50 N with the outer-land cage, 2000 N roller-guided:
//! `skidding-history.csv`, `skidding-history.png`) which show that 4 ms is not the steady state:
//!
//!   cargo run --example roller_skidding -- out/roller-skidding [HISTORY_MS]
//!
//! HISTORY_MS (default 40) sets the length of the two long runs. With a third argument `steady`
//! it runs instead the outer-land cage at every load for HISTORY_MS and writes the steady slip
//! (the mean over the last fifth of each run) against the load, `steady-slip.csv` and
//! `steady-slip.png`, the runs in parallel threads:
//!
//!   cargo run --example roller_skidding -- out/roller-skidding 200 steady

#[path = "../tests/suite/common/mod.rs"]
mod common;
#[path = "../tests/suite/support/roller_skid.rs"]
mod roller_skid;

use raceway::plot::Chart;
use roller_skid::{OUTER_LAND, cage_slip, slip_history};
use std::path::PathBuf;

fn main() {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "out/roller-skidding".into()));
    let history_ms: f64 = match std::env::args().nth(2) {
        Some(s) => s.parse().expect("HISTORY_MS: the long runs' length in ms, a number"),
        None => 40.0,
    };
    std::fs::create_dir_all(&dir).expect("output folder");
    let loads = [2000.0, 1000.0, 500.0, 200.0, 100.0, 50.0];
    if std::env::args().nth(3).as_deref() == Some("steady") {
        steady(&dir, &loads, history_ms);
        return;
    }
    let mut csv = String::from("radial_load_n,cage_slip_roller_guided,cage_slip_outer_land\n");
    let (mut roller, mut land) = (Vec::new(), Vec::new());
    for &f in &loads {
        let a = cage_slip(f, 4.0, &[]);
        let b = cage_slip(f, 4.0, &[OUTER_LAND]);
        println!("{f:7.0} N  cage slip {:.3} % roller-guided, {:.3} % outer land", 100.0 * a, 100.0 * b);
        csv.push_str(&format!("{f},{a:.6e},{b:.6e}\n"));
        roller.push(100.0 * a);
        land.push(100.0 * b);
    }
    std::fs::write(dir.join("skidding.csv"), csv).expect("csv");
    Chart::new(
        "Cage slip at 10000 rpm, mean of 2-4 ms (a transient: see skidding-history)",
        "radial load (N)",
        "cage slip (%)",
    )
    .line("roller-guided cage", loads.to_vec(), roller.clone())
    .points("roller-guided runs", loads.to_vec(), roller)
    .line("outer-land-riding cage", loads.to_vec(), land.clone())
    .points("outer-land runs", loads.to_vec(), land)
    .save_png(&dir.join("skidding.png"), 900, 560)
    .expect("png");
    println!("wrote {}", dir.join("skidding.png").display());
    // 1 ms means of two long runs
    let mut chart =
        Chart::new("Cage slip against time at 10000 rpm (1 ms means)", "time (ms)", "cage slip (%)");
    let mut csv = String::from("case,time_ms,cage_slip\n");
    for (label, load, extra) in
        [("50 N, outer-land cage", 50.0, vec![OUTER_LAND]), ("2000 N, roller-guided", 2000.0, vec![])]
    {
        let h = slip_history(load, history_ms, &extra);
        let (mut t, mut s) = (Vec::new(), Vec::new());
        for w in h.chunks(20) {
            let m = w.iter().map(|x| x.1).sum::<f64>() / w.len() as f64;
            t.push(1e3 * w.iter().map(|x| x.0).sum::<f64>() / w.len() as f64);
            s.push(100.0 * m);
            csv.push_str(&format!("{label},{:.3},{m:.6e}\n", t[t.len() - 1]));
        }
        println!("{label}: slip {:.3} % over the last ms of {history_ms}", s[s.len() - 1]);
        chart = chart.line(label, t, s);
    }
    std::fs::write(dir.join("skidding-history.csv"), csv).expect("csv");
    chart.save_png(&dir.join("skidding-history.png"), 900, 560).expect("png");
    println!("wrote {}", dir.join("skidding-history.png").display());
}

/// The outer-land cage's slip at every load after `ms` milliseconds: the mean over the last fifth.
fn steady(dir: &std::path::Path, loads: &[f64], ms: f64) {
    let slips: Vec<(f64, f64)> = std::thread::scope(|sc| {
        let runs: Vec<_> = loads
            .iter()
            .map(|&f| {
                sc.spawn(move || {
                    let h = slip_history(f, ms, &[OUTER_LAND]);
                    let late: Vec<f64> = h.iter().filter(|s| s.0 >= 0.8e-3 * ms).map(|s| s.1).collect();
                    let first: Vec<f64> =
                        h.iter().filter(|s| s.0 >= 0.6e-3 * ms && s.0 < 0.8e-3 * ms).map(|s| s.1).collect();
                    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
                    (mean(&late), mean(&first))
                })
            })
            .collect();
        runs.into_iter().map(|r| r.join().expect("run")).collect()
    });
    let mut csv = String::from("radial_load_n,cage_slip_last_fifth,cage_slip_fifth_before\n");
    for (&f, &(s, before)) in loads.iter().zip(&slips) {
        println!(
            "{f:7.0} N  outer land: cage slip {:.3} % (last fifth of {ms} ms), {:.3} % the fifth before",
            100.0 * s,
            100.0 * before
        );
        csv.push_str(&format!("{f},{s:.6e},{before:.6e}\n"));
    }
    std::fs::write(dir.join("steady-slip.csv"), csv).expect("csv");
    let pct = |k: usize| slips.iter().map(|s| 100.0 * if k == 0 { s.0 } else { s.1 }).collect::<Vec<f64>>();
    Chart::new(
        &format!("Cage slip at 10000 rpm, outer-land cage, {ms} ms runs"),
        "radial load (N)",
        "cage slip (%)",
    )
    .line("mean of the last fifth", loads.to_vec(), pct(0))
    .points("runs", loads.to_vec(), pct(0))
    .line("mean of the fifth before", loads.to_vec(), pct(1))
    .save_png(&dir.join("steady-slip.png"), 900, 560)
    .expect("png");
    println!("wrote {}", dir.join("steady-slip.png").display());
}
