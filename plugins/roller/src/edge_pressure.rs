//! The pressure along one roller–race contact on an elastic half-space (issue 14 "Show": the edge
//! stress of a flat roller and its removal by a logarithmic profile; physics-notes-2 §1.3: the
//! independent slices of the quasi-static model cannot show it).
//!
//! Influence-coefficient (strip) method: the effective length l is cut into n strips of width
//! Δ = l/n along the roller (axial coordinate y, strip centres y_i). Strip i carries the load P_i
//! as the 2D Hertz pressure across the rolling direction, p(ξ) = p0_i √(1 − ξ²/b_i²) over
//! |η − y_i| < Δ/2, with the 2D half-width of its own load per length w_i = P_i/Δ,
//! b_i = √(8 w_i R/(π E′)) and p0_i = 2 w_i/(π b_i) (E′ = 2/[(1 − ν₁²)/E₁ + (1 − ν₂²)/E₂]).
//! The combined normal surface displacement of both bodies at the strip centre (0, y_j) is
//! Boussinesq's u = (2/(π E′)) ∫∫ p(ξ, η)/√(ξ² + (y_j − η)²) dξ dη; the η integral over the strip
//! is closed (asinh), the ξ integral is taken with ξ = b sin θ, θ = (π/2) t² (which removes the
//! logarithmic singularity of a strip on itself) by the midpoint rule on 200 points in t.
//!
//! Compatibility at every loaded strip: u_j = δ − h_j, h_j = drop(y_j) − θ_t y_j (the profile's
//! drop, the roller's tilt θ_t against the race bringing the +y end closer), u_j ≤ δ − h_j where
//! P_j = 0 (no penetration), Σ P_i = Q. For fixed half-widths this is a linear complementarity
//! problem solved by an active set (solve the loaded strips and δ with the load equation; drop
//! the most negative load, or add the most penetrating unloaded strip, until neither exists);
//! the half-widths then follow the new loads and the whole repeats until the loads change by
//! less than 1e-9 Q (the coefficients depend on b only logarithmically: a few passes).
//!
//! The reported pressure of strip i is its Hertz peak p0_i; the "edge pressure" of a roller is
//! this along the roller.

use raceway_core::math::{DMatrix, DVector};
use std::f64::consts::PI;

/// Quadrature points in t of the ξ integral.
const POINTS: usize = 200;

/// One roller–race contact for the strip solver.
pub struct EdgeContact<'a> {
    /// Effective length l (m).
    pub length: f64,
    /// Reduced radius R of the contact in the rolling direction (m).
    pub radius: f64,
    /// Effective modulus E′ (Pa).
    pub e_prime: f64,
    /// The roller profile's drop at axial position y ∈ [−l/2, l/2] (m).
    pub drop: &'a dyn Fn(f64) -> f64,
    /// Number of strips n.
    pub strips: usize,
}

/// The solved pressure along the roller.
#[derive(Clone, Debug, PartialEq)]
pub struct EdgePressure {
    /// Strip centres y_i (m), −l/2 … l/2.
    pub positions: Vec<f64>,
    /// Strip loads P_i (N).
    pub loads: Vec<f64>,
    /// Hertz half-widths b_i (m).
    pub half_widths: Vec<f64>,
    /// Peak pressures p0_i (Pa).
    pub pressures: Vec<f64>,
    /// Approach δ of the bodies far from the contact (m).
    pub approach: f64,
    /// Passes of the half-width iteration.
    pub passes: usize,
}

impl EdgePressure {
    /// The largest strip pressure (Pa).
    pub fn peak(&self) -> f64 {
        self.pressures.iter().copied().fold(0.0, f64::max)
    }

    /// The pressure of the strip nearest the roller's middle (Pa).
    pub fn centre(&self) -> f64 {
        self.pressures[self.pressures.len() / 2]
    }
}

/// 2D Hertz peak pressure of a line contact of load per length `w` (N/m), radius `r`, E′:
/// p_max = √(w E′/(2π R)) (= √(w E*/(π R)) with E* = E′/2).
pub fn line_contact_peak(w: f64, r: f64, e_prime: f64) -> f64 {
    (w * e_prime / (2.0 * PI * r)).sqrt()
}

impl EdgeContact<'_> {
    /// Half-width of a strip of width `width` carrying `load` (N).
    fn half_width(&self, load: f64, width: f64) -> f64 {
        (8.0 * (load / width) * self.radius / (PI * self.e_prime)).sqrt()
    }

    /// Displacement at axial distance `d` from the centre of a strip of width `width` and
    /// half-width `b` carrying 1 N.
    fn influence(&self, d: f64, width: f64, b: f64) -> f64 {
        let (a1, a2) = (d + 0.5 * width, d - 0.5 * width);
        let h = 1.0 / POINTS as f64;
        let mut sum = 0.0;
        for k in 0..POINTS {
            let t = (k as f64 + 0.5) * h;
            let theta = 0.5 * PI * t * t;
            let (s, c) = theta.sin_cos();
            let xi = b * s;
            sum += c * c * ((a1 / xi).asinh() - (a2 / xi).asinh()) * PI * t * h;
        }
        // (2/(π E′)) · (2/(π b Δ)) · 2 b ∫₀^{π/2} cos²θ F dθ
        2.0 / (PI * self.e_prime) * 4.0 / (PI * width) * sum
    }

    /// Strip loads under the total load `load` (N) with the roller tilted by `tilt` (rad)
    /// against the race. Errors: a non-positive load, length, radius or modulus, no strips, or
    /// an active set that does not settle.
    pub fn solve(&self, load: f64, tilt: f64) -> Result<EdgePressure, String> {
        for (name, v) in
            [("load", load), ("length", self.length), ("radius", self.radius), ("e_prime", self.e_prime)]
        {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("edge pressure: the {name} must be positive, found {v:e}"));
            }
        }
        let n = self.strips;
        if n == 0 {
            return Err("edge pressure: use at least one strip".into());
        }
        let width = self.length / n as f64;
        let y: Vec<f64> = (0..n).map(|i| -0.5 * self.length + (i as f64 + 0.5) * width).collect();
        let gap: Vec<f64> = y.iter().map(|&yi| (self.drop)(yi) - tilt * yi).collect();
        let floor = 1e-3 * load / n as f64;
        let mut p = vec![load / n as f64; n];
        let mut active = vec![true; n];
        let mut approach = 0.0;
        for pass in 1..=50 {
            let b: Vec<f64> = p.iter().map(|&pi| self.half_width(pi.max(floor), width)).collect();
            let a = DMatrix::from_fn(n, n, |j, i| self.influence(y[j] - y[i], width, b[i]));
            let (q, delta) = active_set(&a, &gap, load, &mut active)?;
            let change = q.iter().zip(&p).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
            p = q;
            approach = delta;
            if change < 1e-9 * load {
                let half_widths: Vec<f64> = p.iter().map(|&pi| self.half_width(pi, width)).collect();
                let pressures = p
                    .iter()
                    .zip(&half_widths)
                    .map(|(&pi, &bi)| if bi > 0.0 { 2.0 * pi / (width * PI * bi) } else { 0.0 })
                    .collect();
                return Ok(EdgePressure {
                    positions: y,
                    loads: p,
                    half_widths,
                    pressures,
                    approach,
                    passes: pass,
                });
            }
        }
        Err(format!("edge pressure: the half-width iteration did not settle (approach {approach:e} m)"))
    }
}

/// The active-set solution of A P = δ − h on the loaded strips, A P ≥ δ − h elsewhere, P ≥ 0,
/// Σ P = Q: (P, δ). `active` is the starting set and returns the final one.
fn active_set(
    a: &DMatrix<f64>,
    gap: &[f64],
    load: f64,
    active: &mut [bool],
) -> Result<(Vec<f64>, f64), String> {
    let n = gap.len();
    for _ in 0..4 * n + 10 {
        let idx: Vec<usize> = (0..n).filter(|&i| active[i]).collect();
        let m = idx.len();
        if m == 0 {
            return Err("edge pressure: no strip in contact".into());
        }
        let mut k = DMatrix::zeros(m + 1, m + 1);
        let mut r = DVector::zeros(m + 1);
        for (r_i, &j) in idx.iter().enumerate() {
            for (c_i, &i) in idx.iter().enumerate() {
                k[(r_i, c_i)] = a[(j, i)];
            }
            k[(r_i, m)] = -1.0;
            k[(m, r_i)] = 1.0;
            r[r_i] = -gap[j];
        }
        r[m] = load;
        let x = k.lu().solve(&r).ok_or("edge pressure: singular influence matrix")?;
        let mut p = vec![0.0; n];
        for (r_i, &i) in idx.iter().enumerate() {
            p[i] = x[r_i];
        }
        let delta = x[m];
        // the most negative load leaves the set
        if let Some((i, _)) =
            idx.iter().map(|&i| (i, p[i])).filter(|&(_, v)| v < 0.0).min_by(|a, b| a.1.total_cmp(&b.1))
        {
            active[i] = false;
            continue;
        }
        // the most penetrating unloaded strip joins it
        let pen = |j: usize| delta - gap[j] - (0..n).map(|i| a[(j, i)] * p[i]).sum::<f64>();
        if let Some((j, _)) = (0..n)
            .filter(|&j| !active[j])
            .map(|j| (j, pen(j)))
            .filter(|&(_, v)| v > 1e-15)
            .max_by(|a, b| a.1.total_cmp(&b.1))
        {
            active[j] = true;
            continue;
        }
        return Ok((p, delta));
    }
    Err("edge pressure: the active set did not settle".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_strip_on_itself_displaces_more_than_its_neighbours() {
        let flat = |_: f64| 0.0;
        let c = EdgeContact { length: 0.01, radius: 4e-3, e_prime: 2.29e11, drop: &flat, strips: 10 };
        let b = c.half_width(100.0, 1e-3);
        let (u0, u1, u5) =
            (c.influence(0.0, 1e-3, b), c.influence(1e-3, 1e-3, b), c.influence(5e-3, 1e-3, b));
        assert!(u0 > u1 && u1 > u5 && u5 > 0.0, "{u0} {u1} {u5}");
        // far away the strip is a point load 1 N: u = 2/(π E′ d)
        let far = c.influence(0.5, 1e-3, b) * PI * 2.29e11 * 0.5 / 2.0;
        assert!((far - 1.0).abs() < 1e-4, "{far}");
    }
}
