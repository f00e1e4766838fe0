//! The quasi-static "nonlinear spring" bearing (physics-notes §3.1; Harris; Lim & Singh 1990,
//! JSV 139:179): inner-ring displacement relative to the outer ring → ball overlaps → ball
//! loads Q_j = K_n δ_j^1.5 → reaction forces and moments on the inner ring, with the analytic
//! 5×5 tangent stiffness. Ball inertia is ignored. As a force element on a rotor node it is the
//! paper's "spring–rotor" model; with varying compliance (VC) the balls advance at the cage
//! speed ω_c = ω_s (1 − γ)/2 (§7).
//!
//! **Frame mapping** (DESIGN.md idea 3). The notes use z axial and (x, y) lateral; raceway uses
//! x axial. By the cyclic renaming x→y, y→z, z→x the notes' q = (u_x, u_y, u_z, θ_x, θ_y) is
//! raceway's (u_y, u_z, u_x, θ_y, θ_z), and the ball azimuth ψ is measured from +y towards +z.
//! In raceway's node order q = (u_x, u_y, u_z, θ_y, θ_z):
//!
//! - radial shift δ_r,j = u_y cos ψ_j + u_z sin ψ_j;
//! - axial shift δ_a,j = s (u_x + ℜ_i (θ_y sin ψ_j − θ_z cos ψ_j)), where s = +1 when the bearing
//!   carries thrust on the shaft towards +x (inner ring pushed +x loads the balls) and −1 for the
//!   mirrored mounting;
//! - A_j = √((A0' sin α0 + δ_a,j)² + (A0' cos α0 + δ_r,j)²), A0' = A0 − c_i − c_o, overlap
//!   δ_j = A_j − A0, contact angle α_j = atan2(A0' sin α0 + δ_a,j, A0' cos α0 + δ_r,j);
//! - generalised reaction F = −Σ Q_j ∇δ_j with ∇δ_j = sin α_j ∇δ_a,j + cos α_j ∇δ_r,j;
//! - tangent stiffness K = −∂F/∂q = Σ_j [1.5 K_n δ_j^0.5 n_j n_jᵀ + (Q_j/A_j) t_j t_jᵀ], with
//!   n_j = ∇δ_j and t_j = cos α_j ∇δ_a,j − sin α_j ∇δ_r,j (the Hessian of A_j).

use crate::geometry::BearingGeometry;
use std::f64::consts::PI;

/// Reaction of the bearing on the inner ring at one displacement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringReaction {
    /// Generalised force on (u_x, u_y, u_z, θ_y, θ_z): forces (N) and moments (N m).
    pub force: [f64; 5],
    /// Tangent stiffness −∂F/∂q (SI units of each DOF pair).
    pub stiffness: [[f64; 5]; 5],
}

/// The 5-DOF nonlinear spring of notes §3.1 for one bearing.
#[derive(Clone, Debug)]
pub struct SpringModel {
    /// Ball count Z.
    pub ball_count: usize,
    /// Series load–deflection constant K_n (N/m^1.5), evaluated at the free contact angle.
    pub k_n: f64,
    /// Nominal centre distance A0 (m).
    pub a0: f64,
    /// Centre distance at zero displacement after race clearances, A0 − c_i − c_o (m).
    pub a0_loaded: f64,
    /// Free contact angle α0 (rad).
    pub alpha0: f64,
    /// Inner groove-centre locus radius ℜ_i (m).
    pub r_inner: f64,
    /// Axial sense s = ±1 (see module docs).
    pub sense: f64,
    /// Cage-to-shaft speed ratio ω_c/ω_s = (1 − γ0)/2 for varying compliance.
    pub cage_ratio: f64,
    /// Axial preload by displacement u_p (m): the axial shift is δ_a,j + u_p, as if the inner
    /// ring sat u_p further in its thrust direction at q = 0 (mounting interference).
    pub preload_shift: f64,
    /// Grooves full on both sides (a deep-groove bearing): contact lines of either sign of α carry
    /// load.
    pub two_sided: bool,
}

impl SpringModel {
    /// The spring of a bearing; `sense` = +1 or −1 (see module docs).
    pub fn new(g: &BearingGeometry, sense: f64) -> Self {
        SpringModel {
            ball_count: g.ball_count,
            k_n: g.series_stiffness(g.free_contact_angle),
            a0: g.centre_distance,
            a0_loaded: g.centre_distance - g.race_clearance.0 - g.race_clearance.1,
            alpha0: g.free_contact_angle,
            r_inner: g.inner_groove_radius,
            sense: sense.signum(),
            cage_ratio: 0.5 * (1.0 - g.gamma(g.free_contact_angle)),
            preload_shift: 0.0,
            two_sided: g.deep_groove.is_some(),
        }
    }

    /// Azimuth of ball j (rad) when the cage has turned by `cage_angle`.
    pub fn azimuth(&self, j: usize, cage_angle: f64) -> f64 {
        cage_angle + 2.0 * PI * j as f64 / self.ball_count as f64
    }

    /// Overlap δ_j (m, positive: contact) and contact angle α_j (rad) of ball j at azimuth ψ.
    pub fn ball(&self, q: &[f64; 5], psi: f64) -> (f64, f64) {
        let (s, c) = psi.sin_cos();
        let da = self.sense * (q[0] + self.r_inner * (q[3] * s - q[4] * c)) + self.preload_shift;
        let dr = q[1] * c + q[2] * s;
        let a1 = self.a0_loaded * self.alpha0.sin() + da;
        let a2 = self.a0_loaded * self.alpha0.cos() + dr;
        (a1.hypot(a2) - self.a0, a1.atan2(a2))
    }

    /// Reaction and tangent stiffness at displacement `q` (raceway order u_x, u_y, u_z, θ_y,
    /// θ_z), cage turned by `cage_angle` (rad). Allocates nothing.
    pub fn evaluate(&self, q: &[f64; 5], cage_angle: f64) -> SpringReaction {
        let mut f = [0.0; 5];
        let mut k = [[0.0; 5]; 5];
        let (sa0, ca0) = self.alpha0.sin_cos();
        let step = 2.0 * PI / self.ball_count as f64;
        let (s_step, c_step) = step.sin_cos();
        let (mut s, mut c) = cage_angle.sin_cos();
        for _ in 0..self.ball_count {
            let da = self.sense * (q[0] + self.r_inner * (q[3] * s - q[4] * c)) + self.preload_shift;
            let dr = q[1] * c + q[2] * s;
            let a1 = self.a0_loaded * sa0 + da;
            let a2 = self.a0_loaded * ca0 + dr;
            let a = a1.hypot(a2);
            let delta = a - self.a0;
            // An angular-contact bearing carries thrust one way only: a contact line turned past
            // zero angle (a1 ≤ 0, beyond the axial play) meets the relieved shoulder, not the
            // groove, and carries nothing (as the Jones–Harris solver refuses reverse thrust).
            // A deep groove is full on both sides.
            if delta > 0.0 && a > 0.0 && (a1 > 0.0 || self.two_sided) {
                let (sa, ca) = (a1 / a, a2 / a);
                let root = delta.sqrt();
                let load = self.k_n * delta * root;
                let dload = 1.5 * self.k_n * root;
                let ga =
                    [self.sense, 0.0, 0.0, self.sense * self.r_inner * s, -self.sense * self.r_inner * c];
                let gr = [0.0, c, s, 0.0, 0.0];
                let mut n = [0.0; 5];
                let mut t = [0.0; 5];
                for i in 0..5 {
                    n[i] = sa * ga[i] + ca * gr[i];
                    t[i] = ca * ga[i] - sa * gr[i];
                    f[i] -= load * n[i];
                }
                let w = load / a;
                for i in 0..5 {
                    for j in 0..5 {
                        k[i][j] += dload * n[i] * n[j] + w * t[i] * t[j];
                    }
                }
            }
            // rotate (s, c) by one ball pitch
            let (s2, c2) = (s * c_step + c * s_step, c * c_step - s * s_step);
            s = s2;
            c = c2;
        }
        SpringReaction { force: f, stiffness: k }
    }
}

impl SpringModel {
    /// Add the contact damping −c δ̇_j ∇δ_j of every loaded ball (δ̇_j = ∇δ_j · q̇) to `force`.
    pub fn damping_force(&self, q: &[f64; 5], v: &[f64; 5], cage_angle: f64, c: f64, force: &mut [f64; 5]) {
        let (sa0, ca0) = self.alpha0.sin_cos();
        for j in 0..self.ball_count {
            let (s, co) = self.azimuth(j, cage_angle).sin_cos();
            let da = self.sense * (q[0] + self.r_inner * (q[3] * s - q[4] * co)) + self.preload_shift;
            let dr = q[1] * co + q[2] * s;
            let a1 = self.a0_loaded * sa0 + da;
            let a2 = self.a0_loaded * ca0 + dr;
            let a = a1.hypot(a2);
            if a - self.a0 > 0.0 {
                let (sa, ca) = (a1 / a, a2 / a);
                let n = [
                    sa * self.sense,
                    ca * co,
                    ca * s,
                    sa * self.sense * self.r_inner * s,
                    -sa * self.sense * self.r_inner * co,
                ];
                let rate: f64 = (0..5).map(|i| n[i] * v[i]).sum();
                for i in 0..5 {
                    force[i] -= c * rate * n[i];
                }
            }
        }
    }

    /// Elastic energy Σ (2/5) K_n δ_j^2.5 (J).
    pub fn energy(&self, q: &[f64; 5], cage_angle: f64) -> f64 {
        (0..self.ball_count)
            .map(|j| {
                let d = self.ball(q, self.azimuth(j, cage_angle)).0.max(0.0);
                0.4 * self.k_n * d * d * d.sqrt()
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::tests::table2;

    /// Analytic tangent stiffness against central differences of the forces (relative 1e-6 of
    /// the largest entry of each column) at a combined displacement, Table-2 left bearing.
    #[test]
    fn stiffness_matches_central_differences() {
        let m = SpringModel::new(&table2(12, 65.004), 1.0);
        let q = [30e-6, 8e-6, -5e-6, 2e-4, -1.5e-4];
        let r = m.evaluate(&q, 0.3);
        let h = [1e-9, 1e-9, 1e-9, 1e-8, 1e-8];
        for j in 0..5 {
            let (mut qp, mut qm) = (q, q);
            qp[j] += h[j];
            qm[j] -= h[j];
            let (fp, fm) = (m.evaluate(&qp, 0.3).force, m.evaluate(&qm, 0.3).force);
            let scale = (0..5).map(|i| r.stiffness[i][j].abs()).fold(0.0, f64::max);
            for i in 0..5 {
                let fd = -(fp[i] - fm[i]) / (2.0 * h[j]);
                assert!(
                    (fd - r.stiffness[i][j]).abs() < 1e-6 * scale,
                    "K[{i}][{j}] {} vs {fd}",
                    r.stiffness[i][j]
                );
            }
        }
        // symmetric (a conservative spring)
        for i in 0..5 {
            for j in 0..5 {
                assert!((r.stiffness[i][j] - r.stiffness[j][i]).abs() < 1e-9 * r.stiffness[0][0].abs());
            }
        }
    }

    /// Forces are the negative gradient of the potential Σ (2/5) K_n δ^2.5 (energy check by
    /// central differences, 1e-6 relative), and the mirrored bearing loads for u_x < 0.
    #[test]
    fn reaction_is_a_gradient_and_mirroring_flips_the_axial_sense() {
        let m = SpringModel::new(&table2(12, 65.004), 1.0);
        let energy = |q: &[f64; 5]| m.energy(q, 0.1);
        let q = [20e-6, 3e-6, 1e-6, 1e-4, 0.0];
        let f = m.evaluate(&q, 0.1).force;
        for j in 0..5 {
            let h = if j < 3 { 1e-9 } else { 1e-8 };
            let (mut qp, mut qm) = (q, q);
            qp[j] += h;
            qm[j] -= h;
            let fd = -(energy(&qp) - energy(&qm)) / (2.0 * h);
            assert!((fd - f[j]).abs() < 1e-6 * f[0].abs(), "{j}: {fd} vs {}", f[j]);
        }
        let mirrored = SpringModel::new(&table2(12, 65.004), -1.0);
        let fm = mirrored.evaluate(&[-20e-6, 0.0, 0.0, 0.0, 0.0], 0.0).force;
        let fp = m.evaluate(&[20e-6, 0.0, 0.0, 0.0, 0.0], 0.0).force;
        assert!(fp[0] < 0.0 && (fm[0] + fp[0]).abs() < 1e-9 * fp[0].abs());
    }

    /// Review finding: the x-mirror of a bearing (thrust sense s → −s) must mirror its whole
    /// reaction, tilt terms included: with q' = (−u_x, u_y, u_z, −θ_y, −θ_z) the reaction is
    /// F' = (−F_x, F_y, F_z, −M_y, −M_z). And the pressure centre of the radial–tilt coupling
    /// lies on the thrust side: K_yθz / K_yy ≈ −s ℜ_i tan α (≈ 10.6 mm here, 20 % for α loaded).
    #[test]
    fn x_mirror_mirrors_every_component_and_the_pressure_centre() {
        let plus = SpringModel::new(&table2(12, 65.004), 1.0);
        let minus = SpringModel::new(&table2(12, 65.004), -1.0);
        let q = [30e-6, 4e-6, -2e-6, 2e-5, -3e-5];
        let qm = [-q[0], q[1], q[2], -q[3], -q[4]];
        for cage in [0.0, 0.2] {
            let f = plus.evaluate(&q, cage).force;
            let g = minus.evaluate(&qm, cage).force;
            let expect = [-f[0], f[1], f[2], -f[3], -f[4]];
            for i in 0..5 {
                assert!(
                    (g[i] - expect[i]).abs() < 1e-9 * f[0].abs(),
                    "component {i}: {} vs {}",
                    g[i],
                    expect[i]
                );
            }
        }
        for (m, s) in [(&plus, 1.0), (&minus, -1.0)] {
            let k = m.evaluate(&[s * 33.58e-6, 0.0, 0.0, 0.0, 0.0], 0.0).stiffness;
            let a = k[1][4] / k[1][1];
            let expected = -s * m.r_inner * 18f64.to_radians().tan();
            assert!(
                a.signum() == expected.signum() && (a - expected).abs() < 0.2 * expected.abs(),
                "s = {s}: {a} vs {expected}"
            );
        }
    }

    /// Review finding: an angular-contact bearing carries thrust one way only; pushed past its
    /// axial play the other way it carries nothing (the contact line would turn past 0°).
    #[test]
    fn reverse_thrust_beyond_the_play_carries_nothing() {
        let m = SpringModel::new(&table2(12, 65.004), 1.0);
        for u in [-300e-6, -330e-6, -400e-6] {
            let f = m.evaluate(&[u, 0.0, 0.0, 0.0, 0.0], 0.0).force;
            assert!(f.iter().all(|v| *v == 0.0), "u_x = {u}: {f:?}");
        }
    }
}
