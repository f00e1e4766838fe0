//! Traction × slip over a Hertz ellipse: the sliding and spin power loss of one contact
//! (physics-notes-2 §4.5, §6.1): H = ∫∫ −μ⃗(v)·v p dA with the scene's traction law, the
//! Hertz pressure p = p0 √(1 − (x/b)² − (y/a)²) and the slip field of a rigid rolling element
//! v(x, y) = (v_x − ω_s y, v_y + ω_s x) (uniform centre slip plus spin ω_s about the normal; x
//! the rolling direction along the minor semi-axis b, y across along the major semi-axis a).
//!
//! Quadrature: elliptic polar coordinates x = bρ cos θ, y = aρ sin θ, ρ = sin φ, which turns
//! p dA into p0 a b sin φ cos²φ dφ dθ (smooth at the edge); midpoint rule in φ and, around,
//! the midpoint rule in τ with θ = τ − (β/2) sin 2τ, dθ = (1 − β cos 2τ) dτ ([`SlipQuadrature`],
//! one batched call of the traction law per contact). The map puts the points closer together
//! near θ = 0 and π, the ends of the minor axis: there the spin slip ω ρ √(b² cos²θ + a² sin²θ)
//! turns sharply on a slender ellipse (a/b ≈ 5–14 in ball bearings), which limits the plain
//! midpoint rule; the map keeps the rule periodic, so it stays spectrally accurate. The default
//! (6 × 12, β = 0.7) gives the spin loss of the Table-2 contacts within 0.5 % of a 200 × 400
//! reference for the ADORE, slide-to-roll, Coulomb and Eyring laws (tested in the bearing's
//! `friction_loss`), at half the points of the uniform 6 × 24 rule it replaces, and the Coulomb
//! spin moment (3/8) μ Q a 𝓔(e) to 1e-4 (tested here).
//!
//! The groove's differential (Heathcote) slip across the major axis is not included: the slip
//! field is that of the contact plane, as in the notes' §4.5 example.

use crate::traction::{TractionInput, TractionLaw};
use serde::Serialize;

/// Points of the ellipse quadrature (module doc).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipQuadrature {
    /// Intervals in φ (radially).
    pub radial: usize,
    /// Intervals in τ (around).
    pub angular: usize,
    /// β of the angular map θ = τ − (β/2) sin 2τ, in [0, 1): 0 is the uniform midpoint rule.
    pub clustering: f64,
}

impl Default for SlipQuadrature {
    fn default() -> Self {
        SlipQuadrature { radial: 6, angular: 12, clustering: 0.7 }
    }
}

impl SlipQuadrature {
    /// The uniform midpoint rule with `radial` × `angular` intervals (no clustering), e.g. a
    /// fine reference.
    pub fn uniform(radial: usize, angular: usize) -> Self {
        SlipQuadrature { radial, angular, clustering: 0.0 }
    }
}

/// One contact as the slip integral needs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlipContact {
    /// Normal load Q (N).
    pub load: f64,
    /// Major semi-axis a (m), across the rolling direction.
    pub a: f64,
    /// Minor semi-axis b (m), along the rolling direction.
    pub b: f64,
    /// Sliding velocity at the contact centre (m/s), (rolling, transverse), of the surface that
    /// receives the traction relative to the other.
    pub centre_slip: [f64; 2],
    /// Spin rate of that surface relative to the other about the contact normal (rad/s).
    pub spin: f64,
    /// Entrainment speed (m/s), for the traction law.
    pub entrainment: f64,
    /// Film thickness (m), for the traction law (0: none).
    pub film: f64,
}

/// The dissipation of a contact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct SlipLoss {
    /// Power dissipated (W, ≥ 0).
    pub power_w: f64,
    /// Net traction force on the receiving surface (N), (rolling, transverse).
    pub traction_n: [f64; 2],
    /// Moment of the tractions about the contact normal (N m).
    pub spin_moment_n_m: f64,
}

/// The slip power of `c` with `law` (lays the rule out for this one contact; for many contacts
/// build a [`SlipIntegrator`] once).
pub fn slip_loss(law: &dyn TractionLaw, c: &SlipContact, quad: SlipQuadrature) -> SlipLoss {
    SlipIntegrator::new(quad).loss(law, c)
}

/// A [`SlipQuadrature`] laid out once (nodes and weights of the unit ellipse) with the scratch
/// space of the traction law's batch, for the contacts of a bearing one after another.
#[derive(Clone, Debug)]
pub struct SlipIntegrator {
    /// (ρ, cos φ, ρ cos²φ dφ) per radial node.
    radial: Vec<(f64, f64, f64)>,
    /// (sin θ, cos θ, dθ) per angular node.
    angular: Vec<(f64, f64, f64)>,
    inputs: Vec<TractionInput>,
    mu: Vec<[f64; 2]>,
}

impl SlipIntegrator {
    /// The rule of `quad`.
    pub fn new(quad: SlipQuadrature) -> Self {
        let (nr, nt) = (quad.radial.max(1), quad.angular.max(3));
        let beta = quad.clustering.clamp(0.0, 0.99);
        let (dphi, dtau) = (std::f64::consts::FRAC_PI_2 / nr as f64, 2.0 * std::f64::consts::PI / nt as f64);
        let radial = (0..nr)
            .map(|i| {
                let (rho, cphi) = ((i as f64 + 0.5) * dphi).sin_cos();
                (rho, cphi, rho * cphi * cphi * dphi)
            })
            .collect();
        let angular = (0..nt)
            .map(|k| {
                let tau = (k as f64 + 0.5) * dtau;
                let (s2, c2) = (2.0 * tau).sin_cos();
                let (sn, cs) = (tau - 0.5 * beta * s2).sin_cos();
                (sn, cs, (1.0 - beta * c2) * dtau)
            })
            .collect();
        SlipIntegrator {
            radial,
            angular,
            inputs: Vec::with_capacity(nr * nt),
            mu: Vec::with_capacity(nr * nt),
        }
    }

    /// The slip power of `c` with `law`.
    pub fn loss(&mut self, law: &dyn TractionLaw, c: &SlipContact) -> SlipLoss {
        // no load, or a slip below 1 nm/s anywhere on the ellipse (a loss under μ Q · 1e-9 W:
        // the outer contact of outer-raceway control, whose spin is round-off)
        let vmax = c.centre_slip[0].hypot(c.centre_slip[1]) + c.spin.abs() * c.a.max(c.b);
        if c.load <= 0.0 || c.a <= 0.0 || c.b <= 0.0 || vmax < 1e-9 {
            return SlipLoss::default();
        }
        let p0 = 3.0 * c.load / (2.0 * std::f64::consts::PI * c.a * c.b);
        let slip = |rho: f64, sn: f64, cs: f64| {
            let (x, y) = (c.b * rho * cs, c.a * rho * sn);
            (x, y, [c.centre_slip[0] - c.spin * y, c.centre_slip[1] + c.spin * x])
        };
        self.inputs.clear();
        for &(rho, cphi, _) in &self.radial {
            for &(sn, cs, _) in &self.angular {
                self.inputs.push(TractionInput {
                    slip_velocity: slip(rho, sn, cs).2,
                    entrainment_speed: c.entrainment,
                    pressure: p0 * cphi,
                    film_thickness: c.film,
                });
            }
        }
        self.mu.clear();
        self.mu.resize(self.inputs.len(), [0.0; 2]);
        law.coefficients(&self.inputs, &mut self.mu);
        let mut out = SlipLoss::default();
        let mut mu = self.mu.iter();
        for &(rho, _, w_phi) in &self.radial {
            let w_phi = p0 * c.a * c.b * w_phi;
            for &(sn, cs, dth) in &self.angular {
                let m = mu.next().expect("one coefficient per node");
                let (x, y, v) = slip(rho, sn, cs);
                let f = [m[0] * w_phi * dth, m[1] * w_phi * dth];
                out.power_w -= f[0] * v[0] + f[1] * v[1];
                out.traction_n[0] += f[0];
                out.traction_n[1] += f[1];
                out.spin_moment_n_m += x * f[1] - y * f[0];
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::{HertzMethod, PointContact, effective_modulus, elliptic_integrals};
    use crate::traction::{Adore, AdoreParams, Coulomb};

    fn table2_inner() -> (f64, f64, f64) {
        let ep = effective_modulus(208e9, 0.3, 208e9, 0.3);
        let (d, dm, al, f, q) = (12.3e-3, 65.004e-3, 18.574f64.to_radians(), 0.52, 308.71);
        let g = d * al.cos() / dm;
        let c =
            PointContact::new(d * (1.0 - g) / 2.0, f * d / (2.0 * f - 1.0), ep, HertzMethod::Exact).unwrap();
        let (a, b) = c.semi_axes(q);
        (q, a, b)
    }

    #[test]
    fn coulomb_spin_moment_is_the_closed_form() {
        // notes-2 §4.5: M_s = (3/8) μ Q a 𝓔(e), e² = 1 − (b/a)²
        let (q, a, b) = table2_inner();
        let law: Coulomb = toml::from_str("mu = 0.05\nregularisation_speed = \"1e-9 m/s\"").unwrap();
        let c =
            SlipContact { load: q, a, b, centre_slip: [0.0; 2], spin: 202.40, entrainment: 8.9, film: 0.0 };
        let l = slip_loss(&law, &c, SlipQuadrature::default());
        let (_, e) = elliptic_integrals(1.0 - (b / a).powi(2));
        let want = 3.0 / 8.0 * 0.05 * q * a * e;
        assert!((-l.spin_moment_n_m / want - 1.0).abs() < 1e-4, "{} {want}", l.spin_moment_n_m);
        assert!((l.power_w / (want * 202.40) - 1.0).abs() < 1e-4);
        // the uniform rule of the same size misses by more than 0.5 % (why the map)
        let u = slip_loss(&law, &c, SlipQuadrature::uniform(6, 12));
        assert!((u.power_w / (want * 202.40) - 1.0).abs() > 5e-3, "{}", u.power_w / (want * 202.40));
        assert!(l.traction_n[0].abs() < 1e-9 * q && l.traction_n[1].abs() < 1e-9 * q);
    }

    #[test]
    fn table2_inner_spin_loss_matches_the_worked_example() {
        // notes-2 §4.6: ADORE curve, inner spin 202.40 rad/s → 0.361 W per ball
        let (q, a, b) = table2_inner();
        let law = Adore::new(AdoreParams::default()).unwrap();
        let c =
            SlipContact { load: q, a, b, centre_slip: [0.0; 2], spin: 202.40, entrainment: 8.9, film: 0.0 };
        let l = slip_loss(&law, &c, SlipQuadrature::default());
        assert!((l.power_w - 0.361).abs() < 0.002, "{}", l.power_w);
        // pure sliding: power = |F| v exactly
        let c = SlipContact { spin: 0.0, centre_slip: [0.3, 0.0], ..c };
        let l = slip_loss(&law, &c, SlipQuadrature::default());
        assert!((l.power_w - (-l.traction_n[0]) * 0.3).abs() < 1e-12 * l.power_w.max(1.0));
    }
}
