//! The `quasistatic` table of a bearing component: the Jones–Harris operating point (loads on
//! the inner ring and/or prescribed ring displacements, speed, raceway control, inertia terms).

use crate::geometry::GeometryError;
use crate::quasistatic::{Operating, RacewayControl, RingDof};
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

/// The operating point of a ring under `load` and `displacement` at inner-ring speed `speed`
/// (rad/s): each DOF held at its displacement, else loaded by its force (0 when neither is
/// given). A DOF given both is an error naming the load's key; a speed that is not finite is an
/// error at `quasistatic.speed`. Shared by every rolling-element bearing's `quasistatic` table.
pub fn ring_operating(
    load: &RingLoad,
    displacement: &RingDisplacement,
    speed: f64,
) -> Result<Operating, GeometryError> {
    let (l, d) = (load, displacement);
    let given = [
        ("axial", l.axial.map(|v| v.value()), d.axial.map(|v| v.value())),
        ("radial_y", l.radial_y.map(|v| v.value()), d.radial_y.map(|v| v.value())),
        ("radial_z", l.radial_z.map(|v| v.value()), d.radial_z.map(|v| v.value())),
        ("moment_y", l.moment_y.map(|v| v.value()), d.tilt_y.map(|v| v.value())),
        ("moment_z", l.moment_z.map(|v| v.value()), d.tilt_z.map(|v| v.value())),
    ];
    let mut dofs = [RingDof::Force(0.0); 5];
    for (dof, (key, force, held)) in dofs.iter_mut().zip(given) {
        *dof = match (force, held) {
            (Some(_), Some(_)) => {
                return Err(GeometryError {
                    key: format!("quasistatic.load.{key}"),
                    message: "this DOF has both a load and a prescribed displacement: give one".into(),
                });
            }
            (_, Some(x)) => RingDof::Displacement(x),
            (f, None) => RingDof::Force(f.unwrap_or(0.0)),
        };
    }
    if !speed.is_finite() {
        return Err(GeometryError { key: "quasistatic.speed".into(), message: "must be finite".into() });
    }
    Ok(Operating { speed, dofs })
}
