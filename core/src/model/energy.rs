//! The mechanical energy of a model state (energy checks of conservative models).

/// Kinetic and potential energy of a model state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy {
    /// Kinetic energy (J), including prescribed spins.
    pub kinetic: f64,
    /// Potential energy (J): flexible-body strain energy plus every element's potential.
    pub potential: f64,
}

impl Energy {
    /// Total mechanical energy.
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential
    }
}
