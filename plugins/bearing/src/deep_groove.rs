//! The deep-groove (radial) ball bearing: a ball bearing whose grooves are full on both sides, so
//! that it carries thrust either way, described by its diametral radial clearance P_d (Harris,
//! *Rolling Bearing Analysis*, ch. 2; physics-notes §2.1).
//!
//! Geometry as the models read it: the groove centres sit on the same radial line (nominal
//! angle 0) with the clearance taken up by the race clearances c_i + c_o = P_d/2 (split in
//! proportion to (f − ½)D), so at zero displacement every ball has a radial gap P_d/2 and the
//! loaded centre distance is A0' = A0 − P_d/2. An axial shift u turns the contact line to
//! tan α = u/A0'; it touches first at the **free contact angle** cos α0 = A0'/A0 = 1 − P_d/(2A0),
//! after the axial play P_e/2 = A0 sin α0 (each way). Under an axial load F_a every ball then carries
//! Q = K_n A0^1.5 (cos α0/cos α − 1)^1.5 with Z Q sin α = F_a (Harris' Eq. for the contact angle
//! under thrust), and under a radial load the load zone follows Sjoväll's integral with
//! ε = ½(1 − P_d/(2δ_r)). Contact lines of either sign of α carry load (no relieved shoulder).
//!
//! A **negative** clearance is an interference fit of the balls (a radial preload, as a tight
//! fit of the rings makes it): the loaded centre distance A0 − P_d/2 exceeds A0, so every ball
//! is compressed by −P_d/2 at zero displacement, the free contact angle is 0 and there is no
//! axial play. The race clearances are negative in the same proportion. (Harris ch. 7 and
//! Oswald–Zaretsky–Poplawski 2012 give the life of a radially loaded deep-groove bearing against
//! such clearance: highest at a small negative value.)

/// A deep-groove bearing's clearance and the angles that follow from it (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeepGroove {
    /// Diametral radial clearance P_d (m).
    pub radial_clearance: f64,
    /// Free contact angle α0 = acos(1 − P_d/(2A0)) (rad): the angle at which the balls touch
    /// once the axial play is taken up.
    pub free_contact_angle: f64,
    /// Total axial play P_e = 2 A0 sin α0 (m).
    pub axial_play: f64,
}

impl DeepGroove {
    /// From the clearance `pd`, the curvature-centre distance `a0` = (f_i + f_o − 1)D and the
    /// groove offsets (f_i − ½)D, (f_o − ½)D; returns it with the race clearances (c_i, c_o).
    /// Needs −A0 < P_d < 2 A0 (a contact angle below 90°; an interference below half the
    /// curvature-centre distance, far beyond any fit).
    pub fn new(pd: f64, a0: f64, inner_offset: f64, outer_offset: f64) -> Result<(Self, (f64, f64)), String> {
        if !(pd > -a0 && pd < 2.0 * a0) {
            return Err(format!(
                "needs −A0 < P_d < 2 A0 = {:.4} mm (cos α0 = 1 − P_d/(2A0) > 0; a negative P_d is an interference), found {:.4} mm",
                2.0 * a0 * 1e3,
                pd * 1e3
            ));
        }
        let alpha0 = (1.0 - pd.max(0.0) / (2.0 * a0)).acos();
        let half = 0.5 * pd;
        let ci = half * inner_offset / (inner_offset + outer_offset);
        let groove = DeepGroove {
            radial_clearance: pd,
            free_contact_angle: alpha0,
            axial_play: 2.0 * a0 * alpha0.sin(),
        };
        Ok((groove, (ci, half - ci)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A0 = 0.615 mm; P_d = 2 A0 (1 − cos 15°) gives α0 = 15° and P_e = 2 A0 sin 15°; the race
    /// clearances add to P_d/2; a clearance of 2 A0 or more is refused.
    #[test]
    fn free_angle_and_play_from_the_clearance() {
        let a0 = 0.615e-3;
        let pd = 2.0 * a0 * (1.0 - 15f64.to_radians().cos());
        let (g, (ci, co)) = DeepGroove::new(pd, a0, 0.02 * 12.3e-3, 0.03 * 12.3e-3).unwrap();
        assert!((g.free_contact_angle - 15f64.to_radians()).abs() < 1e-12);
        assert!((g.axial_play - 2.0 * a0 * 15f64.to_radians().sin()).abs() < 1e-15);
        assert!((ci + co - 0.5 * pd).abs() < 1e-18 && (ci / co - 2.0 / 3.0).abs() < 1e-12);
        assert!(DeepGroove::new(2.0 * a0, a0, 1.0, 1.0).unwrap_err().contains("2 A0"));
        // an interference: no free angle, no play, negative race clearances
        let (g, (ci, co)) = DeepGroove::new(-10e-6, a0, 1.0, 1.0).unwrap();
        assert!(g.free_contact_angle == 0.0 && g.axial_play == 0.0);
        assert!((ci + 2.5e-6).abs() < 1e-18 && (co + 2.5e-6).abs() < 1e-18, "{ci} {co}");
        assert!(DeepGroove::new(-a0, a0, 1.0, 1.0).is_err());
    }
}
