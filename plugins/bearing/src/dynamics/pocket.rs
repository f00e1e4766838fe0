//! Ball–pocket interaction (paper Eqs. 13–19), looping over all balls: ball j sits in pocket j,
//! a cylinder whose axis runs radially through the cage at azimuth 2πj/Z (pitch radius, mid
//! width). In the pocket frame the ball centre's offset across the axis gives the clearance
//! h = C_p/2 − √(r₁² + r₂²) (Eq. 14, C_p the diametral pocket clearance, notes §5.1) and the
//! direction m of the nearest wall. Above the composite roughness σ the film law
//! (`PocketHydrodynamics`, Brewe–Hamrock by default) gives the normal force from h, the
//! entrainment speed and ḣ, less the force of the film on the opposite wall (clearance
//! C_p/2 + ρ; our choice: the net film force then vanishes smoothly at the pocket centre instead
//! of flipping with the nearest-wall direction); below σ the Hertz contact K_bd (σ − h)^1.5 with damping adds to the
//! film force at σ, and friction μ_bc·F_contact opposes the sliding of the ball surface on the
//! wall (Eqs. 17–18). The forces act at the ball's surface point towards the wall, on the ball and
//! reversed on the cage (Eq. 19).

use super::power::Slot;
use super::{BoundBodies, PreparedDynamics, checked_cage, regularised};
use crate::broad_phase::{BroadPhase, PocketCandidates};
use crate::component_made::component_made_serde;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads};
use raceway_tribology::hertz::{HertzMethod, PointContact, effective_modulus};
use raceway_tribology::hydro::{PocketInput, cylindrical_pocket_radii};
use std::f64::consts::PI;
use std::sync::Arc;

#[derive(Clone, Debug)]
struct Bound {
    bodies: BoundBodies,
    /// pocket centres and axes in the cage frame
    centres: Vec<Vec3>,
    tangents: Vec<Vec3>,
    half_clearance: f64,
    half_d: f64,
    roughness: f64,
    stiffness: f64,
    effective_mass: f64,
    rx: f64,
    ry: f64,
    viscosity: f64,
    broad: PocketCandidates,
}

/// The ball–pocket element of a bearing (scene tag `ball_pocket_contact`), made by the
/// component bound to its bodies and sharing its prepared bearing.
#[derive(Debug)]
pub struct BallPocketContact {
    /// Element name.
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedDynamics>,
    /// Broad phase deciding which pockets need the narrow phase: brute force (the component's
    /// choice) or a parry3d BVH; both give the same forces.
    pub broad_phase: BroadPhase,
    bound: Bound,
    normal: Vec<f64>,
    orbital: Vec<f64>,
    /// each pocket's loss of the last evaluation (W, [`super::power`])
    loss: Vec<f64>,
    cage_load: [f64; 4],
    candidates: Vec<usize>,
}

component_made_serde!(BallPocketContact, "ball_pocket_contact", "with a `dynamics` table");

impl BallPocketContact {
    /// The pocket element of `bearing` on `bodies` (the component's constructor): checks the
    /// `dynamics.pocket` coefficients and the roughness, precomputes the pockets' Hertz contact.
    pub(crate) fn new(
        name: String,
        bearing: Arc<PreparedDynamics>,
        bodies: BoundBodies,
        broad_phase: BroadPhase,
    ) -> Result<Self, BuildError> {
        let g = bearing.geometry();
        let ps = &bearing.spec.pocket;
        let cage = checked_cage(
            &bearing,
            "pocket",
            [("friction", ps.friction), ("damping_ratio", ps.damping_ratio)],
        )?;
        let sigma = ps.roughness.value();
        if !(sigma > 0.0 && sigma < 0.5 * cage.pocket_clearance) {
            return Err(BuildError::at(
                "dynamics.pocket.roughness",
                "must be positive and below half the pocket clearance",
            ));
        }
        let z = g.ball_count;
        let (centres, tangents) = pocket_frames(z, 0.5 * g.pitch_diameter);
        let (rx, ry) = cylindrical_pocket_radii(g.ball_diameter, cage.pocket_clearance);
        let bm = &g.ball_material;
        let e = effective_modulus(
            bm.youngs_modulus.value(),
            bm.poisson_ratio,
            cage.material.youngs_modulus.value(),
            cage.material.poisson_ratio,
        );
        let stiffness = PointContact::new(rx, ry, e, HertzMethod::Exact)
            .map_err(|e| BuildError::at("cage", format!("ball–pocket Hertz contact: {e}")))?
            .stiffness;
        let mc = super::cage_inertia(g).map_or(f64::INFINITY, |(m, _, _)| m);
        let half_clearance = 0.5 * cage.pocket_clearance;
        let mut broad = PocketCandidates::new(broad_phase, &centres, g.ball_diameter, half_clearance);
        if ps.hydrodynamics.typetag_name() == "none" {
            broad.set_reach(sigma);
        }
        let bound = Bound {
            bodies,
            centres,
            tangents,
            half_clearance,
            half_d: 0.5 * g.ball_diameter,
            roughness: sigma,
            stiffness,
            effective_mass: g.ball_mass * mc / (g.ball_mass + mc),
            rx,
            ry,
            viscosity: g.lubricant.viscosity.value(),
            broad,
        };
        Ok(BallPocketContact {
            name,
            bearing,
            broad_phase,
            bound,
            normal: vec![0.0; z],
            orbital: vec![0.0; z],
            loss: vec![0.0; z],
            cage_load: [0.0; 4],
            candidates: Vec::with_capacity(z),
        })
    }
}

/// The pockets of a cage of `z` pockets on the pitch radius `rp`, in the cage frame: pocket j's
/// centre at azimuth 2πj/z (from +y towards +z) and its circumferential direction. Shared with
/// the roller bearing's pockets.
pub fn pocket_frames(z: usize, rp: f64) -> (Vec<Vec3>, Vec<Vec3>) {
    (0..z)
        .map(|j| {
            let (s, c) = (2.0 * PI * j as f64 / z as f64).sin_cos();
            (Vec3::new(0.0, rp * c, rp * s), Vec3::new(0.0, -s, c))
        })
        .unzip()
}

#[typetag::serde(name = "ball_pocket_contact")]
impl ForceElement for BallPocketContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let b = &mut self.bound;
        let ps = &self.bearing.spec.pocket;
        let cage = *ctx.rigid(b.bodies.cage);
        let rq = cage.orientation.to_rotation_matrix();
        let axis = rq * Vec3::x();
        let mut cage_force = Vec3::zeros();
        let mut cage_torque = Vec3::zeros();
        let v_reg = ps.friction_regularisation.value();
        self.normal.fill(0.0);
        self.loss.fill(0.0);
        for (j, &bi) in b.bodies.balls.iter().enumerate() {
            let ball = ctx.rigid(bi);
            let r = ball.position - cage.position;
            let v = ball.velocity - cage.velocity;
            let radial = r - axis * r.dot(&axis);
            let r2 = radial.norm_squared();
            self.orbital[j] = if r2 > 0.0 { radial.cross(&v).dot(&axis) / r2 } else { 0.0 };
        }
        // with a film law every ball is a candidate (the film acts at any clearance); with
        // contact only, the broad phase keeps the balls within the roughness of their wall
        self.candidates.clear();
        b.broad.candidates(ctx, &b.bodies.balls, &cage.orientation, &cage.position, &mut self.candidates);
        for &j in &self.candidates {
            let bi = b.bodies.balls[j];
            let ball = ctx.rigid(bi);
            let c = ball.position;
            let local = rq.transpose() * (c - cage.position) - b.centres[j];
            let (dx, dt) = (local.x, local.dot(&b.tangents[j]));
            let rho = (dx * dx + dt * dt).sqrt();
            if rho <= 0.0 {
                continue;
            }
            let h = b.half_clearance - rho;
            let m = rq * ((Vec3::x() * dx + b.tangents[j] * dt) / rho);
            let r_contact = m * b.half_d;
            let point = c + r_contact;
            let v_rel = ball.velocity + ball.angular_velocity.cross(&r_contact) - cage.point_velocity(&point);
            let v_t = v_rel - m * v_rel.dot(&m);
            let h_rate = -(ball.velocity - cage.point_velocity(&c)).dot(&m);
            // films on the near wall and on the opposite one (clearance C_p/2 + ρ): their
            // difference vanishes smoothly at the pocket centre, where the nearest-wall
            // direction is undefined
            let film_at = |h: f64, rate: f64| {
                ps.hydrodynamics
                    .force(&PocketInput {
                        rx: b.rx,
                        ry: b.ry,
                        viscosity: b.viscosity,
                        film_thickness: h.max(b.roughness),
                        entrainment_speed: 0.5 * v_t.norm(),
                        film_rate: rate,
                    })
                    .total()
            };
            let film = film_at(h, h_rate) - film_at(b.half_clearance + rho, -h_rate);
            let (mut contact, mut elastic) = (0.0, 0.0);
            if h < b.roughness {
                let delta = b.roughness - h;
                let root = delta.sqrt();
                let damping = 2.0 * ps.damping_ratio * (1.5 * b.stiffness * root * b.effective_mass).sqrt();
                elastic = b.stiffness * delta * root;
                contact = (elastic - damping * h_rate).max(0.0);
            }
            let normal = film + contact;
            self.normal[j] = normal;
            let sliding = regularised(&v_t, v_reg) * (ps.friction * contact);
            let force = -m * normal - sliding;
            // −F·v_rel less the Hertz energy's rate: the normal force's power on the closing rate
            // (m·v_rel = −ḣ) and the friction's on the sliding
            self.loss[j] = -(normal - elastic) * h_rate + sliding.dot(&v_t);
            loads.add(BodyRef::Rigid(bi), force, r_contact.cross(&force));
            cage_force -= force;
            cage_torque -= (point - cage.position).cross(&force);
        }
        loads.add(BodyRef::Rigid(b.bodies.cage), cage_force, cage_torque);
        self.cage_load = [cage_force.x, cage_force.y, cage_force.z, cage_torque.dot(&axis)];
        self.bearing.power.set(Slot::Pockets, self.loss.iter().sum());
    }

    /// Hertz potential 0.4 K_bd (σ − h)^2.5 of the pockets in contact (the films store nothing).
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let b = &self.bound;
        let cage = ctx.rigid(b.bodies.cage);
        let mut e = 0.0;
        for (j, &bi) in b.bodies.balls.iter().enumerate() {
            let local = cage.orientation.inverse_transform_vector(&(ctx.rigid(bi).position - cage.position))
                - b.centres[j];
            let h = b.half_clearance - local.x.hypot(local.dot(&b.tangents[j]));
            if h < b.roughness {
                let d = b.roughness - h;
                e += 0.4 * b.stiffness * d * d * d.sqrt();
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        let z = self.bearing.geometry().ball_count;
        let mut v = Vec::with_capacity(3 * z + 5);
        for j in 0..z {
            v.push(SignalSpec::new(format!("ball{j}.pocket_force"), "N"));
            v.push(SignalSpec::new(format!("ball{j}.orbital_speed"), "rad/s"));
            v.push(SignalSpec::new(format!("ball{j}.power_loss"), "W"));
        }
        for c in ["x", "y", "z"] {
            v.push(SignalSpec::new(format!("cage_force.{c}"), "N"));
        }
        v.push(SignalSpec::new("cage_torque", "N m"));
        v.push(SignalSpec::new("power_loss", "W"));
        v
    }

    fn write_signals(&self, out: &mut [f64]) {
        let z = self.normal.len();
        for j in 0..z {
            out[3 * j..3 * j + 3].copy_from_slice(&[self.normal[j], self.orbital[j], self.loss[j]]);
        }
        out[3 * z..3 * z + 4].copy_from_slice(&self.cage_load);
        out[3 * z + 4] = self.loss.iter().sum();
    }
}
