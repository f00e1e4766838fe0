//! The lubricant as a scene writes it, shared by every rolling-element plugin (the ball
//! bearing's and the roller bearing's `lubricant` table). Defaults: the paper's Table-2 oil
//! (physics-notes §8).
//!
//! The operating viscosity is either written directly (`viscosity`, the dynamic viscosity at
//! the operating temperature) or comes from two measured points and the operating temperature
//! through Walther's equation (ASTM D341, [`crate::viscosity`]; physics-notes-2 §6.3 and its
//! choice 16):
//!
//! ```toml
//! lubricant = { viscosity_points = [{ temperature = "40 degC", kinematic_viscosity = "32 mm^2/s" },
//!                                   { temperature = "100 degC", kinematic_viscosity = "5.4 mm^2/s" }],
//!               temperature = "60 degC", pressure_viscosity = "1.28e-8 1/Pa", density = "855 kg/m^3" }
//! ```
//!
//! A point may give the dynamic `viscosity` instead of the kinematic one. Choices: the density
//! is the scene's one value at every temperature (dynamic and kinematic viscosities are
//! converted with it; oil density falls by about 0.07 % per kelvin, which this leaves out); the
//! pressure–viscosity coefficient is not changed with temperature (the notes give no law).
//! The table resolves when it is read, so every reader (life's κ, the friction, the films and
//! traction of the dynamic model, the roller bearing) sees the operating viscosity in
//! [`LubricantSpec::viscosity`].

use crate::quantities::{KinematicViscosity, Temperature};
use crate::viscosity::Walther;
use raceway_core::units::{Density, PressureViscosity, Viscosity};
use serde::{Deserialize, Serialize};

/// The lubricant (physics-notes §8 defaults: the paper's Table-2 oil).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(try_from = "LubricantTable", into = "LubricantTable")]
pub struct LubricantSpec {
    /// Dynamic viscosity η0 at ambient pressure and the operating temperature (given, or from
    /// [`Self::temperature_law`]).
    pub viscosity: Viscosity,
    /// Pressure–viscosity coefficient α_p.
    pub pressure_viscosity: PressureViscosity,
    /// Density.
    pub density: Density,
    /// Where the viscosity came from when the scene gave two points and a temperature.
    pub temperature_law: Option<ViscosityTemperature>,
}

/// The two points, the operating temperature and the Walther line through them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscosityTemperature {
    /// The scene's points: (temperature, kinematic viscosity in m²/s).
    pub points: [(Temperature, f64); 2],
    /// Operating temperature.
    pub temperature: Temperature,
    /// The fit.
    pub walther: Walther,
}

/// One measured viscosity of the oil.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViscosityPoint {
    /// Where it was measured.
    pub temperature: Temperature,
    /// Kinematic viscosity there (give this or `viscosity`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinematic_viscosity: Option<KinematicViscosity>,
    /// Dynamic viscosity there (converted with the table's density).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity: Option<Viscosity>,
}

/// The `lubricant` table as written.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LubricantTable {
    /// Dynamic viscosity at the operating temperature.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity: Option<Viscosity>,
    /// Two measured viscosities (Walther, ASTM D341), with `temperature`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity_points: Option<Vec<ViscosityPoint>>,
    /// Operating temperature, with `viscosity_points`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub temperature: Option<Temperature>,
    /// Pressure–viscosity coefficient α_p.
    pub pressure_viscosity: PressureViscosity,
    /// Density.
    pub density: Density,
}

impl TryFrom<LubricantTable> for LubricantSpec {
    type Error = String;

    /// Resolve the operating viscosity; the message names the key.
    fn try_from(t: LubricantTable) -> Result<Self, String> {
        let rho = t.density.value();
        let spec = |viscosity, law| LubricantSpec {
            viscosity,
            pressure_viscosity: t.pressure_viscosity,
            density: t.density,
            temperature_law: law,
        };
        match (t.viscosity, &t.viscosity_points, t.temperature) {
            (Some(v), None, None) => Ok(spec(v, None)),
            (Some(_), _, _) => Err("give either `viscosity` (at the operating temperature) or \
                 `viscosity_points` with `temperature`, not both"
                .into()),
            (None, None, None) => {
                Err("missing `viscosity` (or `viscosity_points` with `temperature`)".into())
            }
            (None, None, Some(_)) => {
                Err("`temperature` needs `viscosity_points` (two measured viscosities) to give a viscosity"
                    .into())
            }
            (None, Some(_), None) => Err("`viscosity_points` need the operating `temperature`".into()),
            (None, Some(points), Some(temperature)) => {
                if !(rho > 0.0 && rho.is_finite()) {
                    return Err(format!("`density`: must be positive, found {rho:e} (SI)"));
                }
                if points.len() != 2 {
                    return Err(format!(
                        "`viscosity_points`: give exactly two points (Walther's line), found {}",
                        points.len()
                    ));
                }
                let mut pts = [(temperature, 0.0); 2];
                for (i, p) in points.iter().enumerate() {
                    let nu = match (p.kinematic_viscosity, p.viscosity) {
                        (Some(nu), None) => nu.value(),
                        (None, Some(eta)) => eta.value() / rho,
                        _ => {
                            return Err(format!(
                                "`viscosity_points[{i}]`: give one of `kinematic_viscosity` or `viscosity`"
                            ));
                        }
                    };
                    pts[i] = (p.temperature, nu);
                }
                let walther =
                    Walther::through(pts[0].0.value(), pts[0].1 * 1e6, pts[1].0.value(), pts[1].1 * 1e6)
                        .map_err(|e| format!("`viscosity_points`: {e}"))?;
                let nu = walther
                    .kinematic(temperature.value())
                    .map_err(|e| format!("`temperature` {:.2} degC: {e}", temperature.value() - 273.15))?;
                Ok(spec(
                    Viscosity::si(nu * 1e-6 * rho),
                    Some(ViscosityTemperature { points: pts, temperature, walther }),
                ))
            }
        }
    }
}

impl From<LubricantSpec> for LubricantTable {
    fn from(s: LubricantSpec) -> Self {
        let (viscosity, viscosity_points, temperature) = match s.temperature_law {
            None => (Some(s.viscosity), None, None),
            Some(law) => (
                None,
                Some(
                    law.points
                        .iter()
                        .map(|&(temperature, nu)| ViscosityPoint {
                            temperature,
                            kinematic_viscosity: Some(KinematicViscosity::si(nu)),
                            viscosity: None,
                        })
                        .collect(),
                ),
                Some(law.temperature),
            ),
        };
        LubricantTable {
            viscosity,
            viscosity_points,
            temperature,
            pressure_viscosity: s.pressure_viscosity,
            density: s.density,
        }
    }
}

impl Default for LubricantSpec {
    fn default() -> Self {
        LubricantSpec {
            viscosity: Viscosity::si(0.033),
            pressure_viscosity: PressureViscosity::si(1.28e-8),
            density: Density::si(980.0),
            temperature_law: None,
        }
    }
}

impl LubricantSpec {
    /// Kinematic viscosity ν = η0/ρ at the operating temperature (m²/s).
    pub fn kinematic_viscosity(&self) -> f64 {
        self.viscosity.value() / self.density.value()
    }

    /// Range checks: (key relative to the `lubricant` table's parent, message) of the first bad
    /// value. Viscosity and density must be positive, α_p not negative.
    pub fn check(&self) -> Result<(), (&'static str, String)> {
        for (key, v) in
            [("lubricant.viscosity", self.viscosity.value()), ("lubricant.density", self.density.value())]
        {
            if !(v > 0.0 && v.is_finite()) {
                return Err((key, format!("must be positive, found {v:e} (SI)")));
            }
        }
        let pv = self.pressure_viscosity.value();
        if pv.is_nan() || pv < 0.0 {
            return Err(("lubricant.pressure_viscosity", "must not be negative".into()));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TAIL: &str = "pressure_viscosity = \"1.28e-8 1/Pa\"\ndensity = \"855 kg/m^3\"\n";

    fn read(s: &str) -> Result<LubricantSpec, String> {
        toml::from_str::<LubricantSpec>(&format!("{s}{TAIL}")).map_err(|e| e.to_string())
    }

    #[test]
    fn viscosity_from_two_points_and_the_temperature() {
        // notes-2 §6.3: ISO VG 32 (32 / 5.4 mm²/s at 40 / 100 °C) at 60 °C: 15.19 mm²/s
        let l = read(
            "viscosity_points = [{ temperature = \"40 degC\", kinematic_viscosity = \"32 mm^2/s\" }, \
             { temperature = \"100 degC\", kinematic_viscosity = \"5.4 mm^2/s\" }]\n\
             temperature = \"60 degC\"\n",
        )
        .unwrap();
        assert!((l.kinematic_viscosity() * 1e6 - 15.19).abs() < 0.005, "{l:?}");
        assert!((l.viscosity.value() - l.kinematic_viscosity() * 855.0).abs() < 1e-15);
        // ROSS docstring oil in dynamic viscosities, 0.039 / 0.0054 Pa s: 16.91 mPa s at 60 °C
        let l = read(
            "viscosity_points = [{ temperature = \"313.15 K\", viscosity = \"0.039 Pa s\" }, \
             { temperature = \"100 degC\", viscosity = \"5.4 mPa s\" }]\ntemperature = \"60 degC\"\n",
        )
        .unwrap();
        assert!((l.viscosity.value() * 1e3 - 16.91).abs() < 0.005, "{l:?}");
        // round trip through the written form
        let again: LubricantSpec = toml::from_str(&toml::to_string(&l).unwrap()).unwrap();
        assert!((again.viscosity.value() / l.viscosity.value() - 1.0).abs() < 1e-12);
        assert_eq!(again.temperature_law.unwrap().temperature, Temperature::celsius(60.0));
        // the plain form is unchanged
        let l = read("viscosity = \"0.033 Pa s\"\n").unwrap();
        assert_eq!((l.viscosity.value(), l.temperature_law), (0.033, None));
    }

    #[test]
    fn bad_tables_name_their_key() {
        let pts = "viscosity_points = [{ temperature = \"40 degC\", kinematic_viscosity = \"32 mm^2/s\" }, \
                   { temperature = \"100 degC\", kinematic_viscosity = \"5.4 mm^2/s\" }]\n";
        for (table, key) in [
            (pts.to_string(), "`temperature`"),
            ("temperature = \"60 degC\"\n".to_string(), "`viscosity_points`"),
            (format!("{pts}viscosity = \"0.033 Pa s\"\ntemperature = \"60 degC\"\n"), "not both"),
            ("".to_string(), "missing `viscosity`"),
            (format!("{pts}temperature = \"250 degC\"\n"), "`temperature` 250.00 degC"),
            (format!("{pts}temperature = \"60\"\n"), "temperature"),
            (
                "viscosity_points = [{ temperature = \"40 degC\", kinematic_viscosity = \"32 mm^2/s\" }]\n\
                 temperature = \"60 degC\"\n"
                    .to_string(),
                "exactly two",
            ),
            (
                "viscosity_points = [{ temperature = \"40 degC\", kinematic_viscosity = \"32 mm^2/s\" }, \
                 { temperature = \"40 degC\", kinematic_viscosity = \"5.4 mm^2/s\" }]\ntemperature = \"60 degC\"\n"
                    .to_string(),
                "same temperature",
            ),
            (
                "viscosity_points = [{ temperature = \"40 degC\" }, \
                 { temperature = \"100 degC\", kinematic_viscosity = \"5.4 mm^2/s\" }]\ntemperature = \"60 degC\"\n"
                    .to_string(),
                "`viscosity_points[0]`",
            ),
            (format!("{pts}temperature = \"60 degC\"\nviscosity_at = 1\n"), "viscosity_at"),
        ] {
            let e = read(&table).unwrap_err();
            assert!(e.contains(key), "{table}: {e}");
        }
    }
}
