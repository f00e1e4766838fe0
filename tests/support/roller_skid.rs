//! The cage slip of `scenes/crb-dynamic.toml` at 10000 rpm under a radial load, shared by
//! `examples/roller_skidding.rs` (the figure) and `tests/roller_dynamics.rs` (the regression).
//! Needs the tests' `common` module beside it.

use raceway_core::scene::{LoadedScene, Override};
use std::path::{Path, PathBuf};

/// Shaft speed of the skidding runs (rpm).
pub const RPM: f64 = 10000.0;

/// Cage slip 1 − ω_c/ω_c,kin (mean over the second half of a run of `ms` milliseconds) of the
/// scene's bearing under radial load `load` (N) at [`RPM`].
pub fn cage_slip(load: f64, ms: f64) -> f64 {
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
    super::common::integrate(&loaded, 5e-5, |t, y, m| {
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
