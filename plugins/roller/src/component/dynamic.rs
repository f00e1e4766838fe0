//! The dynamic roller bearing's expansion: the rings as the dynamic ball bearing mounts them
//! (`raceway_bearing::component::RingMount`, `add_inner_ring`), every roller and the cage as
//! rigid bodies started from the quasi-static solution, and the contact elements.
//!
//! Initial state (roller j at azimuth ψ_j = 2πj/Z from +y towards +z, as in the quasi-static
//! model): the centre at ρ_j = r_o − D/2 + w_j from the outer ring's centre (w_j the
//! quasi-static shift towards the outer race), the axis tilted by β_j in the radial–axial plane,
//! orbiting at the cage speed ω_c and spinning about its own axis at −ω_c ρ_j/(D/2) (rolling
//! without slip on the outer race); the cage centred, pocket 0 on roller 0, at ω_c; the node at
//! the solution's ring displacement unless `initial.place_ring = false` or the model has a
//! displacement hint (a static start), for which the rollers are solved at that displacement.

use super::RollerBearingComponent;
use crate::dynamics::drag::RollerDrag;
use crate::dynamics::flange::RollerFlangeContact;
use crate::dynamics::pocket::RollerPocketContact;
use crate::dynamics::race::RollerRaceContact;
use crate::dynamics::{PreparedRollerDynamics, RollerBodies};
use raceway_bearing::component::{RingMount, add_inner_ring};
use raceway_bearing::dynamics::RingFrame;
use raceway_bearing::dynamics::race::Race;
use raceway_bearing::quasistatic::{Operating, RingDof};
use raceway_core::body::RigidBody;
use raceway_core::fem::material::Material;
use raceway_core::math::{Mat3, Quat, Vec3};
use raceway_core::model::{BodyRef, BuildError, ModelBuilder};
use raceway_tribology::hertz::effective_modulus;
use std::sync::Arc;

impl RollerBearingComponent {
    /// Expand into the dynamic bearing on `node_name`.
    pub(crate) fn build_dynamic(
        &self,
        b: &mut ModelBuilder,
        node_name: &str,
        prepared: Arc<PreparedRollerDynamics>,
    ) -> Result<(), BuildError> {
        let g = &prepared.geometry;
        let dy = &prepared.spec;
        if g.flange.is_none() || prepared.end.is_none() {
            return Err(BuildError::at(
                "geometry.flange",
                "a dynamic roller bearing guides its rollers axially on the flanges: give `flange` and `roller_end` in `geometry`",
            ));
        }
        let outer_ring = dy.outer_ring.clone().unwrap_or_else(|| "ground".into());
        let mount = RingMount::new(b, node_name, &outer_ring, "a roller bearing")?;
        let speed = self.quasistatic.speed.map_or(mount.speed, |s| s.value());
        let op = match mount.hint {
            Some(q) => Operating { speed, dofs: q.map(RingDof::Displacement) },
            None => self.operating(speed).map_err(|e| BuildError::at(&e.key, e.message))?,
        };
        let model = self.model().map_err(|e| BuildError::at(&e.key, e.message))?;
        let sol = model.solve(&op).map_err(|e| {
            BuildError::at(
                "quasistatic",
                format!("the initial state (the quasi-static solution at the `quasistatic` operating point) failed: {e}"),
            )
        })?;
        let (_, inner_ring) = add_inner_ring(b, &self.name, node_name, dy.inner_ring)?;
        if dy.initial.place_ring && mount.hint.is_none() {
            b.set_node_displacement(mount.flex, mount.node, &sol.ring_displacement);
        }
        let (_, ro) = prepared.raceway_radii;
        let half_d = 0.5 * g.roller_diameter;
        let (ia, it) = prepared.roller_inertia;
        let wc = sol.cage_speed;
        let mut rollers = Vec::with_capacity(g.roller_count);
        for (j, r) in sol.rollers.iter().enumerate() {
            let (sp, cp) = r.azimuth.sin_cos();
            let er = Vec3::new(0.0, cp, sp);
            let rho = ro - half_d + r.shift;
            let mut body = RigidBody::new(
                format!("{}_roller{j}", self.name),
                g.roller_mass,
                Mat3::from_diagonal(&Vec3::new(ia, it, it)),
            )
            .map_err(|e| BuildError::at("roller_material", e))?;
            let axis = (Vec3::x() + er * r.tilt).normalize();
            body.orientation = Quat::rotation_between(&Vec3::x(), &axis).unwrap_or_else(Quat::identity);
            body.position = mount.centre + er * rho;
            body.velocity = Vec3::new(0.0, -sp, cp) * (wc * rho);
            // inertial angular velocity ω_c x̂ + the spin about the roller axis; the state holds it in body axes
            let omega = Vec3::x() * wc + axis * (-wc * rho / half_d - wc * axis.x);
            body.angular_velocity = body.orientation.inverse_transform_vector(&omega);
            body.spinning = true;
            let BodyRef::Rigid(i) = b.add_rigid(body)? else {
                unreachable!("add_rigid returns a rigid body")
            };
            rollers.push(i);
        }
        let ci = &dy.cage.inertia;
        let (mc, ipc, idc) = (ci.mass.value(), ci.polar_inertia.value(), ci.diametral_inertia.value());
        let mut cage =
            RigidBody::new(format!("{}_cage", self.name), mc, Mat3::from_diagonal(&Vec3::new(ipc, idc, idc)))
                .map_err(|e| BuildError::at("dynamics.cage", e))?;
        cage.position = mount.centre;
        let phase = sol.rollers.first().map_or(0.0, |r| r.azimuth);
        cage.orientation = Quat::from_axis_angle(&Vec3::x_axis(), phase);
        cage.angular_velocity = Vec3::new(wc, 0.0, 0.0);
        cage.spinning = true;
        let BodyRef::Rigid(cage) = b.add_rigid(cage)? else { unreachable!("add_rigid returns a rigid body") };
        let bodies = RollerBodies {
            rollers,
            cage,
            inner: RingFrame { body: inner_ring, centre: mount.node_position },
            outer: RingFrame { body: mount.outer, centre: mount.node_position },
        };
        let cage_material = match &dy.cage.material {
            Some(m) => {
                let m = m.resolve().map_err(|e| BuildError::at("dynamics.cage.material", e))?;
                m.check().map_err(|e| BuildError::at("dynamics.cage.material", e))?;
                m
            }
            None => g.roller_material,
        };
        let rm: &Material = &g.roller_material;
        let e_cage = effective_modulus(
            rm.youngs_modulus.value(),
            rm.poisson_ratio,
            cage_material.youngs_modulus.value(),
            cage_material.poisson_ratio,
        );
        let n = &self.name;
        let p = &prepared;
        b.add_element(Box::new(RollerRaceContact::new(
            format!("{n}.inner_race"),
            Race::Inner,
            p.clone(),
            bodies.clone(),
        )?));
        b.add_element(Box::new(RollerRaceContact::new(
            format!("{n}.outer_race"),
            Race::Outer,
            p.clone(),
            bodies.clone(),
        )?));
        if let Some(f) = RollerFlangeContact::new(
            format!("{n}.flange"),
            p.clone(),
            bodies.clone(),
            self.thrust_direction.sense(),
        )? {
            b.add_element(Box::new(f));
        }
        b.add_element(Box::new(RollerPocketContact::new(
            format!("{n}.pockets"),
            p.clone(),
            bodies.clone(),
            e_cage,
        )?));
        b.add_element(Box::new(RollerDrag::new(format!("{n}.drag"), p.clone(), bodies)?));
        Ok(())
    }
}
