//! Penalty contact between two parry3d shapes fixed to bodies (or ground), so that a new
//! machine can use the engine before anyone writes an analytic element for it.
//!
//! parry3d-f64 finds the deepest points and the normal n (from shape a towards shape b).
//! With penetration δ > 0 and approach rate δ̇ (relative velocity of b's material point
//! against a's, along −n), the normal force is
//!
//!   F_n = max(0, k·δ^e + c·δ̇),
//!
//! and the friction force opposes the tangential slip velocity v_t with a regularised
//! Coulomb law F_t = μ·F_n·tanh(|v_t|/v_s) (v_s: the scene's `slip_velocity`). Both act at the
//! midpoint between the two deepest points. Conversion to parry's glam types happens only here.

use super::{Context, Loads, Resolver};
use super::{ForceElement, SignalSpec, unbound};
use crate::build_error::BuildError;
use crate::math::{Quat, Vec3};
use crate::structure::BodyRef;
use crate::units::{Damping, Dimension, Length, Velocity, parse_quantity};
use parry3d_f64::math::Pose;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder, HalfSpace, SharedShape};
use serde::{Deserialize, Serialize};

/// A contact shape in its body's frame.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ContactShape {
    /// Sphere.
    Ball {
        /// radius
        radius: Length,
    },
    /// Box with the given half extents along the body axes.
    Cuboid {
        /// half extents along x, y, z
        half_extents: [Length; 3],
    },
    /// Capsule whose axis is the body x axis.
    Capsule {
        /// half length of the segment
        half_length: Length,
        /// radius
        radius: Length,
    },
    /// Cylinder whose axis is the body x axis.
    Cylinder {
        /// half length
        half_length: Length,
        /// radius
        radius: Length,
    },
    /// Half space whose outward normal is given in body axes (a floor: [0, 0, 1] on ground).
    HalfSpace {
        /// outward normal (any length)
        normal: [f64; 3],
    },
}

impl ContactShape {
    fn to_parry(&self) -> Result<(SharedShape, Quat), String> {
        let pos = |l: &Length, what: &str| {
            if l.value() > 0.0 { Ok(l.value()) } else { Err(format!("{what} must be positive")) }
        };
        Ok(match self {
            ContactShape::Ball { radius } => {
                (SharedShape::new(Ball::new(pos(radius, "radius")?)), Quat::identity())
            }
            ContactShape::Cuboid { half_extents } => {
                let h = [
                    pos(&half_extents[0], "half_extents")?,
                    pos(&half_extents[1], "half_extents")?,
                    pos(&half_extents[2], "half_extents")?,
                ];
                (
                    SharedShape::new(Cuboid::new(parry3d_f64::math::Vector::new(h[0], h[1], h[2]))),
                    Quat::identity(),
                )
            }
            ContactShape::Capsule { half_length, radius } => (
                SharedShape::new(Capsule::new_x(pos(half_length, "half_length")?, pos(radius, "radius")?)),
                Quat::identity(),
            ),
            ContactShape::Cylinder { half_length, radius } => (
                // parry's cylinder axis is y; turn it onto the body x axis.
                SharedShape::new(Cylinder::new(pos(half_length, "half_length")?, pos(radius, "radius")?)),
                Quat::from_axis_angle(&Vec3::z_axis(), -std::f64::consts::FRAC_PI_2),
            ),
            ContactShape::HalfSpace { normal } => {
                let n = Vec3::new(normal[0], normal[1], normal[2]);
                if !n.iter().all(|v| v.is_finite()) || n.norm() <= 0.0 {
                    return Err("half-space normal must be a finite, non-zero vector".into());
                }
                let n = n.normalize();
                (
                    SharedShape::new(HalfSpace::new(parry3d_f64::math::Vector::new(n.x, n.y, n.z))),
                    Quat::identity(),
                )
            }
        })
    }
}

fn default_exponent() -> f64 {
    1.0
}
fn default_slip() -> Velocity {
    Velocity::si(1e-3)
}

/// Penalty contact between two shapes.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PenaltyContact {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// First body.
    pub a: String,
    /// Second body.
    pub b: String,
    /// Shape on a.
    pub shape_a: ContactShape,
    /// Shape on b.
    pub shape_b: ContactShape,
    /// Offset of shape a from body a's reference point, body axes.
    #[serde(default)]
    pub offset_a: Option<[Length; 3]>,
    /// Offset of shape b.
    #[serde(default)]
    pub offset_b: Option<[Length; 3]>,
    /// Stiffness k in N/m^e (a string with units, checked against `exponent`).
    pub stiffness: String,
    /// Force exponent e (1: linear, 1.5: Hertz).
    #[serde(default = "default_exponent")]
    pub exponent: f64,
    /// Damping c.
    #[serde(default)]
    pub damping: Option<Damping>,
    /// Coulomb friction coefficient μ.
    #[serde(default)]
    pub friction: f64,
    /// Slip speed of the friction regularisation.
    #[serde(default = "default_slip")]
    pub slip_velocity: Velocity,
    #[serde(skip, default = "unbound")]
    bound: Option<Bound>,
    #[serde(skip)]
    last: [f64; 3],
}

#[derive(Debug)]
struct Bound {
    a: BodyRef,
    b: BodyRef,
    shape_a: SharedShape,
    shape_b: SharedShape,
    rot_a: Quat,
    rot_b: Quat,
    off_a: Vec3,
    off_b: Vec3,
    k: f64,
}

fn offset(o: &Option<[Length; 3]>) -> Vec3 {
    o.map_or(Vec3::zeros(), |v| Vec3::new(v[0].value(), v[1].value(), v[2].value()))
}

fn pose(p: Vec3, q: Quat) -> Pose {
    Pose::from_parts(p.into(), q.into())
}

fn na(v: parry3d_f64::math::Vector) -> Vec3 {
    Vec3::new(v.x, v.y, v.z)
}

#[typetag::serde(name = "penalty_contact")]
impl ForceElement for PenaltyContact {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let a = r.body("a", &self.a)?;
        let b = r.body("b", &self.b)?;
        if !(self.exponent >= 1.0 && self.exponent <= 3.0) {
            return Err(BuildError::at("exponent", format!("exponent {} is outside 1 ..= 3", self.exponent)));
        }
        if !(self.friction >= 0.0 && self.friction.is_finite()) {
            return Err(BuildError::at("friction", "friction coefficient must be ≥ 0"));
        }
        if self.slip_velocity.value() <= 0.0 {
            return Err(BuildError::at("slip_velocity", "slip_velocity must be positive"));
        }
        // k has units N/m^e.
        let (k, dim) = parse_quantity(&self.stiffness).map_err(|e| BuildError::at("stiffness", e.0))?;
        let e18 = (self.exponent * 18.0).round() as i32;
        let want = Dimension::eighteenths(18, 18 - e18, -36, 0);
        if dim != want || (self.exponent * 18.0 - e18 as f64).abs() > 1e-9 {
            return Err(BuildError::at(
                "stiffness",
                format!(
                    "with exponent {} the stiffness must be in N/m^{} (e.g. \"1e9 N/m^{}\"), found \"{}\"",
                    self.exponent, self.exponent, self.exponent, self.stiffness
                ),
            ));
        }
        if k <= 0.0 {
            return Err(BuildError::at("stiffness", "stiffness must be positive"));
        }
        let (shape_a, rot_a) = self.shape_a.to_parry().map_err(|m| BuildError::at("shape_a", m))?;
        let (shape_b, rot_b) = self.shape_b.to_parry().map_err(|m| BuildError::at("shape_b", m))?;
        self.bound = Some(Bound {
            a,
            b,
            shape_a,
            shape_b,
            rot_a,
            rot_b,
            off_a: offset(&self.offset_a),
            off_b: offset(&self.offset_b),
            k,
        });
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let bd = self.bound.as_ref().expect("bound");
        let ka = ctx.kinematics(bd.a);
        let kb = ctx.kinematics(bd.b);
        let pa = ka.position + ka.orientation * bd.off_a;
        let pb = kb.position + kb.orientation * bd.off_b;
        let posa = pose(pa, ka.orientation * bd.rot_a);
        let posb = pose(pb, kb.orientation * bd.rot_b);
        self.last = [0.0; 3];
        let Ok(Some(c)) =
            parry3d_f64::query::contact(&posa, bd.shape_a.as_ref(), &posb, bd.shape_b.as_ref(), 0.0)
        else {
            return;
        };
        let depth = -c.dist;
        if depth <= 0.0 {
            return;
        }
        let n = na(c.normal1);
        let p = 0.5 * (na(c.point1) + na(c.point2));
        let v_rel = kb.point_velocity(&p) - ka.point_velocity(&p);
        let approach = -v_rel.dot(&n);
        let c_n = self.damping.map_or(0.0, |d| d.value());
        let fn_ = (bd.k * depth.powf(self.exponent) + c_n * approach).max(0.0);
        let vt = v_rel - n * v_rel.dot(&n);
        let s = vt.norm();
        let ft = if s > 0.0 {
            -vt * (self.friction * fn_ * (s / self.slip_velocity.value()).tanh() / s)
        } else {
            Vec3::zeros()
        };
        let f_b = n * fn_ + ft;
        loads.add_at(bd.b, &kb.position, &p, f_b);
        loads.add_at(bd.a, &ka.position, &p, -f_b);
        self.last = [depth, fn_, ft.norm()];
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let bd = self.bound.as_ref().expect("bound");
        let ka = ctx.kinematics(bd.a);
        let kb = ctx.kinematics(bd.b);
        let posa = pose(ka.position + ka.orientation * bd.off_a, ka.orientation * bd.rot_a);
        let posb = pose(kb.position + kb.orientation * bd.off_b, kb.orientation * bd.rot_b);
        match parry3d_f64::query::contact(&posa, bd.shape_a.as_ref(), &posb, bd.shape_b.as_ref(), 0.0) {
            Ok(Some(c)) if c.dist < 0.0 => bd.k * (-c.dist).powf(self.exponent + 1.0) / (self.exponent + 1.0),
            _ => 0.0,
        }
    }
    fn signals(&self) -> Vec<SignalSpec> {
        vec![
            SignalSpec::new("penetration", "m"),
            SignalSpec::new("normal_force", "N"),
            SignalSpec::new("friction_force", "N"),
        ]
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..3].copy_from_slice(&self.last);
    }
}
