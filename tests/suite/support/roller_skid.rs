//! The cage slip of `scenes/crb-dynamic.toml` at 10000 rpm under a radial load, shared by
//! `examples/roller_skidding.rs` (the figure) and `tests/suite/roller_dynamics.rs` (the regression).
//! Needs the tests' `common` module at the crate root (`crate::common`).

use raceway_core::scene::{LoadedScene, Override};
use std::path::{Path, PathBuf};

/// Shaft speed of the skidding runs (rpm).
pub const RPM: f64 = 10000.0;

/// The overrides that make the scene's cage ride on the outer ring's ribs: cage outside diameter
/// 66 mm (the rib bore d_o − 2 × 2.5 mm), 0.2 mm diametral guide clearance, 4 mm of land (the
/// two rails beside the rollers, taken as one land centred on the cage).
pub const OUTER_LAND: &str = "crb.cage={guidance=\"outer_land\", pocket_clearance=\"0.3 mm\", guide_clearance=\"0.2 mm\", land_diameter=\"66 mm\", land_width=\"4 mm\"}";

/// Cage slip 1 − ω_c/ω_c,kin (mean over the second half of a run of `ms` milliseconds) of the
/// scene's bearing under radial load `load` (N) at [`RPM`], with the further overrides `extra`.
pub fn cage_slip(load: f64, ms: f64, extra: &[&str]) -> f64 {
    let h = slip_history(load, ms, extra);
    let late: Vec<f64> = h.iter().filter(|s| s.0 >= 0.5e-3 * ms).map(|s| s.1).collect();
    late.iter().sum::<f64>() / late.len() as f64
}

/// The cage slip 1 − ω_c/ω_c,kin at every 50 µs sample of a run of `ms` milliseconds: (t, slip).
pub fn slip_history(load: f64, ms: f64, extra: &[&str]) -> Vec<(f64, f64)> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/crb-dynamic.toml");
    let text = std::fs::read_to_string(&path).expect("scene");
    let sets = [
        format!("shaft.speed=\"{RPM} rpm\""),
        format!("crb.quasistatic.load.radial_y=\"{} N\"", -load),
        format!("load.force=[\"0 N\", \"{} N\", \"0 N\"]", -load),
        format!("simulation.duration=\"{ms} ms\""),
    ];
    let o: Vec<Override> = sets
        .iter()
        .map(String::as_str)
        .chain(extra.iter().copied())
        .map(|s| Override::parse(s).unwrap())
        .collect();
    let loaded = LoadedScene::from_str(&text, "crb-dynamic.toml", PathBuf::new(), &o).expect("scene");
    let model = loaded.build().expect("build");
    let ch = model.channels().iter().find(|c| c.name == "crb.pockets.cage_speed").expect("channel").clone();
    drop(model);
    let gamma = 11.0 / 60.0;
    let kinematic = 0.5 * RPM * std::f64::consts::PI / 30.0 * (1.0 - gamma);
    let mut out = [0.0];
    let mut buf = Vec::new();
    let mut history = Vec::new();
    crate::common::integrate(&loaded, 5e-5, |t, y, m| {
        m.read_channels(t, y, std::slice::from_ref(&ch), &mut out, &mut buf);
        history.push((t, 1.0 - out[0] / kinematic));
    });
    history
}
