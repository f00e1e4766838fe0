//! Hertz contact (physics-notes §2.2–2.3, Hamrock & Dowson 1981, Harris): elliptical point
//! contact from the two principal radii of the curvature sum, by the exact elliptic-integral
//! solution or by the Hamrock–Brewe (1983) / Hamrock (1994) closed forms; inner and outer
//! contacts in series; and Palmgren's line-contact law Q = K δ^(10/9) for cage lands.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// How to find the ellipticity and the elliptic integrals.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HertzMethod {
    /// Solve F(ρ) = [(k²+1)𝓔 − 2𝓕]/[(k²−1)𝓔] for k with exact complete elliptic integrals.
    #[default]
    Exact,
    /// Hamrock & Brewe (1983): k ≈ 1.0339 α_r^0.6360, 𝓔 ≈ 1.0003 + 0.5968/α_r,
    /// 𝓕 ≈ 1.5277 + 0.6023 ln α_r.
    HamrockBrewe,
    /// Hamrock (1994): k ≈ α_r^(2/π), 𝓔 ≈ 1 + (π/2 − 1)/α_r, 𝓕 ≈ π/2 + (π/2 − 1) ln α_r.
    Hamrock1994,
}

/// Errors of contact set-up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    /// A radius or modulus that cannot make a contact.
    #[error("{0}")]
    Invalid(String),
}

/// Effective modulus E′ = 2 / [(1 − ν_a²)/E_a + (1 − ν_b²)/E_b] (physics-notes §2.2).
pub fn effective_modulus(e_a: f64, nu_a: f64, e_b: f64, nu_b: f64) -> f64 {
    2.0 / ((1.0 - nu_a * nu_a) / e_a + (1.0 - nu_b * nu_b) / e_b)
}

/// Complete elliptic integrals of the first and second kind, 𝓕(m) and 𝓔(m), in the
/// "parameter" convention (m = k², as scipy's `ellipk`/`ellipe`), by the arithmetic–geometric
/// mean (Abramowitz & Stegun 17.6), to machine precision.
pub fn elliptic_integrals(m: f64) -> (f64, f64) {
    assert!((0.0..1.0).contains(&m), "elliptic parameter m = {m} outside [0, 1)");
    let (mut a, mut b) = (1.0f64, (1.0 - m).sqrt());
    let mut c = m.sqrt();
    let mut sum = 0.5 * c * c;
    let mut pow2 = 0.5;
    for _ in 0..40 {
        if c.abs() < 1e-17 {
            break;
        }
        let an = 0.5 * (a + b);
        let bn = (a * b).sqrt();
        c = 0.5 * (a - b);
        pow2 *= 2.0;
        sum += pow2 * c * c;
        a = an;
        b = bn;
    }
    let k = PI / (2.0 * a);
    (k, k * (1.0 - sum))
}

/// An elliptical Hertz point contact between two bodies, for any load.
///
/// `a` is the semi-axis along the direction of the larger effective radius (for a ball in a
/// groove: across the groove, y), `b` along the smaller one (the rolling direction, x).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointContact {
    /// Effective radius in x (m).
    pub rx: f64,
    /// Effective radius in y (m).
    pub ry: f64,
    /// Effective modulus E′ (Pa).
    pub e_prime: f64,
    /// Ellipticity k = a/b ≥ 1.
    pub k: f64,
    /// Complete elliptic integral of the first kind 𝓕 at m = 1 − 1/k².
    pub first_kind: f64,
    /// Complete elliptic integral of the second kind 𝓔.
    pub second_kind: f64,
    /// Equivalent radius R = 1/Σρ.
    pub r: f64,
    /// Load–deflection constant K of Q = K δ^1.5 (N/m^1.5).
    pub stiffness: f64,
}

/// F(ρ) as a function of k for the exact solution.
fn curvature_difference_of_k(k: f64) -> f64 {
    let m = 1.0 - 1.0 / (k * k);
    let (f, e) = elliptic_integrals(m);
    ((k * k + 1.0) * e - 2.0 * f) / ((k * k - 1.0) * e)
}

impl PointContact {
    /// A contact of principal effective radii `rx`, `ry` (m, positive: convex sum) and
    /// effective modulus `e_prime`.
    pub fn new(rx: f64, ry: f64, e_prime: f64, method: HertzMethod) -> Result<Self, ContactError> {
        if !(rx > 0.0 && ry > 0.0 && rx.is_finite() && ry.is_finite()) {
            return Err(ContactError::Invalid(format!(
                "effective radii must be positive and finite (got R_x = {rx:e} m, R_y = {ry:e} m)"
            )));
        }
        if !(e_prime > 0.0 && e_prime.is_finite()) {
            return Err(ContactError::Invalid(format!(
                "effective modulus must be positive (got {e_prime:e} Pa)"
            )));
        }
        let (r_small, r_large) = if rx <= ry { (rx, ry) } else { (ry, rx) };
        let alpha_r = r_large / r_small;
        let r = 1.0 / (1.0 / rx + 1.0 / ry);
        let (k, first_kind, second_kind) = if alpha_r <= 1.0 + 1e-12 {
            (1.0, PI / 2.0, PI / 2.0)
        } else {
            match method {
                HertzMethod::Exact => {
                    let target = (1.0 / r_small - 1.0 / r_large) / (1.0 / r_small + 1.0 / r_large);
                    // F(ρ)(k) rises monotonically from 0 at k = 1 towards 1; bracket and bisect
                    // in ln k (60 halvings: far below any physical tolerance).
                    let (mut lo, mut hi) = (0.0f64, (1000.0f64).ln());
                    if curvature_difference_of_k(hi.exp()) < target {
                        return Err(ContactError::Invalid(format!(
                            "curvature ratio {alpha_r:.3e} needs an ellipticity beyond 1000: the contact is nearly a line contact"
                        )));
                    }
                    for _ in 0..80 {
                        let mid = 0.5 * (lo + hi);
                        let k = mid.exp();
                        if k <= 1.0 + 1e-14 || curvature_difference_of_k(k) < target {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    let k = (0.5 * (lo + hi)).exp();
                    let (f, e) = elliptic_integrals(1.0 - 1.0 / (k * k));
                    (k, f, e)
                }
                HertzMethod::HamrockBrewe => {
                    (1.0339 * alpha_r.powf(0.6360), 1.5277 + 0.6023 * alpha_r.ln(), 1.0003 + 0.5968 / alpha_r)
                }
                HertzMethod::Hamrock1994 => (
                    alpha_r.powf(2.0 / PI),
                    PI / 2.0 + (PI / 2.0 - 1.0) * alpha_r.ln(),
                    1.0 + (PI / 2.0 - 1.0) / alpha_r,
                ),
            }
        };
        let stiffness = PI * k * e_prime * (2.0 * second_kind * r / (9.0 * first_kind.powi(3))).sqrt();
        Ok(PointContact { rx, ry, e_prime, k, first_kind, second_kind, r, stiffness })
    }

    /// Semi-axes (a, b) under load q (N): a = (6k²𝓔qR/πE′)^(1/3), b = (6𝓔qR/πkE′)^(1/3).
    pub fn semi_axes(&self, q: f64) -> (f64, f64) {
        let q = q.max(0.0);
        let a = (6.0 * self.k * self.k * self.second_kind * q * self.r / (PI * self.e_prime)).cbrt();
        let b = (6.0 * self.second_kind * q * self.r / (PI * self.k * self.e_prime)).cbrt();
        (a, b)
    }

    /// Peak pressure 3q/(2πab) (Pa).
    pub fn peak_pressure(&self, q: f64) -> f64 {
        let (a, b) = self.semi_axes(q);
        if a * b > 0.0 { 3.0 * q / (2.0 * PI * a * b) } else { 0.0 }
    }

    /// Approach of the two bodies under load q: δ = (q/K)^(2/3) (m).
    pub fn deflection(&self, q: f64) -> f64 {
        (q.max(0.0) / self.stiffness).powf(2.0 / 3.0)
    }

    /// Load at approach δ (zero when separated): Q = K max(δ, 0)^1.5 (N).
    pub fn load(&self, delta: f64) -> f64 {
        let d = delta.max(0.0);
        self.stiffness * d * d.sqrt()
    }
}

/// Load–deflection constant of two contacts in series (a ball between its races):
/// K_n = [K_i^(−2/3) + K_o^(−2/3)]^(−3/2), so that Q = K_n (δ_i + δ_o)^1.5.
pub fn series_stiffness(k_inner: f64, k_outer: f64) -> f64 {
    (k_inner.powf(-2.0 / 3.0) + k_outer.powf(-2.0 / 3.0)).powf(-1.5)
}

/// Palmgren's line contact generalised to any modulus (physics-notes §5.3, an implementer
/// choice calibrated to steel): Q = 0.3543 E′ l^(8/9) δ^(10/9) for a strip of length `length`.
/// Returns K of Q = K δ^(10/9) (N/m^(10/9)).
pub fn line_contact_stiffness(e_prime: f64, length: f64) -> f64 {
    0.3543 * e_prime * length.powf(8.0 / 9.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const E_STEEL: f64 = 208e9;

    fn eprime() -> f64 {
        effective_modulus(E_STEEL, 0.3, E_STEEL, 0.3)
    }

    #[test]
    fn elliptic_integrals_match_known_values() {
        // A&S Table 17.1 / scipy: K(0.5) = 1.8540746773013719, E(0.5) = 1.3506438810476755
        let (k, e) = elliptic_integrals(0.5);
        assert!((k - 1.8540746773013719).abs() < 1e-14 && (e - 1.3506438810476755).abs() < 1e-14);
        let (k, e) = elliptic_integrals(0.0);
        assert!((k - PI / 2.0).abs() < 1e-15 && (e - PI / 2.0).abs() < 1e-15);
        let (k, e) = elliptic_integrals(0.99);
        assert!((k - 3.6956373629898747).abs() < 1e-12 && (e - 1.015993545025224).abs() < 1e-12);
    }

    /// physics-notes §2.3 test vectors (check_hertz.py): steel E = 208 GPa, ν = 0.3,
    /// E′ = 228.57 GPa, Q = 500 N. Exact route within 0.5 %, closed forms within 2 %.
    #[test]
    fn hertz_test_vectors() {
        assert!((eprime() - 228.57e9).abs() / 228.57e9 < 1e-4);
        #[allow(clippy::type_complexity)]
        let cases: [(&str, f64, f64, f64, Option<(f64, f64, f64, f64, f64)>, f64, f64, f64); 4] = [
            (
                "T2 inner",
                5.0260e-3,
                159.90e-3,
                9.1979,
                Some((1.0184, 3.6130, 1.2060e-3, 0.1311e-3, 0.0)),
                6.258e-6,
                3.1938e10,
                1.510e9,
            ),
            (
                "T2 outer",
                7.2740e-3,
                108.65e-3,
                5.7844,
                Some((1.0398, 3.1577, 0.9970e-3, 0.1724e-3, 0.0)),
                6.616e-6,
                2.9381e10,
                1.389e9,
            ),
            ("rig inner", 1.8721e-3, 61.62e-3, 9.389, None, 8.626e-6, 1.9735e10, 2.896e9),
            ("rig outer", 2.8679e-3, 41.87e-3, 5.703, None, 9.070e-6, 1.8303e10, 2.597e9),
        ];
        for (what, rx, ry, k, more, delta, kk, pmax) in cases {
            let c = PointContact::new(rx, ry, eprime(), HertzMethod::Exact).unwrap();
            let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
            assert!(rel(c.k, k) < 5e-3, "{what}: k {} vs {k}", c.k);
            assert!(rel(c.deflection(500.0), delta) < 5e-3, "{what}: δ {}", c.deflection(500.0));
            assert!(rel(c.stiffness, kk) < 5e-3, "{what}: K {}", c.stiffness);
            assert!(rel(c.peak_pressure(500.0), pmax) < 5e-3, "{what}: p_max {}", c.peak_pressure(500.0));
            if let Some((e, f, a, b, _)) = more {
                let (sa, sb) = c.semi_axes(500.0);
                assert!(rel(c.second_kind, e) < 5e-3 && rel(c.first_kind, f) < 5e-3, "{what}: 𝓔 𝓕");
                assert!(rel(sa, a) < 5e-3 && rel(sb, b) < 5e-3, "{what}: a {sa} b {sb}");
            }
            for method in [HertzMethod::HamrockBrewe, HertzMethod::Hamrock1994] {
                let c = PointContact::new(rx, ry, eprime(), method).unwrap();
                assert!(rel(c.stiffness, kk) < 0.02, "{what} {method:?}: K {} vs {kk}", c.stiffness);
                assert!(rel(c.peak_pressure(500.0), pmax) < 0.02, "{what} {method:?}: p_max");
            }
        }
        // Hamrock–Brewe on the Table-2 inner contact: k = 9.336, K = 3.2445e10 (notes §2.3)
        let hb = PointContact::new(5.0260e-3, 159.90e-3, eprime(), HertzMethod::HamrockBrewe).unwrap();
        assert!((hb.k - 9.336).abs() / 9.336 < 2e-3 && (hb.stiffness - 3.2445e10).abs() / 3.2445e10 < 2e-3);
    }

    #[test]
    fn series_constants_match_the_notes() {
        // notes §2.3: Table-2 left bearing 1.0824e10, rig bearing 6.716e9 N/m^1.5
        let kn = series_stiffness(3.1938e10, 2.9381e10);
        assert!((kn - 1.0824e10).abs() / 1.0824e10 < 2e-3, "{kn}");
        let kn = series_stiffness(1.9735e10, 1.8303e10);
        assert!((kn - 6.716e9).abs() / 6.716e9 < 2e-3, "{kn}");
    }

    #[test]
    fn line_contact_reproduces_palmgren_for_steel() {
        // Q = 8.06e4 l^(8/9) δ^(10/9) in N and mm for steel (E = 207 GPa, ν = 0.3)
        let ep = effective_modulus(207e9, 0.3, 207e9, 0.3);
        let k_si = line_contact_stiffness(ep, 1e-3); // a 1 mm strip
        let q = k_si * (1e-3f64).powf(10.0 / 9.0); // at δ = 1 mm
        assert!((q - 8.06e4).abs() / 8.06e4 < 2e-3, "{q}");
    }

    #[test]
    fn load_and_deflection_are_inverse_and_separation_carries_nothing() {
        let c = PointContact::new(5e-3, 0.15, eprime(), HertzMethod::Exact).unwrap();
        assert!((c.load(c.deflection(321.0)) - 321.0).abs() < 1e-9);
        assert_eq!(c.load(-1e-6), 0.0);
        assert!(PointContact::new(-1.0, 1.0, eprime(), HertzMethod::Exact).is_err());
        let sphere = PointContact::new(1e-2, 1e-2, eprime(), HertzMethod::Exact).unwrap();
        assert_eq!(sphere.k, 1.0);
    }
}
