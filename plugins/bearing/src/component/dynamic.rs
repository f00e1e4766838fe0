//! The dynamic bearing's expansion (paper Eqs. 1–32, [`crate::dynamics`]): the inner ring as an
//! attached body on its node, every ball and the cage as rigid bodies started from the
//! Jones–Harris solution, the four contact elements and the power totals.

use super::BallBearingComponent;
use crate::broad_phase::BroadPhase;
use crate::dynamics::land::CageLandContact;
use crate::dynamics::pocket::BallPocketContact;
use crate::dynamics::power::BearingPower;
use crate::dynamics::race::{BallRaceContact, Race};
use crate::dynamics::{BoundBodies, DynamicsSpec, PreparedDynamics, RingFrame, RingInertia};
use crate::quasistatic::{Operating, RingDof};
use raceway_core::body::RigidBody;
use raceway_core::math::{Mat3, Quat, Vec3};
use raceway_core::model::{BodyRef, BuildError, ModelBuilder};
use std::sync::Arc;

impl BallBearingComponent {
    /// The inner ring as an attached body on the node (its inertia from `dynamics.inner_ring`):
    /// returns the node and the ring.
    pub(super) fn add_inner_ring(
        &self,
        b: &mut ModelBuilder,
        node_name: &str,
        dy: &DynamicsSpec,
    ) -> Result<(BodyRef, BodyRef), BuildError> {
        add_inner_ring(b, &self.name, node_name, dy.inner_ring)
    }

    /// Expand into the dynamic bearing: inner ring on the node, balls and cage as bodies started
    /// from the Jones–Harris solution, and the contact elements.
    pub(super) fn build_dynamic(
        &self,
        b: &mut ModelBuilder,
        node_name: &str,
        prepared: Arc<PreparedDynamics>,
    ) -> Result<(), BuildError> {
        let g = prepared.geometry();
        let dy = &prepared.spec;
        if g.cage.is_none() {
            return Err(BuildError::at(
                "cage",
                "a dynamic bearing needs a `cage` table (inner_diameter, outer_diameter, width, guide_clearance, pocket_clearance)",
            ));
        }
        let outer_ring = self.outer_ring().map_err(super::build_error)?.unwrap_or_else(|| "ground".into());
        let mount = RingMount::new(b, node_name, &outer_ring, "a ball bearing")?;
        let (w0, node_position, centre, hint) = (mount.speed, mount.node_position, mount.centre, mount.hint);
        let op_speed = self.quasistatic.speed.map_or(w0, |s| s.value());
        let op = match hint {
            Some(q) => Operating { speed: op_speed, dofs: q.map(RingDof::Displacement) },
            None => self.operating(op_speed).map_err(super::build_error)?,
        };
        // the prepared model: the preload is its shift already (no second static solve)
        let sol = prepared.bearing.jones_harris.solve(&op).map_err(|e| {
            BuildError::at(
                "quasistatic",
                format!("the initial state (Jones–Harris at the `quasistatic` operating point) failed: {e}"),
            )
        })?;
        let (_, inner_ring) = self.add_inner_ring(b, node_name, dy)?;
        if dy.initial.place_ring && hint.is_none() {
            b.set_node_displacement(mount.flex, mount.node, &sol.ring_displacement);
        }
        // Balls at the Jones–Harris positions: outer groove centre (−s l_o sin α0, d_m/2 − l_o cos α0)
        // in the ball's load plane, plus (s X1, X2).
        let s = self.thrust_direction.sense();
        let lo = (g.outer_conformity - 0.5) * g.ball_diameter - g.race_clearance.1;
        let (sa, ca) = g.free_contact_angle.sin_cos();
        let mut balls = Vec::with_capacity(g.ball_count);
        let mut mean_axial = 0.0;
        for (j, ball) in sol.balls.iter().enumerate() {
            let axial = -s * lo * sa + s * ball.x1;
            let radial = 0.5 * g.pitch_diameter - lo * ca + ball.x2;
            mean_axial += axial / g.ball_count as f64;
            let (sp, cp) = ball.azimuth.sin_cos();
            let name = format!("{}_ball{j}", self.name);
            let inertia = Mat3::identity() * g.ball_inertia;
            let mut body = RigidBody::new(&name, g.ball_mass, inertia)
                .map_err(|e| BuildError::at("ball_material", e))?;
            body.position = centre + Vec3::new(axial, radial * cp, radial * sp);
            body.velocity = Vec3::new(0.0, -sp, cp) * (ball.orbital_speed * radial);
            body.angular_velocity = Vec3::new(ball.orbital_speed, 0.0, 0.0) + Vec3::from(ball.spin_vector);
            body.spinning = true;
            let BodyRef::Rigid(i) = b.add_rigid(body)? else {
                unreachable!("add_rigid returns a rigid body")
            };
            balls.push(i);
        }
        let (mc, ipc, idc) = crate::dynamics::cage_inertia(g).expect("cage checked above");
        let cage_name = format!("{}_cage", self.name);
        let mut cage = RigidBody::new(&cage_name, mc, Mat3::from_diagonal(&Vec3::new(ipc, idc, idc)))
            .map_err(|e| BuildError::at("cage", e))?;
        cage.position = centre + Vec3::new(mean_axial, 0.0, 0.0);
        // pocket j sits at azimuth 2πj/Z of the cage; turn the cage onto ball 0
        let phase = sol.balls.first().map_or(0.0, |b| b.azimuth);
        cage.orientation = Quat::from_axis_angle(&Vec3::x_axis(), phase);
        cage.angular_velocity = Vec3::new(sol.cage_speed, 0.0, 0.0);
        cage.spinning = true;
        let BodyRef::Rigid(cage) = b.add_rigid(cage)? else { unreachable!("add_rigid returns a rigid body") };
        // both ring frames are centred on the node's undeformed position (a rigid outer ring
        // reads its own kinematics)
        let bodies = BoundBodies {
            balls,
            cage,
            inner: RingFrame { body: inner_ring, centre: node_position },
            outer: RingFrame { body: mount.outer, centre: node_position },
        };
        // the four elements share the one prepared bearing (`Arc`) and are bound already
        let n = &self.name;
        let p = &prepared;
        let inner = BallRaceContact::new(format!("{n}.inner_race"), Race::Inner, p.clone(), bodies.clone())?;
        let outer = BallRaceContact::new(format!("{n}.outer_race"), Race::Outer, p.clone(), bodies.clone())?;
        let pockets =
            BallPocketContact::new(format!("{n}.pockets"), p.clone(), bodies.clone(), BroadPhase::default())?;
        let land = CageLandContact::new(format!("{n}.land"), p.clone(), bodies)?;
        let power = BearingPower {
            name: format!("{n}.power"),
            bearing: p.clone(),
            ring_heat_share: self.friction.ring_heat_share,
        };
        b.add_element(Box::new(inner));
        b.add_element(Box::new(outer));
        b.add_element(Box::new(pockets));
        b.add_element(Box::new(land));
        b.add_element(Box::new(power));
        Ok(())
    }
}

/// Where a rolling-element bearing's rings are, shared by every dynamic bearing plugin (the ball
/// bearing here, the roller bearing in raceway-roller): the inner ring's host node and its
/// prescribed speed, the outer ring (`ground`, centred on the node's undeformed position, or a
/// rigid body defined before the bearing) and the displacement hint of a static start.
#[derive(Clone, Copy, Debug)]
pub struct RingMount {
    /// The host node of the inner ring.
    pub host: BodyRef,
    /// Its flexible body and node index.
    pub flex: usize,
    /// Node index in `flex`.
    pub node: usize,
    /// The node's spin speed at t = 0 (rad/s).
    pub speed: f64,
    /// The node's undeformed position (the ring frames' centre).
    pub node_position: Vec3,
    /// The outer ring: ground or a rigid body.
    pub outer: BodyRef,
    /// Where the rolling elements are placed: the outer ring's centre (its pose hint included).
    pub centre: Vec3,
    /// The inner ring's displacement relative to the outer ring from the model's hints (a run
    /// from the static equilibrium), if any.
    pub hint: Option<[f64; 5]>,
}

impl RingMount {
    /// Resolve the rings of a bearing on `node_name` with its outer ring `outer_ring`; `what`
    /// names the bearing type in the errors ("a ball bearing").
    pub fn new(b: &ModelBuilder, node_name: &str, outer_ring: &str, what: &str) -> Result<Self, BuildError> {
        let host = b.structure().find(node_name).ok_or_else(|| {
            let hint = match b.structure().node_names_hint(12) {
                None => "no shaft is defined before this bearing: list the shaft first".to_string(),
                Some(nodes) => format!("nodes defined so far are {nodes}"),
            };
            BuildError::at("node", format!("no node named `{node_name}`: {hint}"))
        })?;
        let BodyRef::Node { flex, node } = host else {
            return Err(BuildError::at(
                "node",
                format!("{what} sits on a flexible-body node, written `body.node`"),
            ));
        };
        let Some(speed) = b.structure().speed_of(host) else {
            return Err(BuildError::at(
                "node",
                format!("the inner ring spins with its node: give the body of `{node_name}` a `speed`"),
            ));
        };
        let w0 = b.structure().speeds[speed].at(0.0).speed;
        let node_position = b.structure().flex[flex].nodes[node].position;
        let (outer, mut centre) = match b.structure().find(outer_ring) {
            Some(BodyRef::Ground) => (BodyRef::Ground, node_position),
            Some(BodyRef::Rigid(i)) => (BodyRef::Rigid(i), b.structure().rigid[i].position),
            _ => {
                return Err(BuildError::at(
                    "dynamics.outer_ring",
                    format!("`{outer_ring}` is not `ground` or a rigid body defined before this bearing"),
                ));
            }
        };
        // A pose hint for a rigid outer ring (a sleeve at its static equilibrium): the elements
        // sit in the ring where it starts, for the inner ring's displacement relative to it (the
        // ring's small tilt is taken off the inner ring's; the elements are not turned with it).
        let outer_hint = match outer {
            BodyRef::Rigid(i) => b.rigid_hint(i).map(|(p, q)| {
                let body = &b.structure().rigid[i];
                (p - body.position, (q * body.orientation.inverse()).scaled_axis())
            }),
            _ => None,
        };
        if let Some((du, _)) = outer_hint {
            centre += du;
        }
        // With a displacement hint for the node (a run from the static equilibrium) the
        // elements are placed for that ring displacement.
        let hint = b.flex_hint(flex).map(|q| {
            let o = node * 5;
            let mut r = [q[o], q[o + 1], q[o + 2], q[o + 3], q[o + 4]];
            if let Some((du, phi)) = outer_hint {
                for k in 0..3 {
                    r[k] -= du[k];
                }
                r[3] -= phi.y;
                r[4] -= phi.z;
            }
            r
        });
        Ok(RingMount { host, flex, node, speed: w0, node_position, outer, centre, hint })
    }
}

/// The inner ring of bearing `name` as an attached body on the node `node_name` (its inertia
/// `inertia`, none: the node carries it): returns the node and the ring. Shared by the dynamic
/// ball and roller bearings.
pub fn add_inner_ring(
    b: &mut ModelBuilder,
    name: &str,
    node_name: &str,
    inertia: Option<RingInertia>,
) -> Result<(BodyRef, BodyRef), BuildError> {
    let host = b
        .structure()
        .find(node_name)
        .ok_or_else(|| BuildError::at("node", format!("no node named `{node_name}`")))?;
    let ring_name = format!("{name}_inner_ring");
    let (m, ip, id) = inertia
        .map_or((0.0, 0.0, 0.0), |r| (r.mass.value(), r.polar_inertia.value(), r.diametral_inertia.value()));
    let ring = b.add_attached(&ring_name, host, m, ip, id, None).map_err(|mut e| {
        e.path = if e.path.is_empty() {
            "dynamics.inner_ring".into()
        } else {
            format!("dynamics.inner_ring.{}", e.path)
        };
        e
    })?;
    Ok((host, ring))
}
