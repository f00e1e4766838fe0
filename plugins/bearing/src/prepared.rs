//! A bearing prepared once from its scene description: the checked geometry with its Hertz
//! tables, the thrust direction, the preload resolved to a mounting shift, and the Jones–Harris
//! model with that shift. The component makes one per build and its elements share it (`Arc`),
//! so nothing downstream rebuilds the geometry or solves for the preload again.

use crate::geometry::{BearingGeometry, GeometryError};
use crate::quasistatic::{JonesHarris, JonesHarrisOptions, Operating, RingDof};
use crate::thrust::ThrustDirection;

/// How a bearing's axial preload is given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Preload {
    /// No preload.
    None,
    /// By displacement: the inner ring's mounting shift in the thrust direction (m).
    Shift(f64),
    /// By force (N): the shift under which the bearing alone carries it at rest.
    Force(f64),
}

/// A bearing ready for its models: geometry, thrust direction, resolved preload, Jones–Harris.
#[derive(Clone, Debug)]
pub struct PreparedBearing {
    /// Thrust direction carried.
    pub thrust_direction: ThrustDirection,
    /// The preload as a mounting shift of the inner ring in the thrust direction (m).
    pub preload_shift: f64,
    /// The Jones–Harris model with the scene's options and the preload shift; its
    /// `geometry` is the bearing's checked geometry.
    pub jones_harris: JonesHarris,
}

impl PreparedBearing {
    /// Prepare a bearing: a force preload is resolved here, by one static Jones–Harris solution
    /// at that axial force (default options, at rest) on the unshifted bearing. Errors carry the
    /// key `dynamics.preload`.
    pub fn new(
        geometry: BearingGeometry,
        thrust_direction: ThrustDirection,
        options: JonesHarrisOptions,
        preload: Preload,
    ) -> Result<Self, GeometryError> {
        let sense = thrust_direction.sense();
        let preload_shift = match preload {
            Preload::None => 0.0,
            Preload::Shift(s) => s,
            Preload::Force(f) => {
                if !f.is_finite() || f <= 0.0 {
                    return Err(GeometryError {
                        key: "dynamics.preload".into(),
                        message: format!("must be a positive axial force, got {f} N"),
                    });
                }
                let jh = JonesHarris::new(geometry.clone(), sense, JonesHarrisOptions::default());
                let mut dofs = [RingDof::Displacement(0.0); 5];
                dofs[0] = RingDof::Force(sense * f);
                let sol = jh.solve(&Operating { speed: 0.0, dofs }).map_err(|e| GeometryError {
                    key: "dynamics.preload".into(),
                    message: format!("no static Jones–Harris solution at {f} N axial: {e}"),
                })?;
                sense * sol.ring_displacement[0]
            }
        };
        let jones_harris = JonesHarris::new(geometry, sense, options).with_preload_shift(preload_shift);
        Ok(PreparedBearing { thrust_direction, preload_shift, jones_harris })
    }

    /// The checked geometry.
    pub fn geometry(&self) -> &BearingGeometry {
        &self.jones_harris.geometry
    }

    /// Axial sense s = ±1 of the thrust direction.
    pub fn sense(&self) -> f64 {
        self.thrust_direction.sense()
    }
}
