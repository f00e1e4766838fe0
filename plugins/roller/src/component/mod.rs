//! The scene component `cylindrical_roller_bearing`.
//!
//! ```toml
//! [[component]]
//! type = "cylindrical_roller_bearing"
//! name = "rear"
//! node = "rotor.n9"              # inner ring; without it the component only describes the bearing
//! design = "NU"                  # NU (default), N, NJ, NUP
//! geometry = { roller_count = 15, roller_diameter = "10 mm", roller_length = "10 mm",
//!              pitch_diameter = "70 mm", diametral_clearance = "25 um",
//!              profile = { type = "lundberg", design_load = "1200 N" } }
//! quasistatic = { load = { radial_y = "5000 N" }, speed = "6000 rpm" }
//! ```
//!
//! For every build purpose the component adds the spring element
//! [`crate::spring_element::RollerBearingSpring`] on its node: the quasi-static model is the
//! bearing's force law in time runs and in the linear analyses (in time runs only without a
//! `dynamics` table). The `quasistatic` table is the operating point of `raceway quasistatic` (loads
//! and/or displacements as for the ball bearing, [`raceway_bearing::component::RingLoad`] and
//! [`raceway_bearing::component::RingDisplacement`], a speed, the centrifugal force on or off).
//! `film` is the line-contact EHL law of the reported film and of the dynamic model's raceways
//! (default Dowson–Higginson, 1968 form). With a `dynamics` table a simulation builds the dynamic
//! bearing ([`crate::dynamics`]); the analyses (`static`, `modal`, `campbell`, `unbalance`) keep
//! the spring, the bearing's quasi-static stiffness at its operating point.

mod dynamic;

use crate::dynamics::{PreparedRollerDynamics, RollerDynamicsSpec};
use crate::geometry::{CageSpec, Design, RollerGeometry, RollerGeometrySpec};
use crate::model::RollerModel;
use crate::solve::{RollerSolution, SolveError};
use crate::spring_element::{RollerBearingSpring, RollerSpringOptions};
use raceway_bearing::ThrustDirection;
use raceway_bearing::component::{RingDisplacement, RingLoad, pass_frequencies, ring_operating};
use raceway_bearing::geometry::GeometryError;
use raceway_bearing::quasistatic::Operating;
use raceway_core::fem::material::MaterialSpec;
use raceway_core::model::{
    BuildError, BuildPurpose, Component, ModelBuilder, OperatingReport, OperatingRequest,
};
use raceway_core::units::AngularVelocity;
use raceway_tribology::line_ehl::{DowsonHigginson, LineFilm, LineFilmInput, LineFilmThickness};
use raceway_tribology::lubricant::LubricantSpec;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

fn yes() -> bool {
    true
}

/// Operating point of the quasi-static model.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerQuasiStaticSpec {
    /// Loads on the inner ring.
    #[serde(default)]
    pub load: RingLoad,
    /// Prescribed inner-ring displacements.
    #[serde(default)]
    pub displacement: RingDisplacement,
    /// Inner-ring speed (default: the host node's speed, else 0).
    #[serde(default)]
    pub speed: Option<AngularVelocity>,
    /// Include the rollers' centrifugal force on the outer contacts (default true).
    #[serde(default = "yes")]
    pub centrifugal: bool,
}

impl Default for RollerQuasiStaticSpec {
    fn default() -> Self {
        RollerQuasiStaticSpec {
            load: RingLoad::default(),
            displacement: RingDisplacement::default(),
            speed: None,
            centrifugal: true,
        }
    }
}

/// A cylindrical roller bearing in a scene.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerBearingComponent {
    /// Unique name (also the spring element's name).
    pub name: String,
    /// Rotor node carrying the inner ring, `body.node`.
    #[serde(default)]
    pub node: Option<String>,
    /// Flange arrangement: "NU" (default), "N", "NJ", "NUP".
    #[serde(default)]
    pub design: Design,
    /// Thrust carried by an NJ bearing's single inner flange: "+x" (default) or "-x".
    #[serde(default)]
    pub thrust_direction: ThrustDirection,
    /// Rolling geometry, profile, flanges, roller ends.
    pub geometry: RollerGeometrySpec,
    /// Cage.
    #[serde(default)]
    pub cage: Option<CageSpec>,
    /// Roller material (default steel 208 GPa, 0.3, 7800 kg/m³).
    #[serde(default)]
    pub roller_material: Option<MaterialSpec>,
    /// Ring material (default the same steel).
    #[serde(default)]
    pub race_material: Option<MaterialSpec>,
    /// Lubricant (default the Table-2 oil).
    #[serde(default)]
    pub lubricant: Option<LubricantSpec>,
    /// Line-contact film law (default `dowson_higginson`).
    #[serde(default)]
    pub film: Option<Box<dyn LineFilmThickness>>,
    /// Spring-element options.
    #[serde(default)]
    pub spring: RollerSpringOptions,
    /// Quasi-static operating point.
    #[serde(default)]
    pub quasistatic: RollerQuasiStaticSpec,
    /// Present: a simulation builds the dynamic bearing (every roller and the cage as bodies,
    /// [`crate::dynamics`]); the analyses keep the quasi-static spring.
    #[serde(default)]
    pub dynamics: Option<RollerDynamicsSpec>,
}

fn build_error(e: GeometryError) -> BuildError {
    BuildError::at(&e.key, e.message)
}

impl RollerBearingComponent {
    /// The checked geometry.
    pub fn geometry(&self) -> Result<RollerGeometry, GeometryError> {
        RollerGeometry::new(
            self.design,
            &self.geometry,
            self.cage.as_ref(),
            self.roller_material.as_ref(),
            self.race_material.as_ref(),
            self.lubricant,
        )
    }

    /// The quasi-static model.
    pub fn model(&self) -> Result<RollerModel, GeometryError> {
        Ok(RollerModel::new(self.geometry()?, self.thrust_direction.sense(), self.quasistatic.centrifugal))
    }

    /// The operating point at inner-ring speed `speed` (rad/s); a DOF given both a load and a
    /// displacement is an error naming the load's key.
    pub fn operating(&self, speed: f64) -> Result<Operating, GeometryError> {
        ring_operating(&self.quasistatic.load, &self.quasistatic.displacement, speed)
    }

    /// The quasi-static solution at inner-ring speed `speed` (rad/s).
    pub fn solve(&self, speed: f64) -> Result<RollerSolution, RollerError> {
        let model = self.model().map_err(RollerError::Scene)?;
        let op = self.operating(speed).map_err(RollerError::Scene)?;
        model.solve(&op).map_err(RollerError::Solve)
    }

    /// A copy of the component's film law (none: the default), for the dynamic model.
    pub fn film_law(&self) -> Option<Box<dyn LineFilmThickness>> {
        let f = self.film.as_ref()?;
        let v = serde_json::to_value(f).expect("a film law serialises");
        Some(serde_json::from_value(v).expect("a serialised film law reads back"))
    }

    /// Inner-contact film of a roller carrying `load` (N) at shaft speed `speed`, with the
    /// component's film law over the mean load per length Q/l.
    pub fn film_inner(&self, g: &RollerGeometry, load: f64, speed: f64) -> LineFilm {
        let input = LineFilmInput {
            rx: g.rolling_radii.0,
            e_prime: g.e_prime,
            load_per_length: load / g.roller_length,
            entrainment_speed: g.entrainment_speed(speed),
            viscosity: g.lubricant.viscosity.value(),
            pressure_viscosity: g.lubricant.pressure_viscosity.value(),
        };
        match &self.film {
            Some(f) => f.thickness(&input),
            None => DowsonHigginson::default().thickness(&input),
        }
    }
}

/// A failure of the quasi-static solution: a scene error (key) or the solve itself.
#[derive(Clone, Debug, PartialEq)]
pub enum RollerError {
    /// An error in the component's table.
    Scene(GeometryError),
    /// The equilibrium failed.
    Solve(SolveError),
}

impl std::fmt::Display for RollerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RollerError::Scene(e) => write!(f, "{e}"),
            RollerError::Solve(e) => write!(f, "{e}"),
        }
    }
}
impl std::error::Error for RollerError {}

#[typetag::serde(name = "cylindrical_roller_bearing")]
impl Component for RollerBearingComponent {
    fn speed_keys(&self) -> Vec<String> {
        self.quasistatic.speed.iter().map(|_| "quasistatic.speed".to_string()).collect()
    }

    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let model = self.model().map_err(build_error)?;
        self.operating(0.0).map_err(build_error)?;
        let Some(node) = &self.node else { return Ok(()) };
        if let (Some(dy), BuildPurpose::Simulation) = (&self.dynamics, b.purpose()) {
            let prepared =
                PreparedRollerDynamics::new(model.geometry, dy, self.film_law(), self.geometry.roller_end);
            return self.build_dynamic(b, node, Arc::new(prepared));
        }
        let spring = RollerBearingSpring::new(self.name.clone(), node, self.spring, Arc::new(model), b)?;
        b.add_element(Box::new(spring));
        Ok(())
    }

    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn operating_point(&self, request: &OperatingRequest<'_>) -> Option<Result<OperatingReport, BuildError>> {
        if let Some(solution) = request.solution {
            let node = self.node.as_deref()?;
            return Some(self.report_at_solution(request, solution, node));
        }
        Some(self.operating_report(request))
    }
}

impl RollerBearingComponent {
    /// The state at a system solution (`raceway static`): the quasi-static solution at the
    /// node's displacement the system's static solve found (the outer ring on ground), at the
    /// system's speed, with the keys of the `quasistatic` JSON plus `"at_system_solution": true`
    /// and `"warnings"` (none are checked for rollers yet: an empty list).
    fn report_at_solution(
        &self,
        request: &OperatingRequest<'_>,
        solution: &dyn Fn(&str) -> Option<[f64; 5]>,
        node: &str,
    ) -> Result<OperatingReport, BuildError> {
        let q = solution(node).ok_or_else(|| {
            BuildError::at("node", format!("bearing `{}`: `{node}` is not in the system solution", self.name))
        })?;
        let speed = request.speed_for(None, Some(node));
        let g = self.geometry().map_err(build_error)?;
        let op = Operating { speed, dofs: q.map(raceway_bearing::quasistatic::RingDof::Displacement) };
        let s = self.model().map_err(build_error)?.solve(&op).map_err(|e| {
            BuildError::at("", format!("bearing `{}` at the system solution: {e}", self.name))
        })?;
        let mut json = self.solution_json(&g, &s);
        json["at_system_solution"] = serde_json::Value::Bool(true);
        json["warnings"] = serde_json::Value::Array(Vec::new());
        let how = format!(
            "of the quasi-static solution at the system's static solution, {:.1} rpm",
            speed * 30.0 / std::f64::consts::PI
        );
        let frequencies = pass_frequencies(s.rollers.len(), speed, s.cage_speed, "roller", &how);
        Ok(OperatingReport { name: self.name.clone(), json, text: self.solution_table(&g, &s), frequencies })
    }

    /// The quasi-static solution at the request's speed (`--speed`, else `quasistatic.speed`,
    /// else the node's speed, else 0) as JSON and table ([`crate::output`]).
    fn operating_report(&self, request: &OperatingRequest<'_>) -> Result<OperatingReport, BuildError> {
        if request.traction {
            return Err(BuildError::at(
                "",
                format!(
                    "bearing `{}`: a cylindrical roller bearing has no traction equilibrium (`--traction` is the dynamic ball bearing's)",
                    self.name
                ),
            ));
        }
        let speed = request.speed_for(self.quasistatic.speed.map(|s| s.value()), self.node.as_deref());
        let g = self.geometry().map_err(build_error)?;
        let s = self.solve(speed).map_err(|e| match e {
            RollerError::Scene(e) => build_error(e),
            RollerError::Solve(e) => BuildError::at("", format!("bearing `{}`: {e}", self.name)),
        })?;
        let how = format!("of the quasi-static solution at {:.1} rpm", speed * 30.0 / std::f64::consts::PI);
        let frequencies = pass_frequencies(s.rollers.len(), speed, s.cage_speed, "roller", &how);
        Ok(OperatingReport {
            name: self.name.clone(),
            json: self.solution_json(&g, &s),
            text: self.solution_table(&g, &s),
            frequencies,
        })
    }
}
