//! The steady state of a ball under pure axial load with its friction from the traction law: a
//! quasi-static reference with no raceway-control hypothesis.
//!
//! Jones–Harris ([`crate::quasistatic`]) decides beforehand which race reacts the ball's
//! gyroscopic moment (λ_i, λ_o) and takes the ball's spin axis from no-slip at the controlling
//! contact. The dynamic bearing decides neither: the spin axis settles where the traction of both
//! contacts balances the moment. This module solves for that steady state directly, so the
//! dynamic bearing can be compared with a reference that makes its physical assumptions and no
//! others.
//!
//! Under a pure axial load every ball is alike and, in the frame turning with the balls' orbit at
//! ω_m, stands still with a constant angular velocity Ω. Take the ball at azimuth 0: x axial,
//! y radial, z along its orbit. The unknowns are the ball centre (x_b, y_b), the inner ring's
//! axial displacement u, Ω (three components) and ω_m: seven. The equations are the ball's
//! force balance with the centrifugal force, Σ F + m ω_m² y_b ŷ = 0 (three), its moment balance
//! with the gyroscopic term, Σ M = d(J Ω)/dt = ω_m x̂ × J Ω (three), and the inner ring's axial
//! balance, F_a = Z × (the axial force of the inner race on one ball) (one).
//!
//! Each contact is written here independently of the dynamic element: the overlap and
//! contact angle from the ball centre, the exact Hertz solution at that angle (not the element's
//! table), the ellipse cut into the same strips across its major axis, each strip point on the
//! pressure surface of paper Eq. 5, its slip as a cross product of the relative angular velocity
//! with the point's position, and the strip tractions from the scene's `TractionLaw` (the film
//! from its `FilmThickness` law when the traction law uses one, given the exact Hertz contact
//! where the element uses its table's nearest node). It shares with the element the
//! physics it is meant to share: the groove curvature centres (paper Eq. 1), the strip weights
//! and the laws. The at-rest solution is checked against static Jones–Harris, whose geometry is
//! its own.
//!
//! Left out, as small at this operating point: the cage (the pocket force that drives it against
//! its land drag, and the pocket friction), and contact damping (nothing moves in the orbiting
//! frame). Left out by construction: gravity and any load but the axial force. Signs follow
//! Jones–Harris: β and M_g have the signs of [`crate::quasistatic::BallSolution`]'s (Harris':
//! β > 0, and M_g < 0 for a positive shaft speed).

use crate::dynamics::{PreparedDynamics, groove_centre, strip_weights};
use crate::geometry::BearingGeometry;
use crate::quasistatic::{QuasiStaticError, QuasiStaticSolution};
use raceway_core::math::{DMatrix, DVector, Vec3};
use raceway_tribology::ehl::FilmInput;
use raceway_tribology::traction::TractionInput;
use serde::Serialize;

/// One contact of the ball at the solution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TractionContact {
    /// Normal load Q (N).
    pub load: f64,
    /// Contact angle α (rad).
    pub contact_angle: f64,
    /// Total traction force on the ball (N), (axial, radial, tangential).
    pub traction: [f64; 3],
    /// Moment of the contact's forces on the ball about its centre (N m), (axial, radial,
    /// tangential).
    pub moment: [f64; 3],
}

/// The traction-consistent steady state of a ball under pure axial load.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TractionEquilibrium {
    /// Shaft speed ω_i (rad/s).
    pub shaft_speed: f64,
    /// Axial load on the inner ring (N, global x).
    pub axial_load: f64,
    /// The inner ring's axial displacement (m, global x).
    pub ring_displacement: f64,
    /// Ball centre (axial, radial) in the bearing's frame (m).
    pub ball_centre: [f64; 2],
    /// Orbital (cage) speed ω_m (rad/s).
    pub orbital_speed: f64,
    /// Ball angular velocity Ω, absolute, (axial, radial, tangential) (rad/s).
    pub ball_angular_velocity: [f64; 3],
    /// Pitch β of the ball's spin axis relative to the orbiting frame, Ω − ω_m x̂, projected on
    /// the load plane, with the sign of Jones–Harris' β (rad); None when the ball does not spin.
    pub pitch_angle: Option<f64>,
    /// Gyroscopic moment |J ω_m Ω_y| about the tangential axis, with the sign of Jones–Harris'
    /// M_g (N m).
    pub gyroscopic_moment: f64,
    /// Fraction of the gyroscopic moment reacted at the inner contact (outer control would be 0);
    /// None without a gyroscopic moment (at rest).
    pub inner_share: Option<f64>,
    /// Inner contact.
    pub inner: TractionContact,
    /// Outer contact.
    pub outer: TractionContact,
    /// Largest scaled residual at the solution.
    pub residual: f64,
}

/// A groove of the bearing in the ball's load plane.
struct Groove {
    inner: bool,
    /// curvature centre (axial, radial) with the ring undisplaced
    centre: [f64; 2],
    /// (f − ½)D
    free_distance: f64,
    /// radius of the pressure surface of Eq. 5, 2fD/(2f + 1)
    rbar: f64,
}

struct Problem<'a> {
    g: BearingGeometry,
    data: &'a PreparedDynamics,
    grooves: [Groove; 2],
    sense: f64,
    speed: f64,
    axial_load: f64,
    weights: Vec<f64>,
    xi: Vec<f64>,
}

/// Unknowns: [x_b, y_b, u, Ω_x, Ω_y, Ω_z, ω_m].
type Unknowns = [f64; 7];

impl Problem<'_> {
    /// Forces and moments of one race on the ball at the unknowns `p`; None when the ball has
    /// left the groove or the Hertz solution fails.
    fn contact(&self, groove: &Groove, p: &Unknowns) -> Option<(TractionContact, Vec3)> {
        let [xb, yb, u, ox, oy, oz, wm] = *p;
        let d = self.g.ball_diameter;
        let (gx, gy) = (groove.centre[0] + if groove.inner { u } else { 0.0 }, groove.centre[1]);
        let dv = Vec3::new(xb - gx, yb - gy, 0.0);
        let len = dv.norm();
        let delta = len - groove.free_distance;
        let n = dv / len;
        let (sin_a, cos_a) = if groove.inner { (-self.sense * n.x, -n.y) } else { (self.sense * n.x, n.y) };
        // (negated so that a NaN position counts as no contact)
        if !(delta > 0.0 && sin_a > 0.0 && cos_a > 0.0) {
            return None;
        }
        let hertz = self.g.contact(groove.inner, cos_a).ok()?;
        let load = hertz.load(delta);
        let (a, _) = hertz.semi_axes(load);
        let p_max = hertz.peak_pressure(load);
        let ring_speed = if groove.inner { self.speed } else { 0.0 };
        let axis = Vec3::x();
        let e_t = Vec3::z();
        let w = n.cross(&e_t);
        let omega = Vec3::new(ox, oy, oz);
        let centre = Vec3::new(xb, yb, 0.0);
        // ball centre velocity (orbit) and the ring's material velocity at a point
        let v_ball = (axis * wm).cross(&centre);
        let ring_velocity = |r: &Vec3| (axis * ring_speed).cross(r);
        let half = 0.5 * d;
        let depth = (half * half - a * a).max(0.0).sqrt();
        let foot = (groove.rbar * groove.rbar - a * a).max(0.0).sqrt();
        let height = |x: f64| (groove.rbar * groove.rbar - x * x).max(0.0).sqrt() - foot + depth;
        // entrainment: both surfaces' speeds along the orbit, relative to the contact centre,
        // which moves with the orbit
        let r0 = n * height(0.0);
        let orbit_point = |r: &Vec3| (axis * wm).cross(&(centre + r));
        let u_ball = (v_ball + omega.cross(&r0) - orbit_point(&r0)).dot(&e_t);
        let u_ring = (ring_velocity(&(centre + r0)) - orbit_point(&r0)).dot(&e_t);
        let entrainment = 0.5 * (u_ball + u_ring).abs();
        let law = &self.data.spec.traction;
        let film = if law.uses_film() && entrainment > 0.0 {
            self.data
                .spec
                .film
                .thickness(&FilmInput {
                    contact: hertz,
                    load,
                    entrainment_speed: entrainment,
                    slide_roll_ratio: (u_ball - u_ring).abs() / entrainment,
                    viscosity: self.g.lubricant.viscosity.value(),
                    pressure_viscosity: self.g.lubricant.pressure_viscosity.value(),
                })
                .central
        } else {
            0.0
        };
        let mut force = Vec3::zeros();
        let mut moment = Vec3::zeros();
        let mut traction = Vec3::zeros();
        for (&wk, &xk) in self.weights.iter().zip(&self.xi) {
            let x = xk * a;
            let r = w * x + n * height(x);
            let slip = v_ball + omega.cross(&r) - ring_velocity(&(centre + r));
            let mu = law.coefficient(&TractionInput {
                slip_velocity: [slip.dot(&e_t), slip.dot(&w)],
                entrainment_speed: entrainment,
                pressure: 0.25 * std::f64::consts::PI * p_max * (1.0 - xk * xk).max(0.0).sqrt(),
                film_thickness: film,
            });
            let q = load * wk;
            let t = (e_t * mu[0] + w * mu[1]) * q;
            let f = t - n * q;
            traction += t;
            force += f;
            moment += r.cross(&f);
        }
        let contact = TractionContact {
            load,
            contact_angle: sin_a.atan2(cos_a),
            traction: traction.into(),
            moment: moment.into(),
        };
        Some((contact, force))
    }

    /// Both contacts, the total force and moment on the ball and the scaled residual.
    fn residual(&self, p: &Unknowns) -> Option<([f64; 7], TractionContact, TractionContact)> {
        let (ci, fi) = self.contact(&self.grooves[0], p)?;
        let (co, fo) = self.contact(&self.grooves[1], p)?;
        let [_, yb, _, ox, oy, oz, wm] = *p;
        let g = &self.g;
        let force = fi + fo + Vec3::new(0.0, g.ball_mass * wm * wm * yb, 0.0);
        // d(JΩ)/dt in the inertial frame for Ω constant in the orbiting frame
        let gyro = Vec3::x().cross(&Vec3::new(ox, oy, oz)) * (g.ball_inertia * wm);
        let moment = Vec3::from(ci.moment) + Vec3::from(co.moment) - gyro;
        let z = g.ball_count as f64;
        let q_ref = (self.axial_load.abs() / z).max(1.0);
        let m_ref = q_ref * 0.5 * g.ball_diameter;
        // the inner ring: the axial load against the Z balls' reaction −F_i
        let ring = (self.axial_load - z * fi.x) / (z * q_ref);
        Some((
            [
                force.x / q_ref,
                force.y / q_ref,
                force.z / q_ref,
                moment.x / m_ref,
                moment.y / m_ref,
                moment.z / m_ref,
                ring,
            ],
            ci,
            co,
        ))
    }
}

/// The traction-consistent steady state of the prepared bearing `data` (its preload already a
/// shift, its traction law given its lubricant) at shaft speed `speed` (rad/s) under the axial
/// force `axial_load` (N, global x) on the inner ring, found by Newton's method from `start`, a
/// Jones–Harris solution at the same load and speed (any control).
pub fn axial_traction_equilibrium(
    data: &PreparedDynamics,
    speed: f64,
    axial_load: f64,
    start: &QuasiStaticSolution,
) -> Result<TractionEquilibrium, QuasiStaticError> {
    let fail = |m: String| QuasiStaticError::NoConvergence(m);
    let invalid = |m: String| QuasiStaticError::Invalid(m);
    let g = data.geometry().clone();
    let dy = &data.spec;
    if !(1..=200).contains(&dy.strips) {
        return Err(invalid("`dynamics.strips`: use 1 to 200 strips per contact ellipse".into()));
    }
    let sense = data.bearing.sense();
    let d = g.ball_diameter;
    let shift = data.bearing.preload_shift;
    if !(shift.is_finite() && shift.abs() <= g.centre_distance) {
        return Err(invalid(format!(
            "`dynamics.preload_shift` must be smaller than the curvature-centre distance A0 = {:.4} mm",
            g.centre_distance * 1e3
        )));
    }
    let groove = |inner: bool| {
        let (free_distance, centre) = groove_centre(&g, inner, sense, shift);
        let f = if inner { g.inner_conformity } else { g.outer_conformity };
        Groove { inner, centre, free_distance, rbar: 2.0 * f * d / (2.0 * f + 1.0) }
    };
    let (weights, xi) = strip_weights(dy.strips);
    let grooves = [groove(true), groove(false)];
    let b0 = start.balls.first().ok_or_else(|| fail("the start has no balls".into()))?;
    let lo = grooves[1].free_distance - g.race_clearance.1;
    let (sa, ca) = g.free_contact_angle.sin_cos();
    let (sp, cp) = b0.azimuth.sin_cos();
    let sv = b0.spin_vector;
    let mut p: Unknowns = [
        -sense * lo * sa + sense * b0.x1,
        0.5 * g.pitch_diameter - lo * ca + b0.x2,
        start.ring_displacement[0],
        b0.orbital_speed + sv[0],
        sv[1] * cp + sv[2] * sp,
        -sv[1] * sp + sv[2] * cp,
        b0.orbital_speed,
    ];
    let problem = Problem { g, data, grooves, sense, speed, axial_load, weights, xi };
    // max-norm; NaN counts as infinite (f64::max would drop it)
    let norm =
        |r: &[f64; 7]| r.iter().fold(0.0f64, |m, x| if x.is_nan() { f64::INFINITY } else { m.max(x.abs()) });
    let scale = [
        1e-6,
        1e-6,
        1e-6,
        speed.abs().max(1.0),
        speed.abs().max(1.0),
        speed.abs().max(1.0),
        speed.abs().max(1.0),
    ];
    let (mut r, _, _) =
        problem.residual(&p).ok_or_else(|| fail("the start has an unloaded contact".into()))?;
    'newton: for _ in 0..100 {
        if norm(&r) < 1e-11 {
            break;
        }
        // Jacobian by central differences in scaled unknowns
        let mut jac = DMatrix::<f64>::zeros(7, 7);
        for c in 0..7 {
            let h = 1e-7 * scale[c];
            let (mut pp, mut pm) = (p, p);
            pp[c] += h;
            pm[c] -= h;
            let rp = problem.residual(&pp).ok_or_else(|| fail("a contact opened".into()))?.0;
            let rm = problem.residual(&pm).ok_or_else(|| fail("a contact opened".into()))?.0;
            // the step as represented (positions of 3e-2 m round a 1e-13 m step)
            let h2 = pp[c] - pm[c];
            for k in 0..7 {
                jac[(k, c)] = (rp[k] - rm[k]) / h2 * scale[c];
            }
        }
        let step = jac.lu().solve(&DVector::from_column_slice(&r)).ok_or_else(|| {
            fail(
                "singular Jacobian (a traction law without slope at zero slip, such as `none`, \
                     leaves the ball's spin and orbit undetermined)"
                    .into(),
            )
        })?;
        // damped step: halve until the residual falls
        let mut lambda = 1.0;
        loop {
            let mut trial = p;
            for c in 0..7 {
                trial[c] -= lambda * step[c] * scale[c];
            }
            if let Some((rt, _, _)) = problem.residual(&trial)
                && norm(&rt) < norm(&r)
            {
                p = trial;
                r = rt;
                break;
            }
            lambda *= 0.5;
            if lambda < 1e-6 {
                // at rounding level the residual no longer falls: accept what is converged
                if norm(&r) < 1e-9 {
                    break 'newton;
                }
                return Err(fail(format!("the line search stalled at residual {:.3e}", norm(&r))));
            }
        }
    }
    let res = norm(&r);
    if res >= 1e-9 {
        return Err(fail(format!("Newton stopped at residual {res:.3e}")));
    }
    let (_, inner, outer) = problem.residual(&p).expect("evaluated above");
    let [xb, yb, u, ox, oy, oz, wm] = p;
    // J ω_m Ω_y = −s M_g with Harris' signs (the Jones–Harris spin is ω_B (cos β, −s sin β, 0),
    // ω_B < 0 for a positive shaft speed)
    let moment_y = problem.g.ball_inertia * wm * oy;
    let m_ref = (axial_load.abs() / problem.g.ball_count as f64).max(1.0) * 0.5 * d;
    let spinning = (ox - wm).hypot(oy) > 1e-9 * speed.abs().max(1.0);
    Ok(TractionEquilibrium {
        shaft_speed: speed,
        axial_load,
        ring_displacement: u,
        ball_centre: [xb, yb],
        orbital_speed: wm,
        ball_angular_velocity: [ox, oy, oz],
        pitch_angle: spinning.then(|| -sense * (oy / (ox - wm)).atan()),
        gyroscopic_moment: -sense * moment_y,
        inner_share: (moment_y.abs() > 1e-9 * m_ref).then(|| inner.moment[2] / moment_y),
        inner,
        outer,
        residual: res,
    })
}
