//! The quasi-static operating point of a roller bearing: each ring DOF a load or a prescribed
//! displacement ([`raceway_bearing::quasistatic::RingDof`], shared with the ball bearing), the
//! rest solved by Newton on the ring with the analytic tangent stiffness of [`crate::model`].
//!
//! Start: the Stribeck estimate along the radial load (δ = P_d/2 + (4.08 F_r/(Z K_n))^0.9) and,
//! for a thrust load on a flanged design, the flange approach under F_a/Z. A DOF no contact can
//! resist (the axial one of an NU or N bearing, a tilt with no loaded roller) is held where it is
//! when its load is zero (a tiny diagonal regularisation); an axial load on an NU or N bearing is
//! refused. Converged when every residual is below 1e-10 of the largest load in play + 1e-9 N.

use crate::model::{RollerEquilibrium, RollerModel};
use raceway_bearing::quasistatic::{Operating, RingDof};
use std::fmt;

/// The solved operating point.
#[derive(Clone, Debug, PartialEq)]
pub struct RollerSolution {
    /// Shaft (inner-ring) speed ω_i (rad/s).
    pub shaft_speed: f64,
    /// Cage speed ω_c = ω_i (1 − γ)/2 (rad/s).
    pub cage_speed: f64,
    /// Inner-ring displacement (u_x, u_y, u_z, θ_y, θ_z) (m, rad).
    pub ring_displacement: [f64; 5],
    /// Bearing load on the inner ring at the solution (N, N m).
    pub ring_force: [f64; 5],
    /// Tangent stiffness −∂F/∂q at the solution.
    pub stiffness: [[f64; 5]; 5],
    /// Centrifugal force of one roller (N).
    pub centrifugal_force: f64,
    /// Every roller's equilibrium, roller 0 on the +y axis.
    pub rollers: Vec<RollerEquilibrium>,
    /// Inner-contact slice loads of every roller (N).
    pub slice_loads_inner: Vec<Vec<f64>>,
}

/// Why a solve failed.
#[derive(Clone, Debug, PartialEq)]
pub struct SolveError(pub String);

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for SolveError {}

fn solve5(k: &[[f64; 5]; 5], r: &[f64; 5], free: &[bool; 5]) -> Option<[f64; 5]> {
    let scale = (0..5).map(|i| k[i][i].abs()).fold(0.0, f64::max).max(1.0);
    let mut m = nalgebra::SMatrix::<f64, 5, 5>::zeros();
    let mut v = nalgebra::SVector::<f64, 5>::zeros();
    for i in 0..5 {
        for j in 0..5 {
            m[(i, j)] = if free[i] && free[j] { k[i][j] } else { 0.0 };
        }
        // tilts are in rad, translations in m: the regularisation is relative to each diagonal
        m[(i, i)] += if free[i] { 1e-12 * scale.max(k[i][i].abs()) } else { 1.0 };
        v[i] = if free[i] { r[i] } else { 0.0 };
    }
    let x = m.lu().solve(&v)?;
    Some([x[0], x[1], x[2], x[3], x[4]])
}

impl RollerModel {
    /// Solve the operating point `op` (loads and/or displacements, speed).
    pub fn solve(&self, op: &Operating) -> Result<RollerSolution, SolveError> {
        let g = &self.geometry;
        let mut q = [0.0; 5];
        let mut load = [0.0; 5];
        let mut free = [false; 5];
        for (i, d) in op.dofs.iter().enumerate() {
            match *d {
                RingDof::Force(f) => {
                    load[i] = f;
                    free[i] = true;
                }
                RingDof::Displacement(x) => q[i] = x,
            }
        }
        if self.senses.is_empty() && free[0] {
            if load[0] != 0.0 {
                return Err(SolveError(format!(
                    "a {:?} bearing has no flange to carry thrust: the axial load must be 0 (another bearing locates the shaft)",
                    g.design
                )));
            }
            free[0] = false;
        }
        let w = op.speed;
        // start: Stribeck along the radial load, the flange approach under the thrust
        let fr = load[1].hypot(load[2]);
        if fr > 0.0 && free[1] && free[2] {
            let kn = g.contact_stiffness / 2f64.powf(10.0 / 9.0);
            let d =
                0.5 * g.diametral_clearance.max(0.0) + (4.08 * fr / (g.roller_count as f64 * kn)).powf(0.9);
            q[1] = d * load[1] / fr;
            q[2] = d * load[2] / fr;
        }
        if let (Some(f), true) = (&g.flange, free[0] && load[0] != 0.0) {
            let per = load[0].abs() / g.roller_count as f64;
            q[0] = load[0].signum() * (f.half_play + (per / f.k_series).powf(2.0 / 3.0) / f.angle.cos());
        }
        let residual = |q: &[f64; 5], stiff: bool| {
            let l = self.ring_load(q, w, 0.0, stiff, |_| ());
            let mut r = [0.0; 5];
            for i in 0..5 {
                r[i] = if free[i] { load[i] + l.force[i] } else { 0.0 };
            }
            (r, l)
        };
        let scale = load.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let norm = |r: &[f64; 5]| -> f64 {
            // moments over half the roller length count as forces
            let arm = 0.5 * g.pitch_diameter;
            r[0].abs().max(r[1].abs()).max(r[2].abs()).max(r[3].abs() / arm).max(r[4].abs() / arm)
        };
        let (mut r, mut l) = residual(&q, true);
        let mut converged = false;
        for _ in 0..200 {
            let total: f64 = scale.max(l.force.iter().take(3).fold(0.0, |m, v| m.max(v.abs())));
            if norm(&r) <= 1e-10 * total + 1e-9 {
                converged = true;
                break;
            }
            let Some(dq) = solve5(&l.stiffness, &r, &free) else {
                return Err(SolveError("singular ring stiffness".into()));
            };
            let n0 = norm(&r);
            let mut t = 1.0;
            loop {
                let mut qn = q;
                for i in 0..5 {
                    qn[i] += t * dq[i];
                }
                let (rn, ln) = residual(&qn, true);
                if norm(&rn) < n0 || t < 1e-8 {
                    (q, r, l) = (qn, rn, ln);
                    break;
                }
                t *= 0.5;
            }
        }
        if !converged {
            return Err(SolveError(format!(
                "the ring equilibrium did not converge (residual {:.3e} N): check the loads against the clearance",
                norm(&r)
            )));
        }
        let mut rollers = Vec::with_capacity(g.roller_count);
        let l = self.ring_load(&q, w, 0.0, true, |e| rollers.push(*e));
        let slice_loads_inner = rollers.iter().map(|e| self.slice_loads_inner(&q, e)).collect();
        Ok(RollerSolution {
            shaft_speed: w,
            cage_speed: g.cage_speed(w),
            ring_displacement: q,
            ring_force: l.force,
            stiffness: l.stiffness,
            centrifugal_force: self.roller_centrifugal(w),
            rollers,
            slice_loads_inner,
        })
    }
}
