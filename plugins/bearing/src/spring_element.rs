//! The force element `ball_bearing_spring`: the 5-DOF nonlinear spring bearing of physics-notes
//! §3.1 ([`crate::spring`]) between a rotor node (the inner ring) and ground (the outer ring),
//! optionally with varying compliance (balls advancing at the cage speed from the node's spin
//! angle) and contact damping c δ̇_j on loaded balls. The component
//! `angular_contact_ball_bearing` adds it for a bearing without a `dynamics` table.

use crate::geometry::{BearingGeometry, GeometryError, GeometrySpec};
use crate::spring::SpringModel;
use crate::thrust::ThrustDirection;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::fem::material::MaterialSpec;
use raceway_core::joint::SpeedProfile;
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, Resolver};
use raceway_core::units::{Damping, Length};
use raceway_tribology::hertz::HertzMethod;
use serde::{Deserialize, Serialize};

fn build_error(e: GeometryError) -> BuildError {
    BuildError::at(&e.key, e.message)
}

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

#[derive(Clone, Debug)]
pub(crate) struct Bound {
    node: BodyRef,
    flex: usize,
    index: usize,
    speed: Option<usize>,
    model: SpringModel,
}

/// The 5-DOF nonlinear spring bearing (notes §3.1) between a rotor node and ground.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallBearingSpring {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// Node of the inner ring, `body.node`.
    pub body: String,
    /// Thrust direction carried.
    #[serde(default)]
    pub thrust_direction: ThrustDirection,
    /// Rolling geometry.
    pub geometry: GeometrySpec,
    /// Ball material.
    #[serde(default)]
    pub ball_material: Option<MaterialSpec>,
    /// Ring material.
    #[serde(default)]
    pub race_material: Option<MaterialSpec>,
    /// Hertz solution.
    #[serde(default)]
    pub hertz: HertzMethod,
    /// Varying compliance, damping, speed.
    #[serde(default)]
    pub spring: SpringOptions,
    #[serde(skip)]
    pub(crate) from_component: bool,
    #[serde(skip)]
    pub(crate) bound: Option<Bound>,
    #[serde(skip)]
    pub(crate) last: [f64; 5],
}

impl BallBearingSpring {
    fn geometry(&self) -> Result<BearingGeometry, GeometryError> {
        BearingGeometry::new(
            &self.geometry,
            None,
            self.ball_material.as_ref(),
            self.race_material.as_ref(),
            None,
            self.hertz,
        )
    }
}

#[typetag::serde(name = "ball_bearing_spring")]
impl ForceElement for BallBearingSpring {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let key = if self.from_component { "node" } else { "body" };
        let node = r.body(key, &self.body)?;
        let BodyRef::Node { flex, node: index } = node else {
            return Err(BuildError::at(
                key,
                "a ball bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let g = self.geometry().map_err(build_error)?;
        let mut model = SpringModel::new(&g, self.thrust_direction.sense());
        model.preload_shift = self.spring.preload_shift.map_or(0.0, |l| l.value());
        if !model.preload_shift.is_finite() || model.preload_shift.abs() > g.centre_distance {
            return Err(BuildError::at(
                "spring.preload_shift",
                format!(
                    "must be smaller than the curvature-centre distance A0 = {:.4} mm",
                    g.centre_distance * 1e3
                ),
            ));
        }
        let speed = match (self.spring.speed, r.structure().speed_of(node)) {
            (Some(p), _) => Some(r.add_speed(p)),
            (None, s) => s,
        };
        if self.spring.varying_compliance && speed.is_none() {
            return Err(BuildError::at(
                "spring.varying_compliance",
                "varying compliance needs a speed: give `spring.speed` or a spinning host body",
            ));
        }
        if let Some(c) = self.spring.damping
            && (c.value().is_nan() || c.value() < 0.0)
        {
            return Err(BuildError::at("spring.damping", "must not be negative"));
        }
        self.bound = Some(Bound { node, flex, index, speed, model });
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let Some(b) = &self.bound else { return };
        let o = b.index * 5;
        let (qs, vs) = (&ctx.flex_q(b.flex)[o..o + 5], &ctx.flex_v(b.flex)[o..o + 5]);
        let q = [qs[0], qs[1], qs[2], qs[3], qs[4]];
        let cage = match (self.spring.varying_compliance, b.speed) {
            (true, Some(p)) => b.model.cage_ratio * ctx.spin(p).angle,
            _ => 0.0,
        };
        let mut f = b.model.evaluate(&q, cage).force;
        if let Some(c) = self.spring.damping {
            let v = [vs[0], vs[1], vs[2], vs[3], vs[4]];
            b.model.damping_force(&q, &v, cage, c.value(), &mut f);
        }
        self.last = f;
        loads.add(b.node, Vec3::new(f[0], f[1], f[2]), Vec3::new(0.0, f[3], f[4]));
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let Some(b) = &self.bound else { return 0.0 };
        let o = b.index * 5;
        let qs = &ctx.flex_q(b.flex)[o..o + 5];
        let cage = match (self.spring.varying_compliance, b.speed) {
            (true, Some(p)) => b.model.cage_ratio * ctx.spin(p).angle,
            _ => 0.0,
        };
        b.model.energy(&[qs[0], qs[1], qs[2], qs[3], qs[4]], cage)
    }
    fn signals(&self) -> Vec<SignalSpec> {
        SignalSpec::node_load()
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.last);
    }
}
