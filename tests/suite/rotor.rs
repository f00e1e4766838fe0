//! Validation of the elastic rotor (issue 3) against closed forms and the reference FE numbers
//! of physics-notes §6 (checks/rotor_fe.py).
//!
//! (Over 600 lines, kept whole: one idea, the elastic rotor's validation cases, which share the
//! scenes and helpers at the top.)

use crate::common;

// Register the bearing plugin's components in this test binary (typetag).
use raceway_bearing as _;

use raceway_core::analysis::{Whirl, campbell, modal, static_deflection, unbalance_response};
use raceway_core::scene::LoadedScene;
use std::f64::consts::PI;

fn scene_file(name: &str) -> LoadedScene {
    let path = format!("{}/scenes/{name}", env!("CARGO_MANIFEST_DIR"));
    LoadedScene::from_file(std::path::Path::new(&path), &[]).unwrap_or_else(|e| panic!("{e}"))
}

/// Lateral frequencies at standstill, one per pair of identical y/z modes.
fn lateral_frequencies(text: &str, speed_rpm: f64) -> Vec<f64> {
    let mut model = common::load(text).build().unwrap();
    let r = modal(&mut model, speed_rpm * PI / 30.0).unwrap();
    let mut f: Vec<f64> =
        r.modes.iter().filter(|m| m.whirl != Whirl::Axial).map(|m| m.frequency_hz).collect();
    f.dedup_by(|a, b| (*a - *b).abs() < 1e-6 * b.abs());
    f
}

fn pinned_shaft(length: f64, d: f64, elements: usize, shear: &str) -> String {
    format!(
        r#"
[simulation]
duration = "1 s"

[[component]]
type = "shaft"
name = "rotor"
material = "steel"
shear = "{shear}"
segments = [{{ length = "{length} m", outer_diameter = "{d} m", elements = {elements} }}]
supports = [
  {{ node = 0, fixed = ["u_x", "u_y", "u_z"] }},
  {{ node = {elements}, fixed = ["u_y", "u_z"] }},
]
"#
    )
}

const E: f64 = 208e9;
const NU: f64 = 0.3;
const RHO: f64 = 7800.0;

/// Euler–Bernoulli pinned–pinned beam: f_n = (nπ/L)² √(EI/ρA) / 2π.
fn euler_bernoulli(n: usize, l: f64, d: f64) -> f64 {
    let (a, i) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    (n as f64 * PI / l).powi(2) * (E * i / (RHO * a)).sqrt() / (2.0 * PI)
}

/// Timoshenko pinned–pinned beam with rotary inertia and shear (Cowper κ): the lower root of
/// (ρAω² − κGAk²)(ρIω² − EIk² − κGA) − (κGAk)² = 0 with k = nπ/L (Timoshenko 1921; Han,
/// Benaroya & Wei, JSV 225 (1999) 935, simply supported case).
fn timoshenko(n: usize, l: f64, d: f64) -> f64 {
    let (a, i) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    let kappa = 6.0 * (1.0 + NU) / (7.0 + 6.0 * NU);
    let g = E / (2.0 * (1.0 + NU));
    let k = n as f64 * PI / l;
    let kga = kappa * g * a;
    // quadratic in x = ω²: (ρA)(ρI) x² − [ρA(EIk² + κGA) + ρI κGA k²] x + κGA k² EI k² = 0
    let qa = RHO * a * RHO * i;
    let qb = -(RHO * a * (E * i * k * k + kga) + RHO * i * kga * k * k);
    let qc = kga * k * k * E * i * k * k;
    let x = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    x.sqrt() / (2.0 * PI)
}

#[test]
fn slender_pinned_shaft_matches_euler_bernoulli() {
    // L/d = 50, shear deformation off (`shear = "none"`); the rotary inertia the element keeps
    // lowers the third mode by ≈ (3π r_g/L)²/2 ≈ 0.1 %. Tolerance 0.5 %.
    let (l, d) = (1.0, 0.02);
    let f = lateral_frequencies(&pinned_shaft(l, d, 20, "none"), 0.0);
    for n in 1..=3 {
        let exact = euler_bernoulli(n, l, d);
        let err = (f[n - 1] - exact).abs() / exact;
        eprintln!(
            "measured: slender mode {n}: {:.4} Hz vs Euler–Bernoulli {exact:.4} Hz ({:.3} %)",
            f[n - 1],
            err * 100.0
        );
        assert!(err < 5e-3, "mode {n}: {} vs {exact}", f[n - 1]);
    }
}

#[test]
fn thick_pinned_shaft_matches_timoshenko_and_converges() {
    // L/d = 5: shear and rotary inertia lower the frequencies by 3–20 % against
    // Euler–Bernoulli; the Timoshenko element must follow the Timoshenko closed form within
    // 0.5 % with 20 elements, and the error must shrink as the mesh is refined.
    let (l, d) = (0.5, 0.1);
    let mut previous = [f64::INFINITY; 3];
    for elements in [5, 10, 20, 40] {
        let f = lateral_frequencies(&pinned_shaft(l, d, elements, "cowper"), 0.0);
        for n in 1..=3 {
            let exact = timoshenko(n, l, d);
            let err = (f[n - 1] - exact).abs() / exact;
            eprintln!(
                "measured: thick, {elements} elements, mode {n}: {:.3} Hz vs Timoshenko {exact:.3} Hz ({:.4} %), Euler–Bernoulli {:.3}",
                f[n - 1],
                err * 100.0,
                euler_bernoulli(n, l, d)
            );
            if elements >= 20 {
                assert!(err < 5e-3, "{elements} elements, mode {n}: {} vs {exact}", f[n - 1]);
            }
            assert!(err <= previous[n - 1] * 1.0001 + 1e-9, "mesh refinement must not increase the error");
            previous[n - 1] = err;
        }
        assert!(
            timoshenko(1, l, d) < 0.99 * euler_bernoulli(1, l, d),
            "the thick case must be shear-dominated"
        );
    }
}

/// A disk (m, I_d, I_p) on the middle node of a pinned, nearly massless, Euler–Bernoulli shaft.
fn disk_rotor(speed_rpm: f64) -> String {
    format!(
        r#"
[simulation]
duration = "1 s"

[[component]]
type = "shaft"
name = "rotor"
material = {{ youngs_modulus = "208 GPa", poisson_ratio = 0.3, density = "1e-3 kg/m^3" }}
shear = "none"
speed = "{speed_rpm} rpm"
segments = [{{ length = "0.4 m", outer_diameter = "20 mm", elements = 4 }}]
disks = [{{ node = 2, mass = "2 kg", diametral_inertia = "0.01 kg m^2", polar_inertia = "0.02 kg m^2" }}]
supports = [
  {{ node = 0, fixed = ["u_x", "u_y", "u_z"] }},
  {{ node = 4, fixed = ["u_y", "u_z"] }},
]
"#
    )
}

#[test]
fn gyroscopic_splitting_matches_the_two_plane_disk_model() {
    // Reference: a disk at the middle of a massless pinned shaft has lateral stiffness
    // k = 48EI/L³ and tilt stiffness k_θ = 12EI/L, decoupled by symmetry. Its tilt whirls
    // solve I_d ω² ∓ I_p Ω ω − k_θ = 0 (forward +, backward −), the translation ω² = k/m is
    // unaffected by speed (Genta, Dynamics of Rotating Systems, §5). Tolerance 0.1 %.
    let (l, d): (f64, f64) = (0.4, 0.02);
    let ei = E * PI * d.powi(4) / 64.0;
    let (m, id, ip): (f64, f64, f64) = (2.0, 0.01, 0.02);
    let (k, kt) = (48.0 * ei / l.powi(3), 12.0 * ei / l);
    for rpm in [0.0, 3000.0, 10000.0] {
        let w = rpm * PI / 30.0;
        let mut model = common::load(&disk_rotor(rpm)).build().unwrap();
        let r = modal(&mut model, w).unwrap();
        let lat = (k / m).sqrt() / (2.0 * PI);
        let fwd = (ip * w + ((ip * w).powi(2) + 4.0 * id * kt).sqrt()) / (2.0 * id) / (2.0 * PI);
        let bwd = (-ip * w + ((ip * w).powi(2) + 4.0 * id * kt).sqrt()) / (2.0 * id) / (2.0 * PI);
        let first4: Vec<_> = r.modes.iter().filter(|m| m.whirl != Whirl::Axial).take(4).collect();
        let near = |f: f64| {
            first4
                .iter()
                .min_by(|a, b| (a.frequency_hz - f).abs().total_cmp(&(b.frequency_hz - f).abs()))
                .unwrap()
        };
        for (what, f, whirl) in [
            ("lateral", lat, None),
            ("forward tilt", fwd, Some(Whirl::Forward)),
            ("backward tilt", bwd, Some(Whirl::Backward)),
        ] {
            let got = near(f);
            let err = (got.frequency_hz - f).abs() / f;
            eprintln!(
                "measured: {rpm} rpm {what}: {:.5} Hz vs {f:.5} Hz ({:.2e}), whirl {:?}",
                got.frequency_hz, err, got.whirl
            );
            assert!(err < 1e-3, "{rpm} rpm {what}: {} vs {f}", got.frequency_hz);
            if rpm > 0.0
                && let Some(w) = whirl
            {
                assert_eq!(got.whirl, w, "{rpm} rpm {what}");
            }
        }
    }
}

#[test]
fn table2_rotor_on_rigid_supports_first_bending_448_hz() {
    // Reference: physics-notes §6, rigid (1e12 N/m) supports: 448.0 Hz; and the softer
    // supports of the same table. Tolerance 0.5 %.
    let base =
        std::fs::read_to_string(format!("{}/scenes/rotor-table2-rigid.toml", env!("CARGO_MANIFEST_DIR")))
            .unwrap();
    for (k, expected) in [("1e12", 448.0), ("1e9", 442.0), ("3e8", 428.3), ("1e8", 392.5)] {
        let text = base.replace("\"1e12 N/m\"", &format!("\"{k} N/m\""));
        let f = lateral_frequencies(&text, 0.0);
        let err = (f[0] - expected).abs() / expected;
        eprintln!(
            "measured: Table 2 rotor, supports {k} N/m: {:.2} Hz vs {expected} Hz ({:.3} %)",
            f[0],
            err * 100.0
        );
        assert!(err < 5e-3, "supports {k}: {} vs {expected}", f[0]);
    }
}

#[test]
fn rig_rotor_first_critical_near_3309_rpm() {
    // Reference: physics-notes §1.2: the 355 mm reading of the Table 1 rig, rigid pinned
    // supports, 20 elements: 55.16 Hz = 3309 rpm (measured 3280). Tolerance 0.5 %.
    let mut model = scene_file("rotor-rig-355.toml").build().unwrap();
    let speeds: Vec<f64> = (0..=60).map(|i| 2000.0 + 50.0 * i as f64).collect();
    let c = campbell(&mut model, &speeds, 6, &[1.0]).unwrap();
    let first = c.criticals.first().expect("a critical speed").speed_rpm;
    eprintln!("measured: rig first critical {first:.1} rpm (reference 3309 rpm, measured on the rig 3280)");
    assert!((first - 3309.0).abs() / 3309.0 < 5e-3, "first critical {first} rpm");
}

#[test]
fn unbalance_response_peaks_at_the_critical_with_the_damping_ratio_amplitude() {
    // Reference: near a well-separated mode with modal damping ζ, the peak unbalance response
    // is ≈ (m e / m_modal)/(2ζ) — physics-notes §1.2's estimate of ≈ 350 µm for the rig with
    // ζ = 0.04. The frequency response must peak at the Campbell critical (within one 10 rpm
    // speed step) and the peak lie within 15 % of the estimate (the modal mass of a
    // distributed shaft is only approximately m_disk + 17/35 m_shaft).
    let mut model = scene_file("rotor-rig-355.toml").build().unwrap();
    let speeds: Vec<f64> = (0..=200).map(|i| 2500.0 + 10.0 * i as f64).collect();
    let r = unbalance_response(&mut model, 10, &speeds).unwrap();
    let (imax, amp) =
        r.y.iter()
            .enumerate()
            .map(|(i, c)| (i, c.norm()))
            .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    let peak_rpm = speeds[imax];
    let m_shaft = 7950.0 * PI / 4.0 * 0.01f64.powi(2) * 0.355;
    let estimate = 26.1e-6 / (0.8158 + 17.0 / 35.0 * m_shaft) / (2.0 * 0.04);
    eprintln!(
        "measured: rig unbalance peak {:.1} µm at {peak_rpm} rpm (estimate {:.1} µm)",
        amp * 1e6,
        estimate * 1e6
    );
    assert!((peak_rpm - 3309.0).abs() <= 20.0, "peak at {peak_rpm} rpm");
    assert!((amp - estimate).abs() / estimate < 0.15, "peak {amp} vs {estimate}");
    // isotropic rotor: circular orbit, z lags y by 90°
    let (y, z) = (r.y[imax], r.z[imax]);
    assert!((y.norm() - z.norm()).abs() < 1e-9 * y.norm());
    assert!(((z / y).arg() + PI / 2.0).abs() < 1e-6, "phase of z against y: {}", (z / y).arg());
}

#[test]
fn unbalance_response_matches_time_integration() {
    // Reference: the same scene integrated in time with `raceway run` (DOPRI5): the steady
    // amplitude at 3000 rpm after the transient must equal the frequency-domain response.
    // Tolerance 0.5 %.
    let text =
        std::fs::read_to_string(format!("{}/scenes/rotor-rig-355.toml", env!("CARGO_MANIFEST_DIR"))).unwrap();
    // 4 elements instead of 20: the same physics at a time step the explicit integrator can
    // afford (the finest mesh's highest modes would need microsecond steps).
    let text = text
        .replace("duration = \"0.5 s\"", "duration = \"1.2 s\"\nrtol = 1e-8")
        .replace("elements = 20", "elements = 4")
        .replace("node = 20", "node = 4")
        .replace("rotor.n10", "rotor.n2");
    let s = common::load(&text);
    let mut model = s.build().unwrap();
    let freq = unbalance_response(&mut model, 2, &[3000.0]).unwrap();
    let n10_uy = model.structure.layout.names.iter().position(|n| n == "rotor.n2.u_y").unwrap();
    let (mut t, mut y) = (Vec::new(), Vec::new());
    common::integrate(&s, 1.0 / 5000.0, |ts, st, _| {
        if ts >= 1.0 {
            t.push(ts);
            y.push(st[n10_uy]);
        }
    });
    let w = 3000.0 * PI / 30.0;
    let (a, b, _) = common::fit_harmonic(&t, &y, w);
    let amp_time = a.hypot(b);
    let amp_freq = freq.y[0].norm();
    eprintln!(
        "measured: rig at 3000 rpm: time domain {:.3} µm, frequency domain {:.3} µm",
        amp_time * 1e6,
        amp_freq * 1e6
    );
    assert!((amp_time - amp_freq).abs() / amp_freq < 5e-3);
    // phase: y = Re(X e^{iΩt}) = Re X cos − Im X sin
    let x_time = nalgebra::Complex::new(a, -b);
    assert!((x_time - freq.y[0]).norm() / amp_freq < 1e-2, "{x_time} vs {}", freq.y[0]);
}

#[test]
fn static_deflection_under_gravity_matches_the_beam_formula() {
    // Reference: a pinned–pinned uniform beam under its own weight sags 5 q L⁴ / (384 E I) at
    // mid-span (Euler–Bernoulli; shear adds (q L²/8)/(κ G A), included here). Tolerance 0.5 %.
    let (l, d) = (1.0, 0.02);
    let text = pinned_shaft(l, d, 20, "cowper") + "\n[[element]]\ntype = \"gravity\"\n";
    let mut model = common::load(&text).build().unwrap();
    let r = static_deflection(&mut model, 0.0).unwrap();
    let (a, i) = (PI * d * d / 4.0, PI * d.powi(4) / 64.0);
    let q = RHO * a * 9.80665;
    let kappa = 6.0 * (1.0 + NU) / (7.0 + 6.0 * NU);
    let g = E / (2.0 * (1.0 + NU));
    let exact = -(5.0 * q * l.powi(4) / (384.0 * E * i) + q * l * l / 8.0 / (kappa * g * a));
    let mid = r.displacement[10][2];
    eprintln!("measured: mid-span sag {mid:.6e} m vs {exact:.6e} m");
    assert!((mid - exact).abs() / exact.abs() < 5e-3);
    assert!(r.displacement[10][1].abs() < 1e-15, "no sag sideways");
}

#[test]
fn axial_force_changes_bending_frequencies_as_the_beam_formula() {
    // Reference: an Euler–Bernoulli pinned–pinned beam under axial force P (tension
    // positive): ω_n² = ω_n0² (1 + P L² / (n² π² E I)) (Timoshenko & Young, Vibration Problems in
    // Engineering, §5.9). Compression of 30 % of the Euler load, and tension. Tolerance 0.5 %.
    let (l, d): (f64, f64) = (1.0, 0.02);
    let ei = E * PI * d.powi(4) / 64.0;
    let euler_load = PI * PI * ei / (l * l);
    for p in [-0.3 * euler_load, 0.5 * euler_load] {
        let text = pinned_shaft(l, d, 20, "none")
            .replace("shear = \"none\"", &format!("shear = \"none\"\naxial_force = \"{p} N\""));
        let f = lateral_frequencies(&text, 0.0);
        for n in 1..=2 {
            let f0 = lateral_frequencies(&pinned_shaft(l, d, 20, "none"), 0.0)[n - 1];
            let expected = f0 * (1.0 + p * l * l / ((n * n) as f64 * PI * PI * ei)).sqrt();
            let err = (f[n - 1] - expected).abs() / expected;
            eprintln!(
                "measured: axial force {p:.1} N, mode {n}: {:.4} Hz vs {expected:.4} Hz ({:.3} %)",
                f[n - 1],
                err * 100.0
            );
            assert!(err < 5e-3);
        }
    }
}

/// One node (m, I_d) on a linear bearing with cross-coupled stiffness q = k_yz = −k_zy.
fn cross_coupled_node(k: f64, q: f64) -> String {
    format!(
        r#"
[simulation]
duration = "1 s"

[[component]]
type = "linear_flexible_body"
name = "rotor"
matrices_in = "SI"
nodes = [{{ name = "n0", position = ["0 m", "0 m", "0 m"] }}]
mass = [[2, 0, 0, 0, 0], [0, 2, 0, 0, 0], [0, 0, 2, 0, 0], [0, 0, 0, 0.01, 0], [0, 0, 0, 0, 0.01]]
stiffness = [[0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]
speed = "3000 rpm"

[[element]]
type = "linear_bearing"
body = "rotor.n0"
stiffness = {{ xx = "1e7 N/m", yy = "{k} N/m", zz = "{k} N/m", yz = "{q} N/m", zy = "{mq} N/m", tilt = "1e5 N m/rad" }}
"#,
        mq = -q
    )
}

#[test]
fn cross_coupled_bearing_stiffness_destabilises_forward_whirl() {
    // Reference: m ü + [[k, q], [−q, k]] u = 0 has λ² = −(k ± i q)/m: one whirl gains damping,
    // the other (forward, for q > 0 with this sign) loses it: λ = ±i √((k ∓ i q)/m). The
    // classic cross-coupling instability (Childs, Turbomachinery Rotordynamics, §3). Tolerance
    // 1e-6 on the eigenvalues.
    let (m, k, q) = (2.0, 1e6, 1e5);
    let mut model = common::load(&cross_coupled_node(k, q)).build().unwrap();
    let r = modal(&mut model, 3000.0 * PI / 30.0).unwrap();
    let lateral: Vec<_> = r
        .modes
        .iter()
        .filter(|md| md.whirl == Whirl::Forward || md.whirl == Whirl::Backward)
        .take(2)
        .collect();
    let mut expected = Vec::new();
    for s in [1.0, -1.0] {
        let lam = nalgebra::Complex::new(0.0, 1.0) * (nalgebra::Complex::new(k, s * q) / m).sqrt();
        let lam = if lam.im < 0.0 { -lam } else { lam };
        expected.push(lam);
    }
    for md in &lateral {
        let best =
            expected.iter().map(|e| (md.eigenvalue - e).norm() / e.norm()).fold(f64::INFINITY, f64::min);
        eprintln!(
            "measured: cross-coupled mode {:.4} Hz ζ = {:.5} {:?}: eigenvalue error {best:.2e}",
            md.frequency_hz, md.damping_ratio, md.whirl
        );
        assert!(best < 1e-6, "{:?}", md.eigenvalue);
    }
    let unstable: Vec<_> = lateral.iter().filter(|md| md.damping_ratio < 0.0).collect();
    assert_eq!(unstable.len(), 1, "exactly one whirl is destabilised");
    assert_eq!(unstable[0].whirl, Whirl::Forward);
}

#[test]
fn modal_and_rayleigh_damping_give_the_asked_ratios() {
    // Reference: modal damping ζ_i imposed on the undamped modes is what the modal analysis
    // must report at standstill; Rayleigh damping gives ζ = α/(2ω) + βω/2. Tolerance 1e-4.
    let mut model = scene_file("rotor-rig-355.toml").build().unwrap();
    let r = modal(&mut model, 0.0).unwrap();
    for md in r.modes.iter().take(6) {
        assert!((md.damping_ratio - 0.04).abs() < 1e-4, "{} Hz: ζ = {}", md.frequency_hz, md.damping_ratio);
    }
    let text = pinned_shaft(1.0, 0.02, 20, "cowper") + "";
    let text = text.replace(
        "shear = \"cowper\"",
        "shear = \"cowper\"\ndamping = { mass_proportional = \"2 Hz\", stiffness_proportional = \"1e-5 s\" }",
    );
    let mut model = common::load(&text).build().unwrap();
    let r = modal(&mut model, 0.0).unwrap();
    for md in r.modes.iter().filter(|m| m.whirl != Whirl::Axial).take(4) {
        let w = md.eigenvalue.norm();
        let expected = 2.0 / (2.0 * w) + 1e-5 * w / 2.0;
        assert!(
            (md.damping_ratio - expected).abs() < 1e-4,
            "{} Hz: ζ = {} vs {expected}",
            md.frequency_hz,
            md.damping_ratio
        );
    }
}

#[test]
fn speed_dependent_bearing_table_is_interpolated() {
    // A support whose stiffness rises linearly from 1e6 N/m at 0 rpm to 4e6 N/m at 6000 rpm:
    // at 3000 rpm the one-node lateral frequency is √(2.5e6/m)/2π.
    let table = "table = [\n  { speed = \"0 rpm\", stiffness = { xx = \"1e7 N/m\", yy = \"1e6 N/m\", zz = \"1e6 N/m\", tilt = \"1e5 N m/rad\" } },\n  { speed = \"6000 rpm\", stiffness = { xx = \"1e7 N/m\", yy = \"4e6 N/m\", zz = \"4e6 N/m\", tilt = \"1e5 N m/rad\" } },\n]";
    let text: String = cross_coupled_node(1e6, 0.0)
        .lines()
        .map(|l| if l.starts_with("stiffness = { xx") { table.to_string() } else { l.to_string() })
        .collect::<Vec<_>>()
        .join("\n");
    assert!(text.contains("table = ["), "test bug: the replacement did not apply");
    let mut model = common::load(&text).build().unwrap();
    let r = modal(&mut model, 3000.0 * PI / 30.0).unwrap();
    let expected = (2.5e6f64 / 2.0).sqrt() / (2.0 * PI);
    let f = r.modes.iter().find(|m| m.whirl != Whirl::Axial).unwrap().frequency_hz;
    assert!((f - expected).abs() / expected < 1e-6, "{f} vs {expected}");
}

#[test]
fn modal_damping_list_counts_distinct_modes_not_planes() {
    // Review finding: each entry of `modal` belongs to one mode (both planes of a bending
    // mode), rigid-body modes take none. Pinned shaft, first three bending modes (the first
    // axial mode is far above): ζ = 0.01, 0.05, 0.10. Tolerance 1e-4.
    let text = pinned_shaft(1.0, 0.02, 20, "cowper")
        .replace("shear = \"cowper\"", "shear = \"cowper\"\ndamping = { modal = [0.01, 0.05, 0.10] }");
    let mut model = common::load(&text).build().unwrap();
    let r = modal(&mut model, 0.0).unwrap();
    let lateral: Vec<_> = r.modes.iter().filter(|m| m.whirl != Whirl::Axial).take(6).collect();
    for (i, md) in lateral.iter().enumerate() {
        let want = [0.01, 0.05, 0.10][i / 2];
        assert!(
            (md.damping_ratio - want).abs() < 1e-4,
            "mode {} at {} Hz: ζ = {} (want {want})",
            i + 1,
            md.frequency_hz,
            md.damping_ratio
        );
    }
    // A free–free shaft (nothing fixed, nothing supported) has rigid-body modes: they are
    // counted apart, not reported as modes, and take no entry of the list.
    let free = text.replace("  { node = 0, fixed = [\"u_x\", \"u_y\", \"u_z\"] },\n  { node = 20, fixed = [\"u_y\", \"u_z\"] },\n", "");
    assert!(!free.contains("fixed"), "test bug: supports still there");
    let free = free.replace("supports = [\n]", "");
    let mut model = common::load(&free).build().unwrap();
    let lin = raceway_core::analysis::linear::free_dofs(&model).unwrap();
    assert_eq!(lin.len(), 105);
    let r = modal(&mut model, 0.0).unwrap();
    assert_eq!(r.rigid_body_roots, 5, "3 translations + 2 tilts");
    let bending: Vec<_> = r.modes.iter().filter(|m| m.whirl != Whirl::Axial).take(2).collect();
    for md in bending {
        assert!(
            (md.damping_ratio - 0.01).abs() < 1e-4,
            "free–free first bending at {} Hz: ζ = {}",
            md.frequency_hz,
            md.damping_ratio
        );
    }
    // ... while its static deflection is undetermined: a clear error, not an answer.
    let err = static_deflection(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("free rigid-body motion"), "{err}");
}

#[test]
fn unsupported_motions_and_instability_are_reported() {
    // Without an axial support the static problem is singular: the error names the free DOF.
    let text = pinned_shaft(1.0, 0.02, 10, "cowper")
        .replace("fixed = [\"u_x\", \"u_y\", \"u_z\"]", "fixed = [\"u_y\", \"u_z\"]");
    let mut model = common::load(&text).build().unwrap();
    let err = static_deflection(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("free rigid-body motion") && err.contains("u_x"), "{err}");
    // Every DOF fixed: an error, not a panic.
    let text = pinned_shaft(0.1, 0.02, 1, "cowper").replace(
        "supports = [\n  { node = 0, fixed = [\"u_x\", \"u_y\", \"u_z\"] },\n  { node = 1, fixed = [\"u_y\", \"u_z\"] },\n]",
        "supports = [\n  { node = 0, fixed = [\"u_x\", \"u_y\", \"u_z\", \"theta_y\", \"theta_z\"] },\n  { node = 1, fixed = [\"u_x\", \"u_y\", \"u_z\", \"theta_y\", \"theta_z\"] },\n]",
    );
    assert!(text.contains("theta_y"), "test bug");
    let mut model = common::load(&text).build().unwrap();
    let err = modal(&mut model, 0.0).unwrap_err().to_string();
    assert!(err.contains("every DOF"), "{err}");
    // Compression beyond the Euler load: the first mode turns into a divergent root.
    let (l, d): (f64, f64) = (1.0, 0.02);
    let euler_load = PI * PI * E * PI * d.powi(4) / 64.0 / (l * l);
    let text = pinned_shaft(l, d, 20, "none")
        .replace("shear = \"none\"", &format!("shear = \"none\"\naxial_force = \"{} N\"", -1.2 * euler_load));
    let mut model = common::load(&text).build().unwrap();
    let r = modal(&mut model, 0.0).unwrap();
    assert_eq!(r.divergent_roots.len(), 2, "both planes buckle: {:?}", r.divergent_roots);
}

/// A node held radially by nine preloaded Hertz contacts around it (a caricature of a
/// preloaded ball bearing): the loads cancel only to rounding at the centre.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
struct TestPreloadedRing {
    body: String,
    #[serde(skip)]
    target: Option<raceway_core::model::BodyRef>,
}

#[typetag::serde(name = "test_preloaded_ring")]
impl raceway_core::element::ForceElement for TestPreloadedRing {
    fn bind(&mut self, r: &mut raceway_core::model::Resolver) -> Result<(), raceway_core::model::BuildError> {
        self.target = Some(r.body("body", &self.body)?);
        Ok(())
    }
    fn apply(&mut self, ctx: &raceway_core::model::Context, loads: &mut raceway_core::model::Loads) {
        let t = self.target.unwrap();
        let p = ctx.kinematics(t).position;
        let (k, delta0) = (1e10, 1e-5);
        let mut f = raceway_core::math::Vec3::zeros();
        for j in 0..9 {
            let psi = 2.0 * PI * j as f64 / 9.0;
            let n = raceway_core::math::Vec3::new(0.0, psi.cos(), psi.sin());
            let delta = (delta0 + p.dot(&n)).max(0.0);
            f -= n * (k * delta.powf(1.5));
        }
        loads.add(t, f, raceway_core::math::Vec3::zeros());
    }
}

#[test]
fn newton_converges_when_the_residual_is_at_rounding_level() {
    // Review finding: with a preloaded nonlinear support the initial residual is ~1e-13 N, not
    // zero; the equilibrium must be accepted (and the preload stiffness found), not rejected.
    let text = pinned_shaft(1.0, 0.02, 10, "cowper")
        + "\n[[element]]\ntype = \"test_preloaded_ring\"\nbody = \"rotor.n5\"\n";
    let mut model = common::load(&text).build().unwrap();
    let r = static_deflection(&mut model, 0.0).unwrap();
    assert!(r.displacement[5][1].abs() < 1e-12, "{:?}", r.displacement[5]);
    let base = lateral_frequencies(&pinned_shaft(1.0, 0.02, 10, "cowper"), 0.0)[0];
    let with_ring = lateral_frequencies(&text, 0.0)[0];
    assert!(with_ring > 1.5 * base, "the preloaded ring must stiffen the shaft: {with_ring} vs {base} Hz");
}

#[test]
fn a_run_can_start_from_the_static_equilibrium() {
    // Review finding: started undeformed, the preloaded rotor on its ball-bearing springs rings
    // axially (the 565 Hz axial mode is almost undamped); started from the static equilibrium
    // (`simulation.initial_state = "static_equilibrium"`) the bearing force stays at its
    // 1180 N preload. Tolerances: within 1 % of 1180 N and steady to 0.1 N over 5 ms, against
    // a swing of more than 20 N from the undeformed start.
    let path = format!("{}/scenes/rotor-table2-ball-bearings.toml", env!("CARGO_MANIFEST_DIR"));
    let swing = |initial: &str| {
        let o = [
            raceway_core::scene::Override::parse(&format!("simulation.initial_state={initial}")).unwrap(),
            raceway_core::scene::Override::parse("simulation.duration=\"5 ms\"").unwrap(),
            raceway_core::scene::Override::parse("output.channels=[\"left.force.x\"]").unwrap(),
        ];
        let s = LoadedScene::from_file(std::path::Path::new(&path), &o).unwrap_or_else(|e| panic!("{e}"));
        let dir = tempfile::tempdir().unwrap();
        raceway_core::sim::run(
            &s,
            raceway_core::sim::RunOptions {
                out_dir: dir.path().into(),
                duration: None,
                progress: None,
                stop: None,
            },
        )
        .unwrap();
        let (rows, cols, data) = raceway_core::record::read_npy(&dir.path().join("channels.npy")).unwrap();
        let f: Vec<f64> = (0..rows).map(|r| data[r * cols + 1]).collect();
        let (lo, hi) = f.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(*v), a.1.max(*v)));
        (f[0], hi - lo)
    };
    let (f0, steady) = swing("\"static_equilibrium\"");
    let (_, ringing) = swing("\"as_given\"");
    eprintln!(
        "measured: left bearing axial force {f0:.2} N, swing {steady:.3e} N from equilibrium, {ringing:.1} N undeformed"
    );
    assert!((f0.abs() - 1180.0).abs() < 0.01 * 1180.0, "{f0}");
    assert!(steady < 0.1, "{steady}");
    assert!(ringing > 20.0, "{ringing}");
}

#[test]
fn hollow_and_stepped_sections() {
    // Hollow: a slender pinned tube (OD 40, ID 30 mm, L = 2 m, shear off) against
    // Euler–Bernoulli with the tube's A and I, first mode within 0.5 %. Stepped: a shaft written
    // as two equal-diameter segments (8 + 12 elements) must give exactly the frequencies of the
    // single-segment mesh with the same nodes (20 equal elements), and a real step (half of it
    // at Ø30 mm) must lie between the uniform Ø20 and Ø30 shafts.
    let (l, od, id): (f64, f64, f64) = (2.0, 0.04, 0.03);
    let tube = pinned_shaft(l, od, 20, "none").replace(
        &format!("outer_diameter = \"{od} m\""),
        &format!("outer_diameter = \"{od} m\", inner_diameter = \"{id} m\""),
    );
    assert!(tube.contains("inner_diameter"), "test bug");
    let f = lateral_frequencies(&tube, 0.0)[0];
    let (a, i) = (PI / 4.0 * (od * od - id * id), PI / 64.0 * (od.powi(4) - id.powi(4)));
    let exact = (PI / l).powi(2) * (E * i / (RHO * a)).sqrt() / (2.0 * PI);
    eprintln!("measured: hollow tube first mode {f:.4} Hz vs Euler–Bernoulli {exact:.4} Hz");
    assert!((f - exact).abs() / exact < 5e-3);
    let one = lateral_frequencies(&pinned_shaft(1.0, 0.02, 20, "cowper"), 0.0);
    let two_segments = pinned_shaft(1.0, 0.02, 20, "cowper").replace(
        "segments = [{ length = \"1 m\", outer_diameter = \"0.02 m\", elements = 20 }]",
        "segments = [{ length = \"0.4 m\", outer_diameter = \"0.02 m\", elements = 8 }, { length = \"0.6 m\", outer_diameter = \"0.02 m\", elements = 12 }]",
    );
    assert!(two_segments.contains("0.4 m"), "test bug");
    let two = lateral_frequencies(&two_segments, 0.0);
    for k in 0..3 {
        assert!((one[k] - two[k]).abs() < 1e-9 * one[k], "{} vs {}", one[k], two[k]);
    }
    let stepped = two_segments.replacen(
        "outer_diameter = \"0.02 m\", elements = 12",
        "outer_diameter = \"0.03 m\", elements = 12",
        1,
    );
    let fs = lateral_frequencies(&stepped, 0.0)[0];
    let f30 = lateral_frequencies(&pinned_shaft(1.0, 0.03, 20, "cowper"), 0.0)[0];
    eprintln!("measured: stepped shaft {fs:.3} Hz between Ø20 {:.3} and Ø30 {f30:.3} Hz", one[0]);
    assert!(fs > one[0] && fs < f30, "{} < {fs} < {f30}", one[0]);
}
