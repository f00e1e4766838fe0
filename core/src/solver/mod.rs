//! Time integration.
//!
//! - [`Dopri5`]: the explicit Dormand–Prince 5(4) pair (Dormand & Prince 1980) with the PI step
//!   control and the 4th-order continuous extension of Hairer, Nørsett & Wanner, *Solving
//!   Ordinary Differential Equations I*, §II.4–II.6. The error norm is the largest (max norm) of each
//!   entry's error over atol_i + rtol·max(|y_i|, |y_new,i|), with a per-entry absolute tolerance chosen
//!   by the entry's kind (length, angle, speed, spin speed).
//! - [`Rk4`]: classical fixed-step Runge–Kutta 4 with cubic Hermite dense output.
//!
//! Both stop with a [`SolverError`] that names the state entry at fault: a non-finite
//! derivative, a step below the floor, or a state beyond its blow-up limit.

// The kernels index several arrays in lockstep; index loops read clearer than zips there.
#[allow(clippy::needless_range_loop)]
mod dopri5;
#[allow(clippy::needless_range_loop)]
mod rk4;

pub use dopri5::{Dopri5, Dopri5Options};
pub use rk4::Rk4;

use std::fmt;

/// A first-order system y' = f(t, y).
pub trait OdeSystem {
    /// Write f(t, y) into `dy`.
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]);
    /// Project an accepted state back onto its constraints (unit quaternions).
    fn project(&mut self, _y: &mut [f64]) {}
}

impl OdeSystem for crate::model::Model {
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        crate::model::Model::rhs(self, t, y, dy)
    }
    fn project(&mut self, y: &mut [f64]) {
        crate::model::Model::project(self, y)
    }
}

/// Counters of an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
}

/// An integrator's complete state at a step boundary (a checkpoint): restoring it into an
/// integrator of the same system makes the following steps bit-identical to an uninterrupted
/// integration. `arrays` are the method's vectors, each as long as the state.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverState {
    /// `dopri5` or `rk4`.
    pub method: String,
    /// Time reached.
    pub t: f64,
    /// Start of the last step (dense output).
    pub t_prev: f64,
    /// Step size the next step tries.
    pub h: f64,
    /// PI controller memory (dopri5).
    pub err_old: f64,
    /// Whether the last attempt was rejected (dopri5).
    pub rejected_last: bool,
    /// Entry found non-finite by the last rejected attempt (dopri5).
    pub non_finite: Option<usize>,
    /// Counters.
    pub stats: Stats,
    /// The method's vectors (state, stages, dense-output coefficients).
    pub arrays: Vec<Vec<f64>>,
}

impl SolverState {
    fn check(&self, method: &str, arrays: usize, n: usize) -> Result<(), String> {
        if self.method != method {
            return Err(format!(
                "the checkpoint is of a {} integration, this run uses {method}",
                self.method
            ));
        }
        if self.arrays.len() != arrays || self.arrays.iter().any(|a| a.len() != n) {
            return Err(format!("the checkpoint's state does not have this model's {n} entries"));
        }
        Ok(())
    }
}

/// Why an integration stopped early. `index` is the state entry at fault.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverError {
    /// The derivative (or the state) became NaN or infinite.
    NonFinite {
        /// time of the last accepted state
        t: f64,
        /// entry whose derivative is not finite
        index: usize,
    },
    /// The step size fell below the floor.
    StepTooSmall {
        /// time
        t: f64,
        /// step tried
        h: f64,
        /// entry with the largest scaled error
        index: usize,
    },
    /// An entry exceeded its blow-up limit.
    BlowUp {
        /// time
        t: f64,
        /// entry
        index: usize,
        /// its value
        value: f64,
        /// the limit
        limit: f64,
    },
}

impl SolverError {
    /// The entry at fault.
    pub fn index(&self) -> usize {
        match *self {
            SolverError::NonFinite { index, .. }
            | SolverError::StepTooSmall { index, .. }
            | SolverError::BlowUp { index, .. } => index,
        }
    }
    /// Describe the failure, naming the entry with `names`.
    pub fn describe(&self, names: &[String], units: &[&str]) -> String {
        let name = |i: usize| names.get(i).cloned().unwrap_or_else(|| format!("state[{i}]"));
        let unit = |i: usize| units.get(i).copied().unwrap_or("");
        match *self {
            SolverError::NonFinite { t, index } => format!(
                "at t = {t:.6e} s the derivative of `{}` is not finite (NaN or infinite)",
                name(index)
            ),
            SolverError::StepTooSmall { t, h, index } => format!(
                "at t = {t:.6e} s the step size fell to {h:.3e} s, below the floor; the largest error is in `{}` (a stiff or discontinuous force there?)",
                name(index)
            ),
            SolverError::BlowUp { t, index, value, limit } => {
                format!(
                    "at t = {t:.6e} s the state blew up: `{}` = {value:.4e} {u} exceeds the limit {limit:.4e} {u}",
                    name(index),
                    u = unit(index)
                )
            }
        }
    }
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe(&[], &[]))
    }
}
impl std::error::Error for SolverError {}

/// Either integrator behind one interface.
#[derive(Debug)]
pub enum Integrator {
    /// adaptive
    Dopri5(Box<Dopri5>),
    /// fixed step
    Rk4(Box<Rk4>),
}

impl Integrator {
    /// Advance by one accepted step, not past `t_end`.
    pub fn step<S: OdeSystem>(&mut self, sys: &mut S, t_end: f64) -> Result<(), SolverError> {
        match self {
            Integrator::Dopri5(i) => i.step(sys, t_end),
            Integrator::Rk4(i) => i.step(sys, t_end),
        }
    }
    /// Current time.
    pub fn t(&self) -> f64 {
        match self {
            Integrator::Dopri5(i) => i.t(),
            Integrator::Rk4(i) => i.t(),
        }
    }
    /// Start of the last step.
    pub fn t_prev(&self) -> f64 {
        match self {
            Integrator::Dopri5(i) => i.t_prev(),
            Integrator::Rk4(i) => i.t_prev(),
        }
    }
    /// Current state.
    pub fn y(&self) -> &[f64] {
        match self {
            Integrator::Dopri5(i) => i.y(),
            Integrator::Rk4(i) => i.y(),
        }
    }
    /// Interpolate the state at `t` within the last step.
    pub fn dense(&self, t: f64, out: &mut [f64]) {
        match self {
            Integrator::Dopri5(i) => i.dense(t, out),
            Integrator::Rk4(i) => i.dense(t, out),
        }
    }
    /// Counters.
    pub fn stats(&self) -> Stats {
        match self {
            Integrator::Dopri5(i) => i.stats(),
            Integrator::Rk4(i) => i.stats(),
        }
    }
    /// The integrator's state at its last step (a checkpoint).
    pub fn snapshot(&self) -> SolverState {
        match self {
            Integrator::Dopri5(i) => i.snapshot(),
            Integrator::Rk4(i) => i.snapshot(),
        }
    }
    /// Continue from a snapshot of an integrator of the same system and method.
    ///
    /// # Errors
    /// The snapshot is of another method or another state length.
    pub fn restore(&mut self, s: &SolverState) -> Result<(), String> {
        match self {
            Integrator::Dopri5(i) => i.restore(s),
            Integrator::Rk4(i) => i.restore(s),
        }
    }
    /// The `count` fastest-varying entries relative to their tolerance (dopri5; rk4 has no
    /// tolerances and reports none).
    pub fn fastest_entries(&self, count: usize) -> Vec<usize> {
        match self {
            Integrator::Dopri5(i) => i.fastest_entries(count),
            Integrator::Rk4(_) => Vec::new(),
        }
    }
}

/// Check an accepted state against blow-up limits.
pub(crate) fn check_limits(t: f64, y: &[f64], limits: &[f64]) -> Result<(), SolverError> {
    for (i, (v, l)) in y.iter().zip(limits).enumerate() {
        if !v.is_finite() {
            return Err(SolverError::NonFinite { t, index: i });
        }
        if v.abs() > *l {
            return Err(SolverError::BlowUp { t, index: i, value: *v, limit: *l });
        }
    }
    Ok(())
}

/// First entry that is not finite.
pub(crate) fn first_non_finite(v: &[f64]) -> Option<usize> {
    v.iter().position(|x| !x.is_finite())
}
