//! The SKF friction-model structure (physics-notes-2 §4.2; SKF general catalogue "Friction"),
//! M = φ_ish φ_rs M_rr + M_sl (+ seals and drag, not included here), N·mm with n in rpm, ν in
//! mm²/s, lengths in mm:
//!
//! - M_rr = G_rr (ν n)^0.6, angular-contact form G_rr = R1 d_m^1.97 (F_r + F_g + R2 F_a)^0.54,
//!   F_g = R3 d_m⁴ n²;
//! - M_sl = G_sl μ_sl, G_sl = S1 d_m^0.26 [(F_r + F_g)^(4/3) + S2 F_a^(4/3)], F_g = S3 d_m⁴ n²;
//! - φ_ish = 1/(1 + 1.84e-9 (n d_m)^1.28 ν^0.64);
//! - φ_rs = exp[−K_rs ν n (d + D) √(K_z/(2(D − d)))], K_z = 4.4 (single-row angular contact);
//! - μ_sl = φ_bl μ_bl + (1 − φ_bl) μ_EHL, φ_bl = exp(−2.6e-8 (n ν)^1.4 d_m), μ_bl = 0.12,
//!   μ_EHL = 0.05 (mineral oil).
//!
//! The series constants R1…S3 are inputs: the notes' 72 B values ([`SkfConstants::SERIES_72B`])
//! are **unconfirmed** against the catalogue, so this is an independent order-of-magnitude check.

use serde::Serialize;

/// Series constants of the angular-contact SKF model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SkfConstants {
    /// R1.
    pub r1: f64,
    /// R2.
    pub r2: f64,
    /// R3.
    pub r3: f64,
    /// S1.
    pub s1: f64,
    /// S2.
    pub s2: f64,
    /// S3.
    pub s3: f64,
}

impl SkfConstants {
    /// The 72 B series as remembered in the notes (unconfirmed).
    pub const SERIES_72B: SkfConstants =
        SkfConstants { r1: 5.03e-7, r2: 1.97, r3: 1.90e-12, s1: 1.30e-2, s2: 0.68, s3: 1.91e-12 };
}

/// The SKF-model torque and its factors.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SkfTorque {
    /// Inlet shear heating factor φ_ish.
    pub phi_ish: f64,
    /// Replenishment/starvation factor φ_rs.
    pub phi_rs: f64,
    /// Sliding coefficient μ_sl.
    pub mu_sl: f64,
    /// φ_ish φ_rs M_rr (N m).
    pub rolling_n_m: f64,
    /// M_sl (N m).
    pub sliding_n_m: f64,
    /// Sum (N m).
    pub torque_n_m: f64,
}

/// The SKF-model torque of an angular-contact ball bearing with bore `bore` and outside
/// diameter `outside` (m), pitch diameter `dm` (m), loads (N), ν (mm²/s), n (rpm), K_rs (3e-8
/// oil bath/jet, 6e-8 grease/oil–air).
#[allow(clippy::too_many_arguments)]
pub fn skf_torque(
    k: &SkfConstants,
    bore: f64,
    outside: f64,
    dm: f64,
    fr: f64,
    fa: f64,
    nu_mm2_s: f64,
    speed_rpm: f64,
    k_rs: f64,
) -> SkfTorque {
    let (d, big_d, dm) = (bore * 1e3, outside * 1e3, dm * 1e3);
    let (n, nu, fr, fa) = (speed_rpm.abs(), nu_mm2_s, fr.abs(), fa.abs());
    let kz = 4.4;
    let phi_ish = 1.0 / (1.0 + 1.84e-9 * (n * dm).powf(1.28) * nu.powf(0.64));
    let phi_rs = (-k_rs * nu * n * (d + big_d) * (kz / (2.0 * (big_d - d))).sqrt()).exp();
    let phi_bl = (-2.6e-8 * (n * nu).powf(1.4) * dm).exp();
    let mu_bl = if n > 0.0 { 0.12 } else { 0.15 };
    let mu_sl = phi_bl * mu_bl + (1.0 - phi_bl) * 0.05;
    let fg_r = k.r3 * dm.powi(4) * n * n;
    let fg_s = k.s3 * dm.powi(4) * n * n;
    let grr = k.r1 * dm.powf(1.97) * (fr + fg_r + k.r2 * fa).powf(0.54);
    let gsl = k.s1 * dm.powf(0.26) * ((fr + fg_s).powf(4.0 / 3.0) + k.s2 * fa.powf(4.0 / 3.0));
    let rolling = phi_ish * phi_rs * grr * (nu * n).powf(0.6) * 1e-3;
    let sliding = gsl * mu_sl * 1e-3;
    SkfTorque {
        phi_ish,
        phi_rs,
        mu_sl,
        rolling_n_m: rolling,
        sliding_n_m: sliding,
        torque_n_m: rolling + sliding,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table2_matches_the_worked_example() {
        // notes-2 §4.6 (d 45 / D 85 mm): φ_ish 0.8204, φ_rs 0.8468 (oil), 0.7170 (grease);
        // M_rr + M_sl = 148.5 + 35.4 = 183.9 N mm
        let nu = 0.033 / 980.0 * 1e6;
        let t = skf_torque(&SkfConstants::SERIES_72B, 45e-3, 85e-3, 65.004e-3, 0.0, 1180.0, nu, 5400.0, 3e-8);
        assert!((t.phi_ish - 0.8204).abs() < 1e-4 && (t.phi_rs - 0.8468).abs() < 1e-4, "{t:?}");
        assert!((t.mu_sl - 0.05).abs() < 1e-12);
        assert!(
            (t.rolling_n_m * 1e3 - 148.5).abs() < 0.1 && (t.sliding_n_m * 1e3 - 35.4).abs() < 0.1,
            "{t:?}"
        );
        let g = skf_torque(&SkfConstants::SERIES_72B, 45e-3, 85e-3, 65.004e-3, 0.0, 1180.0, nu, 5400.0, 6e-8);
        assert!((g.phi_rs - 0.7170).abs() < 1e-4);
    }
}
