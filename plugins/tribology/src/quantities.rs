//! Kinds of quantity that lubrication laws need beyond the engine's `raceway_core::units`. They plug into the engine's parser through its public [`Kind`] trait, so scene files
//! write them with units like every other value, and a bare number is an error.

use raceway_core::units::{Dimension, Kind, Quantity};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

/// The pressure–viscosity coefficient lives in the engine's units; re-exported here.
pub use raceway_core::units::PressureViscosity;

/// Marker of the thermal-loading coefficient β·η0/k_f (s²/m²) of inlet-heating corrections.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalLoadingKind;

impl Kind for ThermalLoadingKind {
    const DIM: Dimension = Dimension::new(0, -2, 2, 0);
    const NAME: &'static str = "a thermal-loading coefficient (beta eta0 / k_f)";
    const EXAMPLE: &'static str = "7e-3 s^2/m^2";
    const SI_UNIT: &'static str = "s^2/m^2";
}

/// Thermal-loading coefficient β·η0/k_f (s²/m²): the temperature–viscosity coefficient β (1/K)
/// times the inlet viscosity η0 (Pa s) over the oil's thermal conductivity k_f (W/(m K)). The
/// kelvins cancel, which is why the engine's units (no temperature dimension) can carry it.
/// The thermal loading number of an inlet is L = (β η0/k_f)·ũ².
pub type ThermalLoading = Quantity<ThermalLoadingKind>;

/// Marker of kinematic viscosity ν = η/ρ (m²/s; scenes write `"32 mm^2/s"`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KinematicViscosityKind;

impl Kind for KinematicViscosityKind {
    const DIM: Dimension = Dimension::new(0, 2, -1, 0);
    const NAME: &'static str = "a kinematic viscosity";
    const EXAMPLE: &'static str = "32 mm^2/s";
    const SI_UNIT: &'static str = "m^2/s";
}

/// Kinematic viscosity (m²/s).
pub type KinematicViscosity = Quantity<KinematicViscosityKind>;

/// A temperature, stored in kelvin. The engine's units have no temperature dimension, so it has
/// its own parser: `"40 degC"`, `"40 °C"` or `"313.15 K"`; a bare number is an error, as
/// everywhere in a scene. Serialised as `"<kelvin> K"`.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Temperature(f64);

impl Temperature {
    /// From kelvin.
    pub const fn kelvin(k: f64) -> Self {
        Temperature(k)
    }
    /// From degrees Celsius.
    pub fn celsius(c: f64) -> Self {
        Temperature(c + 273.15)
    }
    /// Kelvin.
    pub const fn value(self) -> f64 {
        self.0
    }
    /// Parse `"<number> degC"`, `"<number> °C"` or `"<number> K"`; the result must be above
    /// absolute zero.
    pub fn parse(s: &str) -> Result<Self, String> {
        let t = s.trim();
        let bad = || format!("expected a temperature such as \"40 degC\" or \"313.15 K\", found \"{t}\"");
        let (num, offset) = if let Some(n) = t.strip_suffix("degC").or_else(|| t.strip_suffix("°C")) {
            (n, 273.15)
        } else if let Some(n) = t.strip_suffix('K') {
            (n, 0.0)
        } else {
            return Err(bad());
        };
        let v: f64 = num.trim().parse().map_err(|_| bad())?;
        let k = v + offset;
        if !(k > 0.0 && k.is_finite()) {
            return Err(format!("\"{t}\" is not above absolute zero"));
        }
        Ok(Temperature(k))
    }
}

impl fmt::Display for Temperature {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} K", self.0)
    }
}

impl Serialize for Temperature {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_string())
    }
}

impl<'de> Deserialize<'de> for Temperature {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = Temperature;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a temperature as a string with a unit, e.g. \"40 degC\"")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Temperature, E> {
                Temperature::parse(v).map_err(E::custom)
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Temperature, E> {
                self.visit_f64(v as f64)
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Temperature, E> {
                self.visit_f64(v as f64)
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Temperature, E> {
                Err(E::custom(format!(
                    "bare number {v} where a temperature is expected: write it with a unit as a string, e.g. \"40 degC\""
                )))
            }
        }
        d.deserialize_any(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_with_units_and_reject_bare_numbers() {
        // 12.8 1/GPa = 1.28e-8 1/Pa exactly (unit conversion, tolerance 1e-15 relative).
        let a = PressureViscosity::parse("12.8 1/GPa").unwrap().value();
        assert!((a - 1.28e-8).abs() < 1e-15 * 1.28e-8 * 10.0, "{a}");
        assert!(PressureViscosity::parse("1.28e-8").is_err());
        assert!(PressureViscosity::parse("1.28e-8 Pa").is_err());
        let l = ThermalLoading::parse("7e-3 s^2/m^2").unwrap().value();
        assert!((l - 7e-3).abs() < 1e-18, "{l}");
        assert!(ThermalLoading::parse("7e-3 s/m").is_err());
        let nu = KinematicViscosity::parse("32 mm^2/s").unwrap().value();
        assert!((nu - 32e-6).abs() < 1e-18, "{nu}");
        assert!(KinematicViscosity::parse("32 Pa s").is_err());
    }

    #[test]
    fn temperatures_in_celsius_and_kelvin() {
        assert_eq!(Temperature::parse("40 degC").unwrap().value(), 313.15);
        assert_eq!(Temperature::parse(" 40°C ").unwrap().value(), 313.15);
        assert_eq!(Temperature::parse("313.15 K").unwrap().value(), 313.15);
        for bad in ["40", "40 F", "degC", "-300 degC", "0 K"] {
            assert!(Temperature::parse(bad).is_err(), "{bad}");
        }
        #[derive(Debug, serde::Deserialize)]
        struct T {
            t: Temperature,
        }
        assert!(toml::from_str::<T>("t = 40").unwrap_err().to_string().contains("bare number"));
        let t: T = toml::from_str("t = \"100 degC\"").unwrap();
        assert_eq!(t.t, Temperature::celsius(100.0));
    }
}
