//! The operating point and the linearisation every rotordynamic analysis starts from.
//!
//! At a constant spin speed Ω (every speed profile of the model set to Ω), the static
//! equilibrium q₀ makes the generalised forces f(q₀, q̇ = 0) of every flexible body vanish on
//! its free DOFs, excitations left out (Newton). Around it
//!
//!   M q̈ + C_eff q̇ + K_eff q = F̂ e^{iΩt},   K_eff = −∂f/∂q,  C_eff = −∂f/∂q̇ (C + ΩG + elements),
//!
//! where the bodies' own linear terms (K, C + ΩG, attached gyroscopics) are taken as they are
//! and the force elements' contributions by central differences of their loads
//! (`Model::element_forces`). That includes every element — linear bearings now, ball bearings
//! at their operating point later — with no special code, is exact up to rounding for linear
//! elements, and keeps M⁻¹ out of K_eff and C_eff.

use crate::body::NODE_DOFS;
use crate::math::{DMatrix, DVector};
use crate::model::{ElementFilter, Model};

/// Why an analysis cannot run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The model has no flexible body, or has free rigid bodies.
    #[error("{0}")]
    Unsupported(String),
    /// Newton did not find the static equilibrium.
    #[error("static equilibrium not found: {0}")]
    NoEquilibrium(String),
    /// A linear solve failed.
    #[error("{0}")]
    Singular(String),
}

/// One generalised coordinate of a flexible body.
#[derive(Clone, Debug, PartialEq)]
pub struct Dof {
    /// flexible body index
    pub flex: usize,
    /// node index
    pub node: usize,
    /// 0..5: u_x, u_y, u_z, θ_y, θ_z
    pub component: usize,
    /// index of q in the state vector
    pub state: usize,
    /// index of q̇ in the state vector
    pub state_rate: usize,
}

/// The linearised system at an operating point, on the free DOFs.
#[derive(Clone, Debug)]
pub struct Linearization {
    /// Spin speed (rad/s).
    pub speed: f64,
    /// Free DOFs, in order.
    pub dofs: Vec<Dof>,
    /// The operating point (full state).
    pub state: Vec<f64>,
    /// Mass matrix M.
    pub mass: DMatrix<f64>,
    /// Effective stiffness K_eff = −∂f/∂q.
    pub stiffness: DMatrix<f64>,
    /// Effective damping C_eff = −∂f/∂q̇ (includes Ω G).
    pub damping: DMatrix<f64>,
}

/// The free DOFs of every flexible body; an error if the model has free rigid bodies.
pub fn free_dofs(model: &Model) -> Result<Vec<Dof>, AnalysisError> {
    let s = &model.structure;
    if !s.rigid.is_empty() {
        let names: Vec<_> = s.rigid.iter().take(5).map(|b| format!("`{}`", b.name)).collect();
        return Err(AnalysisError::Unsupported(format!(
            "linearised analyses work on flexible bodies (rotors) only; this scene has free rigid bodies: {}",
            names.join(", ")
        )));
    }
    if s.flex.is_empty() {
        return Err(AnalysisError::Unsupported(
            "the scene has no flexible body (no `shaft` or `linear_flexible_body`)".into(),
        ));
    }
    let mut dofs = Vec::new();
    for (fi, f) in s.flex.iter().enumerate() {
        let o = s.layout.flex_offset[fi];
        let n = f.dofs();
        for i in f.free_dofs() {
            dofs.push(Dof {
                flex: fi,
                node: i / NODE_DOFS,
                component: i % NODE_DOFS,
                state: o + i,
                state_rate: o + n + i,
            });
        }
    }
    if dofs.is_empty() {
        return Err(AnalysisError::Unsupported("every DOF of the scene is fixed: nothing can move".into()));
    }
    Ok(dofs)
}

/// Finite-difference step for coordinate values around `v`.
fn step(v: f64) -> f64 {
    1e-8 * v.abs().max(1e-3)
}

/// Element forces on the free DOFs.
fn forces(model: &mut Model, t: f64, y: &[f64], dofs: &[Dof], out: &mut DVector<f64>) {
    let f = model.element_forces(t, y);
    for (k, d) in dofs.iter().enumerate() {
        out[k] = f[d.flex][d.node * NODE_DOFS + d.component];
    }
}

/// The bodies' internal (K, C_int) on the free DOFs.
fn internal(model: &mut Model, t: f64, dofs: &[Dof]) -> (DMatrix<f64>, DMatrix<f64>) {
    let mats: Vec<_> = (0..model.structure.flex.len()).map(|i| model.internal_matrices(t, i)).collect();
    (restrict(dofs, |f| &mats[f].0), restrict(dofs, |f| &mats[f].1))
}

/// A matrix on the free DOFs, from per-flexible-body matrices (bodies do not couple).
fn restrict<'a>(dofs: &[Dof], of_body: impl Fn(usize) -> &'a DMatrix<f64>) -> DMatrix<f64> {
    let n = dofs.len();
    DMatrix::from_fn(n, n, |i, j| {
        let (a, b) = (&dofs[i], &dofs[j]);
        if a.flex != b.flex {
            return 0.0;
        }
        of_body(a.flex)[(a.node * NODE_DOFS + a.component, b.node * NODE_DOFS + b.component)]
    })
}

/// The element part of K_eff (−∂f_el/∂q), and of C_eff (−∂f_el/∂q̇) when `rates`.
fn element_jacobians(
    model: &mut Model,
    t: f64,
    y: &[f64],
    dofs: &[Dof],
    rates: bool,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = dofs.len();
    let mut k = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    let mut yp = y.to_vec();
    let (mut fp, mut fm) = (DVector::zeros(n), DVector::zeros(n));
    for (j, dof) in dofs.iter().enumerate() {
        let columns: &mut [(usize, &mut DMatrix<f64>)] = if rates {
            &mut [(dof.state, &mut k), (dof.state_rate, &mut c)]
        } else {
            &mut [(dof.state, &mut k)]
        };
        for (idx, target) in columns.iter_mut() {
            let idx = *idx;
            let h = step(y[idx]);
            yp[idx] = y[idx] + h;
            forces(model, t, &yp, dofs, &mut fp);
            yp[idx] = y[idx] - h;
            forces(model, t, &yp, dofs, &mut fm);
            yp[idx] = y[idx];
            target.set_column(j, &((&fm - &fp) / (2.0 * h)));
        }
    }
    (k, c)
}

/// Mass matrix on the free DOFs.
fn free_mass(model: &Model, dofs: &[Dof]) -> DMatrix<f64> {
    restrict(dofs, |f| &model.structure.flex[f].mass)
}

/// Names a free motion: the DOF where a null vector of the stiffness is largest.
fn describe_null_motion(k: &DMatrix<f64>, dofs: &[Dof], model: &Model) -> Option<String> {
    let svd = k.clone().svd(false, true);
    let smax = svd.singular_values.max();
    let (imin, smin) = svd
        .singular_values
        .iter()
        .enumerate()
        .fold((0, f64::INFINITY), |a, (i, v)| if *v < a.1 { (i, *v) } else { a });
    if smin > 1e-11 * smax {
        return None;
    }
    let vt = svd.v_t.as_ref()?;
    let row = vt.row(imin);
    let (j, _) =
        row.iter().enumerate().fold((0, 0.0f64), |a, (j, v)| if v.abs() > a.1 { (j, v.abs()) } else { a });
    let d = &dofs[j];
    let f = &model.structure.flex[d.flex];
    Some(format!(
        "the stiffness is singular: the scene has a free rigid-body motion, largest in `{}.{}.{}`; add a support (or `fixed` DOFs) that holds it",
        f.name,
        f.nodes[d.node].name,
        crate::body::flexible::NODE_DOF_NAMES[d.component]
    ))
}

/// Static equilibrium at constant speed `omega` (excitations left out), by Newton with
/// backtracking. Converged when every residual force is below 1e-10 of the largest force in
/// play (element loads, K q) plus 1e-9 N, or the Newton step is below 1e-13 m (rad).
///
/// With `determined`, a singular stiffness is an error even when the unloaded state already is
/// in equilibrium (a static deflection of a rotor free to slide is undetermined); without it (the
/// operating point of a modal analysis) free motions that no load pushes are accepted and left
/// where they start: a free-free rotor at rest, a rotor on lateral supports under gravity with no
/// `u_x` held.
pub fn static_equilibrium(
    model: &mut Model,
    omega: f64,
    determined: bool,
) -> Result<Vec<f64>, AnalysisError> {
    let dofs = free_dofs(model)?;
    model.set_constant_speed(omega);
    model.set_element_filter(ElementFilter::NoExcitations);
    let mut result = newton(model, &dofs, !determined);
    if determined && let Ok(y) = &result {
        let (k_int, _) = internal(model, 0.0, &dofs);
        let (k_el, _) = element_jacobians(model, 0.0, y, &dofs, false);
        if let Some(msg) = describe_null_motion(&(k_int + k_el), &dofs, model) {
            result = Err(AnalysisError::Singular(msg));
        }
    }
    model.set_element_filter(ElementFilter::All);
    result
}

/// The Newton step K dq = r when K is singular: on the motions K resists, with no move along the
/// free ones; `None` when r pushes along a free motion, for then no equilibrium exists.
fn step_without_free_motions(k: &DMatrix<f64>, r: &DVector<f64>, tol: f64) -> Option<DVector<f64>> {
    let svd = k.clone().svd(true, true);
    let (u, vt) = (svd.u.as_ref()?, svd.v_t.as_ref()?);
    let smax = svd.singular_values.max();
    let mut dq = DVector::zeros(r.len());
    let mut pushed = 0.0;
    for (i, &sv) in svd.singular_values.iter().enumerate() {
        let along = u.column(i).dot(r);
        if sv > 1e-11 * smax {
            dq += vt.row(i).transpose() * (along / sv);
        } else {
            pushed += along * along;
        }
    }
    // the null vectors come from an SVD of a matrix whose entries span many decades, so a load
    // that does not push a free motion still projects on them at rounding level (1e-9 of |r|
    // seen); a load that does push one projects at the order of |r|
    (pushed.sqrt() <= 1e-6 * r.norm() + tol * (r.len() as f64).sqrt()).then_some(dq)
}

/// Newton on the free DOFs. With `free_motions`, a stiffness singular only along motions no load
/// pushes (a rotor on lateral supports free to slide axially, under gravity) is solved on the
/// motions it resists; those free motions are the modal analysis' rigid-body roots.
fn newton(model: &mut Model, dofs: &[Dof], free_motions: bool) -> Result<Vec<f64>, AnalysisError> {
    let n = dofs.len();
    let mut y = model.initial_state();
    for d in dofs {
        y[d.state_rate] = 0.0;
    }
    let (k_int, _) = internal(model, 0.0, dofs);
    let mut f_el = DVector::zeros(n);
    let eval = |model: &mut Model,
                y: &[f64],
                f_el: &mut DVector<f64>|
     -> Result<(DVector<f64>, f64), AnalysisError> {
        forces(model, 0.0, y, dofs, f_el);
        let q = DVector::from_fn(n, |i, _| y[dofs[i].state]);
        let kq = &k_int * &q;
        let r = &*f_el - &kq;
        if r.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::NoEquilibrium(
                "a force became NaN or infinite during the Newton iterations".into(),
            ));
        }
        let scale = f_el.iter().chain(kq.iter()).fold(0.0f64, |a, v| a.max(v.abs()));
        Ok((r, 1e-10 * scale + 1e-9))
    };
    let (mut r, mut tol) = eval(model, &y, &mut f_el)?;
    for _ in 0..60 {
        if r.iter().all(|v| v.abs() <= tol) {
            return Ok(y);
        }
        let (k_el, _) = element_jacobians(model, 0.0, &y, dofs, false);
        let k = &k_int + k_el;
        let dq = match describe_null_motion(&k, dofs, model) {
            None => {
                k.lu().solve(&r).ok_or_else(|| AnalysisError::Singular("the stiffness is singular".into()))?
            }
            Some(msg) if free_motions => {
                step_without_free_motions(&k, &r, tol).ok_or(AnalysisError::Singular(msg))?
            }
            Some(msg) => return Err(AnalysisError::Singular(msg)),
        };
        // backtracking: accept the largest step (1, 1/2, ...) that does not increase |r|
        let r0 = r.norm();
        let mut step = 1.0;
        let y_old = y.clone();
        loop {
            for (k, d) in dofs.iter().enumerate() {
                y[d.state] = y_old[d.state] + step * dq[k];
            }
            let (r_new, tol_new) = eval(model, &y, &mut f_el)?;
            if r_new.norm() <= r0 || step < 1e-3 {
                r = r_new;
                tol = tol_new;
                break;
            }
            step *= 0.5;
        }
        if step * dq.amax() <= 1e-13 {
            return Ok(y);
        }
    }
    Err(AnalysisError::NoEquilibrium(format!(
        "Newton did not converge in 60 iterations (largest residual force {:.3e} N or N m)",
        r.amax()
    )))
}

/// Linearise at constant speed `omega` about the static equilibrium.
pub fn linearize(model: &mut Model, omega: f64) -> Result<Linearization, AnalysisError> {
    let y = static_equilibrium(model, omega, false)?;
    let dofs = free_dofs(model)?;
    model.set_element_filter(ElementFilter::NoExcitations);
    let (k_el, c_el) = element_jacobians(model, 0.0, &y, &dofs, true);
    model.set_element_filter(ElementFilter::All);
    let (k_int, c_int) = internal(model, 0.0, &dofs);
    let (stiffness, damping) = (k_int + k_el, c_int + c_el);
    let mass = free_mass(model, &dofs);
    Ok(Linearization { speed: omega, dofs, state: y, mass, stiffness, damping })
}

/// Complex amplitude F̂ of the excitations' generalised forces at 1× speed, so that the
/// excitation is Re(F̂ e^{iΩt}): F̂ = F(0) − i·F(π/(2Ω)).
pub fn harmonic_excitation(model: &mut Model, lin: &Linearization) -> DVector<nalgebra::Complex<f64>> {
    let n = lin.dofs.len();
    let (mut f0, mut f1, mut base0, mut base1) =
        (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
    let quarter = if lin.speed != 0.0 { std::f64::consts::FRAC_PI_2 / lin.speed } else { 0.0 };
    model.set_element_filter(ElementFilter::NoExcitations);
    forces(model, 0.0, &lin.state, &lin.dofs, &mut base0);
    forces(model, quarter, &lin.state, &lin.dofs, &mut base1);
    model.set_element_filter(ElementFilter::All);
    forces(model, 0.0, &lin.state, &lin.dofs, &mut f0);
    forces(model, quarter, &lin.state, &lin.dofs, &mut f1);
    DVector::from_fn(n, |k, _| nalgebra::Complex::new(f0[k] - base0[k], -(f1[k] - base1[k])))
}
