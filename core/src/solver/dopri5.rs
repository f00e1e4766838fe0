//! Dormand–Prince 5(4) with PI step-size control and dense output (Hairer–Nørsett–Wanner,
//! Solving ODEs I, §II.4 and the DOPRI5 code's continuous extension of order 4).

use super::{OdeSystem, SolverError, SolverState, Stats, check_limits, first_non_finite};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Options of the adaptive integrator.
#[derive(Clone, Debug)]
pub struct Dopri5Options {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance per state entry.
    pub atol: Vec<f64>,
    /// Blow-up limit per state entry.
    pub limits: Vec<f64>,
    /// First trial step (None: estimated).
    pub h0: Option<f64>,
    /// Largest step.
    pub h_max: f64,
    /// Smallest step before failing.
    pub h_min: f64,
}

impl Dopri5Options {
    /// Uniform tolerances, no limits (for tests and small systems).
    pub fn uniform(n: usize, rtol: f64, atol: f64) -> Self {
        Dopri5Options {
            rtol,
            atol: vec![atol; n],
            limits: vec![f64::INFINITY; n],
            h0: None,
            h_max: f64::INFINITY,
            h_min: 0.0,
        }
    }
}

/// The Dormand–Prince 5(4) integrator.
#[derive(Debug)]
pub struct Dopri5 {
    opts: Dopri5Options,
    t: f64,
    t_prev: f64,
    h: f64,
    y: Vec<f64>,
    y_new: Vec<f64>,
    y_stage: Vec<f64>,
    k: [Vec<f64>; 7],
    cont: [Vec<f64>; 5],
    err_old: f64,
    rejected_last: bool,
    non_finite: Option<usize>,
    stats: Stats,
}

impl Dopri5 {
    /// Start at (t0, y0); evaluates f once.
    pub fn new<S: OdeSystem>(
        sys: &mut S,
        t0: f64,
        y0: &[f64],
        opts: Dopri5Options,
    ) -> Result<Self, SolverError> {
        let n = y0.len();
        assert_eq!(opts.atol.len(), n, "one absolute tolerance per state entry");
        let z = || vec![0.0; n];
        let mut s = Dopri5 {
            opts,
            t: t0,
            t_prev: t0,
            h: 0.0,
            y: y0.to_vec(),
            y_new: z(),
            y_stage: z(),
            k: [z(), z(), z(), z(), z(), z(), z()],
            cont: [y0.to_vec(), z(), z(), z(), z()],
            err_old: 1e-4,
            rejected_last: false,
            non_finite: None,
            stats: Stats::default(),
        };
        check_limits(t0, &s.y, &s.opts.limits)?;
        sys.rhs(t0, &s.y, &mut s.k[0]);
        s.stats.rhs_evaluations += 1;
        if let Some(i) = first_non_finite(&s.k[0]) {
            return Err(SolverError::NonFinite { t: t0, index: i });
        }
        s.h = match s.opts.h0 {
            Some(h) => h,
            None => s.initial_step(sys),
        }
        .min(s.opts.h_max);
        Ok(s)
    }

    fn scale(&self, i: usize, a: f64, b: f64) -> f64 {
        self.opts.atol[i] + self.opts.rtol * a.abs().max(b.abs())
    }

    /// Hairer's starting-step heuristic (HNW I, §II.4).
    fn initial_step<S: OdeSystem>(&mut self, sys: &mut S) -> f64 {
        let n = self.y.len().max(1) as f64;
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..self.y.len() {
            let sc = self.scale(i, self.y[i], self.y[i]);
            d0 += (self.y[i] / sc).powi(2);
            d1 += (self.k[0][i] / sc).powi(2);
        }
        let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
        let h0 = if d0 < 1e-10 || d1 < 1e-10 { 1e-6 } else { 0.01 * d0 / d1 };
        for i in 0..self.y.len() {
            self.y_stage[i] = self.y[i] + h0 * self.k[0][i];
        }
        sys.rhs(self.t + h0, &self.y_stage, &mut self.k[1]);
        self.stats.rhs_evaluations += 1;
        let mut d2 = 0.0;
        for i in 0..self.y.len() {
            let sc = self.scale(i, self.y[i], self.y[i]);
            d2 += ((self.k[1][i] - self.k[0][i]) / sc).powi(2);
        }
        let d2 = (d2 / n).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(0.2) };
        let h = (100.0 * h0).min(h1);
        if h.is_finite() && h > 0.0 { h } else { 1e-6 }
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Start of the last accepted step.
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
    /// Step size the next step will try.
    pub fn next_step(&self) -> f64 {
        self.h
    }

    /// Everything the next steps depend on (a checkpoint): time, state, first stage (FSAL),
    /// dense-output coefficients of the last step, step size and the PI controller's memory.
    pub fn snapshot(&self) -> SolverState {
        let mut arrays = vec![self.y.clone(), self.k[0].clone()];
        arrays.extend(self.cont.iter().cloned());
        SolverState {
            method: "dopri5".into(),
            t: self.t,
            t_prev: self.t_prev,
            h: self.h,
            err_old: self.err_old,
            rejected_last: self.rejected_last,
            non_finite: self.non_finite,
            stats: self.stats,
            arrays,
        }
    }

    /// Continue from a [`Dopri5::snapshot`] of an integrator of the same system: the steps that
    /// follow are bit for bit those the snapshotted integrator would have taken.
    pub fn restore(&mut self, s: &SolverState) -> Result<(), String> {
        let n = self.y.len();
        s.check("dopri5", 7, n)?;
        self.t = s.t;
        self.t_prev = s.t_prev;
        self.h = s.h;
        self.err_old = s.err_old;
        self.rejected_last = s.rejected_last;
        self.non_finite = s.non_finite;
        self.stats = s.stats;
        self.y.copy_from_slice(&s.arrays[0]);
        self.k[0].copy_from_slice(&s.arrays[1]);
        for (c, a) in self.cont.iter_mut().zip(&s.arrays[2..]) {
            c.copy_from_slice(a);
        }
        Ok(())
    }

    /// The `count` entries that vary fastest relative to their tolerance (|dy_i| / scale_i at
    /// the current state), largest first: where a crawling or failing integration spends its
    /// steps.
    pub fn fastest_entries(&self, count: usize) -> Vec<usize> {
        let mut v: Vec<(usize, f64)> = (0..self.y.len())
            .map(|i| {
                let r = (self.k[0][i] / self.scale(i, self.y[i], self.y[i])).abs();
                (i, if r.is_finite() { r } else { f64::INFINITY })
            })
            .collect();
        v.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        v.into_iter().take(count).map(|(i, _)| i).collect()
    }

    /// Take one accepted step (retrying rejected ones), ending at or before `t_end`.
    pub fn step<S: OdeSystem>(&mut self, sys: &mut S, t_end: f64) -> Result<(), SolverError> {
        const BETA: f64 = 0.04;
        const EXPO1: f64 = 0.2 - BETA * 0.75;
        const SAFE: f64 = 0.9;
        let n = self.y.len();
        loop {
            let mut h = self.h.min(self.opts.h_max);
            let remaining = t_end - self.t;
            if remaining <= 0.0 {
                return Ok(());
            }
            // Reach t_end exactly rather than leave a sliver.
            if h >= remaining || h * 1.01 >= remaining {
                h = remaining;
            }
            let floor = self.opts.h_min.max(16.0 * f64::EPSILON * self.t.abs().max(1e-300));
            if h < floor {
                if let Some(index) = self.non_finite {
                    return Err(SolverError::NonFinite { t: self.t, index });
                }
                let index = self.worst_entry();
                return Err(SolverError::StepTooSmall { t: self.t, h, index });
            }
            let t = self.t;
            let (y, ys) = (&self.y, &mut self.y_stage);
            let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
            for i in 0..n {
                ys[i] = y[i] + h * A21 * k1[i];
            }
            sys.rhs(t + C2 * h, ys, k2);
            for i in 0..n {
                ys[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
            }
            sys.rhs(t + C3 * h, ys, k3);
            for i in 0..n {
                ys[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
            }
            sys.rhs(t + C4 * h, ys, k4);
            for i in 0..n {
                ys[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
            }
            sys.rhs(t + C5 * h, ys, k5);
            for i in 0..n {
                ys[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
            }
            sys.rhs(t + h, ys, k6);
            let yn = &mut self.y_new;
            for i in 0..n {
                yn[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
            }
            sys.rhs(t + h, yn, k7);
            self.stats.rhs_evaluations += 6;
            // Max norm: the state mixes many bodies, and an RMS would let the quiet ones
            // (balls far from load, constant quaternions) dilute the error of the active ones.
            let mut err = 0.0f64;
            for i in 0..n {
                let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                let sc = self.opts.atol[i] + self.opts.rtol * y[i].abs().max(yn[i].abs());
                let r = (e / sc).abs();
                // f64::max ignores NaN; a non-finite entry must reject the step.
                err = if r.is_finite() { err.max(r) } else { f64::INFINITY };
            }
            if !err.is_finite() {
                // Either a step so large the stages left the physical range (shrink hard and
                // retry), or a force that is not finite there (reported at the floor).
                self.non_finite =
                    self.k.iter().find_map(|k| first_non_finite(k)).or(first_non_finite(&self.y_new));
                self.stats.rejected += 1;
                self.rejected_last = true;
                self.h = h * 0.1;
                continue;
            }
            let fac11 = err.powf(EXPO1);
            if err <= 1.0 {
                let fac = (fac11 / self.err_old.powf(BETA) / SAFE).clamp(0.1, 5.0);
                let mut h_new = h / fac;
                if self.rejected_last {
                    h_new = h_new.min(h);
                }
                self.err_old = err.max(1e-4);
                self.rejected_last = false;
                self.non_finite = None;
                // dense output coefficients
                for i in 0..n {
                    let ydiff = yn[i] - y[i];
                    let bspl = h * k1[i] - ydiff;
                    self.cont[0][i] = y[i];
                    self.cont[1][i] = ydiff;
                    self.cont[2][i] = bspl;
                    self.cont[3][i] = ydiff - h * k7[i] - bspl;
                    self.cont[4][i] =
                        h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
                }
                self.t_prev = t;
                self.t = if h == remaining { t_end } else { t + h };
                std::mem::swap(&mut self.y, &mut self.y_new);
                sys.project(&mut self.y);
                // FSAL: k7 at the new state is k1 of the next step. The projection moves y by
                // far less than the tolerance, so k7 stays a valid first stage.
                self.k.swap(0, 6);
                self.stats.steps += 1;
                self.h = h_new.min(self.opts.h_max);
                check_limits(self.t, &self.y, &self.opts.limits)?;
                if let Some(i) = first_non_finite(&self.k[0]) {
                    return Err(SolverError::NonFinite { t: self.t, index: i });
                }
                return Ok(());
            }
            self.stats.rejected += 1;
            self.rejected_last = true;
            self.h = h / (fac11 / SAFE).min(5.0);
        }
    }

    fn worst_entry(&self) -> usize {
        let mut worst = (0, -1.0);
        for i in 0..self.y.len() {
            let sc = self.scale(i, self.y[i], self.y[i]);
            let v = (self.k[0][i] / sc).abs();
            if !v.is_finite() {
                return i;
            }
            if v > worst.1 {
                worst = (i, v);
            }
        }
        worst.0
    }

    /// State at `t` ∈ [t_prev, t] by the 4th-order continuous extension.
    pub fn dense(&self, t: f64, out: &mut [f64]) {
        let h = self.t - self.t_prev;
        let s = if h > 0.0 { (t - self.t_prev) / h } else { 1.0 };
        let s1 = 1.0 - s;
        let c = &self.cont;
        for i in 0..out.len() {
            out[i] = c[0][i] + s * (c[1][i] + s1 * (c[2][i] + s * (c[3][i] + s1 * c[4][i])));
        }
    }
}
