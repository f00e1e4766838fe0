//! The rigid-body mass properties of a rotor from its matrices: mass, centre of mass, and the
//! polar and transverse inertias about it, so a model can be checked against another code.
//!
//! They are projections of the matrices on rigid motions of the nodes (u_x, u_y, u_z, θ_y, θ_z):
//! a translation T (u_y = 1) gives m = Tᵀ M T; a rotation about z through x_c,
//! R (u_y = x − x_c, θ_z = 1), gives the transverse inertia Rᵀ M R; the rotation about y,
//! R′ (u_z = −(x − x_c), θ_y = 1), gives the polar inertia R′ᵀ G R (G per unit spin). Consistent
//! beam matrices contain rigid motions exactly, so these are the integrals ∫ρA, ∫ρA(x − x_c)² +
//! ρI and ∫ρJ of the shaft plus its disks, to rounding.

use crate::body::NODE_DOFS;
use crate::math::{DMatrix, DVector};

/// Mass, centre of mass and inertias of a rotor taken as rigid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass (kg).
    pub mass: f64,
    /// Axial position of the centre of mass (m).
    pub centre_x: f64,
    /// Polar moment of inertia about the axis (kg m²).
    pub polar: f64,
    /// Transverse (diametral) moment of inertia about the centre of mass (kg m²).
    pub transverse: f64,
}

/// A rigid motion of nodes at `x`: `dof(i)` returns node i's (u_x, u_y, u_z, θ_y, θ_z).
fn rigid(x: &[f64], dof: impl Fn(f64) -> [f64; NODE_DOFS]) -> DVector<f64> {
    let mut v = DVector::zeros(x.len() * NODE_DOFS);
    for (i, &xi) in x.iter().enumerate() {
        for (k, d) in dof(xi).into_iter().enumerate() {
            v[i * NODE_DOFS + k] = d;
        }
    }
    v
}

impl MassProperties {
    /// From a mass matrix and a gyroscopic matrix (per unit spin) over nodes at axial positions
    /// `x`, in the DOF order of a flexible body.
    pub fn of_matrices(mass: &DMatrix<f64>, gyroscopic: &DMatrix<f64>, x: &[f64]) -> Self {
        let t = rigid(x, |_| [0.0, 1.0, 0.0, 0.0, 0.0]);
        let m = t.dot(&(mass * &t));
        let about_origin = rigid(x, |xi| [0.0, xi, 0.0, 0.0, 1.0]);
        let centre_x = if m > 0.0 { t.dot(&(mass * &about_origin)) / m } else { 0.0 };
        let rz = rigid(x, |xi| [0.0, xi - centre_x, 0.0, 0.0, 1.0]);
        let ry = rigid(x, |xi| [0.0, 0.0, -(xi - centre_x), 1.0, 0.0]);
        MassProperties {
            mass: m,
            centre_x,
            polar: ry.dot(&(gyroscopic * &rz)),
            transverse: rz.dot(&(mass * &rz)),
        }
    }
}
