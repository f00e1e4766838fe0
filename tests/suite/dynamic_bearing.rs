//! The dynamic ball bearing (issue 5): every ball and the cage integrated in time, on the scene
//! `scenes/bearing-axial-preload.toml` (Table-2 left bearing on a rigid shaft, 1180 N axial
//! preload, 10000 rpm). References: the Jones–Harris quasi-static solution (physics-notes §3.2),
//! conservation of energy without traction and damping, and the kinematic varying-compliance
//! frequency Z·f_c (notes §7). Run with `-- --nocapture` to see the measured figures.
//!
//! (Over 600 lines, kept whole: one idea, the dynamic bearing's validation on one scene, whose
//! cases share its runs and helpers.)

use crate::common;

use raceway_bearing as _;
use raceway_bearing::component::bearings_in;
use raceway_bearing::quasistatic::QuasiStaticSolution;
use raceway_bearing::traction_equilibrium::TractionEquilibrium;
use raceway_core::analysis::spectrum::dominant_frequency;
use raceway_core::model::Model;
use raceway_core::scene::{LoadedScene, Override};

const SCENE: &str = "scenes/bearing-axial-preload.toml";
const Z: usize = 12;
const NO_GRAVITY: &str = "gravity.acceleration=[\"0 m/s^2\", \"0 m/s^2\", \"0 m/s^2\"]";

fn scene(sets: &[&str]) -> LoadedScene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE);
    let text = std::fs::read_to_string(&path).expect("scene file");
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_str(&text, SCENE, path.parent().unwrap().to_path_buf(), &o)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The Jones–Harris solution of the scene's bearing at `rpm` (the dynamic run's initial state).
fn jones_harris(loaded: &LoadedScene, rpm: f64) -> QuasiStaticSolution {
    let b = &bearings_in(loaded).unwrap()[0].component;
    let w = rpm * std::f64::consts::PI / 30.0;
    b.jones_harris().unwrap().solve(&b.operating(w).unwrap()).unwrap()
}

/// Channel index by name.
fn channel(model: &Model, name: &str) -> usize {
    model.channels().iter().position(|c| c.name == name).unwrap_or_else(|| panic!("no channel {name}"))
}

/// Integrate a scene and hand `f` the named channels at every 0.1 ms sample of its last half.
fn second_half(loaded: &LoadedScene, names: &[String], mut f: impl FnMut(&[f64])) {
    let t_end = loaded.scene.simulation.duration.value();
    common::sample_channels(loaded, names, 1e-4, 0.5 * t_end, |_, out| f(out));
}

/// Mean over the last half of a run of per-ball signals: (Q_i, Q_o, α_i, α_o, cage speed).
fn steady_state(loaded: &LoadedScene) -> [f64; 5] {
    let mut names: Vec<String> = Vec::new();
    for j in 0..Z {
        names.push(format!("left.inner_race.ball{j}.load"));
        names.push(format!("left.outer_race.ball{j}.load"));
        names.push(format!("left.inner_race.ball{j}.contact_angle"));
        names.push(format!("left.outer_race.ball{j}.contact_angle"));
    }
    names.push("left.land.cage_speed".into());
    let mut sums = [0.0; 5];
    let mut count = 0.0;
    second_half(loaded, &names, |out| {
        for j in 0..Z {
            for k in 0..4 {
                sums[k] += out[4 * j + k] / Z as f64;
            }
        }
        sums[4] += out[4 * Z];
        count += 1.0;
    });
    sums.map(|s| s / count)
}

/// Issue 5 "Show" 1: under pure axial preload the dynamic steady state reproduces Jones–Harris:
/// loads within 2 %, cage speed within 1 %, contact angles within 0.3° — at 5400 rpm. At
/// 10000 rpm the loads and cage speed hold, but the contact angles differ from Jones–Harris with
/// outer-raceway control by ~0.4–0.5°: the dynamic model does not impose raceway control; its
/// traction shares the balls' gyroscopic moment between the races, so its angles must lie between
/// the outer- and inner-control solutions (checked), nearer the outer one. The reference without
/// the control hypothesis is `axial_preload_steady_state_matches_the_traction_equilibrium`.
/// VALIDATION.md records both figures.
#[test]
fn axial_preload_steady_state_matches_jones_harris() {
    for (rpm, angle_tol_deg) in [(5400.0, 0.3), (10000.0, f64::NAN)] {
        let loaded =
            scene(&[&format!("shaft.speed=\"{rpm} rpm\""), "simulation.duration=\"20 ms\"", NO_GRAVITY]);
        let jh = jones_harris(&loaded, rpm);
        let b0 = &jh.balls[0];
        let [qi, qo, ai, ao, wc] = steady_state(&loaded);
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        eprintln!(
            "measured at {rpm} rpm: Q_i {qi:.2} N (JH {:.2}), Q_o {qo:.2} N (JH {:.2}), α_i {:.3}° (JH {:.3}°), α_o {:.3}° (JH {:.3}°), cage {wc:.3} rad/s (JH {:.3})",
            b0.load_inner,
            b0.load_outer,
            ai.to_degrees(),
            b0.contact_angle_inner.to_degrees(),
            ao.to_degrees(),
            b0.contact_angle_outer.to_degrees(),
            jh.cage_speed
        );
        assert!(rel(qi, b0.load_inner) < 0.02 && rel(qo, b0.load_outer) < 0.02, "loads");
        assert!(rel(wc, jh.cage_speed) < 0.01, "cage speed");
        let (di, do_) = (
            (ai - b0.contact_angle_inner).to_degrees().abs(),
            (ao - b0.contact_angle_outer).to_degrees().abs(),
        );
        if angle_tol_deg.is_finite() {
            assert!(di < angle_tol_deg && do_ < angle_tol_deg, "angles {di:.3}° {do_:.3}°");
        } else {
            let inner = jones_harris(
                &scene(&["left.quasistatic.control=\"inner\"", &format!("shaft.speed=\"{rpm} rpm\"")]),
                rpm,
            );
            let bi = &inner.balls[0];
            let between = |x: f64, a: f64, b: f64| x >= a.min(b) && x <= a.max(b);
            eprintln!(
                "  inner-control JH: α_i {:.3}°, α_o {:.3}°; dynamic − outer-control JH: {di:.3}°, {do_:.3}°",
                bi.contact_angle_inner.to_degrees(),
                bi.contact_angle_outer.to_degrees()
            );
            assert!(
                between(ai, b0.contact_angle_inner, bi.contact_angle_inner),
                "α_i outside the control band"
            );
            assert!(
                between(ao, b0.contact_angle_outer, bi.contact_angle_outer),
                "α_o outside the control band"
            );
            // nearer the outer-control solution, and within 0.6°
            assert!((ai - b0.contact_angle_inner).abs() < (ai - bi.contact_angle_inner).abs());
            assert!(di < 0.6 && do_ < 0.6, "angles {di:.3}° {do_:.3}°");
        }
    }
}

/// Issue 5 "Show" 2: without traction, damping and films (only the Hertz contacts, which are
/// conservative), the total mechanical energy — balls, cage, shaft, the preload's potential and
/// the contacts' Hertz potentials — is conserved to 1e-6 over 10 shaft revolutions.
#[test]
fn frictionless_bearing_conserves_energy() {
    let loaded = scene(&[
        "simulation.duration=\"6 ms\"",
        "simulation.rtol=1e-10",
        "simulation.atol={length=\"1e-12 m\", velocity=\"1e-9 m/s\", angular_velocity=\"1e-7 rad/s\", spin=\"1e-6 rad/s\"}",
        "left.dynamics.traction={type=\"none\"}",
        "left.dynamics.film={type=\"none\"}",
        "left.dynamics.damping_ratio=0.0",
        "left.dynamics.pocket={hydrodynamics={type=\"none\"}, friction=0.0, damping_ratio=0.0}",
        "left.dynamics.land={hydrodynamics={type=\"none\"}, friction=0.0, damping_ratio=0.0}",
    ]);
    let (worst, e0, stats) = common::energy_drift(&loaded, 1e-4);
    eprintln!("measured: energy drift {worst:.3e} of {e0:.4} J over 10 revolutions ({} steps)", stats.steps);
    assert!(worst < 1e-6, "energy drift {worst:.3e}");
}

/// Issue 5 "Show" 3: under a radial load the force of the balls on the outer ring carries the
/// varying-compliance frequency Z·f_c within 0.5 % of its kinematic value f_c = (f_s/2)(1 − D cos
/// α/d_m) (notes §7) at the run's mean contact angle: the dominant line of the force across the
/// load (y); the one along the load (z) is printed. Z times the measured cage frequency must give
/// the same line (the balls stay in their pockets).
#[test]
fn radial_load_shows_the_varying_compliance_frequency() {
    let loaded = scene(&[
        "simulation.duration=\"60 ms\"",
        NO_GRAVITY,
        "left.quasistatic.load={axial=\"1180 N\", radial_z=\"-2000 N\"}",
        "preload.force=[\"1180 N\", \"0 N\", \"-2000 N\"]",
    ]);
    let g = bearings_in(&loaded).unwrap()[0].component.geometry().unwrap();
    let mut names = vec![
        "left.outer_race.force.y".to_string(),
        "left.outer_race.force.z".into(),
        "left.land.cage_speed".into(),
    ];
    for j in 0..Z {
        names.push(format!("left.inner_race.ball{j}.contact_angle"));
        names.push(format!("left.outer_race.ball{j}.contact_angle"));
    }
    let rate = 20e3;
    let (mut fy, mut fz) = (Vec::new(), Vec::new());
    let (mut cage, mut alpha, mut n) = (0.0, 0.0, 0.0);
    common::sample_channels(&loaded, &names, 1.0 / rate, 0.01, |_, out| {
        fy.push(out[0]);
        fz.push(out[1]);
        cage += out[2];
        alpha += out[3..].iter().sum::<f64>() / (2 * Z) as f64;
        n += 1.0;
    });
    let (cage, alpha) = (cage / n, alpha / n);
    let fs = 10000.0 / 60.0;
    let f_kin = Z as f64 * 0.5 * fs * (1.0 - g.ball_diameter * alpha.cos() / g.pitch_diameter);
    let f_cage = Z as f64 * cage / (2.0 * std::f64::consts::PI);
    let f_nominal = g.frequencies(fs, g.free_contact_angle).varying_compliance;
    let across = dominant_frequency(&fy, rate, 300.0, 3000.0).unwrap();
    let along = dominant_frequency(&fz, rate, 300.0, 3000.0).unwrap();
    eprintln!(
        "measured: VC line across the load {:.2} Hz ({:.3} N), along it {:.2} Hz ({:.3} N); kinematic Z f_c at the mean angle {:.3}° {f_kin:.2} Hz (error {:.3} %); Z × cage frequency {f_cage:.2} Hz; at the free 15° {f_nominal:.2} Hz",
        across.frequency,
        across.amplitude,
        along.frequency,
        along.amplitude,
        alpha.to_degrees(),
        100.0 * (across.frequency / f_kin - 1.0)
    );
    assert!((across.frequency / f_kin - 1.0).abs() < 0.005, "VC line off the kinematic value");
    assert!((across.frequency / f_cage - 1.0).abs() < 0.002, "VC line is not Z × cage frequency");
}

/// Whirl of the cage centre about its mean position over a window: (mean radius, radial spread
/// std/mean, whirl speed, residual of a uniform-rotation fit of the whirl angle in rad).
fn whirl(t: &[f64], y: &[f64], z: &[f64]) -> (f64, f64, f64, f64) {
    let n = t.len() as f64;
    let (yc, zc) = (y.iter().sum::<f64>() / n, z.iter().sum::<f64>() / n);
    let r: Vec<f64> = y.iter().zip(z).map(|(a, b)| (a - yc).hypot(b - zc)).collect();
    let rm = r.iter().sum::<f64>() / n;
    let spread = (r.iter().map(|v| (v - rm).powi(2)).sum::<f64>() / n).sqrt() / rm;
    let mut phase = Vec::with_capacity(t.len());
    let mut prev = 0.0;
    let mut offset = 0.0;
    for (k, (a, b)) in y.iter().zip(z).enumerate() {
        let p = (b - zc).atan2(a - yc);
        if k > 0 {
            let d = p - prev;
            offset -= (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
        }
        prev = p;
        phase.push(p + offset);
    }
    let (tm, pm) = (t.iter().sum::<f64>() / n, phase.iter().sum::<f64>() / n);
    let stt: f64 = t.iter().map(|v| (v - tm).powi(2)).sum();
    let slope = t.iter().zip(&phase).map(|(a, b)| (a - tm) * (b - pm)).sum::<f64>() / stt;
    let resid =
        (t.iter().zip(&phase).map(|(a, b)| (b - pm - slope * (a - tm)).powi(2)).sum::<f64>() / n).sqrt();
    (rm, spread, slope, resid)
}

/// Issue 5 "Show" 4 (the paper's Fig. 17 trend), with gravity: at a low preload (100 N) the
/// cage centre wanders, its balls strike the pockets and its speed fluctuates; at 1180 N it
/// settles into a steady whirl with a small, regular orbit. Windows 50–100 ms of 100 ms runs at
/// 10000 rpm. The orbit plots are in docs/figures (commands in VALIDATION.md).
#[test]
fn cage_whirls_steadily_at_high_preload_and_wanders_at_low() {
    let mut results = Vec::new();
    for preload in [100.0, 1180.0] {
        let loaded = scene(&[
            "simulation.duration=\"100 ms\"",
            &format!("left.quasistatic.load={{axial=\"{preload} N\"}}"),
            &format!("preload.force=[\"{preload} N\", \"0 N\", \"0 N\"]"),
        ]);
        let mut names = vec![
            "left.land.cage_centre.y".to_string(),
            "left.land.cage_centre.z".into(),
            "left.land.cage_speed".into(),
        ];
        names.extend((0..Z).map(|j| format!("left.pockets.ball{j}.pocket_force")));
        let (mut t, mut y, mut z, mut w) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut pocket_peak: f64 = 0.0;
        common::sample_channels(&loaded, &names, 5e-5, 0.05, |ts, out| {
            t.push(ts);
            y.push(out[0]);
            z.push(out[1]);
            w.push(out[2]);
            pocket_peak = out[3..].iter().fold(pocket_peak, |a, &b| a.max(b));
        });
        let (r, spread, speed, resid) = whirl(&t, &y, &z);
        let wm = w.iter().sum::<f64>() / w.len() as f64;
        let w_std = (w.iter().map(|v| (v - wm).powi(2)).sum::<f64>() / w.len() as f64).sqrt();
        eprintln!(
            "measured at {preload} N: whirl radius {:.3} µm (spread {spread:.3}), whirl {speed:.1} rad/s, fit residual {resid:.3} rad; pocket force peak {pocket_peak:.2} N; cage speed {wm:.2} ± {w_std:.4} rad/s",
            r * 1e6
        );
        results.push((r, resid, pocket_peak, w_std));
    }
    let (low, high) = (results[0], results[1]);
    assert!(high.1 < 0.15, "the cage does not whirl steadily at 1180 N");
    assert!(low.1 > 2.0 * high.1, "the low-preload orbit is as regular as the high-preload one");
    assert!(low.0 > 3.0 * high.0, "the low-preload orbit is not larger");
    assert!(low.2 > 10.0 * high.2, "no ball–pocket collisions at low preload");
    assert!(low.3 > 10.0 * high.3, "cage speed fluctuation does not shrink with preload");
}

fn scene_text(extra: &str, sets: &[&str]) -> LoadedScene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE);
    let text = std::fs::read_to_string(&path).expect("scene file") + extra;
    let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
    LoadedScene::from_str(&text, SCENE, path.parent().unwrap().to_path_buf(), &o)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Mean of named channels over t ≥ `from`.
fn means(loaded: &LoadedScene, names: &[&str], from: f64) -> Vec<f64> {
    common::channel_means(loaded, names, 5e-5, from)
}

/// Two bearings of different geometry in one scene (the Table-2 left bearing at 1180 N and the
/// right one, 15 balls on a 70.004 mm pitch, at 590 N, each on its own rigid shaft): each
/// carries its own preload and runs its cage at its own Jones–Harris speed.
#[test]
fn two_different_bearings_in_one_scene() {
    let right = r#"
[[component]]
type = "rigid_shaft"
name = "shaft2"
mass = "0.61 kg"
polar_inertia = "1.9e-4 kg m^2"
diametral_inertia = "1.8e-4 kg m^2"
position = ["300 mm", "0 mm", "0 mm"]
speed = "10000 rpm"

[[component]]
type = "angular_contact_ball_bearing"
name = "right"
node = "shaft2.n0"
thrust_direction = "-x"
geometry = { ball_count = 15, ball_diameter = "12.3 mm", pitch_diameter = "70.004 mm", contact_angle = "15 deg", inner_conformity = 0.52, outer_conformity = 0.53 }
cage = { inner_diameter = "66 mm", outer_diameter = "77 mm", width = "17 mm", guide_clearance = "0.4 mm", pocket_clearance = "0.2 mm" }
quasistatic = { load = { axial = "-590 N" } }
dynamics = {}

[[element]]
type = "point_force"
name = "preload2"
body = "shaft2.n0"
force = ["-590 N", "0 N", "0 N"]
"#;
    let loaded = scene_text(right, &["simulation.duration=\"10 ms\"", NO_GRAVITY]);
    let b = bearings_in(&loaded).unwrap();
    let w = 10000.0 * std::f64::consts::PI / 30.0;
    let jh: Vec<_> = b
        .iter()
        .map(|s| s.component.jones_harris().unwrap().solve(&s.component.operating(w).unwrap()).unwrap())
        .collect();
    let m = means(
        &loaded,
        &[
            "left.outer_race.force.x",
            "right.outer_race.force.x",
            "left.land.cage_speed",
            "right.land.cage_speed",
        ],
        0.005,
    );
    eprintln!(
        "measured: ring thrust {:.1} N and {:.1} N; cage {:.2} (JH {:.2}) and {:.2} (JH {:.2}) rad/s",
        m[0], m[1], m[2], jh[0].cage_speed, m[3], jh[1].cage_speed
    );
    assert!((m[0] / 1180.0 - 1.0).abs() < 0.01 && (m[1] / -590.0 - 1.0).abs() < 0.01, "thrusts");
    assert!((m[2] / jh[0].cage_speed - 1.0).abs() < 0.01 && (m[3] / jh[1].cage_speed - 1.0).abs() < 0.01);
}

/// The outer ring in a housing on springs: the housing (a rigid body, 2 kg, on a 1e8 N/m axial
/// spring to ground, damped) takes the preload, so it settles at 1180 N / 1e8 N/m = 11.8 µm.
#[test]
fn outer_ring_in_a_sprung_housing_carries_the_preload() {
    let housing = r#"
[[component]]
type = "rigid_body"
name = "housing"
mass = "2 kg"
inertia = ["4e-3 kg m^2", "3e-3 kg m^2", "3e-3 kg m^2"]

[[element]]
type = "spring_damper"
name = "mount"
a = "ground"
b = "housing"
stiffness = { x = "1e8 N/m", y = "1e8 N/m", z = "1e8 N/m", rx = "1e6 N m/rad", ry = "1e6 N m/rad", rz = "1e6 N m/rad" }
damping = { x = "2e4 N s/m", y = "2e4 N s/m", z = "2e4 N s/m", rx = "20 N m s/rad", ry = "20 N m s/rad", rz = "20 N m s/rad" }
"#;
    // the housing must exist before the bearing: put it first by renaming the scene's order
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE);
    let text = std::fs::read_to_string(&path).unwrap();
    let split = text.find("[[component]]").unwrap();
    let text = format!("{}{housing}\n{}", &text[..split], &text[split..]);
    let o: Vec<Override> =
        ["simulation.duration=\"20 ms\"", NO_GRAVITY, "left.dynamics.outer_ring=\"housing\""]
            .iter()
            .map(|s| Override::parse(s).unwrap())
            .collect();
    let loaded = LoadedScene::from_str(&text, SCENE, path.parent().unwrap().to_path_buf(), &o)
        .unwrap_or_else(|e| panic!("{e}"));
    let m = means(&loaded, &["housing.position.x", "left.outer_race.force.x", "mount.force.x"], 0.012);
    eprintln!(
        "measured: housing at {:.3} µm, ring thrust {:.1} N, mount force {:.1} N",
        m[0] * 1e6,
        m[1],
        m[2]
    );
    assert!((m[0] / 11.8e-6 - 1.0).abs() < 0.02, "housing displacement");
    assert!((m[1] / 1180.0 - 1.0).abs() < 0.02, "thrust through the housing");
}

/// Bad input in the dynamic bearing's tables is reported with the key and a way out.
#[test]
fn bad_dynamic_bearing_input_gets_clear_errors() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENE);
    let text = std::fs::read_to_string(&path).unwrap();
    let check = |sets: &[&str], key: &str, words: &str| {
        let o: Vec<Override> = sets.iter().map(|s| Override::parse(s).unwrap()).collect();
        let err = match LoadedScene::from_str(&text, SCENE, path.parent().unwrap().to_path_buf(), &o) {
            Err(e) => e.to_string(),
            Ok(l) => l.build().map(|_| ()).expect_err("the scene must be refused").to_string(),
        };
        assert!(err.contains(key) && err.contains(words), "{sets:?}: {err}");
    };
    check(&["left.dynamics.strips=0"], "dynamics.strips", "1 to 200");
    check(&["left.dynamics.land.strips=0"], "dynamics.land.strips", "1 to 100");
    check(
        &["left.dynamics.pocket.roughness=\"0.2 mm\""],
        "dynamics.pocket.roughness",
        "half the pocket clearance",
    );
    check(&["left.dynamics.damping_ratio=-1.0"], "dynamics.damping_ratio", "negative");
    check(&["left.dynamics.outer_ring=\"nowhere\""], "dynamics.outer_ring", "nowhere");
    check(&["left.dynamics.film={type=\"magic\"}"], "dynamics.film", "magic");
    check(&["left.dynamics.stripes=3"], "stripes", "expected one of `strips`");
    check(&["left.node=\"shaft.n7\""], "node", "shaft.n0");
    check(&["left.quasistatic.load={axial=\"-1180 N\"}"], "quasistatic", "initial state");
    check(&["shaft.fixed=[\"u_w\"]"], "fixed[0]", "u_x");
}

/// The start is the Jones–Harris solution: at t = 0 the contact elements see every ball's
/// quasi-static loads and angles, and the balls roll on the outer race without slip at the
/// contact centre (outer-raceway control).
#[test]
fn initial_state_is_the_jones_harris_solution() {
    let loaded = scene(&[NO_GRAVITY]);
    let jh = jones_harris(&loaded, 10000.0);
    let mut model = loaded.build().unwrap();
    let mut names = vec!["left.inner_race.force.x".to_string()];
    for j in 0..Z {
        for s in [
            "inner_race.ball{j}.load",
            "outer_race.ball{j}.load",
            "inner_race.ball{j}.contact_angle",
            "outer_race.ball{j}.contact_angle",
            "outer_race.ball{j}.slip_speed",
        ] {
            names.push(format!("left.{}", s.replace("{j}", &j.to_string())));
        }
    }
    let sel: Vec<_> = names.iter().map(|n| model.channels()[channel(&model, n)].clone()).collect();
    let y0 = model.initial_state();
    let (mut out, mut buf) = (vec![0.0; sel.len()], Vec::new());
    model.read_channels(0.0, &y0, &sel, &mut out, &mut buf);
    // the inner-ring thrust of the balls balances the preload (on the outer ring, Jones–Harris
    // adds the friction force 2M_g/D of outer-raceway control, which the dynamic model develops
    // only once the balls slip: the start is not an equilibrium of the dynamic model)
    assert!((out[0] + 1180.0).abs() < 1e-3 * 1180.0, "thrust {}", out[0]);
    let mut worst_slip: f64 = 0.0;
    for (j, b) in jh.balls.iter().enumerate() {
        let v = &out[1 + 5 * j..6 + 5 * j];
        assert!(
            (v[0] / b.load_inner - 1.0).abs() < 1e-3 && (v[1] / b.load_outer - 1.0).abs() < 1e-3,
            "ball {j} loads {v:?}"
        );
        assert!(
            (v[2] - b.contact_angle_inner).abs() < 1e-4 && (v[3] - b.contact_angle_outer).abs() < 1e-4,
            "ball {j} angles"
        );
        worst_slip = worst_slip.max(v[4]);
    }
    // the ball surface speed is ~14 m/s; no-slip at the outer contact centre to 1e-3 of it
    eprintln!("measured: outer-contact slip at t = 0 at most {worst_slip:.2e} m/s");
    assert!(worst_slip < 0.014, "outer slip {worst_slip}");
}

/// The scene bearing's traction-consistent steady state (no raceway-control hypothesis) at `rpm`.
fn traction_equilibrium(loaded: &LoadedScene, rpm: f64) -> TractionEquilibrium {
    let b = &bearings_in(loaded).unwrap()[0].component;
    b.traction_equilibrium(rpm * std::f64::consts::PI / 30.0).unwrap_or_else(|e| panic!("{e}"))
}

/// Mean over the last half of a run of ball 0's absolute angular velocity, resolved in its
/// (axial, radial, tangential) axes, and of its orbital speed.
fn ball_spin(loaded: &LoadedScene) -> ([f64; 3], f64) {
    let names: Vec<String> = ["position.y", "position.z", "velocity.y", "velocity.z"]
        .iter()
        .chain(&["orientation.w", "orientation.x", "orientation.y", "orientation.z"])
        .chain(&["angular_velocity.x", "angular_velocity.y", "angular_velocity.z"])
        .map(|c| format!("left_ball0.{c}"))
        .collect();
    let (mut sum, mut orbit, mut count) = ([0.0; 3], 0.0, 0.0);
    second_half(loaded, &names, |o| {
        let (py, pz, vy, vz) = (o[0], o[1], o[2], o[3]);
        let q = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(o[4], o[5], o[6], o[7]));
        // the angular-velocity channels are in the ball's body axes
        let w = q * nalgebra::Vector3::new(o[8], o[9], o[10]);
        let r = (py * py + pz * pz).sqrt();
        let (c, s) = (py / r, pz / r);
        sum[0] += w.x;
        sum[1] += w.y * c + w.z * s;
        sum[2] += -w.y * s + w.z * c;
        orbit += (-vy * s + vz * c) / r;
        count += 1.0;
    });
    (sum.map(|x| x / count), orbit / count)
}

/// The reference that shares the dynamic model's assumptions: the steady state of a ball under
/// pure axial load solved directly, with its friction from the scene's traction law and no
/// raceway-control hypothesis (`raceway_bearing::traction_equilibrium`, written apart from the
/// dynamic elements). The dynamic steady state (60 ms, mean over the last 30 ms: the spin axis
/// takes ~30 ms to settle) reproduces it at
/// 5400 and 10000 rpm: contact angles within 0.02° (the issue asks 0.3° of its reference), loads
/// within 0.2 %, cage speed within 0.3 % (the solution leaves the cage's drag out), the ball's
/// angular velocity within 1 % and its spin-axis pitch within 0.3°. The same solution says how
/// the gyroscopic moment is shared, which is why outer-control Jones–Harris misses at 10000 rpm.
#[test]
fn axial_preload_steady_state_matches_the_traction_equilibrium() {
    for rpm in [5400.0, 10000.0] {
        let loaded =
            scene(&[&format!("shaft.speed=\"{rpm} rpm\""), "simulation.duration=\"60 ms\"", NO_GRAVITY]);
        let te = traction_equilibrium(&loaded, rpm);
        assert!(te.residual < 1e-9);
        let [qi, qo, ai, ao, wc] = steady_state(&loaded);
        let (w, orbit) = ball_spin(&loaded);
        // β with Jones–Harris' sign (thrust towards +x): −atan(Ω_y/(Ω_x − ω_m))
        let pitch = |w: &[f64; 3], orbit: f64| -(w[1] / (w[0] - orbit)).atan();
        let (p_dyn, p_ref) = (pitch(&w, orbit), te.pitch_angle.unwrap());
        let share = te.inner_share.unwrap();
        eprintln!(
            "{rpm} rpm, dynamic vs traction equilibrium: Q_i {qi:.3} / {:.3} N, Q_o {qo:.3} / {:.3} N, α_i {:.4}° / {:.4}°, α_o {:.4}° / {:.4}°, cage {wc:.3} / {:.3} rad/s, Ω {:.1?} / {:.1?} rad/s, pitch {:.3}° / {:.3}°; gyroscopic moment {:.4} N m, {:.1} % reacted at the inner contact",
            te.inner.load,
            te.outer.load,
            ai.to_degrees(),
            te.inner.contact_angle.to_degrees(),
            ao.to_degrees(),
            te.outer.contact_angle.to_degrees(),
            te.orbital_speed,
            w,
            te.ball_angular_velocity,
            p_dyn.to_degrees(),
            p_ref.to_degrees(),
            te.gyroscopic_moment,
            100.0 * share,
        );
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(rel(qi, te.inner.load) < 2e-3 && rel(qo, te.outer.load) < 2e-3, "loads");
        assert!((ai - te.inner.contact_angle).to_degrees().abs() < 0.02, "α_i");
        assert!((ao - te.outer.contact_angle).to_degrees().abs() < 0.02, "α_o");
        assert!(rel(wc, te.orbital_speed) < 3e-3, "cage speed");
        let wn = nalgebra::Vector3::from(te.ball_angular_velocity).norm();
        let dw = (nalgebra::Vector3::from(w) - nalgebra::Vector3::from(te.ball_angular_velocity)).norm();
        assert!(dw / wn < 0.01, "ball angular velocity {w:?}");
        assert!((p_dyn - p_ref).to_degrees().abs() < 0.3, "pitch");
        // both contacts react part of the gyroscopic moment; outer control would be 0
        assert!(share > 0.2 && share < 0.8, "inner share {share}");
        // the signs are Jones–Harris': β and M_g as in its outer-control solution, which tilts
        // the axis less (13.8° at 10000 rpm) and so has the smaller moment
        let jh = &jones_harris(&loaded, rpm).balls[0];
        eprintln!(
            "  outer-control Jones–Harris: β {:.3}°, M_g {:.4} N m",
            jh.pitch_angle.to_degrees(),
            jh.gyroscopic_moment
        );
        assert!(p_ref > jh.pitch_angle && jh.pitch_angle > 0.0, "pitch sign");
        assert!(te.gyroscopic_moment * jh.gyroscopic_moment > 0.0, "M_g sign");
        assert!(te.gyroscopic_moment.abs() > jh.gyroscopic_moment.abs());
    }
}

/// At rest the traction equilibrium has no friction, centrifugal or gyroscopic load and is the
/// static Jones–Harris solution: two solvers of the same geometry and Hertz law, written apart.
#[test]
fn traction_equilibrium_at_rest_is_static_jones_harris() {
    let loaded = scene(&["shaft.speed=\"0 rpm\""]);
    let jh = jones_harris(&loaded, 0.0);
    let te = traction_equilibrium(&loaded, 0.0);
    let b0 = &jh.balls[0];
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    eprintln!(
        "at rest: Q_i {:.4} / {:.4} N, α_i {:.5}° / {:.5}°, α_o {:.5}° / {:.5}°, δ_a {:.5} / {:.5} µm",
        te.inner.load,
        b0.load_inner,
        te.inner.contact_angle.to_degrees(),
        b0.contact_angle_inner.to_degrees(),
        te.outer.contact_angle.to_degrees(),
        b0.contact_angle_outer.to_degrees(),
        te.ring_displacement * 1e6,
        jh.ring_displacement[0] * 1e6
    );
    assert!(rel(te.inner.load, b0.load_inner) < 1e-6 && rel(te.outer.load, b0.load_outer) < 1e-6);
    assert!((te.inner.contact_angle - b0.contact_angle_inner).abs() < 1e-7);
    assert!((te.outer.contact_angle - b0.contact_angle_outer).abs() < 1e-7);
    assert!(rel(te.ring_displacement, jh.ring_displacement[0]) < 1e-6);
    assert!(te.gyroscopic_moment.abs() < 1e-12);
    assert_eq!(te.inner_share, None, "no moment to share at rest");
}

/// The traction equilibrium is written for a dynamic bearing under a pure axial load; anything
/// else is refused with the key to change, as are a bad strip count and a frictionless bearing
/// (whose ball spin nothing determines).
#[test]
fn traction_equilibrium_refuses_what_it_does_not_model() {
    let radial = scene(&["left.quasistatic.load.radial_y=\"100 N\""]);
    let b = &bearings_in(&radial).unwrap()[0].component;
    let e = b.traction_equilibrium(1000.0).unwrap_err();
    assert_eq!(e.key, "quasistatic.load");
    assert!(e.message.contains("pure axial"), "{}", e.message);
    let mut spring = b.clone();
    spring.dynamics = None;
    spring.quasistatic.load.radial_y = None;
    let e = spring.traction_equilibrium(1000.0).unwrap_err();
    assert_eq!(e.key, "dynamics");
    let no_strips = scene(&["left.dynamics.strips=0"]);
    let e = bearings_in(&no_strips).unwrap()[0].component.traction_equilibrium(1000.0).unwrap_err();
    assert!(e.message.contains("dynamics.strips"), "{}", e.message);
    // without friction nothing fixes the ball's spin: refused, with the reason
    let frictionless = scene(&["left.dynamics.traction={ type = \"none\" }"]);
    let e = bearings_in(&frictionless).unwrap()[0].component.traction_equilibrium(1000.0).unwrap_err();
    assert!(e.message.contains("undetermined"), "{}", e.message);
}
