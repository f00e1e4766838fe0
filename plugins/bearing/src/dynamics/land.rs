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
//!
//! [`LandGuide`] is the land itself (strips, contact, film, the loads on cage and ring), shared
//! with the roller bearing's land element; [`CageLandContact`] is the ball bearing's element
//! around it (its bodies, its power ledger, its signals).

use super::power::{Slot, drive_speed};
use super::{BoundBodies, Guide, LandSpec, PreparedDynamics, RingFrame, checked_cage, regularised};
use crate::component_made::component_made_serde;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Kinematics, Loads};
use raceway_tribology::hertz::line_contact_stiffness;
use raceway_tribology::hydro::LandInput;
use std::sync::Arc;

/// A cage's guide land cut into axial strips (shared by the ball and roller bearings' land
/// elements): where it is, its film inputs and its contact.
#[derive(Clone, Debug)]
pub struct LandGuide {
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

/// The loads of a land on its cage and ring at one evaluation, and what the elements report.
#[derive(Clone, Copy, Debug)]
pub struct LandLoads {
    /// Force on the cage (N; the ring takes it reversed).
    pub force: Vec3,
    /// Torque on the cage about its centre (N m).
    pub torque: Vec3,
    /// Sum of the strips' contact forces (N).
    pub contact: f64,
    /// Largest strip eccentricity ratio.
    pub eccentricity_ratio: f64,
    /// The land plane's inertial axes (normal to the ring axis).
    pub axes: [Vec3; 2],
    /// The cage centre's offset from the ring axis in that plane (m).
    pub cage_centre: [f64; 2],
    /// Cage spin about the ring axis (rad/s).
    pub cage_speed: f64,
    /// Torque on the cage about the ring axis (N m).
    pub axial_torque: f64,
    /// Power lost in the film and the contacts (W, positive).
    pub loss: f64,
    /// Torque of the land on the ring about its axis (N m).
    pub ring_torque: f64,
}

impl LandLoads {
    /// The values of [`land_signals`], with the drive power `drive` (W).
    pub fn signals(&self, drive: f64) -> [f64; 10] {
        let [e1, e2] = self.axes;
        [
            self.force.dot(&e1),
            self.force.dot(&e2),
            self.contact,
            self.eccentricity_ratio,
            self.cage_centre[0],
            self.cage_centre[1],
            self.cage_speed,
            self.axial_torque,
            self.loss,
            drive,
        ]
    }
}

impl LandGuide {
    /// The guide land: `outer` for the outer ring's land; `radius` of the cage's guide surface,
    /// its `width`, the `diametral_clearance`, `strips` axial strips, E′ of cage on ring, the
    /// cage mass (for the contact damping) and the lubricant viscosity. `spec`'s coefficients
    /// and strip count are checked (keys `dynamics.land.…`).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        spec: &LandSpec,
        outer: bool,
        radius: f64,
        width: f64,
        diametral_clearance: f64,
        e_prime: f64,
        cage_mass: f64,
        viscosity: f64,
    ) -> Result<Self, BuildError> {
        for (key, v) in [("friction", spec.friction), ("damping_ratio", spec.damping_ratio)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(BuildError::at(&format!("dynamics.land.{key}"), "must not be negative"));
            }
        }
        if !(1..=100).contains(&spec.strips) {
            return Err(BuildError::at("dynamics.land.strips", "use 1 to 100 strips"));
        }
        let n = spec.strips;
        let h = 2.0 / n as f64;
        let strips = (0..n)
            .map(|k| {
                let (a, b) = (-1.0 + k as f64 * h, -1.0 + (k + 1) as f64 * h);
                (0.25 * (a + b) * width, film_share(a, b))
            })
            .collect();
        Ok(LandGuide {
            outer,
            radius,
            width,
            clearance: 0.5 * diametral_clearance,
            strips,
            stiffness: line_contact_stiffness(e_prime, width / n as f64),
            cage_mass,
            viscosity,
        })
    }

    /// The guiding ring of the `inner` and `outer` rings.
    pub fn ring(&self, inner: RingFrame, outer: RingFrame) -> RingFrame {
        if self.outer { outer } else { inner }
    }

    /// Evaluate the land between the rigid-body `cage` and `ring` and add its loads to both.
    pub fn apply(
        &self,
        spec: &LandSpec,
        ctx: &Context,
        cage_body: usize,
        ring_frame: RingFrame,
        loads: &mut Loads,
    ) -> LandLoads {
        let b = self;
        let ls = spec;
        let cage = *ctx.rigid(cage_body);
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
        loads.add(BodyRef::Rigid(cage_body), force, torque);
        // the same loads, reversed, on the ring (torque about the ring centre)
        let arm = cage.position - ring.position;
        loads.add(ring_frame.body, -force, -(torque + arm.cross(&force)));
        // power of the loads on cage and ring: F·(v_c − v_r − ω_r × arm) + T·(ω_c − ω_r)
        let power = force.dot(&(cage.velocity - ring.velocity - ring.angular_velocity.cross(&arm)))
            + torque.dot(&(cage.angular_velocity - ring.angular_velocity));
        let c = arm - axis * arm.dot(&axis);
        LandLoads {
            force,
            torque,
            contact: contact_total,
            eccentricity_ratio: eps_max,
            axes: [e1, e2],
            cage_centre: [c.dot(&e1), c.dot(&e2)],
            cage_speed: w_cage,
            axial_torque: torque.dot(&axis),
            loss: -power - elastic_power,
            ring_torque: -(torque + arm.cross(&force)).dot(&axis),
        }
    }

    /// Line-contact potential K·(9/19)·δ^(19/9) of the strips in contact.
    pub fn potential_energy(&self, ctx: &Context, cage: &Kinematics, ring_frame: RingFrame) -> f64 {
        let ring = ring_frame.kinematics(ctx);
        let axis = ring.orientation * Vec3::x();
        let cage_axis = cage.orientation * Vec3::x();
        let mut e = 0.0;
        for &(x, _) in &self.strips {
            let rel = cage.position + cage_axis * x - ring.position;
            let delta = (rel - axis * rel.dot(&axis)).norm() - self.clearance;
            if delta > 0.0 {
                e += self.stiffness * 9.0 / 19.0 * delta.powf(19.0 / 9.0);
            }
        }
        e
    }
}

/// The cage–land element of a bearing (scene tag `cage_land_contact`), made by the component
/// bound to its bodies and sharing its prepared bearing.
#[derive(Debug)]
pub struct CageLandContact {
    /// Element name.
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedDynamics>,
    bodies: BoundBodies,
    guide: LandGuide,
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
        let outer = ls.guide.unwrap_or_default() == Guide::Outer;
        let radius = 0.5 * if outer { cage.outer_diameter } else { cage.inner_diameter };
        let rm = &g.race_material;
        let e = raceway_tribology::hertz::effective_modulus(
            cage.material.youngs_modulus.value(),
            cage.material.poisson_ratio,
            rm.youngs_modulus.value(),
            rm.poisson_ratio,
        );
        let cage_mass = super::cage_inertia(g).map_or(1.0, |(m, _, _)| m);
        let guide = LandGuide::new(
            ls,
            outer,
            radius,
            cage.width,
            cage.guide_clearance,
            e,
            cage_mass,
            g.lubricant.viscosity.value(),
        )?;
        Ok(CageLandContact { name, bearing, bodies, guide, last: [0.0; 10] })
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
        let ring_frame = self.guide.ring(self.bodies.inner, self.bodies.outer);
        let l = self.guide.apply(&self.bearing.spec.land, ctx, self.bodies.cage, ring_frame, loads);
        let drive = -l.ring_torque * drive_speed(ctx, ring_frame.body);
        let ledger = &self.bearing.power;
        ledger.set(Slot::Land, l.loss);
        ledger.set(Slot::LandDrive, drive);
        let driven = matches!(ring_frame.body, BodyRef::Attached(_));
        ledger.set(Slot::LandTorque, if driven { l.ring_torque } else { 0.0 });
        self.last = l.signals(drive);
    }

    /// Line-contact potential K·(9/19)·δ^(19/9) of the strips in contact.
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let ring_frame = self.guide.ring(self.bodies.inner, self.bodies.outer);
        self.guide.potential_energy(ctx, ctx.rigid(self.bodies.cage), ring_frame)
    }

    /// The land's signals (shared with the roller bearing's land element).
    fn signals(&self) -> Vec<SignalSpec> {
        land_signals()
    }

    fn write_signals(&self, out: &mut [f64]) {
        out[..10].copy_from_slice(&self.last);
    }
}

/// The signals of a land element, in the order of [`LandLoads::signals`].
pub fn land_signals() -> Vec<SignalSpec> {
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
