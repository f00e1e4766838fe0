//! Validation of the quasi-static cylindrical roller bearing against physics-notes-2 §1 (its
//! check script's test vectors) and independent calculations written here: Stribeck–Harris
//! Q_max = 4.08 F_r/Z, the Sjoväll/Harris J_r(ε) integral, the analytic stiffness against
//! central differences, centrifugal loading, profiles under tilt, flange thrust, scene errors.

use raceway_bearing::quasistatic::{Operating, RingDof};
use raceway_roller::RollerBearingComponent;
use raceway_roller::model::RollerModel;
use std::f64::consts::PI;

/// CRB-70 (notes-2): Z = 15, D = l = 10 mm, d_m = 70 mm, steel, `extra` appended to the table.
fn crb70(pd_um: f64, profile: &str, extra: &str) -> RollerBearingComponent {
    let text = format!(
        r#"name = "crb"
{extra}
[geometry]
roller_count = 15
roller_diameter = "10 mm"
roller_length = "10 mm"
pitch_diameter = "70 mm"
diametral_clearance = "{pd_um} um"
profile = {profile}
"#
    );
    toml::from_str(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn radial(fy: f64, speed: f64) -> Operating {
    Operating {
        speed,
        dofs: [
            RingDof::Force(0.0),
            RingDof::Force(fy),
            RingDof::Force(0.0),
            RingDof::Force(0.0),
            RingDof::Force(0.0),
        ],
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn qmax(s: &raceway_roller::RollerSolution) -> f64 {
    s.rollers.iter().map(|r| r.load_inner).fold(0.0, f64::max)
}

/// J_r(ε) and J_a(ε) of the line law (exponent n) by Simpson quadrature over the load zone.
fn j_integrals(eps: f64, n: f64) -> (f64, f64) {
    let psi_l = if eps >= 1.0 { PI } else { (1.0 - 2.0 * eps).acos() };
    let m = 20000;
    let h = 2.0 * psi_l / m as f64;
    let (mut jr, mut ja) = (0.0, 0.0);
    for i in 0..=m {
        let psi = -psi_l + i as f64 * h;
        let w = if i == 0 || i == m {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let f = (1.0 - (1.0 - psi.cos()) / (2.0 * eps)).max(0.0).powf(n);
        jr += w * f * psi.cos();
        ja += w * f;
    }
    (jr * h / 3.0 / (2.0 * PI), ja * h / 3.0 / (2.0 * PI))
}

#[test]
fn j_integral_reproduces_the_notes_table() {
    // notes-2 §1.4 table, line exponent 10/9 and point 3/2 (4 digits printed)
    for (eps, jr_line, ja_line, jr_point) in
        [(0.1, 0.1264, 0.1315, 0.1156), (0.5, 0.2448, 0.3080, 0.2288), (1.0, 0.2525, 0.4798, 0.2546)]
    {
        let (jr, ja) = j_integrals(eps, 10.0 / 9.0);
        assert!((jr - jr_line).abs() < 6e-5 && (ja - ja_line).abs() < 6e-5, "ε {eps}: {jr} {ja}");
        assert!((j_integrals(eps, 1.5).0 - jr_point).abs() < 6e-5);
    }
    // Harris' tables use 1.1: J_r(0.5) = 0.2453, J_a = 0.3090
    let (jr, ja) = j_integrals(0.5, 1.1);
    assert!((jr - 0.2453).abs() < 6e-5 && (ja - 0.3090).abs() < 6e-5, "{jr} {ja}");
}

#[test]
fn zero_clearance_stribeck_harris_4_08() {
    let c = crb70(0.0, r#"{ type = "flat" }"#, "");
    let s = c.model().unwrap().solve(&radial(6000.0, 0.0)).unwrap();
    let reference = 4.08 * 6000.0 / 15.0;
    let q = qmax(&s);
    println!("zero clearance: Q_max {q:.4} N = {:.5} F_r/Z", q * 15.0 / 6000.0);
    assert!(rel(q, reference) < 0.01, "Q_max {q} vs 4.08 F_r/Z = {reference}");
    // regression: the notes' discrete value 1632.0 N (4.080 F_r/Z)
    assert!((q - 1632.0).abs() < 0.06, "{q}");
    // the rollers carry the load exactly
    let sum: f64 = s.rollers.iter().map(|r| r.load_inner * r.azimuth.cos()).sum();
    assert!(rel(sum, 6000.0) < 1e-9);
}

#[test]
fn clearance_load_distribution_against_the_sjovall_harris_integral() {
    let c = crb70(25.0, r#"{ type = "flat" }"#, "");
    let model = c.model().unwrap();
    let s = model.solve(&radial(6000.0, 0.0)).unwrap();
    let (dr, q) = (s.ring_displacement[1], qmax(&s));
    println!(
        "P_d 25 µm: δ_r {:.4} µm, Q_max {q:.3} N, loads {:?}",
        dr * 1e6,
        s.rollers.iter().map(|r| r.load_inner).collect::<Vec<_>>()
    );
    // notes-2 §1.4 worked example (discrete rollers, roller 0 on the load line)
    assert!((dr * 1e6 - 24.416).abs() < 6e-4, "δ_r {}", dr * 1e6);
    assert!((q - 2104.4).abs() < 0.06, "{q}");
    assert!(
        (s.rollers[1].load_inner - 1694.5).abs() < 0.06 && (s.rollers[2].load_inner - 597.5).abs() < 0.06
    );
    assert_eq!(s.rollers.iter().filter(|r| r.load_inner > 0.0).count(), 5);
    // the continuous integral: F_r = Z Q_max J_r(ε), ε = ½(1 − P_d/(2δ_r)), Q_max = K_n (δ_r − P_d/2)^(10/9)
    let (pd, z, n) = (25e-6, 15.0, 10.0 / 9.0);
    let kn = model.geometry.contact_stiffness / 2f64.powf(n);
    let f_of = |d: f64| z * kn * (d - pd / 2.0).powf(n) * j_integrals(0.5 * (1.0 - pd / (2.0 * d)), n).0;
    let (mut lo, mut hi) = (pd / 2.0 * (1.0 + 1e-9), 1e-3);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f_of(mid) > 6000.0 { hi = mid } else { lo = mid }
    }
    let d_int = 0.5 * (lo + hi);
    let q_int = kn * (d_int - pd / 2.0).powf(n);
    let eps = 0.5 * (1.0 - pd / (2.0 * dr));
    let q_from_jr = 6000.0 / (z * j_integrals(eps, n).0);
    println!(
        "integral: δ_r {:.4} µm, Q_max {q_int:.2} N; ε {eps:.4}, F_r/(Z J_r) {q_from_jr:.2} N",
        d_int * 1e6
    );
    assert!(rel(q, q_int) < 0.01 && rel(dr, d_int) < 0.01, "discrete vs integral");
    assert!(rel(q, q_from_jr) < 0.01);
    assert!((eps - 0.2440).abs() < 1e-4);
}

#[test]
fn centrifugal_force_on_the_outer_contacts() {
    // notes-2 §1.5: 5400 rpm F_c 12.59 N, δ_r 24.455 µm, Q_i 2105.7, Q_o 2118.3;
    // 15000 rpm F_c 97.17 N, δ_r 24.716 µm, Q_i 2114.8, Q_o 2212.0
    let c = crb70(25.0, r#"{ type = "flat" }"#, "");
    let model = c.model().unwrap();
    for (rpm, fc, dr, qi, qo) in
        [(5400.0, 12.59, 24.455, 2105.7, 2118.3), (15000.0, 97.17, 24.716, 2114.8, 2212.0)]
    {
        let s = model.solve(&radial(6000.0, rpm * PI / 30.0)).unwrap();
        let r0 = &s.rollers[0];
        println!(
            "{rpm} rpm: F_c {:.3}, δ_r {:.4}, Q_i {:.2}, Q_o {:.2}",
            s.centrifugal_force,
            s.ring_displacement[1] * 1e6,
            r0.load_inner,
            r0.load_outer
        );
        assert!((s.centrifugal_force - fc).abs() < 0.006);
        assert!((s.ring_displacement[1] * 1e6 - dr).abs() < 6e-4);
        assert!((r0.load_inner - qi).abs() < 0.06 && (r0.load_outer - qo).abs() < 0.06);
        // unloaded rollers press F_c on the outer race alone
        let top = &s.rollers[7];
        assert_eq!(top.load_inner, 0.0);
        assert!(rel(top.load_outer, fc) < 1e-3);
    }
}

/// −∂F/∂q by central differences of the ring load.
fn fd_stiffness(model: &RollerModel, q: &[f64; 5], speed: f64, h: [f64; 5]) -> [[f64; 5]; 5] {
    let mut k = [[0.0; 5]; 5];
    for j in 0..5 {
        let (mut qp, mut qm) = (*q, *q);
        qp[j] += h[j];
        qm[j] -= h[j];
        let fp = model.ring_load(&qp, speed, 0.0, false, |_| ()).force;
        let fm = model.ring_load(&qm, speed, 0.0, false, |_| ()).force;
        for i in 0..5 {
            k[i][j] = -(fp[i] - fm[i]) / (2.0 * h[j]);
        }
    }
    k
}

#[test]
fn tangent_stiffness_equals_central_differences() {
    // radial load with clearance, with a crown and a tilt, at rest and at 15000 rpm (the roller
    // equilibrium with F_c enters by implicit differentiation)
    let c = crb70(25.0, r#"{ type = "circular", drop = "10 um", crowned_length = "2 mm" }"#, "");
    let model = c.model().unwrap();
    for speed in [0.0, 15000.0 * PI / 30.0] {
        let op = Operating {
            speed,
            dofs: [
                RingDof::Force(0.0),
                RingDof::Force(6000.0),
                RingDof::Force(1500.0),
                RingDof::Displacement(2e-4),
                RingDof::Force(0.0),
            ],
        };
        let s = model.solve(&op).unwrap();
        let h = [1e-9, 1e-9, 1e-9, 1e-8, 1e-8];
        let fd = fd_stiffness(&model, &s.ring_displacement, speed, h);
        let kyy = s.stiffness[1][1];
        println!("speed {speed:.0}: K_yy analytic {kyy:.9e}, central differences {:.9e}", fd[1][1]);
        assert!(rel(fd[1][1], kyy) < 1e-6, "K_yy {} vs {}", kyy, fd[1][1]);
        assert!(rel(fd[2][2], s.stiffness[2][2]) < 1e-6);
        // every entry, relative to its row's and column's scale
        for (i, row) in fd.iter().enumerate().skip(1) {
            for (j, fij) in row.iter().enumerate().skip(1) {
                let scale = (s.stiffness[i][i] * s.stiffness[j][j]).sqrt();
                assert!(
                    (fij - s.stiffness[i][j]).abs() < 1e-6 * scale,
                    "K[{i}][{j}] {} vs {}",
                    s.stiffness[i][j],
                    fij
                );
            }
        }
        // an NU bearing has no axial stiffness
        assert!(s.stiffness[0].iter().all(|v| *v == 0.0));
    }
}

/// The notes' §1.6 single-roller slice calculation written out independently: 30 slices,
/// K_n/n per slice, total approach δ − x_k θ − 2p(x_k), δ found for Q = 1200 N by bisection.
/// Returns (δ, slice loads).
fn independent_slices(p: impl Fn(f64) -> f64, theta: f64) -> (f64, Vec<f64>) {
    let (n, l) = (30usize, 0.01f64);
    let kn = 8.06e10 * l.powf(8.0 / 9.0) / 2f64.powf(10.0 / 9.0);
    let x: Vec<f64> = (1..=n).map(|k| (k as f64 - 15.0 - 0.5) * l / 30.0).collect();
    let loads = |d: f64| -> Vec<f64> {
        x.iter().map(|&x| kn / n as f64 * (d - x * theta - 2.0 * p(x)).max(0.0).powf(10.0 / 9.0)).collect()
    };
    let (mut lo, mut hi) = (0.0, 1e-4);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if loads(mid).iter().sum::<f64>() > 1200.0 { hi = mid } else { lo = mid }
    }
    (0.5 * (lo + hi), loads(0.5 * (lo + hi)))
}

#[test]
fn crowned_and_logarithmic_rollers_under_tilt() {
    let ep = 208e9 / (1.0 - 0.09);
    let a_log = 2.0 * 1200.0 / (PI * 0.01 * ep);
    let b = (8.0 * 1200.0 * (0.005 * (1.0 - 1.0 / 7.0)) / (PI * 0.01 * ep)).sqrt();
    let rc = (2e-3f64.powi(2) + 10e-6f64.powi(2)) / (2.0 * 10e-6);
    let circ = move |x: f64| {
        let s = x.abs() - 3e-3;
        if s <= 0.0 { 0.0 } else { rc - (rc * rc - s * s).sqrt() }
    };
    let lund = move |x: f64| -a_log * (1.0 - (2.0 * x / 0.01).powi(2)).ln();
    let jg = move |x: f64| -a_log * (1.0 - (1.0 - 0.3033 * b / 0.005) * (2.0 * x / 0.01).powi(2)).ln();
    // (profile table, independent drop, notes: tilt 0 δ µm and q_max/q_mean; 1 mrad δ, ratio, moment N m)
    type Case<'a> = (&'a str, &'a dyn Fn(f64) -> f64, [f64; 5]);
    let cases: [Case; 4] = [
        (r#"{ type = "flat" }"#, &|_| 0.0, [7.19, 1.00, 7.12, 1.76, -1.534]),
        (
            r#"{ type = "circular", drop = "10 um", crowned_length = "2 mm" }"#,
            &circ,
            [9.04, 1.29, 8.85, 1.75, -0.980],
        ),
        (r#"{ type = "lundberg", design_load = "1200 N" }"#, &lund, [7.58, 1.06, 7.51, 1.59, -1.521]),
        (r#"{ type = "johns_gohar", design_load = "1200 N" }"#, &jg, [7.58, 1.06, 7.50, 1.59, -1.521]),
    ];
    let mut end_share = Vec::new();
    for (profile, drop, notes) in cases {
        let model = crb70(0.0, profile, "").model().unwrap();
        for (theta, nd, nr) in [(0.0, notes[0], notes[1]), (1e-3, notes[2], notes[3])] {
            // the model's roller: ring approach A + B x with B = −θ, A found for Q_i = 1200 N
            let (mut lo, mut hi) = (0.0, 1e-4);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if model.roller(0.0, mid, -theta, 0.0).load_inner > 1200.0 { hi = mid } else { lo = mid }
            }
            let a = 0.5 * (lo + hi);
            let r = model.roller(0.0, a, -theta, 0.0);
            let q = [0.0, a + 0.5 * model.geometry.diametral_clearance, 0.0, 0.0, -theta];
            let slices = model.slice_loads_inner(&q, &r);
            let (d_ind, s_ind) = independent_slices(drop, theta);
            assert!(rel(a, d_ind) < 1e-9, "{profile}: δ {a:e} vs independent {d_ind:e}");
            for (m, i) in slices.iter().zip(&s_ind) {
                assert!((m - i).abs() < 1e-7 * 1200.0, "{profile}: slice {m} vs {i}");
            }
            let mean = 1200.0 / 30.0;
            let peak = slices.iter().cloned().fold(0.0, f64::max);
            println!(
                "{profile} θ {theta}: δ {:.3} µm, q_max/q_mean {:.3}, moment {:.4} N m, end slices {:.2} / {:.2} N",
                a * 1e6,
                peak / mean,
                r.moment_inner,
                slices[0],
                slices[29]
            );
            assert!((a * 1e6 - nd).abs() < 0.006, "{profile}: δ {}", a * 1e6);
            assert!((peak / mean - nr).abs() < 0.006, "{profile}: ratio {}", peak / mean);
            if theta > 0.0 {
                assert!((r.moment_inner - notes[4]).abs() < 6e-4, "{profile}: moment {}", r.moment_inner);
                end_share.push(slices[0] / peak);
            }
        }
    }
    // Edge loading under tilt: the flat roller's peak is its end slice; the circular crown
    // unloads the end entirely; the logarithmic profiles move the peak off the end slice, which
    // keeps 96 % of it (independent slices have no edge singularity to remove: notes §1.3).
    println!("end slice / peak at 1 mrad (flat, circular, Lundberg, Johns–Gohar): {end_share:?}");
    assert_eq!(end_share[0], 1.0);
    assert_eq!(end_share[1], 0.0);
    for s in &end_share[2..] {
        assert!((s - 0.962).abs() < 0.003, "{s}");
    }
}

const FLANGED: &str = r#"
[geometry.flange]
angle = "4 deg"
rib_height = "2.5 mm"
[geometry.roller_end]
shape = "spherical"
radius = "50 mm"
"#;

#[test]
fn flange_contact_geometry_and_thrust() {
    // notes-2 §1.7 test vector: CRB-70 inner flange, R_e = 50 mm, φ_f = 4°: h_c 1.512 mm,
    // r_c 31.512 mm, Hertz K 3.320e10 N/m^1.5
    let text = format!(
        "name = \"nj\"\ndesign = \"NJ\"\n[geometry]\nroller_count = 15\nroller_diameter = \"10 mm\"\nroller_length = \"10 mm\"\npitch_diameter = \"70 mm\"\ndiametral_clearance = \"0 um\"\n{FLANGED}"
    );
    let c: RollerBearingComponent = toml::from_str(&text).unwrap();
    let model = c.model().unwrap();
    let f = model.geometry.flange.unwrap();
    assert!((f.height_inner * 1e3 - 1.512).abs() < 5e-4 && (f.radius_inner * 1e3 - 31.512).abs() < 5e-4);
    assert!(rel(f.k_inner, 3.320e10) < 2e-3, "{:e}", f.k_inner);
    // thrust +x with a radial load: every roller's flange shares it, u_x positive
    let op = Operating {
        speed: 0.0,
        dofs: [
            RingDof::Force(1500.0),
            RingDof::Force(6000.0),
            RingDof::Force(0.0),
            RingDof::Force(0.0),
            RingDof::Force(0.0),
        ],
    };
    let s = model.solve(&op).unwrap();
    let total: f64 = s.rollers.iter().map(|r| r.flange_load).sum();
    println!(
        "NJ 1500 N thrust: u_x {:.4} µm, flange loads {:.3} N each, Σ {total:.3} N",
        s.ring_displacement[0] * 1e6,
        s.rollers[0].flange_load
    );
    assert!(s.ring_displacement[0] > 0.0);
    assert!(rel(total * 4f64.to_radians().cos(), 1500.0) < 1e-9);
    // per roller: the series Hertz law along the flange normal
    let d = s.ring_displacement[0] * 4f64.to_radians().cos();
    assert!(rel(s.rollers[3].flange_load, f.k_series * d.powf(1.5)) < 1e-9);
    let fd = fd_stiffness(&model, &s.ring_displacement, 0.0, [1e-10, 1e-9, 1e-9, 1e-8, 1e-8]);
    assert!(rel(fd[0][0], s.stiffness[0][0]) < 1e-6, "{} vs {}", s.stiffness[0][0], fd[0][0]);
    // thrust the other way: an NJ bearing refuses nothing but carries nothing (−x is free) —
    // the solver reports that it cannot find an equilibrium
    let op =
        Operating { dofs: [RingDof::Force(-1500.0), op.dofs[1], op.dofs[2], op.dofs[3], op.dofs[4]], ..op };
    assert!(model.solve(&op).is_err());
    // NU refuses any thrust
    let nu = crb70(0.0, r#"{ type = "flat" }"#, "");
    let e = nu.model().unwrap().solve(&op).unwrap_err();
    assert!(e.0.contains("no flange"), "{e}");
}

#[test]
fn invalid_geometry_names_the_key() {
    use raceway_core::scene::LoadedScene;
    let scene = |table: &str| {
        let text = format!(
            "name = \"t\"\n[simulation]\nduration = \"0.01 s\"\n[output]\nrate = \"1 kHz\"\n[[component]]\ntype = \"rigid_shaft\"\nname = \"rotor\"\nmass = \"1 kg\"\npolar_inertia = \"1e-3 kg m^2\"\ndiametral_inertia = \"1e-3 kg m^2\"\nspeed = \"0 rpm\"\n[[component]]\ntype = \"cylindrical_roller_bearing\"\nname = \"crb\"\nnode = \"rotor.n0\"\n{table}"
        );
        match LoadedScene::from_str(&text, "t.toml", std::path::PathBuf::new(), &[]) {
            Err(e) => e,
            Ok(s) => s.build().expect_err("expected an error"),
        }
    };
    let good = "[component.geometry]\nroller_count = 15\nroller_diameter = \"10 mm\"\nroller_length = \"10 mm\"\npitch_diameter = \"70 mm\"\ndiametral_clearance = \"25 um\"\n";
    for (from, to, key) in [
        ("roller_count = 15", "roller_count = 2", "component[1].geometry.roller_count"),
        ("roller_count = 15", "roller_count = 40", "component[1].geometry.roller_count"),
        ("\"10 mm\"\nroller_length", "\"80 mm\"\nroller_length", "component[1].geometry.roller_diameter"),
        (
            "\"25 um\"",
            "\"25 um\"\nprofile = { type = \"circular\", drop = \"10 um\", crowned_length = \"6 mm\" }",
            "component[1].geometry.profile.crowned_length",
        ),
        ("\"25 um\"", "\"25 um\"\nslices = 0", "component[1].geometry.slices"),
        ("[component.geometry]", "design = \"NJ\"\n[component.geometry]", "component[1].geometry.flange"),
    ] {
        let e = scene(&good.replacen(from, to, 1));
        assert_eq!(e.key, key, "{e}");
        assert!(e.line.is_some(), "{e}");
    }
}
