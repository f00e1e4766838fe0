//! Real layouts (issue 15): rigid housings and sliding sleeves in the static and linearised
//! analyses and the static-equilibrium start, spring preloads (a preloaded `spring_damper`, a
//! bearing's `preload_kind = "spring"`), and the spindle scene.

use crate::common;

use raceway_bearing as _;

use raceway_core::analysis::{Whirl, modal, static_deflection};
use std::f64::consts::PI;

const G: f64 = 9.80665;

/// A short stiff shaft on two housings: node → housing by k1, housing → ground by k2 (z and x
/// at n0; z at n2), each housing of mass `mh`.
fn housings(k1: f64, k2: f64, mh: f64) -> String {
    format!(
        r#"
[simulation]
duration = "0.01 s"

[[component]]
type = "shaft"
name = "rotor"
material = "steel"
segments = [{{ length = "200 mm", outer_diameter = "60 mm", elements = 2 }}]

[[component]]
type = "rigid_body"
name = "left_housing"
mass = "{mh} kg"
inertia = ["1e-3 kg m^2", "1e-3 kg m^2", "1e-3 kg m^2"]

[[component]]
type = "rigid_body"
name = "right_housing"
mass = "{mh} kg"
inertia = ["1e-3 kg m^2", "1e-3 kg m^2", "1e-3 kg m^2"]
position = ["200 mm", "0 mm", "0 mm"]

[[element]]
type = "spring_damper"
a = "left_housing"
b = "rotor.n0"
stiffness = {{ x = "{k1} N/m", y = "{k1} N/m", z = "{k1} N/m" }}

[[element]]
type = "spring_damper"
a = "right_housing"
b = "rotor.n2"
stiffness = {{ y = "{k1} N/m", z = "{k1} N/m" }}

[[element]]
type = "spring_damper"
a = "ground"
b = "left_housing"
stiffness = {{ x = "{k2} N/m", y = "{k2} N/m", z = "{k2} N/m", rx = "1e4 N m/rad", ry = "1e4 N m/rad", rz = "1e4 N m/rad" }}

[[element]]
type = "spring_damper"
a = "ground"
b = "right_housing"
stiffness = {{ x = "{k2} N/m", y = "{k2} N/m", z = "{k2} N/m", rx = "1e4 N m/rad", ry = "1e4 N m/rad", rz = "1e4 N m/rad" }}
"#
    )
}

fn shaft_mass() -> f64 {
    7800.0 * PI * 0.03 * 0.03 * 0.2
}

#[test]
fn housings_on_springs_sag_in_series_under_gravity() {
    let (k1, k2, mh) = (2e6, 5e5, 1.2);
    let text = housings(k1, k2, mh) + "\n[[element]]\ntype = \"gravity\"\n";
    let mut model = common::load(&text).build_for_analysis().unwrap();
    let r = static_deflection(&mut model, 0.0).unwrap();
    // symmetric and statically determinate: each end carries half the shaft, each housing that
    // plus its own weight
    let m = shaft_mass();
    let housing = -(0.5 * m + mh) * G / k2;
    let end = housing - 0.5 * m * G / k1;
    for (i, want) in [(0, end), (2, end)] {
        let got = r.displacement[i][2];
        assert!((got - want).abs() < 1e-6 * want.abs(), "node {i}: {got} vs {want}");
    }
    assert_eq!(r.bodies.len(), 2);
    for b in &r.bodies {
        assert!(
            (b.displacement[2] - housing).abs() < 1e-6 * housing.abs(),
            "{}: {:?}",
            b.name,
            b.displacement
        );
    }
}

#[test]
fn an_axial_two_mass_chain_has_its_two_frequencies() {
    // axially: shaft mass M on k1 to the left housing (mass mh) on k2 to ground (the right
    // housing holds nothing axially). The shaft is rigid axially to 1e-4 (EA/L = 1.2e9 N/m).
    let (k1, k2, mh) = (2e5, 5e5, 1.2);
    let mut model = common::load(&housings(k1, k2, mh)).build_for_analysis().unwrap();
    let r = modal(&mut model, 0.0).unwrap();
    let m = shaft_mass();
    // det [[k1 − M w², −k1], [−k1, k1 + k2 − mh w²]] = 0
    let (a, b, c) = (m * mh, -(m * (k1 + k2) + mh * k1), k1 * k2);
    let disc = (b * b - 4.0 * a * c).sqrt();
    let w = [((-b - disc) / (2.0 * a)).sqrt(), ((-b + disc) / (2.0 * a)).sqrt()];
    let axial: Vec<f64> =
        r.modes.iter().filter(|m| m.whirl == Whirl::Axial).map(|m| m.frequency_hz).collect();
    for (k, wk) in w.iter().enumerate() {
        let want = wk / (2.0 * PI);
        assert!(
            axial.iter().any(|f| (f - want).abs() < 2e-4 * want),
            "axial mode {k} at {want} Hz not among {axial:?}"
        );
    }
}

#[test]
fn a_body_with_no_support_is_refused_naming_its_free_directions() {
    let text = housings(2e6, 5e5, 1.2)
        + r#"
[[component]]
type = "rigid_body"
name = "loose"
mass = "1 kg"
inertia = ["1e-3 kg m^2", "1e-3 kg m^2", "1e-3 kg m^2"]
"#;
    let mut model = common::load(&text).build_for_analysis().unwrap();
    let err = modal(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("`loose` has no support at all"), "{err}");
    assert!(err.contains("u_x, u_y, u_z, theta_x, theta_y, theta_z"), "{err}");
    // held only axially, and pulled down by gravity: the loaded free direction is named
    let text = text
        + r#"
[[element]]
type = "spring_damper"
a = "ground"
b = "loose"
stiffness = { x = "1e5 N/m" }

[[element]]
type = "gravity"
"#;
    let mut model = common::load(&text).build_for_analysis().unwrap();
    let err = static_deflection(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("`loose` is loaded along directions nothing holds: u_z"), "{err}");
}

#[test]
fn a_preloaded_spring_moves_its_body_by_preload_over_stiffness() {
    let text = housings(2e6, 5e5, 1.2)
        + r#"
[[element]]
type = "spring_damper"
a = "ground"
b = "rotor.n0"
stiffness = { x = "1e6 N/m" }
preload = { x = "-300 N" }
"#;
    let mut model = common::load(&text).build_for_analysis().unwrap();
    let r = static_deflection(&mut model, 0.0).unwrap();
    // the shaft is pushed −x by 300 N against k1 (shaft → left housing), k2 (housing → ground)
    // and the 1e6 N/m spring itself
    let k_series = 1.0 / (1.0 / 2e6 + 1.0 / 5e5);
    let want = -300.0 / (k_series + 1e6);
    let got = r.displacement[0][0];
    assert!((got - want).abs() < 1e-6 * want.abs(), "{got} vs {want}");
}

/// The named element's signals at state `y`.
fn signals(model: &mut raceway_core::model::Model, y: &[f64], name: &str) -> Vec<f64> {
    let i = model.element_names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no element {name}"));
    model.element_loads(0.0, y);
    let mut out = vec![0.0; model.element_signals[i].len()];
    model.elements[i].write_signals(&mut out);
    out
}

fn spindle() -> raceway_core::scene::LoadedScene {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-sleeve.toml")).unwrap();
    common::load(&text)
}

#[test]
fn the_spindle_sleeve_holds_its_spring_preload_in_the_static_solution() {
    let scene = spindle();
    let mut model = scene.build_for_analysis().unwrap();
    let y = raceway_core::analysis::static_equilibrium(&mut model, 0.0, true).unwrap();
    let rear = signals(&mut model, &y, "rear");
    let spring = signals(&mut model, &y, "sleeve_spring");
    let (a, b) = (signals(&mut model, &y, "front_1"), signals(&mut model, &y, "front_2"));
    eprintln!("rear {rear:?}\nspring {spring:?}\nfront_1 {a:?}\nfront_2 {b:?}");
    // the sleeve is in equilibrium between its spring and the rear bearing's outer ring
    assert!(
        (spring[0] - rear[0]).abs() < 1e-6 * 300.0,
        "sleeve: spring {} vs bearing on shaft {}",
        spring[0],
        rear[0]
    );
    // the spring (1e5 N/m) moves by micrometres: the rear preload stays 300 N within 1 %
    assert!((rear[0] + 300.0).abs() < 3.0, "rear axial {}", rear[0]);
    // no external axial load: the three bearings' axial forces on the shaft cancel
    assert!((rear[0] + a[0] + b[0]).abs() < 1e-6 * 300.0, "{} {} {}", rear[0], a[0], b[0]);
}

fn table2_spring(sets: &[&str]) -> raceway_core::scene::LoadedScene {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/paper-table2-spring-preload.toml"
    ))
    .unwrap();
    common::load_with(&text, sets)
}

/// Axial stiffness −∂F_x/∂u_x of bearing element `name` on node `node` of the rotor at `y`.
fn axial_stiffness(model: &mut raceway_core::model::Model, y: &[f64], name: &str, node: usize) -> f64 {
    let i = model.structure.layout.flex_offset[0] + node * 5;
    let h = 1e-8;
    let mut yp = y.to_vec();
    yp[i] += h;
    let fp = signals(model, &yp, name)[0];
    yp[i] -= 2.0 * h;
    let fm = signals(model, &yp, name)[0];
    -(fp - fm) / (2.0 * h)
}

#[test]
fn a_spring_preload_keeps_its_load_and_takes_its_axial_stiffness_out() {
    let w = 10000.0 * PI / 30.0;
    let axial_frequency = |kind: &str| {
        let scene = table2_spring(&[&format!("left.preload_kind=\"{kind}\"")]);
        let mut model = scene.build_for_analysis().unwrap();
        let y = raceway_core::analysis::static_equilibrium(&mut model, w, true).unwrap();
        let left = signals(&mut model, &y, "left")[0];
        let right = signals(&mut model, &y, "right")[0];
        let (kl, kr) =
            (axial_stiffness(&mut model, &y, "left", 1), axial_stiffness(&mut model, &y, "right", 9));
        let r = modal(&mut model, w).unwrap();
        let f = r.modes.iter().find(|m| m.whirl == Whirl::Axial).unwrap().frequency_hz;
        eprintln!(
            "{kind}: left {left:.3} N, right {right:.3} N, k_l {kl:.4e}, k_r {kr:.4e} N/m, axial mode {f:.2} Hz"
        );
        (left, right, kl, kr, f)
    };
    let (l_s, r_s, kl_s, kr_s, f_s) = axial_frequency("spring");
    let (l_p, _, kl_p, kr_p, f_p) = axial_frequency("position");
    // the spring holds the left bearing's axial load at the preload at 10000 rpm and 5000 N radial
    assert!((l_s - 1180.0).abs() < 1e-6 * 1180.0, "left under spring preload: {l_s} N");
    assert!((l_s + r_s).abs() < 1e-3, "axial balance: {l_s} + {r_s}");
    // and takes no axial stiffness: the left bearing's is zero, so the axial mode falls
    assert!(kl_s.abs() < 1e-6 * kr_s, "floating left bearing's axial stiffness {kl_s}");
    // the position preload grows with speed
    assert!(l_p > 1180.0 * 1.01, "position preload at 10000 rpm: {l_p}");
    // the axial mode falls (regression values; the position one is VALIDATION's Fig. 15c
    // 441.6 Hz). A one-DOF estimate sqrt(k/M) with each bearing's own −∂F_x/∂u_x says
    // f_spring/f_position = sqrt(k_r'/(k_l + k_r)) = 0.576 where the modal analysis gives 0.434:
    // under the 5000 N radial load the axial motion couples with the radial and tilt ones
    // through the contact angles, and the shaft's axial compliance counts (VALIDATION.md)
    eprintln!(
        "f_spring/f_position {:.4}, one-DOF sqrt(k_r'/(k_l + k_r)) {:.4}",
        f_s / f_p,
        (kr_s / (kl_p + kr_p)).sqrt()
    );
    assert!((f_p - 441.64).abs() < 0.05, "position: {f_p} Hz");
    assert!((f_s - 191.65).abs() < 0.05, "spring: {f_s} Hz");
}

#[test]
fn a_tandem_front_set_with_a_preload_is_a_clear_error() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-sleeve.toml")).unwrap();
    let scene = common::load_with(&text, &["front.arrangement=\"DT\""]);
    let err = scene.build_for_analysis().unwrap_err().to_string();
    assert!(err.contains("tandem set (DT) carries thrust towards +x only"), "{err}");
    assert!(err.contains("`front_1`, `front_2`"), "{err}");
}

#[test]
fn a_run_of_the_spindle_starts_in_equilibrium_and_the_sleeve_keeps_its_preload() {
    let scene = common::load_with(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-sleeve.toml")).unwrap(),
        &["simulation.duration=\"4 ms\""],
    );
    let (model, y0) = raceway_core::sim::start(&scene, scene.build().unwrap()).unwrap();
    let mut m0 = model;
    let start = signals(&mut m0, &y0, "rear")[0];
    assert!((start + 298.0).abs() < 1.0, "the run starts with the static rear load: {start}");
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let (_, _, stats) = common::integrate_model(&scene, m0, 1e-4, |_, y, model| {
        let f = signals(model, y, "rear")[0];
        lo = lo.min(f);
        hi = hi.max(f);
    });
    eprintln!("rear axial over the run: {lo:.4} … {hi:.4} N (start {start:.4}); {stats:?}");
    for v in [lo, hi] {
        assert!((v / start - 1.0).abs() < 0.01, "rear axial {v} N against {start} N at the start");
    }
}

/// Axial stiffness of the named bearings on a rotor translated axially as a whole at `y`.
fn rotor_axial_stiffness(model: &mut raceway_core::model::Model, y: &[f64], names: &[&str]) -> f64 {
    let (o, n) = (model.structure.layout.flex_offset[0], model.structure.flex[0].nodes.len());
    let h = 1e-8;
    let total = |model: &mut raceway_core::model::Model, d: f64| {
        let mut yp = y.to_vec();
        for k in 0..n {
            yp[o + 5 * k] += d;
        }
        names.iter().map(|b| signals(model, &yp, b)[0]).sum::<f64>()
    };
    -(total(model, h) - total(model, -h)) / (2.0 * h)
}

#[test]
fn spring_and_position_rear_preloads_give_the_axial_modes_their_stiffnesses_predict() {
    let w = 12000.0 * PI / 30.0;
    let rotor_mass = 7800.0 * PI * (0.025f64.powi(2) * 0.5 + (0.05f64.powi(2) - 0.025f64.powi(2)) * 0.06);
    let axial = |sets: &[&str]| {
        let text =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-sleeve.toml"))
                .unwrap();
        let mut model = common::load_with(&text, sets).build_for_analysis().unwrap();
        let y = raceway_core::analysis::static_equilibrium(&mut model, w, true).unwrap();
        let kf = rotor_axial_stiffness(&mut model, &y, &["front_1", "front_2"]);
        let kr = rotor_axial_stiffness(&mut model, &y, &["rear"]);
        let r = modal(&mut model, w).unwrap();
        let f: Vec<f64> =
            r.modes.iter().filter(|m| m.whirl == Whirl::Axial).map(|m| m.frequency_hz).collect();
        (kf, kr, f)
    };
    // spring: the rotor on the front pair, and through the rear bearing on the sleeve (1.5 kg)
    // on its 1e5 N/m spring: two masses
    let (kf, kr, f) = axial(&[]);
    let (m, ms, ks) = (rotor_mass, 1.5, 1e5);
    let (a, b, c) = (m * ms, -(m * (kr + ks) + ms * (kf + kr)), (kf + kr) * (kr + ks) - kr * kr);
    let disc = (b * b - 4.0 * a * c).sqrt();
    let spring_pred =
        [((-b - disc) / (2.0 * a)).sqrt() / (2.0 * PI), ((-b + disc) / (2.0 * a)).sqrt() / (2.0 * PI)];
    // position: the rear outer ring clamped to ground with the same 300 N
    let (kf_p, kr_p, f_p) = axial(&["rear.outer_ring=\"ground\"", "rear.preload=\"300 N\""]);
    let position_pred = ((kf_p + kr_p) / m).sqrt() / (2.0 * PI);
    eprintln!(
        "spring: k_front {kf:.4e}, k_rear {kr:.4e}; axial modes {f:?} vs two-mass {spring_pred:?}\n\
         position: k_front {kf_p:.4e}, k_rear {kr_p:.4e}; axial modes {f_p:?} vs one-mass {position_pred:.2}"
    );
    assert!((f[0] / spring_pred[0] - 1.0).abs() < 0.02, "spring: {} vs {}", f[0], spring_pred[0]);
    assert!((f_p[0] / position_pred - 1.0).abs() < 0.02, "position: {} vs {position_pred}", f_p[0]);
    // regression values (12000 rpm)
    assert!((f[0] - 360.69).abs() < 0.05 && (f_p[0] - 471.50).abs() < 0.05, "{f:?} {f_p:?}");
}

/// `raceway static --json`'s bearing states: each bearing's Jones–Harris state at the ring
/// displacement of the system solution (front set on ground: the node's displacement; rear:
/// relative to its sleeve) and the warnings. At rest the states carry the system's axial loads
/// (spring and Jones–Harris agree to 1 %: the spring's K_n is taken at the free angle); at 18000
/// rpm the spring bearings' system solution has no ball inertia, so Jones–Harris at the same
/// displacements finds the centrifugal growth of the clamped preloads: the front pair's 300 N
/// position preload beyond 2× is flagged.
#[test]
fn static_gives_each_bearing_its_state_at_the_system_solution_and_warns() {
    let scene = spindle();
    let axial = |states: &[(String, serde_json::Value)], n: &str| {
        let j = &states.iter().find(|(m, _)| m == n).unwrap().1;
        j["balls"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| {
                b["load_inner_n"].as_f64().unwrap()
                    * b["contact_angle_inner_deg"].as_f64().unwrap().to_radians().sin()
            })
            .sum::<f64>()
    };
    let r0 = raceway::cli::analyses::static_result(&scene, "0rpm").unwrap();
    let (s0, w0) = raceway::cli::system_states::bearing_states(&scene, &r0).unwrap();
    assert!(w0.is_empty(), "{w0:?}");
    for b in &r0.bearings {
        let jh = axial(&s0, &b.name);
        eprintln!(
            "measured: at rest {}: system F_x {:.2} N, Jones–Harris at its displacement {jh:.2} N",
            b.name, b.force_n[0]
        );
        assert!((jh / b.force_n[0].abs() - 1.0).abs() < 0.01, "{} {jh}", b.name);
    }
    let r = raceway::cli::analyses::static_result(&scene, "18000rpm").unwrap();
    let (states, warnings) = raceway::cli::system_states::bearing_states(&scene, &r).unwrap();
    let names: Vec<_> = states.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["front_1", "front_2", "rear"]);
    let state = |n: &str| &states.iter().find(|(m, _)| m == n).unwrap().1;
    let node = |label: &str| r.displacement[r.nodes.iter().position(|n| n == label).unwrap()];
    let q = &state("front_1")["ring_displacement"];
    assert!((q["axial_m"].as_f64().unwrap() - node("rotor.n0")[0]).abs() < 1e-15);
    assert!((q["radial_z_m"].as_f64().unwrap() - node("rotor.n0")[2]).abs() < 1e-15);
    let sleeve = r.bodies.iter().find(|b| b.name == "sleeve").unwrap().displacement;
    let rq = &state("rear")["ring_displacement"];
    assert!((rq["axial_m"].as_f64().unwrap() - (node("rotor.n9")[0] - sleeve[0])).abs() < 1e-15);
    let (a1, a2, ar) = (axial(&states, "front_1"), axial(&states, "front_2"), axial(&states, "rear"));
    eprintln!(
        "measured: axial loads at 18000 rpm: front_1 {a1:.1} N, front_2 {a2:.1} N, rear {ar:.1} N; warnings {warnings:#?}"
    );
    assert!(
        warnings.iter().any(|w| w.starts_with("bearing `front_1`: its position preload of 300 N has grown")),
        "{warnings:?}"
    );
    assert!(
        warnings.iter().any(|w| w.starts_with("bearing `front_2`: its position preload of 300 N has grown")),
        "{warnings:?}"
    );
    // regression (Jones–Harris at the solution's displacements)
    for (v, want) in [(a1, 767.7), (a2, 1024.5), (ar, 884.0)] {
        assert!((v - want).abs() < 0.1, "{v} vs {want}");
    }
    let v = raceway::cli::system_states::static_json(&r, &states, &warnings).unwrap();
    assert_eq!(v["bearings"][2]["quasistatic"]["name"], "rear");
    assert_eq!(v["warnings"].as_array().unwrap().len(), warnings.len());
}

/// The tandem mistake between separate bearings: both thrust +x, one preloaded, nothing else on
/// the shaft: a clear error naming both, for the analyses and for a run (no blow-up); turning
/// one round (or a deep-groove partner) is accepted.
#[test]
fn separate_bearings_all_thrusting_one_way_with_a_preload_are_a_clear_error() {
    let scene = |second_direction: &str| {
        format!(
            r#"
[simulation]
duration = "1 ms"

[[component]]
type = "shaft"
name = "rotor"
material = "steel"
speed = "6000 rpm"
segments = [{{ length = "300 mm", outer_diameter = "40 mm", elements = 3 }}]

[[component]]
type = "angular_contact_ball_bearing"
name = "a"
node = "rotor.n0"
preload = "300 N"
geometry = {{ ball_count = 12, ball_diameter = "12.3 mm", pitch_diameter = "65.004 mm", contact_angle = "15 deg", inner_conformity = 0.52, outer_conformity = 0.53 }}

[[component]]
type = "angular_contact_ball_bearing"
name = "b"
node = "rotor.n3"
thrust_direction = "{second_direction}"
geometry = {{ ball_count = 12, ball_diameter = "12.3 mm", pitch_diameter = "65.004 mm", contact_angle = "15 deg", inner_conformity = 0.52, outer_conformity = 0.53 }}
"#
        )
    };
    let bad = common::load(&scene("+x"));
    for err in [bad.build_for_analysis().unwrap_err().to_string(), bad.build().unwrap_err().to_string()] {
        assert!(err.contains("component[1].preload"), "{err}");
        assert!(
            err.contains("every ball bearing on shaft `rotor` (`a`, `b`) carries thrust towards +x only"),
            "{err}"
        );
        assert!(err.contains("thrust_direction = \"-x\""), "{err}");
    }
    let good = common::load(&scene("-x"));
    good.build_for_analysis().unwrap();
}

/// The truncation warning: with a low inner shoulder (Ø54 mm: the groove's edge at 26.2° from the
/// radial line) the front pair's inner ellipses at 18000 rpm run over it; with the usual Ø56 mm
/// (42.2°) they do not.
#[test]
fn a_low_shoulder_truncates_the_contact_ellipse() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-sleeve.toml")).unwrap();
    for (d, truncated) in [("54 mm", true), ("56 mm", false)] {
        let scene =
            common::load_with(&text, &[&format!("front.bearing.geometry.inner_shoulder_diameter=\"{d}\"")]);
        let r = raceway::cli::analyses::static_result(&scene, "18000rpm").unwrap();
        let (_, warnings) = raceway::cli::system_states::bearing_states(&scene, &r).unwrap();
        eprintln!("measured: shoulder {d}: {warnings:#?}");
        let hit = warnings.iter().any(|w| w.contains("inner contact ellipse") && w.contains("truncated"));
        assert_eq!(hit, truncated, "{warnings:?}");
    }
}

/// The signal `signal` of element `element` at state `y`.
fn signal(model: &mut raceway_core::model::Model, y: &[f64], element: &str, signal: &str) -> f64 {
    let i = model
        .element_names
        .iter()
        .position(|n| n == element)
        .unwrap_or_else(|| panic!("no element {element}"));
    let k = model.element_signals[i]
        .iter()
        .position(|s| s.name == signal)
        .unwrap_or_else(|| panic!("no {signal}"));
    signals(model, y, element)[k]
}

/// The Table-2 cage, for the spindle's (identical) bearings when they turn dynamic.
const SPINDLE_CAGE: &str = r#"{ inner_diameter = "61 mm", outer_diameter = "72 mm", width = "17 mm", guide_clearance = "0.4 mm", pocket_clearance = "0.2 mm" }"#;

/// The spindle with every bearing dynamic (each ball and cage a body), as the scene's header
/// writes it: the sleeve's spin held by a key (`rx`), since the outer race's traction would
/// otherwise turn the free sleeve.
fn dynamic_spindle(duration: &str) -> raceway_core::scene::LoadedScene {
    let cage = (format!("front.bearing.cage={SPINDLE_CAGE}"), format!("rear.cage={SPINDLE_CAGE}"));
    common::load_with(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-sleeve.toml")).unwrap(),
        &[
            &format!("simulation.duration=\"{duration}\""),
            &cage.0,
            "front.bearing.dynamics={}",
            &cage.1,
            "rear.dynamics={}",
            "sleeve_spring.stiffness.rx=\"1e4 N m/rad\"",
        ],
    )
}

#[test]
fn a_dynamic_run_of_the_spindle_starts_in_equilibrium_and_the_sleeve_keeps_its_preload() {
    let scene = dynamic_spindle("2 ms");
    let (model, y0) = raceway_core::sim::start(&scene, scene.build().unwrap()).unwrap();
    let mut m0 = model;
    // the start: the static solution at 12000 rpm of the analysis build (Jones–Harris
    // equivalents), the balls placed for each ring's displacement
    let rear0 = signal(&mut m0, &y0, "rear.inner_race", "force.x");
    let spring0 = signal(&mut m0, &y0, "sleeve_spring", "force.x");
    let f1 = signal(&mut m0, &y0, "front_1.inner_race", "force.x");
    let f2 = signal(&mut m0, &y0, "front_2.inner_race", "force.x");
    eprintln!("start: rear {rear0:.4} N, spring {spring0:.4} N, front_1 {f1:.4}, front_2 {f2:.4} N");
    assert!((spring0 + 300.0).abs() < 3.0, "the spring's preload at the start: {spring0}");
    assert!(
        (rear0 - spring0).abs() < 0.01 * 300.0,
        "rear bearing {rear0} against its sleeve's spring {spring0}"
    );
    assert!((rear0 + f1 + f2).abs() < 0.5, "axial balance on the shaft at the start: {rear0} {f1} {f2}");
    let (mut lo, mut hi, mut blo, mut bhi, mut sum, mut n) =
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY, 0.0, 0.0);
    let (_, _, stats) = common::integrate_model(&scene, m0, 5e-5, |_, y, model| {
        let s = signal(model, y, "sleeve_spring", "force.x");
        let b = signal(model, y, "rear.inner_race", "force.x");
        (lo, hi, blo, bhi) = (lo.min(s), hi.max(s), blo.min(b), bhi.max(b));
        sum += b;
        n += 1.0;
    });
    let mean = sum / n;
    eprintln!(
        "sleeve spring over the run {lo:.4} … {hi:.4} N; rear bearing {blo:.3} … {bhi:.3} N, mean {mean:.4} N; {stats:?}"
    );
    // the sleeve holds its spring preload within 1 % through the run
    for v in [lo, hi] {
        assert!((v / spring0 - 1.0).abs() < 0.01, "sleeve spring {v} N against {spring0} N at the start");
    }
    // the rear bearing's own axial load swings about it (the balls start from Jones–Harris,
    // not from the dynamic model's traction equilibrium) and its mean stays on the preload
    assert!((mean / spring0 - 1.0).abs() < 0.01, "rear bearing's mean axial load {mean} N");
    // regression values of this run (VALIDATION.md)
    assert!((lo + 300.0368).abs() < 0.005 && (hi + 297.7210).abs() < 0.005, "{lo} {hi}");
    assert!((blo + 343.484).abs() < 0.05 && (bhi + 220.881).abs() < 0.05, "{blo} {bhi}");
    assert!((mean + 299.356).abs() < 0.01, "{mean}");
}

#[test]
fn a_spring_preloaded_dynamic_bearing_says_what_to_write_and_that_text_runs() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/paper-table2-spring-preload.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let err = common::load(&text).build().unwrap_err().to_string();
    assert!(
        err.contains("outer_ring = \"left_sleeve\"") && err.contains("Drop `preload` and `preload_kind`"),
        "{err}"
    );
    // the left bearing carries −x thrust: its spring pushes the sleeve towards +x
    assert!(err.contains("preload = { x = \"1180.000000 N\" }"), "{err}");
    assert!(err.contains("position = [\"50.000 mm\", \"0 mm\", \"0 mm\"]"), "{err}");
    // write what the message says
    let block = |from: &str, to: &str| {
        let a = err.find(from).unwrap() + from.len();
        err[a..a + err[a..].find(to).unwrap()].to_string()
    };
    let sleeve = block("write before it\n\n", "\n\nand among the elements");
    let spring = block("and among the elements\n\n", "\n\n(the sleeve");
    let left = text.find("[[component]]\ntype = \"angular_contact_ball_bearing\"\nname = \"left\"").unwrap();
    let mut fixed = format!("{}{sleeve}\n\n{}", &text[..left], &text[left..]);
    fixed = fixed
        .replace("preload = \"1180 N\"\npreload_kind = \"spring\"                               # constant force: the outer ring floats\n", "outer_ring = \"left_sleeve\"\n");
    assert!(
        fixed.contains("outer_ring = \"left_sleeve\""),
        "the scene's left bearing changed: update the test"
    );
    fixed.push_str(&format!("\n{spring}\n"));
    let scene = common::load(&fixed);
    let (mut model, y0) =
        raceway_core::sim::start(&scene, scene.build().unwrap_or_else(|e| panic!("{e}"))).unwrap();
    let left = signal(&mut model, &y0, "left.inner_race", "force.x");
    let outer = signal(&mut model, &y0, "left.outer_race", "force.x");
    let spring = signal(&mut model, &y0, "left_spring", "force.x");
    eprintln!(
        "left bearing: inner race {left:.4} N, outer race {outer:.4} N; its sleeve's spring {spring:.4} N at the static start"
    );
    // the sleeve's spring holds the preload (it moved 6.7 µm: 1180 − 1e5 × 6.7e-6)
    assert!((spring - 1180.0).abs() < 0.01 * 1180.0, "spring {spring}");
    // the dynamic inner-race contact at the start, placed from Jones–Harris at the static
    // solution, reads 2.7 % above the spring under the 5000 N radial load (in the gravity-only
    // spindle the two agree to 0.02 N): a regression value, the gap not explained (VALIDATION.md)
    assert!((left - 1211.79).abs() < 0.05, "left inner race {left}");
}

#[test]
fn static_gives_the_roller_bearing_its_state_at_the_system_solution() {
    use raceway_roller as _;
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/spindle-db-crb.toml")).unwrap();
    let scene = common::load(&text);
    let (r, v, _) = raceway::cli::analyses::static_of(&scene, "18000 rpm").unwrap();
    let rear =
        v["bearings"].as_array().unwrap().iter().find(|b| b["name"] == "rear").expect("rear in bearings[]");
    let q = &rear["quasistatic"];
    assert_eq!(q["at_system_solution"], serde_json::Value::Bool(true), "{rear}");
    assert_eq!(q["type"], "cylindrical_roller_bearing");
    // the state is the roller model at the node's displacement of the solution …
    let node = r.nodes.iter().position(|n| n == "spindle.n10").unwrap();
    let d = r.displacement[node];
    for (key, want) in [("radial_y_m", d[1]), ("radial_z_m", d[2])] {
        let got = q["ring_displacement"][key].as_f64().unwrap();
        assert!((got - want).abs() < 1e-15, "{key}: {got} vs {want}");
    }
    // … so its rollers carry the reaction the system solve found there (the same model)
    let (mut fy, mut fz) = (0.0, 0.0);
    for roller in q["rollers"].as_array().unwrap() {
        let (psi, load) =
            (roller["azimuth_deg"].as_f64().unwrap().to_radians(), roller["load_inner_n"].as_f64().unwrap());
        fy += load * psi.cos();
        fz += load * psi.sin();
    }
    let f = &rear["force_n"];
    let (ry, rz) = (f[1].as_f64().unwrap(), f[2].as_f64().unwrap());
    eprintln!(
        "rear CRB: rollers Σ Q cos ψ {fy:.4}, Σ Q sin ψ {fz:.4} N; reaction on the shaft {ry:.4}, {rz:.4} N"
    );
    assert!((fy.hypot(fz) - ry.hypot(rz)).abs() < 1e-6 * ry.hypot(rz), "{fy} {fz} against {ry} {rz}");
}

/// A Ø50 × 500 mm steel shaft on two deep-groove bearings (209 size, 15 µm radial clearance)
/// at its ends, `u_x` held at n0, under gravity alone: no preload, no axial load.
const DEEP_GROOVE_SHAFT: &str = r#"
[simulation]
duration = "1 ms"

[[component]]
type = "shaft"
name = "rotor"
material = "steel"
speed = "0 rpm"
segments = [{ length = "500 mm", outer_diameter = "50 mm", elements = 10 }]
supports = [{ node = 0, fixed = ["u_x"] }]

[[component]]
type = "angular_contact_ball_bearing"
name = "a"
node = "rotor.n0"
geometry = { ball_count = 9, ball_diameter = "12.7 mm", pitch_diameter = "65 mm", radial_clearance = "15 um", inner_conformity = 0.52, outer_conformity = 0.52 }

[[component]]
type = "angular_contact_ball_bearing"
name = "b"
node = "rotor.n10"
geometry = { ball_count = 9, ball_diameter = "12.7 mm", pitch_diameter = "65 mm", radial_clearance = "15 um", inner_conformity = 0.52, outer_conformity = 0.52 }

[[element]]
type = "gravity"
"#;

#[test]
fn a_shaft_on_deep_groove_bearings_with_clearance_settles_under_gravity_alone() {
    let scene = common::load(DEEP_GROOVE_SHAFT);
    let mut model = scene.build_for_analysis().unwrap();
    // Newton starts with every ball in its gap (no stiffness): the regularised start closes it
    let r = static_deflection(&mut model, 0.0).unwrap_or_else(|e| panic!("{e}"));
    let w = shaft_mass_500() * G;
    for b in &r.bearings {
        eprintln!("{}: F {:?} N", b.name, b.force_n);
        // symmetric: each bearing carries half the weight
        assert!((b.force_n[2] - 0.5 * w).abs() < 1e-6 * w, "{} carries {} of {w} N", b.name, b.force_n[2]);
    }
    let sag = r.displacement[0][2];
    eprintln!("bearing node sag {:.4} µm (half the clearance 7.5 µm)", sag * 1e6);
    // the ring moved through half the diametral clearance and into contact
    assert!(sag < -7.5e-6, "sag {sag}");
    assert!((sag * 1e6 + SAG_UM).abs() < 1e-3, "regression: sag {} µm", sag * 1e6);
}

/// Regression value of the deep-groove shaft's bearing-node sag (µm).
const SAG_UM: f64 = 9.5304;

fn shaft_mass_500() -> f64 {
    7800.0 * std::f64::consts::PI * 0.025f64.powi(2) * 0.5
}
