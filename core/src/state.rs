//! The state: one flat `Vec<f64>` the integrator owns, and the layout that says what each entry
//! is (its name for messages and outputs, and the tolerance class it is measured with).
//!
//! Layout: every rigid body's 13 entries (r, q, v, ω_body), then every flexible body's
//! displacements q followed by their rates q̇.

use serde::{Deserialize, Serialize};

/// The quantity a state entry measures; each class has its own absolute tolerance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TolClass {
    /// Positions and displacements (m).
    Length,
    /// Tilts and quaternion components (rad, or dimensionless ≈ rad/2).
    Angle,
    /// Linear velocities (m/s).
    Velocity,
    /// Angular velocities of non-spinning bodies and tilt rates (rad/s).
    AngularVelocity,
    /// Angular velocities of spinning bodies (rad/s): balls, cages.
    Spin,
}

impl TolClass {
    /// All classes, in a fixed order.
    pub const ALL: [TolClass; 5] =
        [TolClass::Length, TolClass::Angle, TolClass::Velocity, TolClass::AngularVelocity, TolClass::Spin];
    /// SI unit of the class.
    pub fn unit(self) -> &'static str {
        match self {
            TolClass::Length => "m",
            TolClass::Angle => "rad",
            TolClass::Velocity => "m/s",
            TolClass::AngularVelocity | TolClass::Spin => "rad/s",
        }
    }
}

/// What each state entry is.
#[derive(Clone, Debug, Default)]
pub struct StateLayout {
    /// Offset of each rigid body's 13 entries.
    pub rigid_offset: Vec<usize>,
    /// Offset of each flexible body's q (its q̇ follows at offset + dofs).
    pub flex_offset: Vec<usize>,
    /// Name of every entry, e.g. `disk.velocity.y`, `rotor.n3.u_z`.
    pub names: Vec<String>,
    /// Unit of every entry.
    pub units: Vec<&'static str>,
    /// Tolerance class of every entry.
    pub classes: Vec<TolClass>,
}

impl StateLayout {
    /// Number of entries.
    pub fn len(&self) -> usize {
        self.names.len()
    }
    /// True when the state is empty.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }
    pub(crate) fn push(&mut self, name: String, unit: &'static str, class: TolClass) {
        self.names.push(name);
        self.units.push(unit);
        self.classes.push(class);
    }
}
