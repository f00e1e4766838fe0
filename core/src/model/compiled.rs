//! `Model`: the compiled system — its structure, its force elements in evaluation order and
//! their scratch — and the evaluations built on it: the right-hand side, element forces for the
//! analyses, energy, recorded channels.

use super::{Channel, ChannelSource, Energy};
use crate::body::{NODE_DOFS, RIGID_STATE_LEN, RigidBody};
use crate::element::{Context, ForceElement, Loads, SignalSpec};
use crate::joint::{AttachedBody, SpeedProfile, Spin};
use crate::kinematics::Kinematics;
use crate::math::{DMatrix, DVector, quat_from_slice, quat_to_array};
use crate::structure::Structure;

/// Per-evaluation scratch, allocated once.
#[derive(Clone, Debug, Default)]
pub(super) struct Workspace {
    pub(super) rigid_kin: Vec<Kinematics>,
    pub(super) attached_kin: Vec<Kinematics>,
    pub(super) spins: Vec<Spin>,
    pub(super) loads: Loads,
    pub(super) flex_rhs: Vec<DVector<f64>>,
}

/// A compiled model: the immutable structure, its force elements, and scratch space.
#[derive(Debug)]
pub struct Model {
    /// Bodies, joints, speeds and state layout.
    pub structure: Structure,
    /// Force elements, in evaluation order.
    pub elements: Vec<Box<dyn ForceElement>>,
    /// Name of each element (given, or `<type>#<index>`).
    pub element_names: Vec<String>,
    /// Signals each element publishes.
    pub element_signals: Vec<Vec<SignalSpec>>,
    pub(super) ws: Workspace,
    pub(super) evaluations: u64,
    pub(super) elements_on: ElementFilter,
    /// What the components declared to the front end, in scene order.
    pub declarations: Vec<super::Declarations>,
}

/// Which elements `rhs` evaluates (analyses separate excitations from the rest).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ElementFilter {
    /// every element (time integration)
    #[default]
    All,
    /// all but excitations (operating point, linearisation)
    NoExcitations,
    /// excitations only (harmonic input of a frequency response)
    OnlyExcitations,
}

impl Model {
    /// Number of state entries.
    pub fn state_len(&self) -> usize {
        self.structure.layout.len()
    }

    /// Choose which elements the right-hand side evaluates (default: all).
    pub fn set_element_filter(&mut self, f: ElementFilter) {
        self.elements_on = f;
    }

    /// Replace every speed profile by the constant speed `omega` (rad/s): the operating point of
    /// the linearised analyses, which assume one spin speed for the whole machine.
    pub fn set_constant_speed(&mut self, omega: f64) {
        for p in &mut self.structure.speeds {
            *p = SpeedProfile::constant(omega);
        }
    }

    /// Which elements the right-hand side evaluates now.
    pub fn elements_filter(&self) -> ElementFilter {
        self.elements_on
    }

    /// Right-hand-side evaluations so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Each flexible body's name and its displacements in the state `y`: the hints
    /// ([`super::ModelBuilder::hint_flex`]) that start another build of the scene there.
    pub fn flex_displacements(&self, y: &[f64]) -> Vec<(String, Vec<f64>)> {
        let s = &self.structure;
        s.flex
            .iter()
            .zip(&s.layout.flex_offset)
            .map(|(f, &o)| (f.name.clone(), y[o..o + f.dofs()].to_vec()))
            .collect()
    }

    /// Each rigid body's name and its pose (position, orientation) in the state `y`: the hints
    /// ([`super::ModelBuilder::hint_rigid`]) that start another build of the scene there.
    pub fn rigid_poses(&self, y: &[f64]) -> Vec<(String, crate::math::Vec3, crate::math::Quat)> {
        let s = &self.structure;
        s.rigid
            .iter()
            .zip(&s.layout.rigid_offset)
            .map(|(b, &o)| {
                let k = RigidBody::kinematics(&y[o..o + RIGID_STATE_LEN]);
                (b.name.clone(), k.position, k.orientation)
            })
            .collect()
    }

    /// The initial state from every body's initial conditions.
    pub fn initial_state(&self) -> Vec<f64> {
        let s = &self.structure;
        let mut y = vec![0.0; s.layout.len()];
        for (b, &o) in s.rigid.iter().zip(&s.layout.rigid_offset) {
            b.write_initial(&mut y[o..o + RIGID_STATE_LEN]);
        }
        for (f, &o) in s.flex.iter().zip(&s.layout.flex_offset) {
            let n = f.dofs();
            y[o..o + n].copy_from_slice(f.q0.as_slice());
            y[o + n..o + 2 * n].copy_from_slice(f.v0.as_slice());
        }
        y
    }

    /// Project the state back onto its constraints after an accepted step: unit quaternions.
    pub fn project(&self, y: &mut [f64]) {
        for &o in &self.structure.layout.rigid_offset {
            let q = quat_from_slice(&y[o + 3..o + 7]);
            y[o + 3..o + 7].copy_from_slice(&quat_to_array(&q));
        }
    }

    fn prepare(&mut self, t: f64, y: &[f64]) {
        let s = &self.structure;
        let ws = &mut self.ws;
        for (spin, p) in ws.spins.iter_mut().zip(&s.speeds) {
            *spin = p.at(t);
        }
        for (k, &o) in ws.rigid_kin.iter_mut().zip(&s.layout.rigid_offset) {
            *k = RigidBody::kinematics(&y[o..o + RIGID_STATE_LEN]);
        }
        for (k, a) in ws.attached_kin.iter_mut().zip(&s.attached) {
            let f = &s.flex[a.flex];
            let o = s.layout.flex_offset[a.flex] + a.node * NODE_DOFS;
            let n = f.dofs();
            *k = AttachedBody::kinematics(
                &f.nodes[a.node].position,
                &y[o..o + NODE_DOFS],
                &y[o + n..o + n + NODE_DOFS],
                &ws.spins[a.speed],
            );
        }
        ws.loads.clear();
    }

    fn apply_elements(&mut self, t: f64, y: &[f64]) {
        let ctx = Context {
            t,
            structure: &self.structure,
            y,
            rigid: &self.ws.rigid_kin,
            attached: &self.ws.attached_kin,
            spins: &self.ws.spins,
        };
        let filter = self.elements_on;
        for e in self.elements.iter_mut() {
            let on = match filter {
                ElementFilter::All => true,
                ElementFilter::NoExcitations => !e.is_excitation(),
                ElementFilter::OnlyExcitations => e.is_excitation(),
            };
            if on {
                e.apply(&ctx, &mut self.ws.loads);
            }
        }
    }

    /// Wall time (s) of one `apply` of each force element at (t, y), named as the element (or
    /// by its position), each the mean of `rounds` calls ([`Model::time_element`]): where a
    /// right-hand side's time goes (`raceway bench`).
    pub fn time_elements(&mut self, t: f64, y: &[f64], rounds: usize) -> Vec<(String, f64)> {
        (0..self.elements.len())
            .map(|i| {
                let name = self.elements[i].name().map_or_else(|| format!("element {i}"), str::to_string);
                (name, self.time_element(i, t, y, rounds))
            })
            .collect()
    }

    /// Wall time (s) of one `apply` of force element `i` at (t, y), the mean of `rounds` calls.
    /// The loads are cleared before each call (the time of that is not counted); the state is
    /// unchanged. Panics if there is no element `i`.
    pub fn time_element(&mut self, i: usize, t: f64, y: &[f64], rounds: usize) -> f64 {
        self.prepare(t, y);
        let rounds = rounds.max(1);
        let ctx = Context {
            t,
            structure: &self.structure,
            y,
            rigid: &self.ws.rigid_kin,
            attached: &self.ws.attached_kin,
            spins: &self.ws.spins,
        };
        let loads = &mut self.ws.loads;
        // the clearing alone, taken off the element's time
        let start = std::time::Instant::now();
        for _ in 0..rounds {
            loads.clear();
            std::hint::black_box(&*loads);
        }
        let clearing = start.elapsed().as_secs_f64() / rounds as f64;
        let e = &mut self.elements[i];
        let start = std::time::Instant::now();
        for _ in 0..rounds {
            loads.clear();
            e.apply(&ctx, loads);
        }
        (start.elapsed().as_secs_f64() / rounds as f64 - clearing).max(0.0)
    }

    /// dy/dt at (t, y). Allocates nothing.
    pub fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.evaluations += 1;
        self.forces(t, y);
        let s = &self.structure;
        let ws = &mut self.ws;
        for (i, b) in s.rigid.iter().enumerate() {
            let o = s.layout.rigid_offset[i];
            let (f, tau) = ws.loads.rigid[i];
            b.derivative(&y[o..o + RIGID_STATE_LEN], &f, &tau, &mut dy[o..o + RIGID_STATE_LEN]);
        }
        for (i, fb) in s.flex.iter().enumerate() {
            let o = s.layout.flex_offset[i];
            let n = fb.dofs();
            let rhs = &mut ws.flex_rhs[i];
            fb.solve_mass(rhs);
            dy[o..o + n].copy_from_slice(&y[o + n..o + 2 * n]);
            dy[o + n..o + 2 * n].copy_from_slice(rhs.as_slice());
        }
    }

    /// Generalised forces of the force elements alone on every flexible body at (t, y),
    /// including loads on attached bodies returned to their nodes (the internal K, C, Ω G terms
    /// of the bodies are not included: see `internal_matrices`). Linearised analyses
    /// differentiate this.
    pub fn element_forces(&mut self, t: f64, y: &[f64]) -> &[DVector<f64>] {
        self.prepare(t, y);
        self.apply_elements(t, y);
        self.return_attached_loads();
        &self.ws.loads.flex
    }

    /// The force elements' loads alone at (t, y): on every rigid body (force, torque about its
    /// centre of mass) and every flexible body (as [`Model::element_forces`]).
    pub fn element_loads(&mut self, t: f64, y: &[f64]) -> &Loads {
        self.prepare(t, y);
        self.apply_elements(t, y);
        self.return_attached_loads();
        &self.ws.loads
    }

    /// The bodies' own linear terms at spin speeds `ws.spins` evaluated at time t: for flexible
    /// body `i`, (K, C + Ω G + attached gyroscopic coupling), so that the internal force is
    /// −K q − C_int q̇. Fixed DOFs have zero rows and columns.
    pub fn internal_matrices(&mut self, t: f64, i: usize) -> (DMatrix<f64>, DMatrix<f64>) {
        let s = &self.structure;
        let fb = &s.flex[i];
        let spin = |p: usize| s.speeds[p].at(t).speed;
        let mut c = fb.damping.clone();
        if let Some(sp) = fb.speed {
            c += &fb.gyroscopic * spin(sp);
        }
        for si in &fb.spinning {
            let b = si.node * NODE_DOFS;
            let h = si.polar * spin(si.speed);
            c[(b + 3, b + 4)] += h;
            c[(b + 4, b + 3)] -= h;
        }
        for (k, fixed) in fb.fixed.iter().enumerate() {
            if *fixed {
                c.row_mut(k).fill(0.0);
                c.column_mut(k).fill(0.0);
            }
        }
        (fb.stiffness.clone(), c)
    }

    fn return_attached_loads(&mut self) {
        let s = &self.structure;
        let ws = &mut self.ws;
        // Loads on attached bodies go to their host nodes (the spin torque to the drive).
        for (i, a) in s.attached.iter().enumerate() {
            let (f, tau) = ws.loads.attached[i];
            let g = &mut ws.loads.flex[a.flex];
            let b = a.node * NODE_DOFS;
            g[b] += f.x;
            g[b + 1] += f.y;
            g[b + 2] += f.z;
            g[b + 3] += tau.y;
            g[b + 4] += tau.z;
        }
    }

    /// Evaluate elements and assemble rigid-body loads and flexible-body force vectors.
    fn forces(&mut self, t: f64, y: &[f64]) {
        self.prepare(t, y);
        self.apply_elements(t, y);
        self.return_attached_loads();
        let s = &self.structure;
        let ws = &mut self.ws;
        for (i, fb) in s.flex.iter().enumerate() {
            let o = s.layout.flex_offset[i];
            let n = fb.dofs();
            let (q, v) = (&y[o..o + n], &y[o + n..o + 2 * n]);
            let rhs = &mut ws.flex_rhs[i];
            rhs.copy_from(&ws.loads.flex[i]);
            let spin = fb.speed.map_or(0.0, |sp| ws.spins[sp].speed);
            fb.subtract_internal_forces(q, v, spin, rhs.as_mut_slice());
            for si in &fb.spinning {
                let b = si.node * NODE_DOFS;
                let h = si.polar * ws.spins[si.speed].speed;
                rhs[b + 3] -= h * v[b + 4];
                rhs[b + 4] += h * v[b + 3];
            }
        }
    }

    /// Kinetic and potential energy at (t, y).
    pub fn energy(&mut self, t: f64, y: &[f64]) -> Energy {
        self.prepare(t, y);
        let s = &self.structure;
        let mut kinetic = 0.0;
        let mut potential = 0.0;
        for (b, &o) in s.rigid.iter().zip(&s.layout.rigid_offset) {
            kinetic += b.kinetic_energy(&y[o..o + RIGID_STATE_LEN]);
        }
        for (i, f) in s.flex.iter().enumerate() {
            let o = s.layout.flex_offset[i];
            let n = f.dofs();
            let q = nalgebra::DVectorView::from_slice(&y[o..o + n], n);
            let v = nalgebra::DVectorView::from_slice(&y[o + n..o + 2 * n], n);
            kinetic += 0.5 * v.dot(&(&f.mass * v));
            potential += 0.5 * q.dot(&(&f.stiffness * q));
        }
        for a in &s.attached {
            kinetic += 0.5 * a.polar_inertia * self.ws.spins[a.speed].speed.powi(2);
        }
        let ctx = Context {
            t,
            structure: &self.structure,
            y,
            rigid: &self.ws.rigid_kin,
            attached: &self.ws.attached_kin,
            spins: &self.ws.spins,
        };
        for e in &self.elements {
            potential += e.potential_energy(&ctx);
        }
        Energy { kinetic, potential }
    }

    /// Every channel the recorder can write.
    pub fn channels(&self) -> Vec<Channel> {
        let s = &self.structure;
        let mut v: Vec<Channel> = s
            .layout
            .names
            .iter()
            .zip(&s.layout.units)
            .enumerate()
            .map(|(i, (n, u))| Channel {
                name: n.clone(),
                unit: u.to_string(),
                source: ChannelSource::State(i),
            })
            .collect();
        for a in &s.attached {
            v.push(Channel {
                name: format!("{}.spin_angle", a.name),
                unit: "rad".into(),
                source: ChannelSource::SpinAngle(a.speed),
            });
            v.push(Channel {
                name: format!("{}.spin_speed", a.name),
                unit: "rad/s".into(),
                source: ChannelSource::SpinSpeed(a.speed),
            });
        }
        for f in &s.flex {
            if let Some(sp) = f.speed {
                v.push(Channel {
                    name: format!("{}.spin_speed", f.name),
                    unit: "rad/s".into(),
                    source: ChannelSource::SpinSpeed(sp),
                });
            }
        }
        for (e, (name, sigs)) in self.element_names.iter().zip(&self.element_signals).enumerate() {
            for (k, sig) in sigs.iter().enumerate() {
                v.push(Channel {
                    name: format!("{name}.{}", sig.name),
                    unit: sig.unit.clone(),
                    source: ChannelSource::Element(e, k),
                });
            }
        }
        v
    }

    /// Evaluate channels at (t, y). Element signals come from an evaluation at (t, y), so
    /// this costs one right-hand side when any is requested (not counted in the statistics).
    pub fn read_channels(
        &mut self,
        t: f64,
        y: &[f64],
        channels: &[Channel],
        out: &mut [f64],
        sig_buf: &mut Vec<f64>,
    ) {
        let needs_elements = channels.iter().any(|c| matches!(c.source, ChannelSource::Element(..)));
        if needs_elements {
            self.prepare(t, y);
            self.apply_elements(t, y);
        }
        let mut last_element = usize::MAX;
        for (c, o) in channels.iter().zip(out.iter_mut()) {
            *o = match c.source {
                ChannelSource::State(i) => y[i],
                ChannelSource::SpinAngle(p) => self.structure.speeds[p].at(t).angle,
                ChannelSource::SpinSpeed(p) => self.structure.speeds[p].at(t).speed,
                ChannelSource::Element(e, k) => {
                    if e != last_element {
                        sig_buf.clear();
                        sig_buf.resize(self.element_signals[e].len(), 0.0);
                        self.elements[e].write_signals(sig_buf);
                        last_element = e;
                    }
                    sig_buf[k]
                }
            };
        }
    }
}
