//! Timoshenko shaft element with 5 DOF per node (u_x, u_y, u_z, θ_y, θ_z): bending in both
//! planes with shear deformation, rotary inertia and gyroscopic coupling (Nelson 1980;
//! Friswell, Penny, Garvey & Lees 2010, ch. 5), the axial bar for u_x, and the axial-force
//! (geometric) stiffness. The 8×8 bending matrices are those of physics-notes §6 in its textbook
//! DOF order [x, y, α, β] per node, which is raceway's [u_y, u_z, θ_y, θ_z] (DESIGN.md idea 3).

use super::Material;
use crate::math::DMatrix;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Shear coefficient κ of the section.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ShearModel {
    /// Cowper (1966), the ROSS default.
    #[default]
    Cowper,
    /// Hutchinson (2001).
    Hutchinson,
    /// No shear deformation (Euler–Bernoulli bending with rotary inertia), Φ = 0.
    None,
}

/// κ for a circular section of outer and inner diameter `od`, `id` (physics-notes §6).
pub fn shear_coefficient(model: ShearModel, nu: f64, od: f64, id: f64) -> f64 {
    match model {
        ShearModel::Cowper => {
            let m = id / od;
            let m2 = m * m;
            6.0 * (1.0 + nu) * (1.0 + m2).powi(2)
                / ((7.0 + 6.0 * nu) * (1.0 + m2).powi(2) + (20.0 + 12.0 * nu) * m2)
        }
        ShearModel::Hutchinson => {
            let (a, b) = (id, od);
            let (a2, b2) = (a * a, b * b);
            let (a4, b4) = (a2 * a2, b2 * b2);
            6.0 * (a2 + b2).powi(2) * (1.0 + nu).powi(2)
                / (7.0 * a4
                    + 34.0 * a2 * b2
                    + 7.0 * b4
                    + nu * (12.0 * a4 + 48.0 * a2 * b2 + 12.0 * b4)
                    + nu * nu * (4.0 * a4 + 16.0 * a2 * b2 + 4.0 * b4))
        }
        ShearModel::None => f64::INFINITY,
    }
}

/// The matrices of one shaft element, 10×10 in raceway's order (node 1's five DOF, then
/// node 2's). `gyroscopic` is per rad/s of spin; `axial_force_stiffness` per newton of axial
/// force P (tension positive).
#[derive(Clone, Debug)]
pub struct BeamElement {
    /// Consistent mass (translational + rotary inertia + axial bar).
    pub mass: DMatrix<f64>,
    /// Bending + axial stiffness.
    pub stiffness: DMatrix<f64>,
    /// Gyroscopic matrix G per unit spin speed.
    pub gyroscopic: DMatrix<f64>,
    /// Geometric stiffness per unit axial force.
    pub axial_force_stiffness: DMatrix<f64>,
    /// Shear parameter Φ = 12 E I / (κ G A L²).
    pub phi: f64,
}

/// Where the textbook 8×8 bending DOF [x1, y1, α1, β1, x2, y2, α2, β2] sit in the 10×10 element.
const BENDING: [usize; 8] = [1, 2, 3, 4, 6, 7, 8, 9];

/// An 8×8 matrix in the textbook DOF order.
pub type Textbook8 = [[f64; 8]; 8];

/// The 8×8 bending matrices in the textbook order: (M_T + M_R, K_B, G, K_P per newton), and Φ.
pub fn bending_matrices_textbook(
    length: f64,
    od: f64,
    id: f64,
    mat: &Material,
    shear: ShearModel,
) -> (Textbook8, Textbook8, Textbook8, Textbook8, f64) {
    let l = length;
    let a = PI / 4.0 * (od * od - id * id);
    let i = PI / 64.0 * (od.powi(4) - id.powi(4));
    let (e, rho) = (mat.youngs_modulus.value(), mat.density.value());
    let kappa = shear_coefficient(shear, mat.poisson_ratio, od, id);
    let phi = 12.0 * e * i / (kappa * mat.shear_modulus() * a * l * l);
    let p1 = 1.0 + phi;
    let (m1, m2, m3) = (
        156.0 + 294.0 * phi + 140.0 * phi * phi,
        (22.0 + 38.5 * phi + 17.5 * phi * phi) * l,
        54.0 + 126.0 * phi + 70.0 * phi * phi,
    );
    let (m4, m5, m6) = (
        (13.0 + 31.5 * phi + 17.5 * phi * phi) * l,
        (4.0 + 7.0 * phi + 3.5 * phi * phi) * l * l,
        (3.0 + 7.0 * phi + 3.5 * phi * phi) * l * l,
    );
    let ft = rho * a * l / (420.0 * p1 * p1);
    let mt = [
        [m1, 0.0, 0.0, m2, m3, 0.0, 0.0, -m4],
        [0.0, m1, -m2, 0.0, 0.0, m3, m4, 0.0],
        [0.0, -m2, m5, 0.0, 0.0, -m4, -m6, 0.0],
        [m2, 0.0, 0.0, m5, m4, 0.0, 0.0, -m6],
        [m3, 0.0, 0.0, m4, m1, 0.0, 0.0, -m2],
        [0.0, m3, -m4, 0.0, 0.0, m1, m2, 0.0],
        [0.0, m4, -m6, 0.0, 0.0, m2, m5, 0.0],
        [-m4, 0.0, 0.0, -m6, -m2, 0.0, 0.0, m5],
    ];
    // The rotary-inertia, bending, gyroscopic and axial-force matrices share sign patterns.
    let pattern_r = |c1: f64, c2: f64, c3: f64, c4: f64| {
        [
            [c1, 0.0, 0.0, c2, -c1, 0.0, 0.0, c2],
            [0.0, c1, -c2, 0.0, 0.0, -c1, -c2, 0.0],
            [0.0, -c2, c3, 0.0, 0.0, c2, c4, 0.0],
            [c2, 0.0, 0.0, c3, -c2, 0.0, 0.0, c4],
            [-c1, 0.0, 0.0, -c2, c1, 0.0, 0.0, -c2],
            [0.0, -c1, c2, 0.0, 0.0, c1, c2, 0.0],
            [0.0, -c2, c4, 0.0, 0.0, c2, c3, 0.0],
            [c2, 0.0, 0.0, c4, -c2, 0.0, 0.0, c3],
        ]
    };
    let (r1, r2, r3, r4) = (
        36.0,
        (3.0 - 15.0 * phi) * l,
        (4.0 + 5.0 * phi + 10.0 * phi * phi) * l * l,
        (-1.0 - 5.0 * phi + 5.0 * phi * phi) * l * l,
    );
    let mr = pattern_r(r1, r2, r3, r4);
    let fr = rho * i / (30.0 * l * p1 * p1);
    let kb = pattern_r(12.0, 6.0 * l, (4.0 + phi) * l * l, (2.0 - phi) * l * l);
    let fk = e * i / (l.powi(3) * p1);
    let kp = pattern_r(
        36.0 + 60.0 * phi + 30.0 * phi * phi,
        3.0 * l,
        (4.0 + 5.0 * phi + 2.5 * phi * phi) * l * l,
        -(1.0 + 5.0 * phi + 2.5 * phi * phi) * l * l,
    );
    let fp = 1.0 / (30.0 * l * p1 * p1);
    let (g1, g2, g3, g4) = (r1, r2, r3, r4);
    let g = [
        [0.0, g1, -g2, 0.0, 0.0, -g1, -g2, 0.0],
        [-g1, 0.0, 0.0, -g2, g1, 0.0, 0.0, -g2],
        [g2, 0.0, 0.0, g3, -g2, 0.0, 0.0, g4],
        [0.0, g2, -g3, 0.0, 0.0, -g2, -g4, 0.0],
        [0.0, -g1, g2, 0.0, 0.0, g1, g2, 0.0],
        [g1, 0.0, 0.0, g2, -g1, 0.0, 0.0, g2],
        [g2, 0.0, 0.0, g4, -g2, 0.0, 0.0, g3],
        [0.0, g2, -g4, 0.0, 0.0, -g2, -g3, 0.0],
    ];
    let fg = rho * i / (15.0 * l * p1 * p1);
    let mut m = [[0.0; 8]; 8];
    let mut k = [[0.0; 8]; 8];
    let mut gm = [[0.0; 8]; 8];
    let mut kpm = [[0.0; 8]; 8];
    for r in 0..8 {
        for c in 0..8 {
            m[r][c] = ft * mt[r][c] + fr * mr[r][c];
            k[r][c] = fk * kb[r][c];
            gm[r][c] = fg * g[r][c];
            kpm[r][c] = fp * kp[r][c];
        }
    }
    (m, k, gm, kpm, phi)
}

impl BeamElement {
    /// A uniform circular shaft element of length `length`, outer/inner diameter `od`, `id`.
    pub fn new(length: f64, od: f64, id: f64, mat: &Material, shear: ShearModel) -> Self {
        let (m8, k8, g8, kp8, phi) = bending_matrices_textbook(length, od, id, mat, shear);
        let mut mass = DMatrix::zeros(10, 10);
        let mut stiffness = DMatrix::zeros(10, 10);
        let mut gyroscopic = DMatrix::zeros(10, 10);
        let mut axial_force_stiffness = DMatrix::zeros(10, 10);
        for r in 0..8 {
            for c in 0..8 {
                let at = (BENDING[r], BENDING[c]);
                mass[at] = m8[r][c];
                stiffness[at] = k8[r][c];
                gyroscopic[at] = g8[r][c];
                axial_force_stiffness[at] = kp8[r][c];
            }
        }
        // Axial bar on u_x: consistent mass ρAL/6 [[2, 1], [1, 2]], stiffness EA/L [[1, −1], [−1, 1]].
        let a = PI / 4.0 * (od * od - id * id);
        let (ma, ka) = (mat.density.value() * a * length / 6.0, mat.youngs_modulus.value() * a / length);
        for (r, c, mv, kv) in [(0, 0, 2.0, 1.0), (0, 5, 1.0, -1.0), (5, 0, 1.0, -1.0), (5, 5, 2.0, 1.0)] {
            mass[(r, c)] = ma * mv;
            stiffness[(r, c)] = ka * kv;
        }
        BeamElement { mass, stiffness, gyroscopic, axial_force_stiffness, phi }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// physics-notes §6 test vector (checks/rotor_fe.py): L = 0.05 m, d = 0.05 m, E = 208 GPa,
    /// ν = 0.3, ρ = 7800, Cowper κ = 0.88636 → Φ = 2.2000. Tolerance: 6 significant digits.
    #[test]
    fn element_matrices_match_the_test_vector() {
        let mat = Material::new(208e9, 0.3, 7800.0);
        let (m, k, g, _, phi) = bending_matrices_textbook(0.05, 0.05, 0.0, &mat, ShearModel::Cowper);
        let close = |a: f64, b: f64| (a - b).abs() <= 5e-7 * b.abs();
        assert!((phi - 2.2000).abs() < 5e-5, "Φ = {phi}");
        for (got, want, what) in [
            (m[0][0], 2.691958e-1, "M[0,0]"),
            (m[0][3], 1.470259e-3, "M[0,3]"),
            (m[3][3], 4.086946e-5, "M[3,3]"),
            (m[0][4], 1.136858e-1, "M[0,4]"),
            (k[0][0], 1.914408e9, "K[0,0]"),
            (k[0][3], 4.786020e7, "K[0,3]"),
            (k[3][3], 2.472777e6, "K[3,3]"),
            (k[3][7], -7.976700e4, "K[3,7]"),
            (g[0][1], 1.121723e-2, "G[0,1]"),
            (g[2][3], 4.938699e-5, "G[2,3]"),
            (g[2][0], -4.673848e-4, "G[2,0]"),
        ] {
            assert!(close(got, want), "{what} = {got:.7e}, test vector {want:.7e}");
        }
        // the x-translation entries sum to ρAL = 0.765763 kg (rotary inertia adds nothing there)
        let total = m[0][0] + m[0][4] + m[4][0] + m[4][4];
        assert!((total - 0.765763).abs() < 1e-6, "Σ M_x = {total}");
    }

    #[test]
    fn shear_coefficients_match_the_notes() {
        assert!((shear_coefficient(ShearModel::Cowper, 0.3, 1.0, 0.0) - 0.88636).abs() < 1e-5);
        assert!((shear_coefficient(ShearModel::Hutchinson, 0.3, 1.0, 0.0) - 0.92518).abs() < 1e-5);
        let mat = Material::new(208e9, 0.3, 7800.0);
        let (.., phi) = bending_matrices_textbook(0.05, 0.05, 0.0, &mat, ShearModel::Hutchinson);
        assert!((phi - 2.10769).abs() < 1e-5, "Hutchinson Φ = {phi}");
    }

    #[test]
    fn element_matrices_are_symmetric_and_gyroscopic_is_skew() {
        let mat = Material::new(208e9, 0.3, 7800.0);
        let e = BeamElement::new(0.04, 0.05, 0.02, &mat, ShearModel::Cowper);
        assert!((&e.mass - e.mass.transpose()).abs().max() < 1e-15 * e.mass.abs().max());
        assert!((&e.stiffness - e.stiffness.transpose()).abs().max() < 1e-15 * e.stiffness.abs().max());
        assert!((&e.gyroscopic + e.gyroscopic.transpose()).abs().max() < 1e-15 * e.gyroscopic.abs().max());
        // rigid translation in y and rigid axial motion carry no strain
        let mut ty = crate::math::DVector::zeros(10);
        ty[1] = 1.0;
        ty[6] = 1.0;
        assert!((&e.stiffness * &ty).norm() < 1e-6 * e.stiffness.abs().max());
        let mut tx = crate::math::DVector::zeros(10);
        tx[0] = 1.0;
        tx[5] = 1.0;
        assert!((&e.stiffness * &tx).norm() < 1e-6 * e.stiffness.abs().max());
        // total translational mass in y equals ρAL
        let total: f64 = [1, 6].iter().flat_map(|&r| [1, 6].map(|c| e.mass[(r, c)])).sum();
        let rho_al = 7800.0 * PI / 4.0 * (0.05f64.powi(2) - 0.02f64.powi(2)) * 0.04;
        assert!((total - rho_al).abs() < 1e-12 * rho_al, "{total} vs {rho_al}");
    }
}
