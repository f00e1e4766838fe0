//! Uniform gravity on every body: m·g on rigid bodies, the consistent load M·r·g on flexible
//! bodies (which includes the mass of attached bodies, merged into M), where r is the rigid
//! translation pattern. For a consistent beam mass matrix this gives the ρAgL/2 and ρAgL²/12
//! nodal loads of physics-notes §6.

use super::ForceElement;
use super::{Context, Loads, Resolver};
use crate::build_error::BuildError;
use crate::math::{DVector, Vec3};
use crate::units::Acceleration;
use serde::{Deserialize, Serialize};

fn standard_gravity() -> [Acceleration; 3] {
    [Acceleration::si(0.0), Acceleration::si(0.0), Acceleration::si(-9.80665)]
}

/// Uniform gravitational acceleration. Default (0, 0, −9.80665 m/s²): z is up.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gravity {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// Acceleration vector in the inertial frame.
    #[serde(default = "standard_gravity")]
    pub acceleration: [Acceleration; 3],
    #[serde(skip)]
    flex_loads: Vec<DVector<f64>>,
}

impl Gravity {
    /// Gravity with acceleration `g` (m/s²).
    pub fn new(g: Vec3) -> Self {
        Gravity {
            name: None,
            acceleration: [Acceleration::si(g.x), Acceleration::si(g.y), Acceleration::si(g.z)],
            flex_loads: Vec::new(),
        }
    }
    fn g(&self) -> Vec3 {
        Vec3::new(self.acceleration[0].value(), self.acceleration[1].value(), self.acceleration[2].value())
    }
}

#[typetag::serde(name = "gravity")]
impl ForceElement for Gravity {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let g = self.g();
        self.flex_loads = r.structure().flex.iter().map(|f| f.uniform_acceleration_load(&g)).collect();
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let g = self.g();
        for (i, b) in ctx.structure.rigid.iter().enumerate() {
            loads.rigid[i].0 += b.mass * g;
        }
        for (i, f) in self.flex_loads.iter().enumerate() {
            *loads.flex_mut(i) += f;
        }
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let g = self.g();
        let mut e = 0.0;
        for (i, b) in ctx.structure.rigid.iter().enumerate() {
            e -= b.mass * g.dot(&ctx.rigid(i).position);
        }
        for (i, f) in self.flex_loads.iter().enumerate() {
            e -= f.iter().zip(ctx.flex_q(i)).map(|(a, b)| a * b).sum::<f64>();
        }
        e
    }
}
