//! Roller–race contact, one element per race, looping over all rollers and their slices.
//!
//! Per roller, in the ring's frame: slice k's centre on the roller axis p_k = c + a x_k (c the
//! roller centre, a its axis, x_k the geometry's slice positions), its distance ρ_k from the
//! ring axis and radial direction e_r,k. The approach is δ_k = r_i + D/2 − ρ_k − p(x_k) at the
//! inner race and ρ_k + D/2 − r_o − p(x_k) at the outer (r the raceway radii, p the crown drop).
//! A loaded slice carries q_k = (K/n) δ_k^(10/9) + c_k δ̇_k (never pulling), c_k = 2ζ√(k_k m/n),
//! k_k its tangent stiffness, along ±e_r,k through p_k (so the force is the gradient of the slice
//! potential (K/n)(9/19) δ^(19/9)); the traction q_k μ of the scene's `TractionLaw` acts at the
//! surface point P_k = p_k ∓ e_r,k D/2, on the slip of the roller surface over the ring there
//! (circumferential and axial components), at the slice's Hertz mean pressure (π/4) p_max,
//! p_max = √(w′E′/(π R_x)), w′ = q_k n/l, with the contact's central film (the line-film law at
//! the contact's mean load per length Q/l and the entrainment speed of the roller's middle).
//!
//! Signals per roller j (`NAME.inner_race.roller<j>.…`): `load` (N), `slip_speed` (m/s, the
//! slip of the roller's middle), `film` (m), `tilt` and `skew` (rad, the roller axis against the
//! ring's: tilt in the radial–axial plane, positive when the +x end moves out; skew in the
//! tangential–axial plane, positive when the +x end leads in the +ψ direction), and
//! `slice<k>.load` (N) the slice load profile; then the rollers' force and moment on the ring
//! and the friction torque.

use super::{PreparedRollerDynamics, RollerBodies, surface_speeds};
use raceway_bearing::dynamics::race::Race;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads};
use raceway_tribology::line_ehl::LineFilmInput;
use raceway_tribology::traction::TractionInput;
use std::f64::consts::PI;
use std::sync::Arc;

/// State of one roller's contact after an evaluation (for the signals).
#[derive(Clone, Copy, Debug, Default)]
pub struct RollerContactState {
    /// Contact load Σ q_k (N).
    pub load: f64,
    /// Slip speed at the roller's middle (m/s).
    pub slip_speed: f64,
    /// Entrainment speed (m/s).
    pub entrainment: f64,
    /// Roller tilt against the ring (rad).
    pub tilt: f64,
    /// Roller skew against the ring (rad).
    pub skew: f64,
}

/// The roller–race contact element of one race (scene tag `roller_race_contact`), made by the
/// component bound to its bodies.
#[derive(Debug)]
pub struct RollerRaceContact {
    /// Element name (`<bearing>.inner_race`, `<bearing>.outer_race`).
    pub name: String,
    /// Inner or outer race.
    pub race: Race,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedRollerDynamics>,
    bodies: RollerBodies,
    inner: bool,
    /// r_i + D/2 (inner) or r_o − D/2 (outer): the slice-centre radius of first touch
    touch_radius: f64,
    half_d: f64,
    /// rolling radius R_x of the contact and E′ (Hertz pressure)
    rx: f64,
    /// slice width l/n
    width: f64,
    /// m/n of the damping
    slice_mass: f64,
    /// scratch: traction inputs and coefficients, slice loads of every roller
    inputs: Vec<TractionInput>,
    mu: Vec<[f64; 2]>,
    slice_loads: Vec<f64>,
    state: Vec<RollerContactState>,
    ring_load: [f64; 6],
}

raceway_bearing::component_made_serde!(
    RollerRaceContact,
    "roller_race_contact",
    "cylindrical_roller_bearing",
    "with a `dynamics` table (one per race)"
);

impl RollerRaceContact {
    /// The element of race `race` on `bodies`.
    pub(crate) fn new(
        name: String,
        race: Race,
        bearing: Arc<PreparedRollerDynamics>,
        bodies: RollerBodies,
    ) -> Result<Self, BuildError> {
        let dy = &bearing.spec;
        if !(dy.damping_ratio >= 0.0 && dy.damping_ratio.is_finite()) {
            return Err(BuildError::at("dynamics.damping_ratio", "must not be negative"));
        }
        let g = &bearing.geometry;
        let inner = race == Race::Inner;
        let half_d = 0.5 * g.roller_diameter;
        let (ri, ro) = bearing.raceway_radii;
        let n = g.slices.len();
        Ok(RollerRaceContact {
            name,
            race,
            touch_radius: if inner { ri + half_d } else { ro - half_d },
            half_d,
            rx: if inner { g.rolling_radii.0 } else { g.rolling_radii.1 },
            width: g.roller_length / n as f64,
            slice_mass: g.roller_mass / n as f64,
            inputs: vec![TractionInput::default(); n],
            mu: vec![[0.0; 2]; n],
            slice_loads: vec![0.0; n * g.roller_count],
            state: vec![RollerContactState::default(); g.roller_count],
            ring_load: [0.0; 6],
            inner,
            bodies,
            bearing,
        })
    }

    /// Per-roller states of the last evaluation.
    pub fn states(&self) -> &[RollerContactState] {
        &self.state
    }

    /// Slice loads of roller `j` from the last evaluation (N).
    pub fn slice_loads(&self, j: usize) -> &[f64] {
        let n = self.inputs.len();
        &self.slice_loads[j * n..(j + 1) * n]
    }

    /// Force (x, y, z) and moment (about the ring centre) of the rollers on the ring (N, N m).
    pub fn ring_load(&self) -> [f64; 6] {
        self.ring_load
    }

    /// Approach of a slice centre at ring-frame position `p` (m), and its radial direction.
    #[inline]
    fn approach(inner: bool, touch_radius: f64, p: &Vec3, drop: f64) -> Option<(f64, Vec3)> {
        let rho = (p.y * p.y + p.z * p.z).sqrt();
        if rho <= 0.0 {
            return None;
        }
        let d = if inner { touch_radius - rho } else { rho - touch_radius };
        Some((d - drop, Vec3::new(0.0, p.y / rho, p.z / rho)))
    }
}

#[typetag::serde(name = "roller_race_contact")]
impl ForceElement for RollerRaceContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let bearing = self.bearing.clone();
        let g = &bearing.geometry;
        let dy = &bearing.spec;
        let slices = &g.slices;
        let n = slices.len();
        let (inner, touch) = (self.inner, self.touch_radius);
        let ring_frame = if inner { self.bodies.inner } else { self.bodies.outer };
        let ring = ring_frame.kinematics(ctx);
        let o = ring.position;
        let rm = ring.orientation.to_rotation_matrix();
        let axis = rm * Vec3::x();
        let use_film = dy.traction.uses_film();
        // +1: the race pushes the roller along +e_r (inner), −1 (outer)
        let side = if self.inner { 1.0 } else { -1.0 };
        let (eta, alpha) = (g.lubricant.viscosity.value(), g.lubricant.pressure_viscosity.value());
        let mut ring_force = Vec3::zeros();
        let mut ring_torque = Vec3::zeros();
        for (j, &ri) in self.bodies.rollers.iter().enumerate() {
            let roller = *ctx.rigid(ri);
            let c = roller.position;
            let a = roller.orientation * Vec3::x();
            let st = &mut self.state[j];
            *st = RollerContactState::default();
            let sl = &mut self.slice_loads[j * n..(j + 1) * n];
            sl.fill(0.0);
            // the roller's middle: tilt, skew, orbit, entrainment and slip
            let cl = rm.transpose() * (c - o);
            let rho_c = (cl.y * cl.y + cl.z * cl.z).sqrt();
            if rho_c <= 0.0 {
                continue;
            }
            let er_c = rm * Vec3::new(0.0, cl.y / rho_c, cl.z / rho_c);
            let et_c = axis.cross(&er_c);
            let (ax, ar, at) = (a.dot(&axis), a.dot(&er_c), a.dot(&et_c));
            st.tilt = ar.atan2(ax);
            st.skew = at.atan2(ax);
            let orbit = (roller.velocity - ring.velocity).dot(&et_c) / rho_c;
            let p0 = c - er_c * (side * self.half_d);
            let (ur, ug) = surface_speeds(&roller, &ring, o, axis, orbit, p0, et_c);
            let entrainment = 0.5 * (ur + ug).abs();
            st.entrainment = entrainment;
            let s0 = roller.point_velocity(&p0) - ring.point_velocity(&p0);
            st.slip_speed = (s0 - er_c * s0.dot(&er_c)).norm();
            // pass 1: slice loads (and the traction inputs of the loaded ones)
            let mut total = 0.0;
            let mut any = false;
            for (k, slot) in sl.iter_mut().enumerate() {
                let x = slices.x[k];
                let pk = c + a * x;
                let Some((delta, er_l)) =
                    Self::approach(inner, touch, &(rm.transpose() * (pk - o)), slices.drop[k])
                else {
                    continue;
                };
                if delta <= 0.0 {
                    continue;
                }
                let (elastic, stiff) = slices.load(delta);
                let er = rm * er_l;
                let rate = -side * (roller.point_velocity(&pk) - ring.point_velocity(&pk)).dot(&er);
                let damping = 2.0 * dy.damping_ratio * (stiff * self.slice_mass).sqrt();
                let q = (elastic + damping * rate).max(0.0);
                *slot = q;
                total += q;
                any |= q > 0.0;
            }
            st.load = total;
            if !any {
                continue;
            }
            let film = if use_film && entrainment > 0.0 {
                let f = bearing.film.thickness(&LineFilmInput {
                    rx: self.rx,
                    e_prime: g.e_prime,
                    load_per_length: total / g.roller_length,
                    entrainment_speed: entrainment,
                    viscosity: eta,
                    pressure_viscosity: alpha,
                });
                f.central.unwrap_or(f.minimum)
            } else {
                0.0
            };
            // pass 2: traction per slice on its slip
            let mut force = Vec3::zeros();
            let mut torque = Vec3::zeros();
            let mut ring_t = Vec3::zeros();
            for (k, &q) in sl.iter().enumerate() {
                let pk = c + a * slices.x[k];
                let Some((_, er_l)) = Self::approach(inner, touch, &(rm.transpose() * (pk - o)), 0.0) else {
                    continue;
                };
                let er = rm * er_l;
                let et = axis.cross(&er);
                let point = pk - er * (side * self.half_d);
                let slip = roller.point_velocity(&point) - ring.point_velocity(&point);
                let p_max = if q > 0.0 { (q / self.width * g.e_prime / (PI * self.rx)).sqrt() } else { 0.0 };
                self.inputs[k] = TractionInput {
                    slip_velocity: [slip.dot(&et), slip.dot(&axis)],
                    entrainment_speed: entrainment,
                    pressure: 0.25 * PI * p_max,
                    film_thickness: film,
                };
            }
            dy.traction.coefficients(&self.inputs, &mut self.mu);
            for (k, &q) in sl.iter().enumerate() {
                if q <= 0.0 {
                    continue;
                }
                let pk = c + a * slices.x[k];
                let Some((_, er_l)) = Self::approach(inner, touch, &(rm.transpose() * (pk - o)), 0.0) else {
                    continue;
                };
                let er = rm * er_l;
                let et = axis.cross(&er);
                let [mt, ma] = self.mu[k];
                let normal = er * (side * q);
                let traction = (et * mt + axis * ma) * q;
                let point = pk - er * (side * self.half_d);
                // the normal force through the slice centre, the traction at the surface point
                force += normal + traction;
                torque += (pk - c).cross(&normal) + (point - c).cross(&traction);
                ring_t -= (pk - o).cross(&normal) + (point - o).cross(&traction);
            }
            loads.add(BodyRef::Rigid(ri), force, torque);
            ring_force -= force;
            ring_torque += ring_t;
        }
        loads.add(ring_frame.body, ring_force, ring_torque);
        self.ring_load =
            [ring_force.x, ring_force.y, ring_force.z, ring_torque.x, ring_torque.y, ring_torque.z];
    }

    /// Σ (K/n)(9/19) δ^(19/9) over the loaded slices.
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let g = &self.bearing.geometry;
        let s = &g.slices;
        let (inner, touch) = (self.inner, self.touch_radius);
        let ring = if inner { self.bodies.inner } else { self.bodies.outer }.kinematics(ctx);
        let mut e = 0.0;
        for &ri in &self.bodies.rollers {
            let r = ctx.rigid(ri);
            let a = r.orientation * Vec3::x();
            for (x, p) in s.x.iter().zip(&s.drop) {
                let pl = ring.orientation.inverse_transform_vector(&(r.position + a * *x - ring.position));
                if let Some((d, _)) = Self::approach(inner, touch, &pl, *p)
                    && d > 0.0
                {
                    e += s.k_slice * 9.0 / 19.0 * d.powf(19.0 / 9.0);
                }
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        let z = self.state.len();
        let n = self.inputs.len();
        let mut v = Vec::with_capacity((5 + n) * z + 7);
        for j in 0..z {
            v.push(SignalSpec::new(format!("roller{j}.load"), "N"));
            v.push(SignalSpec::new(format!("roller{j}.slip_speed"), "m/s"));
            v.push(SignalSpec::new(format!("roller{j}.film"), "m"));
            v.push(SignalSpec::new(format!("roller{j}.tilt"), "rad"));
            v.push(SignalSpec::new(format!("roller{j}.skew"), "rad"));
            for k in 0..n {
                v.push(SignalSpec::new(format!("roller{j}.slice{k}.load"), "N"));
            }
        }
        for c in ["x", "y", "z"] {
            v.push(SignalSpec::new(format!("force.{c}"), "N"));
        }
        for c in ["x", "y", "z"] {
            v.push(SignalSpec::new(format!("moment.{c}"), "N m"));
        }
        v.push(SignalSpec::new("friction_torque", "N m"));
        v
    }

    fn write_signals(&self, out: &mut [f64]) {
        let g = &self.bearing.geometry;
        let n = self.inputs.len();
        let per = 5 + n;
        for (j, s) in self.state.iter().enumerate() {
            let film = if s.load > 0.0 && s.entrainment > 0.0 {
                let f = self.bearing.film.thickness(&LineFilmInput {
                    rx: self.rx,
                    e_prime: g.e_prime,
                    load_per_length: s.load / g.roller_length,
                    entrainment_speed: s.entrainment,
                    viscosity: g.lubricant.viscosity.value(),
                    pressure_viscosity: g.lubricant.pressure_viscosity.value(),
                });
                f.central.unwrap_or(f.minimum)
            } else {
                0.0
            };
            let o = per * j;
            out[o..o + 5].copy_from_slice(&[s.load, s.slip_speed, film, s.tilt, s.skew]);
            out[o + 5..o + per].copy_from_slice(self.slice_loads(j));
        }
        let z = self.state.len();
        out[per * z..per * z + 6].copy_from_slice(&self.ring_load);
        out[per * z + 6] = self.ring_load[3];
    }
}
