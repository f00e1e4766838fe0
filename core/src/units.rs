//! Physical quantities with explicit units, as scene files write them.
//!
//! Internally raceway works in SI (m, kg, s, N, rad). A scene file writes every dimensional
//! value as a string with a unit — `"12.3 mm"`, `"5400 rpm"`, `"1180 N"`, `"0.033 Pa s"`,
//! `"1.08e10 N/m^1.5"` — and a bare number where a unit belongs is an error (DESIGN.md idea 6).
//!
//! A unit expression is a product of unit symbols separated by spaces or `*`, optionally with
//! one `/` after which every factor is in the denominator (`"N s/m"` is N·s/m). A factor may
//! carry a power: `m^2`, `m^-1`, `m^1.5`, `m^(10/9)`. SI prefixes (n, u or µ, m, c, k, M, G)
//! apply to m, g, s, N, Pa, Hz, rad, J and W. Angle is kept as its own dimension so that an
//! angular speed (`rpm`, `rad/s`) is never confused with a frequency (`Hz`).

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::marker::PhantomData;

/// Exponents of the base dimensions (mass, length, time, angle), in units of 1/18 so that the
/// Hertz (3/2) and Palmgren (10/9) exponents are exact.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Dimension {
    /// kilogram exponent ×18
    pub mass: i32,
    /// metre exponent ×18
    pub length: i32,
    /// second exponent ×18
    pub time: i32,
    /// radian exponent ×18
    pub angle: i32,
}

const D: i32 = 18;

impl Dimension {
    /// Build from integer exponents of kg, m, s, rad.
    pub const fn new(mass: i32, length: i32, time: i32, angle: i32) -> Self {
        Dimension { mass: mass * D, length: length * D, time: time * D, angle: angle * D }
    }
    /// Build from exponents given in eighteenths (for fractional powers).
    pub const fn eighteenths(mass: i32, length: i32, time: i32, angle: i32) -> Self {
        Dimension { mass, length, time, angle }
    }
    const NONE: Dimension = Dimension::new(0, 0, 0, 0);

    fn mul(self, o: Dimension) -> Dimension {
        Dimension::eighteenths(
            self.mass + o.mass,
            self.length + o.length,
            self.time + o.time,
            self.angle + o.angle,
        )
    }
    fn pow(self, p18: i32) -> Dimension {
        // p18 is the power ×18; exponents stay ×18.
        let f = |e: i32| e * p18 / D;
        Dimension::eighteenths(f(self.mass), f(self.length), f(self.time), f(self.angle))
    }
    fn pow_exact(self, p18: i32) -> bool {
        [self.mass, self.length, self.time, self.angle].iter().all(|e| (e * p18) % D == 0)
    }
}

impl fmt::Display for Dimension {
    /// Prints the dimension in SI base units, e.g. `kg m^-1 s^-2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        for (sym, e) in [("kg", self.mass), ("m", self.length), ("s", self.time), ("rad", self.angle)] {
            if e == 0 {
                continue;
            }
            if e == D {
                parts.push(sym.to_string());
            } else if e % D == 0 {
                parts.push(format!("{sym}^{}", e / D));
            } else {
                let g = gcd(e.abs(), D);
                parts.push(format!("{sym}^({}/{})", e / g, D / g));
            }
        }
        if parts.is_empty() { write!(f, "1") } else { write!(f, "{}", parts.join(" ")) }
    }
}

fn gcd(a: i32, b: i32) -> i32 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// Error from parsing a quantity string.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitError(pub String);

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for UnitError {}

fn base_unit(sym: &str) -> Option<(f64, Dimension)> {
    use std::f64::consts::PI;
    let u = match sym {
        "m" => (1.0, Dimension::new(0, 1, 0, 0)),
        "g" => (1e-3, Dimension::new(1, 0, 0, 0)),
        "s" => (1.0, Dimension::new(0, 0, 1, 0)),
        "N" => (1.0, Dimension::new(1, 1, -2, 0)),
        "Pa" => (1.0, Dimension::new(1, -1, -2, 0)),
        "Hz" => (1.0, Dimension::new(0, 0, -1, 0)),
        "rad" => (1.0, Dimension::new(0, 0, 0, 1)),
        "J" => (1.0, Dimension::new(1, 2, -2, 0)),
        "W" => (1.0, Dimension::new(1, 2, -3, 0)),
        _ => return None,
    };
    let _ = PI;
    Some(u)
}

fn special_unit(sym: &str) -> Option<(f64, Dimension)> {
    use std::f64::consts::PI;
    let u = match sym {
        "min" => (60.0, Dimension::new(0, 0, 1, 0)),
        "h" => (3600.0, Dimension::new(0, 0, 1, 0)),
        "deg" | "°" => (PI / 180.0, Dimension::new(0, 0, 0, 1)),
        "rev" => (2.0 * PI, Dimension::new(0, 0, 0, 1)),
        "rpm" => (2.0 * PI / 60.0, Dimension::new(0, 0, -1, 1)),
        "bar" => (1e5, Dimension::new(1, -1, -2, 0)),
        "in" => (0.0254, Dimension::new(0, 1, 0, 0)),
        _ => return None,
    };
    Some(u)
}

fn lookup_symbol(sym: &str) -> Option<(f64, Dimension)> {
    if let Some(u) = special_unit(sym).or_else(|| base_unit(sym)) {
        return Some(u);
    }
    const PREFIXES: [(&str, f64); 8] = [
        ("n", 1e-9),
        ("u", 1e-6),
        ("µ", 1e-6),
        ("μ", 1e-6),
        ("m", 1e-3),
        ("c", 1e-2),
        ("k", 1e3),
        ("M", 1e6),
    ];
    for (p, f) in PREFIXES.iter().chain(std::iter::once(&("G", 1e9))) {
        if let Some(rest) = sym.strip_prefix(p)
            && let Some((g, d)) = base_unit(rest)
        {
            return Some((f * g, d));
        }
    }
    None
}

/// Parse a power such as `2`, `-1`, `1.5` or `(10/9)` into eighteenths.
fn parse_power(s: &str) -> Result<i32, UnitError> {
    let bad = || UnitError(format!("cannot read the power `{s}`: write e.g. ^2, ^-1, ^1.5 or ^(10/9)"));
    let inner = s.trim().trim_start_matches('(').trim_end_matches(')');
    let value = if let Some((a, b)) = inner.split_once('/') {
        let a: f64 = a.trim().parse().map_err(|_| bad())?;
        let b: f64 = b.trim().parse().map_err(|_| bad())?;
        a / b
    } else {
        inner.parse::<f64>().map_err(|_| bad())?
    };
    if !value.is_finite() || value.abs() > 12.0 {
        return Err(UnitError(format!(
            "the power `{s}` is out of range: powers of units lie between -12 and 12"
        )));
    }
    let p18 = (value * D as f64).round();
    if (p18 - value * D as f64).abs() > 1e-9 {
        return Err(bad());
    }
    Ok(p18 as i32)
}

/// Parse a unit expression into (factor to SI, dimension).
pub fn parse_unit(expr: &str) -> Result<(f64, Dimension), UnitError> {
    let expr = expr.trim();
    // Split at the first `/` outside parentheses (a power may be written `^(10/9)`).
    let mut depth = 0i32;
    let slashes: Vec<usize> = expr
        .char_indices()
        .filter_map(|(i, c)| {
            match c {
                '(' => depth += 1,
                ')' => depth -= 1,
                '/' if depth == 0 => return Some(i),
                _ => {}
            }
            None
        })
        .collect();
    let (num, den) = match slashes.first() {
        Some(&i) => (&expr[..i], Some(&expr[i + 1..])),
        None => (expr, None),
    };
    if slashes.len() > 1 {
        return Err(UnitError(format!(
            "unit `{expr}` has more than one `/`: write every denominator factor after a single `/`, e.g. \"N s/m\" or \"kg/m^3\""
        )));
    }
    let mut factor = 1.0;
    let mut dim = Dimension::NONE;
    for (part, sign) in [(num, 1), (den.unwrap_or(""), -1)] {
        for token in part.split([' ', '*', '·']).filter(|t| !t.is_empty()) {
            if sign == 1 && token == "1" {
                continue; // "1/s"
            }
            let (sym, p18) = match token.split_once('^') {
                Some((s, p)) => (s, parse_power(p)?),
                None => (token, D),
            };
            let (f, d) = lookup_symbol(sym).ok_or_else(|| {
                UnitError(format!(
                    "unknown unit `{sym}` in `{expr}`: known units are m, g, s, N, Pa, Hz, rad, J, W with prefixes n u µ m c k M G, and min, h, deg, rev, rpm, bar, in"
                ))
            })?;
            if !d.pow_exact(p18) {
                return Err(UnitError(format!(
                    "the power of `{token}` gives a dimension raceway cannot represent"
                )));
            }
            let p18 = p18 * sign;
            factor *= f.powf(p18 as f64 / D as f64);
            dim = dim.mul(d.pow(p18));
        }
    }
    Ok((factor, dim))
}

/// Split "12.3 mm" into (12.3, "mm"). The unit may follow the number with or without a space.
fn split_number(s: &str) -> Result<(f64, &str), UnitError> {
    let s = s.trim();
    let bytes = s.as_bytes();
    let mut end = 0;
    while end < bytes.len() {
        let c = bytes[end] as char;
        let is_exp = (c == 'e' || c == 'E')
            && end > 0
            && bytes
                .get(end + 1)
                .map(|&n| (n as char).is_ascii_digit() || n == b'-' || n == b'+')
                .unwrap_or(false);
        if c.is_ascii_digit()
            || c == '.'
            || is_exp
            || ((c == '-' || c == '+') && (end == 0 || matches!(bytes[end - 1], b'e' | b'E')))
        {
            end += 1;
        } else {
            break;
        }
    }
    let (n, u) = s.split_at(end);
    let value: f64 = n.parse().map_err(|_| {
        UnitError(format!(
            "cannot read a number at the start of \"{s}\": write a value and a unit, e.g. \"12.3 mm\""
        ))
    })?;
    Ok((value, u.trim()))
}

/// Parse a quantity string and return its SI value and dimension.
pub fn parse_quantity(s: &str) -> Result<(f64, Dimension), UnitError> {
    let (value, unit) = split_number(s)?;
    if unit.is_empty() {
        return Ok((value, Dimension::NONE));
    }
    let (f, d) = parse_unit(unit)
        .map_err(|e| UnitError(e.0.replace(&format!("in `{unit}`"), &format!("in \"{}\"", s.trim()))))?;
    Ok((value * f, d))
}

/// A kind of physical quantity: its dimension, a name for messages and an example.
pub trait Kind: Copy + Clone + fmt::Debug + Send + Sync + 'static {
    /// Dimension every accepted unit must have.
    const DIM: Dimension;
    /// Name used in messages: "a length".
    const NAME: &'static str;
    /// Example written in messages: "12.3 mm".
    const EXAMPLE: &'static str;
    /// SI unit written when the quantity is serialised.
    const SI_UNIT: &'static str;
}

/// A value of kind `K` stored in SI.
#[derive(Clone, Copy, PartialEq, PartialOrd)]
pub struct Quantity<K: Kind> {
    si: f64,
    _kind: PhantomData<K>,
}

impl<K: Kind> Quantity<K> {
    /// A quantity from its SI value.
    pub const fn si(value: f64) -> Self {
        Quantity { si: value, _kind: PhantomData }
    }
    /// The SI value.
    pub const fn value(self) -> f64 {
        self.si
    }
    /// Parse a string such as "12.3 mm", checking the dimension.
    pub fn parse(s: &str) -> Result<Self, UnitError> {
        let (v, d) = parse_quantity(s)?;
        if d != K::DIM {
            let found =
                if d == Dimension::NONE { "no unit".to_string() } else { format!("a quantity in {d}") };
            return Err(UnitError(format!(
                "expected {} (e.g. \"{}\"), found {found} in \"{s}\"",
                K::NAME,
                K::EXAMPLE
            )));
        }
        if !v.is_finite() {
            return Err(UnitError(format!("\"{s}\" is not a finite number")));
        }
        Ok(Self::si(v))
    }
}

impl<K: Kind> fmt::Debug for Quantity<K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.si, K::SI_UNIT)
    }
}
impl<K: Kind> fmt::Display for Quantity<K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.si, K::SI_UNIT)
    }
}

impl<K: Kind> Serialize for Quantity<K> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&format!("{} {}", self.si, K::SI_UNIT))
    }
}

struct QuantityVisitor<K>(PhantomData<K>);

impl<K: Kind> serde::de::Visitor<'_> for QuantityVisitor<K> {
    type Value = Quantity<K>;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} as a string with a unit, e.g. \"{}\"", K::NAME, K::EXAMPLE)
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Self::Value, E> {
        Quantity::parse(v).map_err(|e| E::custom(e.0))
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Self::Value, E> {
        Err(bare_number::<K, E>(&v.to_string()))
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Self::Value, E> {
        Err(bare_number::<K, E>(&v.to_string()))
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Self::Value, E> {
        Err(bare_number::<K, E>(&v.to_string()))
    }
}

fn bare_number<K: Kind, E: serde::de::Error>(v: &str) -> E {
    E::custom(format!(
        "bare number {v} where {} is expected: write it with a unit as a string, e.g. \"{}\"",
        K::NAME,
        K::EXAMPLE
    ))
}

impl<'de, K: Kind> Deserialize<'de> for Quantity<K> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(QuantityVisitor(PhantomData))
    }
}

macro_rules! kinds {
    ($($(#[$doc:meta])* $kind:ident, $alias:ident, $dim:expr, $name:literal, $ex:literal, $si:literal;)*) => {
        /// Marker types for the kinds of quantity scenes use.
        pub mod kind {
            use super::*;
            $(
                $(#[$doc])*
                #[derive(Clone, Copy, Debug, PartialEq)]
                pub struct $kind;
                impl Kind for $kind {
                    const DIM: Dimension = $dim;
                    const NAME: &'static str = $name;
                    const EXAMPLE: &'static str = $ex;
                    const SI_UNIT: &'static str = $si;
                }
            )*
        }
        $(
            $(#[$doc])*
            pub type $alias = Quantity<kind::$kind>;
        )*
    };
}

kinds! {
    /// Length (m).
    LengthKind, Length, Dimension::new(0, 1, 0, 0), "a length", "12.3 mm", "m";
    /// Mass (kg).
    MassKind, Mass, Dimension::new(1, 0, 0, 0), "a mass", "2.5 kg", "kg";
    /// Time (s).
    TimeKind, Time, Dimension::new(0, 0, 1, 0), "a time", "0.5 s", "s";
    /// Frequency (Hz = 1/s).
    FrequencyKind, Frequency, Dimension::new(0, 0, -1, 0), "a frequency", "10 kHz", "Hz";
    /// Plane angle (rad).
    AngleKind, Angle, Dimension::new(0, 0, 0, 1), "an angle", "25 deg", "rad";
    /// Angular speed (rad/s).
    AngularVelocityKind, AngularVelocity, Dimension::new(0, 0, -1, 1), "an angular speed", "5400 rpm", "rad/s";
    /// Angular acceleration (rad/s²).
    AngularAccelerationKind, AngularAcceleration, Dimension::new(0, 0, -2, 1), "an angular acceleration", "100 rad/s^2", "rad/s^2";
    /// Linear speed (m/s).
    VelocityKind, Velocity, Dimension::new(0, 1, -1, 0), "a speed", "1.5 m/s", "m/s";
    /// Linear acceleration (m/s²).
    AccelerationKind, Acceleration, Dimension::new(0, 1, -2, 0), "an acceleration", "9.81 m/s^2", "m/s^2";
    /// Force (N).
    ForceKind, Force, Dimension::new(1, 1, -2, 0), "a force", "1180 N", "N";
    /// Moment or torque (N m).
    TorqueKind, Torque, Dimension::new(1, 2, -2, 0), "a moment", "2 N m", "N m";
    /// Translational stiffness (N/m).
    StiffnessKind, Stiffness, Dimension::new(1, 0, -2, 0), "a stiffness", "2e8 N/m", "N/m";
    /// Rotational stiffness (N m/rad).
    AngularStiffnessKind, AngularStiffness, Dimension::new(1, 2, -2, -1), "a rotational stiffness", "1e5 N m/rad", "N m/rad";
    /// Translational damping (N s/m).
    DampingKind, Damping, Dimension::new(1, 0, -1, 0), "a damping coefficient", "200 N s/m", "N s/m";
    /// Rotational damping (N m s/rad).
    AngularDampingKind, AngularDamping, Dimension::new(1, 2, -1, -1), "a rotational damping coefficient", "0.1 N m s/rad", "N m s/rad";
    /// Pressure or elastic modulus (Pa).
    PressureKind, Pressure, Dimension::new(1, -1, -2, 0), "a pressure or modulus", "208 GPa", "Pa";
    /// Dynamic viscosity (Pa s).
    ViscosityKind, Viscosity, Dimension::new(1, -1, -1, 0), "a dynamic viscosity", "0.033 Pa s", "Pa s";
    /// Density (kg/m³).
    DensityKind, Density, Dimension::new(1, -3, 0, 0), "a density", "7800 kg/m^3", "kg/m^3";
    /// Moment of inertia (kg m²).
    InertiaKind, Inertia, Dimension::new(1, 2, 0, 0), "a moment of inertia", "3.1e-4 kg m^2", "kg m^2";
    /// Pressure–viscosity coefficient α_p of the Barus law η = η0 e^(α_p p) (1/Pa).
    PressureViscosityKind, PressureViscosity, Dimension::new(-1, 1, 2, 0), "a pressure-viscosity coefficient", "1.28e-8 1/Pa", "1/Pa";
    /// Mass times eccentricity (kg m), for unbalance.
    MassLengthKind, MassLength, Dimension::new(1, 1, 0, 0), "a mass times a length", "25 g mm", "kg m";
}

/// Relative tolerance or other pure number that scenes may write bare.
pub type Ratio = f64;

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1e-300)
    }

    #[test]
    fn parses_common_units() {
        assert!(close(Length::parse("12.3 mm").unwrap().value(), 0.0123));
        assert!(close(Length::parse("5µm").unwrap().value(), 5e-6));
        assert!(close(AngularVelocity::parse("5400 rpm").unwrap().value(), 5400.0 * 2.0 * PI / 60.0));
        assert!(close(Force::parse("1180 N").unwrap().value(), 1180.0));
        assert!(close(Pressure::parse("208 GPa").unwrap().value(), 208e9));
        assert!(close(Viscosity::parse("0.033 Pa s").unwrap().value(), 0.033));
        assert!(close(Angle::parse("25 deg").unwrap().value(), 25.0 * PI / 180.0));
        assert!(close(Damping::parse("200 N s/m").unwrap().value(), 200.0));
        assert!(close(Density::parse("7800 kg/m^3").unwrap().value(), 7800.0));
        assert!(close(Inertia::parse("3 g mm^2").unwrap().value(), 3e-9));
        assert!(close(Acceleration::parse("-9.81 m/s^2").unwrap().value(), -9.81));
        assert!(close(Time::parse("1e-3 s").unwrap().value(), 1e-3));
        assert!(close(Frequency::parse("2 kHz").unwrap().value(), 2000.0));
        assert!(close(MassLength::parse("25 g mm").unwrap().value(), 25e-6));
    }

    #[test]
    fn fractional_powers() {
        let (f, d) = parse_unit("N/m^1.5").unwrap();
        assert!(close(f, 1.0));
        assert_eq!(d, Dimension::eighteenths(18, 18 - 27, -36, 0));
        let (f, d) = parse_unit("N/mm^(10/9)").unwrap();
        assert!(close(f, 1e-3f64.powf(-10.0 / 9.0)));
        assert_eq!(d.length, 18 - 20);
    }

    #[test]
    fn rejects_wrong_dimension_and_bare_numbers() {
        let e = Length::parse("5 N").unwrap_err().0;
        assert!(e.contains("expected a length"), "{e}");
        let e = Length::parse("5").unwrap_err().0;
        assert!(e.contains("no unit"), "{e}");
        let e = AngularVelocity::parse("90 Hz").unwrap_err().0;
        assert!(e.contains("angular speed"), "{e}");
        let e = Length::parse("5 furlong").unwrap_err().0;
        assert!(e.contains("unknown unit `furlong`"), "{e}");
        let e = Length::parse("5 pound").unwrap_err().0;
        assert!(e.contains("unknown unit `pound` in \"5 pound\""), "{e}");
        let e = Mass::parse("1 kg^1e300").unwrap_err().0;
        assert!(e.contains("out of range"), "{e}");
        let e = Mass::parse("1 kg^(1/0)").unwrap_err().0;
        assert!(e.contains("out of range"), "{e}");
        let e = Length::parse("mm").unwrap_err().0;
        assert!(e.contains("cannot read a number"), "{e}");
    }

    #[test]
    fn dimension_display() {
        assert_eq!(Dimension::new(1, -1, -2, 0).to_string(), "kg m^-1 s^-2");
        assert_eq!(parse_unit("N/m^1.5").unwrap().1.to_string(), "kg m^(-1/2) s^-2");
    }
}
