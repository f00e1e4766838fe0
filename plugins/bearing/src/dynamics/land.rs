//! Cage–guide-land interaction (paper Eqs. 20–29). The cage's guide surface (its outside
//! diameter for an outer-ring-guided cage, its bore for an inner-ring-guided one) is cut into
//! axial strips (Eq. 22). For each strip, the eccentricity of the strip's circle centre from the
//! guiding ring's axis, in the plane normal to that axis, gives the local clearance (Eqs. 24–26).
//! Where the strip clears the land, the film law (`LandHydrodynamics`, the short journal bearing
//! of notes §5.2 by default) gives the force of the whole land at that eccentricity, weighted by
//! the strip's share of the parabolic axial pressure profile; where it touches (δ = e − c > 0),
//! the line contact K_k δ^(10/9) (Eq. 27, K_k for the strip length, notes §5.3) with damping, and
//! friction μ_cr·F_n against the sliding of cage and ring surfaces (Eq. 28), sum on the cage and,
//! reversed, on the ring (Eq. 29).

use super::power::{Slot, drive_speed};
use super::{BoundBodies, Guide, PreparedDynamics, checked_cage, regularised};
use crate::component_made::component_made_serde;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads};
use raceway_tribology::hertz::{effective_modulus, line_contact_stiffness};
use raceway_tribology::hydro::LandInput;
use std::sync::Arc;

#[derive(Clone, Debug)]
struct Bound {
    bodies: BoundBodies,
    outer: bool,
    radius: f64,
    width: f64,
    clearance: f64,
    /// axial positions of the strip centres in the cage frame, and their film weights
    strips: Vec<(f64, f64)>,
    stiffness: f64,
    cage_mass: f64,
    viscosity: f64,
}

/// The cage–land element of a bearing (scene tag `cage_land_contact`), made by the component
/// bound to its bodies and sharing its prepared bearing.
#[derive(Debug)]
pub struct CageLandContact {
    /// Element name.
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedDynamics>,
    bound: Bound,
    /// the signals of the last evaluation
    last: [f64; 10],
}

component_made_serde!(CageLandContact, "cage_land_contact", "with a `dynamics` table");

impl CageLandContact {
    /// The land element of `bearing` on `bodies` (the component's constructor): checks the
    /// `dynamics.land` table, cuts the guide surface into strips.
    pub(crate) fn new(
        name: String,
        bearing: Arc<PreparedDynamics>,
        bodies: BoundBodies,
    ) -> Result<Self, BuildError> {
        let g = bearing.geometry();
        let ls = &bearing.spec.land;
        let cage =
            checked_cage(&bearing, "land", [("friction", ls.friction), ("damping_ratio", ls.damping_ratio)])?;
        if !(1..=100).contains(&ls.strips) {
            return Err(BuildError::at("dynamics.land.strips", "use 1 to 100 strips"));
        }
        let outer = ls.guide == Guide::Outer;
        let radius = 0.5 * if outer { cage.outer_diameter } else { cage.inner_diameter };
        let n = ls.strips;
        let h = 2.0 / n as f64;
        let strips = (0..n)
            .map(|k| {
                let (a, b) = (-1.0 + k as f64 * h, -1.0 + (k + 1) as f64 * h);
                (0.25 * (a + b) * cage.width, film_share(a, b))
            })
            .collect();
        let rm = &g.race_material;
        let e = effective_modulus(
            cage.material.youngs_modulus.value(),
            cage.material.poisson_ratio,
            rm.youngs_modulus.value(),
            rm.poisson_ratio,
        );
        let cage_mass = super::cage_inertia(g).map_or(1.0, |(m, _, _)| m);
        let bound = Bound {
            bodies,
            outer,
            radius,
            width: cage.width,
            clearance: 0.5 * cage.guide_clearance,
            strips,
            stiffness: line_contact_stiffness(e, cage.width / n as f64),
            cage_mass,
            viscosity: g.lubricant.viscosity.value(),
        };
        Ok(CageLandContact { name, bearing, bound, last: [0.0; 10] })
    }
}

/// Share of ∫(L²/4 − z²)dz over [z0, z1] of the whole width (ξ = 2z/L ∈ [−1, 1]).
fn film_share(xi0: f64, xi1: f64) -> f64 {
    let cum = |x: f64| 0.75 * (x - x * x * x / 3.0);
    cum(xi1) - cum(xi0)
}

#[typetag::serde(name = "cage_land_contact")]
impl ForceElement for CageLandContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let b = &self.bound;
        let ls = &self.bearing.spec.land;
        let cage = *ctx.rigid(b.bodies.cage);
        let ring_frame = if b.outer { b.bodies.outer } else { b.bodies.inner };
        let ring = ring_frame.kinematics(ctx);
        let axis = ring.orientation * Vec3::x();
        // inertial (non-spinning) axes of the land plane
        let e1 = (Vec3::y() - axis * axis.y).normalize();
        let e2 = axis.cross(&e1);
        let cage_axis = cage.orientation * Vec3::x();
        let (w_cage, w_ring) = (cage.angular_velocity.dot(&axis), ring.angular_velocity.dot(&axis));
        let v_reg = ls.friction_regularisation.value();
        let mut force = Vec3::zeros();
        let mut torque = Vec3::zeros();
        let mut contact_total = 0.0;
        // Σ K δ^(10/9) δ̇: the rate of the line contacts' stored energy
        let mut elastic_power = 0.0;
        let mut eps_max: f64 = 0.0;
        for &(x, share) in &b.strips {
            let centre = cage.position + cage_axis * x;
            let rel = centre - ring.position;
            let ecc = rel - axis * rel.dot(&axis);
            let vrel = cage.point_velocity(&centre) - ring.velocity;
            let ecc_rate = vrel - axis * vrel.dot(&axis);
            let e = [ecc.dot(&e1), ecc.dot(&e2)];
            let e_dot = [ecc_rate.dot(&e1), ecc_rate.dot(&e2)];
            let (eps, eps_rate, phi, whirl) = LandInput::polar(e, e_dot, b.clearance);
            eps_max = eps_max.max(eps);
            let (sp, cp) = phi.sin_cos();
            let dir = e1 * cp + e2 * sp;
            let film = ls.hydrodynamics.force(&LandInput {
                radius: b.radius,
                width: b.width,
                clearance: b.clearance,
                viscosity: b.viscosity,
                eccentricity_ratio: eps,
                eccentricity_rate: eps_rate,
                whirl_speed: whirl,
                journal_speed: w_cage,
                bearing_speed: w_ring,
            });
            let [fy, fz] = film.cartesian(phi);
            let f_film = (e1 * fy + e2 * fz) * share;
            force += f_film;
            torque += (centre - cage.position).cross(&f_film) + axis * (film.drag_torque * share);
            let delta = (eps - 1.0) * b.clearance;
            if delta > 0.0 {
                let k_lin = 10.0 / 9.0 * b.stiffness * delta.powf(1.0 / 9.0);
                let damping = 2.0 * ls.damping_ratio * (k_lin * b.cage_mass).sqrt();
                let fn_ = (b.stiffness * delta.powf(10.0 / 9.0) + damping * eps_rate * b.clearance).max(0.0);
                contact_total += fn_;
                elastic_power += b.stiffness * delta.powf(10.0 / 9.0) * eps_rate * b.clearance;
                let point = if b.outer { centre + dir * b.radius } else { centre - dir * b.radius };
                let slide = cage.point_velocity(&point) - ring.point_velocity(&point);
                let slide_t = slide - dir * slide.dot(&dir);
                let f = -dir * fn_ - regularised(&slide_t, v_reg) * (ls.friction * fn_);
                force += f;
                torque += (point - cage.position).cross(&f);
            }
        }
        loads.add(BodyRef::Rigid(b.bodies.cage), force, torque);
        // the same loads, reversed, on the ring (torque about the ring centre)
        let arm = cage.position - ring.position;
        loads.add(ring_frame.body, -force, -(torque + arm.cross(&force)));
        // power of the loads on cage and ring: F·(v_c − v_r − ω_r × arm) + T·(ω_c − ω_r)
        let power = force.dot(&(cage.velocity - ring.velocity - ring.angular_velocity.cross(&arm)))
            + torque.dot(&(cage.angular_velocity - ring.angular_velocity));
        let loss = -power - elastic_power;
        let spin_torque = -(torque + arm.cross(&force)).dot(&axis);
        let drive = -spin_torque * drive_speed(ctx, ring_frame.body);
        let ledger = &self.bearing.power;
        ledger.set(Slot::Land, loss);
        ledger.set(Slot::LandDrive, drive);
        let driven = matches!(ring_frame.body, BodyRef::Attached(_));
        ledger.set(Slot::LandTorque, if driven { spin_torque } else { 0.0 });
        let c = cage.position - ring.position;
        let c = c - axis * c.dot(&axis);
        self.last = [
            force.dot(&e1),
            force.dot(&e2),
            contact_total,
            eps_max,
            c.dot(&e1),
            c.dot(&e2),
            w_cage,
            torque.dot(&axis),
            loss,
            drive,
        ];
    }

    /// Line-contact potential K·(9/19)·δ^(19/9) of the strips in contact.
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let b = &self.bound;
        let cage = ctx.rigid(b.bodies.cage);
        let ring = if b.outer { b.bodies.outer } else { b.bodies.inner }.kinematics(ctx);
        let axis = ring.orientation * Vec3::x();
        let cage_axis = cage.orientation * Vec3::x();
        let mut e = 0.0;
        for &(x, _) in &b.strips {
            let rel = cage.position + cage_axis * x - ring.position;
            let delta = (rel - axis * rel.dot(&axis)).norm() - b.clearance;
            if delta > 0.0 {
                e += b.stiffness * 9.0 / 19.0 * delta.powf(19.0 / 9.0);
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        vec![
            SignalSpec::new("force.y", "N"),
            SignalSpec::new("force.z", "N"),
            SignalSpec::new("contact_force", "N"),
            SignalSpec::new("eccentricity_ratio", "1"),
            SignalSpec::new("cage_centre.y", "m"),
            SignalSpec::new("cage_centre.z", "m"),
            SignalSpec::new("cage_speed", "rad/s"),
            SignalSpec::new("torque", "N m"),
            SignalSpec::new("power_loss", "W"),
            SignalSpec::new("drive_power", "W"),
        ]
    }

    fn write_signals(&self, out: &mut [f64]) {
        out[..10].copy_from_slice(&self.last);
    }
}
