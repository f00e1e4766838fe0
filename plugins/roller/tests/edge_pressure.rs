//! Edge stress along a roller on an elastic half-space (issue 14 "Show": "crowned roller under
//! tilt: edge stress peaks with a flat roller, removed by the logarithmic profile"), with the
//! influence-coefficient solver `raceway_roller::edge_pressure` on the CRB-70 roller's inner
//! contact (D = l = 10 mm, R = 4.2857 mm, steel E′ = 208 GPa/(1 − 0.3²), Q = 1200 N). Run with
//! `-- --nocapture` to see the figures.

use raceway_roller::edge_pressure::{EdgeContact, EdgePressure, line_contact_peak};
use raceway_tribology::slices::RollerProfile;

const EP: f64 = 208e9 / (1.0 - 0.09);
const R: f64 = 0.005 * (1.0 - 1.0 / 7.0);
const L: f64 = 0.01;
const Q: f64 = 1200.0;

fn profile(text: &str) -> RollerProfile {
    toml::from_str::<toml::Value>(&format!("p = {text}")).unwrap()["p"].clone().try_into().unwrap()
}

fn solve(text: &str, length: f64, load: f64, tilt: f64, strips: usize) -> EdgePressure {
    let drop = profile(text).drop_fn(length, EP, R).unwrap();
    let c = EdgeContact { length, radius: R, e_prime: EP, drop: &drop, strips };
    let e = c.solve(load, tilt).unwrap();
    let sum: f64 = e.loads.iter().sum();
    assert!((sum / load - 1.0).abs() < 1e-9, "load sum {sum}");
    e
}

/// A long flat roller is a 2D line contact far from its ends, up to the half-space's
/// logarithm: the displacement of a line load on a half-space grows as ln(distance to the ends),
/// so a flat roller's middle carries a little less than the mean and its pressure approaches the
/// 2D Hertz p_max = √(w E′/(2πR)) of the mean load per length (the issue's √(w E′/(πR)) with its
/// E′ the half of ours) only as ln(l/b) grows. Measured at w = 120 N/mm (b = 0.076 mm): l = 10
/// and 40 mm (l/b 132, 530). Tolerance 3.5 % at 40 mm (the estimate of the logarithm's share
/// ln(4/3)/(2 ln(l/b)) of the displacement between the middle and the quarter points is 2.3 %,
/// which the strip loads must make up), and the deviation must fall as the roller lengthens.
#[test]
fn a_long_flat_roller_approaches_the_2d_hertz_pressure() {
    let mut dev = Vec::new();
    for (l, strips) in [(0.01, 20), (0.04, 80)] {
        let q = 120e3 * l;
        let e = solve(r#"{ type = "flat" }"#, l, q, 0.0, strips);
        let hertz = line_contact_peak(q / l, R, EP);
        let mid = &e.loads[strips / 4..3 * strips / 4];
        let (lo, hi) = mid.iter().fold((f64::MAX, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        eprintln!(
            "measured l = {:.0} mm: middle {:.2} MPa against 2D Hertz {:.2} MPa ({:+.3} %); middle half loads within {:.3} %; end strip {:.1} MPa; approach {:.4} µm",
            l * 1e3,
            e.centre() * 1e-6,
            hertz * 1e-6,
            100.0 * (e.centre() / hertz - 1.0),
            100.0 * (hi / lo - 1.0),
            e.pressures[0] * 1e-6,
            e.approach * 1e6
        );
        dev.push(e.centre() / hertz - 1.0);
    }
    assert!(dev[1].abs() < 0.035, "middle of the 40 mm roller {:+.4} from 2D Hertz", dev[1]);
    assert!(dev[1].abs() < dev[0].abs(), "the deviation does not fall with the length: {dev:?}");
    // regression (this solver, 2026-12-17)
    assert!((dev[1] + 0.03075).abs() < 2e-4, "{dev:?}");
}

/// The flat 10 mm roller at 1200 N: the end strips carry the classic end-stress peak (the
/// half-space theory's edge singularity, resolved by the strip width: the ratio grows as the
/// strips narrow). The Lundberg and Johns–Gohar logarithmic profiles at their design load 1200 N
/// take the peak away (the pressure uniform along the roller, the end strip not above the
/// middle). Under 1 mrad of tilt (5 µm at the roller ends, against the log profiles' 0.9 µm drop
/// at the end strip) they stay edge-loaded: their peak is lower than the flat roller's but still
/// on the end strip; the circular crown (10 µm end drop) moves it inside. Regression values
/// (this solver, 2026-12-17).
#[test]
fn flat_rollers_peak_at_the_ends_and_logarithmic_profiles_remove_it() {
    let hertz = line_contact_peak(Q / L, R, EP);
    let flat30 = solve(r#"{ type = "flat" }"#, L, Q, 0.0, 30);
    let flat60 = solve(r#"{ type = "flat" }"#, L, Q, 0.0, 60);
    let ratio = |e: &EdgePressure| e.pressures[0] / e.centre();
    eprintln!(
        "measured flat: 30 strips end/middle {:.4} (end {:.1}, middle {:.1} MPa), 60 strips {:.4}; 2D Hertz {:.1} MPa",
        ratio(&flat30),
        flat30.pressures[0] * 1e-6,
        flat30.centre() * 1e-6,
        ratio(&flat60),
        hertz * 1e-6
    );
    // (peak at tilt 0, end strip, middle, spread over the middle 24 strips, peak at 1 mrad, its strip)
    let mut rows = Vec::new();
    for text in [
        r#"{ type = "flat" }"#,
        r#"{ type = "circular", drop = "10 um", crowned_length = "2 mm" }"#,
        r#"{ type = "lundberg", design_load = "1200 N" }"#,
        r#"{ type = "johns_gohar", design_load = "1200 N" }"#,
    ] {
        let e0 = solve(text, L, Q, 0.0, 30);
        let e1 = solve(text, L, Q, 1e-3, 30);
        let n = e0.pressures.len();
        let middle = &e0.pressures[3..n - 3];
        let (lo, hi) = middle.iter().fold((f64::MAX, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let at = e1.pressures.iter().position(|&p| p == e1.peak()).unwrap();
        eprintln!(
            "measured {text}: tilt 0 peak {:.1} MPa, end {:.1}, middle {:.1}, spread over the middle 24 strips {:.2} %; 1 mrad peak {:.1} MPa at strip {at}, ends {:.1} / {:.1} MPa",
            e0.peak() * 1e-6,
            e0.pressures[0] * 1e-6,
            e0.centre() * 1e-6,
            100.0 * (hi / lo - 1.0),
            e1.peak() * 1e-6,
            e1.pressures[0] * 1e-6,
            e1.pressures[n - 1] * 1e-6
        );
        rows.push((e0.peak(), e0.pressures[0], e0.centre(), hi / lo - 1.0, e1.peak(), at));
    }
    assert!(ratio(&flat30) > 1.2 && ratio(&flat60) > ratio(&flat30), "no end peak");
    let (flat, circ) = (rows[0], rows[1]);
    assert_eq!(flat.5, 29, "the tilted flat roller peaks at its +y end");
    assert!(circ.5 < 29 && circ.4 < flat.4, "the crown moves the tilted peak inside");
    for (name, p) in [("lundberg", rows[2]), ("johns_gohar", rows[3])] {
        assert!(p.1 <= p.2 * 1.01, "{name}: end {} above the middle {}", p.1, p.2);
        assert!(p.3 < 0.01, "{name}: middle spread {}", p.3);
        assert!(p.4 < flat.4, "{name}: tilted peak {} against the flat roller's {}", p.4, flat.4);
    }
    // Lundberg's profile is the half-space displacement of a uniform line load: at its design
    // load the pressure is the 2D Hertz value all along (an independent check of the solver)
    let lund = rows[2];
    assert!((lund.2 / hertz - 1.0).abs() < 1e-3, "Lundberg middle {} against 2D Hertz {hertz}", lund.2);
    // regression (this solver, 30 strips, 2026-12-17), MPa
    let close = |a: f64, b: f64| (a * 1e-6 - b).abs() < 0.2;
    assert!((ratio(&flat30) - 1.2608).abs() < 2e-4 && (ratio(&flat60) - 1.4152).abs() < 2e-4);
    assert!(
        close(flat.4, 2085.3) && close(circ.4, 1630.7) && close(lund.4, 1917.6) && close(rows[3].4, 1922.5)
    );
}

/// A logarithmic profile designed for the misalignment: Fujiwara & Kawase's modified Johns–Gohar
/// profile (NTN Technical Review 75, 2007) with K1 = 5, K2 = 0.85, z_m = 12 µm for 1200 N and
/// 1 mrad — K1 chosen from a coarse search (K1 1–30, K2 0.4–1, z_m 4–30 µm) for the lowest 1 mrad
/// peak that keeps the peak off the end strips; z_m beyond ≈ 12 µm no longer matters at 30
/// strips, the drop at the end-strip centre being set by K1). At 1 mrad the peak is inside the
/// roller and the end strip well below it (the edge peak removed), far below the flat roller's
/// and the 1200 N Lundberg profile's end peaks; the price is a higher pressure at zero tilt (the
/// crown carries the load in the middle). Independent check: the slice model (independent
/// slices, Palmgren (K/n) δ^(10/9), the same profile and tilt, bisection on the approach) gives
/// the load profile along the roller; where the pressure is smooth (no edge peak) the half-space
/// strips and the slices agree on the peak load per length and its place. Regression values
/// (this solver, 30 strips, 2026-12-17).
#[test]
fn a_profile_designed_for_the_tilt_removes_the_tilted_edge_peak() {
    let fk =
        r#"{ type = "fujiwara_kawase", design_load = "1200 N", k1 = 5.0, k2 = 0.85, end_drop = "12 um" }"#;
    let flat = solve(r#"{ type = "flat" }"#, L, Q, 1e-3, 30);
    let lund = solve(r#"{ type = "lundberg", design_load = "1200 N" }"#, L, Q, 1e-3, 30);
    let e0 = solve(fk, L, Q, 0.0, 30);
    let e1 = solve(fk, L, Q, 1e-3, 30);
    let n = e1.pressures.len();
    let at = e1.pressures.iter().position(|&p| p == e1.peak()).unwrap();
    // the slice model on the same profile and tilt
    let drop = profile(fk).drop_fn(L, EP, R).unwrap();
    let k = raceway_tribology::slices::LineContactLaw::Palmgren.stiffness(EP, L);
    let sl = raceway_tribology::slices::Slices::new(L, n, k, &drop);
    let loads = |d: f64| -> Vec<f64> {
        sl.x.iter().zip(&sl.drop).map(|(&x, &p)| sl.load(d + 1e-3 * x - p).0).collect()
    };
    let (mut lo, mut hi) = (0.0, 1e-4);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if loads(mid).iter().sum::<f64>() > Q { hi = mid } else { lo = mid }
    }
    let w_slices: Vec<f64> = loads(hi).iter().map(|x| x * n as f64 / L).collect();
    let w_strips: Vec<f64> = e1.loads.iter().map(|x| x * n as f64 / L).collect();
    let at_slices = w_slices.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap().0;
    let (ws, wh) = (w_slices[at_slices], w_strips[at]);
    eprintln!(
        "measured Fujiwara-Kawase (K1 5, K2 0.85, 12 um): tilt 0 peak {:.1} MPa (middle {:.1}); 1 mrad peak {:.1} MPa at strip {at}, end strips {:.1} / {:.1} MPa; flat {:.1}, Lundberg {:.1} MPa at 1 mrad",
        e0.peak() * 1e-6,
        e0.centre() * 1e-6,
        e1.peak() * 1e-6,
        e1.pressures[0] * 1e-6,
        e1.pressures[n - 1] * 1e-6,
        flat.peak() * 1e-6,
        lund.peak() * 1e-6
    );
    eprintln!(
        "measured peak load per length at 1 mrad: half-space {:.2} N/mm at strip {at}, slices {:.2} N/mm at slice {at_slices} ({:+.2} %)",
        wh * 1e-3,
        ws * 1e-3,
        100.0 * (wh / ws - 1.0)
    );
    assert!(at > 0 && at < n - 1, "the tilted peak on an end strip ({at})");
    assert!(
        e1.pressures[n - 1] < 0.9 * e1.peak(),
        "end strip {} against the peak {}",
        e1.pressures[n - 1],
        e1.peak()
    );
    assert!(
        e1.peak() < 0.75 * flat.peak() && e1.peak() < 0.8 * lund.peak(),
        "{} {} {}",
        e1.peak(),
        flat.peak(),
        lund.peak()
    );
    // the half-space couples the strips: near the roller's end a strip has fewer neighbours
    // loading its surface, so it is stiffer than an independent slice and takes more load (the
    // edge effect, here softened by the crown): the peak higher and further out than the slices'
    assert!(at > at_slices && wh > ws, "peak {wh} at {at} against the slices' {ws} at {at_slices}");
    // regression of both (2026-12-17): 261.28 N/mm at strip 27, 231.96 N/mm at slice 25
    assert!(
        at == 27 && at_slices == 25 && (wh * 1e-3 - 261.28).abs() < 0.02 && (ws * 1e-3 - 231.96).abs() < 0.02
    );
    // regression (this solver, 30 strips, 2026-12-17), MPa
    let close = |a: f64, b: f64| (a * 1e-6 - b).abs() < 0.2;
    assert!(close(e0.peak(), FK_PEAK_0) && close(e1.peak(), FK_PEAK_1), "{} {}", e0.peak(), e1.peak());
}

const FK_PEAK_0: f64 = 1120.7;
const FK_PEAK_1: f64 = 1489.2;
