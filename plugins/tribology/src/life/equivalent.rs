//! ISO 281 equivalent dynamic load of radial ball bearings, P = X F_r + Y F_a when
//! F_a/F_r > e, else P = F_r (physics-notes-2 §3.4).
//!
//! Sources and confidence:
//! - 15° single row: e and Y from the relative axial load f0 F_a/C_0r = F_a/(i Z D² cos α)
//!   (N/mm², the ISO 2007 form; f0 cancels), X = 0.44 — notes [C];
//! - 25° single row/tandem e = 0.68, X = 0.41, Y = 0.87 and the 25° back-to-back/face-to-face
//!   pair (X = 1, Y = 0.92 below e; 0.67, 1.41 above) — notes [C];
//! - deep groove (α = 0): X = 0.56 and the e/Y table in f0 F_a/C_0r — the standard's
//!   well-known table, quoted from memory (notes-2 has no row: [M]);
//! - 20°, 30°, 35°, 40°, 45° single row (e, X, Y) = (0.57, 0.43, 1.00), (0.80, 0.39, 0.76),
//!   (0.95, 0.37, 0.66), (1.14, 0.35, 0.57), (1.33, 0.33, 0.50) — the standard's rows from
//!   memory [M] (the 40° row is every catalogue's 72B/73B formula). Between tabulated angles
//!   X, Y and e are interpolated linearly in α, as ISO 281 says for intermediate angles; the
//!   15° row first evaluates its table at the load.
//!
//! Angles between 0° and 15° (other than 0°) are not covered: an error, not a guess.

use super::{LifeError, interpolate};
use serde::Serialize;

/// Relative axial load f0 F_a/C_0r (N/mm²) rows and the e, Y of a 15° single-row bearing.
const REL_15: [f64; 9] = [0.178, 0.357, 0.714, 1.07, 1.43, 2.14, 3.57, 5.35, 7.14];
const E_15: [f64; 9] = [0.38, 0.40, 0.43, 0.46, 0.47, 0.50, 0.55, 0.56, 0.56];
const Y_15: [f64; 9] = [1.47, 1.40, 1.30, 1.23, 1.19, 1.12, 1.02, 1.00, 1.00];
/// Deep groove: f0 F_a/C_0r rows, e and Y (X = 0.56) [M].
const REL_0: [f64; 9] = [0.172, 0.345, 0.689, 1.03, 1.38, 2.07, 3.45, 5.17, 6.89];
const E_0: [f64; 9] = [0.19, 0.22, 0.26, 0.28, 0.30, 0.34, 0.38, 0.42, 0.44];
const Y_0: [f64; 9] = [2.30, 1.99, 1.71, 1.55, 1.45, 1.31, 1.15, 1.04, 1.00];
/// Single-row rows at fixed angles (deg, e, X, Y) [C] for 25°, [M] for the others.
const FIXED: [(f64, f64, f64, f64); 6] = [
    (20.0, 0.57, 0.43, 1.00),
    (25.0, 0.68, 0.41, 0.87),
    (30.0, 0.80, 0.39, 0.76),
    (35.0, 0.95, 0.37, 0.66),
    (40.0, 1.14, 0.35, 0.57),
    (45.0, 1.33, 0.33, 0.50),
];

/// How the bearing is mounted, for X and Y.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Arrangement {
    /// A single row (or a tandem set, each bearing rated alone).
    #[default]
    Single,
    /// A back-to-back or face-to-face pair rated as one (25° only).
    Pair,
}

/// The factors of one load case.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LoadFactors {
    /// Limit e of F_a/F_r.
    pub e: f64,
    /// Radial factor X (applied when F_a/F_r > e).
    pub x: f64,
    /// Axial factor Y (applied when F_a/F_r > e).
    pub y: f64,
}

fn row_15(rel: f64) -> LoadFactors {
    LoadFactors { e: interpolate(&REL_15, &E_15, rel), x: 0.44, y: interpolate(&REL_15, &Y_15, rel) }
}

/// The ISO 281 e, X, Y of a radial ball bearing with nominal contact angle `alpha` (rad) at
/// relative axial load `rel` = F_a/(i Z D² cos α) (N/mm²), single row.
pub fn single_row_factors(alpha: f64, rel: f64) -> Result<LoadFactors, LifeError> {
    let deg = alpha.to_degrees();
    if deg.abs() < 1e-9 {
        return Ok(LoadFactors {
            e: interpolate(&REL_0, &E_0, rel),
            x: 0.56,
            y: interpolate(&REL_0, &Y_0, rel),
        });
    }
    if !(15.0 - 1e-9..=45.0 + 1e-9).contains(&deg) {
        return Err(LifeError::OutOfRange(format!(
            "contact angle {deg:.2}°: ISO 281 X/Y are implemented for 0° and 15° … 45°"
        )));
    }
    let rows: Vec<(f64, LoadFactors)> = std::iter::once((15.0, row_15(rel)))
        .chain(FIXED.iter().map(|&(a, e, x, y)| (a, LoadFactors { e, x, y })))
        .collect();
    for w in rows.windows(2) {
        let ((a0, f0), (a1, f1)) = (w[0], w[1]);
        if deg <= a1 + 1e-9 {
            let t = ((deg - a0) / (a1 - a0)).clamp(0.0, 1.0);
            let mix = |u: f64, v: f64| u + t * (v - u);
            return Ok(LoadFactors { e: mix(f0.e, f1.e), x: mix(f0.x, f1.x), y: mix(f0.y, f1.y) });
        }
    }
    unreachable!("the angle was range-checked")
}

/// Equivalent dynamic load P (N) of a radial ball bearing under radial `fr` and axial `fa`
/// (N), nominal angle `alpha`, `rows` × `elements` balls of diameter `diameter` (m).
pub fn equivalent_load_ball(
    fr: f64,
    fa: f64,
    alpha: f64,
    rows: usize,
    elements: usize,
    diameter: f64,
    arrangement: Arrangement,
) -> Result<f64, LifeError> {
    let (fr, fa) = (fr.abs(), fa.abs());
    if arrangement == Arrangement::Pair {
        if (alpha.to_degrees() - 25.0).abs() > 1e-6 {
            return Err(LifeError::OutOfRange(
                "paired-bearing X/Y are implemented for 25° only; rate the rows singly".into(),
            ));
        }
        return Ok(if fa <= 0.68 * fr { fr + 0.92 * fa } else { 0.67 * fr + 1.41 * fa });
    }
    let d = diameter * 1e3;
    let rel = fa / (rows as f64 * elements as f64 * d * d * alpha.cos());
    let f = single_row_factors(alpha, rel)?;
    Ok(if fa > f.e * fr { f.x * fr + f.y * fa } else { fr })
}

/// ISO 76 equivalent static load P0 = max(F_r, X0 F_r + Y0 F_a) (N) of a single-row radial
/// ball bearing: X0 = 0.6, Y0 = 0.5 at 0°; X0 = 0.5 with Y0 = 0.46 (15°) and 0.38 (25°) [C],
/// 0.42 (20°), 0.33 (30°), 0.29 (35°), 0.26 (40°), 0.22 (45°) [M], linear in α between rows.
pub fn equivalent_static_load_ball(fr: f64, fa: f64, alpha: f64) -> Result<f64, LifeError> {
    let (fr, fa, deg) = (fr.abs(), fa.abs(), alpha.to_degrees());
    if deg.abs() < 1e-9 {
        return Ok(fr.max(0.6 * fr + 0.5 * fa));
    }
    if !(15.0 - 1e-9..=45.0 + 1e-9).contains(&deg) {
        return Err(LifeError::OutOfRange(format!(
            "contact angle {deg:.2}°: ISO 76 X0/Y0 are implemented for 0° and 15° … 45°"
        )));
    }
    let y0 = interpolate(
        &[15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0],
        &[0.46, 0.42, 0.38, 0.33, 0.29, 0.26, 0.22],
        deg,
    );
    Ok(fr.max(0.5 * fr + y0 * fa))
}

#[cfg(test)]
mod tests {
    use super::super::rel;
    use super::*;

    #[test]
    fn table2_axial_load_matches_the_worked_example() {
        // notes-2 §3.8: rel 0.6729, e 0.4265, Y 1.3115, P = 1547.6 N for 1180 N axial
        let a = 15f64.to_radians();
        let r = 1180.0 / (12.0 * 12.3 * 12.3 * a.cos());
        assert!((r - 0.6729).abs() < 1e-4);
        let f = single_row_factors(a, r).unwrap();
        assert!((f.e - 0.4265).abs() < 1e-4 && (f.y - 1.3115).abs() < 1e-4, "{f:?}");
        let p = equivalent_load_ball(0.0, 1180.0, a, 1, 12, 12.3e-3, Arrangement::Single).unwrap();
        assert!(rel(p, 1547.6) < 1e-4, "{p}");
    }

    #[test]
    fn radial_dominated_load_is_fr_and_25_degree_rows() {
        let a = 25f64.to_radians();
        let p = equivalent_load_ball(1000.0, 500.0, a, 1, 12, 12e-3, Arrangement::Single).unwrap();
        assert_eq!(p, 1000.0);
        let p = equivalent_load_ball(1000.0, 1000.0, a, 1, 12, 12e-3, Arrangement::Single).unwrap();
        assert!((p - (410.0 + 870.0)).abs() < 1e-9);
        let p = equivalent_load_ball(1000.0, 1000.0, a, 1, 12, 12e-3, Arrangement::Pair).unwrap();
        assert!((p - (670.0 + 1410.0)).abs() < 1e-9);
        // halfway between 15° (large relative load: e .56, Y 1.00) and 20°
        let f = single_row_factors(17.5f64.to_radians(), 100.0).unwrap();
        assert!((f.y - 1.0).abs() < 1e-12 && (f.x - 0.435).abs() < 1e-12 && (f.e - 0.565).abs() < 1e-12);
        assert!(single_row_factors(10f64.to_radians(), 1.0).is_err());
        let p0 = equivalent_static_load_ball(0.0, 1180.0, 15f64.to_radians()).unwrap();
        assert!((p0 - 542.8).abs() < 1e-9, "notes-2 §4.6: P0 = 0.46 F_a = 542.8 N");
        assert_eq!(equivalent_static_load_ball(1000.0, 100.0, 25f64.to_radians()).unwrap(), 1000.0);
        let dg = single_row_factors(0.0, 0.689).unwrap();
        assert_eq!((dg.e, dg.x, dg.y), (0.26, 0.56, 1.71));
    }
}
