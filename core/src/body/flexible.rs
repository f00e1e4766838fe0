//! Linear flexible body: constant mass M, damping C, stiffness K and a speed-proportional
//! gyroscopic matrix G, on named nodes of 5 DOF each (u_x, u_y, u_z, θ_y, θ_z) in the global
//! frame of DESIGN.md (x along the shaft axis):
//!
//!   M·q̈ + (C + Ω(t)·G)·q̇ + K·q = f(t, q, q̇).
//!
//! M is factored (Cholesky) once when the model is built. Rigid bodies attached to a node by a
//! joint (see `joint`) add their mass and diametral inertia to M and their polar inertia,
//! spinning at their own prescribed speed, as a gyroscopic term.

use crate::joint::SpeedRef;
use crate::math::{DMatrix, DVector, Vec3};
use nalgebra::Cholesky;

/// DOF per node: u_x, u_y, u_z, θ_y, θ_z.
pub const NODE_DOFS: usize = 5;
/// Names of the node DOFs, in order.
pub const NODE_DOF_NAMES: [&str; NODE_DOFS] = ["u_x", "u_y", "u_z", "theta_y", "theta_z"];

/// A node of a flexible body.
#[derive(Clone, Debug)]
pub struct FlexNode {
    /// Name, unique within the body.
    pub name: String,
    /// Undeformed position in the inertial frame (m).
    pub position: Vec3,
}

/// A polar inertia spinning at a prescribed speed on a node (from an attached body): adds
/// I_p·Ω(t) to G at (θ_y, θ_z) and −I_p·Ω(t) at (θ_z, θ_y).
#[derive(Clone, Copy, Debug)]
pub struct SpinningInertia {
    /// Node index.
    pub node: usize,
    /// Polar moment of inertia (kg m²).
    pub polar: f64,
    /// Spin speed profile.
    pub speed: SpeedRef,
}

/// A linear flexible body.
#[derive(Clone, Debug)]
pub struct FlexibleBody {
    /// Unique name in the model.
    pub name: String,
    /// Nodes, in DOF order.
    pub nodes: Vec<FlexNode>,
    /// Mass matrix (5n × 5n), SI.
    pub mass: DMatrix<f64>,
    /// Damping matrix.
    pub damping: DMatrix<f64>,
    /// Stiffness matrix.
    pub stiffness: DMatrix<f64>,
    /// Gyroscopic matrix per unit spin speed (multiplied by Ω(t) of `speed`).
    pub gyroscopic: DMatrix<f64>,
    /// Spin speed of the body (scales `gyroscopic`); None for a non-rotating body.
    pub speed: Option<SpeedRef>,
    /// Spinning inertias of attached bodies.
    pub spinning: Vec<SpinningInertia>,
    /// Initial displacements q(0).
    pub q0: DVector<f64>,
    /// Initial velocities q̇(0).
    pub v0: DVector<f64>,
    /// DOFs held at zero (pinned supports): their rows and columns leave the equations.
    pub fixed: Vec<bool>,
    profile: Option<Profile>,
}

/// Where the matrices' non-zeros are, captured by `factor`: finite-element matrices are banded,
/// so the right-hand side skips the zeros outside each column's span (exactly: the spans come
/// from the entries themselves, so any matrix works, banded or not).
#[derive(Clone, Debug)]
struct Profile {
    /// For column j, the rows [lo, hi) outside which K, C and G are all zero.
    columns: Vec<(usize, usize)>,
    /// The Cholesky factor L of M (column-major) and its transpose (so that both triangular
    /// solves read contiguous memory).
    l: DMatrix<f64>,
    lt: DMatrix<f64>,
    /// For row i of L, the first non-zero column; for column j, one past the last non-zero row.
    row_start: Vec<usize>,
    col_end: Vec<usize>,
}

impl Profile {
    fn new(k: &DMatrix<f64>, c: &DMatrix<f64>, g: &DMatrix<f64>, l: DMatrix<f64>) -> Self {
        let n = k.nrows();
        let nonzero = |i: usize, j: usize| k[(i, j)] != 0.0 || c[(i, j)] != 0.0 || g[(i, j)] != 0.0;
        let columns = (0..n)
            .map(|j| {
                let lo = (0..n).find(|&i| nonzero(i, j)).unwrap_or(0);
                let hi = (0..n).rev().find(|&i| nonzero(i, j)).map_or(0, |i| i + 1);
                (lo, hi.max(lo))
            })
            .collect();
        let row_start = (0..n).map(|i| (0..i).find(|&j| l[(i, j)] != 0.0).unwrap_or(i)).collect();
        let col_end =
            (0..n).map(|j| ((j + 1)..n).rev().find(|&i| l[(i, j)] != 0.0).map_or(j + 1, |i| i + 1)).collect();
        Profile { columns, lt: l.transpose(), l, row_start, col_end }
    }
}

impl FlexibleBody {
    /// A body from its nodes and matrices. Checks sizes and symmetry of M and K.
    pub fn new(
        name: impl Into<String>,
        nodes: Vec<FlexNode>,
        mass: DMatrix<f64>,
        damping: DMatrix<f64>,
        stiffness: DMatrix<f64>,
        gyroscopic: DMatrix<f64>,
    ) -> Result<Self, String> {
        let n = nodes.len() * NODE_DOFS;
        if nodes.is_empty() {
            return Err("a flexible body needs at least one node".into());
        }
        for (what, m) in
            [("mass", &mass), ("damping", &damping), ("stiffness", &stiffness), ("gyroscopic", &gyroscopic)]
        {
            if m.nrows() != n || m.ncols() != n {
                return Err(format!(
                    "{what} matrix is {}×{} but {} nodes need {n}×{n} (5 DOF per node)",
                    m.nrows(),
                    m.ncols(),
                    nodes.len()
                ));
            }
            if m.iter().any(|v| !v.is_finite()) {
                return Err(format!("{what} matrix has a non-finite entry"));
            }
        }
        for (what, m) in [("mass", &mass), ("stiffness", &stiffness), ("damping", &damping)] {
            let scale = m.abs().max().max(f64::MIN_POSITIVE);
            if (m - m.transpose()).abs().max() > 1e-9 * scale {
                return Err(format!("{what} matrix must be symmetric"));
            }
        }
        let mut names: Vec<&str> = nodes.iter().map(|n| n.name.as_str()).collect();
        names.sort();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!("node name `{}` is used twice", w[0]));
        }
        Ok(FlexibleBody {
            name: name.into(),
            nodes,
            mass,
            damping,
            stiffness,
            gyroscopic,
            speed: None,
            spinning: Vec::new(),
            q0: DVector::zeros(n),
            v0: DVector::zeros(n),
            fixed: vec![false; n],
            profile: None,
        })
    }

    /// Number of generalised coordinates (5 per node).
    pub fn dofs(&self) -> usize {
        self.nodes.len() * NODE_DOFS
    }

    /// Index of a node by name.
    pub fn node_index(&self, name: &str) -> Option<usize> {
        self.nodes.iter().position(|n| n.name == name)
    }

    /// Add a rigid attachment at a node: mass on the three translations, diametral inertia on
    /// the two tilts (DESIGN.md idea 4, joints by elimination).
    pub fn add_attached_inertia(&mut self, node: usize, mass: f64, diametral: f64) {
        let b = node * NODE_DOFS;
        for k in 0..3 {
            self.mass[(b + k, b + k)] += mass;
        }
        self.mass[(b + 3, b + 3)] += diametral;
        self.mass[(b + 4, b + 4)] += diametral;
    }

    /// Hold DOF `dof` (global index in this body) at zero.
    pub fn fix(&mut self, dof: usize) {
        self.fixed[dof] = true;
    }

    /// Indices of the DOFs that are not fixed.
    pub fn free_dofs(&self) -> Vec<usize> {
        (0..self.dofs()).filter(|&i| !self.fixed[i]).collect()
    }

    /// Factor M. Called once by the model builder after all attachments are added. Fixed DOFs
    /// get an identity row and column in the factored matrix and zero rows and columns in
    /// C, K and G, so they stay at zero and exert nothing on the free DOFs.
    pub fn factor(&mut self) -> Result<(), String> {
        let mut m = self.mass.clone();
        for i in (0..self.dofs()).filter(|&i| self.fixed[i]) {
            for mat in [&mut m, &mut self.damping, &mut self.stiffness, &mut self.gyroscopic] {
                mat.row_mut(i).fill(0.0);
                mat.column_mut(i).fill(0.0);
            }
            m[(i, i)] = 1.0;
            self.q0[i] = 0.0;
            self.v0[i] = 0.0;
        }
        let chol = Cholesky::new(m).ok_or_else(|| {
            "mass matrix is not positive definite: every DOF needs mass or inertia (did you give a node no mass, or a tilt no inertia?)".to_string()
        })?;
        self.profile = Some(Profile::new(&self.stiffness, &self.damping, &self.gyroscopic, chol.l()));
        Ok(())
    }

    /// Subtract the internal forces K·q + (C + Ω·G)·q̇ from `out` (the body's own linear terms
    /// at spin speed Ω, without the spinning inertias of attached bodies). Uses the sparsity
    /// profile captured by `factor`: call `factor` again after changing K, C or G.
    pub fn subtract_internal_forces(&self, q: &[f64], v: &[f64], spin: f64, out: &mut [f64]) {
        let p = self.profile.as_ref().expect("flexible body not factored: build the model with ModelBuilder");
        let n = self.dofs();
        let (k, c, g) = (self.stiffness.as_slice(), self.damping.as_slice(), self.gyroscopic.as_slice());
        for (j, &(lo, hi)) in p.columns.iter().enumerate() {
            let (qj, vj) = (q[j], v[j]);
            let (gv, col) = (spin * vj, j * n);
            for i in lo..hi {
                out[i] -= k[col + i] * qj + c[col + i] * vj + g[col + i] * gv;
            }
        }
    }

    /// Solve M·x = b in place (x = 0 on fixed DOFs).
    pub fn solve_mass(&self, b: &mut DVector<f64>) {
        for (i, f) in self.fixed.iter().enumerate() {
            if *f {
                b[i] = 0.0;
            }
        }
        let p = self
            .profile
            .as_ref()
            .expect("flexible body mass matrix not factored: build the model with ModelBuilder");
        let n = self.dofs();
        let x = b.as_mut_slice();
        // L y = b (row i of L is column i of Lᵀ), then Lᵀ x = y (column i of L), each over the
        // profile's non-zeros only
        let (l, lt) = (p.l.as_slice(), p.lt.as_slice());
        for i in 0..n {
            let row = &lt[i * n..i * n + n];
            let mut sum = x[i];
            for j in p.row_start[i]..i {
                sum -= row[j] * x[j];
            }
            x[i] = sum / row[i];
        }
        for i in (0..n).rev() {
            let col = &l[i * n..i * n + n];
            let mut sum = x[i];
            for k in (i + 1)..p.col_end[i] {
                sum -= col[k] * x[k];
            }
            x[i] = sum / col[i];
        }
    }

    /// Consistent load of a uniform acceleration field g on this body: M·r, where r is the
    /// rigid translation pattern (1 on every u along g, 0 on tilts), scaled by g.
    pub fn uniform_acceleration_load(&self, g: &Vec3) -> DVector<f64> {
        let n = self.dofs();
        let mut r = DVector::zeros(n);
        for node in 0..self.nodes.len() {
            for k in 0..3 {
                r[node * NODE_DOFS + k] = g[k];
            }
        }
        &self.mass * r
    }
}
