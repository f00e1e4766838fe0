//! Cross-check of raceway's free rigid body (Newton–Euler, integrated by DOPRI5) against an
//! independent implementation: the rigid-body pipeline of rapier3d-f64 0.36.
//!
//! What rapier does to a lone dynamic body with no gravity and
//! `integration_parameters.num_solver_iterations = 1` (one substep per step), read from its
//! source (rapier3d-f64-0.36.1):
//!
//! 1. `dynamics/solver/staged_island_solver/worker.rs`, "apply velocity increments": the
//!    velocity increment (zero here), then, because `gyroscopic_forces_enabled` is on (the
//!    default, and set explicitly below), `gyroscopic_corrected_angvel`
//!    (`dynamics/rigid_body.rs`): in the principal frame, one explicit Euler step of the
//!    body-frame angular momentum, L' = L − dt·ω × L, rescaled to |L'| = |L|, and ω = I⁻¹L'.
//!    So rapier *does* integrate the gyroscopic term ω × Iω, explicitly, to first order.
//! 2. "integrate positions": `RigidBodyVelocity::integrate_linearized`
//!    (`dynamics/rigid_body_components.rs`) with the *new* velocity: x += v·dt and
//!    q ← normalise((1, ω_world·dt/2) ⊗ q), a rotation by 2·atan(|ω|dt/2) about ω.
//!
//! That is a symplectic (semi-implicit) Euler scheme, of order one: its global error is
//! dt·e₁(t) + O(dt²) (Hairer, Nørsett & Wanner, *Solving ODEs I*, 2nd ed., §II.3, convergence,
//! and §II.8, asymptotic expansion of the global error; Richardson extrapolation §II.9).
//! raceway's DOPRI5 at rtol = 1e-11 is exact by comparison (its conservation errors are
//! checked below at < 1e-9), so the rapier − raceway difference d(dt) *is* rapier's error and
//! must
//!
//! - halve when dt is halved (ratio 2 ± 10 %),
//! - vanish to second order under Richardson extrapolation: 2·d(dt/2) − d(dt) = O(dt²).
//!
//! Both only hold if the two codes solve the same equations in the same frames: a missing or
//! sign-flipped gyroscopic term, ω taken in the wrong frame, a wrong quaternion convention or
//! an inertia off by 0.3 % (tried) gives a difference that does not shrink with dt. The
//! absolute size of d is bounded by the leading local error of rapier's step accumulated over
//! the run (see `first_order_coefficient`).
//!
//! The state compared at every sample: angular velocity in body axes (rapier's world-axis
//! `angvel` rotated back by its own orientation), orientation (rotation vector of
//! q_raceway⁻¹ ⊗ q_rapier, body axes) and position of the centre of mass.

use raceway_core::body::RigidBody;
use raceway_core::math::{Mat3, Quat, Vec3, quat_from_slice};
use raceway_core::model::ModelBuilder;
use raceway_core::solver::{Dopri5, Dopri5Options};
use rapier3d_f64::math::{Rotation, Vector};
use rapier3d_f64::prelude as rp;

/// rapier time steps, each half the previous one; all divide `SAMPLE_DT`.
const DTS: [f64; 3] = [2e-3, 1e-3, 5e-4];
/// Interval between compared samples (s).
const SAMPLE_DT: f64 = 0.05;

/// A free body of mass 1 kg with principal inertias `inertia` along its body axes.
struct Case {
    inertia: Vec3,
    /// initial orientation (rotation vector, body → inertial), deliberately not the identity
    rot0: Vec3,
    /// initial angular velocity, body axes (rad/s)
    w0_body: Vec3,
    /// initial velocity (m/s)
    v0: Vec3,
    /// length of the run (s)
    t_end: f64,
}

impl Case {
    fn samples(&self) -> usize {
        (self.t_end / SAMPLE_DT).round() as usize
    }
}

struct Sample {
    q: Quat,
    w_body: Vec3,
    r: Vec3,
}

/// raceway: one rigid body, no elements, DOPRI5 at tight tolerances, stopping exactly at
/// every sample time.
fn run_raceway(c: &Case) -> Vec<Sample> {
    let mut body = RigidBody::new("body", 1.0, Mat3::from_diagonal(&c.inertia)).unwrap();
    body.orientation = Quat::from_scaled_axis(c.rot0);
    body.angular_velocity = c.w0_body;
    body.velocity = c.v0;
    let mut b = ModelBuilder::new();
    b.add_rigid(body).unwrap();
    let mut model = b.finish().unwrap();
    let y0 = model.initial_state();
    let opts = Dopri5Options::uniform(y0.len(), 1e-11, 1e-13);
    let mut ode = Dopri5::new(&mut model, 0.0, &y0, opts).unwrap();
    (1..=c.samples())
        .map(|k| {
            let ts = k as f64 * SAMPLE_DT;
            while ode.t() < ts {
                ode.step(&mut model, ts).unwrap();
            }
            let y = ode.y();
            Sample {
                q: quat_from_slice(&y[3..7]),
                w_body: Vec3::new(y[10], y[11], y[12]),
                r: Vec3::new(y[0], y[1], y[2]),
            }
        })
        .collect()
}

fn quat_from_rapier(q: Rotation) -> Quat {
    let [x, y, z, w] = q.to_array();
    Quat::from_quaternion(nalgebra::Quaternion::new(w, x, y, z))
}

fn vector(v: &Vec3) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// rapier: the same body (no collider: mass properties given directly, principal frame = body
/// frame), no gravity, one substep per step of `dt`.
fn run_rapier(c: &Case, dt: f64, gyroscopic: bool) -> Vec<Sample> {
    let mut world = rp::PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    world.integration_parameters.num_solver_iterations = 1;
    let w0_world = Quat::from_scaled_axis(c.rot0) * c.w0_body;
    let body = rp::RigidBodyBuilder::dynamic()
        .additional_mass_properties(rp::MassProperties::new(Vector::ZERO, 1.0, vector(&c.inertia)))
        .rotation(vector(&c.rot0))
        .angvel(vector(&w0_world))
        .linvel(vector(&c.v0))
        .can_sleep(false)
        .gyroscopic_forces_enabled(gyroscopic);
    let h = world.insert_body(body);
    let per_sample = (SAMPLE_DT / dt).round() as usize;
    assert!((per_sample as f64 * dt - SAMPLE_DT).abs() < 1e-12, "dt must divide the sample interval");
    (0..c.samples())
        .map(|_| {
            for _ in 0..per_sample {
                world.step();
            }
            let rb = &world.bodies[h];
            let q = quat_from_rapier(*rb.rotation());
            let w = rb.angvel();
            let t = rb.translation();
            Sample {
                q,
                w_body: q.inverse_transform_vector(&Vec3::new(w.x, w.y, w.z)),
                r: Vec3::new(t.x, t.y, t.z),
            }
        })
        .collect()
}

/// rapier − raceway at every sample: angular velocity (body axes), orientation (rotation
/// vector, body axes), position.
struct Diff {
    w: Vec<Vec3>,
    rot: Vec<Vec3>,
    r: Vec<Vec3>,
}

fn diff(reference: &[Sample], other: &[Sample]) -> Diff {
    Diff {
        w: reference.iter().zip(other).map(|(a, b)| b.w_body - a.w_body).collect(),
        rot: reference.iter().zip(other).map(|(a, b)| (a.q.inverse() * b.q).scaled_axis()).collect(),
        r: reference.iter().zip(other).map(|(a, b)| b.r - a.r).collect(),
    }
}

fn max_norm(v: &[Vec3]) -> f64 {
    v.iter().map(|x| x.norm()).fold(0.0, f64::max)
}

/// max over the run of |2·d(dt/2) − d(dt)|: the Richardson-extrapolated difference.
fn richardson(coarse: &[Vec3], fine: &[Vec3]) -> f64 {
    coarse.iter().zip(fine).map(|(c, f)| (2.0 * f - c).norm()).fold(0.0, f64::max)
}

/// Euler's torque-free equations in principal axes, ω̇ = −I⁻¹(ω × Iω) (Landau & Lifshitz,
/// *Mechanics*, §36).
fn euler_rhs(i: &Vec3, w: &Vec3) -> Vec3 {
    -w.cross(&i.component_mul(w)).component_div(i)
}

/// Leading coefficient K of rapier's global angular-velocity error, |δω| ≈ K·dt, without the
/// amplification by the linearised flow. One rapier step maps ω to
///   ω + dt·ω̇ − ½dt²·ω·|ω × L|²/|L|² + O(dt³)
/// (the explicit momentum step, then the rescaling to |L|: |L − dt ω×L|² = |L|²(1 + dt²|ω×L|²/|L|²)
/// because ω×L ⊥ L), while the exact flow is ω + dt·ω̇ + ½dt²·ω̈. The local error is
/// ℓ = −½dt²(ω̈ + ω|ω×L|²/|L|²); summed over t_end/dt steps it gives K = ½·t_end·max|ω̈ + ω|ω×L|²/|L|²|
/// (HNW I, §II.3). ω̈ = −I⁻¹(ω̇ × Iω + ω × Iω̇) is evaluated along the reference trajectory.
fn first_order_coefficient(c: &Case, reference: &[Sample]) -> f64 {
    let i = &c.inertia;
    let mut m: f64 = 0.0;
    for s in reference {
        let w = s.w_body;
        let l = i.component_mul(&w);
        let wd = euler_rhs(i, &w);
        let wdd = -(wd.cross(&l) + w.cross(&i.component_mul(&wd))).component_div(i);
        let cap = w * w.cross(&l).norm_squared() / l.norm_squared();
        m = m.max((wdd + cap).norm());
    }
    0.5 * c.t_end * m
}

/// The reference must be far more accurate than rapier: torque-free motion conserves the
/// angular momentum in inertial axes and the kinetic energy (Landau & Lifshitz §36).
fn check_reference_conserves(c: &Case, reference: &[Sample]) {
    let l = |s: &Sample| s.q * c.inertia.component_mul(&s.w_body);
    let e = |s: &Sample| 0.5 * s.w_body.dot(&c.inertia.component_mul(&s.w_body));
    let q0 = Quat::from_scaled_axis(c.rot0);
    let l0 = q0 * c.inertia.component_mul(&c.w0_body);
    let e0 = 0.5 * c.w0_body.dot(&c.inertia.component_mul(&c.w0_body));
    for s in reference {
        assert!(
            (l(s) - l0).norm() < 1e-9 * l0.norm(),
            "raceway drifts in angular momentum: {} vs {}",
            l(s),
            l0
        );
        assert!((e(s) - e0).abs() < 1e-9 * e0, "raceway drifts in energy: {} vs {e0}", e(s));
    }
}

/// Run rapier at every dt in `DTS` and assert first-order convergence onto raceway.
/// Returns the max angular-velocity differences, for the caller's extra checks.
fn assert_first_order_agreement(name: &str, c: &Case) -> Vec<f64> {
    let reference = run_raceway(c);
    check_reference_conserves(c, &reference);
    let k = first_order_coefficient(c, &reference);
    let w_max = reference.iter().map(|s| s.w_body.norm()).fold(0.0, f64::max);
    let diffs: Vec<Diff> = DTS.iter().map(|&dt| diff(&reference, &run_rapier(c, dt, true))).collect();
    let e_w: Vec<f64> = diffs.iter().map(|d| max_norm(&d.w)).collect();
    let e_rot: Vec<f64> = diffs.iter().map(|d| max_norm(&d.rot)).collect();
    for (j, &dt) in DTS.iter().enumerate() {
        let e_r = max_norm(&diffs[j].r);
        eprintln!(
            "{name}: dt = {dt:.1e} s: max |δω| = {:.4e} rad/s (= {:.2}·K·dt, K = {k:.3} rad/s²), max |δθ| = {:.4e} rad, max |δr| = {e_r:.2e} m",
            e_w[j],
            e_w[j] / (k * dt),
            e_rot[j]
        );
        // Absolute size. |δω| ≤ A·K·dt: the local errors summed (K, above) times the
        // amplification A of the linearised Euler flow, O(1) on these bounded orbits
        // (measured: 2.0 next to the separatrix of the intermediate axis, 1.0 for the
        // symmetric top); A = 4 leaves a factor 2.
        assert!(
            e_w[j] <= 4.0 * k * dt,
            "{name}: |δω| = {:.3e} exceeds 4·K·dt = {:.3e}",
            e_w[j],
            4.0 * k * dt
        );
        // The orientation error δθ (body axes) obeys δθ̇ = δω − ω × δθ to first order and ω × δθ ⊥
        // δθ, so |δθ(t)| ≤ ∫|δω| ≤ t_end·max|δω|, plus rapier's own linearised rotation,
        // which lags by N·(θ − 2 atan(θ/2)) ≈ t_end·|ω|³dt²/12.
        let lag = c.t_end * w_max.powi(3) * dt * dt / 12.0;
        assert!(
            e_rot[j] <= c.t_end * e_w[j] + lag,
            "{name}: |δθ| = {:.3e} exceeds t_end·max|δω| + lag",
            e_rot[j]
        );
        // Constant velocity: x += v·dt is exact, only rounding remains.
        assert!(e_r < 1e-9, "{name}: position differs by {e_r:.3e} m");
    }
    for j in 0..DTS.len() - 1 {
        let (fine, coarse) = (&diffs[j + 1], &diffs[j]);
        let (rw, rq) = (richardson(&coarse.w, &fine.w), richardson(&coarse.rot, &fine.rot));
        eprintln!(
            "{name}: dt {:.1e} → {:.1e}: ratio |δω| {:.4}, |δθ| {:.4}; Richardson |2δω(dt/2) − δω(dt)| = {rw:.3e} rad/s ({:.2} % of |δω(dt/2)|), |2δθ(dt/2) − δθ(dt)| = {rq:.3e} rad ({:.2} %)",
            DTS[j],
            DTS[j + 1],
            e_w[j] / e_w[j + 1],
            e_rot[j] / e_rot[j + 1],
            100.0 * rw / e_w[j + 1],
            100.0 * rq / e_rot[j + 1]
        );
        // First order: halving dt halves the difference. 2 ± 10 %: the O(dt²) remainder is
        // ~1 % of the difference here (next assertion), so 10 % is loose yet excludes both
        // "no convergence" (ratio 1) and second order (ratio 4).
        for (what, ratio) in [("ω", e_w[j] / e_w[j + 1]), ("orientation", e_rot[j] / e_rot[j + 1])] {
            assert!(
                (1.8..=2.2).contains(&ratio),
                "{name}: {what} difference does not halve with dt: ratio {ratio:.3}"
            );
        }
        // Richardson: the first-order terms cancel, leaving O(dt²), whose size relative to
        // the first-order term is dt times a rate of the motion (|ω| ≈ 2–3 rad/s, a few
        // 1/s): ≈ 1 % at dt = 1e-3 s (measured 0.6–2.2 %). 10 % allows for that; a model that
        // differs from rapier's limit leaves an O(1) remainder.
        assert!(rw <= 0.1 * e_w[j + 1], "{name}: extrapolated ω difference {rw:.3e} is not second order");
        assert!(
            rq <= 0.1 * e_rot[j + 1],
            "{name}: extrapolated orientation difference {rq:.3e} is not second order"
        );
    }
    e_w
}

/// Torque-free tumbling of an asymmetric body (I = 1, 2, 3 kg m²) spun mostly about its
/// intermediate axis: the intermediate-axis (Dzhanibekov, "tennis racket") instability turns
/// it over once in the 10 s (≈ 3 rotations) of the run.
/// References: Euler's equations and the asymmetric top, Landau & Lifshitz, *Mechanics*, §§36–37; the instability,
/// Ashbaugh, Chicone & Cushman, "The twisting tennis racket", J. Dyn. Diff. Eq. 3 (1991) 67;
/// rapier's first-order scheme, HNW I §II.3 and the rapier source cited in the file header.
#[test]
fn intermediate_axis_tumbling_agrees_with_rapier_to_first_order() {
    let c = Case {
        inertia: Vec3::new(1.0, 2.0, 3.0),
        rot0: Vec3::new(0.3, -0.2, 0.5),
        w0_body: Vec3::new(0.1, 2.0, 0.1),
        v0: Vec3::new(0.3, 0.1, -0.2),
        t_end: 10.0,
    };
    let e_w = assert_first_order_agreement("tumbling", &c);
    // Negative control: without its gyroscopic term rapier keeps ω constant in inertial axes,
    // and the body never turns over (ω_y stays +2 rad/s where raceway reaches −2 rad/s). The
    // comparison above therefore genuinely exercises the ω × Iω term of raceway.
    let reference = run_raceway(&c);
    let no_gyro = max_norm(&diff(&reference, &run_rapier(&c, DTS[1], false)).w);
    eprintln!(
        "tumbling: rapier without gyroscopic term, dt = {:.1e} s: max |δω| = {no_gyro:.3} rad/s",
        DTS[1]
    );
    assert!(
        no_gyro > 100.0 * e_w[1],
        "dropping the gyroscopic term should change the motion grossly, got {no_gyro:.3e}"
    );
}

/// Free symmetric top (I₁ = I₂ = 2, I₃ = 3 kg m²): in body axes ω₃ is constant and (ω₁, ω₂)
/// turns at Ω = (I₃ − I₁)/I₁·ω₃ = 1.5 rad/s (Landau & Lifshitz, *Mechanics*, §33 free
/// symmetric top, and §36 Euler's equations). raceway is checked against that closed form, then rapier against raceway as above.
#[test]
fn symmetric_top_precession_agrees_with_closed_form_and_rapier() {
    let c = Case {
        inertia: Vec3::new(2.0, 2.0, 3.0),
        rot0: Vec3::new(0.3, -0.2, 0.5),
        w0_body: Vec3::new(0.5, 0.0, 3.0),
        v0: Vec3::new(0.3, 0.1, -0.2),
        t_end: 10.0,
    };
    let omega = (c.inertia.z - c.inertia.x) / c.inertia.x * c.w0_body.z;
    let reference = run_raceway(&c);
    for (k, s) in reference.iter().enumerate() {
        let t = (k + 1) as f64 * SAMPLE_DT;
        let exact = Vec3::new(0.5 * (omega * t).cos(), 0.5 * (omega * t).sin(), c.w0_body.z);
        // DOPRI5 at rtol 1e-11: the closed form to ~1e-12 rad/s (measured 1.4e-12).
        assert!((s.w_body - exact).norm() < 1e-9, "t = {t}: raceway ω = {} vs closed form {exact}", s.w_body);
    }
    assert_first_order_agreement("symmetric top", &c);
}

/// Spin about a principal axis (the major one, stable) plus drift: ω × Iω = 0, so rapier's
/// velocity update is exact and its only error is the linearised rotation update
/// q ← normalise((1, ω·dt/2) ⊗ q) of `integrate_linearized`, which turns by 2·atan(θ/2),
/// θ = |ω|·dt, per step instead of θ. After N steps rapier lags by exactly
/// N·(θ − 2 atan(θ/2)) ≈ t_end·|ω|³·dt²/12 about the spin axis (second order), and its
/// position x₀ + v·t is exact. References: rapier source cited in the header; the rotation
/// angle of a unit quaternion (cos φ, sin φ·n) is 2φ (e.g. Diebel, "Representing attitude:
/// Euler angles, unit quaternions, and rotation vectors", Stanford, 2006). This checks the frame conventions (body vs inertial ω, quaternion order,
/// initial orientation) with a tolerance of 1e-4 of a predicted, non-zero difference.
#[test]
fn principal_axis_spin_with_drift_matches_rapier_rotation_lag() {
    let c = Case {
        inertia: Vec3::new(1.0, 2.0, 3.0),
        rot0: Vec3::new(0.3, -0.2, 0.5),
        w0_body: Vec3::new(0.0, 0.0, 3.0),
        v0: Vec3::new(0.3, 0.1, -0.2),
        t_end: 10.0,
    };
    let reference = run_raceway(&c);
    for &dt in &DTS[..2] {
        let d = diff(&reference, &run_rapier(&c, dt, true));
        let theta = c.w0_body.z * dt;
        for (k, rot) in d.rot.iter().enumerate() {
            let steps = ((k + 1) as f64 * SAMPLE_DT / dt).round();
            let lag = steps * (theta - 2.0 * (theta / 2.0).atan());
            let expected = Vec3::new(0.0, 0.0, -lag);
            // raceway's own orientation error is ~1e-11 rad; the prediction is exact.
            assert!(
                (rot - expected).norm() <= 1e-4 * lag + 1e-10,
                "dt = {dt}, sample {k}: δθ = {rot} vs predicted {expected}"
            );
        }
        let (e_w, e_r) = (max_norm(&d.w), max_norm(&d.r));
        eprintln!(
            "principal spin: dt = {dt:.1e} s: final lag {:.6e} rad (predicted {:.6e}), max |δω| = {e_w:.2e} rad/s, max |δr| = {e_r:.2e} m",
            -d.rot.last().unwrap().z,
            (c.t_end / dt).round() * (theta - 2.0 * (theta / 2.0).atan())
        );
        // Both integrate a constant ω and v: only rounding differs.
        assert!(e_w < 1e-9, "dt = {dt}: body-axis ω differs by {e_w:.3e} rad/s");
        assert!(e_r < 1e-9, "dt = {dt}: position differs by {e_r:.3e} m");
    }
}
