//! Oil–air drag of the rollers (scene tag `roller_drag`): each roller's centre moves through the
//! mixture (physics-notes-2 §4.4, `raceway_tribology::friction::drag::Mixture`, the mixture at
//! rest) and feels F = ½ ρ_e C_D D l_t v² against its velocity, broadside (frontal area D l_t),
//! C_D a scene value (`dynamics.drag.coefficient`, default 1.0). The drag is what the loaded
//! rollers must drive against through the cage: with it, a lightly loaded bearing at speed
//! lets its cage slip behind the kinematic speed (skidding).
//!
//! Signals: `cage_drag_torque` (N m, the drag's moment about the bearing axis, summed), and
//! `power` (W).

use super::{PreparedRollerDynamics, RollerBodies};
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads};
use raceway_tribology::friction::drag::Mixture;
use std::sync::Arc;

/// The roller drag element.
#[derive(Debug)]
pub struct RollerDrag {
    /// Element name (`<bearing>.drag`).
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedRollerDynamics>,
    bodies: RollerBodies,
    /// ½ ρ_e C_D D l_t (kg/m)
    factor: f64,
    last: [f64; 2],
}

raceway_bearing::component_made_serde!(
    RollerDrag,
    "roller_drag",
    "cylindrical_roller_bearing",
    "with a `dynamics` table"
);

impl RollerDrag {
    /// The drag of `bearing`'s rollers.
    pub(crate) fn new(
        name: String,
        bearing: Arc<PreparedRollerDynamics>,
        bodies: RollerBodies,
    ) -> Result<Self, BuildError> {
        let d = bearing.spec.drag;
        if !(0.0..=1.0).contains(&d.oil_fraction) {
            return Err(BuildError::at("dynamics.drag.oil_fraction", "must lie in [0, 1]"));
        }
        if !(d.coefficient >= 0.0 && d.coefficient.is_finite()) {
            return Err(BuildError::at("dynamics.drag.coefficient", "must not be negative"));
        }
        let g = &bearing.geometry;
        let l = &g.lubricant;
        let mix = Mixture::of(d.oil_fraction, l.density.value(), l.viscosity.value());
        let factor = 0.5 * mix.density * d.coefficient * g.roller_diameter * g.roller_total_length;
        Ok(RollerDrag { name, bearing, bodies, factor, last: [0.0; 2] })
    }
}

#[typetag::serde(name = "roller_drag")]
impl ForceElement for RollerDrag {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let outer = self.bodies.outer.kinematics(ctx);
        let axis = outer.orientation * Vec3::x();
        let (mut torque, mut power) = (0.0, 0.0);
        for &ri in &self.bodies.rollers {
            let r = ctx.rigid(ri);
            let v = r.velocity - outer.point_velocity(&r.position);
            let f = -v * (self.factor * v.norm());
            loads.add(BodyRef::Rigid(ri), f, Vec3::zeros());
            torque += (r.position - outer.position).cross(&f).dot(&axis);
            power -= f.dot(&v);
        }
        self.last = [torque, power];
    }

    fn signals(&self) -> Vec<SignalSpec> {
        vec![SignalSpec::new("torque", "N m"), SignalSpec::new("power", "W")]
    }

    fn write_signals(&self, out: &mut [f64]) {
        out[..2].copy_from_slice(&self.last);
    }
}
