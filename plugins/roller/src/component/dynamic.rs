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
use crate::dynamics::land::RollerCageLand;
use crate::dynamics::pocket::RollerPocketContact;
use crate::dynamics::race::RollerRaceContact;
use crate::dynamics::{PreparedRollerDynamics, RollerBodies};
use crate::geometry::CageGuidance;
use raceway_bearing::component::{RingMount, add_inner_ring, declare};
use raceway_bearing::dynamics::race::Race;
use raceway_bearing::dynamics::{Guide, RingFrame};
use raceway_bearing::quasistatic::{Operating, RingDof};
use raceway_core::body::RigidBody;
use raceway_core::fem::material::Material;
use raceway_core::math::{Mat3, Quat, Vec3};
use raceway_core::model::{BodyRef, BuildError, Declarations, ModelBuilder, SectionDecl, SectionItem};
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
        let outer_land = match g.cage.guidance {
            CageGuidance::Roller => None,
            CageGuidance::InnerLand => Some(false),
            CageGuidance::OuterLand => Some(true),
        };
        match (outer_land, dy.land.guide) {
            (Some(outer), Some(guide)) if outer != (guide == Guide::Outer) => {
                return Err(BuildError::at(
                    "dynamics.land.guide",
                    "must name the ring of `cage.guidance` (or be left out: the guidance decides)",
                ));
            }
            (None, Some(_)) => {
                return Err(BuildError::at(
                    "dynamics.land.guide",
                    "the cage is roller-guided (`cage.guidance = \"roller\"`): it has no land",
                ));
            }
            _ => {}
        }
        if let Some(outer) = outer_land {
            let ring = &g.race_material;
            let e_land = effective_modulus(
                cage_material.youngs_modulus.value(),
                cage_material.poisson_ratio,
                ring.youngs_modulus.value(),
                ring.poisson_ratio,
            );
            b.add_element(Box::new(RollerCageLand::new(
                format!("{n}.land"),
                p.clone(),
                bodies.clone(),
                outer,
                e_land,
            )?));
        }
        b.add_element(Box::new(RollerDrag::new(format!("{n}.drag"), p.clone(), bodies)?));
        b.declare(self.dynamic_declarations(node_name, g.roller_count, g.roller_diameter / g.pitch_diameter));
        Ok(())
    }

    /// The dynamic bearing's signal groups and report sections: the outer-race force spectrum,
    /// the rollers' loads, slip, tilt and skew against time, and the cage speed.
    fn dynamic_declarations(&self, node: &str, z: usize, gamma: f64) -> Declarations {
        let mut d = Declarations::new(self.name.clone(), "cylindrical_roller_bearing");
        d.body = declare::body_of(node);
        declare::force_spectrum(&mut d, format!("{}.outer_race.force.y", self.name), "outer-race force");
        for (id, label, legend, unit, race, sig) in [
            ("inner_load", "inner race roller load", "inner", "N", "inner_race", "load"),
            ("outer_load", "outer race roller load", "outer", "N", "outer_race", "load"),
            ("inner_slip", "inner race slip speed", "inner", "m/s", "inner_race", "slip_speed"),
            ("outer_slip", "outer race slip speed", "outer", "m/s", "outer_race", "slip_speed"),
            ("tilt", "roller tilt at the inner race", "tilt", "rad", "inner_race", "tilt"),
            ("skew", "roller skew at the inner race", "skew", "rad", "inner_race", "skew"),
        ] {
            declare::per_element(&mut d, id, label, legend, unit, "roller", z, race, sig);
        }
        let traces = |title: &str, y_label: &str, groups: &[&str], mean: bool| SectionItem::Traces {
            title: title.into(),
            y_label: y_label.into(),
            groups: groups.iter().map(|g| g.to_string()).collect(),
            envelope: true,
            mean_in_caption: mean,
        };
        d.sections.push(SectionDecl {
            id: "rollers".into(),
            title: "Roller loads, sliding, tilt and skew".into(),
            caption: "loads (inner and outer race), slip speeds, tilt and skew of roller 0, dashed: the envelope over the rollers.".into(),
            items: vec![
                traces("roller loads", "load", &["inner_load", "outer_load"], false),
                traces("sliding (slip) speed", "slip speed", &["inner_slip", "outer_slip"], false),
                traces("tilt and skew", "angle", &["tilt", "skew"], true),
                SectionItem::Stats {
                    groups: ["inner_load", "outer_load", "inner_slip", "outer_slip", "tilt", "skew"]
                        .map(String::from)
                        .to_vec(),
                },
            ],
        });
        // the cage's kinematic speed per shaft speed, pure rolling, outer ring fixed: (1 − D/d_m)/2
        let ratio = Some((0.5 * (1.0 - gamma), "kinematic".to_string()));
        let (group, deviation) = declare::cage_speed(format!("{}.pockets.cage_speed", self.name), ratio);
        d.add_group(group);
        d.sections.push(SectionDecl {
            id: "cage".into(),
            title: "Cage orbit and speed".into(),
            caption: "cage speed minus its mean.".into(),
            items: vec![deviation],
        });
        d
    }
}
