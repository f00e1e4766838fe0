//! Elastohydrodynamic film thickness of elliptical point contacts (physics-notes §4.1).
//!
//! The base law is Hamrock & Dowson's isothermal, fully flooded regression (Hamrock & Dowson
//! 1977, *Isothermal EHL of point contacts, Part III*, ASME J. Lubr. Technol. 99:264–276; also
//! Hamrock 1994, *Fundamentals of Fluid Film Lubrication*):
//!
//! * H_c = h_c/R_x = 2.69·U^0.67·G^0.53·W^−0.067·(1 − 0.61·e^(−0.73k))
//! * H_min = h_min/R_x = 3.63·U^0.68·G^0.49·W^−0.073·(1 − e^(−0.68k))
//!
//! with U = η0·ũ/(E′R_x), G = α_p·E′, W = Q/(E′R_x²) and the ellipticity k = a/b of §2; ũ is the
//! mean entrainment speed along x (the direction of R_x). The regression was fitted for
//! 1 ≤ k ≤ 8 and the materials and speeds of steel rolling bearings; ball–race contacts
//! (k ≈ 5–10) are at or just beyond its upper k. It assumes entrainment along the smaller
//! radius (R_x ≤ R_y, as in a ball–race contact), so that k = a/b ≥ 1 is the ellipticity that
//! [`PointContact`] gives; entrainment along the major axis (k < 1 in Hamrock–Dowson's sense)
//! is outside its range and not handled here.
//!
//! Two optional multiplicative corrections, both **off by default** (factor 1):
//!
//! * **Starvation** (Hamrock & Dowson 1977, *Part IV: Starvation results*, ASME J. Lubr.
//!   Technol. 99:15–23, as given in Hamrock 1994 ch. 18; quoted from those texts, not checked
//!   against the original tables): with the dimensionless inlet distance m = 1 + x_inlet/b
//!   (meniscus distance from the contact centre over the semi-axis b in the rolling direction),
//!   the fully flooded limits are m*_c = 1 + 3.06·[(R_x/b)²·H_c]^0.58 and
//!   m*_min = 1 + 3.34·[(R_x/b)²·H_min]^0.56; for m < m* the films scale by
//!   ((m − 1)/(m* − 1))^0.29 (central) and ((m − 1)/(m*_min − 1))^0.25 (minimum).
//! * **Inlet shear heating** (thermal reduction φ_T, applied to both films), with the thermal
//!   loading number L = β·η0·ũ²/k_f:
//!   * Murch & Wilson (1975), *A thermal elastohydrodynamic inlet zone analysis*, ASME J. Lubr.
//!     Technol. 97:212–216, pure rolling: φ_T = 3.94/(3.94 + L^0.62);
//!   * Gupta, Cheng, Zhu, Forster & Schrand (1992), *Viscoelastic effects in MIL-L-7808-type
//!     lubricant, Part I*, STLE Tribol. Trans. 35:269–274, with sliding (extending Wilson & Sheu
//!     1983): φ_T = [1 − 13.2·(p_h/E′)·L^0.42] / [1 + 0.213·(1 + 2.23·S^0.83)·L^0.64], where p_h
//!     is the Hertz peak pressure and S the slide-to-roll ratio.
//!
//!   Both are quoted as they appear in the secondary literature (the notes only say that
//!   `Baomaokuan/Bearing` applies "an inlet thermal correction"); treat them as implementer
//!   choices.

use crate::hertz::PointContact;
use crate::quantities::ThermalLoading;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;

/// The dimensionless groups of Hamrock & Dowson (physics-notes §4.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DimensionlessGroups {
    /// Speed parameter U = η0·ũ/(E′R_x).
    pub speed: f64,
    /// Material parameter G = α_p·E′.
    pub material: f64,
    /// Load parameter W = Q/(E′R_x²).
    pub load: f64,
    /// Ellipticity k = a/b.
    pub ellipticity: f64,
}

impl DimensionlessGroups {
    /// Groups of a contact under load `load` (N) at mean entrainment speed `entrainment_speed`
    /// (m/s, its magnitude is used), with inlet viscosity `viscosity` (Pa s) and
    /// pressure–viscosity coefficient `pressure_viscosity` (1/Pa).
    pub fn new(
        contact: &PointContact,
        load: f64,
        entrainment_speed: f64,
        viscosity: f64,
        pressure_viscosity: f64,
    ) -> Self {
        let (ep, rx) = (contact.e_prime, contact.rx);
        DimensionlessGroups {
            speed: viscosity * entrainment_speed.abs() / (ep * rx),
            material: pressure_viscosity * ep,
            load: load / (ep * rx * rx),
            ellipticity: contact.k,
        }
    }

    /// Hamrock–Dowson central film H_c = h_c/R_x = 2.69 U^0.67 G^0.53 W^−0.067 (1 − 0.61 e^(−0.73k)).
    pub fn central_film(&self) -> f64 {
        2.69 * self.speed.powf(0.67)
            * self.material.powf(0.53)
            * self.load.powf(-0.067)
            * (1.0 - 0.61 * (-0.73 * self.ellipticity).exp())
    }

    /// Hamrock–Dowson minimum film H_min = h_min/R_x = 3.63 U^0.68 G^0.49 W^−0.073 (1 − e^(−0.68k)).
    pub fn minimum_film(&self) -> f64 {
        3.63 * self.speed.powf(0.68)
            * self.material.powf(0.49)
            * self.load.powf(-0.073)
            * (1.0 - (-0.68 * self.ellipticity).exp())
    }
}

/// What a film-thickness law is told about one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmInput {
    /// The Hertz contact (radii, E′, ellipticity); x is the entrainment direction.
    pub contact: PointContact,
    /// Normal load Q (N).
    pub load: f64,
    /// Mean entrainment speed ũ = (u_a + u_b)/2 along x (m/s); its magnitude is used.
    pub entrainment_speed: f64,
    /// Slide-to-roll ratio S = |u_a − u_b|/ũ (used by the Gupta thermal factor only).
    pub slide_roll_ratio: f64,
    /// Inlet (ambient-pressure) viscosity η0 (Pa s).
    pub viscosity: f64,
    /// Pressure–viscosity coefficient α_p (1/Pa).
    pub pressure_viscosity: f64,
}

/// Central and minimum film thickness (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmThicknesses {
    /// Central film thickness h_c (m).
    pub central: f64,
    /// Minimum film thickness h_min (m).
    pub minimum: f64,
}

/// A film-thickness law, chosen in a scene by its `type` tag; user crates may add their own.
#[typetag::serde(tag = "type")]
pub trait FilmThickness: Send + Sync + Debug {
    /// Film thickness of one contact. An unloaded contact (Q ≤ 0) or one without entrainment
    /// (ũ = 0) has no EHL film: both thicknesses are 0.
    fn thickness(&self, input: &FilmInput) -> FilmThicknesses;
}

/// Starvation correction (off by default).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum Starvation {
    /// Fully flooded inlet: factor 1.
    #[default]
    Off,
    /// Hamrock & Dowson (1977, Part IV) inlet-distance law; see the module docs.
    HamrockDowson {
        /// Dimensionless inlet distance m = 1 + x_inlet/b (> 1; fully flooded when m ≥ m*).
        inlet_distance: f64,
    },
}

impl Starvation {
    /// Factors (central, minimum) for the fully flooded dimensionless films `h_c`, `h_min`
    /// (over R_x) and the ratio R_x/b.
    pub fn factors(&self, h_c: f64, h_min: f64, rx_over_b: f64) -> (f64, f64) {
        match *self {
            Starvation::Off => (1.0, 1.0),
            Starvation::HamrockDowson { inlet_distance: m } => {
                let s = rx_over_b * rx_over_b;
                let m_c = 1.0 + 3.06 * (s * h_c).powf(0.58);
                let m_min = 1.0 + 3.34 * (s * h_min).powf(0.56);
                let f = |m_star: f64, e: f64| {
                    if m >= m_star { 1.0 } else { ((m - 1.0).max(0.0) / (m_star - 1.0)).powf(e) }
                };
                (f(m_c, 0.29), f(m_min, 0.25))
            }
        }
    }
}

/// Inlet shear-heating (thermal) reduction (off by default).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum InletHeating {
    /// Isothermal inlet: factor 1.
    #[default]
    Off,
    /// Murch & Wilson (1975), pure rolling: φ_T = 3.94/(3.94 + L^0.62).
    MurchWilson {
        /// β·η0/k_f (s²/m²), so that L = thermal_loading·ũ².
        thermal_loading: ThermalLoading,
    },
    /// Gupta et al. (1992): φ_T = [1 − 13.2 (p_h/E′) L^0.42]/[1 + 0.213 (1 + 2.23 S^0.83) L^0.64].
    Gupta {
        /// β·η0/k_f (s²/m²), so that L = thermal_loading·ũ².
        thermal_loading: ThermalLoading,
    },
}

impl InletHeating {
    /// Thermal reduction factor φ_T at entrainment speed `u` (m/s), slide-to-roll ratio `srr`,
    /// Hertz peak pressure `p_h` (Pa) and effective modulus `e_prime` (Pa). Never negative.
    pub fn factor(&self, u: f64, srr: f64, p_h: f64, e_prime: f64) -> f64 {
        match *self {
            InletHeating::Off => 1.0,
            InletHeating::MurchWilson { thermal_loading } => {
                let l = thermal_loading.value() * u * u;
                3.94 / (3.94 + l.powf(0.62))
            }
            InletHeating::Gupta { thermal_loading } => {
                let l = thermal_loading.value() * u * u;
                let num = 1.0 - 13.2 * (p_h / e_prime) * l.powf(0.42);
                let den = 1.0 + 0.213 * (1.0 + 2.23 * srr.abs().powf(0.83)) * l.powf(0.64);
                (num / den).max(0.0)
            }
        }
    }
}

/// No film (scene tag `"none"`): both thicknesses 0, so traction laws see boundary contact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoFilm {}

#[typetag::serde(name = "none")]
impl FilmThickness for NoFilm {
    fn thickness(&self, _input: &FilmInput) -> FilmThicknesses {
        FilmThicknesses { central: 0.0, minimum: 0.0 }
    }
}

/// Hamrock–Dowson film thickness (scene tag `"hamrock_dowson"`), with optional starvation and
/// inlet-heating factors; both default to off.
///
/// ```toml
/// film = { type = "hamrock_dowson" }
/// film = { type = "hamrock_dowson", starvation = { model = "hamrock_dowson", inlet_distance = 4.0 },
///          inlet_heating = { model = "murch_wilson", thermal_loading = "7e-3 s^2/m^2" } }
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HamrockDowson {
    /// Starvation correction; default off.
    #[serde(default)]
    pub starvation: Starvation,
    /// Inlet shear-heating correction; default off.
    #[serde(default)]
    pub inlet_heating: InletHeating,
}

#[typetag::serde(name = "hamrock_dowson")]
impl FilmThickness for HamrockDowson {
    fn thickness(&self, input: &FilmInput) -> FilmThicknesses {
        if input.load.is_nan() || input.load <= 0.0 || input.entrainment_speed == 0.0 {
            return FilmThicknesses { central: 0.0, minimum: 0.0 };
        }
        let c = &input.contact;
        let g = DimensionlessGroups::new(
            c,
            input.load,
            input.entrainment_speed,
            input.viscosity,
            input.pressure_viscosity,
        );
        let (h_c, h_min) = (g.central_film(), g.minimum_film());
        let (s_c, s_min) = match self.starvation {
            Starvation::Off => (1.0, 1.0),
            s => {
                let (a, b) = c.semi_axes(input.load);
                // b is the semi-axis along the smaller radius; for entrainment along R_x < R_y
                // that is the rolling direction.
                let b_roll = if c.rx <= c.ry { b } else { a };
                s.factors(h_c, h_min, c.rx / b_roll)
            }
        };
        let phi_t = self.inlet_heating.factor(
            input.entrainment_speed.abs(),
            input.slide_roll_ratio,
            c.peak_pressure(input.load),
            c.e_prime,
        );
        FilmThicknesses { central: h_c * c.rx * s_c * phi_t, minimum: h_min * c.rx * s_min * phi_t }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hertz::{HertzMethod, effective_modulus};

    /// Table-2 left bearing at 5400 rpm (physics-notes §4.1, `ehl_pocket_line.py`).
    fn table2_input(inner: bool, method: HertzMethod) -> FilmInput {
        let (d, dm) = (12.3e-3, 65.004e-3);
        let (q, alpha, f): (f64, f64, f64) =
            if inner { (308.7, 18.57f64.to_radians(), 0.52) } else { (321.4, 17.53f64.to_radians(), 0.53) };
        let gamma = d * alpha.cos() / dm;
        let rx = if inner { d * (1.0 - gamma) / 2.0 } else { d * (1.0 + gamma) / 2.0 };
        let ry = f * d / (2.0 * f - 1.0);
        let ep = effective_modulus(208e9, 0.3, 208e9, 0.3);
        let wi = 5400.0 * std::f64::consts::PI / 30.0;
        let u = dm / 4.0 * (1.0 - gamma * gamma) * wi;
        FilmInput {
            contact: PointContact::new(rx, ry, ep, method).unwrap(),
            load: q,
            entrainment_speed: u,
            slide_roll_ratio: 0.0,
            viscosity: 0.033,
            pressure_viscosity: 1.28e-8,
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn notes_test_vector_groups_and_films() {
        // physics-notes §4.1 table (Hamrock–Brewe k, as the script): inner U 2.544e-10,
        // W 5.302e-5, k 9.311, h_c 0.673 µm, h_min 0.560 µm; outer U 1.768e-10, W 2.668e-5,
        // k 5.779, h_c 0.787 µm, h_min 0.650 µm; G = 2926. Tolerance 1 % (issue), the table's
        // rounding is 0.1 %.
        let law = HamrockDowson::default();
        for (inner, u, w, k, hc, hmin) in [
            (true, 2.544e-10, 5.302e-5, 9.311, 0.673e-6, 0.560e-6),
            (false, 1.768e-10, 2.668e-5, 5.779, 0.787e-6, 0.650e-6),
        ] {
            let i = table2_input(inner, HertzMethod::HamrockBrewe);
            let g = DimensionlessGroups::new(&i.contact, i.load, i.entrainment_speed, 0.033, 1.28e-8);
            assert!(rel(g.speed, u) < 1e-3, "U {}", g.speed);
            assert!(rel(g.load, w) < 1e-3, "W {}", g.load);
            assert!(rel(g.ellipticity, k) < 1e-3, "k {}", g.ellipticity);
            assert!(rel(g.material, 2926.0) < 1e-3, "G {}", g.material);
            let h = law.thickness(&i);
            assert!(rel(h.central, hc) < 0.01, "h_c {}", h.central);
            assert!(rel(h.minimum, hmin) < 0.01, "h_min {}", h.minimum);
            // With the exact Hertz k (9.198 / 5.784) the films move by < 0.1 %: still within 1 %.
            let h_exact = law.thickness(&table2_input(inner, HertzMethod::Exact));
            assert!(rel(h_exact.central, hc) < 0.01 && rel(h_exact.minimum, hmin) < 0.01, "{h_exact:?}");
        }
    }

    #[test]
    fn factors_default_off_and_reduce_when_on() {
        let i = table2_input(true, HertzMethod::Exact);
        let base = HamrockDowson::default().thickness(&i);
        // Defaults are exactly the isothermal, fully flooded films.
        let explicit = HamrockDowson { starvation: Starvation::Off, inlet_heating: InletHeating::Off };
        assert_eq!(explicit.thickness(&i), base);

        // Murch–Wilson at L = 1: φ_T = 3.94/4.94 = 0.79757 (formula value, 1e-9).
        let tl = ThermalLoading::si(1.0 / (i.entrainment_speed * i.entrainment_speed));
        let mw =
            HamrockDowson { inlet_heating: InletHeating::MurchWilson { thermal_loading: tl }, ..explicit };
        let h = mw.thickness(&i);
        assert!(rel(h.central / base.central, 3.94 / 4.94) < 1e-9, "{h:?}");
        // Gupta at L = 1, S = 0: [1 − 13.2 p_h/E′]/1.213.
        let gu = HamrockDowson { inlet_heating: InletHeating::Gupta { thermal_loading: tl }, ..explicit };
        let p_h = i.contact.peak_pressure(i.load);
        let want = (1.0 - 13.2 * p_h / i.contact.e_prime) / 1.213;
        assert!(rel(gu.thickness(&i).minimum / base.minimum, want) < 1e-9);

        // Starvation: a far inlet is fully flooded; m = 1 gives no film; in between it lies
        // strictly between.
        let st =
            |m| HamrockDowson { starvation: Starvation::HamrockDowson { inlet_distance: m }, ..explicit };
        assert_eq!(st(1e6).thickness(&i), base);
        assert_eq!(st(1.0).thickness(&i).central, 0.0);
        let mid = st(1.5).thickness(&i);
        assert!(mid.central > 0.0 && mid.central < base.central, "{mid:?}");
        // Check one value by hand: m* = 1 + 3.06 [(R_x/b)² H_c]^0.58, factor ((m−1)/(m*−1))^0.29.
        let (_, b) = i.contact.semi_axes(i.load);
        let hc = base.central / i.contact.rx;
        let m_star = 1.0 + 3.06 * ((i.contact.rx / b).powi(2) * hc).powf(0.58);
        assert!(m_star > 1.5, "inlet 1.5 must starve this contact (m* = {m_star})");
        assert!(rel(mid.central / base.central, (0.5 / (m_star - 1.0)).powf(0.29)) < 1e-9);
    }

    #[test]
    fn no_film_without_load_or_entrainment() {
        let mut i = table2_input(true, HertzMethod::Exact);
        i.load = 0.0;
        assert_eq!(HamrockDowson::default().thickness(&i).central, 0.0);
        let mut i = table2_input(true, HertzMethod::Exact);
        i.entrainment_speed = 0.0;
        assert_eq!(HamrockDowson::default().thickness(&i).minimum, 0.0);
    }

    #[test]
    fn scene_table_deserialises_and_rejects_mistakes() {
        #[derive(Deserialize)]
        struct S {
            film: Box<dyn FilmThickness>,
        }
        let s: S = toml::from_str(
            r#"film = { type = "hamrock_dowson", inlet_heating = { model = "murch_wilson", thermal_loading = "7e-3 s^2/m^2" } }"#,
        )
        .unwrap();
        let i = table2_input(true, HertzMethod::Exact);
        let base = HamrockDowson::default().thickness(&i);
        let l: f64 = 7e-3 * i.entrainment_speed.powi(2);
        assert!(rel(s.film.thickness(&i).central / base.central, 3.94 / (3.94 + l.powf(0.62))) < 1e-9);
        let bare = toml::from_str::<S>(
            r#"film = { type = "hamrock_dowson", inlet_heating = { model = "murch_wilson", thermal_loading = 7e-3 } }"#,
        );
        assert!(bare.err().unwrap().to_string().contains("bare number"));
        let unknown =
            toml::from_str::<S>(r#"film = { type = "hamrock_dowson", starvaton = { model = "off" } }"#);
        assert!(unknown.err().unwrap().to_string().contains("unknown field"));
        let unknown_inner = toml::from_str::<S>(
            r#"film = { type = "hamrock_dowson", starvation = { model = "hamrock_dowson", inlet_distance = 3.0, gap = 1 } }"#,
        );
        assert!(unknown_inner.err().unwrap().to_string().contains("unknown field"));
        let off: S =
            toml::from_str(r#"film = { type = "hamrock_dowson", starvation = { model = "off" } }"#).unwrap();
        assert_eq!(off.film.thickness(&i), base);
    }
}
