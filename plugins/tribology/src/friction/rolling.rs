//! EHL rolling (hydrodynamic) resistance of a contact (physics-notes-2 §4.3): the
//! Goksem–Hargreaves isothermal rolling traction in the form Zhou & Hoeprich (1991, *Torque of
//! tapered roller bearings*, ASME J. Tribol. 113:590–597) use for line contacts,
//!
//!   F_R = (4.318/α_p) (G U)^0.658 W′^0.0126 R l,  U = η0 ũ/(E′R), G = α_p E′, W′ = Q/(E′ R l),
//!
//! isothermal and fully flooded (no inlet-heating factor: an upper estimate at high speed).
//! A ball contact is treated as a strip of length l = 2a (the ellipse's transverse axis), R =
//! R_x: an approximation chosen in the notes. The loss is F_R ũ. Constants are [M] in the notes.

/// Rolling-resistance force (N) of a line contact of length `length` (m) under load `q` (N),
/// radius `rx` (m) in the rolling direction, entrainment speed `u` (m/s), oil η0 (Pa s) and α_p
/// (1/Pa), effective modulus E′ (Pa). Zero without load or entrainment.
pub fn rolling_resistance(
    q: f64,
    rx: f64,
    length: f64,
    u: f64,
    eta0: f64,
    alpha_p: f64,
    e_prime: f64,
) -> f64 {
    if q <= 0.0 || u.abs() <= 0.0 || length <= 0.0 || alpha_p <= 0.0 {
        return 0.0;
    }
    let uu = eta0 * u.abs() / (e_prime * rx);
    let g = alpha_p * e_prime;
    let w = q / (e_prime * rx * length);
    4.318 / alpha_p * (g * uu).powf(0.658) * w.powf(0.0126) * rx * length
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::{HertzMethod, PointContact, effective_modulus};

    #[test]
    fn table2_contacts_match_the_worked_example() {
        // notes-2 §4.6: inner F_R = 0.290 N, outer 0.275 N at 308.71/321.35 N, u 8.894/8.903 m/s;
        // 60.3 W for 12 balls, both contacts
        let ep = effective_modulus(208e9, 0.3, 208e9, 0.3);
        let (d, dm) = (12.3e-3, 65.004e-3);
        let mut total = 0.0;
        for (q, al, f, u, inner, want) in
            [(308.71, 18.574f64, 0.52, 8.894, true, 0.290), (321.35, 17.533, 0.53, 8.903, false, 0.275)]
        {
            let g = d * al.to_radians().cos() / dm;
            let rx = if inner { d * (1.0 - g) / 2.0 } else { d * (1.0 + g) / 2.0 };
            let ry = f * d / (2.0 * f - 1.0);
            let c = PointContact::new(rx, ry, ep, HertzMethod::Exact).unwrap();
            let (a, _) = c.semi_axes(q);
            let fr = rolling_resistance(q, rx, 2.0 * a, u, 0.033, 1.28e-8, ep);
            assert!((fr - want).abs() < 0.0015, "{fr}");
            total += 12.0 * fr * u;
        }
        assert!((total - 60.3).abs() < 0.3, "{total}");
        assert_eq!(rolling_resistance(0.0, 1e-3, 1e-3, 1.0, 0.03, 1e-8, 2e11), 0.0);
    }
}
