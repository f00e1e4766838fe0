//! How a bearing's axial preload is held, for every bearing model.
//!
//! - **position** (default): the rings are clamped at a fixed axial offset (spacers, a locknut on
//!   a matched pair). A preload given as a force is turned once into the mounting shift under
//!   which the bearing alone carries it at rest; from then on the shift is fixed and the axial
//!   load follows speed (centrifugal ball loads), radial load and thermal growth — the right
//!   model for rigidly clamped sets, which keep their stiffness but whose preload grows with
//!   speed.
//! - **spring**: the outer ring floats axially on a constant-force spring (the usual spindle
//!   rear: wave or coil springs in a sliding sleeve). The bearing's axial load stays the preload
//!   whatever the speed, temperature and radial load; its axial stiffness seen by the shaft is
//!   zero (the spring's is neglected: soft springs), so in a pair the shaft's axial stiffness is
//!   the other bearing's alone. It holds while the float slides freely (no sleeve friction) and
//!   the spring is much softer than the bearing. The ring's float is solved inside the element
//!   at every evaluation ([`float_axial`]), massless: a modelled sleeve (a rigid body on a
//!   preloaded `spring_damper`) is the alternative that keeps its mass and spring stiffness.

use serde::{Deserialize, Serialize};

/// How an axial preload is held.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PreloadKind {
    /// A fixed mounting shift (clamped rings).
    #[default]
    Position,
    /// A constant force (the outer ring floats on a spring).
    Spring,
}

/// The axial float x of a spring-preloaded ring: the shift with fx(q + x e_x) = `target`, where
/// `fx` is the bearing's axial force on the inner ring at a ring displacement (None where the
/// model has no answer). Newton with a central-difference slope, started from x = 0 at every
/// call (so the result depends only on q: runs resume bit for bit), halving steps that do not
/// reduce the residual; converged below 1e-10 of the target plus 1e-9 N. None if it fails.
pub fn float_axial(q: &[f64; 5], target: f64, mut fx: impl FnMut(&[f64; 5]) -> Option<f64>) -> Option<f64> {
    let at = |x: f64, fx: &mut dyn FnMut(&[f64; 5]) -> Option<f64>| {
        let mut p = *q;
        p[0] += x;
        fx(&p).map(|f| f - target)
    };
    let tol = 1e-10 * target.abs() + 1e-9;
    let mut x = 0.0;
    let mut r = at(x, &mut fx)?;
    for _ in 0..60 {
        if r.abs() <= tol {
            return Some(x);
        }
        let h = 1e-9;
        let slope = (at(x + h, &mut fx)? - at(x - h, &mut fx)?) / (2.0 * h);
        if slope == 0.0 || !slope.is_finite() {
            return None;
        }
        let mut dx = -r / slope;
        loop {
            let rn = at(x + dx, &mut fx);
            if let Some(rn) = rn
                && rn.abs() < r.abs()
            {
                x += dx;
                r = rn;
                break;
            }
            dx *= 0.5;
            if dx.abs() < 1e-15 {
                return (r.abs() <= 1e3 * tol).then_some(x);
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_finds_the_shift_of_a_hertzian_law() {
        // fx = −k (x0 + x)^1.5 (compression), target −300 N
        let k = 1e10;
        let f = |q: &[f64; 5]| {
            let d: f64 = 1e-6 + q[0];
            Some(if d > 0.0 { -k * d.powf(1.5) } else { 0.0 })
        };
        let x = float_axial(&[0.0; 5], -300.0, f).unwrap();
        let want = (300.0f64 / k).powf(1.0 / 1.5) - 1e-6;
        assert!((x - want).abs() < 1e-12, "{x} vs {want}");
    }
}
