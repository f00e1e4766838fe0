//! Hydrodynamic forces of the cage: ball–pocket film and cage guide land (physics-notes §5.1,
//! §5.2).
//!
//! (Over 600 lines, kept whole: one idea, the cage's two hydrodynamic contacts and their trait,
//! whose laws share the film integrals.)
//!
//! * [`PocketHydrodynamics`], built-in `"brewe_hamrock"`: the isoviscous-rigid point-contact
//!   film of Brewe, Hamrock & Taylor (1979, *Effect of geometry on hydrodynamic film thickness*,
//!   ASME J. Lubr. Technol. 101:231–239; constants as in Hamrock's texts, notes §5.1 and §9
//!   item 10), H_min = 128·α_r·φ²·[0.131·atan(α_r/2) + 1.683]²·(U/W)², inverted for the
//!   repulsive force F_h = η0·ũ·R_x·φ·[0.131·atan(α_r/2) + 1.683]·√(128·α_r·R_x/h), with
//!   α_r = R_y/R_x and φ = (1 + 2/(3α_r))^(−1). Optional squeeze term (off by default, an
//!   implementer choice, notes §5.1): the rigid sphere approaching a plane, F_sq = 6π·η0·R_x²·(−ḣ)/h
//!   (Reynolds).
//! * [`LandHydrodynamics`]: the short (Ocvirk) journal bearing, Reynolds equation without the
//!   circumferential flow term, p(θ, z) = (3μ/h³)(L²/4 − z²)[−(ω_c + ω_r)·∂h/∂θ − 2·∂h/∂t],
//!   h = c − e·cos(θ − φ_e), Gümbel (half-Sommerfeld) cavitation p ≥ 0:
//!   * `"short_bearing_pi_film"`: the closed-form π-film forces of notes §5.2 (valid while the
//!     rotation term dominates);
//!   * `"short_bearing_numeric"`: p integrated over z in closed form and over θ numerically on
//!     a grid of 200–400 points, clipping p < 0, which also covers squeeze-dominated motion
//!     (notes §5.2 recommendation).
//!
//!   Both add the Petroff short-bearing drag torque T = −μ·(ω_c − ω_r)·R³·2π·L/(c·√(1 − ε²)).

use raceway_core::units::Length;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt::Debug;

// ---------------------------------------------------------------------------------------------
// Ball–pocket
// ---------------------------------------------------------------------------------------------

/// Effective radii (R_x, R_y) of a ball in a cylindrical pocket (notes §5.1): R_x = R_b = D/2
/// along the pocket axis (the entrainment direction), R_y = R_b·R_p/(R_p − R_b) (conformal),
/// with R_p = (D + C_p)/2 and C_p the **diametral** pocket clearance.
pub fn cylindrical_pocket_radii(ball_diameter: f64, pocket_clearance: f64) -> (f64, f64) {
    let rb = ball_diameter / 2.0;
    let rp = (ball_diameter + pocket_clearance) / 2.0;
    (rb, rb * rp / (rp - rb))
}

/// What a pocket law is told about one ball–pocket film.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PocketInput {
    /// Effective radius along the entrainment direction R_x (m).
    pub rx: f64,
    /// Effective radius across it R_y (m).
    pub ry: f64,
    /// Lubricant viscosity η0 (Pa s).
    pub viscosity: f64,
    /// Film thickness h (m, > 0).
    pub film_thickness: f64,
    /// Mean entrainment speed ũ (m/s); its magnitude is used.
    pub entrainment_speed: f64,
    /// Rate of change of the film ḣ (m/s); negative when the ball approaches the pocket.
    pub film_rate: f64,
}

/// Normal force of a ball–pocket film, repulsive positive (N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PocketForce {
    /// Entrainment (wedge) part F_h.
    pub wedge: f64,
    /// Squeeze part F_sq (0 when the squeeze term is off).
    pub squeeze: f64,
}

impl PocketForce {
    /// F_h + F_sq.
    pub fn total(&self) -> f64 {
        self.wedge + self.squeeze
    }
}

/// A ball–pocket hydrodynamic law, chosen in a scene by its `type` tag.
#[typetag::serde(tag = "type")]
pub trait PocketHydrodynamics: Send + Sync + Debug {
    /// Normal force of the film (N, repulsive positive).
    fn force(&self, input: &PocketInput) -> PocketForce;
}

/// Squeeze-film term of the pocket.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PocketSqueeze {
    /// No squeeze term (default; the paper does not say it adds one).
    #[default]
    Off,
    /// Rigid sphere and plane, both directions: F_sq = 6π·η0·R_x²·(−ḣ)/h (tensile when separating).
    RigidSphere,
    /// As `rigid_sphere`, but only while approaching (ḣ < 0): a separating film cavitates.
    RigidSphereCavitating,
}

fn default_film_floor() -> Length {
    Length::si(1e-9)
}

/// Brewe–Hamrock isoviscous-rigid ball–pocket force (scene tag `"brewe_hamrock"`), with an
/// optional squeeze term. Films thinner than `film_floor` (default 1 nm) are evaluated at the
/// floor so that the force stays finite; the bearing switches to contact (paper Eq. 17) well
/// before, at the composite roughness.
///
/// ```toml
/// pocket = { type = "brewe_hamrock", squeeze = "rigid_sphere_cavitating" }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BreweHamrock {
    /// Squeeze term (default `"off"`).
    #[serde(default)]
    pub squeeze: PocketSqueeze,
    /// Smallest film used in the formulas (default "1 nm").
    #[serde(default = "default_film_floor")]
    pub film_floor: Length,
}

impl Default for BreweHamrock {
    fn default() -> Self {
        BreweHamrock { squeeze: PocketSqueeze::Off, film_floor: default_film_floor() }
    }
}

impl BreweHamrock {
    /// F_h = η0·ũ·R_x·φ·[0.131·atan(α_r/2) + 1.683]·√(128·α_r·R_x/h) (notes §5.1).
    pub fn wedge_force(rx: f64, ry: f64, viscosity: f64, entrainment_speed: f64, h: f64) -> f64 {
        let ar = ry / rx;
        let phi = 1.0 / (1.0 + 2.0 / (3.0 * ar));
        let c = 0.131 * (ar / 2.0).atan() + 1.683;
        viscosity * entrainment_speed.abs() * rx * phi * c * (128.0 * ar * rx / h).sqrt()
    }
}

#[typetag::serde(name = "brewe_hamrock")]
impl PocketHydrodynamics for BreweHamrock {
    fn force(&self, i: &PocketInput) -> PocketForce {
        let h = i.film_thickness.max(self.film_floor.value());
        let wedge = Self::wedge_force(i.rx, i.ry, i.viscosity, i.entrainment_speed, h);
        let full = 6.0 * PI * i.viscosity * i.rx * i.rx * (-i.film_rate) / h;
        let squeeze = match self.squeeze {
            PocketSqueeze::Off => 0.0,
            PocketSqueeze::RigidSphere => full,
            PocketSqueeze::RigidSphereCavitating => full.max(0.0),
        };
        PocketForce { wedge, squeeze }
    }
}

/// Isoviscous-rigid line contact of a cylinder of radius `radius` on a plane over the length
/// `length` (Martin 1916, in Hamrock's *Fundamentals of Fluid Film Lubrication*:
/// H_min = 4.9·U/W′ with U = η0·ũ/(E′R), W′ = w′/(E′R)), inverted for the repulsive force
/// F = 4.9·η0·|ũ|·R·l/h (N) at the film h (m, > 0) and the mean entrainment speed ũ (m/s): the
/// film between a roller and its flat pocket wall (the roller bearing's pockets).
pub fn rigid_cylinder_wedge_force(
    radius: f64,
    length: f64,
    viscosity: f64,
    entrainment_speed: f64,
    h: f64,
) -> f64 {
    4.9 * viscosity * entrainment_speed.abs() * radius * length / h
}

/// No pocket film (scene tag `"none"`): the ball meets the pocket only by contact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoPocketFilm {}

#[typetag::serde(name = "none")]
impl PocketHydrodynamics for NoPocketFilm {
    fn force(&self, _input: &PocketInput) -> PocketForce {
        PocketForce::default()
    }
}

// ---------------------------------------------------------------------------------------------
// Cage land: short journal bearing
// ---------------------------------------------------------------------------------------------

/// What a land law is told: the geometry, the lubricant and the journal's motion in polar form
/// (notes §5.2). The journal is the cage land, the bearing the ring land.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LandInput {
    /// Journal radius R (m).
    pub radius: f64,
    /// Land width L (m).
    pub width: f64,
    /// Radial clearance c (m).
    pub clearance: f64,
    /// Lubricant viscosity μ (Pa s).
    pub viscosity: f64,
    /// Eccentricity ratio ε = e/c, 0 ≤ ε < 1.
    pub eccentricity_ratio: f64,
    /// ε̇ (1/s), positive when the journal moves towards the wall.
    pub eccentricity_rate: f64,
    /// Whirl speed φ̇_e of the eccentricity vector (rad/s).
    pub whirl_speed: f64,
    /// Journal (cage) spin ω_c (rad/s).
    pub journal_speed: f64,
    /// Bearing (ring) spin ω_r (rad/s), 0 for a fixed outer ring.
    pub bearing_speed: f64,
}

impl LandInput {
    /// Polar kinematics (ε, ε̇, φ_e, φ̇_e) from the eccentricity vector `e` (journal centre minus
    /// bearing centre, m) and its rate `e_dot` (m/s) in the plane of the land, for clearance `c`.
    /// At e = 0 the angle is taken along `e_dot` (so ε̇ = |ė|/c and φ̇_e = 0).
    pub fn polar(e: [f64; 2], e_dot: [f64; 2], c: f64) -> (f64, f64, f64, f64) {
        let r = e[0].hypot(e[1]);
        if r > 0.0 {
            let (cs, sn) = (e[0] / r, e[1] / r);
            let radial = e_dot[0] * cs + e_dot[1] * sn;
            let tangential = -e_dot[0] * sn + e_dot[1] * cs;
            (r / c, radial / c, e[1].atan2(e[0]), tangential / r)
        } else {
            (0.0, e_dot[0].hypot(e_dot[1]) / c, e_dot[1].atan2(e_dot[0]), 0.0)
        }
    }

    /// K = μ·R·L³/c², the force scale of the short bearing (N s).
    pub fn force_scale(&self) -> f64 {
        self.viscosity * self.radius * self.width.powi(3) / (self.clearance * self.clearance)
    }

    /// ω̄ = ω_c + ω_r − 2φ̇_e (rad/s).
    pub fn effective_speed(&self) -> f64 {
        self.journal_speed + self.bearing_speed - 2.0 * self.whirl_speed
    }

    /// Petroff short-bearing drag torque on the journal, T = −μ·(ω_c − ω_r)·R³·2π·L/(c·√(1 − ε²)).
    pub fn petroff_torque(&self, eps: f64) -> f64 {
        -self.viscosity
            * (self.journal_speed - self.bearing_speed)
            * self.radius.powi(3)
            * 2.0
            * PI
            * self.width
            / (self.clearance * (1.0 - eps * eps).sqrt())
    }
}

/// Film forces on the journal (cage), in the frame of the eccentricity vector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LandForce {
    /// Along ê, from the bearing centre to the journal centre (N); negative is restoring.
    pub radial: f64,
    /// Along ê rotated by +90° (N).
    pub tangential: f64,
    /// Viscous drag torque about the axis on the journal (N m).
    pub drag_torque: f64,
}

impl LandForce {
    /// The force in the plane's Cartesian axes for eccentricity angle `phi_e`.
    pub fn cartesian(&self, phi_e: f64) -> [f64; 2] {
        let (s, c) = phi_e.sin_cos();
        [self.radial * c - self.tangential * s, self.radial * s + self.tangential * c]
    }
}

/// A cage-land hydrodynamic law, chosen in a scene by its `type` tag.
#[typetag::serde(tag = "type")]
pub trait LandHydrodynamics: Send + Sync + Debug {
    /// Film forces and drag torque on the journal.
    fn force(&self, input: &LandInput) -> LandForce;
}

/// No land film (scene tag `"none"`): the cage meets its guide land only by contact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoLandFilm {}

#[typetag::serde(name = "none")]
impl LandHydrodynamics for NoLandFilm {
    fn force(&self, _input: &LandInput) -> LandForce {
        LandForce::default()
    }
}

fn default_max_eccentricity() -> f64 {
    0.995
}

/// Closed-form π-film short bearing (scene tag `"short_bearing_pi_film"`), notes §5.2:
///
/// * F_r = −K·[ |ω̄|·ε²/(1 − ε²)² + π·ε̇·(1 + 2ε²)/(2(1 − ε²)^(5/2)) ]
/// * F_t = s·K·[ |ω̄|·π·ε/(4(1 − ε²)^(3/2)) + 2ε·ε̇/(1 − ε²)² ]
///
/// with K = μRL³/c², ω̄ = ω_c + ω_r − 2φ̇_e and s = sign(ω̄). The notes write the formulas for
/// ω̄ > 0; for ω̄ < 0 the pressurised half-film is the mirror image about ê, which keeps F_r
/// and flips F_t (hence |ω̄| and s; checked against the numerical integration in the tests).
/// ε is capped at `max_eccentricity_ratio` (default 0.995), where the land should be in contact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShortBearingPiFilm {
    /// Largest ε used in the formulas (default 0.995).
    #[serde(default = "default_max_eccentricity")]
    pub max_eccentricity_ratio: f64,
}

impl Default for ShortBearingPiFilm {
    fn default() -> Self {
        ShortBearingPiFilm { max_eccentricity_ratio: default_max_eccentricity() }
    }
}

#[typetag::serde(name = "short_bearing_pi_film")]
impl LandHydrodynamics for ShortBearingPiFilm {
    fn force(&self, i: &LandInput) -> LandForce {
        let eps = i.eccentricity_ratio.clamp(0.0, self.max_eccentricity_ratio);
        let k = i.force_scale();
        let w = i.effective_speed();
        let s = if w < 0.0 { -1.0 } else { 1.0 };
        let q = 1.0 - eps * eps;
        let ed = i.eccentricity_rate;
        let radial =
            -k * (w.abs() * eps * eps / (q * q) + PI * ed * (1.0 + 2.0 * eps * eps) / (2.0 * q.powf(2.5)));
        let tangential = s * k * (w.abs() * PI * eps / (4.0 * q.powf(1.5)) + 2.0 * eps * ed / (q * q));
        LandForce { radial, tangential, drag_torque: i.petroff_torque(eps) }
    }
}

/// Errors in the parameters of a hydrodynamic law.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HydroError {
    /// Parameters outside their valid range.
    #[error("{0}")]
    Invalid(String),
}

fn default_points() -> usize {
    360
}

/// Short bearing integrated numerically over the angle (scene tag `"short_bearing_numeric"`),
/// notes §5.2 recommendation. With ψ = θ − φ_e, the pressure integrated over the width is
/// P(ψ) = ∫p dz = (μL³/c²)·[ε̇·cos ψ − ω̄·ε·sin ψ/2]/(1 − ε·cos ψ)³ (exact in z), clipped at 0
/// (Gümbel), and F = −R·∫ P(ψ)·(cos ψ, sin ψ) dψ by the midpoint rule on `points` nodes
/// (default 360; the notes recommend 200–400). ε is capped as in [`ShortBearingPiFilm`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ShortBearingNumericParams", into = "ShortBearingNumericParams")]
pub struct ShortBearingNumeric {
    points: usize,
    max_eccentricity_ratio: f64,
}

/// Parameters of [`ShortBearingNumeric`] as a scene writes them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShortBearingNumericParams {
    /// Number of angular nodes, 16 to 100 000 (default 360).
    #[serde(default = "default_points")]
    pub points: usize,
    /// Largest ε used (default 0.995).
    #[serde(default = "default_max_eccentricity")]
    pub max_eccentricity_ratio: f64,
}

impl TryFrom<ShortBearingNumericParams> for ShortBearingNumeric {
    type Error = HydroError;
    fn try_from(p: ShortBearingNumericParams) -> Result<Self, HydroError> {
        ShortBearingNumeric::new(p.points, p.max_eccentricity_ratio)
    }
}
impl From<ShortBearingNumeric> for ShortBearingNumericParams {
    fn from(s: ShortBearingNumeric) -> Self {
        ShortBearingNumericParams { points: s.points, max_eccentricity_ratio: s.max_eccentricity_ratio }
    }
}

impl Default for ShortBearingNumeric {
    fn default() -> Self {
        ShortBearingNumeric { points: default_points(), max_eccentricity_ratio: default_max_eccentricity() }
    }
}

impl ShortBearingNumeric {
    /// A law with `points` angular nodes (16 to 100 000) and ε capped at `max_eccentricity_ratio`
    /// (in (0, 1)).
    pub fn new(points: usize, max_eccentricity_ratio: f64) -> Result<Self, HydroError> {
        if !(16..=100_000).contains(&points) {
            return Err(HydroError::Invalid(format!(
                "points = {points}: use 16 to 100000 angular nodes (200-400 is enough)"
            )));
        }
        if !(max_eccentricity_ratio > 0.0 && max_eccentricity_ratio < 1.0) {
            return Err(HydroError::Invalid(format!(
                "max_eccentricity_ratio = {max_eccentricity_ratio} must lie in (0, 1)"
            )));
        }
        Ok(ShortBearingNumeric { points, max_eccentricity_ratio })
    }

    /// Width-integrated film pressure P(ψ) = ∫p dz (N/m) at ψ = θ − φ_e, clipped at 0.
    pub fn width_pressure(i: &LandInput, eps: f64, psi: f64) -> f64 {
        let (s, c) = psi.sin_cos();
        let scale = i.viscosity * i.width.powi(3) / (i.clearance * i.clearance);
        let p =
            scale * (i.eccentricity_rate * c - i.effective_speed() * eps * s / 2.0) / (1.0 - eps * c).powi(3);
        p.max(0.0)
    }
}

#[typetag::serde(name = "short_bearing_numeric")]
impl LandHydrodynamics for ShortBearingNumeric {
    fn force(&self, i: &LandInput) -> LandForce {
        let eps = i.eccentricity_ratio.clamp(0.0, self.max_eccentricity_ratio);
        let n = self.points;
        let d = 2.0 * PI / n as f64;
        let (mut fr, mut ft) = (0.0, 0.0);
        for j in 0..n {
            let psi = (j as f64 + 0.5) * d;
            let p = Self::width_pressure(i, eps, psi);
            let (s, c) = psi.sin_cos();
            fr -= p * c;
            ft -= p * s;
        }
        LandForce {
            radial: fr * i.radius * d,
            tangential: ft * i.radius * d,
            drag_torque: i.petroff_torque(eps),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Martin's 4.9 from the Reynolds equation integrated in the test: a rigid cylinder on a
    /// plane, gap h = h0 (1 + X²) with x = X √(2 R h0), dp/dx = 12 η ũ (h − h_c)/h³ from p = 0 far
    /// upstream to the Reynolds exit X_c where p = dp/dx = 0 (found by bisection); then
    /// w′ = 24 η ũ R/h0 ∫∫ (s² − X_c²)/(1 + s²)³ ds dX. The constant 4.9 is Martin's rounding of
    /// 4.896 (Hamrock), so the tolerance is 0.2 %.
    #[test]
    fn rigid_cylinder_film_matches_a_reynolds_integration() {
        let dx: f64 = 1e-4;
        let pressure_end = |xc: f64| {
            // ∫ of (s² − X_c²)/(1 + s²)³ ds up to X_c, and its integral: (P(X_c), ∫P)
            // upstream of −50 the integrand is s⁻⁴: P(−50) = 1/(3·50³), ∫P = 1/(6·50²)
            let (mut x, mut p, mut w) =
                (-50.0f64, 1.0 / (3.0 * 50.0f64.powi(3)), 1.0 / (6.0 * 50.0f64.powi(2)));
            while x < xc {
                let h = dx.min(xc - x);
                let m = x + 0.5 * h;
                let dp = (m * m - xc * xc) / (1.0 + m * m).powi(3);
                w += (p + 0.5 * dp * h) * h;
                p += dp * h;
                x += h;
            }
            (p, w)
        };
        let (mut lo, mut hi) = (0.1, 1.0);
        for _ in 0..50 {
            let mid = 0.5 * (lo + hi);
            if pressure_end(mid).0 > 0.0 { lo = mid } else { hi = mid }
        }
        let xc = 0.5 * (lo + hi);
        let (_, w) = pressure_end(xc);
        let (r, l, eta, u, h0) = (5.5e-3, 2.0e-3, 0.02, 7.0, 3.0e-6);
        let reynolds = 24.0 * eta * u * r / h0 * w * l;
        let martin = rigid_cylinder_wedge_force(r, l, eta, u, h0);
        eprintln!("measured: Reynolds exit X_c {xc:.4}, constant {:.4} (Martin 4.9)", 24.0 * w);
        assert!((xc - 0.4751).abs() < 2e-3, "Reynolds exit {xc}");
        assert!(rel(martin, reynolds) < 2e-3, "{martin} against {reynolds} (4.9 against {})", 24.0 * w);
    }

    #[test]
    fn pocket_force_matches_notes_table() {
        // notes §5.1 (D = 12.3 mm, C_p = 0.2 mm, η0 = 0.033 Pa s), printed to 3–4 digits;
        // tolerance 1 % (issue), the table's rounding is ≤ 0.2 %.
        let (rx, ry) = cylindrical_pocket_radii(12.3e-3, 0.2e-3);
        assert!(rel(rx, 6.15e-3) < 1e-12 && rel(ry, 384.4e-3) < 1e-4 && rel(ry / rx, 62.5) < 1e-3, "{ry}");
        let law = BreweHamrock::default();
        let table =
            [(1e-6, [1.327, 2.654, 13.27]), (10e-6, [0.420, 0.839, 4.197]), (50e-6, [0.188, 0.375, 1.877])];
        for (h, row) in table {
            for (u, f_ref) in [0.5, 1.0, 5.0].into_iter().zip(row) {
                let i = PocketInput {
                    rx,
                    ry,
                    viscosity: 0.033,
                    film_thickness: h,
                    entrainment_speed: u,
                    film_rate: -1.0,
                };
                let f = law.force(&i);
                assert!(rel(f.total(), f_ref) < 0.01, "h = {h}, u = {u}: {} vs {f_ref}", f.total());
                assert_eq!(f.squeeze, 0.0);
            }
        }
    }

    #[test]
    fn pocket_force_inverts_the_film_formula() {
        // H_min = 128 α_r φ² C² (U/W)² evaluated at F_h must give back h (identity, 1e-12).
        let (rx, ry) = cylindrical_pocket_radii(12.3e-3, 0.2e-3);
        let (eta, u, h, ep) = (0.033, 2.0, 7e-6, 7.8e9);
        let f = BreweHamrock::wedge_force(rx, ry, eta, u, h);
        let ar = ry / rx;
        let phi = 1.0 / (1.0 + 2.0 / (3.0 * ar));
        let c = 0.131 * (ar / 2.0).atan() + 1.683;
        let (uu, ww) = (eta * u / (ep * rx), f / (ep * rx * rx));
        let h_back = 128.0 * ar * phi * phi * c * c * (uu / ww).powi(2) * rx;
        assert!(rel(h_back, h) < 1e-12, "{h_back}");
    }

    #[test]
    fn pocket_squeeze_term() {
        // F_sq = 6π η R² (−ḣ)/h (notes §5.1), by hand: η 0.033, R 6.15 mm, ḣ −1 mm/s, h 10 µm.
        let (rx, ry) = cylindrical_pocket_radii(12.3e-3, 0.2e-3);
        let mut i = PocketInput {
            rx,
            ry,
            viscosity: 0.033,
            film_thickness: 10e-6,
            entrainment_speed: 1.0,
            film_rate: -1e-3,
        };
        let want = 6.0 * PI * 0.033 * rx * rx * 1e-3 / 10e-6;
        let both = BreweHamrock { squeeze: PocketSqueeze::RigidSphere, ..Default::default() };
        let cav = BreweHamrock { squeeze: PocketSqueeze::RigidSphereCavitating, ..Default::default() };
        assert!(rel(both.force(&i).squeeze, want) < 1e-12);
        assert!(rel(cav.force(&i).squeeze, want) < 1e-12);
        i.film_rate = 1e-3;
        assert!(rel(both.force(&i).squeeze, -want) < 1e-12);
        assert_eq!(cav.force(&i).squeeze, 0.0);
    }

    /// The `check_short_bearing2.py` geometry: μ 0.033 Pa s, R 35 mm, L 8 mm, c 0.2 mm.
    fn land(eps: f64, w: f64, ed: f64, pd: f64) -> LandInput {
        LandInput {
            radius: 0.035,
            width: 0.008,
            clearance: 0.2e-3,
            viscosity: 0.033,
            eccentricity_ratio: eps,
            eccentricity_rate: ed,
            whirl_speed: pd,
            journal_speed: w,
            bearing_speed: 0.0,
        }
    }

    #[test]
    fn pi_film_closed_form_matches_the_script() {
        // check_short_bearing2.py closed-form columns (printed to 16 digits); tolerance 1e-9.
        let law = ShortBearingPiFilm::default();
        for (i, fr, ft) in [
            (land(0.3, 300.0, 0.0, 0.0), -0.482028740490279, 1.2038219455369856),
            (land(0.3, 300.0, 0.0, 50.0), -0.321352493660186, 0.8025479636913236),
            (land(0.7, 300.0, 0.0, 0.0), -8.355432525951558, 6.694927306865835),
            (land(0.7, 300.0, 0.0, 50.0), -5.570288350634371, 4.463284871243889),
            (land(0.3, 300.0, 20.0, 30.0), -1.0794007192462611, 1.1772925522030457),
            (land(0.7, 300.0, 20.0, 30.0), -11.63521663424186, 6.947452802816773),
        ] {
            let f = law.force(&i);
            assert!(rel(f.radial, fr) < 1e-9 && rel(f.tangential, ft) < 1e-9, "{i:?}: {f:?}");
        }
    }

    #[test]
    fn numeric_agrees_with_closed_form_in_pi_film_regime() {
        // Rotation-dominated (steady and whirling): the numerical integration (360 points) must
        // reproduce the π-film closed form, which the script confirmed to 1e-9 with 2e5 points.
        // Midpoint rule with the two cavitation kinks: error O(Δψ²), growing as the pressure
        // peak sharpens with ε; tolerance 2e-4 relative up to ε = 0.7, 5e-4 at ε = 0.9.
        let (cf, num) = (ShortBearingPiFilm::default(), ShortBearingNumeric::default());
        for eps in [0.1, 0.3, 0.7, 0.9] {
            let tol = if eps > 0.8 { 5e-4 } else { 2e-4 };
            for (w, pd) in [(300.0, 0.0), (300.0, 50.0), (-300.0, 0.0), (-300.0, -100.0)] {
                let i = land(eps, w, 0.0, pd);
                let (a, b) = (cf.force(&i), num.force(&i));
                assert!(rel(b.radial, a.radial) < tol, "ε {eps} ω {w} φ̇ {pd}: {b:?} vs {a:?}");
                assert!(rel(b.tangential, a.tangential) < tol, "ε {eps} ω {w} φ̇ {pd}: {b:?} vs {a:?}");
            }
        }
        // The notes' recommended range: 200 points already within 5e-4 at ε = 0.7.
        let coarse = ShortBearingNumeric::new(200, 0.995).unwrap();
        let i = land(0.7, 300.0, 0.0, 0.0);
        assert!(rel(coarse.force(&i).radial, cf.force(&i).radial) < 5e-4);
    }

    #[test]
    fn pure_squeeze_differs_from_closed_form_as_the_notes_say() {
        // check_short_bearing2.py, pure squeeze ε̇ = 2 1/s, no rotation (2e5-point integration):
        // numeric F_r = −0.11497046 N (ε 0.3), −0.97820520 N (ε 0.7), F_t = 0 by symmetry;
        // closed form −0.06937777, −0.49508706 N, with a spurious F_t = K·2εε̇/(1 − ε²)².
        // Notes: direct integration gives "up to about 2×" the closed-form squeeze part
        // (here 1.66× and 1.98×). Tolerance on the numeric values 2e-4 relative.
        let (cf, num) = (ShortBearingPiFilm::default(), ShortBearingNumeric::default());
        for (eps, fr_num, fr_cf) in [
            (0.3, -0.11497046228641779, -0.06937777268540381),
            (0.7, -0.9782052033384262, -0.4950870613480617),
        ] {
            let i = land(eps, 0.0, 2.0, 0.0);
            let (a, b) = (cf.force(&i), num.force(&i));
            assert!(rel(b.radial, fr_num) < 2e-4, "ε {eps}: {b:?}");
            assert!(rel(a.radial, fr_cf) < 1e-9, "ε {eps}: {a:?}");
            assert!(b.tangential.abs() < 1e-9 * b.radial.abs(), "{b:?}");
            let k = i.force_scale();
            let q = 1.0 - eps * eps;
            assert!(rel(a.tangential, k * 2.0 * eps * 2.0 / (q * q)) < 1e-12);
            let ratio = b.radial / a.radial;
            assert!(ratio > 1.5 && ratio < 2.1, "ratio {ratio}");
        }
        // Rotation plus a strong squeeze (ε̇ = 20 1/s): the cavitation boundary moves and the
        // two differ by ≈ 16 % at ε = 0.3 (script: numeric −1.2577157 N, π-film −1.0794007 N).
        let i = land(0.3, 300.0, 20.0, 30.0);
        assert!(rel(num.force(&i).radial, -1.2577156705182213) < 2e-4, "{:?}", num.force(&i));
        assert!(rel(num.force(&i).tangential, 1.1474802266736919) < 2e-4, "{:?}", num.force(&i));
    }

    #[test]
    fn cartesian_and_polar_helpers() {
        // A journal displaced along +y, whirling at 10 rad/s: ε̇ = 0, φ̇ = 10, φ_e = π/2 (exact).
        let c = 0.2e-3;
        let (eps, ed, phi, pd) = LandInput::polar([0.0, 0.1e-3], [-1e-3, 0.0], c);
        assert!((eps - 0.5).abs() < 1e-15 && ed.abs() < 1e-12 && (phi - PI / 2.0).abs() < 1e-15);
        assert!((pd - 10.0).abs() < 1e-12, "{pd}");
        // Radial (restoring) force points to −y; tangential (+90° from ê = +y) points to −x.
        let f = LandForce { radial: -2.0, tangential: 1.0, drag_torque: 0.0 }.cartesian(phi);
        assert!((f[0] + 1.0).abs() < 1e-15 && (f[1] + 2.0).abs() < 1e-15, "{f:?}");
        // Petroff torque opposes the relative spin: 2π μ R³ L ω/c at ε = 0 (formula, 1e-12).
        let i = land(0.0, 300.0, 0.0, 0.0);
        let want = -2.0 * PI * 0.033 * 0.035f64.powi(3) * 0.008 * 300.0 / c;
        assert!(rel(ShortBearingPiFilm::default().force(&i).drag_torque, want) < 1e-12);
    }

    #[test]
    fn laws_deserialise_from_scene_tables() {
        #[derive(Deserialize)]
        struct S {
            pocket: Box<dyn PocketHydrodynamics>,
            land: Box<dyn LandHydrodynamics>,
        }
        let s: S = toml::from_str(
            r#"
pocket = { type = "brewe_hamrock", squeeze = "rigid_sphere", film_floor = "0.01 um" }
land = { type = "short_bearing_numeric", points = 400 }
"#,
        )
        .unwrap();
        let i = PocketInput {
            rx: 6e-3,
            ry: 0.3,
            viscosity: 0.03,
            film_thickness: 1e-9,
            entrainment_speed: 1.0,
            film_rate: -1e-3,
        };
        // The floor (10 nm) applies: the same as an explicit 10 nm film.
        let at_floor = s.pocket.force(&PocketInput { film_thickness: 1e-8, ..i });
        assert_eq!(s.pocket.force(&i), at_floor);
        let l = land(0.3, 300.0, 0.0, 0.0);
        let four_hundred = ShortBearingNumeric::new(400, 0.995).unwrap().force(&l);
        assert_eq!(s.land.force(&l), four_hundred);
        let err = |t: &str| toml::from_str::<S>(t).err().expect(t).to_string();
        let pocket = r#"pocket = { type = "brewe_hamrock" }"#;
        assert!(
            err(&format!("{pocket}\nland = {{ type = \"short_bearing_numeric\", points = 4 }}"))
                .contains("points = 4")
        );
        assert!(
            err(&format!("{pocket}\nland = {{ type = \"short_bearing_pi_film\", eps = 0.9 }}"))
                .contains("unknown field")
        );
        assert!(err("pocket = { type = \"brewe_hamrock\", film_floor = 1e-9 }\nland = { type = \"short_bearing_pi_film\" }").contains("bare number"));
    }
}
