//! Linear spring–damper between two bodies, nodes or ground, in up to six inertial
//! directions (x, y, z translations; rx, ry, rz rotations), with an optional preload: the force
//! and torque the spring exerts on `b` in the initial configuration (a spring mounted
//! compressed or stretched; with zero stiffness, a constant force). Forces act at each body's
//! reference point (centre of mass or node):
//!
//!   F_b = P − K·(Δr − Δr₀) − C·(v_b − v_a),   F_a = −F_b,
//!   τ_b = P_r − K_r·φ − C_r·(ω_b − ω_a),      τ_a = −τ_b,
//!
//! where Δr₀ is the offset of the ends in the scene's configuration and φ is the small rotation
//! of b relative to a since then (rigid bodies), or the difference of node tilts (nodes,
//! attached bodies: their prescribed spin is not twisted). A preload P along a direction of
//! stiffness k is a spring whose free length differs from the mounted one by P/k: the free
//! offset is Δr₀ + P/k. The reference is the scene's configuration even when a run starts the
//! bodies elsewhere (a static-equilibrium start), so the spring keeps the deflection it has
//! there.

use super::{Context, Loads, Resolver};
use super::{ForceElement, SignalSpec, unbound};
use crate::build_error::BuildError;
use crate::kinematics::Kinematics;
use crate::math::{Quat, Vec3};
use crate::structure::{BodyRef, Structure};
use crate::units::{AngularDamping, AngularStiffness, Damping, Force, Stiffness, Torque};
use serde::{Deserialize, Serialize};

/// Per-direction coefficients: translations of kind `T`, rotations of kind `R`. Missing
/// directions are zero.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axes6<T, R> {
    /// along x
    pub x: Option<T>,
    /// along y
    pub y: Option<T>,
    /// along z
    pub z: Option<T>,
    /// about x
    pub rx: Option<R>,
    /// about y
    pub ry: Option<R>,
    /// about z
    pub rz: Option<R>,
}

impl<T, R> Default for Axes6<T, R> {
    fn default() -> Self {
        Axes6 { x: None, y: None, z: None, rx: None, ry: None, rz: None }
    }
}

macro_rules! axes_values {
    ($t:ty, $r:ty) => {
        impl Axes6<$t, $r> {
            fn values(&self) -> (Vec3, Vec3) {
                let v = |o: Option<$t>| o.map_or(0.0, |q| q.value());
                let w = |o: Option<$r>| o.map_or(0.0, |q| q.value());
                (Vec3::new(v(self.x), v(self.y), v(self.z)), Vec3::new(w(self.rx), w(self.ry), w(self.rz)))
            }
        }
    };
}
axes_values!(Stiffness, AngularStiffness);
axes_values!(Damping, AngularDamping);
axes_values!(Force, Torque);

/// Linear spring–damper.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringDamper {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// First body (`ground`, a body, or `flex.node`).
    pub a: String,
    /// Second body.
    pub b: String,
    /// Stiffness per direction.
    #[serde(default)]
    pub stiffness: Axes6<Stiffness, AngularStiffness>,
    /// Damping per direction.
    #[serde(default)]
    pub damping: Axes6<Damping, AngularDamping>,
    /// Preload per direction: the force (x, y, z) and torque (rx, ry, rz) the spring exerts on
    /// `b` in the scene's configuration, e.g. `preload = { x = "300 N" }` for a spring mounted
    /// compressed that pushes `b` towards +x (and `a` towards −x).
    #[serde(default)]
    pub preload: Axes6<Force, Torque>,
    #[serde(skip, default = "unbound")]
    bound: Option<Bound>,
    #[serde(skip)]
    last: (Vec3, Vec3),
}

#[derive(Clone, Copy, Debug)]
struct Bound {
    a: BodyRef,
    b: BodyRef,
    k: Vec3,
    kr: Vec3,
    c: Vec3,
    cr: Vec3,
    p: Vec3,
    pr: Vec3,
    offset0: Vec3,
    qa0: Quat,
    qb0: Quat,
}

/// Initial reference position and orientation of a body, from the structure.
fn initial_pose(s: &Structure, r: BodyRef) -> (Vec3, Quat) {
    match r {
        BodyRef::Ground => (Vec3::zeros(), Quat::identity()),
        BodyRef::Rigid(i) => (s.rigid[i].position, s.rigid[i].orientation),
        BodyRef::Attached(i) => {
            let a = &s.attached[i];
            let f = &s.flex[a.flex];
            let b = a.node * 5;
            (f.nodes[a.node].position + Vec3::new(f.q0[b], f.q0[b + 1], f.q0[b + 2]), Quat::identity())
        }
        BodyRef::Node { flex, node } => {
            let f = &s.flex[flex];
            let b = node * 5;
            (f.nodes[node].position + Vec3::new(f.q0[b], f.q0[b + 1], f.q0[b + 2]), Quat::identity())
        }
    }
}

/// Small rotation of a body since its initial orientation, inertial axes.
fn rotation_since(ctx: &Context, r: BodyRef, k: &Kinematics, q0: &Quat) -> Vec3 {
    match r {
        BodyRef::Ground => Vec3::zeros(),
        BodyRef::Rigid(_) => (k.orientation * q0.inverse()).scaled_axis(),
        BodyRef::Attached(i) => {
            let a = &ctx.structure.attached[i];
            let q = ctx.flex_q(a.flex);
            Vec3::new(0.0, q[a.node * 5 + 3], q[a.node * 5 + 4])
        }
        BodyRef::Node { flex, node } => {
            let q = ctx.flex_q(flex);
            Vec3::new(0.0, q[node * 5 + 3], q[node * 5 + 4])
        }
    }
}

/// Angular velocity a rotational damper sees (tilt rates only for nodes and attached bodies).
fn damper_rate(r: BodyRef, k: &Kinematics, ctx: &Context) -> Vec3 {
    match r {
        BodyRef::Attached(i) => {
            let a = &ctx.structure.attached[i];
            let v = ctx.flex_v(a.flex);
            Vec3::new(0.0, v[a.node * 5 + 3], v[a.node * 5 + 4])
        }
        _ => k.angular_velocity,
    }
}

impl SpringDamper {
    fn deflection(&self, ctx: &Context, bd: &Bound) -> (Vec3, Vec3, Kinematics, Kinematics) {
        let ka = ctx.kinematics(bd.a);
        let kb = ctx.kinematics(bd.b);
        let d = kb.position - ka.position - bd.offset0;
        let phi = rotation_since(ctx, bd.b, &kb, &bd.qb0) - rotation_since(ctx, bd.a, &ka, &bd.qa0);
        (d, phi, ka, kb)
    }
}

#[typetag::serde(name = "spring_damper")]
impl ForceElement for SpringDamper {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let a = r.body("a", &self.a)?;
        let b = r.body("b", &self.b)?;
        if a == b {
            return Err(BuildError::at(
                "b",
                format!("both ends of the spring are `{}`: connect two different bodies", self.b),
            ));
        }
        let (k, kr) = self.stiffness.values();
        let (c, cr) = self.damping.values();
        for (table, (t, r)) in [("stiffness", (k, kr)), ("damping", (c, cr))] {
            let axes = ["x", "y", "z", "rx", "ry", "rz"];
            if let Some(i) = t.iter().chain(r.iter()).position(|v| *v < 0.0) {
                return Err(BuildError::at(
                    &format!("{table}.{}", axes[i]),
                    format!("{table} must not be negative"),
                ));
            }
        }
        let (p, pr) = self.preload.values();
        if p.iter().chain(pr.iter()).any(|v| !v.is_finite()) {
            return Err(BuildError::at("preload", "must be finite"));
        }
        let (pa, qa0) = initial_pose(r.structure(), a);
        let (pb, qb0) = initial_pose(r.structure(), b);
        self.bound = Some(Bound { a, b, k, kr, c, cr, p, pr, offset0: pb - pa, qa0, qb0 });
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let bd = self.bound.expect("bound");
        let (d, phi, ka, kb) = self.deflection(ctx, &bd);
        let dv = kb.velocity - ka.velocity;
        let dw = damper_rate(bd.b, &kb, ctx) - damper_rate(bd.a, &ka, ctx);
        let f = bd.p - bd.k.component_mul(&d) - bd.c.component_mul(&dv);
        let tau = bd.pr - bd.kr.component_mul(&phi) - bd.cr.component_mul(&dw);
        self.last = (f, tau);
        loads.add(bd.b, f, tau);
        loads.add(bd.a, -f, -tau);
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let bd = self.bound.expect("bound");
        let (d, phi, _, _) = self.deflection(ctx, &bd);
        0.5 * (d.dot(&bd.k.component_mul(&d)) + phi.dot(&bd.kr.component_mul(&phi)))
            - bd.p.dot(&d)
            - bd.pr.dot(&phi)
    }
    fn signals(&self) -> Vec<SignalSpec> {
        ["x", "y", "z"]
            .iter()
            .map(|c| SignalSpec::new(format!("force.{c}"), "N"))
            .chain(["x", "y", "z"].iter().map(|c| SignalSpec::new(format!("moment.{c}"), "N m")))
            .collect()
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..3].copy_from_slice(self.last.0.as_slice());
        out[3..6].copy_from_slice(self.last.1.as_slice());
    }
}
