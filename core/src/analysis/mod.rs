//! Rotordynamic analyses of a model at constant speed (ROSS-like): static deflection, modal
//! analysis with whirl and mode shapes, Campbell diagram with critical speeds, and the steady
//! unbalance response in the frequency domain. All start from the generic linearisation of
//! `linear`, so they apply to any scene of flexible bodies and force elements. Each returns a
//! results object that writes CSV/JSON; the root crate draws them.

pub mod campbell;
pub mod linear;
pub mod modal;
pub mod runup;
pub mod spectrum;
pub mod statics;
pub mod unbalance;

pub use campbell::{
    CampbellResult, Critical, MAX_CRITICAL_DAMPING_RATIO, campbell, campbell_with_damping_limit,
};
pub use linear::{AnalysisError, Linearization, linearize, static_equilibrium};
pub use modal::{ModalResult, Mode, Whirl, modal};
pub use runup::{RunUpOptions, RunUpPoint, run_up};
pub use spectrum::{
    Peak, Spectrum, SpectrumError, Window, amplitude_spectrum, dominant_frequency, peaks, rms,
};
pub use statics::{StaticResult, static_deflection};
pub use unbalance::{UnbalanceResponse, unbalance_response};
