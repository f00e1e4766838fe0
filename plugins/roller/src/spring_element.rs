//! The force element `roller_bearing_spring`: the quasi-static roller bearing ([`crate::model`])
//! as a 5-DOF nonlinear spring between a rotor node (the inner ring) and ground (the outer
//! ring). The rollers' centrifugal force follows the node's shaft speed (at the analyses'
//! constant speed Ω, so modal and Campbell see the bearing at that speed); with varying
//! compliance the rollers advance at the cage speed from the node's spin angle. The component
//! `cylindrical_roller_bearing` adds it; it is an ordinary force element, so `static`, `modal`,
//! `campbell`, `unbalance` and `run` take it with no special code (the linearisation
//! differentiates it). No contact damping (the ball spring's `damping` is not offered here).

use crate::model::RollerModel;
use raceway_bearing::spring_element::{find_body, spring_speed};
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::joint::SpeedProfile;
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, ModelBuilder};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Options of the spring element (`spring` table of the component).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerSpringOptions {
    /// Rollers advance at the cage speed (varying compliance); default false (rollers fixed,
    /// roller 0 on +y).
    #[serde(default)]
    pub varying_compliance: bool,
    /// Shaft (inner-ring) speed driving the cage and the centrifugal force (default: the node's
    /// body speed; none: at rest).
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
}

/// The roller bearing as a spring on its node, made by the component bound to the node.
#[derive(Debug)]
pub struct RollerBearingSpring {
    /// Name (the component's).
    pub name: Option<String>,
    /// The bearing model, shared with the component's quasi-static solution.
    pub model: Arc<RollerModel>,
    varying_compliance: bool,
    node: BodyRef,
    flex: usize,
    index: usize,
    speed: Option<usize>,
    last: [f64; 5],
}

raceway_bearing::component_made_serde!(
    RollerBearingSpring,
    "roller_bearing_spring",
    "cylindrical_roller_bearing",
    "with a `node`"
);

impl RollerBearingSpring {
    /// The spring of `model` on the node named `node`, bound now.
    pub(crate) fn new(
        name: String,
        node: &str,
        options: RollerSpringOptions,
        model: Arc<RollerModel>,
        b: &mut ModelBuilder,
    ) -> Result<Self, BuildError> {
        let node_ref = find_body(b.structure(), "node", node)?;
        let BodyRef::Node { flex, node: index } = node_ref else {
            return Err(BuildError::at(
                "node",
                "a roller bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let speed = spring_speed(b, node_ref, options.speed, options.varying_compliance)?;
        Ok(RollerBearingSpring {
            name: Some(name),
            model,
            varying_compliance: options.varying_compliance,
            node: node_ref,
            flex,
            index,
            speed,
            last: [0.0; 5],
        })
    }
}

#[typetag::serde(name = "roller_bearing_spring")]
impl ForceElement for RollerBearingSpring {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let o = self.index * 5;
        let qs = &ctx.flex_q(self.flex)[o..o + 5];
        let q = [qs[0], qs[1], qs[2], qs[3], qs[4]];
        let (shaft, cage) = match self.speed {
            Some(p) => {
                let s = ctx.spin(p);
                let ratio = 0.5 * (1.0 - self.model.geometry.gamma);
                (s.speed, if self.varying_compliance { ratio * s.angle } else { 0.0 })
            }
            None => (0.0, 0.0),
        };
        let f = self.model.ring_load(&q, shaft, cage, false, |_| ()).force;
        self.last = f;
        loads.add(self.node, Vec3::new(f[0], f[1], f[2]), Vec3::new(0.0, f[3], f[4]));
    }
    fn signals(&self) -> Vec<SignalSpec> {
        SignalSpec::node_load()
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.last);
    }
}
