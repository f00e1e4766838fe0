//! Line-contact (rectangular) EHL film thickness, physics-notes-2 §2: the film of a roller on a
//! raceway, isothermal, Newtonian, smooth and fully flooded.
//!
//! Dimensionless groups (R = R_x the reduced radius in the rolling direction, w′ = Q/l):
//! U = η0 ũ/(E′R), G = α_p E′, W′ = w′/(E′R), H = h/R.
//!
//! Laws (scene `film = { type = … }` of a roller bearing):
//! - `dowson_higginson` (default form `dowson_1968`): H_min = 2.65 U^0.70 G^0.54 W′^−0.13
//!   (the notes' [C] form); `form = "book_1966"`: H_min = 1.6 G^0.6 U^0.7 W′^−0.13. Both give
//!   the minimum film only: `central` is `None`.
//! - `pan_hamrock` (1989): H_min = 1.714 W′^−0.128 U^0.694 G^0.568,
//!   H_c = 2.922 W′^−0.166 U^0.692 G^0.470.
//!
//! The notes tag the Pan–Hamrock and 1966 constants [M] (from memory); the tests hold them to the
//! notes' script values, so a change is caught, not to an independent source.

use serde::{Deserialize, Serialize};
use std::fmt::Debug;

/// What a line-contact film law is told about one contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineFilmInput {
    /// Reduced radius in the rolling direction R_x (m).
    pub rx: f64,
    /// Effective modulus E′ (Pa), 2/E′ = Σ(1 − ν²)/E.
    pub e_prime: f64,
    /// Load per unit length w′ = Q/l (N/m).
    pub load_per_length: f64,
    /// Mean entrainment speed ũ (m/s); its magnitude is used.
    pub entrainment_speed: f64,
    /// Inlet viscosity η0 (Pa s).
    pub viscosity: f64,
    /// Pressure–viscosity coefficient α_p (1/Pa).
    pub pressure_viscosity: f64,
}

impl LineFilmInput {
    /// (U, G, W′) of the contact.
    pub fn groups(&self) -> (f64, f64, f64) {
        let er = self.e_prime * self.rx;
        (
            self.viscosity * self.entrainment_speed.abs() / er,
            self.pressure_viscosity * self.e_prime,
            self.load_per_length / er,
        )
    }
    /// Hertz half-width b = R √(8W′/π) (m).
    pub fn half_width(&self) -> f64 {
        let (_, _, w) = self.groups();
        self.rx * (8.0 * w / std::f64::consts::PI).sqrt()
    }
    /// Hertz peak pressure p_max = E′ √(W′/(2π)) (Pa).
    pub fn peak_pressure(&self) -> f64 {
        let (_, _, w) = self.groups();
        self.e_prime * (w / (2.0 * std::f64::consts::PI)).sqrt()
    }
    fn unloaded(&self) -> bool {
        self.load_per_length.is_nan() || self.load_per_length <= 0.0 || self.entrainment_speed == 0.0
    }
}

/// Film of one line contact (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LineFilm {
    /// Minimum film thickness h_min (m).
    pub minimum: f64,
    /// Central film thickness h_c (m), where the law gives one.
    pub central: Option<f64>,
}

/// A line-contact film law, chosen in a scene by its `type` tag; user crates may add their own.
#[typetag::serde(tag = "type")]
pub trait LineFilmThickness: Send + Sync + Debug {
    /// Film of one contact. An unloaded contact or one without entrainment has no film (0).
    fn thickness(&self, input: &LineFilmInput) -> LineFilm;
}

/// Which Dowson–Higginson constant set (the notes: two circulate).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DowsonHigginsonForm {
    /// Dowson (1968): H_min = 2.65 U^0.70 G^0.54 W′^−0.13.
    #[default]
    #[serde(rename = "dowson_1968")]
    Dowson1968,
    /// Dowson & Higginson's 1966 book: H_min = 1.6 G^0.6 U^0.7 W′^−0.13.
    #[serde(rename = "book_1966")]
    Book1966,
}

/// Dowson–Higginson minimum film (scene tag `"dowson_higginson"`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DowsonHigginson {
    /// Constant set; default `dowson_1968`.
    #[serde(default)]
    pub form: DowsonHigginsonForm,
}

#[typetag::serde(name = "dowson_higginson")]
impl LineFilmThickness for DowsonHigginson {
    fn thickness(&self, input: &LineFilmInput) -> LineFilm {
        if input.unloaded() {
            return LineFilm { minimum: 0.0, central: None };
        }
        let (u, g, w) = input.groups();
        let h = match self.form {
            DowsonHigginsonForm::Dowson1968 => 2.65 * u.powf(0.70) * g.powf(0.54) * w.powf(-0.13),
            DowsonHigginsonForm::Book1966 => 1.6 * g.powf(0.6) * u.powf(0.7) * w.powf(-0.13),
        };
        LineFilm { minimum: h * input.rx, central: None }
    }
}

/// Pan–Hamrock (1989) minimum and central film (scene tag `"pan_hamrock"`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PanHamrock {}

#[typetag::serde(name = "pan_hamrock")]
impl LineFilmThickness for PanHamrock {
    fn thickness(&self, input: &LineFilmInput) -> LineFilm {
        if input.unloaded() {
            return LineFilm { minimum: 0.0, central: Some(0.0) };
        }
        let (u, g, w) = input.groups();
        let h_min = 1.714 * w.powf(-0.128) * u.powf(0.694) * g.powf(0.568);
        let h_c = 2.922 * w.powf(-0.166) * u.powf(0.692) * g.powf(0.470);
        LineFilm { minimum: h_min * input.rx, central: Some(h_c * input.rx) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// physics-notes-2 §2 test vector: CRB-70 most loaded roller, Q = 2104.4 N, l = 10 mm,
    /// ũ = 9.694 m/s, Table-2 oil, steel 208 GPa / 0.3.
    fn crb70(rx: f64, q: f64) -> LineFilmInput {
        let e_prime = 208e9 / (1.0 - 0.09);
        LineFilmInput {
            rx,
            e_prime,
            load_per_length: q / 0.01,
            entrainment_speed: 9.694,
            viscosity: 0.033,
            pressure_viscosity: 1.28e-8,
        }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn notes_test_vector_inner_and_outer() {
        // (R_x, U, W′, p_max, b, DH 1.6, Dowson 2.65, P–H min, P–H central), notes §2.
        let rows = [
            (4.2857e-3, 3.2657e-10, 2.1482e-4, 1.337e9, 100.2e-6, 0.566e-6, 0.580e-6, 0.526e-6, 0.591e-6),
            (5.7143e-3, 2.4493e-10, 1.6112e-4, 1.157e9, 115.7e-6, 0.640e-6, 0.657e-6, 0.596e-6, 0.677e-6),
        ];
        for (rx, u, w, p, b, dh, d68, ph_min, ph_c) in rows {
            let i = crb70(rx, 2104.4);
            let (uu, g, ww) = i.groups();
            assert!(rel(uu, u) < 2e-4, "U {uu:e}");
            assert!(rel(ww, w) < 2e-4, "W {ww:e}");
            assert!(rel(g, 2926.0) < 2e-4, "G {g}");
            assert!(rel(i.peak_pressure(), p) < 1e-3);
            assert!(rel(i.half_width(), b) < 1e-3);
            let book = DowsonHigginson { form: DowsonHigginsonForm::Book1966 }.thickness(&i);
            let d = DowsonHigginson::default().thickness(&i);
            let ph = PanHamrock {}.thickness(&i);
            // the notes print three digits: half a unit of the last digit
            assert!(rel(book.minimum, dh) < 1e-3, "{:e}", book.minimum);
            assert!(rel(d.minimum, d68) < 1e-3, "{:e}", d.minimum);
            assert!(rel(ph.minimum, ph_min) < 1.2e-3, "{:e}", ph.minimum);
            assert!(rel(ph.central.unwrap(), ph_c) < 1.2e-3, "{:e}", ph.central.unwrap());
            assert!(d.central.is_none());
        }
        // light load: the small load exponent (notes: P–H 0.711 / 0.873 µm, Dowson 0.788 µm)
        let i = crb70(4.2857e-3, 200.0);
        let ph = PanHamrock {}.thickness(&i);
        assert!(rel(ph.minimum, 0.711e-6) < 1.2e-3 && rel(ph.central.unwrap(), 0.873e-6) < 1.2e-3);
        assert!(rel(DowsonHigginson::default().thickness(&i).minimum, 0.788e-6) < 1e-3);
    }

    #[test]
    fn no_film_without_load_or_speed_and_scene_tags() {
        let mut i = crb70(4.2857e-3, 0.0);
        assert_eq!(PanHamrock {}.thickness(&i).minimum, 0.0);
        i.load_per_length = 1e5;
        i.entrainment_speed = 0.0;
        assert_eq!(DowsonHigginson::default().thickness(&i).minimum, 0.0);
        let law: Box<dyn LineFilmThickness> =
            toml::from_str::<toml::Table>("type = \"dowson_higginson\"\nform = \"book_1966\"")
                .unwrap()
                .try_into()
                .unwrap();
        i.entrainment_speed = 9.694;
        let book = DowsonHigginson { form: DowsonHigginsonForm::Book1966 }.thickness(&i);
        assert_eq!(law.thickness(&i), book);
        let bad: Result<Box<dyn LineFilmThickness>, _> =
            toml::from_str::<toml::Table>("type = \"pan_hamrock\"\nform = \"x\"").unwrap().try_into();
        assert!(bad.is_err());
    }
}
