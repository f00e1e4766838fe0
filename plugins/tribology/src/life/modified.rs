//! ISO 281 modified rating life L_nm = a1 a_ISO L10 (physics-notes-2 §3.6).
//!
//! - rated viscosity ν1 (mm²/s): 45 000 n^−0.83 D_pw^−0.5 below 1000 rpm, 4500 n^−0.5 D_pw^−0.5
//!   from 1000 rpm;
//! - κ = ν/ν1, used clamped to [0.1, 4] (the formulas' range; above 4 the standard says use 4;
//!   below 0.1 they are not valid and [`a_iso`] reports κ < 0.1 through
//!   [`ModifiedLife::kappa_below_range`]);
//! - a_ISO = 0.1 [1 − c_b^0.83 x^(1/3)]^−9.3 (balls) or 0.1 [1 − c_r x^0.4]^−9.185 (rollers),
//!   x = e_C C_u/P, capped at 50, exponents 0.054381 / 0.19087 / 0.071739 (continuous at κ = 0.4
//!   and 1, tested);
//! - e_C: a scene value (guidance table in docs/life-friction.md) or the Annex A continuous form
//!   e_C = min(1, c1 κ^0.68 D_pw^0.55)(1 − c2/D_pw^(1/3)) per cleanliness level ([`Cleanliness`]);
//! - a1 = 0.95 (ln(100/R)/ln(100/90))^(2/3) + 0.05 for reliability R (%).

use super::ContactKind;
use serde::{Deserialize, Serialize};

/// ISO 281 rated viscosity ν1 (mm²/s) at `speed_rpm` and pitch diameter `pitch_diameter` (m).
pub fn rated_viscosity(speed_rpm: f64, pitch_diameter: f64) -> f64 {
    let (n, d) = (speed_rpm.abs().max(1e-9), pitch_diameter * 1e3);
    if n < 1000.0 { 45_000.0 * n.powf(-0.83) / d.sqrt() } else { 4500.0 / n.sqrt() / d.sqrt() }
}

/// The life modification factor a_ISO for viscosity ratio `kappa` (used in [0.1, 4]) and
/// x = e_C C_u/P; ≤ 50.
pub fn a_iso(kind: ContactKind, kappa: f64, x: f64) -> f64 {
    let k = kappa.clamp(0.1, 4.0);
    let e = if k < 0.4 {
        0.054381
    } else if k < 1.0 {
        0.19087
    } else {
        0.071739
    };
    let x = x.max(0.0);
    let base = match kind {
        ContactKind::Point => {
            let a = if k < 0.4 { 2.2649 } else { 1.9987 };
            let c = 2.5671 - a / k.powf(e);
            1.0 - c.max(0.0).powf(0.83) * x.powf(1.0 / 3.0)
        }
        ContactKind::Line => {
            let a = if k < 0.4 { 1.3993 } else { 1.2348 };
            let c = 1.5859 - a / k.powf(e);
            1.0 - c * x.powf(0.4)
        }
    };
    let exponent = match kind {
        ContactKind::Point => -9.3,
        ContactKind::Line => -9.185,
    };
    if base <= 0.0 { 50.0 } else { (0.1 * base.powf(exponent)).min(50.0) }
}

/// ISO 281 reliability factor a1 for reliability `percent` (90 … 99.9; 1 at 90 %).
pub fn reliability_factor(percent: f64) -> f64 {
    0.95 * ((100.0 / percent).ln() / (100.0f64 / 90.0).ln()).powf(2.0 / 3.0) + 0.05
}

/// Cleanliness levels of the Annex A continuous e_C (oil lubrication without filtration rows;
/// the ISO 4406 reading of the levels is from memory, notes §3.6 [M]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cleanliness {
    /// −/13/10.
    High,
    /// −/15/12.
    Normal,
    /// −/17/14.
    SlightToTypical,
    /// −/19/16.
    Severe,
    /// −/21/18.
    VerySevere,
}

/// ISO 281 Annex A contamination factor e_C at viscosity ratio `kappa` (used ≤ 4) and pitch
/// diameter `pitch_diameter` (m); ≥ 0.
pub fn contamination_factor(level: Cleanliness, kappa: f64, pitch_diameter: f64) -> f64 {
    let d = pitch_diameter * 1e3;
    let (c1, c2) = match level {
        Cleanliness::High => (0.0864, 0.6796),
        Cleanliness::Normal => (0.0432, 1.141),
        Cleanliness::SlightToTypical => (0.0177, if d >= 500.0 { 1.677 } else { 1.887 }),
        Cleanliness::Severe => (0.0115, 2.662),
        Cleanliness::VerySevere => (0.00617, 4.06),
    };
    let a = (c1 * kappa.min(4.0).powf(0.68) * d.powf(0.55)).min(1.0);
    (a * (1.0 - c2 / d.cbrt())).max(0.0)
}

/// The inputs and result of a modified-life evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModifiedLife {
    /// Operating kinematic viscosity ν (mm²/s).
    pub viscosity_mm2_s: f64,
    /// Rated viscosity ν1 (mm²/s).
    pub rated_viscosity_mm2_s: f64,
    /// κ = ν/ν1 (unclamped).
    pub kappa: f64,
    /// Whether κ < 0.1, outside the range where a_ISO is valid (then evaluated at 0.1).
    pub kappa_below_range: bool,
    /// e_C used.
    pub contamination_factor: f64,
    /// x = e_C C_u/P.
    pub x: f64,
    /// a_ISO.
    pub a_iso: f64,
    /// a1.
    pub a1: f64,
    /// L_nm = a1 a_ISO L10 (Mrev).
    pub life_mrev: f64,
}

/// Modified life from L10 (Mrev), ν (mm²/s), speed (rpm), D_pw (m), C_u and P (N), e_C and
/// reliability (%).
#[allow(clippy::too_many_arguments)]
pub fn modified_life(
    kind: ContactKind,
    l10_mrev: f64,
    viscosity_mm2_s: f64,
    speed_rpm: f64,
    pitch_diameter: f64,
    cu: f64,
    p: f64,
    e_c: f64,
    reliability_percent: f64,
) -> ModifiedLife {
    let nu1 = rated_viscosity(speed_rpm, pitch_diameter);
    let kappa = viscosity_mm2_s / nu1;
    let x = if p > 0.0 { e_c * cu / p } else { f64::INFINITY };
    let a = a_iso(kind, kappa, x);
    let a1 = reliability_factor(reliability_percent);
    ModifiedLife {
        viscosity_mm2_s,
        rated_viscosity_mm2_s: nu1,
        kappa,
        kappa_below_range: kappa < 0.1,
        contamination_factor: e_c,
        x,
        a_iso: a,
        a1,
        life_mrev: a1 * a * l10_mrev,
    }
}

#[cfg(test)]
mod tests {
    use super::super::rel;
    use super::*;

    #[test]
    fn table2_modified_life_matches_the_worked_example() {
        // notes-2 §3.8: ν 33.67, ν1 7.595, κ 4.43 → 4; C_u 1143; e_C .55: a_ISO = 50, 656 070 Mrev;
        // e_C 0.2: x = 0.148, a_ISO = 15.8
        let dpw = 65.004e-3;
        assert!(rel(rated_viscosity(5400.0, dpw), 7.595) < 2e-4);
        let nu = 0.033 / 980.0 * 1e6;
        let m =
            modified_life(ContactKind::Point, 13_121.0, nu, 5400.0, dpw, 25_155.0 / 22.0, 1547.6, 0.55, 90.0);
        assert!((m.kappa - 4.43).abs() < 0.005 && m.a_iso == 50.0 && (m.a1 - 1.0).abs() < 1e-12);
        assert!(rel(m.life_mrev, 656_050.0) < 1e-3, "{}", m.life_mrev);
        let m =
            modified_life(ContactKind::Point, 13_121.0, nu, 5400.0, dpw, 25_155.0 / 22.0, 1547.6, 0.2, 90.0);
        assert!((m.x - 0.148).abs() < 5e-4 && (m.a_iso - 15.8).abs() < 0.05, "{m:?}");
    }

    #[test]
    fn a_iso_is_continuous_at_the_band_edges() {
        // notes-2 §3.6: at κ = 0.4, x = 0.1, ball 0.3120/0.3119, roller 0.1539
        for kind in [ContactKind::Point, ContactKind::Line] {
            for k in [0.4, 1.0] {
                let (lo, hi) = (a_iso(kind, k - 1e-9, 0.1), a_iso(kind, k, 0.1));
                assert!(rel(lo, hi) < 1e-3, "{kind:?} κ {k}: {lo} {hi}");
            }
        }
        assert!((a_iso(ContactKind::Point, 0.4, 0.1) - 0.3119).abs() < 2e-4);
        assert!((a_iso(ContactKind::Line, 0.4, 0.1) - 0.1539).abs() < 2e-4);
        // monotone: more viscosity, cleaner, lighter → longer
        assert!(a_iso(ContactKind::Point, 2.0, 0.05) > a_iso(ContactKind::Point, 0.5, 0.05));
        assert!(a_iso(ContactKind::Point, 1.0, 0.1) > a_iso(ContactKind::Point, 1.0, 0.01));
    }

    #[test]
    fn reliability_and_annex_a_match_the_notes() {
        for (r, a1) in [(95.0, 0.64), (96.0, 0.55), (97.0, 0.47), (98.0, 0.37), (99.0, 0.25), (99.9, 0.093)] {
            assert!((reliability_factor(r) - a1).abs() < 0.006, "{r}");
        }
        // notes-2 §3.8, Table-2 at κ 4.43: 0.831, 0.716, 0.240, 0.099, 0
        let want = [0.831, 0.716, 0.240, 0.099, 0.0];
        let levels = [
            Cleanliness::High,
            Cleanliness::Normal,
            Cleanliness::SlightToTypical,
            Cleanliness::Severe,
            Cleanliness::VerySevere,
        ];
        for (l, w) in levels.iter().zip(want) {
            let e = contamination_factor(*l, 4.43, 65.004e-3);
            assert!((e - w).abs() < 6e-4, "{l:?}: {e}");
        }
    }
}
