//! Palmgren's empirical friction torque M = M0 + M1 (physics-notes-2 §4.1; Harris & Kotzalas,
//! *Essential Concepts of Bearing Technology*, §4 friction; f0 values after Schaeffler and
//! Jungnickel as in steffenschroe/Thermca), in N·mm with ν in mm²/s, n in rpm, d_m in mm:
//!
//! - M0 = 10⁻⁷ f0 (ν n)^(2/3) d_m³ for ν n ≥ 2000, else 160·10⁻⁷ f0 d_m³;
//! - M1 = f1 P1 d_m, ball bearings f1 = z (P0/C0)^y (angular contact z = 0.001, y = 0.33; deep
//!   groove z = 0.0005, y = 0.55 — the middle of 0.0004–0.0006), P1 = F_a − 0.1 F_r for a
//!   single-row angular-contact bearing (the catalogue form), ≥ F_r.
//!
//! A catalogue-level estimate for validation; f0 lumps rolling resistance, churning and drag.

use serde::{Deserialize, Serialize};

/// How the bearing is lubricated (selects f0).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Lubrication {
    /// Grease.
    Grease,
    /// Oil–air or oil mist (0.5 × oil bath).
    OilAir,
    /// Oil bath.
    #[default]
    OilBath,
    /// Oil jet or vertical shaft (2 × oil bath).
    OilJet,
}

/// Bearing types Palmgren's constants are given for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PalmgrenType {
    /// Deep-groove ball bearing.
    DeepGroove,
    /// Single-row angular-contact ball bearing.
    AngularContact,
    /// Cylindrical roller bearing with a cage (f1 = 0.0003, P1 = F_r).
    CylindricalRoller,
}

/// f0 for the type and lubrication (grease / oil bath values from the notes' table; oil–air
/// and jet as 0.5 and 2 × oil bath).
pub fn f0(kind: PalmgrenType, lub: Lubrication) -> f64 {
    let (grease, bath) = match kind {
        PalmgrenType::DeepGroove => (1.0, 2.0),
        PalmgrenType::AngularContact => (2.0, 3.3),
        PalmgrenType::CylindricalRoller => (0.8, 3.0),
    };
    match lub {
        Lubrication::Grease => grease,
        Lubrication::OilAir => 0.5 * bath,
        Lubrication::OilBath => bath,
        Lubrication::OilJet => 2.0 * bath,
    }
}

/// Palmgren's torque (N m) and its parts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PalmgrenTorque {
    /// Speed (viscous) term M0 (N m).
    pub m0_n_m: f64,
    /// Load term M1 (N m).
    pub m1_n_m: f64,
    /// M0 + M1 (N m).
    pub torque_n_m: f64,
}

/// Palmgren's torque at kinematic viscosity `nu_mm2_s`, ring speed `speed_rpm`, pitch diameter
/// `dm` (m), radial/axial loads `fr`, `fa` (N), equivalent static load `p0` and static rating
/// `c0` (N).
#[allow(clippy::too_many_arguments)]
pub fn palmgren_torque(
    kind: PalmgrenType,
    lub: Lubrication,
    nu_mm2_s: f64,
    speed_rpm: f64,
    dm: f64,
    fr: f64,
    fa: f64,
    p0: f64,
    c0: f64,
) -> PalmgrenTorque {
    let dmm = dm * 1e3;
    let vn = nu_mm2_s * speed_rpm.abs();
    let f0 = f0(kind, lub);
    let m0 =
        if vn >= 2000.0 { 1e-7 * f0 * vn.powf(2.0 / 3.0) * dmm.powi(3) } else { 160e-7 * f0 * dmm.powi(3) };
    let (fr, fa) = (fr.abs(), fa.abs());
    let (f1, p1) = match kind {
        PalmgrenType::AngularContact => (0.001 * (p0 / c0).powf(0.33), (fa - 0.1 * fr).max(fr)),
        PalmgrenType::DeepGroove => (0.0005 * (p0 / c0).powf(0.55), (3.3 * fa - 0.1 * fr).max(fr)),
        PalmgrenType::CylindricalRoller => (0.0003, fr),
    };
    let m1 = f1 * p1 * dmm;
    PalmgrenTorque { m0_n_m: m0 * 1e-3, m1_n_m: m1 * 1e-3, torque_n_m: (m0 + m1) * 1e-3 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table2_oil_bath_matches_the_worked_example() {
        // notes-2 §4.6: ν n = 181 837; M0 = 290.9 N mm (oil bath), 176.3 (grease), 145.5 (oil-air),
        // 581.9 (jet); f1 = 2.820e-4, M1 = 21.6 N mm; total 312.6 N mm → 176.7 W at 5400 rpm
        let nu = 0.033 / 980.0 * 1e6;
        let p0 = 0.46 * 1180.0;
        let table2 = |lub| {
            palmgren_torque(
                PalmgrenType::AngularContact,
                lub,
                nu,
                5400.0,
                65.004e-3,
                0.0,
                1180.0,
                p0,
                25_155.0,
            )
        };
        let t = table2(Lubrication::OilBath);
        assert!((t.m0_n_m * 1e3 - 290.9).abs() < 0.06 && (t.m1_n_m * 1e3 - 21.6).abs() < 0.06, "{t:?}");
        assert!((t.torque_n_m * 1e3 - 312.6).abs() < 0.1);
        assert!((t.torque_n_m * 5400.0 * std::f64::consts::PI / 30.0 - 176.7).abs() < 0.1);
        for (lub, want) in
            [(Lubrication::Grease, 176.3), (Lubrication::OilAir, 145.5), (Lubrication::OilJet, 581.9)]
        {
            let t = table2(lub);
            assert!((t.m0_n_m * 1e3 - want).abs() < 0.1, "{lub:?}");
        }
        // low-speed branch is continuous to 1 % at ν n = 2000 (160 ≈ 2000^(2/3) = 158.7)
        let lo = palmgren_torque(
            PalmgrenType::DeepGroove,
            Lubrication::OilBath,
            1.0,
            1999.9,
            0.05,
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let hi = palmgren_torque(
            PalmgrenType::DeepGroove,
            Lubrication::OilBath,
            1.0,
            2000.0,
            0.05,
            0.0,
            0.0,
            0.0,
            1.0,
        );
        assert!((lo.m0_n_m / hi.m0_n_m - 1.0).abs() < 0.01);
    }
}
