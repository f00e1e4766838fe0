//! raceway-tribology: contact and lubrication laws for rolling-element machines, reusable by any
//! rolling-element plugin and by user crates that bring their own laws.
//!
//! - [`hertz`]: Hertz point contact (exact and closed forms), contacts in series, line contact.
//! - [`ehl`]: Hamrock–Dowson EHL film thickness (physics-notes §4.1) with optional starvation and
//!   inlet-heating factors; the [`ehl::FilmThickness`] law trait.
//! - [`traction`]: the [`traction::TractionLaw`] trait and its built-ins (ADORE-type curves in
//!   slip speed and slide-to-roll ratio, regularised Coulomb, Eyring with a limiting shear
//!   stress), physics-notes §4.2.
//! - [`friction`]: friction torque and power loss (physics-notes-2 §4): traction × slip over the
//!   ellipse, EHL rolling resistance, drag in the oil–air mixture, and Palmgren's and the SKF
//!   model's catalogue estimates; the heat split.
//! - [`hydro`]: cage hydrodynamics, the Brewe–Hamrock ball–pocket force
//!   ([`hydro::PocketHydrodynamics`], notes §5.1) and the short journal bearing of the guide land
//!   ([`hydro::LandHydrodynamics`], closed-form π-film and numerical integration, notes §5.2).
//! - [`line_ehl`]: line-contact (roller) EHL film, Dowson–Higginson and Pan–Hamrock
//!   (physics-notes-2 §2), behind the [`line_ehl::LineFilmThickness`] trait.
//! - [`slices`]: a roller's line contact cut into slices (laminae, physics-notes-2 §1.3): the
//!   Palmgren slice law, roller crown profiles (§1.6).
//! - [`lubricant`]: the lubricant table every bearing plugin reads (the operating viscosity given, or
//!   from two measured points and the temperature).
//! - [`viscosity`]: viscosity against temperature, Walther's equation (ASTM D341).
//! - [`life`]: rolling-bearing fatigue life for point and line contacts (physics-notes-2 §3):
//!   ISO 281 C, C0, C_u, P (X, Y), L10, a_ISO and e_C, and the ISO/TS 16281 reference life from
//!   the internal load distribution.
//! - [`quantities`]: unit kinds the laws need beyond `raceway_core::units` (1/Pa, s²/m², m²/s) and temperature.
//!
//! Every law is a `#[typetag::serde(tag = "type")]` trait object, so a scene names it by its
//! tag (`traction = { type = "adore", slip_at_max = "1 m/s" }`) and a crate outside this one
//! can add its own impl. Parameters are written with units; a bare number where a unit belongs
//! and an unknown key are errors.
pub mod ehl;
pub mod friction;
pub mod hertz;
pub mod hydro;
pub mod life;
pub mod line_ehl;
pub mod lubricant;
pub mod quantities;
pub mod slices;
pub mod traction;
pub mod viscosity;
