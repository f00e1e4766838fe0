//! What a force element sees (`Context`: time, state, kinematics of every body, spins) and
//! what it writes (`Loads`: force and torque on each body, generalised forces on flexible
//! bodies).

use crate::body::NODE_DOFS;
use crate::joint::Spin;
use crate::kinematics::Kinematics;
use crate::math::{DVector, Vec3};
use crate::structure::{BodyRef, Structure};

/// Read-only view of the system at one instant, handed to every force element.
pub struct Context<'a> {
    /// Time (s).
    pub t: f64,
    /// The model's structure.
    pub structure: &'a Structure,
    /// The state vector.
    pub y: &'a [f64],
    pub(crate) rigid: &'a [Kinematics],
    pub(crate) attached: &'a [Kinematics],
    pub(crate) spins: &'a [Spin],
}

impl Context<'_> {
    /// Kinematics of any body reference.
    #[inline]
    pub fn kinematics(&self, r: BodyRef) -> Kinematics {
        match r {
            BodyRef::Ground => Kinematics::GROUND,
            BodyRef::Rigid(i) => self.rigid[i],
            BodyRef::Attached(i) => self.attached[i],
            BodyRef::Node { flex, node } => self.structure.node_kinematics(flex, node, self.y),
        }
    }
    /// Kinematics of rigid body `i` (fast path for batch elements).
    #[inline]
    pub fn rigid(&self, i: usize) -> &Kinematics {
        &self.rigid[i]
    }
    /// Kinematics of attached body `i`.
    #[inline]
    pub fn attached(&self, i: usize) -> &Kinematics {
        &self.attached[i]
    }
    /// Angle, speed and acceleration of speed profile `p` now.
    #[inline]
    pub fn spin(&self, p: usize) -> Spin {
        self.spins[p]
    }
    /// Displacements q of flexible body `i`.
    pub fn flex_q(&self, i: usize) -> &[f64] {
        let o = self.structure.layout.flex_offset[i];
        &self.y[o..o + self.structure.flex[i].dofs()]
    }
    /// Rates q̇ of flexible body `i`.
    pub fn flex_v(&self, i: usize) -> &[f64] {
        let o = self.structure.layout.flex_offset[i];
        let n = self.structure.flex[i].dofs();
        &self.y[o + n..o + 2 * n]
    }
}

/// Loads accumulated during one right-hand-side evaluation.
#[derive(Clone, Debug, Default)]
pub struct Loads {
    /// (force, torque about the centre of mass), inertial axes, per rigid body.
    pub rigid: Vec<(Vec3, Vec3)>,
    /// (force, torque about the node), inertial axes, per attached body.
    pub attached: Vec<(Vec3, Vec3)>,
    /// Generalised forces on every flexible body's coordinates.
    pub flex: Vec<DVector<f64>>,
}

impl Loads {
    pub(crate) fn for_structure(s: &Structure) -> Self {
        Loads {
            rigid: vec![(Vec3::zeros(), Vec3::zeros()); s.rigid.len()],
            attached: vec![(Vec3::zeros(), Vec3::zeros()); s.attached.len()],
            flex: s.flex.iter().map(|f| DVector::zeros(f.dofs())).collect(),
        }
    }

    pub(crate) fn clear(&mut self) {
        for l in self.rigid.iter_mut().chain(self.attached.iter_mut()) {
            *l = (Vec3::zeros(), Vec3::zeros());
        }
        for f in &mut self.flex {
            f.fill(0.0);
        }
    }

    /// Add a force and a torque (about the body's reference point: centre of mass or node),
    /// both in inertial axes. Torque about x on a node is dropped (no torsion DOF).
    #[inline]
    pub fn add(&mut self, r: BodyRef, force: Vec3, torque: Vec3) {
        match r {
            BodyRef::Ground => {}
            BodyRef::Rigid(i) => {
                self.rigid[i].0 += force;
                self.rigid[i].1 += torque;
            }
            BodyRef::Attached(i) => {
                self.attached[i].0 += force;
                self.attached[i].1 += torque;
            }
            BodyRef::Node { flex, node } => {
                let g = &mut self.flex[flex];
                let b = node * NODE_DOFS;
                g[b] += force.x;
                g[b + 1] += force.y;
                g[b + 2] += force.z;
                g[b + 3] += torque.y;
                g[b + 4] += torque.z;
            }
        }
    }

    /// Add a force acting at inertial point `point` on a body whose reference point is at
    /// `origin` (its kinematics' position).
    #[inline]
    pub fn add_at(&mut self, r: BodyRef, origin: &Vec3, point: &Vec3, force: Vec3) {
        let torque = (point - origin).cross(&force);
        self.add(r, force, torque);
    }

    /// Generalised forces of flexible body `i` (for consistent nodal loads).
    pub fn flex_mut(&mut self, i: usize) -> &mut DVector<f64> {
        &mut self.flex[i]
    }
}
