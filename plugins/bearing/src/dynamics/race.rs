//! Ball–race contact (paper Eqs. 1–12), one element per race, looping over all balls.
//!
//! Per ball, in the ring's frame: the ball's azimuth θ, the groove curvature centre on its locus
//! circle at that azimuth (Eq. 1: radius r_f, axial offset ±(f − ½)D sin α0 less the race
//! clearance along the free contact line), the vector from it to the ball centre (Eq. 2), its
//! length less (f − ½)D is the overlap δ (Eq. 4) and its direction n gives the contact angle
//! (Eq. 3). The Hertz ellipse (K, a, b tabulated in cos α) is cut into strips across its major
//! axis; each strip point lies on the pressure surface (Eq. 5), its slip velocity comes from the
//! rigid-body motion of ball and ring (Eqs. 6–8), its traction from the scene's `TractionLaw`
//! (the film from the `FilmThickness` law at the contact centre), and the strip forces and
//! moments are summed on the ball and, reversed, on the ring (Eqs. 9–12). Contact damping
//! c = 2ζ√(k_c m_b) acts on the rate of overlap; the normal force never pulls.

use super::power::{Slot, drive_speed};
use super::{BoundBodies, ContactTable, PreparedDynamics, groove_centre, strip_weights};
use crate::component_made::component_made_serde;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads};
use raceway_tribology::ehl::{FilmInput, FilmThickness};
use raceway_tribology::friction::rolling::rolling_resistance;
use raceway_tribology::traction::TractionInput;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

/// Which race.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Race {
    /// The inner ring's groove.
    Inner,
    /// The outer ring's groove.
    Outer,
}

/// State of one ball's contact after an evaluation (for signals). The contact angle and the
/// film are derived when asked for (the signals are written far less often than the forces are
/// evaluated).
#[derive(Clone, Copy, Debug, Default)]
pub struct ContactState {
    /// Normal load (N).
    pub load: f64,
    /// Elastic overlap δ (m, negative: clearance).
    pub overlap: f64,
    /// (sin α, cos α) of the contact line.
    sin_cos: (f64, f64),
    /// Slip speed at the contact centre (m/s).
    pub slip_speed: f64,
    /// Spin-to-roll ratio of the ball relative to the ring.
    pub spin_to_roll: f64,
    /// Elastic part of the load, the film law's load (N).
    elastic: f64,
    /// Entrainment speed (m/s).
    entrainment: f64,
    /// Slide-to-roll ratio.
    slide_roll: f64,
    /// Traction × slip power over the strips, sliding and spin (W, ≥ 0 for a dissipative law).
    pub traction_power: f64,
    /// Contact damping power: (Q − Q_elastic) δ̇ (W; see [`super::power`]).
    pub damping_power: f64,
}

impl ContactState {
    /// Contact angle (rad).
    pub fn contact_angle(&self) -> f64 {
        self.sin_cos.0.atan2(self.sin_cos.1)
    }

    /// Power the contact dissipates: traction and damping (W).
    pub fn power_loss(&self) -> f64 {
        self.traction_power + self.damping_power
    }
}

/// Per-ball signals of a race element.
const PER_BALL: usize = 6;

/// The EHL rolling-resistance power of a contact estimated from its state (W): Goksem–Hargreaves
/// ([`rolling_resistance`], the ball as a strip of width 2a, as the quasi-static friction does) at
/// the contact's load and entrainment speed. Not a force of the dynamic model ([`super::power`]).
fn rolling_power(b: &Bound, st: &ContactState) -> f64 {
    if st.load <= 0.0 || st.overlap <= 0.0 {
        return 0.0;
    }
    let cos_a = st.sin_cos.1;
    let c = b.table.nearest(cos_a);
    let (a, _) = b.table.semi_axes(cos_a, st.overlap.sqrt());
    let force = rolling_resistance(
        st.load,
        c.rx,
        2.0 * a,
        st.entrainment,
        b.viscosity,
        b.pressure_viscosity,
        c.e_prime,
    );
    force * st.entrainment
}

/// Central film thickness of a contact from its state (0 without load or entrainment).
fn film_of(law: &dyn FilmThickness, b: &Bound, st: &ContactState, cos_a: f64) -> f64 {
    if st.entrainment > 0.0 && st.elastic > 0.0 {
        law.thickness(&FilmInput {
            contact: *b.table.nearest(cos_a),
            load: st.elastic,
            entrainment_speed: st.entrainment,
            slide_roll_ratio: st.slide_roll,
            viscosity: b.viscosity,
            pressure_viscosity: b.pressure_viscosity,
        })
        .central
    } else {
        0.0
    }
}

#[derive(Clone, Debug)]
struct Bound {
    bodies: BoundBodies,
    table: ContactTable,
    inner: bool,
    sense: f64,
    /// the groove is full on both sides (a deep-groove bearing): either thrust loads the ball
    two_sided: bool,
    /// (f − ½)D
    free_distance: f64,
    /// groove-centre locus radius r_f
    locus_radius: f64,
    /// axial offset of the groove centre from the bearing centre plane (m)
    axial_offset: f64,
    half_d: f64,
    rbar: f64,
    ball_mass: f64,
    viscosity: f64,
    pressure_viscosity: f64,
    weights: Vec<f64>,
    xi: Vec<f64>,
    /// √(1 − ξ²) of each strip (its mean pressure over (π/4) p_max)
    pressure_shape: Vec<f64>,
    /// scratch of one contact: the strips' traction inputs, coefficients and (x, z)
    inputs: Vec<TractionInput>,
    mu: Vec<[f64; 2]>,
    xz: Vec<(f64, f64)>,
}

/// Where a ball centre stands against its groove (ring frame): Eqs. 1–4.
#[derive(Clone, Copy, Debug)]
struct ContactLine {
    /// the groove curvature centre at the ball's azimuth
    groove: Vec3,
    /// from it to the ball centre, and its length
    d: Vec3,
    len: f64,
    /// overlap δ = |d| − (f − ½)D
    delta: f64,
    /// sin α and cos α of the contact line (α = atan2(sin, cos) only for the signals)
    sin_a: f64,
    cos_a: f64,
    /// the ball centre's distance from the ring axis and the (y, z) direction cosines of its azimuth
    rho: f64,
    cy: f64,
    sz: f64,
}

impl ContactLine {
    /// Overlapping, with α in (0, π/2): the contact line meets the groove, not the relieved
    /// shoulder. A deep groove (`two_sided`) is full on both sides: α in (−π/2, π/2).
    fn loaded(&self, two_sided: bool) -> bool {
        self.delta > 0.0 && (two_sided || self.sin_a > 0.0) && self.cos_a > 0.0
    }
}

impl Bound {
    /// The contact line of a ball centre at `p` (ring frame); None on the ring axis.
    #[inline]
    fn contact_line(&self, p: &Vec3) -> Option<ContactLine> {
        let rho = (p.y * p.y + p.z * p.z).sqrt();
        if rho <= 0.0 {
            return None;
        }
        let (cy, sz) = (p.y / rho, p.z / rho);
        let groove = Vec3::new(self.axial_offset, self.locus_radius * cy, self.locus_radius * sz);
        let d = p - groove;
        let len = d.norm();
        let radial = d.y * cy + d.z * sz;
        let (sin_a, cos_a) = if self.inner {
            (-self.sense * d.x / len, -radial / len)
        } else {
            (self.sense * d.x / len, radial / len)
        };
        Some(ContactLine { groove, d, len, delta: len - self.free_distance, sin_a, cos_a, rho, cy, sz })
    }
}

/// The ball–race contact element of one race (scene tag `ball_race_contact`); the bearing
/// component makes one per race, bound to its bodies and sharing its prepared bearing.
#[derive(Debug)]
pub struct BallRaceContact {
    /// Element name (signals are `<name>.ball<j>.load`, ...).
    pub name: String,
    /// Inner or outer race.
    pub race: Race,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedDynamics>,
    bound: Bound,
    state: Vec<ContactState>,
    ring_load: [f64; 6],
    /// Power the drive gives through this race (W; 0 unless the ring is the driven inner ring).
    drive_power: f64,
}

component_made_serde!(BallRaceContact, "ball_race_contact", "with a `dynamics` table (one per race)");

impl BallRaceContact {
    /// The element of race `race` of `bearing` on `bodies` (the component's constructor):
    /// checks the strips and damping, tabulates the race's Hertz data.
    pub(crate) fn new(
        name: String,
        race: Race,
        bearing: Arc<PreparedDynamics>,
        bodies: BoundBodies,
    ) -> Result<Self, BuildError> {
        let g = bearing.geometry();
        let dy = &bearing.spec;
        if !(1..=200).contains(&dy.strips) {
            return Err(BuildError::at("dynamics.strips", "use 1 to 200 strips per contact ellipse"));
        }
        if !(dy.damping_ratio >= 0.0 && dy.damping_ratio.is_finite()) {
            return Err(BuildError::at("dynamics.damping_ratio", "must not be negative"));
        }
        let inner = race == Race::Inner;
        let table = ContactTable::new(g, inner)?;
        let d = g.ball_diameter;
        let f = if inner { g.inner_conformity } else { g.outer_conformity };
        let sense = bearing.bearing.sense();
        let shift = bearing.bearing.preload_shift;
        if !shift.is_finite() || shift.abs() > g.centre_distance {
            return Err(BuildError::at(
                "dynamics.preload_shift",
                format!(
                    "must be smaller than the curvature-centre distance A0 = {:.4} mm",
                    g.centre_distance * 1e3
                ),
            ));
        }
        let (free_distance, [axial_offset, locus_radius]) = groove_centre(g, inner, sense, shift);
        let (weights, xi) = strip_weights(dy.strips);
        let bound = Bound {
            bodies,
            table,
            inner,
            sense,
            two_sided: g.deep_groove.is_some(),
            free_distance,
            locus_radius,
            axial_offset,
            half_d: 0.5 * d,
            rbar: 2.0 * f * d / (2.0 * f + 1.0),
            ball_mass: g.ball_mass,
            viscosity: g.lubricant.viscosity.value(),
            pressure_viscosity: g.lubricant.pressure_viscosity.value(),
            pressure_shape: xi.iter().map(|x| (1.0 - x * x).max(0.0).sqrt()).collect(),
            inputs: vec![TractionInput::default(); xi.len()],
            mu: vec![[0.0; 2]; xi.len()],
            xz: vec![(0.0, 0.0); xi.len()],
            weights,
            xi,
        };
        let state = vec![ContactState::default(); g.ball_count];
        Ok(BallRaceContact { name, race, bearing, bound, state, ring_load: [0.0; 6], drive_power: 0.0 })
    }

    /// Per-ball contact states of the last evaluation.
    pub fn states(&self) -> &[ContactState] {
        &self.state
    }

    /// Force (x, y, z) and moment (x, y, z, about the ring centre) of the balls on the ring
    /// from the last evaluation (N, N m).
    pub fn ring_load(&self) -> [f64; 6] {
        self.ring_load
    }

    /// Sum the contacts' losses into the bearing's ledger with the drive's power through this
    /// race, from the balls' torque on the ring about its spin axis and the drive's speed
    /// ([`super::power`]). Kept out of `apply`'s body (cold bookkeeping).
    #[inline(never)]
    fn publish_power(&mut self, spin_torque: f64, drive_speed: f64) {
        let (traction, damping) =
            self.state.iter().fold((0.0, 0.0), |(t, d), s| (t + s.traction_power, d + s.damping_power));
        self.drive_power = -spin_torque * drive_speed;
        let ledger = &self.bearing.power;
        if self.race == Race::Inner {
            ledger.set(Slot::InnerTraction, traction);
            ledger.set(Slot::InnerDamping, damping);
            ledger.set(Slot::InnerDrive, self.drive_power);
            ledger.set(Slot::InnerTorque, spin_torque);
        } else {
            ledger.set(Slot::OuterTraction, traction);
            ledger.set(Slot::OuterDamping, damping);
        }
    }
}

#[typetag::serde(name = "ball_race_contact")]
impl ForceElement for BallRaceContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let b = &mut self.bound;
        let dy = &self.bearing.spec;
        let ring_frame = if b.inner { b.bodies.inner } else { b.bodies.outer };
        let ring = ring_frame.kinematics(ctx);
        let o = ring.position;
        let rm = ring.orientation.to_rotation_matrix();
        let axis = rm * Vec3::x();
        let use_film = dy.traction.uses_film();
        let mut ring_force = Vec3::zeros();
        let mut ring_torque = Vec3::zeros();
        for (j, &bi) in b.bodies.balls.iter().enumerate() {
            let ball = ctx.rigid(bi);
            let c = ball.position;
            let st = &mut self.state[j];
            *st = ContactState::default();
            let Some(line) = b.contact_line(&(rm.transpose() * (c - o))) else { continue };
            let ContactLine { groove, d, len, delta, sin_a, cos_a, rho, cy, sz } = line;
            st.overlap = delta;
            st.sin_cos = (sin_a, cos_a);
            if !line.loaded(b.two_sided) {
                continue;
            }
            let n = rm * (d / len);
            let et = rm * Vec3::new(0.0, -sz, cy);
            let w = n.cross(&et);
            let k = b.table.stiffness(cos_a);
            let root = delta.sqrt();
            let elastic = k * delta * root;
            let groove_in = o + rm * groove;
            let rate = (ball.velocity - ring.point_velocity(&groove_in)).dot(&n);
            let damping = 2.0 * dy.damping_ratio * (1.5 * k * root * b.ball_mass).sqrt();
            let load = (elastic + damping * rate).max(0.0);
            st.load = load;
            // the normal force's power less the stored elastic energy's rate (with the clip)
            st.damping_power = (load - elastic) * rate;
            if load <= 0.0 {
                continue;
            }
            let (a, bb) = b.table.semi_axes(cos_a, root);
            let p_max = if a * bb > 0.0 { 1.5 * load / (PI * a * bb) } else { 0.0 };
            // contact-point kinematics: the contact moves with the ball's orbit about the ring axis
            let orbit = (ball.velocity - ring.velocity).dot(&et) / rho;
            let depth = (b.half_d * b.half_d - a * a).max(0.0).sqrt();
            let sqrt_rbar_a = (b.rbar * b.rbar - a * a).max(0.0).sqrt();
            let z0 = b.rbar - sqrt_rbar_a + depth;
            // Slip of a point r = x·w + z·n from the ball centre (Eqs. 6–8): the ball's surface
            // velocity less the ring's material velocity there, s = s_c + (ω_b − ω_r) × r with
            // s_c the slip of the ball centre. In the orthonormal contact frame (n, e_t, w = n × e_t)
            // its in-plane components are closed forms in (x, z):
            //   s·e_t = s_c·e_t − x (ω_rel·n) + z (ω_rel·w),   s·w = s_c·w − z (ω_rel·e_t).
            let s_c = ball.velocity - ring.point_velocity(&c);
            let w_rel = ball.angular_velocity - ring.angular_velocity;
            let (sc_t, sc_w) = (s_c.dot(&et), s_c.dot(&w));
            let (spin, wr_w, wr_t) = (w_rel.dot(&n), w_rel.dot(&w), w_rel.dot(&et));
            // entrainment: surface speeds relative to the moving contact point, at the centre
            let r0 = n * z0;
            let ub = z0 * (ball.angular_velocity - axis * orbit).dot(&w);
            let v_cp = ball.velocity + (axis * orbit).cross(&r0);
            let ur = (ring.point_velocity(&(c + r0)) - v_cp).dot(&et);
            let entrainment = 0.5 * (ub + ur).abs();
            let (slip_t0, slip_w0) = (sc_t + z0 * wr_w, sc_w - z0 * wr_t);
            st.slip_speed = (slip_t0 * slip_t0 + slip_w0 * slip_w0).sqrt();
            let roll = (w_rel - n * spin).norm();
            st.spin_to_roll = if roll > 0.0 { spin / roll } else { 0.0 };
            st.elastic = elastic;
            st.entrainment = entrainment;
            st.slide_roll = if entrainment > 0.0 { (ub - ur).abs() / entrainment } else { 0.0 };
            let film = if use_film { film_of(dy.film.as_ref(), b, st, cos_a) } else { 0.0 };
            for (k, input) in b.inputs.iter_mut().enumerate() {
                let x = b.xi[k] * a;
                let z = (b.rbar * b.rbar - x * x).max(0.0).sqrt() - sqrt_rbar_a + depth;
                b.xz[k] = (x, z);
                *input = TractionInput {
                    slip_velocity: [sc_t - x * spin + z * wr_w, sc_w - z * wr_t],
                    entrainment_speed: entrainment,
                    pressure: 0.25 * PI * p_max * b.pressure_shape[k],
                    film_thickness: film,
                };
            }
            dy.traction.coefficients(&b.inputs, &mut b.mu);
            // f_k = q_k (μ_t e_t + μ_w w − n); Σ r_k × f_k from the frame's cross products
            // (w × e_t = −n, w × n = e_t, n × e_t = w, n × w = −e_t)
            let (mut s_t, mut s_w, mut s_q) = (0.0, 0.0, 0.0);
            let (mut m_n, mut m_t, mut m_w) = (0.0, 0.0, 0.0);
            for k in 0..b.mu.len() {
                let q = load * b.weights[k];
                let (x, z) = b.xz[k];
                let [mt, mw] = b.mu[k];
                s_t += q * mt;
                s_w += q * mw;
                s_q += q;
                m_n -= q * x * mt;
                m_t -= q * (x + z * mw);
                m_w += q * z * mt;
            }
            let force = et * s_t + w * s_w - n * s_q;
            let torque = n * m_n + et * m_t + w * m_w;
            // The strips' power on the relative motion, F·s_c + T·ω_rel (T about the ball centre;
            // n·s_c = δ̇), is the traction's Σ q_k μ_k·s_k plus the normal force's −Q δ̇ (the
            // normal strip loads' moment −Σ q_k x_k e_t vanishes: the strips are symmetric in x).
            st.traction_power =
                -(s_t * sc_t + s_w * sc_w + m_n * spin + m_t * wr_t + m_w * wr_w) + (s_q - load) * rate;
            loads.add(BodyRef::Rigid(bi), force, torque);
            ring_force -= force;
            // the strips' loads on the ring about its centre: −Σ (c + r_k − o) × f_k
            ring_torque -= (c - o).cross(&force) + torque;
        }
        loads.add(ring_frame.body, ring_force, ring_torque);
        self.ring_load =
            [ring_force.x, ring_force.y, ring_force.z, ring_torque.x, ring_torque.y, ring_torque.z];
        self.publish_power(ring_torque.dot(&axis), drive_speed(ctx, ring_frame.body));
    }

    /// Σ 0.4 K(α) δ^2.5 over loaded balls (the Hertz potential at the current contact angle).
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let b = &self.bound;
        let ring = if b.inner { b.bodies.inner } else { b.bodies.outer }.kinematics(ctx);
        let mut e = 0.0;
        for &bi in &b.bodies.balls {
            let p = ring.orientation.inverse_transform_vector(&(ctx.rigid(bi).position - ring.position));
            if let Some(l) = b.contact_line(&p).filter(|l| l.loaded(b.two_sided)) {
                e += 0.4 * b.table.stiffness(l.cos_a) * l.delta * l.delta * l.delta.sqrt();
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        let z = self.bearing.geometry().ball_count;
        let mut v = Vec::with_capacity(PER_BALL * z + 12);
        for j in 0..z {
            v.push(SignalSpec::new(format!("ball{j}.load"), "N"));
            v.push(SignalSpec::new(format!("ball{j}.contact_angle"), "rad"));
            v.push(SignalSpec::new(format!("ball{j}.slip_speed"), "m/s"));
            v.push(SignalSpec::new(format!("ball{j}.spin_to_roll"), "1"));
            v.push(SignalSpec::new(format!("ball{j}.film"), "m"));
            v.push(SignalSpec::new(format!("ball{j}.power_loss"), "W"));
        }
        for c in ["x", "y", "z"] {
            v.push(SignalSpec::new(format!("force.{c}"), "N"));
        }
        for c in ["x", "y", "z"] {
            v.push(SignalSpec::new(format!("moment.{c}"), "N m"));
        }
        v.push(SignalSpec::new("friction_torque", "N m"));
        v.push(SignalSpec::new("power_loss", "W"));
        v.push(SignalSpec::new("traction_power", "W"));
        v.push(SignalSpec::new("damping_power", "W"));
        v.push(SignalSpec::new("rolling_power", "W"));
        v.push(SignalSpec::new("drive_power", "W"));
        v
    }

    fn write_signals(&self, out: &mut [f64]) {
        let z = self.state.len();
        let (mut traction, mut damping, mut rolling) = (0.0, 0.0, 0.0);
        for (j, s) in self.state.iter().enumerate() {
            let film = if s.load > 0.0 {
                film_of(self.bearing.spec.film.as_ref(), &self.bound, s, s.sin_cos.1)
            } else {
                0.0
            };
            out[PER_BALL * j..PER_BALL * (j + 1)].copy_from_slice(&[
                s.load,
                s.contact_angle(),
                s.slip_speed,
                s.spin_to_roll,
                film,
                s.power_loss(),
            ]);
            traction += s.traction_power;
            damping += s.damping_power;
            rolling += rolling_power(&self.bound, s);
        }
        let o = PER_BALL * z;
        out[o..o + 6].copy_from_slice(&self.ring_load);
        // the torque of the balls on the ring about its axis (the drive supplies the opposite)
        out[o + 6] = self.ring_load[3];
        out[o + 7..o + 12].copy_from_slice(&[
            traction + damping,
            traction,
            damping,
            rolling,
            self.drive_power,
        ]);
    }
}
