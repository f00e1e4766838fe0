//! The lubricant as a scene writes it, shared by every rolling-element plugin (the ball
//! bearing's and the roller bearing's `lubricant` table). Defaults: the paper's Table-2 oil
//! (physics-notes §8).

use raceway_core::units::{Density, PressureViscosity, Viscosity};
use serde::{Deserialize, Serialize};

/// The lubricant (physics-notes §8 defaults: the paper's Table-2 oil).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LubricantSpec {
    /// Dynamic viscosity η0 at ambient pressure.
    pub viscosity: Viscosity,
    /// Pressure–viscosity coefficient α_p.
    pub pressure_viscosity: PressureViscosity,
    /// Density.
    pub density: Density,
}

impl Default for LubricantSpec {
    fn default() -> Self {
        LubricantSpec {
            viscosity: Viscosity::si(0.033),
            pressure_viscosity: PressureViscosity::si(1.28e-8),
            density: Density::si(980.0),
        }
    }
}

impl LubricantSpec {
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
