//! Viscous shear of a ball turning in a flooded cylindrical cage pocket, the ball centred: the
//! quasi-static ball–pocket loss (the pocket geometry of physics-notes §5.1).
//!
//! The pocket is a cylinder of radius R_p = (D + C_p)/2 (C_p the diametral pocket clearance)
//! whose axis e_r runs radially through the ball centre; its wall spans s ∈ [s1, s2] along the
//! axis (the cage's bore and outside radii less the pitch radius, clipped to |s| < R = D/2).
//! The ball turns relative to the cage at ω = ω_a e_a + ω_r e_r (axial and radial parts). With
//! the ball centred the gap is g(s) = R_p − √(R² − s²), and the film is a Couette flow,
//! τ = η v_t/g, with v_t the ball surface speed tangent to the wall. Then
//!
//!   P = η ∫∫ |v_t|²/g R_p dψ ds,  |v_t|² = ω_r² q² + ω_a² (s² cos²ψ + q² sin²ψ) − 2 ω_r ω_a q s cos ψ,
//!
//! with q = √(R² − s²). Around the pocket this is P = π η R_p ∫ (2 ω_r² q² + ω_a² R²) ds/g, and
//! with s = R sin t both integrals are closed forms (in the code). The thin-film Couette
//! assumption holds where the gap is small next to R. That gap is the narrow band around the
//! ball's equator, which gives most of the loss; the wider gap further out is counted with the
//! same law.
//!
//! Choices: the pocket is flooded, as the quasi-static cage land is (an upper bound for oil–air
//! lubrication). The ball is centred. The balls must drive the cage against its land drag, and
//! that force (about M_land/(Z d_m/2), under 1 N in the Table-2 bearing) is carried by the film
//! at some eccentricity. Its effect on the shear, a factor of about 1/√(1 − ε²) as for the
//! land's Petroff shear, is left out, as it is for the land.

use std::f64::consts::PI;

/// The pocket shear of one ball geometry, laid out once per bearing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PocketShear {
    /// π R_p ∫ ds/g (m).
    i0: f64,
    /// π R_p ∫ q² ds/g (m³).
    i2: f64,
    /// Ball radius R (m).
    r: f64,
}

impl PocketShear {
    /// A ball of `diameter` in a pocket of diametral clearance `clearance` whose wall spans
    /// `span` = (s1, s2) along its axis from the ball centre (m). None when the clearance or
    /// the span is empty.
    pub fn new(diameter: f64, clearance: f64, span: (f64, f64)) -> Option<Self> {
        let (r, rp) = (0.5 * diameter, 0.5 * (diameter + clearance));
        let (s1, s2) = (span.0.max(-r), span.1.min(r));
        if !(clearance > 0.0 && r > 0.0 && s2 > s1) {
            return None;
        }
        let k = (rp * rp - r * r).sqrt();
        let m = ((rp + r) / (rp - r)).sqrt();
        // J(t) = ∫ dt/(R_p − R cos t)
        let j = |t: f64| 2.0 / k * (m * (0.5 * t).tan()).atan();
        let f0 = |t: f64| -t + rp * j(t);
        let f2 = |t: f64| {
            -r * r * (0.5 * t + 0.25 * (2.0 * t).sin()) - rp * r * t.sin() - rp * rp * t + rp.powi(3) * j(t)
        };
        let (t1, t2) = ((s1 / r).asin(), (s2 / r).asin());
        Some(PocketShear { i0: PI * rp * (f0(t2) - f0(t1)), i2: PI * rp * (f2(t2) - f2(t1)), r })
    }

    /// The power (W) of a ball turning at (`w_axial`, `w_radial`) rad/s relative to the cage in
    /// oil of viscosity `viscosity` (Pa s).
    pub fn power(&self, viscosity: f64, w_axial: f64, w_radial: f64) -> f64 {
        viscosity * (2.0 * w_radial * w_radial * self.i2 + w_axial * w_axial * self.r * self.r * self.i0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form against a direct sum of η |v_t|²/g over the wall, v_t from the cross
    /// product ω × r less its part along the wall normal.
    #[test]
    fn closed_form_matches_a_direct_sum_over_the_wall() {
        let (d, cp, span) = (12.3e-3, 0.2e-3, (-2.5e-3, 3.0e-3));
        let (eta, wa, wr) = (0.033, 1400.0, -450.0);
        let p = PocketShear::new(d, cp, span).unwrap().power(eta, wa, wr);
        let (r, rp) = (0.5 * d, 0.5 * (d + cp));
        let (ns, npsi) = (20000, 64);
        let ds = (span.1 - span.0) / ns as f64;
        let mut sum = 0.0;
        for i in 0..ns {
            let s = span.0 + (i as f64 + 0.5) * ds;
            let q = (r * r - s * s).sqrt();
            let g = rp - q;
            for k in 0..npsi {
                let psi = (k as f64 + 0.5) * 2.0 * PI / npsi as f64;
                let (sn, cs) = psi.sin_cos();
                // (axial, tangential, radial) frame; the wall normal m = (cos ψ, sin ψ, 0)
                let pos = [q * cs, q * sn, s];
                let w = [wa, 0.0, wr];
                let v = [
                    w[1] * pos[2] - w[2] * pos[1],
                    w[2] * pos[0] - w[0] * pos[2],
                    w[0] * pos[1] - w[1] * pos[0],
                ];
                let vn = v[0] * cs + v[1] * sn;
                let vt2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - vn * vn;
                sum += eta * vt2 / g * rp * ds * 2.0 * PI / npsi as f64;
            }
        }
        assert!((p / sum - 1.0).abs() < 1e-4, "{p} vs {sum}");
        // regression of this case (W)
        assert!((p - 1.5048).abs() < 1e-3, "{p}");
        // no span, no clearance: no pocket
        assert!(PocketShear::new(d, cp, (7e-3, 8e-3)).is_none());
        assert!(PocketShear::new(d, 0.0, span).is_none());
    }
}
