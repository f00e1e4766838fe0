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
//! `quasistatic` operating point; `outputs.rs` the life and friction at a quasi-static solution
//! (the `life` and `friction` tables); `dynamic.rs` the expansion into the dynamic bearing (balls,
//! cage, contact elements); `scene.rs` the reader of a scene's bearings; `system.rs` the state
//! and warnings at a system solution (`raceway static`). The spring element is
//! [`crate::spring_element`], the thrust direction [`crate::thrust`].

pub mod declare;
mod dynamic;
mod operating;
mod opposed;
mod outputs;
mod report;
mod run_life;
mod scene;
mod set;
mod system;

pub use crate::spring_element::{BallBearingSpring, SpringOptions};
pub use crate::thrust::ThrustDirection;
pub use dynamic::{RingMount, add_inner_ring};
pub use operating::{QuasiStaticSpec, RingDisplacement, RingLoad, ring_operating};
pub use outputs::QuasiStaticOutputs;
pub use report::{pass_frequencies, ring_displacement_line};
pub use scene::{SceneBearing, bearings_in};
pub use set::{Arrangement, BearingSetComponent};
pub use system::{CONTACT_ANGLE_LIMIT_DEG, PRELOAD_GROWTH_FACTOR, PRESSURE_LIMIT_PA};

use crate::dynamics::equivalent::BallBearingQuasiStatic;
use crate::dynamics::{DynamicsSpec, PreparedDynamics};
use crate::friction_loss::FrictionSpec;
use crate::geometry::{BearingGeometry, CageSpec, GeometryError, GeometrySpec, LubricantSpec};
use crate::preload::PreloadKind;
use crate::prepared::{Preload, PreparedBearing};
use crate::quasistatic::{JonesHarris, JonesHarrisOptions, Operating, RingDof};
use crate::rating_life::LifeSpec;
use crate::spring_element::Mounting;
use crate::traction_equilibrium::{TractionEquilibrium, axial_traction_equilibrium};
use raceway_core::fem::material::MaterialSpec;
use raceway_core::model::{
    BuildError, BuildPurpose, Component, Declarations, ModelBuilder, OperatingReport, OperatingRequest,
    RunRecord,
};
use raceway_core::units::Force;
use raceway_tribology::hertz::HertzMethod;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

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
    /// Body of the outer ring: `ground` (default) or a rigid body defined before the bearing (a
    /// housing, a sliding sleeve) with its centre of mass at the bearing centre; every model
    /// (spring, dynamic, the analysis equivalent) reads it. The dynamic bearing's
    /// `dynamics.outer_ring` says the same (give one of the two).
    #[serde(default)]
    pub outer_ring: Option<String>,
    /// Axial preload by force, for every model ([`crate::preload`]); not with
    /// `spring.preload_shift`, `dynamics.preload` or `dynamics.preload_shift`.
    #[serde(default)]
    pub preload: Option<Force>,
    /// How the preload is held: "position" (default: a fixed mounting shift, the force turned
    /// into it at rest) or "spring" (a constant force: the outer ring floats axially).
    #[serde(default)]
    pub preload_kind: PreloadKind,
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
    /// Rating-life settings (e_C, reliability, load rotation), [`crate::rating_life`].
    #[serde(default)]
    pub life: LifeSpec,
    /// Friction and power-loss settings (oil fraction, lubrication, heat split, traction, SKF
    /// envelope), [`crate::friction_loss`].
    #[serde(default)]
    pub friction: FrictionSpec,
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

    /// The Jones–Harris options of the `quasistatic` table.
    fn options(&self) -> JonesHarrisOptions {
        let q = &self.quasistatic;
        JonesHarrisOptions { control: q.control, centrifugal: q.centrifugal, gyroscopic: q.gyroscopic }
    }

    /// The preload as the scene gives it: `preload`, or a dynamic bearing's `dynamics.preload`
    /// or `dynamics.preload_shift` (a spring bearing's `spring.preload_shift` is read by its
    /// element); none otherwise.
    fn preload(&self) -> Result<Preload, GeometryError> {
        let err = |key: &str, message: &str| Err(GeometryError { key: key.into(), message: message.into() });
        let others = [
            ("spring.preload_shift", self.spring.preload_shift.is_some()),
            ("dynamics.preload", self.dynamics.as_ref().is_some_and(|d| d.preload.is_some())),
            ("dynamics.preload_shift", self.dynamics.as_ref().is_some_and(|d| d.preload_shift.is_some())),
        ];
        if let Some(p) = self.preload {
            if let Some((k, _)) = others.iter().find(|(_, given)| *given) {
                return err(k, "the bearing has a `preload` already: give the preload once");
            }
            if !(p.value().is_finite() && p.value() > 0.0) {
                return err("preload", "must be a positive axial force");
            }
            return Ok(Preload::Force(p.value()));
        }
        let Some(dy) = &self.dynamics else { return Ok(Preload::None) };
        match (dy.preload_shift, dy.preload) {
            (Some(_), Some(_)) => err(
                "dynamics.preload",
                "give the preload either as a force (`preload`) or as a shift (`preload_shift`), not both",
            ),
            (Some(s), None) => Ok(Preload::Shift(s.value())),
            (None, None) => Ok(Preload::None),
            (None, Some(f)) => Ok(Preload::Force(f.value())),
        }
    }

    /// The outer ring's body named by `outer_ring` or `dynamics.outer_ring` (None: ground).
    pub fn outer_ring(&self) -> Result<Option<String>, GeometryError> {
        let dy = self.dynamics.as_ref().and_then(|d| d.outer_ring.clone());
        match (self.outer_ring.clone(), dy) {
            (Some(_), Some(_)) => Err(GeometryError {
                key: "dynamics.outer_ring".into(),
                message: "the bearing has an `outer_ring` already: name the outer ring's body once".into(),
            }),
            (Some(o), None) | (None, Some(o)) => Ok((o != "ground").then_some(o)),
            (None, None) => Ok(None),
        }
    }

    /// Where the outer ring is and how the preload is held, for the ring-load models (spring,
    /// analysis equivalent): a spring preload needs a preload force.
    fn mounting(&self, prepared: &PreparedBearing) -> Result<Mounting, GeometryError> {
        let outer_ring = self.outer_ring()?;
        let preload = self.preload()?;
        let shift = matches!(preload, Preload::Force(_)).then_some(prepared.preload_shift);
        let float_target = match (self.preload_kind, preload) {
            (PreloadKind::Position, _) => None,
            (PreloadKind::Spring, Preload::Force(f)) => Some(-prepared.sense() * f),
            (PreloadKind::Spring, _) => {
                return Err(GeometryError {
                    key: "preload_kind".into(),
                    message: "a spring preload is a constant force: give it as `preload = \"300 N\"`".into(),
                });
            }
        };
        Ok(Mounting { outer_ring, shift, float_target })
    }

    /// The bearing prepared once: checked geometry, thrust direction, the preload resolved to
    /// its shift (one static Jones–Harris solution for a force preload), and the Jones–Harris
    /// model with the scene's options and that shift.
    pub fn prepare(&self) -> Result<PreparedBearing, GeometryError> {
        self.prepare_with(self.geometry()?)
    }

    /// [`Self::prepare`] with the geometry already checked.
    fn prepare_with(&self, geometry: BearingGeometry) -> Result<PreparedBearing, GeometryError> {
        let preload = self.preload()?;
        PreparedBearing::new(geometry, self.thrust_direction, self.options(), preload).map_err(|mut e| {
            if self.preload.is_some() && e.key == "dynamics.preload" {
                e.key = "preload".into();
            }
            e
        })
    }

    /// The Jones–Harris model of this bearing with the scene's options (and, for a dynamic
    /// bearing, its preload shift).
    pub fn jones_harris(&self) -> Result<JonesHarris, GeometryError> {
        Ok(self.prepare()?.jones_harris)
    }

    /// The fixed-position preload shift of a dynamic bearing (m): `dynamics.preload_shift`, or
    /// the static Jones–Harris axial displacement under `dynamics.preload` (0 without either).
    pub fn preload_shift(&self) -> Result<f64, GeometryError> {
        Ok(self.prepare()?.preload_shift)
    }

    /// The traction-consistent steady state of this dynamic bearing at shaft speed `speed`
    /// (rad/s) under the `quasistatic` operating point, which must be a pure axial load
    /// ([`crate::traction_equilibrium`]); started from the Jones–Harris solution there. The
    /// bearing is prepared once: the start and the solution see the same preload shift and
    /// the traction law with the bearing's lubricant, as the dynamic elements do.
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
        let prepared = PreparedDynamics::new(self.prepare()?, dy);
        let start = prepared
            .bearing
            .jones_harris
            .solve(&op)
            .map_err(|e| err("quasistatic", format!("the Jones–Harris start failed: {e}")))?;
        axial_traction_equilibrium(&prepared, speed, axial, &start)
            .map_err(|e| err("dynamics", e.to_string()))
    }

    /// The operating point at inner-ring speed `speed` (rad/s); errors name the key of a DOF
    /// given both a load and a displacement.
    pub fn operating(&self, speed: f64) -> Result<Operating, GeometryError> {
        ring_operating(&self.quasistatic.load, &self.quasistatic.displacement, speed)
    }
}

#[typetag::serde(name = "angular_contact_ball_bearing")]
impl Component for BallBearingComponent {
    fn speed_keys(&self) -> Vec<String> {
        self.quasistatic.speed.iter().map(|_| "quasistatic.speed".to_string()).collect()
    }

    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let geometry = self.geometry().map_err(build_error)?;
        self.check_life_friction(&geometry).map_err(build_error)?;
        self.operating(0.0).map_err(build_error)?;
        let Some(node) = &self.node else { return Ok(()) };
        let Some(dy) = &self.dynamics else {
            let bearing = Arc::new(self.prepare_with(geometry).map_err(build_error)?);
            let mounting = self.mounting(&bearing).map_err(build_error)?;
            let spring = BallBearingSpring::new(self.name.clone(), node, self.spring, bearing, &mounting, b)?;
            b.add_element(Box::new(spring));
            let mut d = self.declarations(node);
            declare::force_spectrum(
                &mut d,
                format!("{}.force.y", self.name),
                "force of the spring bearing on its node",
            );
            b.declare(d);
            return Ok(());
        };
        let mut d = self.declarations(node);
        declare::dynamic(
            &mut d,
            &declare::DynamicDeclaration {
                count: geometry.ball_count,
                member: "ball",
                note: format!("Free contact angle α0 = {:.2}°.", geometry.free_contact_angle.to_degrees()),
                guide_radius: geometry.cage.map(|c| 0.5 * c.guide_clearance),
                cage_ratio: Some((
                    geometry.frequencies(1.0, geometry.free_contact_angle).cage,
                    "kinematic at α0".into(),
                )),
            },
        );
        declare::run_life(&mut d);
        let bearing = self.prepare_with(geometry).map_err(build_error)?;
        let mounting = self.mounting(&bearing).map_err(build_error)?;
        let prepared = Arc::new(PreparedDynamics::new(bearing, dy));
        if b.purpose() == BuildPurpose::Analysis {
            let (host, _) = self.add_inner_ring(b, node, dy)?;
            let e = BallBearingQuasiStatic::new(
                self.name.clone(),
                host,
                b.structure(),
                prepared,
                mounting.outer_ring.as_deref(),
                mounting.float_target,
            )?;
            b.add_element(Box::new(e));
            return Ok(());
        }
        if let Some(target) = mounting.float_target {
            return Err(BuildError::at("preload_kind", self.sleeve_instead(b, node, target)));
        }
        b.declare(d);
        self.build_dynamic(b, node, prepared)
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

    fn check_scene(&self, scene: &toml::Table) -> Result<(), BuildError> {
        self.check_opposed(scene)
    }

    fn run_results(
        &self,
        record: &RunRecord<'_>,
        request: &OperatingRequest<'_>,
    ) -> Option<Result<serde_json::Value, BuildError>> {
        self.dynamics.as_ref()?;
        self.node.as_ref()?;
        Some(self.run_life(record, request))
    }
}

impl BallBearingComponent {
    /// Why a dynamic bearing refuses a spring preload in a run, and the scene text that models
    /// it instead: a sleeve (a rigid body at the bearing's centre carrying the outer ring) on a
    /// `spring_damper` to ground, soft axially and preloaded with the bearing's preload in the
    /// sense that loads it (`target`: the axial force the float holds on the inner ring), stiff
    /// radially and in tilt (the housing bore). The mass and stiffnesses offered are a
    /// spindle sleeve's (scenes/spindle-sleeve.toml); the user replaces them with the machine's.
    fn sleeve_instead(&self, b: &ModelBuilder, node: &str, target: f64) -> String {
        let x = match b.structure().find(node) {
            Some(raceway_core::model::BodyRef::Node { flex, node }) => {
                b.structure().flex[flex].nodes[node].position.x
            }
            _ => 0.0,
        };
        // the spring pushes the outer ring (so the balls push the inner ring) with the force
        // the float holds on the inner ring: `target` along x
        let n = &self.name;
        format!(
            "a dynamic bearing's outer ring cannot float massless (its balls would push it away): model the \
             spring preload as a sleeve. Drop `preload` and `preload_kind` from `{n}`, give it \
             `outer_ring = \"{n}_sleeve\"`, and write before it\n\n\
             [[component]]\ntype = \"rigid_body\"\nname = \"{n}_sleeve\"\nmass = \"1.5 kg\"\n\
             inertia = [\"1.5e-3 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]\n\
             position = [\"{:.3} mm\", \"0 mm\", \"0 mm\"]\n\n\
             and among the elements\n\n\
             [[element]]\ntype = \"spring_damper\"\nname = \"{n}_spring\"\na = \"ground\"\nb = \"{n}_sleeve\"\n\
             stiffness = {{ x = \"1e5 N/m\", y = \"1e9 N/m\", z = \"1e9 N/m\", ry = \"1e6 N m/rad\", rz = \"1e6 N m/rad\" }}\n\
             damping = {{ x = \"200 N s/m\", y = \"2000 N s/m\", z = \"2000 N s/m\" }}\n\
             preload = {{ x = \"{target:.6} N\" }}\n\n\
             (the sleeve's mass and the spring's stiffnesses are a spindle's, scenes/spindle-sleeve.toml: \
             put your machine's; an axial spring much softer than the bearing keeps the preload nearly \
             constant, as the massless float does)",
            x * 1e3
        )
    }

    /// An empty declaration of this bearing on `node`.
    fn declarations(&self, node: &str) -> Declarations {
        let mut d = Declarations::new(self.name.clone(), "angular_contact_ball_bearing");
        d.body = declare::body_of(node);
        d
    }

    /// The Jones–Harris solution at the request's speed (or, with `traction`, the traction
    /// equilibrium), as JSON and as a table ([`report`]).
    fn operating_report(&self, request: &OperatingRequest<'_>) -> Result<OperatingReport, BuildError> {
        let speed = request.speed_for(self.quasistatic.speed.map(|s| s.value()), self.node.as_deref());
        let name = self.name.clone();
        if request.traction {
            let t = self.traction_equilibrium(speed).map_err(build_error)?;
            let how = format!(
                "of the traction equilibrium at {:.1} rpm (operating contact angles: inner {:.2}°, outer {:.2}°)",
                speed * 30.0 / std::f64::consts::PI,
                t.inner.contact_angle.to_degrees(),
                t.outer.contact_angle.to_degrees()
            );
            let z = self.geometry().map_err(build_error)?.ball_count;
            let frequencies = report::pass_frequencies(z, speed, t.orbital_speed, "ball", &how);
            let (json, text) = (report::traction_json(&name, &t), report::traction_text(&name, &t));
            return Ok(OperatingReport { name, json, text, frequencies });
        }
        let jh = self.jones_harris().map_err(build_error)?;
        let op = self.operating(speed).map_err(build_error)?;
        let s = jh.solve(&op).map_err(|e| BuildError::at("", format!("bearing `{name}`: {e}")))?;
        let extra = self.quasistatic_outputs(&s).map_err(build_error)?;
        let how = report::operating_angles(&s);
        let frequencies = report::pass_frequencies(s.balls.len(), speed, s.cage_speed, "ball", &how);
        let json = report::bearing_json(&name, &s, self.quasistatic.control, &extra, &jh.geometry);
        let text = report::table_text(&name, &s, &extra);
        Ok(OperatingReport { name, json, text, frequencies })
    }
}
