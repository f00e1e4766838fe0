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
use crate::math::{DMatrix, DVector, Quat, Vec3, quat_from_slice, quat_to_array};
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

/// One generalised coordinate of the linearised system: a flexible body's node DOF, or a
/// translation or small rotation of a rigid body (a housing, a sleeve).
///
/// A rigid body's coordinates are the displacement of its centre of mass and the small inertial
/// rotation φ that takes its initial orientation q₀ to q = exp(φ) q₀ (read back as the rotation
/// vector of q q₀⁻¹); their rates are the velocity and the inertial angular velocity. The
/// generalised forces are the force and the torque about the centre of mass (exact to first
/// order in φ, as everything linearised here).
#[derive(Clone, Debug, PartialEq)]
pub enum Dof {
    /// A DOF of a flexible-body node.
    Node {
        /// flexible body index
        flex: usize,
        /// node index
        node: usize,
        /// 0..5: u_x, u_y, u_z, θ_y, θ_z
        component: usize,
        /// index of q in the state vector
        state: usize,
        /// index of q̇ in the state vector
        state_rate: usize,
    },
    /// A DOF of a rigid body.
    Rigid {
        /// rigid body index
        body: usize,
        /// 0..6: u_x, u_y, u_z, θ_x, θ_y, θ_z (inertial axes)
        component: usize,
        /// offset of the body's 13 state entries
        offset: usize,
        /// the orientation the small rotations are measured from
        q0: Quat,
    },
}

/// Names of a rigid body's six analysis DOFs.
pub const RIGID_DOF_NAMES: [&str; 6] = ["u_x", "u_y", "u_z", "theta_x", "theta_y", "theta_z"];

impl Dof {
    /// The coordinate's value in state `y`.
    pub fn read(&self, y: &[f64]) -> f64 {
        match *self {
            Dof::Node { state, .. } => y[state],
            Dof::Rigid { component, offset, .. } if component < 3 => y[offset + component],
            Dof::Rigid { component, offset, q0, .. } => rotation_of(y, offset, &q0)[component - 3],
        }
    }

    /// Set the coordinate to `v` in state `y` (the body's other coordinates kept).
    pub fn write(&self, y: &mut [f64], v: f64) {
        match *self {
            Dof::Node { state, .. } => y[state] = v,
            Dof::Rigid { component, offset, .. } if component < 3 => y[offset + component] = v,
            Dof::Rigid { component, offset, q0, .. } => {
                let mut phi = rotation_of(y, offset, &q0);
                phi[component - 3] = v;
                let q = Quat::from_scaled_axis(phi) * q0;
                y[offset + 3..offset + 7].copy_from_slice(&quat_to_array(&q));
            }
        }
    }

    /// Set the coordinate's rate to `v` in state `y` (a rigid body's angular velocity in
    /// inertial axes; the state keeps it in body axes).
    pub fn write_rate(&self, y: &mut [f64], v: f64) {
        match *self {
            Dof::Node { state_rate, .. } => y[state_rate] = v,
            Dof::Rigid { component, offset, .. } if component < 3 => y[offset + 7 + component] = v,
            Dof::Rigid { component, offset, .. } => {
                let q = quat_from_slice(&y[offset + 3..offset + 7]);
                let mut w = q * Vec3::new(y[offset + 10], y[offset + 11], y[offset + 12]);
                w[component - 3] = v;
                let wb = q.inverse_transform_vector(&w);
                y[offset + 10..offset + 13].copy_from_slice(wb.as_slice());
            }
        }
    }

    /// The coordinate's rate in state `y`.
    pub fn read_rate(&self, y: &[f64]) -> f64 {
        match *self {
            Dof::Node { state_rate, .. } => y[state_rate],
            Dof::Rigid { component, offset, .. } if component < 3 => y[offset + 7 + component],
            Dof::Rigid { component, offset, .. } => {
                let q = quat_from_slice(&y[offset + 3..offset + 7]);
                (q * Vec3::new(y[offset + 10], y[offset + 11], y[offset + 12]))[component - 3]
            }
        }
    }

    /// `body.node.u_x` or `body.u_x`.
    pub fn label(&self, model: &Model) -> String {
        let s = &model.structure;
        match *self {
            Dof::Node { flex, node, component, .. } => {
                let f = &s.flex[flex];
                format!(
                    "{}.{}.{}",
                    f.name,
                    f.nodes[node].name,
                    crate::body::flexible::NODE_DOF_NAMES[component]
                )
            }
            Dof::Rigid { body, component, .. } => {
                format!("{}.{}", s.rigid[body].name, RIGID_DOF_NAMES[component])
            }
        }
    }

    /// (flexible body, node, component) of a node DOF.
    pub fn node(&self) -> Option<(usize, usize, usize)> {
        match *self {
            Dof::Node { flex, node, component, .. } => Some((flex, node, component)),
            Dof::Rigid { .. } => None,
        }
    }
}

/// The small inertial rotation of the rigid body at `offset` since `q0`.
fn rotation_of(y: &[f64], offset: usize, q0: &Quat) -> Vec3 {
    (quat_from_slice(&y[offset + 3..offset + 7]) * q0.inverse()).scaled_axis()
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

/// Every DOF an analysis may move: the free DOFs of every flexible body, then the six of every
/// rigid body (see [`analysis_dofs`] for the ones an analysis keeps). An error if the model has
/// no flexible body or nothing can move.
pub fn free_dofs(model: &Model) -> Result<Vec<Dof>, AnalysisError> {
    let s = &model.structure;
    // a spinning body's gyroscopic coupling is not in the linearisation (rigid bodies enter at
    // rest: housings, sleeves), so spinning ones are refused rather than analysed wrongly
    let spinning: Vec<_> = s
        .rigid
        .iter()
        .filter(|b| b.spinning || b.angular_velocity.norm() > 0.0)
        .take(5)
        .map(|b| format!("`{}`", b.name))
        .collect();
    if !spinning.is_empty() {
        return Err(AnalysisError::Unsupported(format!(
            "linearised analyses take free rigid bodies at rest only (housings, sleeves); this scene has spinning free rigid bodies: {} (model a rotor as a `shaft` or `rigid_shaft`)",
            spinning.join(", ")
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
            dofs.push(Dof::Node {
                flex: fi,
                node: i / NODE_DOFS,
                component: i % NODE_DOFS,
                state: o + i,
                state_rate: o + n + i,
            });
        }
    }
    for (bi, b) in s.rigid.iter().enumerate() {
        let offset = s.layout.rigid_offset[bi];
        for component in 0..6 {
            dofs.push(Dof::Rigid { body: bi, component, offset, q0: b.orientation });
        }
    }
    if dofs.is_empty() {
        return Err(AnalysisError::Unsupported("every DOF of the scene is fixed: nothing can move".into()));
    }
    Ok(dofs)
}

/// The DOFs the analyses work on: [`free_dofs`] less the directions of rigid bodies that nothing
/// holds and nothing loads at the start (a sleeve's spin about its axis: no element resists
/// it, so it stays where it starts). A rigid body that nothing holds in any direction, or that
/// is loaded along a direction nothing holds, is refused with those directions named. "Holds"
/// is judged at the start (the scene's initial state): a support that only engages after the
/// body has moved (a clearance) counts as none.
pub fn analysis_dofs(model: &mut Model) -> Result<Vec<Dof>, AnalysisError> {
    let all = free_dofs(model)?;
    if model.structure.rigid.is_empty() {
        return Ok(all);
    }
    let y = model.initial_state();
    let filter = model.elements_filter();
    model.set_element_filter(ElementFilter::NoExcitations);
    let n = all.len();
    let mut f0 = DVector::zeros(n);
    forces(model, 0.0, &y, &all, &mut f0);
    let rigid: Vec<usize> = (0..n).filter(|&k| matches!(all[k], Dof::Rigid { .. })).collect();
    // a direction is held when moving the body along it changes some force (its column of the
    // element stiffness, all DOFs' rows)
    let k_rigid = jacobian_columns(model, 0.0, &y, &all, &rigid);
    model.set_element_filter(filter);
    let scale = k_rigid.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let force_scale = f0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let mut keep = vec![true; n];
    let mut problems = Vec::new();
    for (bi, b) in model.structure.rigid.iter().enumerate() {
        let mine: Vec<usize> = (0..rigid.len())
            .filter(|&c| matches!(all[rigid[c]], Dof::Rigid { body, .. } if body == bi))
            .collect();
        let mut free = Vec::new();
        let mut loaded = Vec::new();
        for &c in &mine {
            let k = rigid[c];
            let held = k_rigid.column(c).iter().any(|v| v.abs() > 1e-9 * scale);
            if !held {
                let Dof::Rigid { component, .. } = all[k] else { unreachable!() };
                free.push(RIGID_DOF_NAMES[component]);
                if f0[k].abs() > 1e-9 * force_scale + 1e-12 {
                    loaded.push(format!(
                        "{} ({:.3e} {})",
                        RIGID_DOF_NAMES[component],
                        f0[k],
                        if component < 3 { "N" } else { "N m" }
                    ));
                }
                keep[k] = false;
            }
        }
        if free.len() == 6 {
            problems.push(format!("`{}` has no support at all (free in {})", b.name, free.join(", ")));
        } else if !loaded.is_empty() {
            problems.push(format!(
                "`{}` is loaded along directions nothing holds: {} (free in {})",
                b.name,
                loaded.join(", "),
                free.join(", ")
            ));
        }
    }
    if !problems.is_empty() {
        return Err(AnalysisError::Unsupported(format!(
            "rigid bodies the analyses cannot hold: {}; connect them (a `spring_damper`, a bearing's outer ring) in those directions",
            problems.join("; ")
        )));
    }
    Ok(all.into_iter().zip(keep).filter_map(|(d, k)| k.then_some(d)).collect())
}

/// Finite-difference step for coordinate values around `v`.
fn step(v: f64) -> f64 {
    1e-8 * v.abs().max(1e-3)
}

/// Element forces on the free DOFs (generalised forces of node DOFs; force and torque about the
/// centre of mass of rigid bodies).
fn forces(model: &mut Model, t: f64, y: &[f64], dofs: &[Dof], out: &mut DVector<f64>) {
    let loads = model.element_loads(t, y);
    for (k, d) in dofs.iter().enumerate() {
        out[k] = match *d {
            Dof::Node { flex, node, component, .. } => loads.flex[flex][node * NODE_DOFS + component],
            Dof::Rigid { body, component, .. } if component < 3 => loads.rigid[body].0[component],
            Dof::Rigid { body, component, .. } => loads.rigid[body].1[component - 3],
        };
    }
}

/// The bodies' internal (K, C_int) on the free DOFs (rigid bodies have none).
fn internal(model: &mut Model, t: f64, dofs: &[Dof]) -> (DMatrix<f64>, DMatrix<f64>) {
    let mats: Vec<_> = (0..model.structure.flex.len()).map(|i| model.internal_matrices(t, i)).collect();
    (restrict(dofs, |f| &mats[f].0), restrict(dofs, |f| &mats[f].1))
}

/// A matrix on the free node DOFs, from per-flexible-body matrices (bodies do not couple; rigid
/// bodies' rows and columns are zero).
fn restrict<'a>(dofs: &[Dof], of_body: impl Fn(usize) -> &'a DMatrix<f64>) -> DMatrix<f64> {
    let n = dofs.len();
    DMatrix::from_fn(n, n, |i, j| match (dofs[i].node(), dofs[j].node()) {
        (Some((fa, na, ca)), Some((fb, nb, cb))) if fa == fb => {
            of_body(fa)[(na * NODE_DOFS + ca, nb * NODE_DOFS + cb)]
        }
        _ => 0.0,
    })
}

/// Columns `cols` (indices into `dofs`) of the element part of K_eff (−∂f_el/∂q), by central
/// differences.
fn jacobian_columns(model: &mut Model, t: f64, y: &[f64], dofs: &[Dof], cols: &[usize]) -> DMatrix<f64> {
    let n = dofs.len();
    let mut k = DMatrix::zeros(n, cols.len());
    let mut yp = y.to_vec();
    let (mut fp, mut fm) = (DVector::zeros(n), DVector::zeros(n));
    for (c, &j) in cols.iter().enumerate() {
        let v = dofs[j].read(y);
        let h = step(v);
        dofs[j].write(&mut yp, v + h);
        forces(model, t, &yp, dofs, &mut fp);
        dofs[j].write(&mut yp, v - h);
        forces(model, t, &yp, dofs, &mut fm);
        yp.copy_from_slice(y);
        k.set_column(c, &((&fm - &fp) / (2.0 * h)));
    }
    k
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
    let all: Vec<usize> = (0..n).collect();
    let k = jacobian_columns(model, t, y, dofs, &all);
    let mut c = DMatrix::zeros(n, n);
    if rates {
        let mut yp = y.to_vec();
        let (mut fp, mut fm) = (DVector::zeros(n), DVector::zeros(n));
        for (j, dof) in dofs.iter().enumerate() {
            let v = dof.read_rate(y);
            let h = step(v);
            dof.write_rate(&mut yp, v + h);
            forces(model, t, &yp, dofs, &mut fp);
            dof.write_rate(&mut yp, v - h);
            forces(model, t, &yp, dofs, &mut fm);
            yp.copy_from_slice(y);
            c.set_column(j, &((&fm - &fp) / (2.0 * h)));
        }
    }
    (k, c)
}

/// Mass matrix on the free DOFs: the flexible bodies' M, and for rigid bodies m on the
/// translations and the inertia tensor in inertial axes (at orientation `y`) on the rotations.
fn free_mass(model: &Model, dofs: &[Dof], y: &[f64]) -> DMatrix<f64> {
    let s = &model.structure;
    let mut m = restrict(dofs, |f| &s.flex[f].mass);
    for (i, a) in dofs.iter().enumerate() {
        for (j, b) in dofs.iter().enumerate() {
            if let (
                Dof::Rigid { body, component: ca, offset, .. },
                Dof::Rigid { body: body_b, component: cb, .. },
            ) = (a, b)
                && body == body_b
            {
                let rb = &s.rigid[*body];
                m[(i, j)] = match (*ca < 3, *cb < 3) {
                    (true, true) if ca == cb => rb.mass,
                    (false, false) => {
                        let r = quat_from_slice(&y[offset + 3..offset + 7]).to_rotation_matrix();
                        (r.matrix() * rb.inertia * r.matrix().transpose())[(ca - 3, cb - 3)]
                    }
                    _ => 0.0,
                };
            }
        }
    }
    m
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
    Some(format!(
        "the stiffness is singular: the scene has a free rigid-body motion, largest in `{}`; add a support (or `fixed` DOFs) that holds it",
        dofs[j].label(model)
    ))
}

/// Static equilibrium at constant speed `omega` (excitations left out), by Newton with
/// backtracking, started by regularised steps while a loaded motion has no stiffness (bearings
/// with clearance). Converged when every residual force is below 1e-10 of the largest force in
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
    model.set_constant_speed(omega);
    let dofs = analysis_dofs(model)?;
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
        d.write_rate(&mut y, 0.0);
    }
    let (k_int, _) = internal(model, 0.0, dofs);
    let mut f_el = DVector::zeros(n);
    let eval = |model: &mut Model,
                y: &[f64],
                f_el: &mut DVector<f64>|
     -> Result<(DVector<f64>, f64), AnalysisError> {
        forces(model, 0.0, y, dofs, f_el);
        let q = DVector::from_fn(n, |i, _| if dofs[i].node().is_some() { dofs[i].read(y) } else { 0.0 });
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
    // the contact-aware start: while the stiffness is singular along a motion the load pushes
    // (a shaft on bearings with clearance starts with every ball in its gap), the step is the
    // regularised (K + μ I) dq = r, which moves the free motions by r/μ towards contact; μ
    // starts at 1e-6 of K's largest diagonal entry and halves after every full step (the
    // motion still free; down to 1e-4 of its start), so a gap closes in a few tens of steps.
    // A motion that never meets a stiffness (no support at all) ends as the singular error.
    let (mut mu, mut mu_min) = (0.0, 0.0);
    let mut singular: Option<String> = None;
    for _ in 0..100 {
        if r.iter().all(|v| v.abs() <= tol) {
            return Ok(y);
        }
        let (k_el, _) = element_jacobians(model, 0.0, &y, dofs, false);
        let k = &k_int + k_el;
        let null = describe_null_motion(&k, dofs, model);
        let unpushed = match &null {
            Some(_) if free_motions => step_without_free_motions(&k, &r, tol),
            _ => None,
        };
        let regularised = null.is_some() && unpushed.is_none();
        let dq = match (null, unpushed) {
            (None, _) => {
                k.lu().solve(&r).ok_or_else(|| AnalysisError::Singular("the stiffness is singular".into()))?
            }
            (Some(_), Some(dq)) => dq,
            (Some(msg), None) => {
                if singular.is_none() {
                    mu = 1e-6 * k.diagonal().amax().max(f64::MIN_POSITIVE);
                    mu_min = 1e-4 * mu;
                }
                singular = Some(msg);
                let kr = &k + DMatrix::identity(n, n) * mu;
                kr.lu()
                    .solve(&r)
                    .ok_or_else(|| AnalysisError::Singular("the stiffness is singular".into()))?
            }
        };
        if !regularised {
            singular = None;
        }
        // backtracking: accept the largest step (1, 1/2, ...) that does not increase |r|
        let r0 = r.norm();
        let mut step = 1.0;
        let y_old = y.clone();
        loop {
            for (k, d) in dofs.iter().enumerate() {
                d.write(&mut y, d.read(&y_old) + step * dq[k]);
            }
            let (r_new, tol_new) = eval(model, &y, &mut f_el)?;
            // a regularised step through a gap leaves |r| as it was (to rounding)
            let slack = if regularised { 1e-9 * r0 } else { 0.0 };
            if r_new.norm() <= r0 + slack || step < 1e-3 {
                r = r_new;
                tol = tol_new;
                break;
            }
            step *= 0.5;
        }
        if regularised {
            if step == 1.0 {
                mu = (0.5 * mu).max(mu_min);
            }
            continue;
        }
        if step * dq.amax() <= 1e-13 {
            return Ok(y);
        }
    }
    if let Some(msg) = singular {
        return Err(AnalysisError::Singular(msg));
    }
    Err(AnalysisError::NoEquilibrium(format!(
        "Newton did not converge in 100 iterations (largest residual force {:.3e} N or N m)",
        r.amax()
    )))
}

/// Linearise at constant speed `omega` about the static equilibrium.
pub fn linearize(model: &mut Model, omega: f64) -> Result<Linearization, AnalysisError> {
    let y = static_equilibrium(model, omega, false)?;
    let dofs = analysis_dofs(model)?;
    model.set_element_filter(ElementFilter::NoExcitations);
    let (k_el, c_el) = element_jacobians(model, 0.0, &y, &dofs, true);
    model.set_element_filter(ElementFilter::All);
    let (k_int, c_int) = internal(model, 0.0, &dofs);
    let (stiffness, damping) = (k_int + k_el, c_int + c_el);
    let mass = free_mass(model, &dofs, &y);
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
