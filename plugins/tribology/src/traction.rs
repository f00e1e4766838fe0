//! Traction (friction) coefficient laws of lubricated and dry contacts (physics-notes §4.2).
//!
//! (Over 700 lines, kept whole: one idea, the `TractionLaw` contract and its four built-in laws
//! with their tests; splitting one law per file is the natural next cut if a fifth is added.)
//!
//! A [`TractionLaw`] maps the slip velocity in the contact plane (plus entrainment speed, local
//! pressure and film thickness) to a traction-coefficient vector μ⃗ that opposes the slip:
//! μ⃗ = −μ(|v_s|)·v_s/|v_s| (notes §4.2, "vector use"). Built-ins:
//!
//! * `"adore"`: the ADORE / Gupta "simple A, B, C, D" curve μ(u) = (A + B·u)·e^(−C·u) + D in
//!   the slip speed u, with (A, B, C, D) built from (μ0, μ_max at u_m, μ∞) by the recipe of
//!   `Baomaokuan/Bearing` (`traction_coefficient`), notes §4.2(a);
//! * `"adore_srr"`: the same form in the slide-to-roll ratio s = |v_s|/ũ, notes §4.2(b)
//!   (Harris/Kragelsky-type; the notes give no verified coefficients, the defaults here are an
//!   implementer choice inside the ranges the notes quote);
//! * `"coulomb"`: constant μ, regularised near zero slip;
//! * `"eyring"`: a rheological EHL law, Eyring shear τ = τ0·asinh(η·γ̇/τ0) (Johnson &
//!   Tevaarwerk 1977, *Shear behaviour of elastohydrodynamic oil films*, Proc. R. Soc. Lond. A
//!   356:215–236, steady isothermal form) with Barus viscosity η = η0·e^(α_p·p), γ̇ = |v_s|/h,
//!   capped by a limiting shear stress τ_L = Λ·p (Bair & Winer 1979, *A rheological model for
//!   EHL contacts based on primary laboratory data*, ASME J. Lubr. Technol. 101:258–265);
//!   μ = min(τ, τ_L)/p.
//!
//! Every law is regularised the same way near zero slip (notes §4.2): with w = max(|v_s|, v_reg),
//! μ⃗ = −μ(w)·v_s/w, so below v_reg the traction grows linearly from 0 and never flips sign
//! discontinuously.

use crate::quantities::PressureViscosity;
use raceway_core::units::{Pressure, Velocity, Viscosity};
use serde::{Deserialize, Serialize};
use std::fmt::Debug;
use std::sync::Arc;

/// The lubricant of the contacts a law is used for (SI): what a law that needs the oil's
/// viscosity reads when its own scene table leaves it out ([`TractionLaw::for_lubricant`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lubricant {
    /// Dynamic viscosity η0 at ambient pressure (Pa s).
    pub viscosity: f64,
    /// Pressure–viscosity coefficient α_p (1/Pa).
    pub pressure_viscosity: f64,
}

/// What a traction law is told about one contact point (or strip).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TractionInput {
    /// Slip velocity v_s in the contact plane (m/s): the velocity of the surface that receives
    /// the traction relative to the opposing surface, in the contact frame's (x, y).
    pub slip_velocity: [f64; 2],
    /// Mean entrainment (rolling) speed ũ = |u_a + u_b|/2 (m/s).
    pub entrainment_speed: f64,
    /// Local contact pressure p (Pa): the mean pressure of the strip, or the peak pressure.
    pub pressure: f64,
    /// Film thickness h (m); 0 or less means boundary contact (no film).
    pub film_thickness: f64,
}

/// A traction-coefficient law, chosen in a scene by its `type` tag; user crates may add their
/// own (`#[typetag::serde(name = "...")] impl TractionLaw for MyLaw`).
#[typetag::serde(tag = "type")]
pub trait TractionLaw: Send + Sync + Debug {
    /// Traction-coefficient vector μ⃗ (dimensionless), pointing against `slip_velocity`. The
    /// tangential force on the surface is μ⃗ times the normal load.
    fn coefficient(&self, input: &TractionInput) -> [f64; 2];

    /// The coefficients of several points at once (the strips of one contact): `out[k]` is
    /// `coefficient(&inputs[k])`. The default loops; a law may override it to share work or to
    /// let the loop inline (one dynamic call per contact instead of one per strip).
    fn coefficients(&self, inputs: &[TractionInput], out: &mut [[f64; 2]]) {
        for (i, o) in inputs.iter().zip(out.iter_mut()) {
            *o = self.coefficient(i);
        }
    }

    /// Whether the law reads `film_thickness` (default true). A law that returns false may be
    /// handed 0 there: the caller then skips the film computation in its force evaluation.
    fn uses_film(&self) -> bool {
        true
    }

    /// This law for contacts lubricated by `lubricant`: a law that reads the oil's properties
    /// returns a copy that takes them from `lubricant` wherever its own scene table left them
    /// out (a value the scene gives wins). None (the default): the law reads no lubricant, use
    /// it as it is. A bearing calls this once, when it is prepared, with its own lubricant, so
    /// the oil is written once per bearing.
    fn for_lubricant(&self, _lubricant: &Lubricant) -> Option<Arc<dyn TractionLaw>> {
        None
    }
}

/// Errors in the parameters of a traction law.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TractionError {
    /// Parameters that cannot make the curve.
    #[error("{0}")]
    Invalid(String),
}

/// μ⃗ = −μ(w)·v/w with w = max(|v|, v_reg) (the common regularisation of the module docs).
/// |v| is √(v_x² + v_y²), not `hypot`: several times cheaper, and exact enough for any slip
/// between 1e-150 and 1e150 m/s (below, the square underflows to 0 and w = v_reg anyway).
#[inline]
fn oppose(slip: [f64; 2], v_reg: f64, mu_of_speed: impl Fn(f64) -> f64) -> [f64; 2] {
    let w = (slip[0] * slip[0] + slip[1] * slip[1]).sqrt().max(v_reg);
    if w.is_nan() || w <= 0.0 {
        return [0.0, 0.0];
    }
    let s = -mu_of_speed(w) / w;
    [s * slip[0], s * slip[1]]
}

/// The curve μ(x) = (A + B·x)·e^(−C·x) + D (notes §4.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdoreCurve {
    /// A = μ0 − μ∞.
    pub a: f64,
    /// B (per unit of x).
    pub b: f64,
    /// C (per unit of x).
    pub c: f64,
    /// D = μ∞.
    pub d: f64,
}

impl AdoreCurve {
    /// The curve through μ(0) = `mu_0`, with its maximum `mu_max` at x = `x_max` and μ → `mu_inf`
    /// as x → ∞ (the `Baomaokuan/Bearing` recipe, notes §4.2): A = μ0 − μ∞, D = μ∞,
    /// C = B/(A + B·x_m) (so dμ/dx = 0 at x_m), and B the root of
    /// (A + B·x_m)·exp(−B·x_m/(A + B·x_m)) + D − μ_max = 0.
    ///
    /// Writing X = A + B·x_m, the root condition is g(X) = X·e^(A/X − 1) = μ_max − μ∞, with g
    /// increasing on X > max(A, 0); the root is unique and found by bisection. It exists iff
    /// x_m > 0, μ_max > μ∞ and μ_max > μ0.
    pub fn from_points(mu_0: f64, mu_max: f64, x_max: f64, mu_inf: f64) -> Result<Self, TractionError> {
        if !(x_max > 0.0 && x_max.is_finite()) {
            return Err(TractionError::Invalid(format!(
                "the slip of the traction peak must be positive (got {x_max})"
            )));
        }
        if !(mu_max > mu_inf && mu_max > mu_0 && [mu_0, mu_max, mu_inf].iter().all(|m| m.is_finite())) {
            return Err(TractionError::Invalid(format!(
                "the traction peak mu_max = {mu_max} must exceed both mu_0 = {mu_0} and mu_infinity = {mu_inf}"
            )));
        }
        let a = mu_0 - mu_inf;
        let target = mu_max - mu_inf;
        let g = |x: f64| x * (a / x - 1.0).exp();
        let mut lo = a.max(0.0);
        let mut hi = lo.max(target).max(1e-300) * 2.0;
        while g(hi) < target {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if g(mid) < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let x = 0.5 * (lo + hi);
        let b = (x - a) / x_max;
        Ok(AdoreCurve { a, b, c: b / x, d: mu_inf })
    }

    /// μ(x) for x ≥ 0; μ(∞) = D.
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        if x.is_infinite() {
            return self.d;
        }
        (self.a + self.b * x) * (-self.c * x).exp() + self.d
    }
}

fn default_mu_max() -> f64 {
    0.05
}
fn default_slip_at_max() -> Velocity {
    Velocity::si(1.0)
}
fn default_mu_inf() -> f64 {
    0.036
}
fn default_v_reg_lubricated() -> Velocity {
    Velocity::si(1e-6)
}

/// Parameters of [`Adore`] as a scene writes them. Defaults: notes §8 (`Baomaokuan/Bearing`
/// `Data.txt`, MIL-L-23699-type oil): μ0 = 0, μ_max = 0.05 at 1 m/s, μ∞ = 0.036; v_reg = 1e-6 m/s
/// (notes §4.2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdoreParams {
    /// μ0, the coefficient at zero slip (default 0).
    #[serde(default)]
    pub mu_0: f64,
    /// μ_max, the peak coefficient (default 0.05).
    #[serde(default = "default_mu_max")]
    pub mu_max: f64,
    /// u_m, the slip speed of the peak (default "1 m/s").
    #[serde(default = "default_slip_at_max")]
    pub slip_at_max: Velocity,
    /// μ∞, the coefficient at infinite slip (default 0.036).
    #[serde(default = "default_mu_inf")]
    pub mu_infinity: f64,
    /// v_reg, below which μ⃗ is linear in the slip (default "1e-6 m/s").
    #[serde(default = "default_v_reg_lubricated")]
    pub regularisation_speed: Velocity,
}

impl Default for AdoreParams {
    fn default() -> Self {
        AdoreParams {
            mu_0: 0.0,
            mu_max: default_mu_max(),
            slip_at_max: default_slip_at_max(),
            mu_infinity: default_mu_inf(),
            regularisation_speed: default_v_reg_lubricated(),
        }
    }
}

/// ADORE-type traction in the slip speed (scene tag `"adore"`): μ(u) = (A + B·u)·e^(−C·u) + D,
/// u = |v_s| in m/s (notes §4.2(a)).
///
/// ```toml
/// traction = { type = "adore", mu_0 = 0.0, mu_max = 0.05, slip_at_max = "1 m/s", mu_infinity = 0.036 }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "AdoreParams", into = "AdoreParams")]
pub struct Adore {
    params: AdoreParams,
    curve: AdoreCurve,
}

impl Adore {
    /// The law from its parameters, solving for (A, B, C, D) once.
    pub fn new(params: AdoreParams) -> Result<Self, TractionError> {
        if params.regularisation_speed.value().is_nan() || params.regularisation_speed.value() <= 0.0 {
            return Err(TractionError::Invalid("regularisation_speed must be positive".into()));
        }
        let curve = AdoreCurve::from_points(
            params.mu_0,
            params.mu_max,
            params.slip_at_max.value(),
            params.mu_infinity,
        )?;
        Ok(Adore { params, curve })
    }
    /// The parameters it was built from.
    pub fn params(&self) -> &AdoreParams {
        &self.params
    }
    /// The solved curve (B and C in s/m).
    pub fn curve(&self) -> &AdoreCurve {
        &self.curve
    }
}

impl TryFrom<AdoreParams> for Adore {
    type Error = TractionError;
    fn try_from(p: AdoreParams) -> Result<Self, Self::Error> {
        Adore::new(p)
    }
}
impl From<Adore> for AdoreParams {
    fn from(a: Adore) -> Self {
        a.params
    }
}

#[typetag::serde(name = "adore")]
impl TractionLaw for Adore {
    fn coefficient(&self, input: &TractionInput) -> [f64; 2] {
        oppose(input.slip_velocity, self.params.regularisation_speed.value(), |u| self.curve.value(u))
    }
    fn coefficients(&self, inputs: &[TractionInput], out: &mut [[f64; 2]]) {
        let v_reg = self.params.regularisation_speed.value();
        for (i, o) in inputs.iter().zip(out.iter_mut()) {
            *o = oppose(i.slip_velocity, v_reg, |u| self.curve.value(u));
        }
    }
    fn uses_film(&self) -> bool {
        false
    }
}

fn default_srr_mu_max() -> f64 {
    0.06
}
fn default_srr_at_max() -> f64 {
    0.05
}
fn default_srr_mu_inf() -> f64 {
    0.035
}

/// Parameters of [`AdoreSrr`]. The defaults are an **implementer choice** (the notes found no
/// verified coefficient set, §4.2(b) and §9 item 7): the middle of the ranges the notes give for
/// a mineral-oil EHL curve, μ0 = 0, μ_max = 0.06 at s = 0.05, μ∞ = 0.035.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdoreSrrParams {
    /// μ0, the coefficient at zero slip (default 0).
    #[serde(default)]
    pub mu_0: f64,
    /// μ_max, the peak coefficient (default 0.06).
    #[serde(default = "default_srr_mu_max")]
    pub mu_max: f64,
    /// s_m, the slide-to-roll ratio of the peak (default 0.05).
    #[serde(default = "default_srr_at_max")]
    pub srr_at_max: f64,
    /// μ∞, the coefficient at infinite slide-to-roll ratio (default 0.035).
    #[serde(default = "default_srr_mu_inf")]
    pub mu_infinity: f64,
    /// v_reg, slip speed below which μ⃗ is linear in the slip (default "1e-6 m/s").
    #[serde(default = "default_v_reg_lubricated")]
    pub regularisation_speed: Velocity,
}

impl Default for AdoreSrrParams {
    fn default() -> Self {
        AdoreSrrParams {
            mu_0: 0.0,
            mu_max: default_srr_mu_max(),
            srr_at_max: default_srr_at_max(),
            mu_infinity: default_srr_mu_inf(),
            regularisation_speed: default_v_reg_lubricated(),
        }
    }
}

/// ADORE-type traction in the slide-to-roll ratio (scene tag `"adore_srr"`):
/// μ(s) = (A + B·s)·e^(−C·s) + D with s = |v_s|/ũ (notes §4.2(b); the notes' e^(C·s) with C < 0
/// is the same curve). Without entrainment (ũ = 0) s is infinite and μ = μ∞.
///
/// ```toml
/// traction = { type = "adore_srr", mu_max = 0.06, srr_at_max = 0.05, mu_infinity = 0.035 }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "AdoreSrrParams", into = "AdoreSrrParams")]
pub struct AdoreSrr {
    params: AdoreSrrParams,
    curve: AdoreCurve,
}

impl AdoreSrr {
    /// The law from its parameters, solving for (A, B, C, D) once.
    pub fn new(params: AdoreSrrParams) -> Result<Self, TractionError> {
        if params.regularisation_speed.value().is_nan() || params.regularisation_speed.value() <= 0.0 {
            return Err(TractionError::Invalid("regularisation_speed must be positive".into()));
        }
        let curve =
            AdoreCurve::from_points(params.mu_0, params.mu_max, params.srr_at_max, params.mu_infinity)?;
        Ok(AdoreSrr { params, curve })
    }
    /// The parameters it was built from.
    pub fn params(&self) -> &AdoreSrrParams {
        &self.params
    }
    /// The solved curve (B and C dimensionless).
    pub fn curve(&self) -> &AdoreCurve {
        &self.curve
    }
}

impl TryFrom<AdoreSrrParams> for AdoreSrr {
    type Error = TractionError;
    fn try_from(p: AdoreSrrParams) -> Result<Self, Self::Error> {
        AdoreSrr::new(p)
    }
}
impl From<AdoreSrr> for AdoreSrrParams {
    fn from(a: AdoreSrr) -> Self {
        a.params
    }
}

#[typetag::serde(name = "adore_srr")]
impl TractionLaw for AdoreSrr {
    fn coefficient(&self, input: &TractionInput) -> [f64; 2] {
        let roll = input.entrainment_speed.abs();
        oppose(input.slip_velocity, self.params.regularisation_speed.value(), |w| {
            let s = if roll > 0.0 { w / roll } else { f64::INFINITY };
            self.curve.value(s)
        })
    }
    fn uses_film(&self) -> bool {
        false
    }
}

fn default_coulomb_mu() -> f64 {
    0.1
}
fn default_v_reg_coulomb() -> Velocity {
    Velocity::si(1e-3)
}

/// Regularised Coulomb friction (scene tag `"coulomb"`): |μ⃗| = μ above v_reg, linear below.
/// Defaults: μ = 0.1 (the boundary ball–race value of notes §4.2/§8); v_reg = 1 mm/s, an
/// implementer choice (smaller is closer to Coulomb and stiffer to integrate).
///
/// ```toml
/// traction = { type = "coulomb", mu = 0.08, regularisation_speed = "1 mm/s" }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coulomb {
    /// Friction coefficient μ (default 0.1).
    #[serde(default = "default_coulomb_mu")]
    pub mu: f64,
    /// Regularisation speed v_reg (default "1 mm/s").
    #[serde(default = "default_v_reg_coulomb")]
    pub regularisation_speed: Velocity,
}

impl Default for Coulomb {
    fn default() -> Self {
        Coulomb { mu: default_coulomb_mu(), regularisation_speed: default_v_reg_coulomb() }
    }
}

#[typetag::serde(name = "coulomb")]
impl TractionLaw for Coulomb {
    fn coefficient(&self, input: &TractionInput) -> [f64; 2] {
        oppose(input.slip_velocity, self.regularisation_speed.value(), |_| self.mu)
    }
    fn uses_film(&self) -> bool {
        false
    }
}

/// No traction at all (scene tag `"none"`): μ⃗ = 0. For frictionless checks (energy
/// conservation of the contact geometry) and for switching a contact's traction off.
///
/// ```toml
/// traction = { type = "none" }
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frictionless {}

#[typetag::serde(name = "none")]
impl TractionLaw for Frictionless {
    fn coefficient(&self, _input: &TractionInput) -> [f64; 2] {
        [0.0, 0.0]
    }
    fn uses_film(&self) -> bool {
        false
    }
}

fn default_eta0() -> Viscosity {
    Viscosity::si(0.033)
}
fn default_alpha_p() -> PressureViscosity {
    PressureViscosity::si(1.28e-8)
}
fn default_eyring_stress() -> Pressure {
    Pressure::si(5e6)
}
fn default_limiting_coefficient() -> f64 {
    0.08
}

/// Eyring shear with a limiting shear stress (scene tag `"eyring"`), isothermal:
///
/// * η = η0·e^(α_p·p) (Barus), γ̇ = |v_s|/h,
/// * τ_E = τ0·asinh(η·γ̇/τ0) (Johnson & Tevaarwerk 1977),
/// * τ = min(τ_E, Λ·p) (limiting shear stress, Bair & Winer 1979), μ = τ/p.
///
/// At small slip this is Newtonian (μ ≈ η·|v_s|/(h·p)); at large slip the logarithmic Eyring
/// growth is capped at μ = Λ. Without film (h ≤ 0) μ = Λ; without pressure μ⃗ = 0.
/// η0 and α_p left out are the lubricant's of the bearing the law is used in
/// ([`TractionLaw::for_lubricant`]); used alone, the paper's oil: η0 = 0.033 Pa s and
/// α_p = 1.28e-8 1/Pa (notes §8). Defaults: τ0 = 5 MPa
/// and Λ = 0.08 are implementer choices of the usual order for mineral oils at room
/// temperature (the notes give none). The Barus law overestimates η above ≈ 0.5 GPa; the
/// Eyring form makes τ only logarithmically sensitive to that.
///
/// ```toml
/// traction = { type = "eyring", viscosity = "0.033 Pa s", pressure_viscosity = "1.28e-8 1/Pa",
///              eyring_stress = "5 MPa", limiting_shear_coefficient = 0.08 }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Eyring {
    /// Ambient-pressure viscosity η0 (default: the bearing's lubricant, else "0.033 Pa s").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity: Option<Viscosity>,
    /// Barus pressure–viscosity coefficient α_p (default: the bearing's lubricant, else
    /// "1.28e-8 1/Pa").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pressure_viscosity: Option<PressureViscosity>,
    /// Eyring stress τ0 (default "5 MPa").
    #[serde(default = "default_eyring_stress")]
    pub eyring_stress: Pressure,
    /// Λ = τ_L/p, the limiting-shear-stress–pressure coefficient (default 0.08).
    #[serde(default = "default_limiting_coefficient")]
    pub limiting_shear_coefficient: f64,
    /// v_reg, slip speed below which μ⃗ is linear in the slip (default "1e-6 m/s").
    #[serde(default = "default_v_reg_lubricated")]
    pub regularisation_speed: Velocity,
}

impl Default for Eyring {
    fn default() -> Self {
        Eyring {
            viscosity: None,
            pressure_viscosity: None,
            eyring_stress: default_eyring_stress(),
            limiting_shear_coefficient: default_limiting_coefficient(),
            regularisation_speed: default_v_reg_lubricated(),
        }
    }
}

impl Eyring {
    /// Shear stress τ (Pa) at slip speed `u` (m/s), pressure `p` (Pa), film `h` (m).
    pub fn shear_stress(&self, u: f64, p: f64, h: f64) -> f64 {
        let tau_l = self.limiting_shear_coefficient * p.max(0.0);
        if h.is_nan() || h <= 0.0 {
            return tau_l;
        }
        let eta0 = self.viscosity.unwrap_or_else(default_eta0).value();
        let alpha = self.pressure_viscosity.unwrap_or_else(default_alpha_p).value();
        let eta = eta0 * (alpha * p.max(0.0)).exp();
        let tau0 = self.eyring_stress.value();
        let tau_e = tau0 * (eta * u.abs() / h / tau0).asinh();
        tau_e.min(tau_l)
    }
}

#[typetag::serde(name = "eyring")]
impl TractionLaw for Eyring {
    fn coefficient(&self, input: &TractionInput) -> [f64; 2] {
        let p = input.pressure;
        if p.is_nan() || p <= 0.0 {
            return [0.0, 0.0];
        }
        oppose(input.slip_velocity, self.regularisation_speed.value(), |w| {
            self.shear_stress(w, p, input.film_thickness) / p
        })
    }

    fn for_lubricant(&self, lubricant: &Lubricant) -> Option<Arc<dyn TractionLaw>> {
        Some(Arc::new(Eyring {
            viscosity: Some(self.viscosity.unwrap_or(Viscosity::si(lubricant.viscosity))),
            pressure_viscosity: Some(
                self.pressure_viscosity.unwrap_or(PressureViscosity::si(lubricant.pressure_viscosity)),
            ),
            ..*self
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slip(vx: f64, vy: f64) -> TractionInput {
        TractionInput {
            slip_velocity: [vx, vy],
            entrainment_speed: 5.0,
            pressure: 1e9,
            film_thickness: 0.5e-6,
        }
    }

    #[test]
    fn adore_coefficients_match_notes() {
        // notes §4.2(a): A = −0.036, B = 0.10178 s/m, C = 1.54727 s/m, D = 0.036 (printed to 5–6
        // digits: tolerance 1e-4 relative on B and C).
        let law = Adore::new(AdoreParams::default()).unwrap();
        let c = law.curve();
        assert!((c.a + 0.036).abs() < 1e-15 && (c.d - 0.036).abs() < 1e-15, "{c:?}");
        assert!((c.b - 0.10178).abs() / 0.10178 < 1e-4, "B = {}", c.b);
        assert!((c.c - 1.54727).abs() / 1.54727 < 1e-4, "C = {}", c.c);
        // The construction: μ(u_m) = μ_max and dμ/du(u_m) = 0 (to 1e-12).
        assert!((c.value(1.0) - 0.05).abs() < 1e-12);
        let slope = (c.value(1.0 + 1e-6) - c.value(1.0 - 1e-6)) / 2e-6;
        assert!(slope.abs() < 1e-8, "slope at u_m {slope}");
    }

    #[test]
    fn adore_check_values() {
        // notes §4.2 check values, printed to 4 decimals: |μ − μ_ref| ≤ 5e-5.
        let law = Adore::new(AdoreParams::default()).unwrap();
        for (u, mu) in [(0.1, 0.0139), (0.5, 0.0429), (1.0, 0.0500), (2.0, 0.0436), (5.0, 0.0362)] {
            let m = law.coefficient(&slip(u, 0.0));
            assert!((-m[0] - mu).abs() <= 5e-5, "u = {u}: μ = {}, notes {mu}", -m[0]);
            assert_eq!(m[1], 0.0);
            // Same magnitude in any direction of slip, opposing it.
            let (cs, sn) = (0.6, 0.8);
            let m = law.coefficient(&slip(u * cs, u * sn));
            assert!((m[0] + mu * cs).abs() <= 5e-5 && (m[1] + mu * sn).abs() <= 5e-5, "{m:?}");
        }
    }

    #[test]
    fn regularisation_is_linear_and_continuous() {
        let law = Adore::new(AdoreParams::default()).unwrap();
        let v_reg = 1e-6;
        let at = law.coefficient(&slip(v_reg, 0.0))[0];
        let half = law.coefficient(&slip(0.5 * v_reg, 0.0))[0];
        assert!((half - 0.5 * at).abs() <= 1e-15 * at.abs(), "{half} vs {at}");
        assert_eq!(law.coefficient(&slip(0.0, 0.0)), [0.0, 0.0]);
        // Slope at zero ≈ dμ/du(0) = B − A·C (notes §4.2), to 1e-5 relative at u = 1e-6 m/s.
        let c = law.curve();
        let slope0 = c.b - c.a * c.c;
        assert!((-at / v_reg - slope0).abs() / slope0 < 1e-5, "{} vs {slope0}", -at / v_reg);
    }

    #[test]
    fn adore_rejects_impossible_curves() {
        let bad = AdoreParams { mu_max: 0.03, ..AdoreParams::default() };
        assert!(Adore::new(bad).unwrap_err().to_string().contains("must exceed"));
        let bad = AdoreParams { slip_at_max: Velocity::si(0.0), ..AdoreParams::default() };
        assert!(Adore::new(bad).is_err());
        // μ0 > μ∞ (A > 0) still has a solution when the peak is above both.
        let ok = AdoreParams { mu_0: 0.04, mu_max: 0.06, mu_infinity: 0.03, ..AdoreParams::default() };
        let c = *Adore::new(ok).unwrap().curve();
        assert!((c.value(0.0) - 0.04).abs() < 1e-15 && (c.value(1.0) - 0.06).abs() < 1e-12, "{c:?}");
        assert!(c.value(1.0) > c.value(0.9) && c.value(1.0) > c.value(1.1));
    }

    #[test]
    fn adore_srr_follows_its_three_points() {
        // The curve passes through μ0, peaks at s_m with μ_max and tends to μ∞ (construction,
        // 1e-12); s = |v_s|/ũ (here ũ = 5 m/s, so s_m = 0.05 at 0.25 m/s).
        let law = AdoreSrr::new(AdoreSrrParams::default()).unwrap();
        let mu = |v: f64| -law.coefficient(&slip(v, 0.0))[0];
        assert!((mu(0.25) - 0.06).abs() < 1e-12);
        assert!(mu(0.25) > mu(0.24) && mu(0.25) > mu(0.26));
        assert!((mu(500.0) - 0.035).abs() < 1e-6, "{}", mu(500.0));
        // Same slip, twice the entrainment: half the ratio, so the same μ as half the slip.
        let mut i = slip(0.2, 0.0);
        i.entrainment_speed = 10.0;
        assert!((law.coefficient(&i)[0] + mu(0.1)).abs() < 1e-15);
        // No entrainment: pure sliding at μ∞.
        i.entrainment_speed = 0.0;
        assert!((law.coefficient(&i)[0] + 0.035).abs() < 1e-15);
    }

    #[test]
    fn coulomb_is_constant_above_regularisation() {
        let law = Coulomb::default();
        let m = law.coefficient(&slip(0.0, -2.0));
        assert_eq!(m, [0.0, 0.1]);
        let m = law.coefficient(&slip(0.5e-3, 0.0));
        assert!((m[0] + 0.05).abs() < 1e-15, "{m:?}");
    }

    #[test]
    fn eyring_limits() {
        let law = Eyring::default();
        // Newtonian at tiny slip: μ ≈ η·u/(h·p), η = 0.033·e^(1.28e-8·1e5) (p = 0.1 MPa so that
        // η·γ̇ ≪ τ0); tolerance 1e-6 (asinh(x) = x(1 − x²/6 ...)).
        let (p, h, u) = (1e5, 1e-6, 1e-3);
        let i =
            TractionInput { slip_velocity: [u, 0.0], entrainment_speed: 1.0, pressure: p, film_thickness: h };
        let eta = 0.033 * (1.28e-8f64 * p).exp();
        let want = eta * u / h / p;
        let got = -law.coefficient(&i)[0];
        assert!((got - want).abs() / want < 1e-6, "{got} vs {want}");
        // EHL: p = 1 GPa, h = 0.5 µm, u = 1 m/s: τ_E = τ0 asinh(ηγ̇/τ0) by hand; below τ_L.
        let (p, h, u) = (1e9, 0.5e-6, 1.0);
        let eta = 0.033 * (12.8f64).exp();
        let tau_e = 5e6 * (eta * u / h / 5e6).asinh();
        assert!(tau_e < 0.08 * p);
        let i =
            TractionInput { slip_velocity: [0.0, u], entrainment_speed: 5.0, pressure: p, film_thickness: h };
        let got = law.coefficient(&i);
        assert!(got[0] == 0.0 && (-got[1] - tau_e / p).abs() < 1e-12, "{got:?} vs {}", tau_e / p);
        // Limiting shear stress: with Λ = 0.03 the same point is capped (τ_E/p ≈ 0.057),
        // μ = Λ exactly.
        let capped = Eyring { limiting_shear_coefficient: 0.03, ..law };
        assert!(tau_e / p > 0.03);
        assert_eq!(-capped.coefficient(&i)[1], 0.03);
        // Boundary (no film): μ = Λ; no pressure: no traction.
        let i = TractionInput { film_thickness: 0.0, ..i };
        assert_eq!(-law.coefficient(&i)[1], 0.08);
        let i = TractionInput { pressure: 0.0, ..i };
        assert_eq!(law.coefficient(&i), [0.0, 0.0]);
    }

    #[derive(Deserialize)]
    struct Holder {
        traction: Box<dyn TractionLaw>,
    }

    #[test]
    fn laws_deserialise_from_scene_tables() {
        let h: Holder = toml::from_str(r#"traction = { type = "adore" }"#).unwrap();
        assert!((-h.traction.coefficient(&slip(2.0, 0.0))[0] - 0.0436).abs() <= 5e-5);
        let h: Holder = toml::from_str(
            r#"traction = { type = "adore", mu_max = 0.05, slip_at_max = "1000 mm/s", mu_infinity = 0.036 }"#,
        )
        .unwrap();
        assert!((-h.traction.coefficient(&slip(0.5, 0.0))[0] - 0.0429).abs() <= 5e-5);
        let h: Holder = toml::from_str(r#"traction = { type = "coulomb", mu = 0.08 }"#).unwrap();
        assert_eq!(h.traction.coefficient(&slip(1.0, 0.0)), [-0.08, 0.0]);
        let h: Holder = toml::from_str(r#"traction = { type = "adore_srr", srr_at_max = 0.1 }"#).unwrap();
        assert!(h.traction.coefficient(&slip(0.5, 0.0))[0] < 0.0);
        let h: Holder = toml::from_str(
            r#"traction = { type = "eyring", eyring_stress = "8 MPa", pressure_viscosity = "12.8 1/GPa" }"#,
        )
        .unwrap();
        assert!(h.traction.coefficient(&slip(1.0, 0.0))[0] < 0.0);

        let err = |s: &str| toml::from_str::<Holder>(s).err().expect(s).to_string();
        assert!(err(r#"traction = { type = "adore", slip_at_max = 1.0 }"#).contains("bare number"));
        assert!(err(r#"traction = { type = "adore", mu_maximum = 0.05 }"#).contains("unknown field"));
        assert!(err(r#"traction = { type = "adore", mu_max = 0.01 }"#).contains("must exceed"));
        assert!(
            err(r#"traction = { type = "eyring", eyring_stress = "5 m/s" }"#).contains("expected a pressure")
        );
        assert!(
            err(r#"traction = { type = "coulomb", mu = 0.1, speed = "1 m/s" }"#).contains("unknown field")
        );
        assert!(err(r#"traction = { type = "no_such_law" }"#).contains("no_such_law"));
    }

    #[test]
    fn laws_round_trip_through_serde() {
        let law: Box<dyn TractionLaw> = Box::new(Adore::new(AdoreParams::default()).unwrap());
        let text = toml::to_string(&Holder2 { traction: law }).unwrap();
        let back: Holder = toml::from_str(&text).unwrap();
        assert!((-back.traction.coefficient(&slip(5.0, 0.0))[0] - 0.0362).abs() <= 5e-5, "{text}");
    }

    #[derive(Serialize)]
    struct Holder2 {
        traction: Box<dyn TractionLaw>,
    }
}
