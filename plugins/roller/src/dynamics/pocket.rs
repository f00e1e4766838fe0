//! Roller–pocket contact, one element per bearing: roller j sits in pocket j of the cage, whose
//! walls are planes normal to the cage's circumferential direction t_j at azimuth 2πj/Z, the
//! pocket `cage.pocket_clearance` wider than the roller. Both ends of the roller's effective
//! length (x = ±l/2 on its axis) are checked, each standing for half the length. At a point's
//! offset u along t_j:
//!
//! - film (`dynamics.pocket.film = "martin"`, default): the isoviscous-rigid film of a cylinder
//!   (R = D/2) on a plane over l/2, F = 4.9 η0 ũ R (l/2)/h (Martin;
//!   `raceway_tribology::hydro::rigid_cylinder_wedge_force`), on the near wall
//!   (h = C_p/2 − |u|) less the far one (h = C_p/2 + |u|), as the ball pockets do: the net film
//!   vanishes smoothly at the pocket centre; h is floored at `film_floor` (0.1414 µm), ũ is half
//!   the roller surface's sliding speed on the wall (the wall does not move in its own frame);
//! - contact where the wall is reached (δ = |u| − C_p/2 > 0): a line contact of length l/2 (the
//!   scaled Palmgren law K = 0.3543 E′ (l/2)^(8/9) of roller on cage material), force K δ^(10/9)
//!   with damping 2ζ√(k m_eff), the gradient of K (9/19) δ^(19/9), and friction μ·F_n against
//!   the sliding of the roller surface on the wall.
//!
//! The forces act along −sign(u) t_j through the axis point, on the roller and reversed on the
//! cage. Checking two points also resists the roller's skew in its pocket.
//!
//! Signals per roller j (`NAME.pockets.roller<j>.…`): `pocket_force` (N, the normal force of
//! both ends, film and contact), `orbital_speed` (rad/s, about the cage axis), `azimuth` (rad, from +y towards +z
//! about the cage centre); then the rollers' force and torque on the cage (`cage_force.x|y|z`,
//! `cage_torque`) and `cage_speed` (rad/s, the cage's angular velocity about its axis).

use super::RollerPocketFilm;
use super::{PreparedRollerDynamics, RollerBodies};
use raceway_bearing::dynamics::pocket::pocket_frames;
use raceway_bearing::dynamics::regularised;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads};
use raceway_tribology::hertz::line_contact_stiffness;
use raceway_tribology::hydro::rigid_cylinder_wedge_force;
use std::sync::Arc;

/// The roller–pocket element (scene tag `roller_pocket_contact`).
#[derive(Debug)]
pub struct RollerPocketContact {
    /// Element name (`<bearing>.pockets`).
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedRollerDynamics>,
    bodies: RollerBodies,
    centres: Vec<Vec3>,
    tangents: Vec<Vec3>,
    half_clearance: f64,
    half_d: f64,
    half_l: f64,
    stiffness: f64,
    effective_mass: f64,
    viscosity: f64,
    normal: Vec<f64>,
    orbital: Vec<f64>,
    azimuth: Vec<f64>,
    cage_load: [f64; 5],
}

raceway_bearing::component_made_serde!(
    RollerPocketContact,
    "roller_pocket_contact",
    "cylindrical_roller_bearing",
    "with a `dynamics` table"
);

impl RollerPocketContact {
    /// The pocket element of `bearing` on `bodies`; `cage_modulus` is E′ of roller on cage.
    pub(crate) fn new(
        name: String,
        bearing: Arc<PreparedRollerDynamics>,
        bodies: RollerBodies,
        cage_modulus: f64,
    ) -> Result<Self, BuildError> {
        let g = &bearing.geometry;
        let ps = &bearing.spec.pocket;
        for (key, v) in [("friction", ps.friction), ("damping_ratio", ps.damping_ratio)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(BuildError::at(&format!("dynamics.pocket.{key}"), "must not be negative"));
            }
        }
        let floor = ps.film_floor.value();
        if !(floor > 0.0 && floor.is_finite()) {
            return Err(BuildError::at("dynamics.pocket.film_floor", "must be positive"));
        }
        let Some(cp) = g.cage.pocket_clearance else {
            return Err(BuildError::at(
                "cage.pocket_clearance",
                "a dynamic roller bearing needs the pocket clearance (`cage = { pocket_clearance = \"0.2 mm\" }`)",
            ));
        };
        let z = g.roller_count;
        let (centres, tangents) = pocket_frames(z, 0.5 * g.pitch_diameter);
        let mc = bearing.spec.cage.inertia.mass.value();
        let m = g.roller_mass;
        Ok(RollerPocketContact {
            name,
            centres,
            tangents,
            half_clearance: 0.5 * cp.value(),
            half_d: 0.5 * g.roller_diameter,
            half_l: 0.5 * g.roller_length,
            stiffness: line_contact_stiffness(cage_modulus, 0.5 * g.roller_length),
            effective_mass: m * mc / (m + mc),
            viscosity: g.lubricant.viscosity.value(),
            normal: vec![0.0; z],
            orbital: vec![0.0; z],
            azimuth: vec![0.0; z],
            cage_load: [0.0; 5],
            bodies,
            bearing,
        })
    }

    /// Penetration of the axis point at `x` of roller `j` into its pocket wall: (δ, wall
    /// direction in the cage frame's inertial axes, the point).
    #[inline]
    fn wall(
        &self,
        j: usize,
        roller: &raceway_core::model::Kinematics,
        cage: &raceway_core::model::Kinematics,
        x: f64,
    ) -> (f64, Vec3, Vec3) {
        let rq = cage.orientation;
        let p = roller.position + roller.orientation * Vec3::x() * x;
        let local = rq.inverse_transform_vector(&(p - cage.position)) - self.centres[j];
        let u = local.dot(&self.tangents[j]);
        let dir = rq * self.tangents[j] * u.signum();
        (u.abs() - self.half_clearance, dir, p)
    }
}

#[typetag::serde(name = "roller_pocket_contact")]
impl ForceElement for RollerPocketContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let ps = self.bearing.spec.pocket;
        let cage = *ctx.rigid(self.bodies.cage);
        let axis = cage.orientation * Vec3::x();
        let v_reg = ps.friction_regularisation.value();
        let mut cage_force = Vec3::zeros();
        let mut cage_torque = Vec3::zeros();
        for (j, &ri) in self.bodies.rollers.iter().enumerate() {
            let roller = *ctx.rigid(ri);
            let r = roller.position - cage.position;
            let v = roller.velocity - cage.velocity;
            let radial = r - axis * r.dot(&axis);
            let r2 = radial.norm_squared();
            self.orbital[j] = if r2 > 0.0 { radial.cross(&v).dot(&axis) / r2 } else { 0.0 };
            // azimuth from +y towards +z, as the quasi-static model counts it
            self.azimuth[j] = radial.z.atan2(radial.y);
            self.normal[j] = 0.0;
            for x in [-self.half_l, self.half_l] {
                let (delta, m, p) = self.wall(j, &roller, &cage, x);
                let point = p + m * self.half_d;
                let slide = roller.point_velocity(&point) - cage.point_velocity(&point);
                let slide_t = slide - m * slide.dot(&m);
                let film = match ps.film {
                    RollerPocketFilm::None => 0.0,
                    RollerPocketFilm::Martin => {
                        let u = 0.5 * slide_t.norm();
                        let floor = ps.film_floor.value();
                        let f = |h: f64| {
                            rigid_cylinder_wedge_force(
                                self.half_d,
                                self.half_l,
                                self.viscosity,
                                u,
                                h.max(floor),
                            )
                        };
                        f(-delta) - f(2.0 * self.half_clearance + delta)
                    }
                };
                let mut fn_ = 0.0;
                if delta > 0.0 {
                    let d19 = delta.powf(1.0 / 9.0);
                    let k_lin = 10.0 / 9.0 * self.stiffness * d19;
                    let rate = (roller.point_velocity(&p) - cage.point_velocity(&p)).dot(&m);
                    let damping = 2.0 * ps.damping_ratio * (k_lin * self.effective_mass).sqrt();
                    fn_ = (self.stiffness * delta * d19 + damping * rate).max(0.0);
                }
                if fn_ <= 0.0 && film == 0.0 {
                    continue;
                }
                let normal = -m * (fn_ + film);
                let friction = -regularised(&slide_t, v_reg) * (ps.friction * fn_);
                self.normal[j] += fn_ + film;
                let c = roller.position;
                loads.add(
                    BodyRef::Rigid(ri),
                    normal + friction,
                    (p - c).cross(&normal) + (point - c).cross(&friction),
                );
                cage_force -= normal + friction;
                cage_torque -= (p - cage.position).cross(&normal) + (point - cage.position).cross(&friction);
            }
        }
        loads.add(BodyRef::Rigid(self.bodies.cage), cage_force, cage_torque);
        self.cage_load = [
            cage_force.x,
            cage_force.y,
            cage_force.z,
            cage_torque.dot(&axis),
            cage.angular_velocity.dot(&axis),
        ];
    }

    /// Σ K (9/19) δ^(19/9) over the touching roller ends.
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let cage = ctx.rigid(self.bodies.cage);
        let mut e = 0.0;
        for (j, &ri) in self.bodies.rollers.iter().enumerate() {
            for x in [-self.half_l, self.half_l] {
                let (d, _, _) = self.wall(j, ctx.rigid(ri), cage, x);
                if d > 0.0 {
                    e += self.stiffness * 9.0 / 19.0 * d.powf(19.0 / 9.0);
                }
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        let z = self.normal.len();
        let mut v = Vec::with_capacity(3 * z + 5);
        for j in 0..z {
            v.push(SignalSpec::new(format!("roller{j}.pocket_force"), "N"));
            v.push(SignalSpec::new(format!("roller{j}.orbital_speed"), "rad/s"));
            v.push(SignalSpec::new(format!("roller{j}.azimuth"), "rad"));
        }
        for c in ["x", "y", "z"] {
            v.push(SignalSpec::new(format!("cage_force.{c}"), "N"));
        }
        v.push(SignalSpec::new("cage_torque", "N m"));
        v.push(SignalSpec::new("cage_speed", "rad/s"));
        v
    }

    fn write_signals(&self, out: &mut [f64]) {
        let z = self.normal.len();
        for j in 0..z {
            out[3 * j..3 * j + 3].copy_from_slice(&[self.normal[j], self.orbital[j], self.azimuth[j]]);
        }
        out[3 * z..3 * z + 5].copy_from_slice(&self.cage_load);
    }
}
