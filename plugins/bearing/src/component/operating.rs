//! The `quasistatic` table of a bearing component: the Jones–Harris operating point (loads on
//! the inner ring and/or prescribed ring displacements, speed, raceway control, inertia terms).

use crate::quasistatic::RacewayControl;
use raceway_core::units::{Angle, AngularVelocity, Force, Length, Torque};
use serde::{Deserialize, Serialize};

/// External load on the inner ring (any may be omitted: zero, or prescribed by displacement).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingLoad {
    /// Axial force along x.
    #[serde(default)]
    pub axial: Option<Force>,
    /// Radial force along y.
    #[serde(default)]
    pub radial_y: Option<Force>,
    /// Radial force along z.
    #[serde(default)]
    pub radial_z: Option<Force>,
    /// Moment about y.
    #[serde(default)]
    pub moment_y: Option<Torque>,
    /// Moment about z.
    #[serde(default)]
    pub moment_z: Option<Torque>,
}

/// Prescribed inner-ring displacement (each given DOF is held; the rest are loaded).
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingDisplacement {
    /// Axial displacement u_x.
    #[serde(default)]
    pub axial: Option<Length>,
    /// Radial displacement u_y.
    #[serde(default)]
    pub radial_y: Option<Length>,
    /// Radial displacement u_z.
    #[serde(default)]
    pub radial_z: Option<Length>,
    /// Tilt θ_y.
    #[serde(default)]
    pub tilt_y: Option<Angle>,
    /// Tilt θ_z.
    #[serde(default)]
    pub tilt_z: Option<Angle>,
}

fn yes() -> bool {
    true
}

/// Operating point of the Jones–Harris model.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuasiStaticSpec {
    /// Loads on the inner ring.
    #[serde(default)]
    pub load: RingLoad,
    /// Prescribed inner-ring displacements.
    #[serde(default)]
    pub displacement: RingDisplacement,
    /// Inner-ring speed (default: the host node's speed, else 0).
    #[serde(default)]
    pub speed: Option<AngularVelocity>,
    /// Raceway control: "outer" (default), "inner" or "jones".
    #[serde(default)]
    pub control: RacewayControl,
    /// Include the balls' centrifugal force (default true).
    #[serde(default = "yes")]
    pub centrifugal: bool,
    /// Include the balls' gyroscopic moment (default true).
    #[serde(default = "yes")]
    pub gyroscopic: bool,
}

impl Default for QuasiStaticSpec {
    fn default() -> Self {
        QuasiStaticSpec {
            load: RingLoad::default(),
            displacement: RingDisplacement::default(),
            speed: None,
            control: RacewayControl::Outer,
            centrifugal: true,
            gyroscopic: true,
        }
    }
}
