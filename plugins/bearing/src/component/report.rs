//! What the `angular_contact_ball_bearing` component reports as its quasi-static operating point
//! (`Component::operating_point`, printed by `raceway quasistatic`), as JSON and as a table:
//!
//! Jones–Harris (the default): {"name", "control" (the raceway control used: "outer", "inner"
//! or "jones"), "ring_displacement": {"axial_m", "radial_y_m", "radial_z_m", "tilt_y_rad",
//! "tilt_z_rad"}, "stiffness": 5×5, "cage_speed_rad_s", "balls": [{"azimuth_deg",
//! "load_inner_n", "load_outer_n", "contact_angle_inner_deg", "contact_angle_outer_deg",
//! "orbital_speed_rad_s", "spin_speed_rad_s", "film_central_inner_m", "film_minimum_inner_m",
//! "film_central_outer_m", "film_minimum_outer_m", "spin_to_roll_inner", "spin_to_roll_outer",
//! "outer_control" (this ball's controlling race is the outer), "peak_pressure_inner_pa",
//! "peak_pressure_outer_pa", "semi_axes_inner_m", "semi_axes_outer_m" ([a, b] of the Hertz
//! ellipse)}], "life": {...},
//! "friction": {...}, "life_friction_note"}, and for a deep-groove bearing only "deep_groove":
//! {"radial_clearance_m", "free_contact_angle_deg" (from the clearance), "axial_play_m"} (life and friction: [`QuasiStaticOutputs`],
//! docs/life-friction.md; null when not rated, the note says why). The films are the
//! Hamrock–Dowson central and minimum films (notes §4.1, isothermal, fully flooded, pure
//! rolling) of each contact at its load and entrainment speed with the bearing's lubricant, null
//! for an unloaded contact, 0 at rest; `spin_to_roll_*` is ω_s/ω_roll of the ball relative to
//! that ring (spin about the contact normal from the ball centre into the ring, signed, over the
//! rolling speed; 0 at rest; 0 at the controlling race under outer or inner control), both from
//! [`crate::ball_contacts`].
//!
//! With `--traction`, a dynamic bearing under a pure axial load is solved instead without a
//! raceway-control hypothesis, its friction from the scene's traction law
//! ([`crate::traction_equilibrium`]): {"name", "shaft_speed_rad_s", "axial_load_n",
//! "ring_axial_displacement_m", "orbital_speed_rad_s", "ball_angular_velocity_rad_s": [axial,
//! radial, tangential], "pitch_angle_deg", "gyroscopic_moment_n_m", "inner_share", "inner": {...},
//! "outer": {...}} with per contact "load_n", "contact_angle_deg", "traction_n" and "moment_n_m"
//! (axial, radial, tangential components on the ball). β and M_g have Jones–Harris' signs; the
//! pitch and the share are null at rest.

use super::QuasiStaticOutputs;
use crate::QuasiStaticSolution;
use crate::geometry::BearingGeometry;
use crate::quasistatic::RacewayControl;
use crate::traction_equilibrium::{TractionContact, TractionEquilibrium};
use raceway_core::model::Frequency;
use serde_json::{Value, json};

/// `writeln!` into a `String` (which cannot fail).
macro_rules! put {
    ($out:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($arg)*);
    }};
}

pub(super) fn bearing_json(
    name: &str,
    s: &QuasiStaticSolution,
    control: RacewayControl,
    extra: &QuasiStaticOutputs,
    g: &BearingGeometry,
) -> Value {
    let q = s.ring_displacement;
    let mut v = json!({
        "life": extra.life,
        "friction": extra.friction,
        "life_friction_note": extra.note,
        "name": name,
        "control": control,
        "ring_displacement": {
            "axial_m": q[0], "radial_y_m": q[1], "radial_z_m": q[2], "tilt_y_rad": q[3], "tilt_z_rad": q[4]
        },
        "stiffness": s.stiffness.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
        "cage_speed_rad_s": s.cage_speed,
        "balls": s.balls.iter().map(|b| json!({
            "azimuth_deg": b.azimuth.to_degrees(),
            "load_inner_n": b.load_inner,
            "load_outer_n": b.load_outer,
            "contact_angle_inner_deg": b.contact_angle_inner.to_degrees(),
            "contact_angle_outer_deg": b.contact_angle_outer.to_degrees(),
            "orbital_speed_rad_s": b.orbital_speed,
            "spin_speed_rad_s": b.spin_speed,
            "film_central_inner_m": b.film_central_inner,
            "film_minimum_inner_m": b.film_minimum_inner,
            "film_central_outer_m": b.film_central_outer,
            "film_minimum_outer_m": b.film_minimum_outer,
            "spin_to_roll_inner": b.spin_to_roll_inner,
            "spin_to_roll_outer": b.spin_to_roll_outer,
            "outer_control": b.outer_control,
            "peak_pressure_inner_pa": b.peak_pressure_inner,
            "peak_pressure_outer_pa": b.peak_pressure_outer,
            "semi_axes_inner_m": [b.semi_axes_inner.0, b.semi_axes_inner.1],
            "semi_axes_outer_m": [b.semi_axes_outer.0, b.semi_axes_outer.1],
        })).collect::<Vec<_>>(),
    });
    if let Some(d) = g.deep_groove {
        v["deep_groove"] = json!({
            "radial_clearance_m": d.radial_clearance,
            "free_contact_angle_deg": d.free_contact_angle.to_degrees(),
            "axial_play_m": d.axial_play,
        });
    }
    v
}

pub(super) fn table_text(name: &str, s: &QuasiStaticSolution, extra: &QuasiStaticOutputs) -> String {
    let mut out = String::new();
    let q = s.ring_displacement;
    put!(
        out,
        "bearing {name} at {:.1} rpm: cage {:.3} rad/s ({:.3} Hz)",
        s.shaft_speed * 30.0 / std::f64::consts::PI,
        s.cage_speed,
        s.cage_speed / (2.0 * std::f64::consts::PI)
    );
    out.push_str(&ring_displacement_line(&q));
    put!(
        out,
        "  {:>8} {:>10} {:>10} {:>9} {:>9} {:>12} {:>12} {:>9} {:>9}",
        "ψ (deg)",
        "Q_i (N)",
        "Q_o (N)",
        "α_i (°)",
        "α_o (°)",
        "ω_m (rad/s)",
        "ω_B (rad/s)",
        "p_i (GPa)",
        "control"
    );
    for b in &s.balls {
        put!(
            out,
            "  {:>8.2} {:>10.3} {:>10.3} {:>9.3} {:>9.3} {:>12.3} {:>12.3} {:>9.3} {:>9}",
            b.azimuth.to_degrees(),
            b.load_inner,
            b.load_outer,
            b.contact_angle_inner.to_degrees(),
            b.contact_angle_outer.to_degrees(),
            b.orbital_speed,
            b.spin_speed,
            b.peak_pressure_inner * 1e-9,
            if b.outer_control { "outer" } else { "inner" }
        );
    }
    put!(out, "  stiffness (N/m, N/rad, N m/rad; order u_x, u_y, u_z, θ_y, θ_z):");
    for r in &s.stiffness {
        put!(out, "    {}", r.iter().map(|v| format!("{v:>12.4e}")).collect::<Vec<_>>().join(" "));
    }
    life_friction_text(&mut out, extra);
    out
}

/// The life and friction lines of the table (docs/life-friction.md).
fn life_friction_text(out: &mut String, extra: &QuasiStaticOutputs) {
    if let Some(l) = &extra.life {
        put!(
            out,
            "  life: C {:.0} N, C0 {:.0} N, P {:.1} N (F_r {:.1}, F_a {:.1}); L10 {:.4e} Mrev = {:.4e} h; κ {:.3}, e_C {:.2}, a_ISO {:.3}, L_nm {:.4e} Mrev; reference (ISO/TS 16281) {:.4e} Mrev = {:.4e} h",
            l.dynamic_load_rating_n,
            l.static_load_rating_n,
            l.equivalent_load_n,
            l.radial_load_n,
            l.axial_load_n,
            l.basic_rating_life_mrev,
            l.basic_rating_life_h,
            l.viscosity_ratio,
            l.modified.contamination_factor,
            l.a_iso,
            l.modified_rating_life_mrev,
            l.reference_rating_life_mrev,
            l.reference_rating_life_h
        );
    }
    if let Some(f) = &extra.friction {
        let p = &f.parts;
        put!(
            out,
            "  friction: {:.4} N m, {:.2} W = spin/sliding {:.2} + rolling resistance {:.2} + drag {:.2} + cage land {:.2} + pocket {:.2} W; heat: inner ring {:.2}, outer ring {:.2}, balls {:.2}, oil {:.2} W",
            f.torque_n_m,
            f.power_w,
            p.spin_sliding_w,
            p.rolling_resistance_w,
            p.drag_w,
            p.cage_land_w,
            p.ball_pocket_w,
            f.heat.inner_ring_w,
            f.heat.outer_ring_w,
            f.heat.elements_w,
            f.heat.oil_w
        );
        let skf =
            f.skf.map_or("no SKF estimate (give friction.bore and friction.outside_diameter)".into(), |k| {
                format!("SKF model {:.4} N m", k.torque_n_m)
            });
        put!(
            out,
            "  friction estimates (independent): Palmgren {:.4} N m (M0 {:.4}, M1 {:.4}); {skf}",
            f.palmgren.torque_n_m,
            f.palmgren.m0_n_m,
            f.palmgren.m1_n_m
        );
    }
    if let Some(n) = &extra.note {
        put!(out, "  {n}");
    }
}

fn contact_json(c: &TractionContact) -> Value {
    json!({
        "load_n": c.load,
        "contact_angle_deg": c.contact_angle.to_degrees(),
        "traction_n": c.traction,
        "moment_n_m": c.moment,
    })
}

pub(super) fn traction_json(name: &str, t: &TractionEquilibrium) -> Value {
    json!({
        "name": name,
        "shaft_speed_rad_s": t.shaft_speed,
        "axial_load_n": t.axial_load,
        "ring_axial_displacement_m": t.ring_displacement,
        "orbital_speed_rad_s": t.orbital_speed,
        "ball_angular_velocity_rad_s": t.ball_angular_velocity,
        "pitch_angle_deg": t.pitch_angle.map(f64::to_degrees),
        "gyroscopic_moment_n_m": t.gyroscopic_moment,
        "inner_share": t.inner_share,
        "inner": contact_json(&t.inner),
        "outer": contact_json(&t.outer),
    })
}

pub(super) fn traction_text(name: &str, t: &TractionEquilibrium) -> String {
    let mut out = String::new();
    put!(
        out,
        "bearing {name} at {:.1} rpm, {:.1} N axial, friction from the traction law (no raceway control):",
        t.shaft_speed * 30.0 / std::f64::consts::PI,
        t.axial_load
    );
    let pitch =
        t.pitch_angle.map_or("none (the ball does not spin)".into(), |b| format!("{:.3}°", b.to_degrees()));
    put!(
        out,
        "  cage {:.3} rad/s; ring axial displacement {:.4} µm; ball Ω (axial, radial, tangential) {:.2}, {:.2}, {:.2} rad/s, spin-axis pitch β {pitch}",
        t.orbital_speed,
        t.ring_displacement * 1e6,
        t.ball_angular_velocity[0],
        t.ball_angular_velocity[1],
        t.ball_angular_velocity[2],
    );
    match t.inner_share {
        Some(share) => put!(
            out,
            "  gyroscopic moment M_g {:.4e} N m, reacted {:.1} % at the inner contact and {:.1} % at the outer",
            t.gyroscopic_moment,
            100.0 * share,
            100.0 * (1.0 - share)
        ),
        None => put!(out, "  no gyroscopic moment (at rest)"),
    }
    for (race, c) in [("inner", &t.inner), ("outer", &t.outer)] {
        put!(
            out,
            "  {race}: Q {:.3} N, α {:.4}°, traction (axial, radial, tangential) {:.4}, {:.4}, {:.4} N",
            c.load,
            c.contact_angle.to_degrees(),
            c.traction[0],
            c.traction[1],
            c.traction[2]
        );
    }
    out
}

/// The table line of an inner-ring displacement (u_x, u_y, u_z in µm; θ_y, θ_z in rad), ending
/// in `\n`. Shared by the rolling-element plugins' tables.
pub fn ring_displacement_line(q: &[f64; 5]) -> String {
    format!(
        "  ring displacement: axial {:.4} µm, radial y {:.4} µm, z {:.4} µm, tilt y {:.4e} rad, z {:.4e} rad\n",
        q[0] * 1e6,
        q[1] * 1e6,
        q[2] * 1e6,
        q[3],
        q[4]
    )
}

/// The characteristic frequencies at an operating point of a bearing of `z` rolling elements
/// (`element`: "ball", "roller") whose cage (orbit) speed is `cage` (rad/s) with the inner
/// ring at `shaft` (rad/s) and the outer ring fixed: the cage frequency f_c, the
/// varying-compliance (and outer element-pass) frequency Z f_c, marked, and the inner
/// element-pass frequency Z (f_s − f_c). The cage speed is the solution's, so the contact
/// angles are the operating ones, not the free one. `how` ends each description. Shared by
/// the rolling-element plugins.
pub fn pass_frequencies(z: usize, shaft: f64, cage: f64, element: &str, how: &str) -> Vec<Frequency> {
    let tau = std::f64::consts::TAU;
    let (f_s, f_c, z) = (shaft / tau, cage / tau, z as f64);
    let f = |label: &str, hz: f64, what: &str, mark: bool| Frequency {
        label: label.into(),
        hz,
        what: format!("{what} {how}"),
        mark,
    };
    vec![
        f("f_c", f_c, "cage frequency", false),
        f("f_VC", z * f_c, "varying-compliance frequency Z f_c", true),
        f(
            "BPFI",
            z * (f_s - f_c),
            &format!("{element}-pass frequency of the inner race Z (f_s − f_c)"),
            false,
        ),
    ]
}

/// The operating contact angles of a solution, for the frequencies' descriptions.
pub(super) fn operating_angles(s: &QuasiStaticSolution) -> String {
    let range = |a: &dyn Fn(&crate::quasistatic::BallSolution) -> f64| {
        let v: Vec<f64> = s.balls.iter().map(|b| a(b).to_degrees()).collect();
        let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(*x), h.max(*x)));
        if hi - lo < 0.005 { format!("{lo:.2}°") } else { format!("{lo:.2}–{hi:.2}°") }
    };
    format!(
        "of the Jones–Harris solution at {:.1} rpm (operating contact angles: inner {}, outer {})",
        s.shaft_speed * 30.0 / std::f64::consts::PI,
        range(&|b| b.contact_angle_inner),
        range(&|b| b.contact_angle_outer)
    )
}
