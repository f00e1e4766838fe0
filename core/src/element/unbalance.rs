//! Rotating unbalance: a mass m at eccentricity e turning about the x axis with the spin
//! angle θ(t) = φ(t) + phase of a speed profile (physics-notes §6, mapped to raceway's frame
//! where the lateral plane is y–z):
//!
//!   F_y = m·e·(Ω² cos θ + Ω̇ sin θ),   F_z = m·e·(Ω² sin θ − Ω̇ cos θ).
//!
//! The speed is the element's own `speed`, or the spin of its target (a node of a spinning
//! flexible body, or an attached body). The unbalance mass itself is not added to the body:
//! give it in the body's mass if it matters.

use super::{Context, Loads, Resolver};
use super::{ForceElement, SignalSpec, unbound};
use crate::build_error::BuildError;
use crate::joint::SpeedProfile;
use crate::math::Vec3;
use crate::structure::BodyRef;
use crate::units::{Angle, Length, Mass, MassLength};
use serde::{Deserialize, Serialize};

/// Rotating unbalance force.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unbalance {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// Body or node it acts on.
    pub body: String,
    /// Unbalance mass (with `eccentricity`).
    #[serde(default)]
    pub mass: Option<Mass>,
    /// Eccentricity of the unbalance mass (with `mass`).
    #[serde(default)]
    pub eccentricity: Option<Length>,
    /// Alternatively the product m·e directly.
    #[serde(default)]
    pub mass_eccentricity: Option<MassLength>,
    /// Angular position of the unbalance at φ = 0.
    #[serde(default)]
    pub phase: Option<Angle>,
    /// Spin speed; default the target's.
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
    #[serde(skip, default = "unbound")]
    bound: Option<(BodyRef, usize, f64)>,
    #[serde(skip)]
    last: Vec3,
}

impl Unbalance {
    /// The product m·e (kg m) after validation.
    pub fn me(&self) -> Result<f64, BuildError> {
        match (self.mass, self.eccentricity, self.mass_eccentricity) {
            (Some(m), Some(e), None) => Ok(m.value() * e.value()),
            (None, None, Some(me)) => Ok(me.value()),
            _ => Err(BuildError::at(
                "",
                "give either both `mass` and `eccentricity`, or `mass_eccentricity`, but not both forms",
            )),
        }
    }
}

#[typetag::serde(name = "unbalance")]
impl ForceElement for Unbalance {
    fn speed_keys(&self) -> Vec<String> {
        self.speed.iter().map(|_| "speed".to_string()).collect()
    }

    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let target = r.body("body", &self.body)?;
        if target == BodyRef::Ground {
            return Err(BuildError::at("body", "an unbalance cannot act on ground"));
        }
        let me = self.me()?;
        if me < 0.0 {
            return Err(BuildError::at("", "the unbalance m·e must not be negative"));
        }
        let speed = match (self.speed, r.structure().speed_of(target)) {
            (Some(p), _) => r.add_speed(p),
            (None, Some(s)) => s,
            (None, None) => {
                return Err(BuildError::at(
                    "speed",
                    format!(
                        "`{}` does not spin at a prescribed speed: give the unbalance a `speed`",
                        self.body
                    ),
                ));
            }
        };
        self.bound = Some((target, speed, me));
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let (target, speed, me) = self.bound.expect("bound");
        let s = ctx.spin(speed);
        let th = s.angle + self.phase.map_or(0.0, |p| p.value());
        let (sn, cs) = th.sin_cos();
        let w2 = s.speed * s.speed;
        let f = Vec3::new(0.0, me * (w2 * cs + s.acceleration * sn), me * (w2 * sn - s.acceleration * cs));
        self.last = f;
        loads.add(target, f, Vec3::zeros());
    }
    fn is_excitation(&self) -> bool {
        true
    }
    fn signals(&self) -> Vec<SignalSpec> {
        vec![SignalSpec::new("force.y", "N"), SignalSpec::new("force.z", "N")]
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[0] = self.last.y;
        out[1] = self.last.z;
    }
}
