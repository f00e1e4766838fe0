//! Classical fixed-step Runge–Kutta 4, with cubic Hermite dense output from the states and
//! derivatives at both ends of the step (the end derivative is the next step's first stage).

use super::{OdeSystem, SolverError, SolverState, Stats, check_limits, first_non_finite};

/// Fixed-step RK4.
#[derive(Debug)]
pub struct Rk4 {
    h: f64,
    t: f64,
    t_prev: f64,
    y: Vec<f64>,
    y_prev: Vec<f64>,
    f_prev: Vec<f64>,
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
    limits: Vec<f64>,
    stats: Stats,
}

impl Rk4 {
    /// Start at (t0, y0) with step h.
    pub fn new<S: OdeSystem>(
        sys: &mut S,
        t0: f64,
        y0: &[f64],
        h: f64,
        limits: Vec<f64>,
    ) -> Result<Self, SolverError> {
        assert!(h > 0.0, "RK4 step must be positive");
        let n = y0.len();
        let z = || vec![0.0; n];
        let mut s = Rk4 {
            h,
            t: t0,
            t_prev: t0,
            y: y0.to_vec(),
            y_prev: y0.to_vec(),
            f_prev: z(),
            k: [z(), z(), z(), z()],
            tmp: z(),
            limits,
            stats: Stats::default(),
        };
        check_limits(t0, &s.y, &s.limits)?;
        sys.rhs(t0, &s.y, &mut s.k[0]);
        s.stats.rhs_evaluations += 1;
        if let Some(i) = first_non_finite(&s.k[0]) {
            return Err(SolverError::NonFinite { t: t0, index: i });
        }
        s.f_prev.copy_from_slice(&s.k[0]);
        Ok(s)
    }
    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Start of the last step.
    pub fn t_prev(&self) -> f64 {
        self.t_prev
    }
    /// Current state.
    pub fn y(&self) -> &[f64] {
        &self.y
    }
    /// Counters.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Everything the next steps and the dense output depend on (a checkpoint).
    pub fn snapshot(&self) -> SolverState {
        SolverState {
            method: "rk4".into(),
            t: self.t,
            t_prev: self.t_prev,
            h: self.h,
            err_old: 0.0,
            rejected_last: false,
            non_finite: None,
            stats: self.stats,
            arrays: vec![self.y.clone(), self.y_prev.clone(), self.f_prev.clone(), self.k[0].clone()],
        }
    }

    /// Continue from a [`Rk4::snapshot`] of an integrator of the same system.
    pub fn restore(&mut self, s: &SolverState) -> Result<(), String> {
        s.check("rk4", 4, self.y.len())?;
        self.t = s.t;
        self.t_prev = s.t_prev;
        self.h = s.h;
        self.stats = s.stats;
        self.y.copy_from_slice(&s.arrays[0]);
        self.y_prev.copy_from_slice(&s.arrays[1]);
        self.f_prev.copy_from_slice(&s.arrays[2]);
        self.k[0].copy_from_slice(&s.arrays[3]);
        Ok(())
    }

    /// One step of size h (shortened to land on `t_end`).
    pub fn step<S: OdeSystem>(&mut self, sys: &mut S, t_end: f64) -> Result<(), SolverError> {
        let remaining = t_end - self.t;
        if remaining <= 0.0 {
            return Ok(());
        }
        let h = if self.h * 1.0001 >= remaining { remaining } else { self.h };
        let n = self.y.len();
        let t = self.t;
        self.y_prev.copy_from_slice(&self.y);
        self.f_prev.copy_from_slice(&self.k[0]);
        let [k1, k2, k3, k4] = &mut self.k;
        let (y, tmp) = (&self.y, &mut self.tmp);
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k1[i];
        }
        sys.rhs(t + 0.5 * h, tmp, k2);
        for i in 0..n {
            tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        sys.rhs(t + 0.5 * h, tmp, k3);
        for i in 0..n {
            tmp[i] = y[i] + h * k3[i];
        }
        sys.rhs(t + h, tmp, k4);
        for i in 0..n {
            self.y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        sys.project(&mut self.y);
        self.t_prev = t;
        self.t = if h == remaining { t_end } else { t + h };
        sys.rhs(self.t, &self.y, &mut self.k[0]);
        self.stats.rhs_evaluations += 4;
        self.stats.steps += 1;
        check_limits(self.t, &self.y, &self.limits)?;
        if let Some(i) = first_non_finite(&self.k[0]) {
            return Err(SolverError::NonFinite { t: self.t, index: i });
        }
        Ok(())
    }

    /// Cubic Hermite interpolation within the last step.
    pub fn dense(&self, t: f64, out: &mut [f64]) {
        let h = self.t - self.t_prev;
        if h <= 0.0 {
            out.copy_from_slice(&self.y);
            return;
        }
        let s = (t - self.t_prev) / h;
        let (h00, h10, h01, h11) = (
            2.0 * s.powi(3) - 3.0 * s * s + 1.0,
            s.powi(3) - 2.0 * s * s + s,
            -2.0 * s.powi(3) + 3.0 * s * s,
            s.powi(3) - s * s,
        );
        for i in 0..out.len() {
            out[i] =
                h00 * self.y_prev[i] + h10 * h * self.f_prev[i] + h01 * self.y[i] + h11 * h * self.k[0][i];
        }
    }
}
