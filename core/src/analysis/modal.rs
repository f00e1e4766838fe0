//! Modal analysis at a speed: eigenvalues λ of M q̈ + C_eff q̇ + K_eff q = 0 (faer's general
//! eigendecomposition), damped natural frequencies Im λ/2π, damping ratios −Re λ/|λ|, whirl
//! direction and mode shapes.
//!
//! Conditioning: FE masses span many decades (a disk against the rotary inertia of a short
//! element), so the first-order matrix is formed in mass-normalised coordinates p = Lᵀq
//! (M = LLᵀ) and balanced: with K̃ = L⁻¹K L⁻ᵀ, C̃ = L⁻¹C L⁻ᵀ and c² = max K̃_ii, the state
//! (c p, ṗ) has A = [[0, c I], [−K̃/c, −C̃]]. Eigenvalue errors are then of order ε·ω_max, not
//! ε·‖M⁻¹K‖.
//!
//! Whirl: for a mode e^{λt} the lateral orbit of a node is (u_y, u_z) = Re((a, b) e^{iωt}). Its
//! signed circularity c = −2 Im(ā b)/(|a|² + |b|²) is +1 for a circle turning from +y to +z, the
//! sense of positive spin about +x. Weighted over the nodes by |a|² + |b|²: forward if c̄ > 1e-3
//! (relative to the sense of the spin), backward if c̄ < −1e-3, otherwise mixed (a planar mode,
//! as degenerate pairs at zero speed can be). A mode whose translational motion is ≥ 90 %
//! axial is "axial".

use super::linear::{AnalysisError, Linearization, linearize};
use crate::math::{DMatrix, DVector};
use crate::model::Model;
use nalgebra::Complex;
use serde::Serialize;

/// Direction of whirl.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Whirl {
    /// with the spin
    Forward,
    /// against the spin
    Backward,
    /// mostly axial motion
    Axial,
    /// planar or inconsistent
    Mixed,
}

impl Whirl {
    /// The name used in outputs.
    pub fn as_str(&self) -> &'static str {
        match self {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
            Whirl::Axial => "axial",
            Whirl::Mixed => "mixed",
        }
    }
}

/// One mode.
#[derive(Clone, Debug, Serialize)]
pub struct Mode {
    /// Damped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// Whirl direction.
    pub whirl: Whirl,
    /// Eigenvalue (re, im), 1/s.
    #[serde(skip)]
    pub eigenvalue: Complex<f64>,
    /// Shape: per node of every flexible body, (u_x, u_y, u_z, θ_y, θ_z), normalised to a largest
    /// translation of 1.
    #[serde(skip)]
    pub shape: Vec<[Complex<f64>; 5]>,
}

/// Modes at one speed, sorted by frequency.
#[derive(Clone, Debug, Serialize)]
pub struct ModalResult {
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Modes.
    pub modes: Vec<Mode>,
    /// Node labels (`rotor.n3`) of the shapes.
    #[serde(skip)]
    pub nodes: Vec<String>,
    /// Node axial positions (m).
    #[serde(skip)]
    pub node_x: Vec<f64>,
    /// Eigenvalues near zero (|λ| < 1e-6 of the largest): free rigid-body motions, not modes.
    #[serde(skip)]
    pub rigid_body_roots: usize,
    /// Real positive eigenvalues (1/s): divergent, statically unstable motions (buckling,
    /// negative stiffness). Empty for a stable operating point.
    #[serde(skip)]
    pub divergent_roots: Vec<f64>,
}

fn classify(shape: &[[Complex<f64>; 5]], spin_sign: f64) -> Whirl {
    let (mut lateral, mut axial, mut circ) = (0.0, 0.0, 0.0);
    for s in shape {
        let (a, b) = (s[1], s[2]);
        let w = a.norm_sqr() + b.norm_sqr();
        lateral += w;
        axial += s[0].norm_sqr();
        circ += -2.0 * (a.conj() * b).im;
    }
    if axial >= 0.9 * (axial + lateral) {
        return Whirl::Axial;
    }
    let c = spin_sign * circ / lateral.max(f64::MIN_POSITIVE);
    if c > 1e-3 {
        Whirl::Forward
    } else if c < -1e-3 {
        Whirl::Backward
    } else {
        Whirl::Mixed
    }
}

/// Node labels and positions of every flexible body, in DOF order.
pub fn node_table(model: &Model) -> (Vec<String>, Vec<f64>) {
    let mut names = Vec::new();
    let mut x = Vec::new();
    for f in &model.structure.flex {
        for n in &f.nodes {
            names.push(format!("{}.{}", f.name, n.name));
            x.push(n.position.x);
        }
    }
    (names, x)
}

fn node_offsets(model: &Model) -> Vec<usize> {
    let mut v = Vec::new();
    let mut acc = 0;
    for f in &model.structure.flex {
        v.push(acc);
        acc += f.nodes.len();
    }
    v
}

/// Eigen-analysis of a linearisation.
pub fn modes_of(model: &Model, lin: &Linearization) -> Result<ModalResult, AnalysisError> {
    let nf = lin.dofs.len();
    let chol = lin.mass.clone().cholesky().ok_or_else(|| {
        AnalysisError::Singular("the mass matrix of the free DOFs is not positive definite".into())
    })?;
    let l = chol.l();
    let tilde = |m: &DMatrix<f64>| {
        let y = l.solve_lower_triangular(m).expect("triangular solve");
        l.solve_lower_triangular(&y.transpose()).expect("triangular solve").transpose()
    };
    let kt = tilde(&lin.stiffness);
    let ct = tilde(&lin.damping);
    let c = (0..nf).map(|i| kt[(i, i)].abs()).fold(1.0, f64::max).sqrt();
    let n2 = 2 * nf;
    let mut a = DMatrix::zeros(n2, n2);
    for i in 0..nf {
        a[(i, nf + i)] = c;
        for j in 0..nf {
            a[(nf + i, j)] = -kt[(i, j)] / c;
            a[(nf + i, nf + j)] = -ct[(i, j)];
        }
    }
    let fa = faer::Mat::<f64>::from_fn(n2, n2, |i, j| a[(i, j)]);
    let evd =
        fa.eigen().map_err(|e| AnalysisError::Singular(format!("eigen-decomposition failed: {e:?}")))?;
    let s = evd.S();
    let u = evd.U();
    let (names, x) = node_table(model);
    let offsets = node_offsets(model);
    let spin_sign = if lin.speed < 0.0 { -1.0 } else { 1.0 };
    let lt = l.transpose();
    let mut modes = Vec::new();
    let lam_max = (0..n2).map(|k| s.column_vector()[k].norm()).fold(0.0f64, f64::max);
    let mut rigid_body_roots = 0;
    let mut divergent_roots = Vec::new();
    for k in 0..n2 {
        let l = s.column_vector()[k];
        let lam = Complex::new(l.re, l.im);
        if lam.norm() < 1e-6 * lam_max {
            rigid_body_roots += 1;
            continue;
        }
        if lam.im.abs() <= 1e-9 * lam.norm() {
            if lam.re > 0.0 {
                divergent_roots.push(lam.re);
            }
            continue; // real roots (overdamped, divergent) are not oscillating modes
        }
        if lam.im < 0.0 {
            continue; // each oscillating pair once
        }
        // back to physical coordinates: q = L⁻ᵀ p, p = (top half of the eigenvector) / c
        let p_re = DVector::from_fn(nf, |r, _| u[(r, k)].re / c);
        let p_im = DVector::from_fn(nf, |r, _| u[(r, k)].im / c);
        let q_re = lt.solve_upper_triangular(&p_re).expect("triangular solve");
        let q_im = lt.solve_upper_triangular(&p_im).expect("triangular solve");
        let mut shape = vec![[Complex::new(0.0, 0.0); 5]; names.len()];
        // rigid bodies' motions take part in the mode but are not drawn along the shaft
        for (r, dof) in lin.dofs.iter().enumerate() {
            if let Some((flex, node, component)) = dof.node() {
                shape[offsets[flex] + node][component] = Complex::new(q_re[r], q_im[r]);
            }
        }
        // normalise: largest translation 1 and real
        let mut big = Complex::new(0.0, 0.0);
        for s in &shape {
            for c in &s[..3] {
                if c.norm() > big.norm() {
                    big = *c;
                }
            }
        }
        if big.norm() == 0.0 {
            for s in &shape {
                for c in &s[3..] {
                    if c.norm() > big.norm() {
                        big = *c;
                    }
                }
            }
        }
        if big.norm() > 0.0 {
            for s in shape.iter_mut() {
                for c in s.iter_mut() {
                    *c /= big;
                }
            }
        }
        // At standstill forward and backward are the same motion; degenerate pairs come out as
        // arbitrary mixtures, so only axial modes are labelled there.
        let whirl = match classify(&shape, spin_sign) {
            Whirl::Axial => Whirl::Axial,
            _ if lin.speed == 0.0 => Whirl::Mixed,
            w => w,
        };
        modes.push(Mode {
            frequency_hz: lam.im / (2.0 * std::f64::consts::PI),
            damping_ratio: -lam.re / lam.norm(),
            whirl,
            eigenvalue: lam,
            shape,
        });
    }
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(ModalResult {
        speed_rpm: lin.speed * 30.0 / std::f64::consts::PI,
        modes,
        nodes: names,
        node_x: x,
        rigid_body_roots: rigid_body_roots / 2,
        divergent_roots,
    })
}

/// Modal analysis at `omega` (rad/s).
pub fn modal(model: &mut Model, omega: f64) -> Result<ModalResult, AnalysisError> {
    let lin = linearize(model, omega)?;
    modes_of(model, &lin)
}

impl ModalResult {
    /// The CLI's JSON: `{"speed_rpm": f, "modes": [{"frequency_hz", "damping_ratio", "whirl"}]}`.
    pub fn to_json(&self, max_modes: usize) -> serde_json::Value {
        serde_json::json!({
            "speed_rpm": self.speed_rpm,
            "modes": self.modes.iter().take(max_modes).map(|m| serde_json::json!({
                "frequency_hz": m.frequency_hz,
                "damping_ratio": m.damping_ratio,
                "whirl": m.whirl.as_str(),
            })).collect::<Vec<_>>(),
        })
    }

    /// Mode shapes as CSV: one row per node and mode, real and imaginary parts.
    pub fn shapes_csv(&self, max_modes: usize) -> String {
        let mut s = String::from(
            "mode,frequency_hz,whirl,node,x_m,u_x_re,u_x_im,u_y_re,u_y_im,u_z_re,u_z_im,theta_y_re,theta_y_im,theta_z_re,theta_z_im\n",
        );
        for (k, m) in self.modes.iter().take(max_modes).enumerate() {
            for (i, sh) in m.shape.iter().enumerate() {
                s.push_str(&format!(
                    "{},{},{},{},{}",
                    k + 1,
                    m.frequency_hz,
                    m.whirl.as_str(),
                    self.nodes[i],
                    self.node_x[i]
                ));
                for c in sh {
                    s.push_str(&format!(",{},{}", c.re, c.im));
                }
                s.push('\n');
            }
        }
        s
    }
}
