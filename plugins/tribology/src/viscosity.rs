//! Viscosity against temperature: Walther's equation in the form of ASTM D341
//! (physics-notes-2 §6.3 and its choice 16),
//!
//!   log10 log10(ν + 0.7) = A − B·log10 T,  ν in mm²/s, T in K,
//!
//! fitted through two measured points (the usual ν40 and ν100 of a data sheet, or any two
//! temperatures). The 0.7 constant is the notes' pick (ROSS `walther_viscosity`; Dessia uses 0.6).
//! ASTM D341 adds correction terms below 2 mm²/s, so this form is refused there (points and
//! results): [`Walther::kinematic`] returns an error rather than a number outside its range.
//! Extrapolation beyond the two points is allowed (the law is written for it), but the further
//! the operating temperature lies outside them the less it is worth.

use std::fmt;

/// The constant of ASTM D341's log10 log10(ν + c) (mm²/s).
pub const WALTHER_CONSTANT: f64 = 0.7;

/// The lowest kinematic viscosity the 0.7-constant form is used for (mm²/s, ASTM D341).
pub const WALTHER_MIN_MM2_S: f64 = 2.0;

/// A Walther (ASTM D341) viscosity–temperature line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Walther {
    /// A (log10 log10 of mm²/s at log10 T = 0).
    pub a: f64,
    /// B, the slope against log10 T (positive: viscosity falls as the oil warms).
    pub b: f64,
}

/// Why two points do not make a Walther line, or a temperature lies outside it.
#[derive(Clone, Debug, PartialEq)]
pub enum WaltherError {
    /// A temperature at or below absolute zero (K), or not finite.
    Temperature(f64),
    /// A viscosity below the law's range (mm²/s) (the index of the point, or None for a result).
    BelowRange(Option<usize>, f64),
    /// Two points at the same temperature.
    SameTemperature,
    /// The viscosity does not fall as the temperature rises (B ≤ 0).
    NotFalling,
}

impl fmt::Display for WaltherError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WaltherError::Temperature(t) => write!(f, "temperature {t} K is not above absolute zero"),
            WaltherError::BelowRange(Some(i), nu) => write!(
                f,
                "point {i}: {nu} mm^2/s is below the {WALTHER_MIN_MM2_S} mm^2/s of ASTM D341's 0.7-constant form"
            ),
            WaltherError::BelowRange(None, nu) => write!(
                f,
                "the viscosity there, {nu:.3} mm^2/s, is below the {WALTHER_MIN_MM2_S} mm^2/s of ASTM D341's 0.7-constant form"
            ),
            WaltherError::SameTemperature => write!(f, "the two points are at the same temperature"),
            WaltherError::NotFalling => {
                write!(f, "the viscosity must fall as the temperature rises (check the two points)")
            }
        }
    }
}

impl std::error::Error for WaltherError {}

fn check_temperature(t: f64) -> Result<(), WaltherError> {
    if t > 0.0 && t.is_finite() { Ok(()) } else { Err(WaltherError::Temperature(t)) }
}

impl Walther {
    /// The line through (`t1` K, `nu1` mm²/s) and (`t2` K, `nu2` mm²/s).
    pub fn through(t1: f64, nu1: f64, t2: f64, nu2: f64) -> Result<Walther, WaltherError> {
        check_temperature(t1)?;
        check_temperature(t2)?;
        for (i, nu) in [nu1, nu2].into_iter().enumerate() {
            if !(nu >= WALTHER_MIN_MM2_S && nu.is_finite()) {
                return Err(WaltherError::BelowRange(Some(i), nu));
            }
        }
        if t1 == t2 {
            return Err(WaltherError::SameTemperature);
        }
        let y = |nu: f64| (nu + WALTHER_CONSTANT).log10().log10();
        let b = (y(nu1) - y(nu2)) / (t2.log10() - t1.log10());
        if b.is_nan() || b <= 0.0 {
            return Err(WaltherError::NotFalling);
        }
        Ok(Walther { a: y(nu1) + b * t1.log10(), b })
    }

    /// Kinematic viscosity (mm²/s) at `t` K; an error below the law's range.
    pub fn kinematic(&self, t: f64) -> Result<f64, WaltherError> {
        check_temperature(t)?;
        let nu = 10f64.powf(10f64.powf(self.a - self.b * t.log10())) - WALTHER_CONSTANT;
        if nu < WALTHER_MIN_MM2_S { Err(WaltherError::BelowRange(None, nu)) } else { Ok(nu) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: f64 = 273.15;

    #[test]
    fn notes_test_vectors() {
        // physics-notes-2 §6.3 (`notes2_thermal.py`): ISO VG 32, 32 / 5.4 mm²/s at 40 / 100 °C:
        // A = 9.53082, B = 3.74658; ν = 65.42 / 15.19 / 8.53 mm²/s at 25 / 60 / 80 °C
        let w = Walther::through(40.0 + C, 32.0, 100.0 + C, 5.4).unwrap();
        assert!((w.a - 9.53082).abs() < 5e-5 && (w.b - 3.74658).abs() < 5e-5, "{w:?}");
        for (t, nu) in [(25.0, 65.42), (60.0, 15.19), (80.0, 8.53)] {
            let got = w.kinematic(t + C).unwrap();
            assert!((got - nu).abs() < 0.005, "{t} °C: {got}");
        }
        // the two points themselves, to round-off
        assert!((w.kinematic(40.0 + C).unwrap() - 32.0).abs() < 1e-9);
        assert!((w.kinematic(100.0 + C).unwrap() - 5.4).abs() < 1e-9);
        // ROSS docstring oil, 0.039 / 0.0054 Pa s at 40 / 100 °C, 855 kg/m³: A = 9.86585,
        // B = 3.86426; μ(60 °C) = 16.91 mPa s (ROSS states 16.91)
        let nu = |mu: f64| mu / 855.0 * 1e6;
        let w = Walther::through(40.0 + C, nu(0.039), 100.0 + C, nu(0.0054)).unwrap();
        assert!((w.a - 9.86585).abs() < 5e-5 && (w.b - 3.86426).abs() < 5e-5, "{w:?}");
        let mu60 = w.kinematic(60.0 + C).unwrap() * 855e-6 * 1e3;
        assert!((mu60 - 16.91).abs() < 0.005, "{mu60}");
        // the order of the points does not matter
        let v = Walther::through(100.0 + C, nu(0.0054), 40.0 + C, nu(0.039)).unwrap();
        assert!((v.a - w.a).abs() < 1e-12 && (v.b - w.b).abs() < 1e-12);
    }

    #[test]
    fn bad_points_are_refused() {
        assert_eq!(Walther::through(313.15, 32.0, 313.15, 5.4), Err(WaltherError::SameTemperature));
        assert_eq!(Walther::through(313.15, 5.4, 373.15, 32.0), Err(WaltherError::NotFalling));
        assert_eq!(Walther::through(-1.0, 32.0, 373.15, 5.4), Err(WaltherError::Temperature(-1.0)));
        assert_eq!(Walther::through(313.15, 32.0, 373.15, 1.5), Err(WaltherError::BelowRange(Some(1), 1.5)));
        let w = Walther::through(313.15, 32.0, 373.15, 5.4).unwrap();
        assert!(matches!(w.kinematic(200.0 + C), Err(WaltherError::BelowRange(None, _))));
    }
}
