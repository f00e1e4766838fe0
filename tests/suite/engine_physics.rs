//! Validation of the generic engine against closed-form solutions. Each test names its
//! reference and tolerance; VALIDATION.md lists them with the command that runs them.

use crate::common;

use common::{fit_harmonic, integrate, load, load_with};
use raceway_core::math::{Vec3, quat_from_slice};
use raceway_core::model::BodyRef;
use std::f64::consts::PI;

/// A 1 kg body on an x spring of k = (2π)² N/m (period 1 s), started with v0 = 1 m/s.
fn oscillator(extra_sim: &str, damping: &str) -> String {
    format!(
        r#"
[simulation]
duration = "100 s"
{extra_sim}

[[component]]
type = "rigid_body"
name = "mass"
mass = "1 kg"
inertia = ["1 kg m^2", "1 kg m^2", "1 kg m^2"]
velocity = ["1 m/s", "0 m/s", "0 m/s"]

[[element]]
type = "spring_damper"
a = "ground"
b = "mass"
stiffness = {{ x = "{k} N/m" }}
damping = {{ x = "{damping}" }}
"#,
        k = 4.0 * PI * PI
    )
}

/// Reference: x(t) = v0/ω_d · e^(−ζω t) · sin(ω_d t), the free response of m ẍ + c ẋ + k x = 0
/// from x = 0, ẋ = v0. Tolerance from the issue: 1e-6 of the amplitude v0/ω over 100 periods at
/// the default tolerances.
fn max_oscillator_error(scene: &str, c: f64) -> f64 {
    let s = load(scene);
    let (m, k, v0) = (1.0, 4.0 * PI * PI, 1.0);
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let amplitude = v0 / w;
    let mut worst = 0.0f64;
    integrate(&s, 0.01, |t, y, _| {
        let exact = v0 / wd * (-zeta * w * t).exp() * (wd * t).sin();
        worst = worst.max((y[0] - exact).abs() / amplitude);
    });
    worst
}

#[test]
fn harmonic_oscillator_matches_closed_form_over_100_periods() {
    let err = max_oscillator_error(&oscillator("", "0 N s/m"), 0.0);
    eprintln!("measured: max relative position error {err:.3e} over 100 periods");
    assert!(err < 1e-6, "max relative position error {err:.3e} over 100 periods");
}

#[test]
fn damped_oscillator_matches_closed_form_over_100_periods() {
    // ζ = 0.002: the amplitude decays to e^(−0.4π·100/…) ≈ 28 % over the run, so the whole
    // range is exercised.
    let c = 2.0 * 0.002 * (4.0 * PI * PI).sqrt();
    let err = max_oscillator_error(&oscillator("", &format!("{c} N s/m")), c);
    eprintln!("measured: max relative position error {err:.3e} over 100 periods");
    assert!(err < 1e-6, "max relative position error {err:.3e} over 100 periods");
}

#[test]
fn rk4_converges_at_fourth_order() {
    // Reference: the RK4 global error is O(h⁴) (Hairer–Nørsett–Wanner I, §II.3).
    let e1 = max_oscillator_error(&oscillator("method = \"rk4\"\nstep = \"4 ms\"", "0 N s/m"), 0.0);
    let e2 = max_oscillator_error(&oscillator("method = \"rk4\"\nstep = \"2 ms\"", "0 N s/m"), 0.0);
    let order = (e1 / e2).log2();
    eprintln!("measured: RK4 observed order {order:.3} (errors {e1:.3e} at 4 ms, {e2:.3e} at 2 ms)");
    assert!((3.8..4.2).contains(&order), "observed order {order:.3} (errors {e1:.3e}, {e2:.3e})");
}

fn tumbling_body(inertia: [f64; 3], w: [f64; 3], duration: f64) -> String {
    format!(
        r#"
[simulation]
duration = "{duration} s"
rtol = 1e-12
atol = {{ length = "1e-14 m", angle = "1e-14 rad", velocity = "1e-14 m/s", angular_velocity = "1e-13 rad/s", spin = "1e-13 rad/s" }}

[[component]]
type = "rigid_body"
name = "body"
mass = "1 kg"
inertia = ["{} kg m^2", "{} kg m^2", "{} kg m^2"]
angular_velocity = ["{} rad/s", "{} rad/s", "{} rad/s"]
"#,
        inertia[0], inertia[1], inertia[2], w[0], w[1], w[2]
    )
}

#[test]
fn torque_free_body_conserves_energy_and_angular_momentum() {
    // Reference: Euler's equations conserve T = ½ωᵀIω and the inertial vector L = R·I·ω.
    // Three different inertias, started near the unstable intermediate axis so it tumbles.
    // 100 rotations at |ω| ≈ 2π rad/s = 100 s. Tolerance 1e-9 relative (issue 2).
    let inertia = [1.0, 2.0, 3.0];
    let w0 = [0.3, 2.0 * PI, 0.2];
    let s = load(&tumbling_body(inertia, w0, 100.0));
    let i = Vec3::from(inertia);
    let energy = |w: &Vec3| 0.5 * w.dot(&i.component_mul(w));
    let w_init = Vec3::from(w0);
    let (e0, l0) = (energy(&w_init), i.component_mul(&w_init));
    let (mut worst_e, mut worst_l, mut worst_dir) = (0.0f64, 0.0f64, 0.0f64);
    let mut flips = 0;
    let mut last_sign = 1.0;
    integrate(&s, 0.05, |_, y, _| {
        let w = Vec3::new(y[10], y[11], y[12]);
        let q = quat_from_slice(&y[3..7]);
        let l = q * i.component_mul(&w);
        worst_e = worst_e.max((energy(&w) - e0).abs() / e0);
        worst_l = worst_l.max((l.norm() - l0.norm()).abs() / l0.norm());
        worst_dir = worst_dir.max((l - l0).norm() / l0.norm());
        if w.y.signum() != last_sign {
            flips += 1;
            last_sign = w.y.signum();
        }
    });
    assert!(flips >= 2, "the body should tumble about its intermediate axis, saw {flips} flips");
    eprintln!(
        "measured: energy drift {worst_e:.3e}, |L| drift {worst_l:.3e}, L direction drift {worst_dir:.3e}"
    );
    assert!(worst_e < 1e-9, "energy drift {worst_e:.3e}");
    assert!(worst_l < 1e-9, "|L| drift {worst_l:.3e}");
    // The direction needs the quaternion kinematics too.
    assert!(worst_dir < 1e-8, "inertial L vector drift {worst_dir:.3e}");
}

#[test]
fn symmetric_top_precesses_at_the_analytic_rate() {
    // Reference (Landau & Lifshitz, Mechanics §33): a torque-free symmetric body (I1 = I2)
    // precesses its symmetry axis about L at Ω_p = |L|/I1, and its ω rotates in the body at
    // Ω_b = (I3 − I1)/I1·ω3. Tolerance 1e-6 relative.
    let (i1, i3) = (1.0, 1.8);
    let (w1, w3) = (0.7, 5.0);
    let s = load(&tumbling_body([i1, i1, i3], [w1, 0.0, w3], 20.0));
    let l0 = Vec3::new(i1 * w1, 0.0, i3 * w3);
    let rate_space = l0.norm() / i1;
    let rate_body = (i3 - i1) / i1 * w3;
    // Unwrap both angles over the run.
    let l_hat = l0.normalize();
    let e1 = Vec3::x().cross(&l_hat).normalize();
    let e2 = l_hat.cross(&e1);
    let (mut ang_s, mut ang_b) = (Vec::new(), Vec::new());
    let mut times = Vec::new();
    integrate(&s, 0.002, |t, y, _| {
        let q = quat_from_slice(&y[3..7]);
        let axis = q * Vec3::z();
        ang_s.push(axis.dot(&e2).atan2(axis.dot(&e1)));
        ang_b.push(y[11].atan2(y[10]));
        times.push(t);
    });
    let unwrap = |a: &[f64]| {
        let mut out = vec![a[0]];
        for k in 1..a.len() {
            let mut d = a[k] - a[k - 1];
            while d > PI {
                d -= 2.0 * PI;
            }
            while d < -PI {
                d += 2.0 * PI;
            }
            out.push(out[k - 1] + d);
        }
        out
    };
    let (us, ub) = (unwrap(&ang_s), unwrap(&ang_b));
    let t_end = *times.last().unwrap();
    let measured_space = (us.last().unwrap() - us[0]) / t_end;
    let measured_body = (ub.last().unwrap() - ub[0]) / t_end;
    eprintln!(
        "measured: space precession {measured_space:.9} rad/s (analytic {rate_space:.9}), body {measured_body:.9} (analytic {rate_body:.9})"
    );
    assert!(
        (measured_space - rate_space).abs() / rate_space < 1e-6,
        "space precession {measured_space} vs {rate_space}"
    );
    assert!(
        (measured_body - rate_body).abs() / rate_body < 1e-6,
        "body precession {measured_body} vs {rate_body}"
    );
}

fn jeffcott(speed_rpm: f64) -> String {
    format!(
        r#"
[simulation]
duration = "1.5 s"

[[component]]
type = "rigid_body"
name = "disk"
mass = "0.8158 kg"
inertia = ["5.389e-4 kg m^2", "3.143e-4 kg m^2", "3.143e-4 kg m^2"]
angular_velocity = ["{speed_rpm} rpm", "0 rpm", "0 rpm"]
spinning = true

[[element]]
type = "spring_damper"
a = "ground"
b = "disk"
stiffness = {{ x = "1e6 N/m", y = "1e5 N/m", z = "1e5 N/m" }}
damping = {{ x = "50 N s/m", y = "22.8 N s/m", z = "22.8 N s/m" }}

[[element]]
type = "unbalance"
body = "disk"
mass_eccentricity = "26.1 g mm"
phase = "30 deg"
speed = "{speed_rpm} rpm"
"#
    )
}

/// Fit the steady whirl over the last 0.3 s and compare with the complex amplitude
/// Y = m·e·Ω² e^{iφ} / (k − mΩ² + icΩ).
fn check_jeffcott(rpm: f64, steady_from: f64, lateral: [usize; 2], scene: &str, mass: f64, k: f64, c: f64) {
    let s = load(scene);
    let w = rpm * 2.0 * PI / 60.0;
    let (mut t, mut y, mut z) = (Vec::new(), Vec::new(), Vec::new());
    integrate(&s, 1.0 / 4000.0, |ts, st, _| {
        if ts >= steady_from {
            t.push(ts);
            y.push(st[lateral[0]]);
            z.push(st[lateral[1]]);
        }
    });
    let me = 26.1e-6;
    let phase = 30f64.to_radians();
    let den = nalgebra::Complex::new(k - mass * w * w, c * w);
    let yc = nalgebra::Complex::from_polar(me * w * w, phase) / den;
    let (a, b, _) = fit_harmonic(&t, &y, w);
    // y = Re(Y e^{iΩt}) = Re(Y) cos − Im(Y) sin
    let y_sim = nalgebra::Complex::new(a, -b);
    let (a, b, _) = fit_harmonic(&t, &z, w);
    // z = Im(Y e^{iΩt}) = Im(Y) cos + Re(Y) sin
    let z_sim = nalgebra::Complex::new(b, a);
    for (what, sim) in [("y", y_sim), ("z", z_sim)] {
        let rel = (sim - yc).norm() / yc.norm();
        eprintln!(
            "measured: {rpm} rpm {what}: |Y| {:.6e} m (analytic {:.6e}), phase {:.6} rad (analytic {:.6}), complex error {rel:.2e}",
            sim.norm(),
            yc.norm(),
            sim.arg(),
            yc.arg()
        );
        assert!(
            rel < 1e-3,
            "{rpm} rpm {what}: amplitude {:.6e} m phase {:.5} rad vs analytic {:.6e} m {:.5} rad (complex error {rel:.2e})",
            sim.norm(),
            sim.arg(),
            yc.norm(),
            yc.arg()
        );
    }
}

#[test]
fn jeffcott_rotor_steady_unbalance_response_matches_analytic() {
    // Reference: Jeffcott rotor (rigid disk on a massless shaft with stiffness k and damping
    // c) under a rotating unbalance: Y = m·e·Ω²/(k − mΩ² + icΩ), Genta, Dynamics of Rotating
    // Systems §4.2. Below, near and above the critical (≈3340 rpm). Tolerance 0.1 % on the
    // complex amplitude (amplitude and phase together). The transient decays as
    // e^(−ζ ω_n t) ≈ e^(−14) by t = 1 s.
    for rpm in [2000.0, 3300.0, 5000.0] {
        check_jeffcott(rpm, 1.2, [1, 2], &jeffcott(rpm), 0.8158, 1e5, 22.8);
    }
}

fn jeffcott_on_node(damped: bool, hub_polar: f64, unbalance: bool) -> String {
    // One flexible-body node: disk mass 0.6 kg in the body, plus a 0.2158 kg hub attached by a
    // joint (mass added to the node), spinning with the body's speed; unbalance at the node
    // takes the body's speed.
    let m = 0.6;
    let id = 3.143e-4;
    let diag = [m, m, m, id, id];
    let kdiag = [1e6, 1e5, 1e5, 1e3, 1e3];
    let cdiag = if damped { [50.0, 22.8, 22.8, 0.01, 0.01] } else { [0.0; 5] };
    let mat = |d: [f64; 5]| {
        let rows: Vec<String> = (0..5)
            .map(|i| {
                format!(
                    "[{}]",
                    (0..5)
                        .map(|j| if i == j { format!("{:e}", d[i]) } else { "0.0".into() })
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
            .collect();
        format!("[{}]", rows.join(", "))
    };
    format!(
        r#"
[simulation]
duration = "1.5 s"

[[component]]
type = "linear_flexible_body"
name = "rotor"
matrices_in = "SI"
nodes = [{{ name = "n0", position = ["0 m", "0 m", "0 m"] }}]
mass = {}
stiffness = {}
damping = {}
speed = "3300 rpm"

[[component]]
type = "attached_body"
name = "hub"
host = "rotor.n0"
mass = "0.2158 kg"
polar_inertia = "{hub_polar} kg m^2"
diametral_inertia = "0 kg m^2"
{}"#,
        mat(diag),
        mat(kdiag),
        mat(cdiag),
        if unbalance {
            "[[element]]\ntype = \"unbalance\"\nbody = \"rotor.n0\"\nmass_eccentricity = \"26.1 g mm\"\nphase = \"30 deg\"\n"
        } else {
            ""
        }
    )
}

#[test]
fn jeffcott_rotor_on_a_flexible_node_with_an_attached_hub() {
    // Same reference as above; the node's mass is the body's 0.6 kg plus the attached hub's
    // 0.2158 kg, so it only matches if the joint adds the hub's mass to the node. State
    // entries 1 and 2 are the node's u_y and u_z.
    check_jeffcott(3300.0, 1.2, [1, 2], &jeffcott_on_node(true, 1e-5, true), 0.8158, 1e5, 22.8);
}

#[test]
fn gyroscopic_terms_do_no_work() {
    // Reference: gyroscopic forces Ω·G·q̇ are skew-symmetric and do no work, so an undamped
    // spinning node with tilt stiffness and an attached spinning disk conserves
    // ½q̇ᵀMq̇ + ½qᵀKq exactly. Started with a tilt rate. Tolerance 1e-8 relative.
    let scene = jeffcott_on_node(false, 5e-4, false)
        .replace("duration = \"1.5 s\"", "duration = \"0.5 s\"\nrtol = 1e-11");
    let s = load(&scene);
    let mut model = s.build().unwrap();
    let mut y0 = model.initial_state();
    y0[5 + 3] = 1.0; // θ̇_y of the node
    let e0 = model.energy(0.0, &y0);
    let mut integ = raceway_core::sim::make_integrator(&mut model, &s.scene.simulation, &y0).unwrap();
    let mut worst = 0.0f64;
    let mut cross_coupled = 0.0f64;
    while integ.t() < 0.5 {
        integ.step(&mut model, 0.5).unwrap();
        let y = integ.y().to_vec();
        let e = model.energy(integ.t(), &y);
        worst = worst.max((e.total() - e0.total()).abs() / e0.total());
        cross_coupled = cross_coupled.max(y[4].abs());
    }
    assert!(cross_coupled > 1e-4, "the spinning disk must couple θ_y into θ_z, max θ_z {cross_coupled:.3e}");
    eprintln!("measured: gyroscopic energy drift {worst:.3e}");
    assert!(worst < 1e-8, "energy drift {worst:.3e}");
}

#[test]
fn scene_set_override_changes_the_model() {
    let base = jeffcott(3000.0);
    let s = load_with(&base, &["component.disk.mass=2kg"]);
    let m = s.build().unwrap();
    assert_eq!(m.structure.rigid[0].mass, 2.0);
    let BodyRef::Rigid(_) = m.structure.find("disk").unwrap() else { panic!("disk should be rigid") };
}
