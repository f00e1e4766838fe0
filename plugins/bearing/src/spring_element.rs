//! The force element `ball_bearing_spring`: the 5-DOF nonlinear spring bearing of physics-notes
//! §3.1 ([`crate::spring`]) between a rotor node (the inner ring) and ground or a rigid body
//! (the outer ring, [`crate::housing`]), with a position or spring preload ([`crate::preload`]),
//! optionally with varying compliance (balls advancing at the cage speed from the node's spin
//! angle) and contact damping c δ̇_j on loaded balls. The component
//! `angular_contact_ball_bearing` adds it for a bearing without a `dynamics` table.

use crate::component_made::component_made_serde;
use crate::housing::Housing;
use crate::preload::float_axial;
use crate::prepared::PreparedBearing;
use crate::spring::SpringModel;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::joint::SpeedProfile;
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, ModelBuilder, Structure};
use raceway_core::units::{Damping, Length};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Options of the spring element.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringOptions {
    /// Balls advance at the cage speed (varying compliance); default false (balls fixed).
    #[serde(default)]
    pub varying_compliance: bool,
    /// Contact damping c of each loaded ball, force c δ̇_j along its contact line.
    #[serde(default)]
    pub damping: Option<Damping>,
    /// Shaft (inner-ring) speed that drives the cage, ω_c = ω_s (1 − γ0)/2 (default: the node's
    /// body speed). Not the cage speed itself.
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
    /// Axial preload by displacement: the inner ring's mounting shift in the thrust direction
    /// at zero node displacement (default 0).
    #[serde(default)]
    pub preload_shift: Option<Length>,
}

/// The 5-DOF nonlinear spring bearing (notes §3.1) between a rotor node and ground, made by
/// the component bound to its node.
#[derive(Debug)]
pub struct BallBearingSpring {
    /// Name (the component's).
    pub name: Option<String>,
    /// Varying compliance, damping, speed.
    pub spring: SpringOptions,
    /// The bearing, prepared by the component.
    pub bearing: Arc<PreparedBearing>,
    node: BodyRef,
    flex: usize,
    index: usize,
    speed: Option<usize>,
    model: SpringModel,
    housing: Option<Housing>,
    float_target: Option<f64>,
    last: [f64; 5],
}

/// Where the outer ring is and how the preload is held, as the component resolved them.
#[derive(Clone, Debug, Default)]
pub(crate) struct Mounting {
    /// The outer ring's body (`ground` when None).
    pub outer_ring: Option<String>,
    /// The mounting shift of a position preload (m), if the component resolved one (else
    /// `spring.preload_shift`).
    pub shift: Option<f64>,
    /// A spring preload: the constant axial force on the inner ring (N, signed).
    pub float_target: Option<f64>,
}

component_made_serde!(BallBearingSpring, "ball_bearing_spring", "without a `dynamics` table");

/// A body of the structure built so far by name, with the valid names in the error (as the
/// engine's `Resolver::body`).
pub fn find_body(s: &Structure, key: &str, name: &str) -> Result<BodyRef, BuildError> {
    s.find(name).ok_or_else(|| {
        let names = s.body_names();
        let shown: Vec<_> = names.iter().take(12).map(|n| format!("`{n}`")).collect();
        let more = if names.len() > 12 { format!(" and {} more", names.len() - 12) } else { String::new() };
        BuildError::at(key, format!("no body named `{name}`: valid names are {}{more}", shown.join(", ")))
    })
}

/// The speed a spring bearing on `node` reads (its cage, its centrifugal force): the scene's
/// `spring.speed` registered with the builder, else the node's body speed; varying compliance
/// without either is an error at `spring.varying_compliance`. Shared by the roller plugin.
pub fn spring_speed(
    b: &mut ModelBuilder,
    node: BodyRef,
    speed: Option<SpeedProfile>,
    varying_compliance: bool,
) -> Result<Option<usize>, BuildError> {
    let speed = match (speed, b.structure().speed_of(node)) {
        (Some(p), _) => Some(b.add_speed(p)),
        (None, s) => s,
    };
    if varying_compliance && speed.is_none() {
        return Err(BuildError::at(
            "spring.varying_compliance",
            "varying compliance needs a speed: give `spring.speed` or a spinning host body",
        ));
    }
    Ok(speed)
}

impl BallBearingSpring {
    /// The spring of `bearing` on the node named `node` (key `node` of the component table),
    /// bound now: the node must exist, and a `spring.speed` is registered with the builder.
    pub(crate) fn new(
        name: String,
        node: &str,
        spring: SpringOptions,
        bearing: Arc<PreparedBearing>,
        mounting: &Mounting,
        b: &mut ModelBuilder,
    ) -> Result<Self, BuildError> {
        let key = "node";
        let node_ref = find_body(b.structure(), key, node)?;
        let BodyRef::Node { flex, node: index } = node_ref else {
            return Err(BuildError::at(
                key,
                "a ball bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let g = bearing.geometry();
        let mut model = SpringModel::new(g, bearing.sense());
        model.preload_shift =
            mounting.shift.unwrap_or_else(|| spring.preload_shift.map_or(0.0, |l| l.value()));
        if !model.preload_shift.is_finite() || model.preload_shift.abs() > g.centre_distance {
            return Err(BuildError::at(
                "spring.preload_shift",
                format!(
                    "must be smaller than the curvature-centre distance A0 = {:.4} mm",
                    g.centre_distance * 1e3
                ),
            ));
        }
        let speed = spring_speed(b, node_ref, spring.speed, spring.varying_compliance)?;
        if let Some(c) = spring.damping
            && (c.value().is_nan() || c.value() < 0.0)
        {
            return Err(BuildError::at("spring.damping", "must not be negative"));
        }
        let centre = b.structure().flex[flex].nodes[index].position;
        let housing = match &mounting.outer_ring {
            Some(o) => Housing::find(b.structure(), "outer_ring", o, centre)?,
            None => None,
        };
        Ok(BallBearingSpring {
            housing,
            float_target: mounting.float_target,
            name: Some(name),
            spring,
            bearing,
            node: node_ref,
            flex,
            index,
            speed,
            model,
            last: [0.0; 5],
        })
    }
}

impl BallBearingSpring {
    fn node_q(&self, ctx: &Context) -> [f64; 5] {
        let o = self.index * 5;
        let qs = &ctx.flex_q(self.flex)[o..o + 5];
        [qs[0], qs[1], qs[2], qs[3], qs[4]]
    }

    fn housing_u(&self, ctx: &Context) -> f64 {
        self.housing.map_or(0.0, |h| h.motion(ctx).0[0])
    }

    /// The inner ring's displacement and rate relative to the outer ring (its float added for a
    /// spring preload: NaN if that fails, so the analysis stops rather than use a wrong load),
    /// and the cage angle.
    fn ring_motion(&self, ctx: &Context) -> ([f64; 5], [f64; 5], f64) {
        let o = self.index * 5;
        let vs = &ctx.flex_v(self.flex)[o..o + 5];
        let mut q = self.node_q(ctx);
        let mut v = [vs[0], vs[1], vs[2], vs[3], vs[4]];
        if let Some(h) = &self.housing {
            h.relative(ctx, &mut q, &mut v);
        }
        let cage = match (self.spring.varying_compliance, self.speed) {
            (true, Some(p)) => self.model.cage_ratio * ctx.spin(p).angle,
            _ => 0.0,
        };
        if let Some(target) = self.float_target {
            let x =
                float_axial(&q, target, |p| Some(self.model.evaluate(p, cage).force[0])).unwrap_or(f64::NAN);
            q[0] += x;
            v[0] = 0.0; // the float follows the inner ring axially
        }
        (q, v, cage)
    }
}

#[typetag::serde(name = "ball_bearing_spring")]
impl ForceElement for BallBearingSpring {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let (q, v, cage) = self.ring_motion(ctx);
        let mut f = self.model.evaluate(&q, cage).force;
        if let Some(c) = self.spring.damping {
            self.model.damping_force(&q, &v, cage, c.value(), &mut f);
        }
        self.last = f;
        loads.add(self.node, Vec3::new(f[0], f[1], f[2]), Vec3::new(0.0, f[3], f[4]));
        if let Some(h) = &self.housing {
            h.react(loads, &f);
        }
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let (q, _, cage) = self.ring_motion(ctx);
        // a spring preload's constant force has the potential target·x (x the float), so that
        // the energy's gradient is the force the element applies
        let float = self.float_target.map_or(0.0, |t| t * (q[0] - self.node_q(ctx)[0] + self.housing_u(ctx)));
        self.model.energy(&q, cage) + float
    }
    fn signals(&self) -> Vec<SignalSpec> {
        SignalSpec::node_load()
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.last);
    }
}
