//! Rolling-bearing fatigue life, written once for any rolling element (physics-notes-2 §3):
//! point contacts (balls, load–life exponent p = 3) and line contacts (rollers, p = 10/3).
//!
//! - [`rating`]: ISO 281 basic dynamic load rating C (b_m, f_c tables), ISO 76 static rating
//!   C0, fatigue load limit C_u;
//! - [`equivalent`]: the equivalent dynamic load P = X F_r + Y F_a (ISO 281 X, Y, e);
//! - [`modified`]: ν1, κ, a_ISO, e_C (ISO 281 Annex A) and the reliability factor a1;
//! - [`reference`]: the reference rating life from the internal load distribution (ISO/TS
//!   16281 / Lundberg–Palmgren): per-contact capacities Q_c, ring equivalent loads and the
//!   10/9 (point) or 9/8 (line) ring combination, laminae for rollers.
//!
//! The API is plugin-neutral: a bearing plugin hands per-contact loads (and, for rollers, per
//! lamina) and its type's geometry numbers, and gets lives back. ISO 281 formulas are in the
//! standard's units (N, mm, rpm, mm²/s) inside; the public functions say their units.

pub mod equivalent;
pub mod modified;
pub mod rating;
pub mod reference;

use serde::Serialize;

/// The contact of a rolling element with its raceways.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactKind {
    /// Ball on a groove (elliptical contact).
    Point,
    /// Roller on a raceway (line contact, possibly sliced into laminae).
    Line,
}

impl ContactKind {
    /// ISO 281 load–life exponent p of L10 = (C/P)^p: 3 for balls, 10/3 for rollers.
    pub fn life_exponent(self) -> f64 {
        match self {
            ContactKind::Point => 3.0,
            ContactKind::Line => 10.0 / 3.0,
        }
    }

    /// Ring life exponent of L_ring = (Q_c/Q_e)^c: 3 (point) or 4 (line), ISO/TS 16281.
    pub fn ring_exponent(self) -> f64 {
        match self {
            ContactKind::Point => 3.0,
            ContactKind::Line => 4.0,
        }
    }

    /// Weibull slope e of the ring combination L = (L_i^−e + L_o^−e)^(−1/e): 10/9 or 9/8.
    pub fn weibull_slope(self) -> f64 {
        match self {
            ContactKind::Point => 10.0 / 9.0,
            ContactKind::Line => 9.0 / 8.0,
        }
    }

    /// Exponent of the equivalent load of the ring that rotates relative to the load (the cubic
    /// mean for points, 4 for line laminae).
    pub fn rotating_mean_exponent(self) -> f64 {
        self.ring_exponent()
    }

    /// Exponent of the equivalent load of the ring stationary relative to the load
    /// (ring exponent × Weibull slope: 10/3 for points, 4.5 for lines).
    pub fn stationary_mean_exponent(self) -> f64 {
        self.ring_exponent() * self.weibull_slope()
    }
}

/// Errors of the life formulas (a value outside the range the standard covers).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LifeError {
    /// A value outside the formula's range; the message names it.
    #[error("{0}")]
    OutOfRange(String),
}

/// Basic rating life L10 = (C/P)^p in millions of revolutions; infinite for P = 0.
pub fn basic_rating_life_mrev(kind: ContactKind, c: f64, p: f64) -> f64 {
    if p <= 0.0 { f64::INFINITY } else { (c / p).powf(kind.life_exponent()) }
}

/// A life in millions of revolutions as hours at `speed_rpm` (infinite at zero speed).
pub fn life_hours(life_mrev: f64, speed_rpm: f64) -> f64 {
    if speed_rpm.abs() <= 0.0 { f64::INFINITY } else { life_mrev * 1e6 / (60.0 * speed_rpm.abs()) }
}

/// Linear interpolation in a table (x ascending), clamped to the end rows.
pub(crate) fn interpolate(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    debug_assert_eq!(xs.len(), ys.len());
    if x <= xs[0] {
        return ys[0];
    }
    for k in 1..xs.len() {
        if x <= xs[k] {
            let t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
            return ys[k - 1] + t * (ys[k] - ys[k - 1]);
        }
    }
    ys[ys.len() - 1]
}

#[cfg(test)]
pub(crate) fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_are_the_standards() {
        assert_eq!(ContactKind::Point.life_exponent(), 3.0);
        assert!((ContactKind::Line.life_exponent() - 10.0 / 3.0).abs() < 1e-15);
        assert!((ContactKind::Point.stationary_mean_exponent() - 10.0 / 3.0).abs() < 1e-15);
        assert!((ContactKind::Line.stationary_mean_exponent() - 4.5).abs() < 1e-15);
    }

    #[test]
    fn table2_basic_life_in_hours() {
        // notes-2 §3.8: C = 36 502 N, P = 1547.6 N → 13 121 Mrev = 40 498 h at 5400 rpm
        let l = basic_rating_life_mrev(ContactKind::Point, 36_502.0, 1547.6);
        assert!(rel(l, 13_121.0) < 5e-4, "{l}");
        assert!(rel(life_hours(l, 5400.0), 40_498.0) < 5e-4);
        assert_eq!(basic_rating_life_mrev(ContactKind::Point, 1.0, 0.0), f64::INFINITY);
    }
}
