//! Penalty contact between parry3d shapes: a ball on a floor.

use crate::common;

use common::{integrate, load};

/// A 10 mm, 0.1 kg ball above a floor (ground half-space), Hertz-like force k·δ^1.5.
fn ball_on_floor(z0_mm: f64, vx: f64, wy: f64, damping: &str, friction: f64, duration: f64) -> String {
    let (m, r) = (0.1f64, 0.01f64);
    let i = 0.4 * m * r * r;
    format!(
        r#"
[simulation]
duration = "{duration} s"

[[component]]
type = "rigid_body"
name = "ball"
mass = "{m} kg"
inertia = ["{i:e} kg m^2", "{i:e} kg m^2", "{i:e} kg m^2"]
position = ["0 m", "0 m", "{z0_mm} mm"]
velocity = ["{vx} m/s", "0 m/s", "0 m/s"]
angular_velocity = ["0 rad/s", "{wy} rad/s", "0 rad/s"]

[[element]]
type = "gravity"

[[element]]
type = "penalty_contact"
name = "floor"
a = "ground"
b = "ball"
shape_a = {{ kind = "half_space", normal = [0.0, 0.0, 1.0] }}
shape_b = {{ kind = "ball", radius = "{r} m" }}
stiffness = "1e8 N/m^1.5"
exponent = 1.5
damping = "{damping}"
friction = {friction}
slip_velocity = "1e-5 m/s"
"#
    )
}

#[test]
fn ball_comes_to_rest_at_the_static_penetration() {
    // Reference: at rest k·δ^1.5 = m·g ⇒ δ = (m g / k)^(2/3). Tolerance 1e-4 of δ.
    let s = load(&ball_on_floor(12.0, 0.0, 0.0, "20 N s/m", 0.0, 1.0));
    let (_, y, _) = integrate(&s, 0.1, |_, _, _| {});
    let delta = (0.1 * 9.80665 / 1e8f64).powf(2.0 / 3.0);
    let z_expected = 0.01 - delta;
    eprintln!("measured: rest height error {:.3e} of δ = {delta:.4e} m", (y[2] - z_expected).abs() / delta);
    assert!(
        (y[2] - z_expected).abs() < 1e-4 * delta,
        "rest height {} vs {z_expected} (δ = {delta:.4e} m)",
        y[2]
    );
}

#[test]
fn undamped_bounces_conserve_energy() {
    // Reference: without damping or friction the contact force is conservative, with
    // potential k·δ^2.5/2.5; kinetic + gravity + contact energy is constant. Several bounces
    // from 2 mm above the floor. Tolerance 1e-6 relative.
    let s = load(&ball_on_floor(12.0, 0.0, 0.0, "0 N s/m", 0.0, 0.3).replace("duration = \"0.3 s\"", "duration = \"0.3 s\"\nrtol = 1e-11\natol = { length = \"1e-14 m\", velocity = \"1e-12 m/s\", angular_velocity = \"1e-10 rad/s\" }"));
    let mut e0 = None;
    let mut worst = 0.0f64;
    let mut contacts = 0;
    let mut was_in = false;
    integrate(&s, 1e-4, |t, y, model| {
        let e = model.energy(t, y).total();
        let e0 = *e0.get_or_insert(e);
        worst = worst.max((e - e0).abs() / e0.abs());
        let inside = y[2] < 0.01;
        if inside && !was_in {
            contacts += 1;
        }
        was_in = inside;
    });
    assert!(contacts >= 3, "expected several bounces, saw {contacts}");
    eprintln!("measured: {contacts} bounces, energy drift {worst:.3e}");
    assert!(worst < 1e-6, "energy drift {worst:.3e}");
}

#[test]
fn sliding_ball_ends_up_rolling_at_five_sevenths_of_its_speed() {
    // Reference: a sphere launched sliding without spin on a floor with Coulomb friction
    // rolls after t = 2v0/(7μg) at v = 5/7·v0 (angular momentum about the contact point is
    // conserved). Regularised friction leaves a creep of order the slip velocity (1e-5 m/s).
    // Tolerance 0.1 %.
    let delta = (0.1 * 9.80665 / 1e8f64).powf(2.0 / 3.0);
    let z0 = (0.01 - delta) * 1e3;
    let s = load(&ball_on_floor(z0, 1.0, 0.0, "5 N s/m", 0.3, 0.3));
    let (_, y, _) = integrate(&s, 0.01, |_, _, _| {});
    let (vx, wy) = (y[7], y[11]);
    eprintln!("measured: final speed {vx:.6} m/s (analytic {:.6}), ω r {:.6}", 5.0 / 7.0, wy * 0.01);
    assert!((vx - 5.0 / 7.0).abs() < 1e-3 * 5.0 / 7.0, "final speed {vx}, expected {}", 5.0 / 7.0);
    // rolling without slip: v = ω r (ω about +y for motion along +x with the floor below)
    assert!((wy * 0.01 - vx).abs() < 1e-3 * vx, "ω r = {} vs v = {vx}", wy * 0.01);
}
