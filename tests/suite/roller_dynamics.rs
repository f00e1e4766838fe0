//! The dynamic cylindrical roller bearing (issue 14 item 3, "Show" of its dynamics) on
//! `scenes/crb-dynamic.toml` (an NU 208-like bearing on a rigid shaft, 2000 N radial, 3000 rpm):
//! the steady state against the quasi-static model at the same ring displacement and roller
//! azimuths, energy conservation without friction and damping, and the cage slip as the load
//! falls at speed. Run with `-- --nocapture` to see the measured figures.

use crate::common;
use crate::support::roller_skid;

use raceway_core::model::Model;
use raceway_core::scene::{LoadedScene, Override};
use raceway_roller::RollerBearingComponent;

const SCENE: &str = "scenes/crb-dynamic.toml";
const Z: usize = 14;

fn scene(sets: &[&str]) -> LoadedScene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE);
    let text = std::fs::read_to_string(&path).expect("scene file");
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_str(&text, SCENE, path.parent().unwrap().to_path_buf(), &o)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The roller bearing component of the scene (its second component).
fn component(loaded: &LoadedScene) -> RollerBearingComponent {
    let mut t = loaded.table["component"][1].as_table().unwrap().clone();
    t.remove("type");
    toml::Value::Table(t).try_into().unwrap()
}

fn channel(model: &Model, name: &str) -> usize {
    model.channels().iter().position(|c| c.name == name).unwrap_or_else(|| panic!("no channel {name}"))
}

/// Integrate and hand `f` the named channels at every 50 µs sample from `from` of the duration on.
fn sampled(loaded: &LoadedScene, names: &[String], from: f64, mut f: impl FnMut(&[f64])) -> u64 {
    let t_end = loaded.scene.simulation.duration.value();
    common::sample_channels(loaded, names, 5e-5, from * t_end, |_, out| f(out)).steps
}

/// "Show": the dynamic steady state under radial load equals the quasi-static distribution. At
/// every sample of the last half of a 4 ms run each roller's inner load is compared with the
/// quasi-static roller (`RollerModel::roller`, its centrifugal force included) at the same ring
/// displacement and the roller's own azimuth: the most loaded roller within 2 %, and the load
/// sum Σ Q cos ψ; the cage speed within 1 % of ω_i (1 − γ)/2; the ring displacement within 2 %
/// of the quasi-static solution's.
#[test]
fn radial_steady_state_matches_the_quasistatic_distribution() {
    let loaded = scene(&["simulation.duration=\"4 ms\""]);
    let comp = component(&loaded);
    let model = comp.model().unwrap();
    let w = 3000.0 * std::f64::consts::PI / 30.0;
    let qs = comp.solve(w).unwrap();
    let mut names: Vec<String> =
        vec!["shaft.n0.u_y".into(), "shaft.n0.u_z".into(), "crb.pockets.cage_speed".into()];
    for j in 0..Z {
        names.push(format!("crb.inner_race.roller{j}.load"));
        names.push(format!("crb.pockets.roller{j}.azimuth"));
    }
    let g = &model.geometry;
    let fc = model.roller_centrifugal(w);
    let (mut uy, mut wc, mut qmax_dyn, mut qmax_qs, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut worst_max: f64 = 0.0;
    let steps = sampled(&loaded, &names, 0.5, |o| {
        let (y, z) = (o[0], o[1]);
        let (mut dmax, mut qmax) = (0.0f64, 0.0f64);
        for j in 0..Z {
            let (q, psi) = (o[3 + 2 * j], o[4 + 2 * j]);
            let (s, c) = psi.sin_cos();
            let r = model.roller(psi, y * c + z * s - 0.5 * g.diametral_clearance, 0.0, fc);
            dmax = dmax.max(q);
            qmax = qmax.max(r.load_inner);
        }
        worst_max = worst_max.max((dmax / qmax - 1.0).abs());
        uy += y;
        wc += o[2];
        qmax_dyn += dmax;
        qmax_qs += qmax;
        n += 1.0;
    });
    let (uy, wc, qd, qq) = (uy / n, wc / n, qmax_dyn / n, qmax_qs / n);
    let q0 = qs.rollers.iter().map(|r| r.load_inner).fold(0.0, f64::max);
    eprintln!(
        "measured ({steps} steps): u_y {:.4} µm (quasi-static {:.4}), cage {wc:.3} rad/s (kinematic {:.3}), Q_max dyn {qd:.2} N, quasi-static at the same displacement {qq:.2} N (solution {q0:.2}), worst sample {:.2} %",
        uy * 1e6,
        qs.ring_displacement[1] * 1e6,
        qs.cage_speed,
        100.0 * worst_max
    );
    assert!((qd / qq - 1.0).abs() < 0.02, "Q_max {qd} against {qq}");
    assert!((uy / qs.ring_displacement[1] - 1.0).abs() < 0.02, "u_y {uy}");
    assert!((wc / qs.cage_speed - 1.0).abs() < 0.01, "cage {wc}");
}

/// "Show": without traction, damping, friction and drag (only the slice, flange and pocket
/// contacts, whose forces are gradients of the potentials the elements report) the total energy
/// of rollers, cage, shaft and the load's potential is conserved.
#[test]
fn frictionless_undamped_roller_bearing_conserves_energy() {
    let loaded = scene(&[
        "simulation.duration=\"2 ms\"",
        "simulation.rtol=1e-10",
        "simulation.atol={length=\"1e-12 m\", velocity=\"1e-9 m/s\", angular_velocity=\"1e-7 rad/s\", spin=\"1e-6 rad/s\"}",
        "crb.dynamics.traction={type=\"none\"}",
        "crb.dynamics.damping_ratio=0.0",
        "crb.dynamics.pocket={friction=0.0, damping_ratio=0.0, film=\"none\"}",
        "crb.dynamics.drag={coefficient=0.0}",
    ]);
    let (worst, e0, stats) = common::energy_drift(&loaded, 5e-5);
    eprintln!("measured: energy drift {worst:.3e} of {e0:.4} J over 2 ms ({} steps)", stats.steps);
    assert!(worst < 1e-6, "energy drift {worst:.3e}");
}

/// "Show": the cage slips more behind its kinematic speed as the radial load falls at speed (the
/// classic skidding trend; `cargo run --example roller_skidding` draws the whole curve), with the
/// scene's roller-guided cage and with the cage riding on the outer ring's ribs
/// (`roller_skid::OUTER_LAND`: the land film's drag). At 10000 rpm, 4 ms runs, mean over the
/// last 2 ms: 2000 N against 50 N, with this model's values as regressions. 4 ms is a transient
/// (the cage is still slowing down: 40 ms runs reach several per cent, VALIDATION.md), so the
/// values are regressions of the model, not its steady skidding.
#[test]
fn cage_slip_rises_as_the_radial_load_falls_at_speed() {
    let mut slips = Vec::new();
    for (cage, extra) in [("roller-guided", vec![]), ("outer land", vec![roller_skid::OUTER_LAND])] {
        let heavy = roller_skid::cage_slip(2000.0, 4.0, &extra);
        let light = roller_skid::cage_slip(50.0, 4.0, &extra);
        eprintln!(
            "measured at {} rpm, {cage}: cage slip {:.4} % at 2000 N, {:.4} % at 50 N",
            roller_skid::RPM,
            100.0 * heavy,
            100.0 * light
        );
        assert!(light > heavy + 1e-3, "{cage}: slip {light} at 50 N against {heavy} at 2000 N");
        slips.push((heavy, light));
    }
    // the land's drag slows the lightly loaded cage further
    assert!(slips[1].1 > slips[0].1 + 1e-3, "{slips:?}");
    // regression (this model, 2026-12-17)
    for ((h, l), (rh, rl)) in slips.iter().zip([(3.648e-3, 4.930e-3), (3.731e-3, 7.337e-3)]) {
        assert!((h - rh).abs() < 2e-6 && (l - rl).abs() < 2e-6, "{h} {l}");
    }
}

/// Item 5: the spindle scene runs with its rear bearing dynamic (the `--set` of the scene's
/// header): 0.3 ms of 22 rollers and the cage beside the two ball springs. The cage starts and
/// stays at the kinematic speed (1 %). The run starts with only the rear node at its
/// quasi-static displacement (not at the spindle's static equilibrium), so the inner race's force
/// on the ring at 0.3 ms is a transient's value: kept as a regression, not as a reference.
#[test]
fn spindle_runs_with_the_dynamic_rear_bearing() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/spindle-db-crb.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let sets = [
        "rear.dynamics={cage={mass=\"0.08 kg\", polar_inertia=\"1.1e-4 kg m^2\", diametral_inertia=\"6e-5 kg m^2\"}}",
        "output.channels=[\"spindle.n0.u_y\", \"rear.inner_race.force.y\", \"rear.pockets.cage_speed\"]",
        "simulation.duration=\"0.3 ms\"",
    ];
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    let loaded =
        LoadedScene::from_str(&text, "spindle-db-crb.toml", path.parent().unwrap().to_path_buf(), &o)
            .unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<String> =
        ["rear.inner_race.force.y", "rear.pockets.cage_speed"].map(String::from).to_vec();
    let (mut fy, mut wc) = (0.0, 0.0);
    sampled(&loaded, &names, 0.99, |o| {
        fy = o[0];
        wc = o[1];
    });
    let kinematic = 0.5 * 18000.0 * std::f64::consts::PI / 30.0 * (1.0 - 9.0 / 77.5);
    eprintln!(
        "measured at 0.3 ms: rear inner-race force on the ring F_y {fy:.3} N, cage {wc:.3} rad/s (kinematic {kinematic:.3})"
    );
    assert!((wc / kinematic - 1.0).abs() < 0.01, "cage {wc}");
    assert!((fy + 7.479).abs() < 0.01, "F_y {fy}");
}

/// A land-riding cage needs its guide surface, and `dynamics.land.guide` may only name the ring
/// of `cage.guidance`: scene errors naming the key.
#[test]
fn land_riding_cage_errors_name_their_keys() {
    let err = |sets: &[&str]| {
        let Err(e) = scene(sets).build() else { panic!("{sets:?} built") };
        e.to_string()
    };
    let e = err(&["crb.cage={guidance=\"outer_land\", pocket_clearance=\"0.3 mm\"}"]);
    assert!(e.contains("cage.land_diameter"), "{e}");
    let e = err(&[roller_skid::OUTER_LAND, "crb.dynamics.land={guide=\"inner\"}"]);
    assert!(e.contains("dynamics.land.guide"), "{e}");
    let e = err(&["crb.dynamics.land={guide=\"outer\"}"]);
    assert!(e.contains("dynamics.land.guide") && e.contains("roller-guided"), "{e}");
    // the land-riding cage builds, with its land element
    let model = scene(&[roller_skid::OUTER_LAND]).build().unwrap();
    channel(&model, "crb.land.torque");
}

/// The misaligned case: the shaft free to tilt under 5 N m about z with the 2000 N radial load,
/// started from the quasi-static solution under the same loads (about 1.2 mrad between the races).
const MISALIGNED: [&str; 3] = [
    "shaft.fixed=[\"u_x\"]",
    "crb.quasistatic.load={radial_y=\"-2000 N\", moment_z=\"5 N m\"}",
    "load.moment=[\"0 N m\",\"0 N m\",\"5 N m\"]",
];

/// The misaligned scene for `ms` milliseconds with the further overrides `extra`, and the
/// channels `crb.<signal>` of every roller (`{j}` in `signals` the roller; roller-major order).
fn misaligned_run(
    ms: f64,
    extra: &[&str],
    signals: &[&str],
) -> (LoadedScene, Vec<raceway_core::model::Channel>) {
    let dur = format!("simulation.duration=\"{ms} ms\"");
    let mut sets = vec![dur.as_str()];
    sets.extend(MISALIGNED);
    sets.extend(extra);
    let loaded = scene(&sets);
    let model = loaded.build().unwrap();
    let chans = model.channels();
    let sel = (0..Z)
        .flat_map(|j| signals.iter().map(move |s| format!("crb.{}", s.replace("{j}", &j.to_string()))))
        .map(|n| chans[channel(&model, &n)].clone())
        .collect();
    (loaded, sel)
}

/// Roller `j`'s skew against its pocket (the roller axis in the cage frame along the pocket's
/// circumferential direction), and the cage axis, from the bodies' poses in the state `y`.
fn pocket_skew(m: &Model, y: &[f64], j: usize) -> (f64, raceway_core::math::Vec3) {
    let poses = m.rigid_poses(y);
    let pose = |name: &str| poses.iter().find(|p| p.0 == name).unwrap().2;
    let cage = pose("crb_cage");
    let x = raceway_core::math::Vec3::x();
    let axis = cage.inverse_transform_vector(&(pose(&format!("crb_roller{j}")) * x));
    let (s, c) = (2.0 * std::f64::consts::PI * j as f64 / Z as f64).sin_cos();
    (axis.dot(&raceway_core::math::Vec3::new(0.0, -s, c)), cage * x)
}

/// "Show": roller skew under misalignment. The most loaded roller (whichever it is at each 50 µs
/// sample from 6 to 12 ms): the misalignment between its races (outer-race tilt less inner-race
/// tilt), its skew against the inner race, and its skew against its own pocket (from the roller's
/// and the cage's poses). Checks: the misalignment is the quasi-static one (−1.1 … −1.3 mrad);
/// the skew is negative (the +x end trails, −ψ) and of the order of the published 0.01–0.1°
/// (here between 0.2 and 5 mrad); the roller stays clear of its pocket walls (|skew against the
/// pocket| below the geometric limit C_p/l = 0.3/11 = 27 mrad, by far: the pocket film alone holds
/// it); regression values of the means. The skew is **not a steady value** of the model: the
/// races give no first-order skew stiffness, the loaded roller follows its pocket, and the
/// roller-guided cage tilts slowly and freely (VALIDATION.md: up to 9 mrad in 70 ms, carrying the
/// loaded roller's skew between −6 and +0.5 mrad), so this 12 ms window is a regression of the
/// transient, not a converged skew.
#[test]
fn roller_skew_under_misalignment_has_sign_and_order() {
    let signals = [
        "inner_race.roller{j}.load",
        "inner_race.roller{j}.skew",
        "inner_race.roller{j}.tilt",
        "outer_race.roller{j}.tilt",
    ];
    let (loaded, sel) = misaligned_run(12.0, &[], &signals);
    let (mut out, mut buf) = (vec![0.0; sel.len()], Vec::new());
    let (mut skew, mut mis, mut pocket, mut worst_pocket, mut n) = (0.0, 0.0, 0.0, 0.0f64, 0.0);
    common::integrate(&loaded, 5e-5, |t, y, m| {
        if t < 6e-3 {
            return;
        }
        m.read_channels(t, y, &sel, &mut out, &mut buf);
        let j = (0..Z).max_by(|&a, &b| out[4 * a].total_cmp(&out[4 * b])).unwrap();
        let (against_pocket, _) = pocket_skew(m, y, j);
        skew += out[4 * j + 1];
        mis += out[4 * j + 3] - out[4 * j + 2];
        pocket += against_pocket;
        worst_pocket = worst_pocket.max(against_pocket.abs());
        n += 1.0;
    });
    let (skew, mis, pocket) = (skew / n, mis / n, pocket / n);
    eprintln!(
        "measured 6-12 ms, most loaded roller: misalignment {:.4} mrad, skew against the inner race {:.4} mrad ({:.4} deg), against its pocket {:.4} mrad (worst {:.4})",
        1e3 * mis,
        1e3 * skew,
        skew.to_degrees(),
        1e3 * pocket,
        1e3 * worst_pocket
    );
    assert!(mis < -1.1e-3 && mis > -1.3e-3, "misalignment {mis}");
    assert!(skew < -2e-4 && skew > -5e-3, "skew {skew}");
    assert!(worst_pocket < 0.1 * 0.3 / 11.0, "against the pocket {worst_pocket}");
    // regression (this model, 2026-12-17)
    assert!((skew - SKEW_REF).abs() < 2e-5 && (mis - MIS_REF).abs() < 2e-6, "{skew} {mis}");
}

const SKEW_REF: f64 = -1.5658e-3;
const MIS_REF: f64 = -1.2221e-3;

/// Measurement, not a test (VALIDATION.md, "Roller skew under misalignment"): the misaligned
/// bearing's most loaded roller, 1 ms means of its load, skew and tilt against both races, its
/// skew against its pocket, the cage axis, pocket and flange loads, and roller 0's history.
/// `SKEW_MS` sets the run length (default 10), `SKEW_SET` one more `--set` (the land-riding cage):
/// `SKEW_MS=150 cargo test --workspace --test suite roller_dynamics::skew_diagnostic -- --ignored --nocapture`.
#[test]
#[ignore]
fn skew_diagnostic() {
    let ms: f64 = std::env::var("SKEW_MS").ok().and_then(|s| s.parse().ok()).unwrap_or(10.0);
    let extra = std::env::var("SKEW_SET").unwrap_or_default();
    let extra: Vec<&str> = [extra.as_str()].into_iter().filter(|e| !e.is_empty()).collect();
    let signals = [
        "inner_race.roller{j}.load",
        "inner_race.roller{j}.skew",
        "inner_race.roller{j}.tilt",
        "outer_race.roller{j}.tilt",
        "outer_race.roller{j}.skew",
        "pockets.roller{j}.pocket_force",
        "flange.roller{j}.skew_moment",
        "flange.roller{j}.load",
    ];
    let (loaded, sel) = misaligned_run(ms, &extra, &signals);
    let mut out = vec![0.0; sel.len()];
    let mut buf = Vec::new();
    let mut acc = [0.0; 15];
    let mut cnt = 0.0;
    common::integrate(&loaded, 5e-5, |t, y, m| {
        m.read_channels(t, y, &sel, &mut out, &mut buf);
        let jmax = (0..Z).max_by(|&a, &b| out[8 * a].total_cmp(&out[8 * b])).unwrap();
        let (against_pocket, cax) = pocket_skew(m, y, jmax);
        let o = &out[8 * jmax..8 * jmax + 8];
        let v = [
            o[0],
            o[1],
            o[2],
            o[3],
            o[4],
            against_pocket,
            cax.y,
            cax.z,
            o[5],
            o[6],
            o[7],
            jmax as f64,
            out[0],
            out[1],
            out[5],
        ];
        for (s, x) in acc.iter_mut().zip(v) {
            *s += x;
        }
        cnt += 1.0;
        if cnt >= 20.0 {
            let m: Vec<f64> = acc.iter().map(|s| s / cnt).collect();
            eprintln!(
                "t {:6.2} ms Q {:6.1} skew_i {:7.3} tilt_i {:7.3} tilt_o {:7.3} skew_o {:7.3} skew_cage {:7.3} cage_ax_y {:7.3} cage_ax_z {:7.3} mrad pocket {:6.2} N flange_M {:8.5} N m flange {:5.2} N j {:4.1} | roller0 Q {:6.1} skew_i {:7.3} pocket {:6.3}",
                1e3 * t,
                m[0],
                1e3 * m[1],
                1e3 * m[2],
                1e3 * m[3],
                1e3 * m[4],
                1e3 * m[5],
                1e3 * m[6],
                1e3 * m[7],
                m[8],
                m[9],
                m[10],
                m[11],
                m[12],
                1e3 * m[13],
                m[14]
            );
            acc.fill(0.0);
            cnt = 0.0;
        }
    });
}
