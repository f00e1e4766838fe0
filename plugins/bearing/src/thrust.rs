//! Which way of shaft thrust a bearing carries: the mounting sense every bearing model (spring,
//! Jones–Harris, dynamic elements, traction equilibrium) reads, so it sits below all of them.

use serde::{Deserialize, Serialize};

/// Which axial direction of shaft thrust the bearing carries.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ThrustDirection {
    /// Thrust pushing the inner ring towards +x loads the balls (s = +1).
    #[default]
    #[serde(rename = "+x")]
    PlusX,
    /// The mirrored mounting (s = −1).
    #[serde(rename = "-x")]
    MinusX,
}

impl ThrustDirection {
    /// s = ±1.
    pub fn sense(self) -> f64 {
        match self {
            ThrustDirection::PlusX => 1.0,
            ThrustDirection::MinusX => -1.0,
        }
    }
}
