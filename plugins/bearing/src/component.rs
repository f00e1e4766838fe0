//! The scene component `angular_contact_ball_bearing` and its quasi-static force element
//! `ball_bearing_spring`.
//!
//! For now the component builds only the paper's "spring–rotor" bearing: the 5-DOF nonlinear
//! spring of physics-notes §3.1 ([`crate::spring`]) as a force element between a rotor node
//! (the inner ring, e.g. `rotor.n1`) and ground (the outer ring), optionally with varying
//! compliance (balls advancing at the cage speed ω_c = ω_s (1 − γ0)/2, the spin angle of the
//! node's speed profile) and contact damping c δ̇_j on loaded balls. Without a `node` the
//! component only describes the bearing, for `raceway quasistatic`. Its `quasistatic` table
//! gives the operating point of the Jones–Harris model (§3.2, [`crate::quasistatic`]): loads on
//! the inner ring and/or prescribed ring displacements (a preload by force or by displacement),
//! a speed, the raceway control and which inertia terms to include.
//!
//! Frame: raceway's (x axial). The DOF order of loads, displacements and the 5×5 stiffness is
//! (axial u_x, radial u_y, radial u_z, tilt θ_y, tilt θ_z); `thrust_direction` "+x" means the
//! bearing takes thrust that pushes the shaft towards +x (see [`crate::spring`]).

use crate::dynamics::equivalent::BallBearingQuasiStatic;
use crate::dynamics::land::CageLandContact;
use crate::dynamics::pocket::BallPocketContact;
use crate::dynamics::race::{BallRaceContact, Race};
use crate::dynamics::{BearingBodies, BearingData, DynamicsSpec};
use crate::geometry::{BearingGeometry, CageSpec, GeometryError, GeometrySpec, LubricantSpec};
use crate::quasistatic::{JonesHarris, JonesHarrisOptions, Operating, RacewayControl, RingDof};
use crate::spring::SpringModel;
use crate::traction_equilibrium::{TractionEquilibrium, axial_traction_equilibrium};
use raceway_core::body::RigidBody;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::fem::material::MaterialSpec;
use raceway_core::joint::SpeedProfile;
use raceway_core::math::Vec3;
use raceway_core::math::{Mat3, Quat};
use raceway_core::model::{
    BodyRef, BuildError, BuildPurpose, Component, Context, Loads, ModelBuilder, Resolver,
};
use raceway_core::scene::{LoadedScene, SceneError};
use raceway_core::units::{Angle, AngularVelocity, Damping, Force, Length, Torque};
use raceway_tribology::hertz::HertzMethod;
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

/// Options of the spring element.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringOptions {
    /// Balls advance at the cage speed (varying compliance); default false (balls fixed).
    #[serde(default)]
    pub varying_compliance: bool,
    /// Contact damping c of each loaded ball, force c δ̇_j along its contact line.
    #[serde(default)]
    pub damping: Option<Damping>,
    /// Shaft (inner-ring) speed that drives the cage, ω_c = ω_s (1 − γ0)/2 (default: the node's
    /// body speed). Not the cage speed itself.
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
    /// Axial preload by displacement: the inner ring's mounting shift in the thrust direction
    /// at zero node displacement (default 0).
    #[serde(default)]
    pub preload_shift: Option<Length>,
}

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

fn build_error(e: GeometryError) -> BuildError {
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

impl BallBearingComponent {
    /// The bearing data every dynamic element carries.
    fn bearing_data(&self, dy: &DynamicsSpec) -> BearingData {
        BearingData {
            thrust_direction: self.thrust_direction,
            geometry: self.geometry.clone(),
            cage: self.cage.clone(),
            ball_material: self.ball_material.clone(),
            race_material: self.race_material.clone(),
            lubricant: self.lubricant,
            hertz: self.hertz,
            dynamics: dy.clone(),
        }
    }

    /// The inner ring as an attached body on the node (its inertia from `dynamics.inner_ring`).
    fn add_inner_ring(
        &self,
        b: &mut ModelBuilder,
        node_name: &str,
        dy: &DynamicsSpec,
    ) -> Result<String, BuildError> {
        let host = b
            .structure()
            .find(node_name)
            .ok_or_else(|| BuildError::at("node", format!("no node named `{node_name}`")))?;
        let ring_name = format!("{}_inner_ring", self.name);
        let (m, ip, id) = dy.inner_ring.map_or((0.0, 0.0, 0.0), |r| {
            (r.mass.value(), r.polar_inertia.value(), r.diametral_inertia.value())
        });
        b.add_attached(&ring_name, host, m, ip, id, None).map_err(|mut e| {
            e.path = if e.path.is_empty() {
                "dynamics.inner_ring".into()
            } else {
                format!("dynamics.inner_ring.{}", e.path)
            };
            e
        })?;
        Ok(ring_name)
    }

    /// Expand into the dynamic bearing: inner ring on the node, balls and cage as bodies started
    /// from the Jones–Harris solution, and the contact elements.
    fn build_dynamic(
        &self,
        b: &mut ModelBuilder,
        node_name: &str,
        dy: &DynamicsSpec,
    ) -> Result<(), BuildError> {
        let g = self.geometry().map_err(build_error)?;
        if g.cage.is_none() {
            return Err(BuildError::at(
                "cage",
                "a dynamic bearing needs a `cage` table (inner_diameter, outer_diameter, width, guide_clearance, pocket_clearance)",
            ));
        }
        let host = b.structure().find(node_name).ok_or_else(|| {
            let hint = match b.structure().node_names_hint(12) {
                None => "no shaft is defined before this bearing: list the shaft first".to_string(),
                Some(nodes) => format!("nodes defined so far are {nodes}"),
            };
            BuildError::at("node", format!("no node named `{node_name}`: {hint}"))
        })?;
        let BodyRef::Node { flex, node } = host else {
            return Err(BuildError::at(
                "node",
                "a ball bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let Some(speed) = b.structure().speed_of(host) else {
            return Err(BuildError::at(
                "node",
                format!("the inner ring spins with its node: give the body of `{node_name}` a `speed`"),
            ));
        };
        let w0 = b.structure().speeds[speed].at(0.0).speed;
        let op_speed = self.quasistatic.speed.map_or(w0, |s| s.value());
        // With a displacement hint for the node (a run from the static equilibrium) the balls
        // are placed for that ring displacement; otherwise at the `quasistatic` operating point.
        let hint = b.flex_hint(flex).map(|q| {
            let o = node * 5;
            [q[o], q[o + 1], q[o + 2], q[o + 3], q[o + 4]]
        });
        let op = match hint {
            Some(q) => Operating { speed: op_speed, dofs: q.map(RingDof::Displacement) },
            None => self.operating(op_speed).map_err(build_error)?,
        };
        // `dy` is resolved: a force preload is its shift already (no second static solve)
        let jh =
            self.jones_harris_shifted(dy.preload_shift.map_or(0.0, |l| l.value())).map_err(build_error)?;
        let sol = jh.solve(&op).map_err(|e| {
            BuildError::at(
                "quasistatic",
                format!("the initial state (Jones–Harris at the `quasistatic` operating point) failed: {e}"),
            )
        })?;
        let ring_name = self.add_inner_ring(b, node_name, dy)?;
        if dy.initial.place_ring && hint.is_none() {
            b.set_node_displacement(flex, node, &sol.ring_displacement);
        }
        let outer_ring = dy.outer_ring.clone().unwrap_or_else(|| "ground".into());
        let centre = match b.structure().find(&outer_ring) {
            Some(BodyRef::Ground) => b.structure().flex[flex].nodes[node].position,
            Some(BodyRef::Rigid(i)) => b.structure().rigid[i].position,
            _ => {
                return Err(BuildError::at(
                    "dynamics.outer_ring",
                    format!("`{outer_ring}` is not `ground` or a rigid body defined before this bearing"),
                ));
            }
        };
        // Balls at the Jones–Harris positions: outer groove centre (−s l_o sin α0, d_m/2 − l_o cos α0)
        // in the ball's load plane, plus (s X1, X2).
        let s = self.thrust_direction.sense();
        let lo = (g.outer_conformity - 0.5) * g.ball_diameter - g.race_clearance.1;
        let (sa, ca) = g.free_contact_angle.sin_cos();
        let mut ball_names = Vec::with_capacity(g.ball_count);
        let mut mean_axial = 0.0;
        for (j, ball) in sol.balls.iter().enumerate() {
            let axial = -s * lo * sa + s * ball.x1;
            let radial = 0.5 * g.pitch_diameter - lo * ca + ball.x2;
            mean_axial += axial / g.ball_count as f64;
            let (sp, cp) = ball.azimuth.sin_cos();
            let name = format!("{}_ball{j}", self.name);
            let inertia = Mat3::identity() * g.ball_inertia;
            let mut body = RigidBody::new(&name, g.ball_mass, inertia)
                .map_err(|e| BuildError::at("ball_material", e))?;
            body.position = centre + Vec3::new(axial, radial * cp, radial * sp);
            body.velocity = Vec3::new(0.0, -sp, cp) * (ball.orbital_speed * radial);
            body.angular_velocity = Vec3::new(ball.orbital_speed, 0.0, 0.0) + Vec3::from(ball.spin_vector);
            body.spinning = true;
            b.add_rigid(body)?;
            ball_names.push(name);
        }
        let (mc, ipc, idc) = crate::dynamics::cage_inertia(&g).expect("cage checked above");
        let cage_name = format!("{}_cage", self.name);
        let mut cage = RigidBody::new(&cage_name, mc, Mat3::from_diagonal(&Vec3::new(ipc, idc, idc)))
            .map_err(|e| BuildError::at("cage", e))?;
        cage.position = centre + Vec3::new(mean_axial, 0.0, 0.0);
        // pocket j sits at azimuth 2πj/Z of the cage; turn the cage onto ball 0
        let phase = sol.balls.first().map_or(0.0, |b| b.azimuth);
        cage.orientation = Quat::from_axis_angle(&Vec3::x_axis(), phase);
        cage.angular_velocity = Vec3::new(sol.cage_speed, 0.0, 0.0);
        cage.spinning = true;
        b.add_rigid(cage)?;
        let bodies = BearingBodies { balls: ball_names, cage: cage_name, inner_ring: ring_name, outer_ring };
        let data = self.bearing_data(dy);
        let n = &self.name;
        b.add_element(Box::new(BallRaceContact::new(
            format!("{n}.inner_race"),
            Race::Inner,
            bodies.clone(),
            data.clone(),
        )));
        b.add_element(Box::new(BallRaceContact::new(
            format!("{n}.outer_race"),
            Race::Outer,
            bodies.clone(),
            data.clone(),
        )));
        b.add_element(Box::new(BallPocketContact::new(format!("{n}.pockets"), bodies.clone(), data.clone())));
        b.add_element(Box::new(CageLandContact::new(format!("{n}.land"), bodies, data)));
        Ok(())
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

#[derive(Clone, Debug)]
struct Bound {
    node: BodyRef,
    flex: usize,
    index: usize,
    speed: Option<usize>,
    model: SpringModel,
}

/// The 5-DOF nonlinear spring bearing (notes §3.1) between a rotor node and ground.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallBearingSpring {
    /// Optional name.
    #[serde(default)]
    pub name: Option<String>,
    /// Node of the inner ring, `body.node`.
    pub body: String,
    /// Thrust direction carried.
    #[serde(default)]
    pub thrust_direction: ThrustDirection,
    /// Rolling geometry.
    pub geometry: GeometrySpec,
    /// Ball material.
    #[serde(default)]
    pub ball_material: Option<MaterialSpec>,
    /// Ring material.
    #[serde(default)]
    pub race_material: Option<MaterialSpec>,
    /// Hertz solution.
    #[serde(default)]
    pub hertz: HertzMethod,
    /// Varying compliance, damping, speed.
    #[serde(default)]
    pub spring: SpringOptions,
    #[serde(skip)]
    from_component: bool,
    #[serde(skip)]
    bound: Option<Bound>,
    #[serde(skip)]
    last: [f64; 5],
}

impl BallBearingSpring {
    fn geometry(&self) -> Result<BearingGeometry, GeometryError> {
        BearingGeometry::new(
            &self.geometry,
            None,
            self.ball_material.as_ref(),
            self.race_material.as_ref(),
            None,
            self.hertz,
        )
    }
}

#[typetag::serde(name = "ball_bearing_spring")]
impl ForceElement for BallBearingSpring {
    fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let key = if self.from_component { "node" } else { "body" };
        let node = r.body(key, &self.body)?;
        let BodyRef::Node { flex, node: index } = node else {
            return Err(BuildError::at(
                key,
                "a ball bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let g = self.geometry().map_err(build_error)?;
        let mut model = SpringModel::new(&g, self.thrust_direction.sense());
        model.preload_shift = self.spring.preload_shift.map_or(0.0, |l| l.value());
        if !model.preload_shift.is_finite() || model.preload_shift.abs() > g.centre_distance {
            return Err(BuildError::at(
                "spring.preload_shift",
                format!(
                    "must be smaller than the curvature-centre distance A0 = {:.4} mm",
                    g.centre_distance * 1e3
                ),
            ));
        }
        let speed = match (self.spring.speed, r.structure().speed_of(node)) {
            (Some(p), _) => Some(r.add_speed(p)),
            (None, s) => s,
        };
        if self.spring.varying_compliance && speed.is_none() {
            return Err(BuildError::at(
                "spring.varying_compliance",
                "varying compliance needs a speed: give `spring.speed` or a spinning host body",
            ));
        }
        if let Some(c) = self.spring.damping
            && (c.value().is_nan() || c.value() < 0.0)
        {
            return Err(BuildError::at("spring.damping", "must not be negative"));
        }
        self.bound = Some(Bound { node, flex, index, speed, model });
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let Some(b) = &self.bound else { return };
        let o = b.index * 5;
        let (qs, vs) = (&ctx.flex_q(b.flex)[o..o + 5], &ctx.flex_v(b.flex)[o..o + 5]);
        let q = [qs[0], qs[1], qs[2], qs[3], qs[4]];
        let cage = match (self.spring.varying_compliance, b.speed) {
            (true, Some(p)) => b.model.cage_ratio * ctx.spin(p).angle,
            _ => 0.0,
        };
        let mut f = b.model.evaluate(&q, cage).force;
        if let Some(c) = self.spring.damping {
            let v = [vs[0], vs[1], vs[2], vs[3], vs[4]];
            b.model.damping_force(&q, &v, cage, c.value(), &mut f);
        }
        self.last = f;
        loads.add(b.node, Vec3::new(f[0], f[1], f[2]), Vec3::new(0.0, f[3], f[4]));
    }
    fn potential_energy(&self, ctx: &Context) -> f64 {
        let Some(b) = &self.bound else { return 0.0 };
        let o = b.index * 5;
        let qs = &ctx.flex_q(b.flex)[o..o + 5];
        let cage = match (self.spring.varying_compliance, b.speed) {
            (true, Some(p)) => b.model.cage_ratio * ctx.spin(p).angle,
            _ => 0.0,
        };
        b.model.energy(&[qs[0], qs[1], qs[2], qs[3], qs[4]], cage)
    }
    fn signals(&self) -> Vec<SignalSpec> {
        SignalSpec::node_load()
    }
    fn write_signals(&self, out: &mut [f64]) {
        out[..5].copy_from_slice(&self.last);
    }
}

/// A bearing of a scene, with the scene key of its table.
#[derive(Clone, Debug)]
pub struct SceneBearing {
    /// Scene key, e.g. `component[2]`.
    pub key: String,
    /// The component.
    pub component: BallBearingComponent,
}

/// The `angular_contact_ball_bearing` components of a loaded scene, in scene order, with their
/// geometry checked (errors carry the file, line and key).
pub fn bearings_in(loaded: &LoadedScene) -> Result<Vec<SceneBearing>, SceneError> {
    let mut out = Vec::new();
    let Some(list) = loaded.table.get("component").and_then(toml::Value::as_array) else {
        return Ok(out);
    };
    for (i, v) in list.iter().enumerate() {
        let key = format!("component[{i}]");
        let Some(t) = v.as_table() else { continue };
        if t.get("type").and_then(toml::Value::as_str) != Some("angular_contact_ball_bearing") {
            continue;
        }
        let mut t = t.clone();
        t.remove("type");
        let component: BallBearingComponent =
            toml::Value::Table(t).try_into().map_err(|e: toml::de::Error| loaded.error(&key, e.message()))?;
        component
            .geometry()
            .and_then(|_| component.operating(0.0))
            .map_err(|e| loaded.error(&format!("{key}.{}", e.key), e.message))?;
        out.push(SceneBearing { key, component });
    }
    Ok(out)
}
