//! Reference rating life from the internal load distribution (ISO/TS 16281, Lundberg–Palmgren;
//! physics-notes-2 §3.7).
//!
//! Per ring: contact (or lamina) capacities Q_c, equivalent loads
//! Q_e = (Σ_j Q_j^m / Z)^(1/m) over the Z elements — m = 3 (point) / 4 (line lamina) for the
//! ring rotating relative to the load, 10/3 / 4.5 for the stationary ring — lamina lives
//! (q_c/q_e)^c with c = 3 / 4, and the bearing life
//! L = [Σ_rings Σ_laminae L_k^(−e)]^(−1/e), e = 10/9 (point) or 9/8 (line). A ball is one
//! lamina; a roller sliced into n_s laminae has q_c = Q_c (1/n_s)^(7/9).
//!
//! Capacities: [`capacities_from_rating_ball`] / [`capacities_from_rating_roller`] derive them
//! from the ISO 281 C (the ISO/TS route: lives comparable with L10, the default), and
//! [`lundberg_palmgren_ball`] / [`lundberg_palmgren_roller`] give the raw Lundberg–Palmgren
//! values (A = 98.07 / 552 N·mm units, about b_m³ ≈ 2.2 shorter lives for balls).
//!
//! A lamina stress factor (ISO/TS's edge factor for unprofiled rollers) is the caller's: it
//! multiplies the lamina loads handed in.

use super::ContactKind;
use super::rating::RatingGeometry;
use serde::Serialize;

/// Whole-contact dynamic capacities Q_c of the inner and outer raceway (N).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactCapacities {
    /// Inner raceway.
    pub inner: f64,
    /// Outer raceway.
    pub outer: f64,
}

/// ISO/TS 16281 ball capacities from the ISO 281 rating `c` (N), the geometry and the groove
/// conformities f_i, f_o (r/D).
pub fn capacities_from_rating_ball(c: f64, g: &RatingGeometry, fi: f64, fo: f64) -> ContactCapacities {
    let gm = g.gamma();
    let ratio = (fi * (2.0 * fo - 1.0) / (fo * (2.0 * fi - 1.0))).powf(0.41);
    let qr = 1.044 * ((1.0 - gm) / (1.0 + gm)).powf(1.72) * ratio;
    let base = c / (g.elements as f64 * g.contact_angle.cos() * (g.rows as f64).powf(0.7));
    ContactCapacities {
        inner: base / 0.407 * (1.0 + qr.powf(10.0 / 3.0)).powf(0.3),
        outer: base / 0.389 * (1.0 + qr.powf(-10.0 / 3.0)).powf(0.3),
    }
}

/// ISO/TS 16281 roller capacities (whole length) from the ISO 281 rating `c` (N).
pub fn capacities_from_rating_roller(c: f64, g: &RatingGeometry) -> ContactCapacities {
    let gm = g.gamma();
    let q = 1.038 * ((1.0 - gm) / (1.0 + gm)).powf(143.0 / 108.0);
    let base = c / (0.83 * g.elements as f64 * g.contact_angle.cos() * (g.rows as f64).powf(7.0 / 9.0));
    ContactCapacities {
        inner: base / 0.378 * (1.0 + q.powf(4.5)).powf(2.0 / 9.0),
        outer: base / 0.364 * (1.0 + q.powf(-4.5)).powf(2.0 / 9.0),
    }
}

/// Raw Lundberg–Palmgren ball–raceway capacity (N) at contact angle `alpha` (rad) with
/// conformity `f`: A (2f/(2f−1))^0.41 (1 ∓ γ)^1.39/(1 ± γ)^(1/3) (γ/cos α)^0.3 D^1.8 Z^(−1/3).
pub fn lundberg_palmgren_ball(g: &RatingGeometry, alpha: f64, f: f64, inner: bool) -> f64 {
    let d = g.element_diameter * 1e3;
    let gm = d * alpha.cos() / (g.pitch_diameter * 1e3);
    let s = if inner { -1.0 } else { 1.0 };
    98.07 * (2.0 * f / (2.0 * f - 1.0)).powf(0.41) * (1.0 + s * gm).powf(1.39)
        / (1.0 - s * gm).powf(1.0 / 3.0)
        * (gm / alpha.cos()).powf(0.3)
        * d.powf(1.8)
        * (g.elements as f64).powf(-1.0 / 3.0)
}

/// Raw Lundberg–Palmgren roller–raceway capacity (N), whole length:
/// 552 (1 ∓ γ)^(29/27)/(1 ± γ)^(1/4) (γ/cos α)^(2/9) D^(29/27) l^(7/9) Z^(−1/4).
pub fn lundberg_palmgren_roller(g: &RatingGeometry, inner: bool) -> f64 {
    let (d, l) = (g.element_diameter * 1e3, g.roller_length * 1e3);
    let gm = g.gamma();
    let s = if inner { -1.0 } else { 1.0 };
    552.0 * (1.0 + s * gm).powf(29.0 / 27.0) / (1.0 - s * gm).powf(0.25)
        * (gm / g.contact_angle.cos()).powf(2.0 / 9.0)
        * d.powf(29.0 / 27.0)
        * l.powf(7.0 / 9.0)
        * (g.elements as f64).powf(-0.25)
}

/// One ring's contacts for the reference life.
#[derive(Clone, Copy, Debug)]
pub struct RingLoading<'a> {
    /// Whole-contact capacity Q_c (N).
    pub capacity: f64,
    /// Contact loads (N), element-major: `loads[j * laminae + k]` is lamina k of element j
    /// (every element, loaded or not: the mean is over all Z).
    pub loads: &'a [f64],
    /// Laminae per element (1 for a ball).
    pub laminae: usize,
    /// Whether this ring rotates relative to the load (the inner ring under a fixed-direction
    /// load on a rotating shaft).
    pub rotating: bool,
}

/// One ring's share of the reference life.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RingLife {
    /// Capacity per lamina q_c (N) (= Q_c for a ball).
    pub lamina_capacity_n: f64,
    /// Equivalent load Q_e = Q_c L_ring^(−1/c) (N); for a ball the ring's mean contact load.
    pub equivalent_load_n: f64,
    /// Ring life (Mrev).
    pub life_mrev: f64,
}

/// The reference rating life.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ReferenceLife {
    /// Inner ring.
    pub inner: RingLife,
    /// Outer ring.
    pub outer: RingLife,
    /// Bearing reference rating life L10r (Mrev).
    pub life_mrev: f64,
}

/// Σ_k (q_e,k/q_c)^(c e) of one ring, and its lamina capacity.
fn ring_damage(kind: ContactKind, r: &RingLoading) -> (f64, f64) {
    let ns = r.laminae.max(1);
    let z = (r.loads.len() / ns).max(1);
    let qc = r.capacity * (1.0 / ns as f64).powf(7.0 / 9.0);
    let m = if r.rotating { kind.rotating_mean_exponent() } else { kind.stationary_mean_exponent() };
    let ce = kind.ring_exponent() * kind.weibull_slope();
    let mut damage = 0.0;
    for k in 0..ns {
        let sum: f64 = (0..z).map(|j| r.loads[j * ns + k].max(0.0).powf(m)).sum();
        let qe = (sum / z as f64).powf(1.0 / m);
        damage += (qe / qc).powf(ce);
    }
    (damage, qc)
}

fn ring_life(kind: ContactKind, damage: f64, qc: f64, capacity: f64) -> RingLife {
    let life = damage.powf(-1.0 / kind.weibull_slope());
    RingLife {
        lamina_capacity_n: qc,
        equivalent_load_n: capacity * life.powf(-1.0 / kind.ring_exponent()),
        life_mrev: life,
    }
}

/// The reference rating life of a bearing whose rings carry `inner` and `outer`.
pub fn reference_rating_life(kind: ContactKind, inner: &RingLoading, outer: &RingLoading) -> ReferenceLife {
    let (di, qci) = ring_damage(kind, inner);
    let (do_, qco) = ring_damage(kind, outer);
    ReferenceLife {
        inner: ring_life(kind, di, qci, inner.capacity),
        outer: ring_life(kind, do_, qco, outer.capacity),
        life_mrev: (di + do_).powf(-1.0 / kind.weibull_slope()),
    }
}

/// The equivalent of a contact's load history for the reference life (N): the mean of Q^m over
/// the samples, to the power 1/m, with m the ring's equivalent-load exponent
/// ([`ContactKind::rotating_mean_exponent`] or [`ContactKind::stationary_mean_exponent`]). Damage
/// adds linearly in time (Palmgren–Miner), so a run's history enters as its m-th-power mean; for
/// the ring rotating relative to the load this is the cubic mean (points). With every element's
/// history covering the same azimuths, Σ_j Q_eq,j^m / Z is the mean over azimuth of Q(ψ)^m that
/// [`reference_rating_life`] forms from one distribution, so a steady run gives the quasi-static
/// life. Samples are taken as equally spaced in time; negative ones count as unloaded; 0 for an
/// empty history.
pub fn time_equivalent_load(history: &[f64], m: f64) -> f64 {
    if history.is_empty() {
        return 0.0;
    }
    let mean = history.iter().map(|q| q.max(0.0).powf(m)).sum::<f64>() / history.len() as f64;
    mean.powf(1.0 / m)
}

#[cfg(test)]
mod tests {
    use super::super::rating::tests::{crb70, table2};
    use super::super::rel;
    use super::*;

    fn equal(kind: ContactKind, cap: ContactCapacities, qi: f64, qo: f64) -> ReferenceLife {
        let (li, lo) = (vec![qi; 12], vec![qo; 12]);
        let inner = RingLoading { capacity: cap.inner, loads: &li, laminae: 1, rotating: true };
        let outer = RingLoading { capacity: cap.outer, loads: &lo, laminae: 1, rotating: false };
        reference_rating_life(kind, &inner, &outer)
    }

    #[test]
    fn table2_lundberg_palmgren_matches_the_worked_example() {
        // notes-2 §3.8: static α 17.977°, Q 318.61 N → Q_c 6503/10 392, L 8503/34 698 → 7165 Mrev;
        // 5400 rpm: α_i 18.574°, Q_i 308.71; α_o 17.533°, Q_o 321.35 → 6511/10 399, 7731 Mrev
        let g = table2();
        for (ai, ao, qi, qo, ci, co, li, lo, l) in [
            (17.977, 17.977, 318.61, 318.61, 6503.0, 10_392.0, 8503.0, 34_698.0, 7165.0),
            (18.574, 17.533, 308.71, 321.35, 6511.0, 10_399.0, 9382.0, 33_890.0, 7731.0),
        ] {
            let cap = ContactCapacities {
                inner: lundberg_palmgren_ball(&g, f64::to_radians(ai), 0.52, true),
                outer: lundberg_palmgren_ball(&g, f64::to_radians(ao), 0.53, false),
            };
            assert!(rel(cap.inner, ci) < 2e-4 && rel(cap.outer, co) < 2e-4, "{cap:?}");
            let r = equal(ContactKind::Point, cap, qi, qo);
            assert!(rel(r.inner.life_mrev, li) < 5e-4 && rel(r.outer.life_mrev, lo) < 5e-4, "{r:?}");
            assert!(rel(r.life_mrev, l) < 5e-4, "{r:?}");
            assert!(rel(r.inner.equivalent_load_n, qi) < 1e-12);
        }
    }

    #[test]
    fn table2_iso_ts_route_matches_the_worked_example() {
        // notes-2 §3.8: Q_ci 8243, Q_ce 13 317 from C = 36 502 N; L10r 14 674 (static), 15 790 (5400 rpm)
        let cap = capacities_from_rating_ball(36_502.0, &table2(), 0.52, 0.53);
        assert!(rel(cap.inner, 8243.0) < 2e-4 && rel(cap.outer, 13_317.0) < 2e-4, "{cap:?}");
        let r = equal(ContactKind::Point, cap, 318.61, 318.61);
        assert!(rel(r.life_mrev, 14_674.0) < 5e-4, "{r:?}");
        let r = equal(ContactKind::Point, cap, 308.71, 321.35);
        assert!(rel(r.life_mrev, 15_790.0) < 5e-4, "{r:?}");
    }

    #[test]
    fn crb70_lamina_life_matches_the_worked_example() {
        // notes-2 §3.8 CRB-70: LP Q_c 10 606/15 524; ISO/TS 11 621/17 016, q_ci 825 N;
        // 30 laminae, straight roller: 6409 Mrev, with the ISO/TS edge factor 1849 Mrev
        let g = crb70();
        assert!(rel(lundberg_palmgren_roller(&g, true), 10_606.0) < 2e-4);
        assert!(rel(lundberg_palmgren_roller(&g, false), 15_524.0) < 2e-4);
        let cap = capacities_from_rating_roller(52_391.0, &g);
        assert!(rel(cap.inner, 11_621.0) < 2e-4 && rel(cap.outer, 17_016.0) < 2e-4, "{cap:?}");
        // the notes' distribution: rigid rings, slices c_s (δ_r cos ψ − P_d/2)^(10/9), mm units
        let (ns, z, pd, fr) = (30, 15, 0.025, 6000.0);
        let cs = 35_948.0 * 10f64.powf(8.0 / 9.0) / ns as f64;
        let psi: Vec<f64> = (0..z).map(|j| 2.0 * std::f64::consts::PI * j as f64 / z as f64).collect();
        let slice = |dr: f64, p: f64| cs * (dr * p.cos() - pd / 2.0).max(0.0).powf(10.0 / 9.0);
        let total = |dr: f64| psi.iter().map(|&p| ns as f64 * slice(dr, p) * p.cos()).sum::<f64>();
        let (mut lo, mut hi) = (pd / 2.0, 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if total(mid) > fr { hi = mid } else { lo = mid }
        }
        let dr = 0.5 * (lo + hi);
        for (edge, want) in [(false, 6409.0), (true, 1849.0)] {
            let f = |k: usize| {
                if !edge {
                    return 1.0;
                }
                let x = (2.0 * (k + 1) as f64 - ns as f64 - 1.0) / (2.0 * ns as f64 - 2.0);
                1.0 - 0.01 / (1.985 * x.abs()).ln()
            };
            let loads: Vec<f64> = psi
                .iter()
                .flat_map(|&p| (0..ns).map(move |k| (p, k)))
                .map(|(p, k)| f(k) * slice(dr, p))
                .collect();
            let inner = RingLoading { capacity: cap.inner, loads: &loads, laminae: ns, rotating: true };
            let outer = RingLoading { capacity: cap.outer, loads: &loads, laminae: ns, rotating: false };
            let r = reference_rating_life(ContactKind::Line, &inner, &outer);
            assert!(rel(r.inner.lamina_capacity_n, 825.0) < 1e-3);
            assert!(rel(r.life_mrev, want) < 1e-3, "edge {edge}: {}", r.life_mrev);
        }
    }

    #[test]
    fn time_equivalent_is_the_power_mean() {
        assert_eq!(time_equivalent_load(&[], 3.0), 0.0);
        assert!(rel(time_equivalent_load(&[300.0; 7], 3.0), 300.0) < 1e-15);
        // (½(100³ + 200³))^(1/3) = 165.096…; negative samples count as zero load
        assert!(rel(time_equivalent_load(&[100.0, 200.0], 3.0), 165.096_362_444_731_5) < 1e-12);
        assert!(rel(time_equivalent_load(&[-5.0, 200.0], 3.0), 200.0 * 0.5f64.cbrt()) < 1e-12);
        // the stationary ring's 10/3 mean weighs the peak more than the cubic one
        assert!(
            time_equivalent_load(&[100.0, 200.0], 10.0 / 3.0) > time_equivalent_load(&[100.0, 200.0], 3.0)
        );
    }

    #[test]
    fn unequal_loads_shorten_the_life_at_equal_total() {
        let cap = capacities_from_rating_ball(36_502.0, &table2(), 0.52, 0.53);
        let even = equal(ContactKind::Point, cap, 300.0, 300.0).life_mrev;
        let loads: Vec<f64> = (0..12).map(|j| if j % 2 == 0 { 450.0 } else { 150.0 }).collect();
        let inner = RingLoading { capacity: cap.inner, loads: &loads, laminae: 1, rotating: true };
        let outer = RingLoading { capacity: cap.outer, loads: &loads, laminae: 1, rotating: false };
        assert!(reference_rating_life(ContactKind::Point, &inner, &outer).life_mrev < 0.6 * even);
    }
}
