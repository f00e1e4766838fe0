//! Kinds of quantity that lubrication laws need beyond the engine's `raceway_core::units`. They plug into the engine's parser through its public [`Kind`] trait, so scene files
//! write them with units like every other value, and a bare number is an error.

use raceway_core::units::{Dimension, Kind, Quantity};

/// The pressure–viscosity coefficient lives in the engine's units; re-exported here.
pub use raceway_core::units::PressureViscosity;

/// Marker of the thermal-loading coefficient β·η0/k_f (s²/m²) of inlet-heating corrections.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalLoadingKind;

impl Kind for ThermalLoadingKind {
    const DIM: Dimension = Dimension::new(0, -2, 2, 0);
    const NAME: &'static str = "a thermal-loading coefficient (beta eta0 / k_f)";
    const EXAMPLE: &'static str = "7e-3 s^2/m^2";
    const SI_UNIT: &'static str = "s^2/m^2";
}

/// Thermal-loading coefficient β·η0/k_f (s²/m²): the temperature–viscosity coefficient β (1/K)
/// times the inlet viscosity η0 (Pa s) over the oil's thermal conductivity k_f (W/(m K)). The
/// kelvins cancel, which is why the engine's units (no temperature dimension) can carry it.
/// The thermal loading number of an inlet is L = (β η0/k_f)·ũ².
pub type ThermalLoading = Quantity<ThermalLoadingKind>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_with_units_and_reject_bare_numbers() {
        // 12.8 1/GPa = 1.28e-8 1/Pa exactly (unit conversion, tolerance 1e-15 relative).
        let a = PressureViscosity::parse("12.8 1/GPa").unwrap().value();
        assert!((a - 1.28e-8).abs() < 1e-15 * 1.28e-8 * 10.0, "{a}");
        assert!(PressureViscosity::parse("1.28e-8").is_err());
        assert!(PressureViscosity::parse("1.28e-8 Pa").is_err());
        let l = ThermalLoading::parse("7e-3 s^2/m^2").unwrap().value();
        assert!((l - 7e-3).abs() < 1e-18, "{l}");
        assert!(ThermalLoading::parse("7e-3 s/m").is_err());
    }
}
