//! Roller end–flange contact, one element per bearing, looping over rollers and flanges.
//!
//! The flanges a design has: NU the outer ring's two, N the inner ring's two, NJ the outer ring's
//! two and the inner one carrying shaft thrust (`thrust_direction`), NUP the outer and inner
//! rings' two. A flange on side s (±1) of the roller is a cone about the ring axis; in the
//! meridian plane through the roller end's sphere centre E (the end sphere, or for a flat end the
//! corner torus's tube circle at its point facing the flange's ring: [`super::EndSphere`]) its
//! normal is n = (s cos φ_f, ∓ sin φ_f) (axial, radial; − for an inner-ring flange, whose contact
//! lies below the roller axis). The approach is δ = n·(E − E₀) − play, E₀ the end centre with
//! the roller at its nominal place (roller axis on the flange ring's raceway, centred axially),
//! play half the geometry's `half_play` per flange (so the quasi-static series contact closes at
//! the same inner-ring shift). Hertz Q = K δ^1.5 (the geometry's flange constants, exact
//! elliptic integrals) with damping 2ζ√(1.5 K √δ m), along −n through E (the gradient of
//! 0.4 K δ^2.5); the traction of the scene's `TractionLaw` at the contact point P = E + R_e n on
//! its slip, the mean Hertz pressure Q/(π a b) and the end–flange film (`dynamics.flange_film`,
//! Hamrock–Dowson by default). The traction's moment about the roller's radial axis is the skew
//! moment of the flanges.
//!
//! Signals per roller j (`NAME.flange.roller<j>.…`): `load` (N, all its flange contacts),
//! `skew_moment` (N m, about the radial direction through the roller centre), `slip_speed`
//! (m/s, the largest of its contacts).

use super::{PreparedRollerDynamics, RollerBodies, surface_speeds};
use crate::geometry::Design;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Kinematics, Loads};
use raceway_tribology::ehl::FilmInput;
use raceway_tribology::hertz::PointContact;
use raceway_tribology::traction::TractionInput;
use std::f64::consts::PI;
use std::sync::Arc;

/// One flange: its ring, the roller side it faces, its Hertz contact.
#[derive(Clone, Copy, Debug)]
struct Flange {
    inner: bool,
    side: f64,
    stiffness: f64,
    contact: PointContact,
}

/// The roller end–flange element (scene tag `roller_flange_contact`).
#[derive(Debug)]
pub struct RollerFlangeContact {
    /// Element name (`<bearing>.flange`).
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedRollerDynamics>,
    bodies: RollerBodies,
    flanges: Vec<Flange>,
    /// radius of the roller axis on each ring's raceway (inner, outer)
    axis_radius: (f64, f64),
    sin_cos: (f64, f64),
    play: f64,
    last: Vec<[f64; 3]>,
    ring_load: [f64; 6],
}

raceway_bearing::component_made_serde!(
    RollerFlangeContact,
    "roller_flange_contact",
    "cylindrical_roller_bearing",
    "with a `dynamics` table and flanges"
);

/// Where an end sphere stands against one flange.
struct EndContact {
    delta: f64,
    centre: Vec3,
    normal: Vec3,
    radial: Vec3,
}

impl RollerFlangeContact {
    /// The flange element of `bearing` on `bodies` (None: the geometry has no flanges).
    pub(crate) fn new(
        name: String,
        bearing: Arc<PreparedRollerDynamics>,
        bodies: RollerBodies,
        thrust: f64,
    ) -> Result<Option<Self>, BuildError> {
        let g = &bearing.geometry;
        let (Some(f), Some(_)) = (g.flange, bearing.end) else {
            return Ok(None);
        };
        let outer = |side| Flange { inner: false, side, stiffness: f.k_outer, contact: f.contacts.1 };
        let inner = |side| Flange { inner: true, side, stiffness: f.k_inner, contact: f.contacts.0 };
        let mut flanges = Vec::new();
        if g.design != Design::N {
            flanges.extend([outer(1.0), outer(-1.0)]);
        }
        match g.design {
            Design::NU => {}
            Design::N | Design::NUP => flanges.extend([inner(1.0), inner(-1.0)]),
            // the inner flange on side −s pushes the roller towards +s
            Design::NJ => flanges.extend(g.design.thrust_senses(thrust).iter().map(|s| inner(-s))),
        }
        let half_d = 0.5 * g.roller_diameter;
        let (ri, ro) = bearing.raceway_radii;
        let z = g.roller_count;
        Ok(Some(RollerFlangeContact {
            name,
            flanges,
            axis_radius: (ri + half_d, ro - half_d),
            sin_cos: f.angle.sin_cos(),
            play: 0.5 * f.half_play,
            last: vec![[0.0; 3]; z],
            ring_load: [0.0; 6],
            bodies,
            bearing,
        }))
    }

    /// The end sphere of `roller` against flange `f` of `ring` (None when on the ring axis).
    fn end_contact(&self, f: &Flange, roller: &Kinematics, ring: &Kinematics) -> Option<EndContact> {
        let end = self.bearing.end.expect("flanges need an end");
        let rm = ring.orientation.to_rotation_matrix();
        let axis = rm * Vec3::x();
        let a = roller.orientation * Vec3::x();
        let cl = rm.transpose() * (roller.position - ring.position);
        let rho_c = cl.y.hypot(cl.z);
        if rho_c <= 0.0 {
            return None;
        }
        let out = if f.inner { -1.0 } else { 1.0 };
        let towards = rm * Vec3::new(0.0, cl.y / rho_c, cl.z / rho_c) * out;
        let u = towards - a * a.dot(&towards);
        let u = if end.offset != 0.0 { u.normalize() * end.offset } else { Vec3::zeros() };
        let centre = roller.position + a * (f.side * end.axial) + u;
        let el = rm.transpose() * (centre - ring.position);
        let rho = el.y.hypot(el.z);
        let radial = rm * Vec3::new(0.0, el.y / rho, el.z / rho);
        let (sp, cp) = self.sin_cos;
        let (na, nr) = (f.side * cp, -out * sp);
        let rho_axis = if f.inner { self.axis_radius.0 } else { self.axis_radius.1 };
        let (x0, r0) = (f.side * end.axial, rho_axis + out * end.offset);
        let delta = na * (el.x - x0) + nr * (rho - r0) - self.play;
        Some(EndContact { delta, centre, normal: axis * na + radial * nr, radial })
    }
}

#[typetag::serde(name = "roller_flange_contact")]
impl ForceElement for RollerFlangeContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let bearing = self.bearing.clone();
        let g = &bearing.geometry;
        let dy = &bearing.spec;
        let end = bearing.end.expect("flanges need an end");
        let rings = [self.bodies.inner.kinematics(ctx), self.bodies.outer.kinematics(ctx)];
        let mut ring_loads = [(Vec3::zeros(), Vec3::zeros()); 2];
        let (eta, alpha) = (g.lubricant.viscosity.value(), g.lubricant.pressure_viscosity.value());
        let use_film = dy.traction.uses_film();
        for (j, &ri) in self.bodies.rollers.iter().enumerate() {
            let roller = *ctx.rigid(ri);
            let c = roller.position;
            self.last[j] = [0.0; 3];
            let mut force = Vec3::zeros();
            let mut torque = Vec3::zeros();
            for f in &self.flanges {
                let ring = &rings[usize::from(!f.inner)];
                let Some(ec) = self.end_contact(f, &roller, ring) else { continue };
                if ec.delta <= 0.0 {
                    continue;
                }
                let o = ring.position;
                let axis = ring.orientation * Vec3::x();
                let root = ec.delta.sqrt();
                let rate =
                    (roller.point_velocity(&ec.centre) - ring.point_velocity(&ec.centre)).dot(&ec.normal);
                let damping = 2.0 * dy.damping_ratio * (1.5 * f.stiffness * root * g.roller_mass).sqrt();
                let q = (f.stiffness * ec.delta * root + damping * rate).max(0.0);
                if q <= 0.0 {
                    continue;
                }
                let p = ec.centre + ec.normal * end.radius;
                let e1 = axis.cross(&ec.radial);
                let e2 = ec.normal.cross(&e1);
                let slip = roller.point_velocity(&p) - ring.point_velocity(&p);
                // entrainment relative to the contact point orbiting with the roller
                let rel = c - o;
                let rho2 = (rel - axis * rel.dot(&axis)).norm_squared();
                let orbit = if rho2 > 0.0 {
                    rel.cross(&(roller.velocity - ring.velocity)).dot(&axis) / rho2
                } else {
                    0.0
                };
                let (ur, uf) = surface_speeds(&roller, ring, o, axis, orbit, p, e1);
                let entrainment = 0.5 * (ur + uf).abs();
                let film = if use_film && entrainment > 0.0 {
                    dy.flange_film
                        .thickness(&FilmInput {
                            contact: f.contact,
                            load: q,
                            entrainment_speed: entrainment,
                            slide_roll_ratio: (ur - uf).abs() / entrainment,
                            viscosity: eta,
                            pressure_viscosity: alpha,
                        })
                        .central
                } else {
                    0.0
                };
                let (sa, sb) = f.contact.semi_axes(q);
                let input = TractionInput {
                    slip_velocity: [slip.dot(&e1), slip.dot(&e2)],
                    entrainment_speed: entrainment,
                    pressure: if sa * sb > 0.0 { q / (PI * sa * sb) } else { 0.0 },
                    film_thickness: film,
                };
                let [m1, m2] = dy.traction.coefficient(&input);
                let normal = -ec.normal * q;
                let traction = (e1 * m1 + e2 * m2) * q;
                force += normal + traction;
                let t = (ec.centre - c).cross(&normal) + (p - c).cross(&traction);
                torque += t;
                let k = usize::from(!f.inner);
                ring_loads[k].0 -= normal + traction;
                ring_loads[k].1 -= (ec.centre - o).cross(&normal) + (p - o).cross(&traction);
                self.last[j][0] += q;
                self.last[j][2] = self.last[j][2].max((slip - ec.normal * slip.dot(&ec.normal)).norm());
                self.last[j][1] += t.dot(&ec.radial);
            }
            loads.add(BodyRef::Rigid(ri), force, torque);
        }
        loads.add(self.bodies.inner.body, ring_loads[0].0, ring_loads[0].1);
        loads.add(self.bodies.outer.body, ring_loads[1].0, ring_loads[1].1);
        let (f, t) = (ring_loads[0].0 + ring_loads[1].0, ring_loads[0].1 + ring_loads[1].1);
        self.ring_load = [f.x, f.y, f.z, t.x, t.y, t.z];
    }

    /// Σ 0.4 K δ^2.5 over the touching flange contacts.
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let rings = [self.bodies.inner.kinematics(ctx), self.bodies.outer.kinematics(ctx)];
        let mut e = 0.0;
        for &ri in &self.bodies.rollers {
            let roller = ctx.rigid(ri);
            for f in &self.flanges {
                if let Some(ec) = self.end_contact(f, roller, &rings[usize::from(!f.inner)])
                    && ec.delta > 0.0
                {
                    e += 0.4 * f.stiffness * ec.delta * ec.delta * ec.delta.sqrt();
                }
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        let mut v = Vec::with_capacity(3 * self.last.len());
        for j in 0..self.last.len() {
            v.push(SignalSpec::new(format!("roller{j}.load"), "N"));
            v.push(SignalSpec::new(format!("roller{j}.skew_moment"), "N m"));
            v.push(SignalSpec::new(format!("roller{j}.slip_speed"), "m/s"));
        }
        v
    }

    fn write_signals(&self, out: &mut [f64]) {
        for (j, l) in self.last.iter().enumerate() {
            out[3 * j..3 * j + 3].copy_from_slice(l);
        }
    }
}
