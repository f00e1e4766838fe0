//! ISO 281 basic dynamic load rating C, ISO 76 static rating C0 and the fatigue load limit C_u
//! (physics-notes-2 §3.1–3.3, §3.6), in N with the geometry in mm.
//!
//! Ball bearings: C = b_m f_c (i cos α)^0.7 Z^(2/3) D^1.8 (D ≤ 25.4 mm), 3.647 b_m f_c (i cos α)^0.7
//! Z^(2/3) D^1.4 above, b_m = 1.3 and f_c from the standard's table for single-row deep-groove
//! and angular-contact ball bearings (the column confirmed in the notes; linear interpolation).
//! Rollers: C = b_m f_c (i L_we cos α)^(7/9) Z^(3/4) D^(29/27), b_m = 1.1, f_c from the formula
//! behind the table (notes [M], reproduces the remembered table within 0.05).

use super::{LifeError, interpolate};
use serde::Serialize;

/// ISO 281 f_c for single-row radial (deep-groove) and angular-contact groove ball bearings at
/// γ = D cos α/d_m = 0.01 … 0.40.
const FC_BALL: [f64; 40] = [
    29.1, 35.8, 40.3, 43.8, 46.7, 49.1, 51.1, 52.8, 54.3, 55.5, 56.6, 57.5, 58.2, 58.8, 59.3, 59.6, 59.8,
    59.9, 60.0, 59.9, 59.8, 59.6, 59.3, 59.0, 58.6, 58.2, 57.7, 57.1, 56.6, 56.0, 55.3, 54.6, 53.9, 53.2,
    52.4, 51.7, 50.9, 50.0, 49.2, 48.4,
];

/// ISO 76 f0 for radial ball bearings at γ = 0 … 0.40 (0.06 read as 15.9, notes §3.3).
const F0_BALL: [f64; 41] = [
    14.7, 14.9, 15.1, 15.3, 15.5, 15.7, 15.9, 16.1, 16.3, 16.5, 16.4, 16.1, 15.9, 15.6, 15.4, 15.2, 14.9,
    14.7, 14.4, 14.2, 14.0, 13.7, 13.5, 13.2, 13.0, 12.8, 12.5, 12.3, 12.1, 11.8, 11.6, 11.4, 11.2, 10.9,
    10.7, 10.5, 10.3, 10.0, 9.8, 9.6, 9.4,
];

/// A bearing's numbers as ISO 281 needs them (lengths in m, angles in rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RatingGeometry {
    /// Rows i.
    pub rows: usize,
    /// Rolling elements per row Z.
    pub elements: usize,
    /// Element diameter D_w (m).
    pub element_diameter: f64,
    /// Pitch diameter D_pw (m).
    pub pitch_diameter: f64,
    /// Nominal contact angle α (rad).
    pub contact_angle: f64,
    /// Effective roller length L_we (m); unused for balls.
    pub roller_length: f64,
}

impl RatingGeometry {
    /// γ = D_w cos α / D_pw.
    pub fn gamma(&self) -> f64 {
        self.element_diameter * self.contact_angle.cos() / self.pitch_diameter
    }

    fn check(&self) -> Result<(), LifeError> {
        let ok = self.rows >= 1
            && self.elements >= 1
            && self.element_diameter > 0.0
            && self.pitch_diameter > self.element_diameter
            && (0.0..std::f64::consts::FRAC_PI_2).contains(&self.contact_angle);
        if ok {
            Ok(())
        } else {
            Err(LifeError::OutOfRange(format!("rating geometry out of range: {self:?}")))
        }
    }
}

/// ISO 281 f_c of radial ball bearings (interpolated table); error outside γ = 0.01 … 0.40.
pub fn fc_ball(gamma: f64) -> Result<f64, LifeError> {
    if !(0.01..=0.40).contains(&gamma) {
        return Err(LifeError::OutOfRange(format!(
            "γ = D cos α/d_m = {gamma:.4} is outside the ISO 281 f_c table (0.01 … 0.40)"
        )));
    }
    let xs: Vec<f64> = (1..=40).map(|k| k as f64 / 100.0).collect();
    Ok(interpolate(&xs, &FC_BALL, gamma))
}

/// ISO 281 f_c of radial roller bearings, the formula behind the standard's table
/// (λν = 0.83); error outside γ = 0.01 … 0.30.
pub fn fc_roller(gamma: f64) -> Result<f64, LifeError> {
    if !(0.01..=0.30).contains(&gamma) {
        return Err(LifeError::OutOfRange(format!(
            "γ = D cos α/d_m = {gamma:.4} is outside the ISO 281 roller f_c table (0.01 … 0.30)"
        )));
    }
    let g = gamma;
    let core = 1.0 + (1.04 * ((1.0 - g) / (1.0 + g)).powf(143.0 / 108.0)).powf(4.5);
    Ok(207.9 * 0.83 * g.powf(2.0 / 9.0) * (1.0 - g).powf(29.0 / 27.0) / (1.0 + g).powf(0.25)
        * core.powf(-2.0 / 9.0))
}

/// ISO 281 basic dynamic radial load rating C_r (N) of a radial ball bearing (b_m = 1.3).
pub fn dynamic_rating_ball(g: &RatingGeometry) -> Result<f64, LifeError> {
    g.check()?;
    let d = g.element_diameter * 1e3;
    let fc = fc_ball(g.gamma())?;
    let base =
        1.3 * fc * (g.rows as f64 * g.contact_angle.cos()).powf(0.7) * (g.elements as f64).powf(2.0 / 3.0);
    Ok(if d <= 25.4 { base * d.powf(1.8) } else { 3.647 * base * d.powf(1.4) })
}

/// ISO 281 basic dynamic radial load rating C_r (N) of a radial roller bearing (b_m = 1.1).
pub fn dynamic_rating_roller(g: &RatingGeometry) -> Result<f64, LifeError> {
    g.check()?;
    if g.roller_length <= 0.0 {
        return Err(LifeError::OutOfRange("the roller length must be positive".into()));
    }
    let fc = fc_roller(g.gamma())?;
    let l = g.roller_length * 1e3;
    Ok(1.1
        * fc
        * (g.rows as f64 * l * g.contact_angle.cos()).powf(7.0 / 9.0)
        * (g.elements as f64).powf(0.75)
        * (g.element_diameter * 1e3).powf(29.0 / 27.0))
}

/// ISO 76 f0 of radial ball bearings (interpolated); error outside γ = 0 … 0.40.
pub fn f0_ball(gamma: f64) -> Result<f64, LifeError> {
    if !(0.0..=0.40).contains(&gamma) {
        return Err(LifeError::OutOfRange(format!(
            "γ = {gamma:.4} is outside the ISO 76 f0 table (0 … 0.40)"
        )));
    }
    let xs: Vec<f64> = (0..=40).map(|k| k as f64 / 100.0).collect();
    Ok(interpolate(&xs, &F0_BALL, gamma))
}

/// ISO 76 basic static radial load rating C_0r = f0 i Z D² cos α (N) of a radial ball bearing.
pub fn static_rating_ball(g: &RatingGeometry) -> Result<f64, LifeError> {
    g.check()?;
    let d = g.element_diameter * 1e3;
    Ok(f0_ball(g.gamma())? * g.rows as f64 * g.elements as f64 * d * d * g.contact_angle.cos())
}

/// ISO 76 basic static radial load rating of a radial roller bearing,
/// C_0r = 44 (1 − γ) i Z L_we D cos α (N) — the standard's roller formula (notes [M]: from
/// memory of ISO 76, not confirmed in the notes; used only for C_u).
pub fn static_rating_roller(g: &RatingGeometry) -> Result<f64, LifeError> {
    g.check()?;
    let (d, l) = (g.element_diameter * 1e3, g.roller_length * 1e3);
    Ok(44.0 * (1.0 - g.gamma()) * g.rows as f64 * g.elements as f64 * l * d * g.contact_angle.cos())
}

/// Fatigue load limit C_u (N) from C0 (N) and D_pw (m): balls C0/22 (× (100/D_pw)^0.5 above
/// 100 mm), rollers C0/8.2 (× (100/D_pw)^0.3 above 100 mm), notes §3.6.
pub fn fatigue_load_limit(kind: super::ContactKind, c0: f64, pitch_diameter: f64) -> f64 {
    let dpw = pitch_diameter * 1e3;
    match kind {
        super::ContactKind::Point => c0 / 22.0 * if dpw > 100.0 { (100.0 / dpw).sqrt() } else { 1.0 },
        super::ContactKind::Line => c0 / 8.2 * if dpw > 100.0 { (100.0 / dpw).powf(0.3) } else { 1.0 },
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::super::{ContactKind, rel};
    use super::*;

    /// The Table-2 left bearing of notes-2 (12 balls of 12.3 mm, d_m 65.004 mm, 15°).
    pub(crate) fn table2() -> RatingGeometry {
        RatingGeometry {
            rows: 1,
            elements: 12,
            element_diameter: 12.3e-3,
            pitch_diameter: 65.004e-3,
            contact_angle: 15f64.to_radians(),
            roller_length: 0.0,
        }
    }

    #[test]
    fn table2_ratings_match_the_worked_example() {
        // notes-2 §3.8: γ 0.18277, f_c 59.93, C 36 502 N, f0 14.345, C0r 25 155 N
        let g = table2();
        assert!((g.gamma() - 0.18277).abs() < 1e-5);
        assert!((fc_ball(g.gamma()).unwrap() - 59.93).abs() < 0.005);
        assert!(rel(dynamic_rating_ball(&g).unwrap(), 36_502.0) < 3e-5);
        assert!((f0_ball(g.gamma()).unwrap() - 14.345).abs() < 5e-4);
        assert!(rel(static_rating_ball(&g).unwrap(), 25_155.0) < 3e-5);
        assert!(rel(fatigue_load_limit(ContactKind::Point, 25_155.0, g.pitch_diameter), 1143.4) < 1e-3);
    }

    /// The notes-2 CRB-70 (15 rollers 10 × 10 mm, d_m 70 mm).
    pub(crate) fn crb70() -> RatingGeometry {
        RatingGeometry {
            rows: 1,
            elements: 15,
            element_diameter: 10e-3,
            pitch_diameter: 70e-3,
            contact_angle: 0.0,
            roller_length: 10e-3,
        }
    }

    #[test]
    fn crb70_rating_matches_the_worked_example() {
        // notes-2 §3.8 CRB-70: γ 0.142857, f_c 87.89, C_r 52 391 N
        let g = crb70();
        assert!((fc_roller(g.gamma()).unwrap() - 87.89).abs() < 0.005);
        let c = dynamic_rating_roller(&g).unwrap();
        assert!(rel(c, 52_391.0) < 3e-5, "{c}");
        // L10 = (C/P)^(10/3) = 1370.9 Mrev at 6000 N
        let l = super::super::basic_rating_life_mrev(ContactKind::Line, c, 6000.0);
        assert!(rel(l, 1370.9) < 5e-4, "{l}");
    }

    #[test]
    fn large_balls_and_bad_geometry() {
        let mut g = table2();
        g.element_diameter = 25.4e-3;
        let below = dynamic_rating_ball(&g).unwrap();
        g.element_diameter = 25.4e-3 * (1.0 + 1e-12);
        let above = dynamic_rating_ball(&g).unwrap();
        // the two ISO branches meet at 25.4 mm (3.647 = 25.4^0.4)
        assert!(rel(above, below) < 2e-4, "{below} {above}");
        g.pitch_diameter = 1e-3;
        assert!(dynamic_rating_ball(&g).is_err());
        assert!(fc_ball(0.5).is_err());
    }
}
