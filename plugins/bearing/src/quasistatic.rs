//! Jones–Harris quasi-static model of an angular-contact ball bearing at speed (physics-notes
//! §3.2; Jones 1960, ASME J. Basic Eng. 82:309; Harris & Kotzalas, *Advanced Concepts of Bearing
//! Technology*, ch. 3; Hamrock & Dowson, NASA TM-81691, ch. 3).
//!
//! (Over 1000 lines, kept whole: one idea, the Jones–Harris equilibrium — the per-ball problem,
//! the ring equations and their Newton solves share the ball state and its Jacobian.)
//!
//! Per ball j (load plane at azimuth ψ_j, X1 axial and X2 radial position of the ball centre from
//! the outer groove centre): A1 = A0' sin α0 + δ_a,j, A2 = A0' cos α0 + δ_r,j (the axial and radial
//! shifts of the inner groove centre, mapped to raceway's frame exactly as in [`crate::spring`]);
//! u_i = |A − X| = (f_i − ½)D + δ_i, u_o = |X| = (f_o − ½)D + δ_o; contact angles from the two
//! lines of centres; Q = K(α) δ^1.5 per race (`raceway_tribology::hertz`, exact or Hamrock–Brewe);
//! centrifugal force F_c = ½ m d_m ω_m²; gyroscopic moment M_g = J ω_B ω_m sin β (Harris' sign:
//! M_g < 0); ball equilibrium
//!
//!   Q_i sin α_i − Q_o sin α_o − (M_g/D)(λ_i cos α_i − λ_o cos α_o) = 0,
//!   Q_i cos α_i − Q_o cos α_o + (M_g/D)(λ_i sin α_i − λ_o sin α_o) + F_c = 0,
//!
//! with λ_o = 2, λ_i = 0 for outer-raceway control and λ_i = 2, λ_o = 0 for inner-raceway
//! control; Jones' criterion (outer control when Q_o a_o 𝓔_o cos(α_i − α_o) > Q_i a_i 𝓔_i) may
//! choose per ball. Kinematics from no-slip at both contact centres (§3.2): outer control
//! tan β = sin α_o/(cos α_o + γ′), inner control tan β = sin α_i/(cos α_i − γ′),
//! ω_m/ω_i = (1 − γ′ cos α_i)/[(1 − γ′ cos α_i) + (1 + γ′ cos α_o) cos(β − α_i)/cos(β − α_o)],
//! ω_B = −ω_m (1 + γ′ cos α_o)/(γ′ cos(β − α_o)), γ′ = D/d_m, outer ring fixed.
//!
//! Ring equilibrium: the external load on the inner ring plus the sum of the ball reactions
//! vanishes on every force-controlled DOF; displacement-controlled DOFs are held.
//!
//! Solution (an implementer's choice, equivalent to solving all 4Z + 5 unknowns at once): each
//! ball's two equilibrium equations are solved for (X1, X2) by Newton for a given ring
//! displacement (δ_i, δ_o follow from the compatibility equations); the ring's five equations
//! by an outer Newton with a central-difference Jacobian of the nested solution, started from the
//! static 5-DOF spring ([`crate::spring`], analytic stiffness), with continuation in load (static)
//! and in speed when a direct step fails. The 5×5 stiffness reported is −∂F/∂q of the nested
//! solution (balls re-equilibrated), by central differences.

use crate::ball_contacts::{ball_contacts, film};
use crate::geometry::BearingGeometry;
use crate::spring::SpringModel;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which raceway controls the ball spin (where the gyroscopic moment is reacted by friction).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RacewayControl {
    /// Outer-raceway control for every ball (λ_o = 2): the usual assumption, and notes §3.2's.
    #[default]
    Outer,
    /// Inner-raceway control for every ball (λ_i = 2).
    Inner,
    /// Jones' criterion per ball.
    Jones,
}

/// Options of the Jones–Harris model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JonesHarrisOptions {
    /// Raceway control.
    pub control: RacewayControl,
    /// Include the centrifugal force.
    pub centrifugal: bool,
    /// Include the gyroscopic moment.
    pub gyroscopic: bool,
}

impl Default for JonesHarrisOptions {
    fn default() -> Self {
        JonesHarrisOptions { control: RacewayControl::Outer, centrifugal: true, gyroscopic: true }
    }
}

/// How one ring DOF is set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RingDof {
    /// External load on the inner ring (N or N m); the displacement is solved for.
    Force(f64),
    /// Prescribed inner-ring displacement (m or rad); the reaction is solved for.
    Displacement(f64),
}

/// Operating condition of a bearing, raceway's DOF order (u_x, u_y, u_z, θ_y, θ_z).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Operating {
    /// Inner-ring (shaft) speed ω_i (rad/s), outer ring fixed.
    pub speed: f64,
    /// Each DOF: load or displacement.
    pub dofs: [RingDof; 5],
}

impl Operating {
    /// Pure axial load `fa` (N) on the inner ring at `speed` (rad/s), other loads zero.
    pub fn axial(fa: f64, speed: f64) -> Self {
        Operating {
            speed,
            dofs: [
                RingDof::Force(fa),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
                RingDof::Force(0.0),
            ],
        }
    }
}

/// State of one ball at equilibrium.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BallSolution {
    /// Azimuth ψ_j (rad), from +y towards +z.
    pub azimuth: f64,
    /// Axial position of the ball centre from the outer groove centre (m, bearing sense).
    pub x1: f64,
    /// Radial position of the ball centre from the outer groove centre (m).
    pub x2: f64,
    /// Inner contact deflection δ_i (m, negative: separated).
    pub deflection_inner: f64,
    /// Outer contact deflection δ_o (m).
    pub deflection_outer: f64,
    /// Inner contact load Q_i (N).
    pub load_inner: f64,
    /// Outer contact load Q_o (N).
    pub load_outer: f64,
    /// Inner contact angle α_i (rad).
    pub contact_angle_inner: f64,
    /// Outer contact angle α_o (rad).
    pub contact_angle_outer: f64,
    /// Orbital (cage) speed ω_m of the ball (rad/s).
    pub orbital_speed: f64,
    /// Ball spin speed ω_B about its own axis, relative to the cage (rad/s; Harris' sign,
    /// opposite to the shaft for a positive shaft speed).
    pub spin_speed: f64,
    /// Pitch angle β of the spin axis (rad).
    pub pitch_angle: f64,
    /// Spin vector ω_B e_b relative to the cage, raceway axes (rad/s).
    pub spin_vector: [f64; 3],
    /// Whether the outer raceway controls this ball.
    pub outer_control: bool,
    /// Centrifugal force (N).
    pub centrifugal_force: f64,
    /// Gyroscopic moment M_g (N m, Harris' sign).
    pub gyroscopic_moment: f64,
    /// Hertz semi-axes (a, b) of the inner contact (m).
    pub semi_axes_inner: (f64, f64),
    /// Hertz semi-axes (a, b) of the outer contact (m).
    pub semi_axes_outer: (f64, f64),
    /// Peak pressure of the inner contact (Pa).
    pub peak_pressure_inner: f64,
    /// Peak pressure of the outer contact (Pa).
    pub peak_pressure_outer: f64,
    /// Central EHL film thickness at the inner contact (m), Hamrock–Dowson isothermal, fully
    /// flooded (notes §4.1, [`crate::ball_contacts::film`]), pure rolling; None when unloaded.
    pub film_central_inner: Option<f64>,
    /// Minimum EHL film thickness at the inner contact (m), same law; None when unloaded.
    pub film_minimum_inner: Option<f64>,
    /// Central EHL film thickness at the outer contact (m), same law; None when unloaded.
    pub film_central_outer: Option<f64>,
    /// Minimum EHL film thickness at the outer contact (m), same law; None when unloaded.
    pub film_minimum_outer: Option<f64>,
    /// Spin-to-roll ratio ω_s/ω_roll of the inner contact ([`crate::ball_contacts`]; 0 at rest).
    pub spin_to_roll_inner: f64,
    /// Spin-to-roll ratio ω_s/ω_roll of the outer contact (0 under outer control).
    pub spin_to_roll_outer: f64,
}

/// A bearing's quasi-static equilibrium.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QuasiStaticSolution {
    /// Inner-ring displacement (u_x, u_y, u_z, θ_y, θ_z) (m, rad).
    pub ring_displacement: [f64; 5],
    /// Load of the balls on the inner ring (N, N m); minus the external load at equilibrium.
    pub reaction: [f64; 5],
    /// Tangent stiffness −∂(reaction)/∂q with the balls re-equilibrated (SI).
    pub stiffness: [[f64; 5]; 5],
    /// Shaft speed (rad/s).
    pub shaft_speed: f64,
    /// Cage speed: mean orbital speed of the balls (rad/s).
    pub cage_speed: f64,
    /// Balls in azimuth order.
    pub balls: Vec<BallSolution>,
}

/// Failure of the quasi-static solution.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum QuasiStaticError {
    /// Newton did not converge, even with continuation.
    #[error("the quasi-static equilibrium did not converge: {0}")]
    NoConvergence(String),
    /// The problem handed to a solver is outside what it models.
    #[error("{0}")]
    Invalid(String),
}

/// A bearing prepared for Jones–Harris solutions.
#[derive(Clone, Debug)]
pub struct JonesHarris {
    /// Geometry.
    pub geometry: BearingGeometry,
    /// Axial sense s = ±1 (see [`crate::spring`]).
    pub sense: f64,
    /// Options.
    pub options: JonesHarrisOptions,
    spring: SpringModel,
}

#[derive(Clone, Copy, Debug, Default)]
struct BallEval {
    r: [f64; 2],
    qi: f64,
    qo: f64,
    di: f64,
    do_: f64,
    ci: f64,
    si: f64,
    co: f64,
    so: f64,
    wm: f64,
    wb: f64,
    beta: f64,
    fc: f64,
    mg: f64,
}

/// Solve the n×n system a x = b in place (Gaussian elimination, partial pivoting); false if
/// singular.
#[allow(clippy::needless_range_loop)]
fn solve_small(a: &mut [[f64; 5]; 5], b: &mut [f64; 5], n: usize) -> bool {
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs())).unwrap_or(k);
        if a[p][k] == 0.0 || !a[p][k].is_finite() {
            return false;
        }
        a.swap(k, p);
        b.swap(k, p);
        for i in k + 1..n {
            let f = a[i][k] / a[k][k];
            for j in k..n {
                a[i][j] -= f * a[k][j];
            }
            b[i] -= f * b[k];
        }
    }
    for k in (0..n).rev() {
        let mut s = b[k];
        for j in k + 1..n {
            s -= a[k][j] * b[j];
        }
        b[k] = s / a[k][k];
    }
    b.iter().take(n).all(|v| v.is_finite())
}

impl JonesHarris {
    /// Axial preload by displacement (m): the inner ring's mounting shift in its thrust direction
    /// at zero ring displacement, as [`SpringModel::preload_shift`] (default 0).
    pub fn with_preload_shift(mut self, shift: f64) -> Self {
        self.spring.preload_shift = shift;
        self
    }

    /// Prepare a bearing; `sense` ±1 as in [`crate::spring`].
    pub fn new(geometry: BearingGeometry, sense: f64, options: JonesHarrisOptions) -> Self {
        let spring = SpringModel::new(&geometry, sense);
        JonesHarris { geometry, sense: sense.signum(), options, spring }
    }

    fn shifts(&self, q: &[f64; 5], psi: f64) -> (f64, f64) {
        let (s, c) = psi.sin_cos();
        let g = &self.geometry;
        let a0 = self.spring.a0_loaded;
        let da =
            self.sense * (q[0] + g.inner_groove_radius * (q[3] * s - q[4] * c)) + self.spring.preload_shift;
        let dr = q[1] * c + q[2] * s;
        (a0 * g.free_contact_angle.sin() + da, a0 * g.free_contact_angle.cos() + dr)
    }

    fn eval_ball(&self, x: [f64; 2], a1: f64, a2: f64, w: f64, outer: bool) -> BallEval {
        let g = &self.geometry;
        let d = g.ball_diameter;
        let (ex1, ex2) = (a1 - x[0], a2 - x[1]);
        let ui = ex1.hypot(ex2);
        let uo = x[0].hypot(x[1]);
        let di = ui - (g.inner_conformity - 0.5) * d;
        let do_ = uo - (g.outer_conformity - 0.5) * d;
        let (ci, si, co, so) = (ex2 / ui, ex1 / ui, x[1] / uo, x[0] / uo);
        let load = |k: f64, delta: f64| if delta > 0.0 { k * delta * delta.sqrt() } else { 0.0 };
        let qi = load(g.contact_stiffness(true, ci), di);
        let qo = load(g.contact_stiffness(false, co), do_);
        let gp = d / g.pitch_diameter;
        let beta = if outer { so.atan2(co + gp) } else { si.atan2(ci - gp) };
        let (ai, ao) = (si.atan2(ci), so.atan2(co));
        let ratio =
            (1.0 - gp * ci) / ((1.0 - gp * ci) + (1.0 + gp * co) * (beta - ai).cos() / (beta - ao).cos());
        let wm = w * ratio;
        let wb = -wm * (1.0 + gp * co) / (gp * (beta - ao).cos());
        let fc = if self.options.centrifugal { 0.5 * g.ball_mass * g.pitch_diameter * wm * wm } else { 0.0 };
        let mg = if self.options.gyroscopic { g.ball_inertia * wb * wm * beta.sin() } else { 0.0 };
        let (li, lo) = if outer { (0.0, 2.0) } else { (2.0, 0.0) };
        let r = [
            qi * si - qo * so - mg / d * (li * ci - lo * co),
            qi * ci - qo * co + mg / d * (li * si - lo * so) + fc,
        ];
        BallEval { r, qi, qo, di, do_, ci, si, co, so, wm, wb, beta, fc, mg }
    }

    /// Static placement of a ball: on the line of groove centres, overlap shared equally.
    fn initial_ball(&self, a1: f64, a2: f64) -> [f64; 2] {
        let g = &self.geometry;
        let a = a1.hypot(a2);
        let ro = (g.outer_conformity - 0.5) * g.ball_diameter + 0.5 * (a - g.centre_distance);
        [a1 / a * ro, a2 / a * ro]
    }

    /// Solve one ball's equilibrium for (X1, X2) from `x`; returns the evaluation.
    fn solve_ball(&self, x: &mut [f64; 2], a1: f64, a2: f64, w: f64, outer: bool) -> Option<BallEval> {
        let g = &self.geometry;
        let inertia = w != 0.0 && (self.options.centrifugal || self.options.gyroscopic);
        if !inertia && a1.hypot(a2) - g.centre_distance <= 0.0 {
            *x = self.initial_ball(a1, a2);
            return Some(self.eval_ball(*x, a1, a2, w, outer));
        }
        let scale_x = (g.outer_conformity - 0.5) * g.ball_diameter;
        let h = 1e-10 * scale_x;
        let mut e = self.eval_ball(*x, a1, a2, w, outer);
        if e.qi == 0.0 && e.fc > 0.0 {
            // A ball the inner race does not touch (its ring displaced away from it) rides on the
            // outer race alone: Q_o sin α_o = G cos α_o and Q_o cos α_o + G sin α_o = F_c with
            // G = λ_o M_g/D, i.e. sin α_o = G/F_c and Q_o = F_c cos α_o. Newton from elsewhere
            // crawls along the groove (the tangential stiffness Q_o/r is tiny), so place it
            // there directly, iterating for the kinematics, which depend on α_o.
            let lo = if outer { 2.0 } else { 0.0 };
            for _ in 0..20 {
                let so = (lo * e.mg / g.ball_diameter / e.fc).clamp(-0.9, 0.9);
                let co = (1.0 - so * so).sqrt();
                let qo = e.fc * co;
                let ro = scale_x + (qo / g.contact_stiffness(false, co)).powf(2.0 / 3.0);
                let xn = [ro * so, ro * co];
                let moved = (xn[0] - x[0]).abs().max((xn[1] - x[1]).abs());
                *x = xn;
                e = self.eval_ball(*x, a1, a2, w, outer);
                if e.qi > 0.0 || e.fc <= 0.0 || moved < 1e-15 * scale_x {
                    break;
                }
            }
        }
        for _ in 0..60 {
            let norm = e.r[0].abs().max(e.r[1].abs());
            let scale = 1e-3 + e.qi + e.qo + e.fc;
            if norm < 1e-11 * scale {
                return Some(e);
            }
            let e1 = self.eval_ball([x[0] + h, x[1]], a1, a2, w, outer);
            let e2 = self.eval_ball([x[0], x[1] + h], a1, a2, w, outer);
            let j = [
                [(e1.r[0] - e.r[0]) / h, (e2.r[0] - e.r[0]) / h],
                [(e1.r[1] - e.r[1]) / h, (e2.r[1] - e.r[1]) / h],
            ];
            let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
            if det == 0.0 || !det.is_finite() {
                return None;
            }
            let mut dx =
                [(-e.r[0] * j[1][1] + e.r[1] * j[0][1]) / det, (-e.r[1] * j[0][0] + e.r[0] * j[1][0]) / det];
            let big = dx[0].abs().max(dx[1].abs());
            if big > 0.05 * scale_x {
                let f = 0.05 * scale_x / big;
                dx = [dx[0] * f, dx[1] * f];
            }
            let mut t = 1.0;
            let mut accepted = false;
            for _ in 0..30 {
                let xn = [x[0] + t * dx[0], x[1] + t * dx[1]];
                let en = self.eval_ball(xn, a1, a2, w, outer);
                if en.r[0].abs().max(en.r[1].abs()) < norm || t < 1e-6 {
                    *x = xn;
                    e = en;
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !(accepted && x[0].is_finite() && x[1].is_finite()) {
                return None;
            }
            if t * big < 1e-17 {
                return Some(e);
            }
        }
        let norm = e.r[0].abs().max(e.r[1].abs());
        (norm < 1e-8 * (1.0 + e.qi + e.qo + e.fc)).then_some(e)
    }

    /// Load of the balls on the inner ring (N, N m) at a prescribed ring displacement `q` and
    /// speed, every ball in its own Jones–Harris equilibrium — the fast path of a quasi-static
    /// bearing element (no ring Newton, no stiffness). `warm` holds the balls' (X1, X2) between
    /// calls (empty: start from the static placement); raceway control is outer unless the
    /// options say inner (Jones' criterion is not applied here). None if a ball's equilibrium
    /// fails even from a fresh start.
    pub fn ring_reaction(&self, q: &[f64; 5], speed: f64, warm: &mut Vec<[f64; 2]>) -> Option<[f64; 5]> {
        let z = self.geometry.ball_count;
        let fresh = |xs: &mut Vec<[f64; 2]>| {
            xs.clear();
            xs.extend((0..z).map(|j| {
                let (a1, a2) = self.shifts(q, self.spring.azimuth(j, 0.0));
                self.initial_ball(a1, a2)
            }));
        };
        if warm.len() != z {
            fresh(warm);
        }
        let outer = vec![self.options.control != RacewayControl::Inner; z];
        if let Some((f, _)) = self.reaction(q, speed, warm, &outer) {
            return Some(f);
        }
        fresh(warm);
        self.reaction(q, speed, warm, &outer).map(|(f, _)| f)
    }

    /// Ball reactions on the inner ring (generalised, 5 entries) at ring displacement q, with
    /// the balls' (X1, X2) updated in place.
    fn reaction(
        &self,
        q: &[f64; 5],
        w: f64,
        xs: &mut [[f64; 2]],
        outer: &[bool],
    ) -> Option<([f64; 5], Vec<BallEval>)> {
        let g = &self.geometry;
        let z = g.ball_count;
        let mut f = [0.0; 5];
        let mut evals = Vec::with_capacity(z);
        let rr = g.inner_groove_radius;
        for j in 0..z {
            let psi = self.spring.azimuth(j, 0.0);
            let (a1, a2) = self.shifts(q, psi);
            let e = self.solve_ball(&mut xs[j], a1, a2, w, outer[j])?;
            let li = if outer[j] { 0.0 } else { 2.0 };
            let d = g.ball_diameter;
            let pa = e.qi * e.si - li * e.mg / d * e.ci;
            let pr = e.qi * e.ci + li * e.mg / d * e.si;
            let (s, c) = psi.sin_cos();
            let ga = [self.sense, 0.0, 0.0, self.sense * rr * s, -self.sense * rr * c];
            let gr = [0.0, c, s, 0.0, 0.0];
            let extra = li * g.inner_conformity * e.mg / rr;
            for i in 0..5 {
                f[i] -= pa * ga[i] + pr * gr[i] + if i >= 3 { extra * ga[i] } else { 0.0 };
            }
            evals.push(e);
        }
        Some((f, evals))
    }

    fn residual(&self, op: &Operating, f: &[f64; 5]) -> [f64; 5] {
        let mut r = [0.0; 5];
        for i in 0..5 {
            if let RingDof::Force(v) = op.dofs[i] {
                r[i] = v + f[i];
            }
        }
        r
    }

    fn norm(&self, r: &[f64; 5]) -> f64 {
        let rr = self.geometry.inner_groove_radius;
        r.iter().enumerate().map(|(i, v)| if i >= 3 { v.abs() / rr } else { v.abs() }).fold(0.0, f64::max)
    }

    fn steps(&self) -> [f64; 5] {
        let h = 1e-9;
        let t = h / self.geometry.inner_groove_radius;
        [h, h, h, t, t]
    }

    fn free(op: &Operating) -> ([usize; 5], usize) {
        let mut idx = [0; 5];
        let mut n = 0;
        for i in 0..5 {
            if matches!(op.dofs[i], RingDof::Force(_)) {
                idx[n] = i;
                n += 1;
            }
        }
        (idx, n)
    }

    fn apply_displacements(op: &Operating, q: &mut [f64; 5]) {
        for (qi, d) in q.iter_mut().zip(&op.dofs) {
            if let RingDof::Displacement(v) = d {
                *qi = *v;
            }
        }
    }

    /// Static equilibrium of the 5-DOF spring (notes §3.1) by Newton with the analytic
    /// stiffness: the starting point of the Jones–Harris iteration.
    pub fn spring_equilibrium(&self, op: &Operating) -> Option<[f64; 5]> {
        let g = &self.geometry;
        let mut q = [0.0; 5];
        let fa = match op.dofs[0] {
            RingDof::Force(v) => v * self.sense,
            RingDof::Displacement(_) => 0.0,
        };
        if let Some(dg) = g.deep_groove {
            // a deep groove: centred without thrust, else past the axial play in the thrust's way
            let sa0 = dg.free_contact_angle.sin().max(0.05);
            let qball = fa.abs() / (g.ball_count as f64 * sa0);
            let reach = 0.5 * dg.axial_play + (qball / self.spring.k_n).powf(2.0 / 3.0) / sa0;
            q[0] = if fa == 0.0 { 0.0 } else { self.sense * fa.signum() * reach }
                - self.sense * self.spring.preload_shift;
            // and radially past the clearance towards a radial load (Q_max ≈ 5 F_r/Z)
            let f = |i: usize| if let RingDof::Force(v) = op.dofs[i] { v } else { 0.0 };
            let fr = f(1).hypot(f(2));
            if fr > 0.0 {
                let qmax = 5.0 * fr / g.ball_count as f64;
                let reach = 0.5 * dg.radial_clearance + (qmax / self.spring.k_n).powf(2.0 / 3.0);
                q[1] = reach * f(1) / fr;
                q[2] = reach * f(2) / fr;
            }
        } else {
            let sa0 = g.free_contact_angle.sin().max(0.05);
            let qball = (fa.max(0.0) / (g.ball_count as f64 * sa0)).max(1e-3);
            q[0] = self.sense
                * ((qball / self.spring.k_n).powf(2.0 / 3.0) / sa0 + g.race_clearance.0 + g.race_clearance.1
                    - self.spring.preload_shift);
        }
        Self::apply_displacements(op, &mut q);
        let (idx, n) = Self::free(op);
        let scale = 1.0
            + op.dofs
                .iter()
                .map(|d| if let RingDof::Force(v) = d { v.abs() } else { 0.0 })
                .fold(0.0, f64::max);
        for _ in 0..100 {
            let sr = self.spring.evaluate(&q, 0.0);
            let r = self.residual(op, &sr.force);
            let norm = self.norm(&r);
            if norm < 1e-10 * scale || n == 0 {
                return Some(q);
            }
            let mut a = [[0.0; 5]; 5];
            let mut b = [0.0; 5];
            for (ii, &i) in idx[..n].iter().enumerate() {
                b[ii] = r[i];
                for (jj, &j) in idx[..n].iter().enumerate() {
                    a[ii][jj] = sr.stiffness[i][j];
                }
            }
            if !solve_small(&mut a, &mut b, n) {
                // no ball loaded: push along the bearing's thrust direction
                q[0] += self.sense * 1e-6;
                continue;
            }
            let mut t = 1.0;
            let step_max = 0.2 * g.centre_distance;
            let big = b[..n].iter().map(|v| v.abs()).fold(0.0, f64::max);
            if big > step_max {
                t = step_max / big;
            }
            let mut accepted = false;
            for _ in 0..40 {
                let mut qn = q;
                for (ii, &i) in idx[..n].iter().enumerate() {
                    qn[i] += t * b[ii];
                }
                let rn = self.residual(op, &self.spring.evaluate(&qn, 0.0).force);
                if self.norm(&rn) < norm {
                    q = qn;
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !accepted {
                return None;
            }
        }
        None
    }

    /// Newton on the ring DOFs at `op` from `q`, `xs`, with raceway modes `outer`.
    fn newton(&self, op: &Operating, q: &mut [f64; 5], xs: &mut [[f64; 2]], outer: &[bool]) -> bool {
        Self::apply_displacements(op, q);
        let (idx, n) = Self::free(op);
        let h = self.steps();
        let scale = 1.0
            + op.dofs
                .iter()
                .map(|d| if let RingDof::Force(v) = d { v.abs() } else { 0.0 })
                .fold(0.0, f64::max);
        let Some((mut f, _)) = self.reaction(q, op.speed, xs, outer) else { return false };
        for _ in 0..60 {
            let r = self.residual(op, &f);
            let norm = self.norm(&r);
            if n == 0 || norm < 1e-10 * scale {
                return true;
            }
            let mut a = [[0.0; 5]; 5];
            let mut b = [0.0; 5];
            for (jj, &j) in idx[..n].iter().enumerate() {
                let mut qp = *q;
                qp[j] += h[j];
                let mut xp = xs.to_vec();
                let Some((fp, _)) = self.reaction(&qp, op.speed, &mut xp, outer) else { return false };
                for (ii, &i) in idx[..n].iter().enumerate() {
                    a[ii][jj] = -(fp[i] - f[i]) / h[j];
                }
            }
            for (ii, &i) in idx[..n].iter().enumerate() {
                b[ii] = r[i];
            }
            if !solve_small(&mut a, &mut b, n) {
                return false;
            }
            let step_max = 0.2 * self.geometry.centre_distance;
            let big = b[..n].iter().map(|v| v.abs()).fold(0.0, f64::max);
            let mut t = if big > step_max { step_max / big } else { 1.0 };
            let mut accepted = false;
            for _ in 0..30 {
                let mut qn = *q;
                for (ii, &i) in idx[..n].iter().enumerate() {
                    qn[i] += t * b[ii];
                }
                let mut xn = xs.to_vec();
                if let Some((fnew, _)) = self.reaction(&qn, op.speed, &mut xn, outer)
                    && self.norm(&self.residual(op, &fnew)) < norm
                {
                    *q = qn;
                    xs.copy_from_slice(&xn);
                    f = fnew;
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !accepted {
                // converged to round-off if the step is negligible
                return t * big < 1e-16 && norm < 1e-6 * scale;
            }
        }
        false
    }

    fn blend(a: &Operating, b: &Operating, t: f64) -> Operating {
        let mut o = *b;
        o.speed = a.speed + t * (b.speed - a.speed);
        for i in 0..5 {
            o.dofs[i] = match (a.dofs[i], b.dofs[i]) {
                (RingDof::Force(x), RingDof::Force(y)) => RingDof::Force(x + t * (y - x)),
                (RingDof::Displacement(x), RingDof::Displacement(y)) => {
                    RingDof::Displacement(x + t * (y - x))
                }
                (_, d) => d,
            };
        }
        o
    }

    /// Continuation from a solved `from` to `to` with adaptive steps.
    fn march(
        &self,
        from: &Operating,
        to: &Operating,
        q: &mut [f64; 5],
        xs: &mut [[f64; 2]],
        outer: &[bool],
    ) -> bool {
        let (mut t, mut dt) = (0.0f64, 0.25f64);
        while t < 1.0 {
            let tn = (t + dt).min(1.0);
            let (mut qn, mut xn) = (*q, xs.to_vec());
            if self.newton(&Self::blend(from, to, tn), &mut qn, &mut xn, outer) {
                *q = qn;
                xs.copy_from_slice(&xn);
                t = tn;
                dt = (dt * 1.5).min(0.5);
            } else {
                dt *= 0.5;
                if dt < 1e-4 {
                    return false;
                }
            }
        }
        true
    }

    /// Equilibrium at `op` (any combination of loads and prescribed displacements, at speed).
    pub fn solve(&self, op: &Operating) -> Result<QuasiStaticSolution, QuasiStaticError> {
        let z = self.geometry.ball_count;
        let stat = Operating { speed: 0.0, ..*op };
        let mut q = self.spring_equilibrium(&stat).ok_or_else(|| {
            QuasiStaticError::NoConvergence(
                "no static equilibrium of the 5-DOF spring with loaded balls: the bearing needs an axial load (or axial displacement) in its thrust direction, and a load within its reach".into(),
            )
        })?;
        let mut xs: Vec<[f64; 2]> = (0..z)
            .map(|j| {
                let (a1, a2) = self.shifts(&q, self.spring.azimuth(j, 0.0));
                self.initial_ball(a1, a2)
            })
            .collect();
        let mut outer = vec![self.options.control != RacewayControl::Inner; z];
        if !self.newton(&stat, &mut q, &mut xs, &outer) {
            // continuation in load from a tenth of it, started from that load's spring solution
            let start = Self::blend(&Operating { speed: 0.0, dofs: [RingDof::Force(0.0); 5] }, &stat, 0.1);
            let ok = self.spring_equilibrium(&start).is_some_and(|q0| {
                q = q0;
                for (j, x) in xs.iter_mut().enumerate() {
                    let (a1, a2) = self.shifts(&q, self.spring.azimuth(j, 0.0));
                    *x = self.initial_ball(a1, a2);
                }
                self.newton(&start, &mut q, &mut xs, &outer)
                    && self.march(&start, &stat, &mut q, &mut xs, &outer)
            });
            if !ok {
                return Err(QuasiStaticError::NoConvergence(
                    "static Jones–Harris solution, even with continuation in load".into(),
                ));
            }
        }
        for _pass in 0..6 {
            let (mut qn, mut xn) = (q, xs.clone());
            let ok = self.newton(op, &mut qn, &mut xn, &outer) || {
                (qn, xn) = (q, xs.clone());
                self.march(&stat, op, &mut qn, &mut xn, &outer)
            };
            if !ok {
                return Err(QuasiStaticError::NoConvergence(format!(
                    "Newton with continuation in speed failed at {:.0} rpm",
                    op.speed * 30.0 / PI
                )));
            }
            let sol = self.finish(op, &qn, &mut xn, &outer)?;
            if self.options.control != RacewayControl::Jones {
                return Ok(sol);
            }
            let wanted: Vec<bool> = sol.balls.iter().map(|b| self.jones_outer(b)).collect();
            if wanted == outer {
                return Ok(sol);
            }
            outer = wanted;
            (q, xs) = (qn, xn);
        }
        Err(QuasiStaticError::NoConvergence("Jones' control criterion kept switching".into()))
    }

    /// Jones' criterion: outer control if Q_o a_o 𝓔_o cos(α_i − α_o) > Q_i a_i 𝓔_i.
    fn jones_outer(&self, b: &BallSolution) -> bool {
        let g = &self.geometry;
        let (Ok(ci), Ok(co)) =
            (g.contact(true, b.contact_angle_inner.cos()), g.contact(false, b.contact_angle_outer.cos()))
        else {
            return true;
        };
        b.load_outer
            * b.semi_axes_outer.0
            * co.second_kind
            * (b.contact_angle_inner - b.contact_angle_outer).cos()
            > b.load_inner * b.semi_axes_inner.0 * ci.second_kind
    }

    fn finish(
        &self,
        op: &Operating,
        q: &[f64; 5],
        xs: &mut [[f64; 2]],
        outer: &[bool],
    ) -> Result<QuasiStaticSolution, QuasiStaticError> {
        let fail = || QuasiStaticError::NoConvergence("ball equilibrium at the solution".into());
        let (f, evals) = self.reaction(q, op.speed, xs, outer).ok_or_else(fail)?;
        let h = self.steps();
        let mut k = [[0.0; 5]; 5];
        for j in 0..5 {
            let (mut qp, mut qm) = (*q, *q);
            qp[j] += h[j];
            qm[j] -= h[j];
            let (fp, _) = self.reaction(&qp, op.speed, &mut xs.to_vec(), outer).ok_or_else(fail)?;
            let (fm, _) = self.reaction(&qm, op.speed, &mut xs.to_vec(), outer).ok_or_else(fail)?;
            for i in 0..5 {
                k[i][j] = -(fp[i] - fm[i]) / (2.0 * h[j]);
            }
        }
        let g = &self.geometry;
        let balls: Vec<BallSolution> = evals
            .iter()
            .enumerate()
            .map(|(j, e)| {
                let psi = self.spring.azimuth(j, 0.0);
                let (ai, ao) = (e.si.atan2(e.ci), e.so.atan2(e.co));
                let hi = g.contact(true, e.ci).ok();
                let ho = g.contact(false, e.co).ok();
                let (s, c) = psi.sin_cos();
                let (sb, cb) = e.beta.sin_cos();
                // e_b = cos β (axial) − sin β r̂, mirrored bearings flip the radial part
                let spin = [e.wb * cb, -self.sense * e.wb * sb * c, -self.sense * e.wb * sb * s];
                let [ki, ko] = ball_contacts(g, op.speed, e.wm, e.wb, e.beta, ai, ao);
                let semi_axes_inner = hi.map_or((0.0, 0.0), |h| h.semi_axes(e.qi));
                let semi_axes_outer = ho.map_or((0.0, 0.0), |h| h.semi_axes(e.qo));
                let fi = film(g, ki.rx, semi_axes_inner, e.qi, ki.entrainment);
                let fo = film(g, ko.rx, semi_axes_outer, e.qo, ko.entrainment);
                BallSolution {
                    azimuth: psi,
                    x1: xs[j][0],
                    x2: xs[j][1],
                    deflection_inner: e.di,
                    deflection_outer: e.do_,
                    load_inner: e.qi,
                    load_outer: e.qo,
                    contact_angle_inner: ai,
                    contact_angle_outer: ao,
                    orbital_speed: e.wm,
                    spin_speed: e.wb,
                    pitch_angle: e.beta,
                    spin_vector: spin,
                    outer_control: outer[j],
                    centrifugal_force: e.fc,
                    gyroscopic_moment: e.mg,
                    semi_axes_inner,
                    semi_axes_outer,
                    peak_pressure_inner: hi.map_or(0.0, |h| h.peak_pressure(e.qi)),
                    peak_pressure_outer: ho.map_or(0.0, |h| h.peak_pressure(e.qo)),
                    film_central_inner: fi.map(|f| f.central),
                    film_minimum_inner: fi.map(|f| f.minimum),
                    film_central_outer: fo.map(|f| f.central),
                    film_minimum_outer: fo.map(|f| f.minimum),
                    spin_to_roll_inner: ki.spin_to_roll(),
                    spin_to_roll_outer: ko.spin_to_roll(),
                }
            })
            .collect();
        let cage_speed = balls.iter().map(|b| b.orbital_speed).sum::<f64>() / balls.len() as f64;
        Ok(QuasiStaticSolution {
            ring_displacement: *q,
            reaction: f,
            stiffness: k,
            shaft_speed: op.speed,
            cage_speed,
            balls,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::table2;

    const RPM: f64 = PI / 30.0;

    fn left(options: JonesHarrisOptions) -> JonesHarris {
        JonesHarris::new(table2(12, 65.004), 1.0, options)
    }

    /// physics-notes §3.2 table (jones_axial.py): Table-2 left bearing, pure axial load,
    /// 250/590/1180 N at 0/5400/10000 rpm, outer control, centrifugal and gyroscopic terms. Tolerances of issue 4: 1 % on loads, 0.05° on
    /// angles; δ_a within 1 % or 0.02 µm.
    #[test]
    fn jones_harris_table_of_the_notes() {
        #[rustfmt::skip]
        let rows = [
            // F_a, rpm, α_i, α_o, Q_i, Q_o, δ_a (µm)
            (250.0, 0.0, 16.205, 16.205, 74.65, 74.65, 13.470),
            (250.0, 5400.0, 18.495, 14.434, 65.67, 78.42, 11.830),
            (250.0, 10000.0, 22.497, 10.149, 54.45, 99.65, 0.918),
            // the two 590 N rows below are jones_axial.py's output, not tabulated in the notes
            (590.0, 0.0, 17.011, 17.011, 168.06, 168.06, 22.568),
            (590.0, 5400.0, 18.089, 16.209, 158.35, 171.03, 22.017),
            (590.0, 10000.0, 20.545, 14.097, 140.10, 183.97, 18.798),
            (1180.0, 0.0, 17.977, 17.977, 318.61, 318.61, 33.577),
            (1180.0, 5400.0, 18.574, 17.533, 308.71, 321.35, 33.274),
            (1180.0, 10000.0, 20.005, 16.391, 287.43, 330.87, 32.008),
        ];
        let jh = left(JonesHarrisOptions::default());
        for (fa, rpm, ai, ao, qi, qo, da) in rows {
            let s = jh.solve(&Operating::axial(fa, rpm * RPM)).unwrap();
            check_row(&s, fa, rpm, ai, ao, qi, qo, da);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn check_row(s: &QuasiStaticSolution, fa: f64, rpm: f64, ai: f64, ao: f64, qi: f64, qo: f64, da: f64) {
        for b in &s.balls {
            let what = format!("{fa} N {rpm} rpm: {b:?}");
            assert!((b.contact_angle_inner.to_degrees() - ai).abs() < 0.05, "α_i {what}");
            assert!((b.contact_angle_outer.to_degrees() - ao).abs() < 0.05, "α_o {what}");
            assert!((b.load_inner / qi - 1.0).abs() < 0.01, "Q_i {what}");
            assert!((b.load_outer / qo - 1.0).abs() < 0.01, "Q_o {what}");
        }
        let d = s.ring_displacement[0] * 1e6;
        assert!((d - da).abs() < (0.01 * da).max(0.02), "δ_a {d} vs {da} at {fa} N {rpm} rpm");
        assert!((s.reaction[0] + fa).abs() < 1e-6 * fa, "axial balance {:?}", s.reaction);
    }

    /// notes §3.2, centrifugal force only at 10000 rpm (same tolerances); the axial tangent
    /// stiffness k_a of `axial_stiff.py` (left bearing, 250 N: 1.30e7, 1180 N: 6.0e7 N/m, two
    /// significant figures, so 1 %) is the (0, 0) entry of the nested 5×5 stiffness.
    #[test]
    fn centrifugal_only_rows() {
        let jh = left(JonesHarrisOptions { gyroscopic: false, ..Default::default() });
        for (fa, ai, ao, qi, qo, da) in
            [(250.0, 21.310, 11.769, 57.33, 102.14, 6.493), (1180.0, 19.472, 16.889, 294.99, 338.47, 32.980)]
        {
            let s = jh.solve(&Operating::axial(fa, 10000.0 * RPM)).unwrap();
            check_row(&s, fa, 10000.0, ai, ao, qi, qo, da);
            let ka = if fa < 500.0 { 1.30e7 } else { 6.0e7 };
            assert!((s.stiffness[0][0] / ka - 1.0).abs() < 0.01, "k_a {:e} vs {ka:e}", s.stiffness[0][0]);
        }
    }

    /// notes §3.1 static check, pure axial: Z Q sin α = F_a and δ = A0 (cos α0/cos α − 1); at
    /// 1180 N α = 17.977°, Q = 318.61 N, δ_a = 33.58 µm. The kinematics reduce to
    /// ω_m = ω_i (1 − γ)/2 and |ω_B| cos(β − α) = ω_i (d_m/2D)(1 − γ²) when α_i = α_o (§3.2), checked with
    /// the inertia terms off at 5400 rpm (1e-9 relative).
    #[test]
    fn static_axial_check_and_kinematics() {
        let jh = left(JonesHarrisOptions { centrifugal: false, gyroscopic: false, ..Default::default() });
        let s = jh.solve(&Operating::axial(1180.0, 5400.0 * RPM)).unwrap();
        let g = &jh.geometry;
        for b in &s.balls {
            let a = b.contact_angle_inner;
            assert!((12.0 * b.load_inner * a.sin() - 1180.0).abs() < 1e-6);
            let delta = b.deflection_inner + b.deflection_outer;
            let expect = g.centre_distance * (g.free_contact_angle.cos() / a.cos() - 1.0);
            assert!((delta - expect).abs() < 1e-12, "{delta} {expect}");
            assert!((a.to_degrees() - 17.977).abs() < 0.002 && (b.load_inner - 318.61).abs() < 0.02);
            let gamma = g.gamma(a);
            let wi = 5400.0 * RPM;
            assert!((b.orbital_speed / (0.5 * wi * (1.0 - gamma)) - 1.0).abs() < 1e-9);
            let wb = wi * g.pitch_diameter / (2.0 * g.ball_diameter) * (1.0 - gamma * gamma);
            // the reduced form holds for the component of ω_B normal to the contact line (β = α
            // in the notes); outer control tilts the axis to β ≠ α, hence the cos(β − α)
            let rolling = b.spin_speed.abs() * (b.pitch_angle - a).cos();
            assert!((rolling / wb - 1.0).abs() < 1e-9, "{} {wb}", b.spin_speed);
        }
        assert!((s.ring_displacement[0] * 1e6 - 33.58).abs() < 0.01);
        assert!((s.cage_speed - s.balls[0].orbital_speed).abs() < 1e-9);
    }

    /// The outer-control closed forms of §3.2 (ω_m/ω_i = (1 − γ′cos α_i)/(1 + cos(α_i − α_o)))
    /// equal the general no-slip kinematics used here, at the 10000 rpm solution.
    #[test]
    fn outer_control_closed_form_cage_speed() {
        let jh = left(JonesHarrisOptions::default());
        let s = jh.solve(&Operating::axial(590.0, 10000.0 * RPM)).unwrap();
        let gp = jh.geometry.ball_diameter / jh.geometry.pitch_diameter;
        for b in &s.balls {
            let (ai, ao) = (b.contact_angle_inner, b.contact_angle_outer);
            let closed = 10000.0 * RPM * (1.0 - gp * ai.cos()) / (1.0 + (ai - ao).cos());
            assert!((b.orbital_speed / closed - 1.0).abs() < 1e-12);
        }
    }

    fn radial_axial(fa: f64, fr: f64, my: f64, rpm: f64) -> Operating {
        let mut op = Operating::axial(fa, rpm * RPM);
        op.dofs[1] = RingDof::Force(fr);
        op.dofs[3] = RingDof::Force(my);
        op
    }

    /// Combined axial, radial load and moment at speed: the ring balances the loads (1e-6
    /// relative), every ball satisfies its own equilibrium, and the most loaded ball sits where
    /// the radial load pushes the ring (ψ = 0 for +y).
    #[test]
    fn combined_load_at_speed_is_in_equilibrium() {
        let jh = left(JonesHarrisOptions::default());
        let op = radial_axial(1180.0, 800.0, 5.0, 5400.0);
        let s = jh.solve(&op).unwrap();
        assert!((s.reaction[0] + 1180.0).abs() < 1e-6 * 1180.0, "{:?}", s.reaction);
        assert!((s.reaction[1] + 800.0).abs() < 1e-6 * 1180.0, "{:?}", s.reaction);
        assert!(s.reaction[2].abs() < 1e-6 * 1180.0 && (s.reaction[3] + 5.0).abs() < 1e-6 * 1180.0);
        let top =
            s.balls.iter().enumerate().max_by(|a, b| a.1.load_inner.total_cmp(&b.1.load_inner)).unwrap().0;
        assert!(top == 0 || top == 11 || top == 1, "most loaded ball {top}");
        assert!(s.ring_displacement[1] > 0.0);
        for b in &s.balls {
            let (ai, ao) = (b.contact_angle_inner, b.contact_angle_outer);
            let d = jh.geometry.ball_diameter;
            let r1 =
                b.load_inner * ai.sin() - b.load_outer * ao.sin() + 2.0 * b.gyroscopic_moment / d * ao.cos();
            let r2 =
                b.load_inner * ai.cos() - b.load_outer * ao.cos() - 2.0 * b.gyroscopic_moment / d * ao.sin()
                    + b.centrifugal_force;
            assert!(r1.abs() < 1e-8 * b.load_outer && r2.abs() < 1e-8 * b.load_outer, "{r1} {r2}");
        }
    }

    /// Preload by displacement: prescribing the δ_a of the notes §3.2 static row (33.577 µm)
    /// gives back its 1180 N (0.1 %), and the nested 5×5 stiffness at zero speed agrees with
    /// the analytic spring stiffness of §3.1 (same geometry; the spring holds K_n at α0 while
    /// Jones–Harris evaluates K at the loaded angles: 1.5 % on the diagonal).
    #[test]
    fn preload_by_displacement_and_static_stiffness() {
        let jh = left(JonesHarrisOptions::default());
        let mut op = Operating::axial(0.0, 0.0);
        op.dofs[0] = RingDof::Displacement(33.577e-6);
        let s = jh.solve(&op).unwrap();
        assert!((-s.reaction[0] / 1180.0 - 1.0).abs() < 1e-3, "{:?}", s.reaction);
        assert_eq!(s.ring_displacement[0], 33.577e-6);
        let spring = crate::spring::SpringModel::new(&jh.geometry, 1.0).evaluate(&s.ring_displacement, 0.0);
        for i in 0..5 {
            let (a, b) = (s.stiffness[i][i], spring.stiffness[i][i]);
            assert!((a / b - 1.0).abs() < 0.015, "K[{i}][{i}] {a} vs spring {b}");
        }
        // radial–tilt coupling has the same sign and size
        assert!((s.stiffness[1][4] / spring.stiffness[1][4] - 1.0).abs() < 0.015);
    }

    /// Jones' criterion: the solution's control of every ball satisfies the criterion it was
    /// chosen by, and inner-raceway control gives the inner-control cage speed of §3.2,
    /// ω_m/ω_i = (cos(α_i − α_o) − γ′cos α_o)/(1 + cos(α_i − α_o)) (1e-12).
    #[test]
    fn jones_criterion_and_inner_control() {
        let jh = left(JonesHarrisOptions { control: RacewayControl::Jones, ..Default::default() });
        let s = jh.solve(&Operating::axial(590.0, 10000.0 * RPM)).unwrap();
        for b in &s.balls {
            assert_eq!(b.outer_control, jh.jones_outer(b));
        }
        let jh = left(JonesHarrisOptions { control: RacewayControl::Inner, ..Default::default() });
        let s = jh.solve(&Operating::axial(590.0, 10000.0 * RPM)).unwrap();
        let gp = jh.geometry.ball_diameter / jh.geometry.pitch_diameter;
        for b in &s.balls {
            assert!(!b.outer_control);
            let (ai, ao) = (b.contact_angle_inner, b.contact_angle_outer);
            let closed = 10000.0 * RPM * ((ai - ao).cos() - gp * ao.cos()) / (1.0 + (ai - ao).cos());
            assert!((b.orbital_speed / closed - 1.0).abs() < 1e-12, "{} {closed}", b.orbital_speed);
        }
        assert!((s.reaction[0] + 590.0).abs() < 1e-6 * 590.0);
    }

    /// An angular-contact bearing carries thrust one way only (contacts turned past 0° carry
    /// nothing): a pure radial load with the ring free axially is refused with a message asking
    /// for an axial load; with no load the ring stays at zero displacement, balls just touching.
    #[test]
    fn pure_radial_load_and_no_load() {
        let jh = left(JonesHarrisOptions::default());
        // A single angular-contact bearing under a pure radial load and free axially has no
        // equilibrium: its contacts induce thrust that only an axial reaction can take (past
        // the axial play the contact lines would turn through 0°, onto the relieved shoulder,
        // which carries nothing). It must say so, not slide to a deep-groove state.
        let err = jh.solve(&radial_axial(0.0, 500.0, 0.0, 0.0)).unwrap_err().to_string();
        assert!(err.contains("axial load"), "{err}");
        let s = jh.solve(&Operating::axial(0.0, 0.0)).unwrap();
        assert!(s.ring_displacement.iter().all(|q| q.abs() < 1e-12), "{:?}", s.ring_displacement);
        assert!(s.balls.iter().all(|b| b.load_inner < 1e-9 && b.load_outer < 1e-9));
    }

    /// A prescribed ring displacement that lifts the inner race off some balls, at speed (the
    /// initial state of a lightly preloaded bearing under a heavy radial load): those balls
    /// ride on the outer race alone, carrying their centrifugal force F_c = m d_m ω_m²/2 there
    /// (1e-9), the others share the load; at rest the lifted balls carry nothing.
    #[test]
    fn balls_lifted_off_the_inner_race_ride_on_the_outer() {
        let jh = left(JonesHarrisOptions::default());
        let mut dofs = [RingDof::Displacement(0.0); 5];
        dofs[0] = RingDof::Displacement(5e-6);
        dofs[2] = RingDof::Displacement(-60e-6);
        let w = 3000.0 * PI / 30.0;
        let s = jh.solve(&Operating { speed: w, dofs }).unwrap();
        let lifted: Vec<&BallSolution> = s.balls.iter().filter(|b| b.load_inner == 0.0).collect();
        assert!(!lifted.is_empty() && lifted.len() < s.balls.len(), "{} lifted", lifted.len());
        let g = &jh.geometry;
        for b in &lifted {
            let fc = 0.5 * g.ball_mass * g.pitch_diameter * b.orbital_speed * b.orbital_speed;
            assert!(fc > 0.0 && ((b.load_outer - fc) / fc).abs() < 1e-6, "{} vs {fc}", b.load_outer);
        }
        let at_rest = jh.solve(&Operating { speed: 0.0, dofs }).unwrap();
        assert!(at_rest.balls.iter().filter(|b| b.load_inner == 0.0).all(|b| b.load_outer == 0.0));
    }

    /// notes §4.1 test vector (ehl_pocket_line.py): the left bearing at 1180 N, 5400 rpm (the
    /// §3.2 solution) has a central film of 0.673 µm at the inner contact; 1 %.
    #[test]
    fn inner_film_matches_the_notes() {
        let jh = left(JonesHarrisOptions::default());
        let s = jh.solve(&Operating::axial(1180.0, 5400.0 * RPM)).unwrap();
        for b in &s.balls {
            let h = b.film_central_inner.unwrap();
            assert!((h / 0.673e-6 - 1.0).abs() < 0.01, "{h}");
        }
    }
}
