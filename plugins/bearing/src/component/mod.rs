//! The scene component `angular_contact_ball_bearing`.
//!
//! Without a `dynamics` table the component adds the paper's "spring–rotor" bearing: the
//! element [`crate::spring_element::BallBearingSpring`] between its `node` (the inner ring, e.g.
//! `rotor.n1`) and ground. With one it expands into the dynamic bearing (every ball and the cage
//! as bodies, [`crate::dynamics`]), or, built for analysis, into its Jones–Harris equivalent.
//! Without a `node` the component only describes the bearing, for `raceway quasistatic`. Its
//! `quasistatic` table gives the operating point of the Jones–Harris model (§3.2,
//! [`crate::quasistatic`]): loads on the inner ring and/or prescribed ring displacements (a
//! preload by force or by displacement), a speed, the raceway control and which inertia terms to
//! include.
//!
//! Frame: raceway's (x axial). The DOF order of loads, displacements and the 5×5 stiffness is
//! (axial u_x, radial u_y, radial u_z, tilt θ_y, tilt θ_z); `thrust_direction` "+x" means the
//! bearing takes thrust that pushes the shaft towards +x (see [`crate::spring`]).
//!
//! Files: this one holds the component (its scene table and its `build`); `operating.rs` the
//! `quasistatic` operating point; `dynamic.rs` the expansion into the dynamic bearing (balls,
//! cage, contact elements); `scene.rs` the reader of a scene's bearings. The spring element is
//! [`crate::spring_element`], the thrust direction [`crate::thrust`].

mod dynamic;
mod operating;
mod scene;

pub use crate::spring_element::{BallBearingSpring, SpringOptions};
pub use crate::thrust::ThrustDirection;
pub use operating::{QuasiStaticSpec, RingDisplacement, RingLoad};
pub use scene::{SceneBearing, bearings_in};

use crate::dynamics::DynamicsSpec;
use crate::dynamics::equivalent::BallBearingQuasiStatic;
use crate::geometry::{BearingGeometry, CageSpec, GeometryError, GeometrySpec, LubricantSpec};
use crate::quasistatic::{JonesHarris, JonesHarrisOptions, Operating, RingDof};
use crate::traction_equilibrium::{TractionEquilibrium, axial_traction_equilibrium};
use raceway_core::fem::material::MaterialSpec;
use raceway_core::model::{BuildError, BuildPurpose, Component, ModelBuilder};
use raceway_core::units::Length;
use raceway_tribology::hertz::HertzMethod;
use serde::{Deserialize, Serialize};

/// An angular-contact ball bearing in a scene.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallBearingComponent {
    /// Unique name (also the spring element's name).
    pub name: String,
    /// Rotor node carrying the inner ring, `body.node` (e.g. `rotor.n1`); without it the
    /// component adds nothing to the model.
    #[serde(default)]
    pub node: Option<String>,
    /// Thrust direction carried: "+x" (default) or "-x".
    #[serde(default)]
    pub thrust_direction: ThrustDirection,
    /// Rolling geometry.
    pub geometry: GeometrySpec,
    /// Cage.
    #[serde(default)]
    pub cage: Option<CageSpec>,
    /// Ball material (default Table-2 steel 208 GPa, 0.3, 7800 kg/m³).
    #[serde(default)]
    pub ball_material: Option<MaterialSpec>,
    /// Ring material (default Table-2 steel).
    #[serde(default)]
    pub race_material: Option<MaterialSpec>,
    /// Lubricant (default the paper's Table-2 oil).
    #[serde(default)]
    pub lubricant: Option<LubricantSpec>,
    /// Hertz solution: "exact" (default), "hamrock_brewe" or "hamrock1994".
    #[serde(default)]
    pub hertz: HertzMethod,
    /// Spring-element options.
    #[serde(default)]
    pub spring: SpringOptions,
    /// Jones–Harris operating point (for a dynamic bearing: the initial state).
    #[serde(default)]
    pub quasistatic: QuasiStaticSpec,
    /// Present: the bearing is dynamic — every ball and the cage are bodies (paper Eqs. 1–32,
    /// [`crate::dynamics`]) instead of the 5-DOF spring.
    #[serde(default)]
    pub dynamics: Option<DynamicsSpec>,
}

pub(crate) fn build_error(e: GeometryError) -> BuildError {
    BuildError::at(&e.key, e.message)
}

impl BallBearingComponent {
    /// The checked geometry.
    pub fn geometry(&self) -> Result<BearingGeometry, GeometryError> {
        BearingGeometry::new(
            &self.geometry,
            self.cage.as_ref(),
            self.ball_material.as_ref(),
            self.race_material.as_ref(),
            self.lubricant,
            self.hertz,
        )
    }

    /// The Jones–Harris model of this bearing with the scene's options (and, for a dynamic
    /// bearing, its `dynamics.preload_shift`).
    pub fn jones_harris(&self) -> Result<JonesHarris, GeometryError> {
        self.jones_harris_shifted(self.preload_shift()?)
    }

    /// [`Self::jones_harris`] with the preload shift (m) already known.
    fn jones_harris_shifted(&self, shift: f64) -> Result<JonesHarris, GeometryError> {
        let q = &self.quasistatic;
        let options =
            JonesHarrisOptions { control: q.control, centrifugal: q.centrifugal, gyroscopic: q.gyroscopic };
        Ok(JonesHarris::new(self.geometry()?, self.thrust_direction.sense(), options)
            .with_preload_shift(shift))
    }

    /// The fixed-position preload shift of a dynamic bearing (m): `dynamics.preload_shift`, or
    /// the static Jones–Harris axial displacement under `dynamics.preload` (0 without either).
    pub fn preload_shift(&self) -> Result<f64, GeometryError> {
        let Some(dy) = &self.dynamics else { return Ok(0.0) };
        match (dy.preload_shift, dy.preload) {
            (Some(_), Some(_)) => Err(GeometryError {
                key: "dynamics.preload".into(),
                message:
                    "give the preload either as a force (`preload`) or as a shift (`preload_shift`), not both"
                        .into(),
            }),
            (Some(s), None) => Ok(s.value()),
            (None, None) => Ok(0.0),
            (None, Some(f)) => {
                let f = f.value();
                if !f.is_finite() || f <= 0.0 {
                    return Err(GeometryError {
                        key: "dynamics.preload".into(),
                        message: format!("must be a positive axial force, got {f} N"),
                    });
                }
                let jh = JonesHarris::new(
                    self.geometry()?,
                    self.thrust_direction.sense(),
                    JonesHarrisOptions::default(),
                );
                let sense = self.thrust_direction.sense();
                let mut dofs = [RingDof::Displacement(0.0); 5];
                dofs[0] = RingDof::Force(sense * f);
                let sol = jh.solve(&Operating { speed: 0.0, dofs }).map_err(|e| GeometryError {
                    key: "dynamics.preload".into(),
                    message: format!("no static Jones–Harris solution at {f} N axial: {e}"),
                })?;
                Ok(sense * sol.ring_displacement[0])
            }
        }
    }

    /// The traction-consistent steady state of this dynamic bearing at shaft speed `speed`
    /// (rad/s) under the `quasistatic` operating point, which must be a pure axial load
    /// ([`crate::traction_equilibrium`]); started from the Jones–Harris solution there.
    pub fn traction_equilibrium(&self, speed: f64) -> Result<TractionEquilibrium, GeometryError> {
        let err = |key: &str, message: String| GeometryError { key: key.into(), message };
        let dy = self.dynamics.as_ref().ok_or_else(|| {
            err("dynamics", "the traction equilibrium needs a dynamic bearing (a `dynamics` table)".into())
        })?;
        let op = self.operating(speed)?;
        let axial = match op.dofs {
            [RingDof::Force(f), rest @ ..] if rest.iter().all(|d| *d == RingDof::Force(0.0)) => f,
            _ => {
                return Err(err(
                    "quasistatic.load",
                    "the traction equilibrium is written for a pure axial load (a force, no prescribed \
                     displacement) only"
                        .into(),
                ));
            }
        };
        // a force preload is resolved to its shift once, for the start and the solution alike
        let shift = self.preload_shift()?;
        let mut dy = dy.clone();
        dy.preload_shift = Some(Length::si(shift));
        dy.preload = None;
        let start = self
            .jones_harris_shifted(shift)?
            .solve(&op)
            .map_err(|e| err("quasistatic", format!("the Jones–Harris start failed: {e}")))?;
        axial_traction_equilibrium(&self.bearing_data(&dy), speed, axial, &start)
            .map_err(|e| err("dynamics", e.to_string()))
    }

    /// The dynamics spec with a force preload turned into its shift (what the elements use).
    fn resolved_dynamics(&self, dy: &DynamicsSpec) -> Result<DynamicsSpec, BuildError> {
        let mut dy = dy.clone();
        if dy.preload.is_some() {
            dy.preload_shift = Some(Length::si(self.preload_shift().map_err(build_error)?));
            dy.preload = None;
        }
        Ok(dy)
    }

    /// The operating point at inner-ring speed `speed` (rad/s); errors name the key of a DOF
    /// given both a load and a displacement.
    pub fn operating(&self, speed: f64) -> Result<Operating, GeometryError> {
        let (l, d) = (&self.quasistatic.load, &self.quasistatic.displacement);
        let loads = [
            l.axial.map(|v| v.value()),
            l.radial_y.map(|v| v.value()),
            l.radial_z.map(|v| v.value()),
            l.moment_y.map(|v| v.value()),
            l.moment_z.map(|v| v.value()),
        ];
        let disps = [
            d.axial.map(|v| v.value()),
            d.radial_y.map(|v| v.value()),
            d.radial_z.map(|v| v.value()),
            d.tilt_y.map(|v| v.value()),
            d.tilt_z.map(|v| v.value()),
        ];
        let names = ["axial", "radial_y", "radial_z", "moment_y", "moment_z"];
        let mut dofs = [RingDof::Force(0.0); 5];
        for i in 0..5 {
            dofs[i] = match (loads[i], disps[i]) {
                (Some(_), Some(_)) => {
                    return Err(GeometryError {
                        key: format!("quasistatic.load.{}", names[i]),
                        message: "this DOF has both a load and a prescribed displacement: give one".into(),
                    });
                }
                (Some(f), None) => RingDof::Force(f),
                (None, Some(x)) => RingDof::Displacement(x),
                (None, None) => RingDof::Force(0.0),
            };
        }
        if !speed.is_finite() {
            return Err(GeometryError { key: "quasistatic.speed".into(), message: "must be finite".into() });
        }
        Ok(Operating { speed, dofs })
    }

    fn element(&self) -> Option<BallBearingSpring> {
        self.node.as_ref().map(|node| BallBearingSpring {
            name: Some(self.name.clone()),
            body: node.clone(),
            thrust_direction: self.thrust_direction,
            geometry: self.geometry.clone(),
            ball_material: self.ball_material.clone(),
            race_material: self.race_material.clone(),
            hertz: self.hertz,
            spring: self.spring,
            from_component: true,
            bound: None,
            last: [0.0; 5],
        })
    }
}

#[typetag::serde(name = "angular_contact_ball_bearing")]
impl Component for BallBearingComponent {
    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        self.geometry().map_err(build_error)?;
        self.operating(0.0).map_err(build_error)?;
        if let (Some(dy), Some(node)) = (&self.dynamics, &self.node) {
            let dy = &self.resolved_dynamics(dy)?;
            if b.purpose() == BuildPurpose::Analysis {
                let q = &self.quasistatic;
                let options = JonesHarrisOptions {
                    control: q.control,
                    centrifugal: q.centrifugal,
                    gyroscopic: q.gyroscopic,
                };
                self.add_inner_ring(b, node, dy)?;
                b.add_element(Box::new(BallBearingQuasiStatic::new(
                    self.name.clone(),
                    node.clone(),
                    self.bearing_data(dy),
                    options,
                )));
                return Ok(());
            }
            return self.build_dynamic(b, node, dy);
        }
        if let Some(e) = self.element() {
            b.add_element(Box::new(e));
        }
        Ok(())
    }
}
