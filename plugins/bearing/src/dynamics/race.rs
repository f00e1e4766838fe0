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

use super::{BearingBodies, BearingData, BoundBodies, ContactTable, build_error, strip_weights};
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, Resolver};
use raceway_tribology::ehl::FilmInput;
use raceway_tribology::traction::TractionInput;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which race.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Race {
    /// The inner ring's groove.
    Inner,
    /// The outer ring's groove.
    Outer,
}

/// State of one ball's contact after an evaluation (for signals).
#[derive(Clone, Copy, Debug, Default)]
pub struct ContactState {
    /// Normal load (N).
    pub load: f64,
    /// Elastic overlap δ (m, negative: clearance).
    pub overlap: f64,
    /// Contact angle (rad).
    pub contact_angle: f64,
    /// Slip speed at the contact centre (m/s).
    pub slip_speed: f64,
    /// Spin-to-roll ratio of the ball relative to the ring.
    pub spin_to_roll: f64,
    /// Central film thickness (m).
    pub film: f64,
}

#[derive(Clone, Debug)]
struct Bound {
    bodies: BoundBodies,
    table: ContactTable,
    inner: bool,
    sense: f64,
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
}

/// The ball–race contact element of one race (scene tag `ball_race_contact`); the bearing
/// component adds one per race.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallRaceContact {
    /// Element name (signals are `<name>.ball<j>.load`, ...).
    pub name: String,
    /// Inner or outer race.
    pub race: Race,
    /// The bodies.
    pub bodies: BearingBodies,
    /// The bearing.
    pub bearing: BearingData,
    #[serde(skip)]
    bound: Option<Bound>,
    #[serde(skip)]
    state: Vec<ContactState>,
    #[serde(skip)]
    ring_load: [f64; 6],
}

impl BallRaceContact {
    /// A new element (the component's constructor).
    pub fn new(name: String, race: Race, bodies: BearingBodies, bearing: BearingData) -> Self {
        BallRaceContact { name, race, bodies, bearing, bound: None, state: Vec::new(), ring_load: [0.0; 6] }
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
}

#[typetag::serde(name = "ball_race_contact")]
impl ForceElement for BallRaceContact {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let g = self.bearing.geometry().map_err(build_error)?;
        let bodies = self.bodies.resolve(r, g.ball_count)?;
        let dy = &self.bearing.dynamics;
        if !(1..=200).contains(&dy.strips) {
            return Err(BuildError::at("dynamics.strips", "use 1 to 200 strips per contact ellipse"));
        }
        if !(dy.damping_ratio >= 0.0 && dy.damping_ratio.is_finite()) {
            return Err(BuildError::at("dynamics.damping_ratio", "must not be negative"));
        }
        let inner = self.race == Race::Inner;
        let table = ContactTable::new(&g, inner)?;
        let d = g.ball_diameter;
        let (f, clearance) = if inner {
            (g.inner_conformity, g.race_clearance.0)
        } else {
            (g.outer_conformity, g.race_clearance.1)
        };
        let free_distance = (f - 0.5) * d;
        let l0 = free_distance - clearance;
        let (sa, ca) = g.free_contact_angle.sin_cos();
        let sense = self.bearing.thrust_direction.sense();
        let shift = dy.preload_shift.map_or(0.0, |l| l.value());
        if !shift.is_finite() || shift.abs() > g.centre_distance {
            return Err(BuildError::at(
                "dynamics.preload_shift",
                format!(
                    "must be smaller than the curvature-centre distance A0 = {:.4} mm",
                    g.centre_distance * 1e3
                ),
            ));
        }
        let (locus_radius, axial_offset) = if inner {
            (0.5 * g.pitch_diameter + l0 * ca, sense * (l0 * sa + shift))
        } else {
            (0.5 * g.pitch_diameter - l0 * ca, -sense * l0 * sa)
        };
        let (weights, xi) = strip_weights(dy.strips);
        self.state = vec![ContactState::default(); g.ball_count];
        self.bound = Some(Bound {
            bodies,
            table,
            inner,
            sense,
            free_distance,
            locus_radius,
            axial_offset,
            half_d: 0.5 * d,
            rbar: 2.0 * f * d / (2.0 * f + 1.0),
            ball_mass: g.ball_mass,
            viscosity: g.lubricant.viscosity.value(),
            pressure_viscosity: g.lubricant.pressure_viscosity.value(),
            weights,
            xi,
        });
        Ok(())
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let Some(b) = &self.bound else { return };
        let dy = &self.bearing.dynamics;
        let ring_frame = if b.inner { b.bodies.inner } else { b.bodies.outer };
        let ring = ring_frame.kinematics(ctx);
        let (o, rq) = (ring.position, ring.orientation);
        let axis = rq * Vec3::x();
        let mut ring_force = Vec3::zeros();
        let mut ring_torque = Vec3::zeros();
        for (j, &bi) in b.bodies.balls.iter().enumerate() {
            let ball = ctx.rigid(bi);
            let c = ball.position;
            let p = rq.inverse_transform_vector(&(c - o));
            let rho = p.y.hypot(p.z);
            let st = &mut self.state[j];
            *st = ContactState::default();
            if rho <= 0.0 {
                continue;
            }
            let (cy, sz) = (p.y / rho, p.z / rho);
            let groove = Vec3::new(b.axial_offset, b.locus_radius * cy, b.locus_radius * sz);
            let d = p - groove;
            let len = d.norm();
            let delta = len - b.free_distance;
            let radial = d.y * cy + d.z * sz;
            let alpha = if b.inner { (-b.sense * d.x).atan2(-radial) } else { (b.sense * d.x).atan2(radial) };
            st.overlap = delta;
            st.contact_angle = alpha;
            if delta <= 0.0 || alpha <= 0.0 || alpha >= 0.5 * PI {
                continue;
            }
            let n = rq * (d / len);
            let et = rq * Vec3::new(0.0, -sz, cy);
            let w = n.cross(&et);
            let cos_a = alpha.cos();
            let k = b.table.stiffness(cos_a);
            let root = delta.sqrt();
            let elastic = k * delta * root;
            let groove_in = o + rq * groove;
            let rate = (ball.velocity - ring.point_velocity(&groove_in)).dot(&n);
            let damping = 2.0 * dy.damping_ratio * (1.5 * k * root * b.ball_mass).sqrt();
            let load = (elastic + damping * rate).max(0.0);
            st.load = load;
            if load <= 0.0 {
                continue;
            }
            let (a, bb) = b.table.semi_axes(cos_a, elastic);
            let p_max = if a * bb > 0.0 { 1.5 * load / (PI * a * bb) } else { 0.0 };
            // contact-point kinematics: the contact moves with the ball's orbit about the ring axis
            let orbit = (ball.velocity - ring.velocity).dot(&et) / rho;
            let depth = (b.half_d.powi(2) - a * a).max(0.0).sqrt();
            let sqrt_rbar_a = (b.rbar * b.rbar - a * a).max(0.0).sqrt();
            // the contact centre on the pressure surface (Eq. 5 at x = 0)
            let r0 = n * (b.rbar - sqrt_rbar_a + depth);
            let p0 = c + r0;
            let v_cp = ball.velocity + (axis * orbit).cross(&r0);
            let vb0 = ball.velocity + ball.angular_velocity.cross(&r0);
            let vr0 = ring.point_velocity(&p0);
            let (ub, ur) = ((vb0 - v_cp).dot(&et), (vr0 - v_cp).dot(&et));
            let entrainment = 0.5 * (ub + ur).abs();
            let slip0 = vb0 - vr0;
            st.slip_speed = (slip0 - n * slip0.dot(&n)).norm();
            let w_rel = ball.angular_velocity - ring.angular_velocity;
            let spin = w_rel.dot(&n);
            let roll = (w_rel - n * spin).norm();
            st.spin_to_roll = if roll > 0.0 { spin / roll } else { 0.0 };
            let film = if entrainment > 0.0 {
                dy.film
                    .thickness(&FilmInput {
                        contact: *b.table.nearest(cos_a),
                        load: elastic,
                        entrainment_speed: entrainment,
                        slide_roll_ratio: (ub - ur).abs() / entrainment,
                        viscosity: b.viscosity,
                        pressure_viscosity: b.pressure_viscosity,
                    })
                    .central
            } else {
                0.0
            };
            st.film = film;
            let mut force = Vec3::zeros();
            let mut torque = Vec3::zeros();
            for (&wk, &xk) in b.weights.iter().zip(&b.xi) {
                let x = xk * a;
                let z = (b.rbar * b.rbar - x * x).max(0.0).sqrt() - sqrt_rbar_a + depth;
                let r = w * x + n * z;
                let point = c + r;
                let vb = ball.velocity + ball.angular_velocity.cross(&r);
                let vr = ring.point_velocity(&point);
                let s = vb - vr;
                let mu = dy.traction.coefficient(&TractionInput {
                    slip_velocity: [s.dot(&et), s.dot(&w)],
                    entrainment_speed: entrainment,
                    pressure: 0.25 * PI * p_max * (1.0 - xk * xk).max(0.0).sqrt(),
                    film_thickness: film,
                });
                let q = load * wk;
                let f = (et * mu[0] + w * mu[1] - n) * q;
                force += f;
                torque += r.cross(&f);
                ring_torque -= (point - o).cross(&f);
            }
            loads.add(BodyRef::Rigid(bi), force, torque);
            ring_force -= force;
        }
        loads.add(ring_frame.body, ring_force, ring_torque);
        self.ring_load =
            [ring_force.x, ring_force.y, ring_force.z, ring_torque.x, ring_torque.y, ring_torque.z];
    }

    /// Σ 0.4 K(α) δ^2.5 over loaded balls (the Hertz potential at the current contact angle).
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let Some(b) = &self.bound else { return 0.0 };
        let ring = if b.inner { b.bodies.inner } else { b.bodies.outer }.kinematics(ctx);
        let mut e = 0.0;
        for &bi in &b.bodies.balls {
            let p = ring.orientation.inverse_transform_vector(&(ctx.rigid(bi).position - ring.position));
            let rho = p.y.hypot(p.z);
            if rho <= 0.0 {
                continue;
            }
            let groove = Vec3::new(b.axial_offset, b.locus_radius * p.y / rho, b.locus_radius * p.z / rho);
            let d = p - groove;
            let delta = d.norm() - b.free_distance;
            let radial = (d.y * p.y + d.z * p.z) / rho;
            let alpha = if b.inner { (-b.sense * d.x).atan2(-radial) } else { (b.sense * d.x).atan2(radial) };
            if delta > 0.0 && alpha > 0.0 && alpha < 0.5 * PI {
                e += 0.4 * b.table.stiffness(alpha.cos()) * delta * delta * delta.sqrt();
            }
        }
        e
    }

    fn signals(&self) -> Vec<SignalSpec> {
        let z = self.bearing.geometry.ball_count;
        let mut v = Vec::with_capacity(5 * z + 7);
        for j in 0..z {
            v.push(SignalSpec::new(format!("ball{j}.load"), "N"));
            v.push(SignalSpec::new(format!("ball{j}.contact_angle"), "rad"));
            v.push(SignalSpec::new(format!("ball{j}.slip_speed"), "m/s"));
            v.push(SignalSpec::new(format!("ball{j}.spin_to_roll"), "1"));
            v.push(SignalSpec::new(format!("ball{j}.film"), "m"));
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
        let z = self.state.len();
        for (j, s) in self.state.iter().enumerate() {
            out[5 * j..5 * j + 5].copy_from_slice(&[
                s.load,
                s.contact_angle,
                s.slip_speed,
                s.spin_to_roll,
                s.film,
            ]);
        }
        out[5 * z..5 * z + 6].copy_from_slice(&self.ring_load);
        // the torque of the balls on the ring about its axis (the drive supplies the opposite)
        out[5 * z + 6] = self.ring_load[3];
    }
}
