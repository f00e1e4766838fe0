//! The quasi-static cylindrical roller bearing (physics-notes-2 §1.3–§1.5): rigid rings, the
//! inner ring displaced by q = (u_x, u_y, u_z, θ_y, θ_z) (raceway's frame, x axial), outer ring
//! fixed, every roller a rigid body in the radial–axial plane with two unknowns, its radial shift
//! w towards the outer race and its tilt β, in equilibrium between its sliced inner and outer
//! contacts and its centrifugal force.
//!
//! Roller j sits at azimuth ψ_j = 2πj/Z + φ_cage from +y towards +z (e_r = (0, cos ψ, sin ψ)).
//! The inner raceway's radial approach at slice k (axial position x_k) is
//! a_k = A + B x_k, A = u_y cos ψ + u_z sin ψ − P_d/2, B = θ_z cos ψ − θ_y sin ψ (a ring point
//! moves by u + θ × r). The slice approaches are
//! δ_i,k = A + B x_k − w − β x_k − p(x_k) (inner) and δ_o,k = w + β x_k − p(x_k) (outer), each
//! slice q = (K/n) δ^(10/9) ([`raceway_tribology::slices`]). Roller equilibrium:
//! Σ q_i − Σ q_o + F_c = 0 and Σ x (q_i − q_o) = 0, F_c = ½ m d_m ω_c². Without F_c the two
//! contacts share the approach equally (w = A/2, β = B/2) and each slice sees
//! (a_k − 2p)/2: the notes' series form δ_jk = δ_r cos ψ − P_d/2 − x_k tan θ − 2p(x_k) with K_n.
//! With F_c a 2×2 Newton solves the roller.
//!
//! The load on the ring is F = −Σ_j (Q_i,j ∂A/∂q + M_i,j ∂B/∂q) (M_i = Σ x q_i); its tangent
//! stiffness follows by implicit differentiation of the roller equilibrium: per roller
//! gᵀ (P − P S⁻¹ P) g, with P the 2×2 moments (Σ1, Σx, Σx²) of the inner slices' dq/dδ, S the same
//! over both contacts and g = (∂A/∂q, ∂B/∂q). Flanged designs add one roller end–flange Hertz
//! contact per roller and carried thrust sense: normal approach (s e − play/2) cos φ_f, e the
//! axial displacement of the inner flange at the roller, e = u_x + r_c (θ_y sin ψ − θ_z cos ψ).
//! The flange force is taken along the axis (its radial part Q_f sin φ_f on the roller, and the
//! moment of the contact's height about the roller centre, are left out of the roller's balance).

use crate::geometry::RollerGeometry;
use std::f64::consts::PI;

/// One roller's equilibrium.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RollerEquilibrium {
    /// Azimuth ψ (rad).
    pub azimuth: f64,
    /// Radial shift w of the roller towards the outer race (m).
    pub shift: f64,
    /// Roller tilt β relative to the outer race (rad).
    pub tilt: f64,
    /// Inner contact load Q_i (N).
    pub load_inner: f64,
    /// Outer contact load Q_o (N).
    pub load_outer: f64,
    /// Moment of the inner slice loads about the roller centre Σ x q_i (N m).
    pub moment_inner: f64,
    /// Roller end–flange load (N), summed over the carried senses.
    pub flange_load: f64,
    /// Reduced inner-contact stiffness C = P − P S⁻¹ P as (c00, c01, c11).
    reduced: [f64; 3],
}

/// Force on the inner ring and, if asked for, its tangent stiffness −∂F/∂q.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RingLoad {
    /// Force on the inner ring (N, N m), raceway's DOF order.
    pub force: [f64; 5],
    /// Tangent stiffness K = −∂F/∂q (N/m, N/rad, N m/m, N m/rad).
    pub stiffness: [[f64; 5]; 5],
}

/// The quasi-static model of one bearing.
#[derive(Clone, Debug)]
pub struct RollerModel {
    /// The checked geometry.
    pub geometry: RollerGeometry,
    /// Thrust senses carried by the flanges (empty for NU, N).
    pub senses: &'static [f64],
    /// Include the rollers' centrifugal force.
    pub centrifugal: bool,
}

/// Slice sums at one roller position: (q, Σ x q, dq/dδ moments Σ1, Σx, Σx²) for one contact
/// with approach δ_k = c0 + c1 x_k − p_k.
#[inline]
fn contact_sums(g: &RollerGeometry, c0: f64, c1: f64) -> [f64; 5] {
    let s = &g.slices;
    let mut out = [0.0; 5];
    for (x, p) in s.x.iter().zip(&s.drop) {
        let (q, k) = s.load(c0 + c1 * x - p);
        if k == 0.0 {
            continue;
        }
        out[0] += q;
        out[1] += x * q;
        out[2] += k;
        out[3] += x * k;
        out[4] += x * x * k;
    }
    out
}

impl RollerModel {
    /// The model of `geometry`, carrying thrust in `thrust` (±1) where its design can.
    pub fn new(geometry: RollerGeometry, thrust: f64, centrifugal: bool) -> Self {
        let senses = geometry.design.thrust_senses(thrust);
        RollerModel { geometry, senses, centrifugal }
    }

    /// Centrifugal force of one roller at shaft speed `shaft` (0 if switched off).
    pub fn roller_centrifugal(&self, shaft: f64) -> f64 {
        if self.centrifugal { self.geometry.centrifugal_force(self.geometry.cage_speed(shaft)) } else { 0.0 }
    }

    /// Equilibrium of the roller at azimuth `psi` for ring approach (A, B) and centrifugal `fc`.
    pub fn roller(&self, psi: f64, a: f64, b: f64, fc: f64) -> RollerEquilibrium {
        let g = &self.geometry;
        let (mut w, mut beta) = (0.5 * a, 0.5 * b);
        let residual = |w: f64, beta: f64| {
            let i = contact_sums(g, a - w, b - beta);
            let o = contact_sums(g, w, beta);
            (i, o, [i[0] - o[0] + fc, i[1] - o[1]])
        };
        let (mut i, mut o, mut r) = residual(w, beta);
        if fc > 0.0 {
            let half = 0.5 * g.roller_length;
            let tol = |i: &[f64; 5]| 1e-13 * (fc + i[0]);
            // start where the outer contact alone carries F_c if that is further out
            let w_out = (fc / g.contact_stiffness).powf(0.9)
                + g.slices.drop.iter().cloned().fold(f64::INFINITY, f64::min);
            if w_out > w {
                w = w_out;
                (i, o, r) = residual(w, beta);
            }
            for _ in 0..100 {
                if r[0].abs() <= tol(&i) && (r[1] / half).abs() <= tol(&i) {
                    break;
                }
                // J = −S (S over both contacts)
                let (s0, s1, s2) = (i[2] + o[2], i[3] + o[3], i[4] + o[4]);
                let reg = 1e-12 * s0 * half * half;
                let det = s0 * (s2 + reg) - s1 * s1;
                let dw = ((s2 + reg) * r[0] - s1 * r[1]) / det;
                let db = (s0 * r[1] - s1 * r[0]) / det;
                let norm = |r: &[f64; 2]| r[0].abs() + (r[1] / half).abs();
                let n0 = norm(&r);
                let mut t = 1.0;
                let mut improved = false;
                while t >= 1e-6 {
                    let (ni, no, nr) = residual(w + t * dw, beta + t * db);
                    if norm(&nr) < n0 {
                        (w, beta, i, o, r) = (w + t * dw, beta + t * db, ni, no, nr);
                        improved = true;
                        break;
                    }
                    t *= 0.5;
                }
                // at the rounding floor no step reduces the residual: that is the solution
                if !improved {
                    break;
                }
            }
        }
        let (p0, p1, p2) = (i[2], i[3], i[4]);
        let (s0, s1, s2) = (i[2] + o[2], i[3] + o[3], i[4] + o[4]);
        let reduced = if s0 > 0.0 {
            let half = 0.5 * g.roller_length;
            let s2 = s2 + 1e-12 * s0 * half * half;
            let det = s0 * s2 - s1 * s1;
            // S⁻¹ = [s2, −s1; −s1, s0]/det; C = P − P S⁻¹ P
            let (m00, m01, m11) = (s2 / det, -s1 / det, s0 / det);
            let pm00 = p0 * m00 + p1 * m01;
            let pm01 = p0 * m01 + p1 * m11;
            let pm10 = p1 * m00 + p2 * m01;
            let pm11 = p1 * m01 + p2 * m11;
            [p0 - (pm00 * p0 + pm01 * p1), p1 - (pm00 * p1 + pm01 * p2), p2 - (pm10 * p1 + pm11 * p2)]
        } else {
            [0.0; 3]
        };
        RollerEquilibrium {
            azimuth: psi,
            shift: w,
            tilt: beta,
            load_inner: i[0],
            load_outer: o[0],
            moment_inner: i[1],
            flange_load: 0.0,
            reduced,
        }
    }

    /// Azimuth of roller `j` with the cage turned by `cage_angle`.
    pub fn azimuth(&self, j: usize, cage_angle: f64) -> f64 {
        2.0 * PI * j as f64 / self.geometry.roller_count as f64 + cage_angle
    }

    /// Load on the inner ring at displacement `q`, shaft speed `shaft` (centrifugal force) and
    /// cage angle `cage_angle`; `visit` sees every roller's equilibrium. The stiffness is filled
    /// only if `stiffness` is true.
    pub fn ring_load(
        &self,
        q: &[f64; 5],
        shaft: f64,
        cage_angle: f64,
        stiffness: bool,
        mut visit: impl FnMut(&RollerEquilibrium),
    ) -> RingLoad {
        let g = &self.geometry;
        let fc = self.roller_centrifugal(shaft);
        let mut out = RingLoad::default();
        for j in 0..g.roller_count {
            let psi = self.azimuth(j, cage_angle);
            let (s, c) = psi.sin_cos();
            let a = q[1] * c + q[2] * s - 0.5 * g.diametral_clearance;
            let b = q[4] * c - q[3] * s;
            let mut r = self.roller(psi, a, b, fc);
            let ga = [0.0, c, s, 0.0, 0.0];
            let gb = [0.0, 0.0, 0.0, -s, c];
            for k in 0..5 {
                out.force[k] -= r.load_inner * ga[k] + r.moment_inner * gb[k];
            }
            if stiffness {
                let [c00, c01, c11] = r.reduced;
                for m in 0..5 {
                    for n in 0..5 {
                        out.stiffness[m][n] +=
                            c00 * ga[m] * ga[n] + c01 * (ga[m] * gb[n] + gb[m] * ga[n]) + c11 * gb[m] * gb[n];
                    }
                }
            }
            if let Some(f) = &g.flange {
                let ge = [1.0, 0.0, 0.0, f.radius_inner * s, -f.radius_inner * c];
                let e: f64 = (0..5).map(|k| ge[k] * q[k]).sum();
                let cphi = f.angle.cos();
                for &sense in self.senses {
                    let d = (sense * e - f.half_play) * cphi;
                    if d <= 0.0 {
                        continue;
                    }
                    let sq = d.sqrt();
                    let qf = f.k_series * d * sq;
                    r.flange_load += qf;
                    for (fk, gk) in out.force.iter_mut().zip(ge) {
                        *fk -= qf * sense * cphi * gk;
                    }
                    if stiffness {
                        let kf = 1.5 * f.k_series * sq * cphi * cphi;
                        for m in 0..5 {
                            for n in 0..5 {
                                out.stiffness[m][n] += kf * ge[m] * ge[n];
                            }
                        }
                    }
                }
            }
            visit(&r);
        }
        out
    }

    /// Inner-contact slice loads of an equilibrium (N), one per slice.
    pub fn slice_loads_inner(&self, q: &[f64; 5], r: &RollerEquilibrium) -> Vec<f64> {
        let g = &self.geometry;
        let (s, c) = r.azimuth.sin_cos();
        let a = q[1] * c + q[2] * s - 0.5 * g.diametral_clearance;
        let b = q[4] * c - q[3] * s;
        g.slices
            .x
            .iter()
            .zip(&g.slices.drop)
            .map(|(x, p)| g.slices.load(a - r.shift + (b - r.tilt) * x - p).0)
            .collect()
    }
}
