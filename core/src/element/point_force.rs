//! A constant force (and optional moment) on a body or node, in inertial axes, acting at the
//! body's reference point (centre of mass or node).

use super::{Context, Loads, Resolver};
use super::{ForceElement, SignalSpec, unbound};
use crate::build_error::BuildError;
use crate::math::Vec3;
use crate::structure::BodyRef;
use crate::units::{Force, Torque};
use serde::{Deserialize, Serialize};

fn zero_torque() -> [Torque; 3] {
    [Torque::si(0.0); 3]
}

/// Constant point force.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointForce {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// Body or node it acts on.
    pub body: String,
    /// Force (N), inertial axes.
    pub force: [Force; 3],
    /// Moment (N m), inertial axes.
    #[serde(default = "zero_torque")]
    pub moment: [Torque; 3],
    #[serde(skip, default = "unbound")]
    target: Option<BodyRef>,
}

#[typetag::serde(name = "point_force")]
impl ForceElement for PointForce {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        self.target = Some(r.body("body", &self.body)?);
        Ok(())
    }
    fn apply(&mut self, _ctx: &Context, loads: &mut Loads) {
        let f = Vec3::new(self.force[0].value(), self.force[1].value(), self.force[2].value());
        let m = Vec3::new(self.moment[0].value(), self.moment[1].value(), self.moment[2].value());
        loads.add(self.target.expect("bound"), f, m);
    }
    /// A constant force is conservative: V = −F·r − M·θ, with r the reference point's position
    /// and θ the node's tilts (a moment on a rigid body has no such potential and counts 0).
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let Some(target) = self.target else { return 0.0 };
        let f = Vec3::new(self.force[0].value(), self.force[1].value(), self.force[2].value());
        let mut v = -f.dot(&ctx.kinematics(target).position);
        if let BodyRef::Node { flex, node } = target {
            let q = ctx.flex_q(flex);
            let b = node * crate::body::NODE_DOFS;
            v -= self.moment[1].value() * q[b + 3] + self.moment[2].value() * q[b + 4];
        }
        v
    }
    fn signals(&self) -> Vec<SignalSpec> {
        vec![
            SignalSpec::new("force.x", "N"),
            SignalSpec::new("force.y", "N"),
            SignalSpec::new("force.z", "N"),
        ]
    }
    fn write_signals(&self, out: &mut [f64]) {
        for (o, f) in out.iter_mut().zip(&self.force) {
            *o = f.value();
        }
    }
}
