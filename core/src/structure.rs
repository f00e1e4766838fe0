//! The immutable structure of a model (DESIGN.md idea 1): its bodies, joints, speed profiles and
//! state layout, and [`BodyRef`], the index by which force elements name a body. Elements see it
//! through their `Context`; the `ModelBuilder` fills it.

use crate::body::flexible::NODE_DOF_NAMES;
use crate::body::{FlexibleBody, NODE_DOFS, RIGID_STATE_LEN, RigidBody};
use crate::joint::{AttachedBody, SpeedProfile};
use crate::kinematics::Kinematics;
use crate::math::{Vec3, tilt_rotation};
use crate::state::{StateLayout, TolClass};

/// Something loads can act on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyRef {
    /// The inertial frame; loads on it are discarded.
    Ground,
    /// A free rigid body.
    Rigid(usize),
    /// A rigid body attached to a flexible-body node.
    Attached(usize),
    /// A node of a flexible body.
    Node {
        /// flexible body index
        flex: usize,
        /// node index
        node: usize,
    },
}

/// The immutable structure of a model: bodies, joints, speed profiles and state layout.
#[derive(Clone, Debug, Default)]
pub struct Structure {
    /// Free rigid bodies.
    pub rigid: Vec<RigidBody>,
    /// Linear flexible bodies.
    pub flex: Vec<FlexibleBody>,
    /// Rigid bodies attached to flexible-body nodes.
    pub attached: Vec<AttachedBody>,
    /// Prescribed speed profiles.
    pub speeds: Vec<SpeedProfile>,
    /// What every state entry is.
    pub layout: StateLayout,
}

impl Structure {
    /// Find a body by name: a rigid or attached body name, `ground`, or `flex.node`.
    pub fn find(&self, name: &str) -> Option<BodyRef> {
        if name == "ground" {
            return Some(BodyRef::Ground);
        }
        if let Some(i) = self.rigid.iter().position(|b| b.name == name) {
            return Some(BodyRef::Rigid(i));
        }
        if let Some(i) = self.attached.iter().position(|b| b.name == name) {
            return Some(BodyRef::Attached(i));
        }
        let (f, n) = name.rsplit_once('.')?;
        let flex = self.flex.iter().position(|b| b.name == f)?;
        let node = self.flex[flex].node_index(n)?;
        Some(BodyRef::Node { flex, node })
    }

    /// Every name `find` accepts, for error messages.
    pub fn body_names(&self) -> Vec<String> {
        let mut v = vec!["ground".to_string()];
        v.extend(self.rigid.iter().map(|b| b.name.clone()));
        v.extend(self.attached.iter().map(|b| b.name.clone()));
        for f in &self.flex {
            v.extend(f.nodes.iter().map(|n| format!("{}.{}", f.name, n.name)));
        }
        v
    }

    /// Up to `max` node names `body.node` of the flexible bodies defined so far, quoted, for
    /// "no node named …" messages; None when there is no flexible body yet.
    pub fn node_names_hint(&self, max: usize) -> Option<String> {
        let nodes: Vec<String> = self
            .flex
            .iter()
            .flat_map(|f| f.nodes.iter().map(move |n| format!("`{}.{}`", f.name, n.name)))
            .take(max)
            .collect();
        (!nodes.is_empty()).then(|| nodes.join(", "))
    }

    /// Human-readable name of a body reference.
    pub fn body_name(&self, r: BodyRef) -> String {
        match r {
            BodyRef::Ground => "ground".into(),
            BodyRef::Rigid(i) => self.rigid[i].name.clone(),
            BodyRef::Attached(i) => self.attached[i].name.clone(),
            BodyRef::Node { flex, node } => {
                format!("{}.{}", self.flex[flex].name, self.flex[flex].nodes[node].name)
            }
        }
    }

    /// Mass that a load on this body accelerates (for damping estimates); infinite for ground.
    pub fn mass_of(&self, r: BodyRef) -> f64 {
        match r {
            BodyRef::Ground => f64::INFINITY,
            BodyRef::Rigid(i) => self.rigid[i].mass,
            BodyRef::Attached(i) => {
                let a = &self.attached[i];
                let b = a.node * NODE_DOFS;
                self.flex[a.flex].mass[(b + 1, b + 1)]
            }
            BodyRef::Node { flex, node } => {
                let b = node * NODE_DOFS;
                self.flex[flex].mass[(b + 1, b + 1)]
            }
        }
    }

    /// The speed profile a body spins at, if it has one.
    pub fn speed_of(&self, r: BodyRef) -> Option<usize> {
        match r {
            BodyRef::Attached(i) => Some(self.attached[i].speed),
            BodyRef::Node { flex, .. } => self.flex[flex].speed,
            _ => None,
        }
    }

    /// Kinematics of a node from the state.
    pub fn node_kinematics(&self, flex: usize, node: usize, y: &[f64]) -> Kinematics {
        let f = &self.flex[flex];
        let o = self.layout.flex_offset[flex] + node * NODE_DOFS;
        let n = f.dofs();
        let u = &y[o..o + NODE_DOFS];
        let du = &y[o + n..o + n + NODE_DOFS];
        Kinematics {
            position: f.nodes[node].position + Vec3::new(u[0], u[1], u[2]),
            orientation: tilt_rotation(u[3], u[4]),
            velocity: Vec3::new(du[0], du[1], du[2]),
            angular_velocity: Vec3::new(0.0, du[3], du[4]),
        }
    }

    /// Name every state entry and place each body in the state vector.
    pub(crate) fn build_layout(&mut self) {
        let mut l = StateLayout::default();
        let mut off = 0;
        for b in &self.rigid {
            l.rigid_offset.push(off);
            off += RIGID_STATE_LEN;
            for c in ["x", "y", "z"] {
                l.push(format!("{}.position.{c}", b.name), "m", TolClass::Length);
            }
            for c in ["w", "x", "y", "z"] {
                l.push(format!("{}.orientation.{c}", b.name), "1", TolClass::Angle);
            }
            for c in ["x", "y", "z"] {
                l.push(format!("{}.velocity.{c}", b.name), "m/s", TolClass::Velocity);
            }
            let wc = if b.spinning { TolClass::Spin } else { TolClass::AngularVelocity };
            for c in ["x", "y", "z"] {
                l.push(format!("{}.angular_velocity.{c}", b.name), "rad/s", wc);
            }
        }
        for f in &self.flex {
            l.flex_offset.push(off);
            off += 2 * f.dofs();
            for rate in [false, true] {
                for n in &f.nodes {
                    for (k, d) in NODE_DOF_NAMES.iter().enumerate() {
                        let (unit, class) = match (k < 3, rate) {
                            (true, false) => ("m", TolClass::Length),
                            (false, false) => ("rad", TolClass::Angle),
                            (true, true) => ("m/s", TolClass::Velocity),
                            (false, true) => ("rad/s", TolClass::AngularVelocity),
                        };
                        let suffix = if rate { "_dot" } else { "" };
                        l.push(format!("{}.{}.{d}{suffix}", f.name, n.name), unit, class);
                    }
                }
            }
        }
        self.layout = l;
    }
}
