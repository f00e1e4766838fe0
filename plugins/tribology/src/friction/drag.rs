//! Drag of the rolling elements in the oil–air mixture (physics-notes-2 §4.4): Harris' form
//! F_v = ½ ρ_e C_D A V² with V the orbital speed of the element centre, A its frontal area
//! (πD²/4 for a ball), the mixture ρ_e = X ρ_oil + (1 − X) ρ_air, μ_e = X μ_oil + (1 − X) μ_air
//! (X the oil volume fraction, a scene value) and C_D(Re) a sphere curve (the table of
//! Baomaokuan/Bearing `drag_coefficient`, log–log interpolated; note the drag crisis near 3e5).

use serde::{Deserialize, Serialize};

const RE: [f64; 12] = [0.1, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 2e5, 3e5, 4e5, 5e5, 1e6];
const CD: [f64; 12] = [275.0, 30.0, 4.2, 1.2, 0.48, 0.40, 0.45, 0.40, 0.10, 0.09, 0.09, 0.09];

/// Air at room temperature: density (kg/m³) and viscosity (Pa s).
pub const AIR: (f64, f64) = (1.2, 1.8e-5);

/// Sphere drag coefficient C_D at Reynolds number `re` (clamped to the table's ends).
pub fn sphere_drag_coefficient(re: f64) -> f64 {
    let x = re.clamp(RE[0], RE[11]).ln();
    let xs: Vec<f64> = RE.iter().map(|v| v.ln()).collect();
    let ys: Vec<f64> = CD.iter().map(|v| v.ln()).collect();
    crate::life::interpolate(&xs, &ys, x).exp()
}

/// The oil–air mixture around the elements.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mixture {
    /// Effective density ρ_e (kg/m³).
    pub density: f64,
    /// Effective viscosity μ_e (Pa s).
    pub viscosity: f64,
}

impl Mixture {
    /// The mixture of oil (density, viscosity) and air at oil volume fraction `x` ∈ [0, 1].
    pub fn of(x: f64, oil_density: f64, oil_viscosity: f64) -> Mixture {
        let x = x.clamp(0.0, 1.0);
        Mixture {
            density: x * oil_density + (1.0 - x) * AIR.0,
            viscosity: x * oil_viscosity + (1.0 - x) * AIR.1,
        }
    }
}

/// Drag of one element.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Drag {
    /// Reynolds number ρ_e V D/μ_e.
    pub reynolds: f64,
    /// C_D.
    pub coefficient: f64,
    /// Force against the orbital motion (N).
    pub force_n: f64,
    /// Power F V (W).
    pub power_w: f64,
}

/// Drag of a ball of diameter `d` (m) whose centre moves at `v` (m/s) in `mix`.
pub fn ball_drag(d: f64, v: f64, mix: &Mixture) -> Drag {
    let v = v.abs();
    let reynolds = mix.density * v * d / mix.viscosity;
    let coefficient = sphere_drag_coefficient(reynolds);
    let force_n = 0.5 * mix.density * coefficient * std::f64::consts::PI * d * d / 4.0 * v * v;
    Drag { reynolds, coefficient, force_n, power_w: force_n * v }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table2_drag_matches_the_worked_example() {
        // notes-2 §4.6: X = 0.01 / 0.03 / 0.10 → 1.5 / 4.1 / 13.4 W for 12 balls, ω_m = 232.05 rad/s
        let v = 232.05 * 65.004e-3 / 2.0;
        for (x, want) in [(0.01, 1.5), (0.03, 4.1), (0.10, 13.4)] {
            let d = ball_drag(12.3e-3, v, &Mixture::of(x, 980.0, 0.033));
            assert!(
                d.reynolds > 2700.0 && d.reynolds < 3000.0 && (d.coefficient - 0.44).abs() < 0.01,
                "{d:?}"
            );
            assert!((12.0 * d.power_w - want).abs() < 0.06, "{x}: {}", 12.0 * d.power_w);
        }
        assert!((sphere_drag_coefficient(1e3) - 0.48).abs() < 1e-12);
    }
}
