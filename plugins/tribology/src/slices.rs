//! A roller's line contact cut into slices (laminae), physics-notes-2 §1.3 and §1.6.
//!
//! The effective length l is cut into n slices of width l/n centred at
//! x_k = (k − n/2 − ½) l/n (k = 1…n). Each slice takes **1/n of the whole contact's constant**:
//! q_k = (K/n) δ_k^(10/9), so a uniform approach δ gives exactly Q = K δ^(10/9) (ISO/TS 16281's
//! `cs = cl/ns`; K·(l/n)^(8/9) per slice would be n^(1/9) too stiff). K is Palmgren's steel
//! constant 8.06e4 l^(8/9) N/mm^(10/9) (8.06e10 in SI), or the same law scaled by E′
//! (0.3543 E′ l^(8/9), [`crate::hertz::line_contact_stiffness`]) for other materials.
//!
//! The crown drop p(x) of the roller's profile is taken off each slice's approach at each contact
//! (both the inner and the outer contact see it):
//! - `flat`: p = 0;
//! - `circular`: a crown of length `crowned_length` at each end, an arc through the end drop
//!   `drop` at x = ±l/2, tangent to the flat middle (p = R_c − √(R_c² − s²), s = |x| − l_f/2);
//! - `lundberg`: p = (2Q_d/(π l E′)) ln[1/(1 − (2x/l)²)], infinite at the very end (slice
//!   centres never reach it);
//! - `johns_gohar`: p = (2Q_d/(π l E′)) ln[1/(1 − (1 − 0.3033 b/a)(2x/l)²)], a = l/2, b the
//!   Hertz half-width at Q_d on the contact of radius R_x given (the more curved, inner one);
//! - `fujiwara_kawase`: Fujiwara & Kawase's modified Johns–Gohar profile (NTN Technical Review
//!   75, 2007; physics-notes-2 §1.6, the formula as remembered there): flat for |x| ≤ a_f =
//!   (1 − K2) l/2, beyond p = A ln{1/[1 − (1 − e^(−z_m/A)) ((|x| − a_f)/(K2 l/2))²]},
//!   A = 2 K1 Q_d/(π l E′), so the drop at the end of the effective length is exactly z_m: a
//!   profile sized for a load and a tilt (the end drop must take up the tilt's opening).

use crate::hertz::line_contact_stiffness;
use raceway_core::units::{Force, Length};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Palmgren's line-contact constant for steel in SI: Q = 8.06e10 l^(8/9) δ^(10/9) (N, m)
/// (8.06e4 in N and mm).
pub const PALMGREN_STEEL: f64 = 8.06e10;

/// Load–deflection law of one roller–raceway contact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LineContactLaw {
    /// Palmgren's steel law, K = 8.06e4 l^(8/9) N/mm^(10/9), whatever the materials.
    #[default]
    Palmgren,
    /// The same exponents with the constant scaled by the pair's E′: K = 0.3543 E′ l^(8/9)
    /// (calibrated on Palmgren at 207 GPa, ν = 0.3; an assumption for other moduli).
    Modulus,
}

impl LineContactLaw {
    /// K of Q = K δ^(10/9) for a contact of effective length `length` (SI).
    pub fn stiffness(&self, e_prime: f64, length: f64) -> f64 {
        match self {
            LineContactLaw::Palmgren => PALMGREN_STEEL * length.powf(8.0 / 9.0),
            LineContactLaw::Modulus => line_contact_stiffness(e_prime, length),
        }
    }
}

/// A roller's axial profile as a scene writes it (`profile = { type = "circular", … }`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum RollerProfile {
    /// Straight roller.
    #[default]
    Flat,
    /// Circular crown at each end.
    Circular {
        /// Drop at the end of the effective length.
        drop: Length,
        /// Axial length of the crown at each end (≤ l/2; l/2 is a full crown).
        crowned_length: Length,
    },
    /// Lundberg's logarithmic profile for uniform pressure at `design_load`.
    Lundberg {
        /// Design load Q_d of one contact.
        design_load: Force,
    },
    /// Johns & Gohar's logarithmic profile (finite end drop) for `design_load`.
    JohnsGohar {
        /// Design load Q_d of one contact.
        design_load: Force,
    },
    /// Fujiwara & Kawase's logarithmic profile with a flat middle and a chosen end drop.
    FujiwaraKawase {
        /// Design load Q_d of one contact.
        design_load: Force,
        /// Load coefficient K1 (A = 2 K1 Q_d/(π l E′)); 1 by default.
        #[serde(default = "unit")]
        k1: f64,
        /// Ratio K2 of the crowned length (both ends) to the effective length, 0 < K2 ≤ 1.
        k2: f64,
        /// Drop z_m at the end of the effective length.
        end_drop: Length,
    },
}

fn unit() -> f64 {
    1.0
}

/// A profile error: the key inside the profile table and the message.
pub type ProfileError = (&'static str, String);

impl RollerProfile {
    /// The drop p(x) (m) at axial position `x` of a roller of effective length `length`, with
    /// E′ `e_prime` and the reduced radius `rx` of the contact that sets the Johns–Gohar
    /// half-width. Checks the parameters.
    pub fn drop_fn(
        &self,
        length: f64,
        e_prime: f64,
        rx: f64,
    ) -> Result<impl Fn(f64) -> f64 + use<>, ProfileError> {
        let half = 0.5 * length;
        // (kind, p1, p2, p3): flat 0; circular (R_c, flat half-length); log (A, coefficient of
        // (2x/l)²); Fujiwara–Kawase (A, 1 − e^(−z_m/A), flat half-length)
        let mut p3 = 0.0;
        let (kind, p1, p2) = match *self {
            RollerProfile::Flat => (0, 0.0, 0.0),
            RollerProfile::FujiwaraKawase { design_load, k1, k2, end_drop } => {
                let (q, z) = (design_load.value(), end_drop.value());
                if !(q > 0.0 && q.is_finite()) {
                    return Err(("design_load", format!("must be positive, found {q:e} N")));
                }
                if !(k1 > 0.0 && k1.is_finite()) {
                    return Err(("k1", format!("the load coefficient must be positive, found {k1}")));
                }
                if !(k2 > 0.0 && k2 <= 1.0) {
                    return Err((
                        "k2",
                        format!("the crowned share of the length must lie in (0, 1], found {k2}"),
                    ));
                }
                if !(z > 0.0 && z.is_finite() && z < half) {
                    return Err(("end_drop", format!("must be positive and below l/2, found {z:e} m")));
                }
                let a = 2.0 * k1 * q / (PI * length * e_prime);
                p3 = (1.0 - k2) * half;
                (3, a, -(-z / a).exp_m1())
            }
            RollerProfile::Circular { drop, crowned_length } => {
                let (z, s) = (drop.value(), crowned_length.value());
                if !(z >= 0.0 && z.is_finite()) {
                    return Err(("drop", format!("must not be negative, found {z:e} m")));
                }
                if !(s > 0.0 && s <= half * (1.0 + 1e-12)) {
                    return Err((
                        "crowned_length",
                        format!(
                            "the crown at each end must be longer than 0 and at most half the effective length ({:.4} mm), found {:.4} mm",
                            half * 1e3,
                            s * 1e3
                        ),
                    ));
                }
                if z >= s {
                    return Err(("drop", "an end drop as large as the crowned length is not a crown".into()));
                }
                (1, (s * s + z * z) / (2.0 * z.max(f64::MIN_POSITIVE)), half - s)
            }
            RollerProfile::Lundberg { design_load } | RollerProfile::JohnsGohar { design_load } => {
                let q = design_load.value();
                if !(q > 0.0 && q.is_finite()) {
                    return Err(("design_load", format!("must be positive, found {q:e} N")));
                }
                let a = 2.0 * q / (PI * length * e_prime);
                let c = match self {
                    RollerProfile::JohnsGohar { .. } => {
                        let b = (8.0 * q * rx / (PI * length * e_prime)).sqrt();
                        1.0 - 0.3033 * b / half
                    }
                    _ => 1.0,
                };
                if c.is_nan() || c <= 0.0 {
                    return Err((
                        "design_load",
                        "the Hertz half-width at this load exceeds the roller: lower it".into(),
                    ));
                }
                (2, a, c)
            }
        };
        Ok(move |x: f64| match kind {
            0 => 0.0,
            1 => {
                let s = x.abs() - p2;
                if s <= 0.0 || p1 == 0.0 { 0.0 } else { p1 - (p1 * p1 - s * s).max(0.0).sqrt() }
            }
            2 => {
                let t = 2.0 * x / length;
                -p1 * (1.0 - p2 * t * t).ln()
            }
            _ => {
                let s = x.abs() - p3;
                if s <= 0.0 {
                    return 0.0;
                }
                let t = (s / (half - p3)).min(1.0);
                -p1 * (1.0 - p2 * t * t).ln()
            }
        })
    }
}

/// A line contact cut into slices: centres, crown drops and the per-slice constant.
#[derive(Clone, Debug, PartialEq)]
pub struct Slices {
    /// Slice centres x_k along the roller axis from its middle (m).
    pub x: Vec<f64>,
    /// Crown drop p(x_k) at each centre (m).
    pub drop: Vec<f64>,
    /// Per-slice constant K/n of q_k = (K/n) δ_k^(10/9) (N/m^(10/9)).
    pub k_slice: f64,
}

impl Slices {
    /// `n` slices of a contact of effective length `length` with whole-contact constant `k`
    /// and crown drop `drop(x)`.
    pub fn new(length: f64, n: usize, k: f64, drop: impl Fn(f64) -> f64) -> Self {
        let w = length / n as f64;
        let x: Vec<f64> = (1..=n).map(|i| (i as f64 - n as f64 / 2.0 - 0.5) * w).collect();
        let drop = x.iter().map(|&xi| drop(xi)).collect();
        Slices { x, drop, k_slice: k / n as f64 }
    }
    /// Number of slices.
    pub fn len(&self) -> usize {
        self.x.len()
    }
    /// Whether there are no slices.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
    /// Load of one slice at approach `delta` and its derivative dq/dδ (0 when not in contact).
    #[inline]
    pub fn load(&self, delta: f64) -> (f64, f64) {
        if delta <= 0.0 {
            return (0.0, 0.0);
        }
        let d19 = delta.powf(1.0 / 9.0);
        (self.k_slice * delta * d19, self.k_slice * (10.0 / 9.0) * d19)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_approach_gives_the_whole_contact_law_for_any_slice_count() {
        let l = 0.01;
        let k = LineContactLaw::Palmgren.stiffness(0.0, l);
        // 8.06e4 l^(8/9) in N/mm^(10/9) for l = 10 mm, δ = 5 µm
        let q_mm = 8.06e4 * 10f64.powf(8.0 / 9.0) * 0.005f64.powf(10.0 / 9.0);
        for n in [1, 7, 30, 101] {
            let s = Slices::new(l, n, k, |_| 0.0);
            let q: f64 = s.x.iter().map(|_| s.load(5e-6).0).sum();
            assert!((q - q_mm).abs() < 1e-10 * q_mm, "n = {n}: {q} vs {q_mm}");
        }
    }

    #[test]
    fn profile_drops_match_the_notes_end_slices() {
        // physics-notes-2 §1.6: CRB-70 roller (l = 10 mm), 30 slices, end-slice centre 4.8333 mm
        let (l, ep, rx) = (0.01, 208e9 / 0.91 * 1.0, 4.2857e-3);
        let end = Slices::new(l, 30, 1.0, |_| 0.0).x[29];
        let circ = RollerProfile::Circular { drop: Length::si(10e-6), crowned_length: Length::si(2e-3) };
        let lund = RollerProfile::Lundberg { design_load: Force::si(1200.0) };
        let jg = RollerProfile::JohnsGohar { design_load: Force::si(1200.0) };
        let p = |pr: RollerProfile, x: f64| pr.drop_fn(l, ep, rx).unwrap()(x);
        assert!((p(circ, end) - 8.40e-6).abs() < 0.005e-6, "{:e}", p(circ, end));
        assert!((p(circ, 0.005) - 10e-6).abs() < 1e-12);
        assert_eq!(p(circ, 0.0029), 0.0);
        assert!((p(lund, end) - 0.91e-6).abs() < 0.005e-6, "{:e}", p(lund, end));
        assert!((p(jg, end) - 0.89e-6).abs() < 0.005e-6, "{:e}", p(jg, end));
        assert!((p(jg, 0.005) - 1.80e-6).abs() < 0.005e-6, "{:e}", p(jg, 0.005));
        assert_eq!(p(RollerProfile::Flat, end), 0.0);
    }

    #[test]
    fn bad_profiles_name_their_key() {
        let long = RollerProfile::Circular { drop: Length::si(1e-5), crowned_length: Length::si(6e-3) };
        assert_eq!(long.drop_fn(0.01, 2e11, 4e-3).err().unwrap().0, "crowned_length");
        let neg = RollerProfile::Lundberg { design_load: Force::si(-1.0) };
        assert_eq!(neg.drop_fn(0.01, 2e11, 4e-3).err().unwrap().0, "design_load");
        let fk = |k1: f64, k2: f64, z: f64| RollerProfile::FujiwaraKawase {
            design_load: Force::si(1200.0),
            k1,
            k2,
            end_drop: Length::si(z),
        };
        for (p, key) in [(fk(0.0, 1.0, 1e-5), "k1"), (fk(1.0, 1.2, 1e-5), "k2"), (fk(1.0, 0.0, 1e-5), "k2")] {
            assert_eq!(p.drop_fn(0.01, 2e11, 4e-3).err().unwrap().0, key);
        }
        assert_eq!(fk(1.0, 0.5, 0.0).drop_fn(0.01, 2e11, 4e-3).err().unwrap().0, "end_drop");
    }

    /// Fujiwara–Kawase: flat over (1 − K2) l, the end drop z_m exactly at x = ±l/2, and with K2 = 1
    /// and z_m the Johns–Gohar end drop it is the Johns–Gohar profile itself (same A, same
    /// coefficient 1 − e^(−z_m/A) = 1 − 0.3033 b/a).
    #[test]
    fn fujiwara_kawase_profile_meets_its_parameters() {
        let (l, ep, rx) = (0.01, 208e9 / 0.91, 4.2857e-3);
        let p = RollerProfile::FujiwaraKawase {
            design_load: Force::si(1200.0),
            k1: 1.5,
            k2: 0.6,
            end_drop: Length::si(12e-6),
        };
        let d = p.drop_fn(l, ep, rx).unwrap();
        assert_eq!(d(0.0), 0.0);
        assert_eq!(d(0.0019), 0.0);
        assert!(d(0.0021) > 0.0);
        // at the end 1 − (1 − e^(−z_m/A)) = e^(−z_m/A) ≈ 3.9e-11 is left after a cancellation in
        // 1 − c: a relative rounding of ~1e-6 on the drop
        assert!((d(0.005) - 12e-6).abs() < 1e-11 && (d(-0.005) - 12e-6).abs() < 1e-11);
        let jg = RollerProfile::JohnsGohar { design_load: Force::si(1200.0) }.drop_fn(l, ep, rx).unwrap();
        let fk = RollerProfile::FujiwaraKawase {
            design_load: Force::si(1200.0),
            k1: 1.0,
            k2: 1.0,
            end_drop: Length::si(jg(0.005)),
        }
        .drop_fn(l, ep, rx)
        .unwrap();
        for x in [0.0, 0.001, 0.003, 0.0045, 0.00499] {
            assert!((fk(x) - jg(x)).abs() < 1e-6 * jg(0.005), "{x}: {} {}", fk(x), jg(x));
        }
    }
}
