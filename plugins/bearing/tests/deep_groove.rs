//! The deep-groove ball bearing (`geometry.radial_clearance`) against Harris' closed forms
//! (*Rolling Bearing Analysis*, ch. 2 and 7; physics-notes §2.1, notes-2 §1.4): the free contact
//! angle from the clearance, the contact angle under an axial load (either way), the radial load
//! zone and radial stiffness with clearance (Sjoväll's integral). The closed forms are written
//! again here, not through the model's code. Bearing: a 209-size deep-groove bearing (Z = 9,
//! D = 12.7 mm, d_m = 65 mm, f_i = f_o = 0.52, P_d = 15 µm; Harris' example bearing).

use raceway_bearing::geometry::{BearingGeometry, GeometrySpec};
use raceway_bearing::quasistatic::{JonesHarris, JonesHarrisOptions, Operating, RingDof};
use raceway_bearing::spring::SpringModel;
use raceway_core::units::Length;
use raceway_tribology::hertz::HertzMethod;
use std::f64::consts::PI;

const Z: usize = 9;
const D: f64 = 12.7e-3;
const PD: f64 = 15e-6;

fn bearing(pd: f64) -> BearingGeometry {
    let spec = GeometrySpec {
        ball_count: Z,
        ball_diameter: Length::si(D),
        pitch_diameter: Length::si(65e-3),
        contact_angle: None,
        diametral_clearance: None,
        radial_clearance: Some(Length::si(pd)),
        inner_conformity: 0.52,
        outer_conformity: 0.52,
        inner_race_clearance: None,
        outer_race_clearance: None,
        inner_shoulder_diameter: None,
        outer_shoulder_diameter: None,
    };
    BearingGeometry::new(&spec, None, None, None, None, HertzMethod::Exact).unwrap()
}

fn at_rest() -> JonesHarrisOptions {
    JonesHarrisOptions { centrifugal: false, gyroscopic: false, ..Default::default() }
}

/// Harris: F_a/(Z K_n A0^1.5) = sin α (cos α0/cos α − 1)^1.5, solved for α by bisection.
fn harris_axial_angle(fa: f64, k_n: f64, a0: f64, alpha0: f64) -> f64 {
    let lhs = fa / (Z as f64 * k_n * a0.powf(1.5));
    let f = |a: f64| a.sin() * (alpha0.cos() / a.cos() - 1.0).powf(1.5) - lhs;
    let (mut lo, mut hi) = (alpha0, 80f64.to_radians());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 { hi = mid } else { lo = mid }
    }
    0.5 * (lo + hi)
}

/// Sjoväll: F_r = Z K_n (δ_r − P_d/2)^1.5 J_r(ε), ε = ½(1 − P_d/(2δ_r)), J_r by Simpson's rule.
fn sjovall_radial_load(dr: f64, k_n: f64, pd: f64) -> f64 {
    let eps = 0.5 * (1.0 - pd / (2.0 * dr));
    let psi_l = (1.0 - 2.0 * eps).acos();
    let n = 20000;
    let h = 2.0 * psi_l / n as f64;
    let g = |p: f64| (1.0 - (1.0 - p.cos()) / (2.0 * eps)).max(0.0).powf(1.5) * p.cos();
    let mut s = g(-psi_l) + g(psi_l);
    for i in 1..n {
        s += g(-psi_l + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    let jr = s * h / 3.0 / (2.0 * PI);
    Z as f64 * k_n * (dr - 0.5 * pd).powf(1.5) * jr
}

/// The free contact angle cos α0 = 1 − P_d/(2A0) and the axial play P_e = 2 A0 sin α0: pushed
/// axially by P_e/2 (either way) from the centred position, every ball just touches at ±α0.
#[test]
fn free_contact_angle_from_the_clearance() {
    let g = bearing(PD);
    let a0 = (0.52 + 0.52 - 1.0) * D;
    let alpha0 = (1.0 - PD / (2.0 * a0)).acos();
    let dg = g.deep_groove.expect("a deep-groove bearing");
    println!(
        "measured: α0 = {:.4}°, P_e = {:.4} µm",
        dg.free_contact_angle.to_degrees(),
        dg.axial_play * 1e6
    );
    assert!((dg.free_contact_angle - alpha0).abs() < 1e-12);
    assert!((g.axial_play() - 2.0 * a0 * alpha0.sin()).abs() < 1e-15);
    let spring = SpringModel::new(&g, 1.0);
    for sign in [1.0, -1.0] {
        let q = [sign * 0.5 * g.axial_play(), 0.0, 0.0, 0.0, 0.0];
        let (delta, alpha) = spring.ball(&q, 0.3);
        assert!(delta.abs() < 1e-15, "{delta}");
        assert!((alpha - sign * alpha0).abs() < 1e-9, "{alpha}");
    }
    // centred: a radial gap P_d/2 all round, nothing loaded
    let (delta, _) = spring.ball(&[0.0; 5], 1.0);
    assert!((delta + 0.5 * PD).abs() < 1e-15);
}

/// The contact angle under a pure axial load: the spring (one constant K_n, as Harris' formula)
/// to 1e-9, Jones–Harris at rest (each contact's K at its own angle) within 1 %, and the ring's
/// axial shift A0 cos α0 tan α; the same mirrored for thrust the other way.
#[test]
fn contact_angle_under_axial_load() {
    let g = bearing(PD);
    let a0 = g.centre_distance;
    let alpha0 = g.deep_groove.unwrap().free_contact_angle;
    let jh = JonesHarris::new(g.clone(), 1.0, at_rest());
    let k_n = SpringModel::new(&g, 1.0).k_n;
    for fa in [500.0, 2000.0, 8000.0] {
        let harris = harris_axial_angle(fa, k_n, a0, alpha0);
        for sign in [1.0, -1.0] {
            let s = jh.solve(&Operating::axial(sign * fa, 0.0)).unwrap();
            let b = &s.balls[0];
            let shift = a0 * alpha0.cos() * harris.tan();
            println!(
                "measured: F_a {:+.0} N: α {:.4}° (Harris {:.4}°), u_x {:.4} µm (Harris {:.4}), Q {:.2} N",
                sign * fa,
                b.contact_angle_inner.to_degrees(),
                sign * harris.to_degrees(),
                s.ring_displacement[0] * 1e6,
                sign * shift * 1e6,
                b.load_inner
            );
            assert!((b.contact_angle_inner / (sign * harris) - 1.0).abs() < 0.01);
            assert!((s.ring_displacement[0] / (sign * shift) - 1.0).abs() < 0.01);
            assert!((Z as f64 * b.load_inner * b.contact_angle_inner.sin() - sign * fa).abs() < 1e-6 * fa);
            // every ball alike, no radial or tilt displacement
            assert!(s.balls.iter().all(|x| (x.load_inner - b.load_inner).abs() < 1e-6 * b.load_inner));
            assert!(s.ring_displacement[1..].iter().all(|v| v.abs() < 1e-12), "{:?}", s.ring_displacement);
        }
        // the spring with Harris' constant K_n: the closed form exactly
        let spring = SpringModel::new(&g, 1.0);
        let shift = a0 * alpha0.cos() * harris.tan();
        let f = spring.evaluate(&[shift, 0.0, 0.0, 0.0, 0.0], 0.0).force[0];
        assert!((f + fa).abs() < 1e-8 * fa, "{f}");
    }
}

/// Radial load with clearance: the load zone and radial stiffness of Sjoväll's integral
/// (F_r = Z K_n (δ_r − P_d/2)^1.5 J_r(ε)) within 1 % (the discrete balls against the
/// integral), and exactly the discrete sum Σ K_n (δ_r cos ψ − P_d/2)^1.5 cos ψ; with zero
/// clearance Q_max = F_r/(Z J_r(½)) = 4.37 F_r/Z and k_r = 1.5 F_r/δ_r. The axial DOF is free and
/// unloaded: a deep groove takes a pure radial load (an angular-contact bearing refuses it).
#[test]
fn radial_load_and_radial_stiffness() {
    for pd in [PD, 0.0] {
        let g = bearing(pd);
        let jh = JonesHarris::new(g.clone(), 1.0, at_rest());
        let k_n = SpringModel::new(&g, 1.0).k_n;
        let fr = 4000.0;
        let op = Operating {
            speed: 0.0,
            dofs: [
                RingDof::Force(0.0),
                RingDof::Force(fr),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
            ],
        };
        let s = jh.solve(&op).unwrap();
        let dr = s.ring_displacement[1];
        // the discrete sum at the model's δ_r (ball 0 on the load line ψ = 0: +y)
        let discrete: f64 = (0..Z)
            .map(|j| {
                let psi = 2.0 * PI * j as f64 / Z as f64;
                let d = dr * psi.cos() - 0.5 * pd;
                if d > 0.0 { k_n * d.powf(1.5) * psi.cos() } else { 0.0 }
            })
            .sum();
        let integral = sjovall_radial_load(dr, k_n, pd);
        let h = 1e-3 * dr;
        let k_closed =
            (sjovall_radial_load(dr + h, k_n, pd) - sjovall_radial_load(dr - h, k_n, pd)) / (2.0 * h);
        let k_model = s.stiffness[1][1];
        let qmax = s.balls.iter().map(|b| b.load_inner).fold(0.0, f64::max);
        println!(
            "measured: P_d {:.0} µm: δ_r {:.4} µm, F_r(integral at δ_r) {:.1} N, k_r {:.4e} N/m (closed form {:.4e}), Q_max {:.1} N = {:.3} F_r/Z, u_x {:.2e} m",
            pd * 1e6,
            dr * 1e6,
            integral,
            k_model,
            k_closed,
            qmax,
            qmax * Z as f64 / fr,
            s.ring_displacement[0]
        );
        assert!(s.ring_displacement[0].abs() < 1e-12, "{:?}", s.ring_displacement);
        assert!((discrete - fr).abs() < 1e-6 * fr, "{discrete}");
        assert!((integral / fr - 1.0).abs() < 0.01, "{integral}");
        assert!((k_model / k_closed - 1.0).abs() < 0.01, "{k_model} {k_closed}");
        if pd == 0.0 {
            assert!((k_model / (1.5 * fr / dr) - 1.0).abs() < 0.01);
            assert!((qmax / (4.37 * fr / Z as f64) - 1.0).abs() < 0.01, "{qmax}");
        }
    }
}

/// The life of a radially loaded deep-groove bearing against its radial clearance, positive
/// (play) to negative (interference): the ISO/TS 16281 reference life from the Jones–Harris
/// loads at rest under F_r = 4 kN. The load zone widens as the clearance closes, and an
/// interference first spreads it further and then loads every ball more: the life is highest at
/// a small negative clearance, as Harris (*Rolling Bearing Analysis*, ch. 7 and 11) and
/// Oswald, Zaretsky & Poplawski (NASA TM-2012-217115) report. Regression values: VALIDATION.md.
#[test]
fn life_against_radial_clearance_peaks_at_a_small_interference() {
    use raceway_bearing::rating_life::{LifeSpec, bearing_life};
    let fr = 4000.0;
    let life = |pd: f64| {
        let g = bearing(pd);
        let jh = JonesHarris::new(g.clone(), 1.0, at_rest());
        let dofs = [
            RingDof::Force(0.0),
            RingDof::Force(0.0),
            RingDof::Force(-fr),
            RingDof::Force(0.0),
            RingDof::Force(0.0),
        ];
        let s = jh.solve(&Operating { speed: 0.0, dofs }).unwrap_or_else(|e| panic!("P_d {pd}: {e}"));
        let loaded = s.balls.iter().filter(|b| b.load_inner > 1e-6).count();
        (bearing_life(&g, &s, &LifeSpec::default()).unwrap().reference_rating_life_mrev, loaded)
    };
    let pds = [
        40e-6, 20e-6, 10e-6, 0.0, -5e-6, -10e-6, -12.5e-6, -15e-6, -17.5e-6, -20e-6, -22.5e-6, -30e-6, -40e-6,
    ];
    let lives: Vec<(f64, usize)> = pds.iter().map(|&p| life(p)).collect();
    for (p, (l, n)) in pds.iter().zip(&lives) {
        println!("measured: P_d {:+.1} µm: L10r {l:.1} Mrev, {n} balls loaded", p * 1e6);
    }
    let best = (0..pds.len()).max_by(|&i, &j| lives[i].0.total_cmp(&lives[j].0)).unwrap();
    // the optimum is an interference, smaller than the radial deflection at zero clearance
    // (30.2 µm at 4 kN, `radial_load_zone_and_stiffness`): here −17.5 µm, 6 balls loaded
    assert_eq!(pds[best], -17.5e-6, "optimum at {} µm", pds[best] * 1e6);
    // play and heavy interference both lose against the optimum; heavy interference falls
    // below zero clearance
    assert!(lives[0].0 < 0.7 * lives[best].0 && lives[12].0 < lives[3].0, "{lives:?}");
    // regression values (Mrev) at 40 µm play, zero, the optimum and 40 µm interference
    for (k, want) in [(0, 409.7), (3, 546.4), (8, 601.8), (12, 259.3)] {
        assert!((lives[k].0 / want - 1.0).abs() < 1e-3, "{k}: {}", lives[k].0);
    }
}
