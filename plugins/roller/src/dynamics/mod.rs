//! The dynamic cylindrical roller bearing (issue 14 item 3): every roller a free rigid body
//! (6 DOF: its tilt and skew free; Newton–Euler in the engine, so the centrifugal force and the
//! gyroscopic moments come from the inertial frame), the cage a free rigid body, the inner ring an
//! attached body on its rotor node and the outer ring the ground or a housing body — coupled
//! exactly as the dynamic ball bearing is (`raceway_bearing::component::RingMount`,
//! `add_inner_ring`, `RingFrame`). Four batch elements:
//!
//! - [`race::RollerRaceContact`] (`roller_race_contact`, one per race): each roller's contact cut
//!   into the geometry's slices along the roller; per slice the approach from the slice centre's
//!   radius in the ring frame, less the crown drop, the slice law q = (K/n) δ^(10/9)
//!   (`raceway_tribology::slices`) with damping, the scene's `TractionLaw` on the slice's slip at
//!   the Hertz mean pressure, the line-contact film (`LineFilmThickness`, the component's `film`);
//! - [`flange::RollerFlangeContact`] (`roller_flange_contact`): the roller ends against the
//!   flanges the design has (NU: outer ring both sides; N: inner both; NJ: outer both and the
//!   inner one carrying thrust; NUP: outer and inner both), Hertz point contact of the end
//!   sphere (or corner torus) on the flange cone, the point-contact film and the traction law —
//!   the source of the skew moment;
//! - [`pocket::RollerPocketContact`] (`roller_pocket_contact`): the pocket walls (planes normal
//!   to the cage's circumferential direction, `cage.pocket_clearance` wider than the roller)
//!   against both ends of the roller's effective length: the isoviscous-rigid film of a cylinder
//!   on a plane (Martin, `raceway_tribology::hydro::rigid_cylinder_wedge_force`) on both walls at
//!   any clearance, and where a wall is reached the line contact with damping and friction;
//! - [`land::RollerCageLand`] (`roller_cage_land`, land-riding cages only,
//!   `cage.guidance = "inner_land"`/`"outer_land"`): the ball bearing's guide land
//!   (`raceway_bearing::dynamics::land::LandGuide`: short journal-bearing film with its Petroff
//!   drag, line contact where it touches) on the ring the guidance names;
//! - [`drag::RollerDrag`] (`roller_drag`): the oil–air drag of each roller's orbital motion,
//!   ½ ρ_e C_D D l_t v² (physics-notes-2 §4.4's mixture; C_D of a cylinder in cross flow, a scene
//!   value).
//!
//! Conservation: every normal force is the gradient of the potential the element reports (slice
//! forces act at the slice centre on the roller axis along the ring's radial direction through
//! it, flange forces at the end-sphere centre along the cone's normal), so a frictionless,
//! undamped bearing without films (pocket film `none`, roller-guided cage) conserves energy (tested).

pub mod drag;
pub mod flange;
pub mod land;
pub mod pocket;
pub mod race;

use crate::geometry::{RollerEndSpec, RollerGeometry};
use raceway_bearing::dynamics::{InitialSpec, LandSpec, RingFrame, RingInertia, default_traction};
use raceway_core::fem::material::MaterialSpec;
use raceway_core::units::{Length, Velocity};
use raceway_tribology::ehl::{FilmThickness, HamrockDowson};
use raceway_tribology::line_ehl::{DowsonHigginson, LineFilmThickness};
use raceway_tribology::traction::{Lubricant, TractionLaw};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

fn default_damping_ratio() -> f64 {
    0.05
}
fn default_friction() -> f64 {
    0.08
}
fn default_friction_speed() -> Velocity {
    Velocity::si(1e-3)
}
fn default_flange_film() -> Arc<dyn FilmThickness> {
    Arc::new(HamrockDowson::default())
}
fn default_film_floor() -> Length {
    // the ball pockets' composite roughness: √2 × 0.1 µm rms
    Length::si(0.1414e-6)
}
fn default_oil_fraction() -> f64 {
    0.03
}
fn default_drag_coefficient() -> f64 {
    1.0
}

/// The film of the roller–pocket walls.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RollerPocketFilm {
    /// The isoviscous-rigid film of a cylinder on a plane, F = 4.9 η0 ũ R l / h (Martin; default).
    #[default]
    Martin,
    /// No film: contact only.
    None,
}

/// Roller–pocket contact (`dynamics.pocket`).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerPocketSpec {
    /// Pocket-wall film (default `martin`; `none` for contact only).
    #[serde(default)]
    pub film: RollerPocketFilm,
    /// Thinnest film the film law is evaluated at (default 0.1414 µm, the ball pockets'
    /// composite roughness); the contact takes over where the wall is reached.
    #[serde(default = "default_film_floor")]
    pub film_floor: Length,
    /// Boundary friction coefficient (default 0.08).
    #[serde(default = "default_friction")]
    pub friction: f64,
    /// Damping ratio of the contact (default 0.05).
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Sliding speed below which friction is regularised linearly (default 1 mm/s).
    #[serde(default = "default_friction_speed")]
    pub friction_regularisation: Velocity,
}

impl Default for RollerPocketSpec {
    fn default() -> Self {
        RollerPocketSpec {
            film: RollerPocketFilm::Martin,
            film_floor: default_film_floor(),
            friction: default_friction(),
            damping_ratio: default_damping_ratio(),
            friction_regularisation: default_friction_speed(),
        }
    }
}

/// Oil–air drag of the rollers (`dynamics.drag`).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerDragSpec {
    /// Oil volume fraction X of the mixture (default 0.03; 0 leaves air only).
    #[serde(default = "default_oil_fraction")]
    pub oil_fraction: f64,
    /// Drag coefficient C_D of the roller broadside to its orbit (default 1.0, a cylinder in
    /// cross flow at Re 1e3–1e5).
    #[serde(default = "default_drag_coefficient")]
    pub coefficient: f64,
}

impl Default for RollerDragSpec {
    fn default() -> Self {
        RollerDragSpec { oil_fraction: default_oil_fraction(), coefficient: default_drag_coefficient() }
    }
}

/// The cage body of a dynamic roller bearing (`dynamics.cage`): its inertia (the same table as
/// the ball bearing's inner ring) and the material of its pocket walls.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerCageBody {
    /// Mass and moments of inertia.
    #[serde(flatten)]
    pub inertia: RingInertia,
    /// Pocket-wall material (default the roller material).
    #[serde(default)]
    pub material: Option<MaterialSpec>,
}

/// The `dynamics` table of a `cylindrical_roller_bearing`: present, a simulation builds every
/// roller and the cage as bodies (the analyses keep the quasi-static spring).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollerDynamicsSpec {
    /// Roller–race traction law (default `adore`, the ball bearing's default).
    #[serde(default = "default_traction")]
    pub traction: Arc<dyn TractionLaw>,
    /// Film law of the roller end–flange point contacts (default `hamrock_dowson`).
    #[serde(default = "default_flange_film")]
    pub flange_film: Arc<dyn FilmThickness>,
    /// Damping ratio ζ of the roller–race and roller–flange contacts (default 0.05).
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// The cage body (required).
    pub cage: RollerCageBody,
    /// Roller–pocket contact.
    #[serde(default)]
    pub pocket: RollerPocketSpec,
    /// Cage–land contact of a land-riding cage (the ball bearing's `dynamics.land` table; its
    /// `guide`, if given, must name the ring of `cage.guidance`).
    #[serde(default)]
    pub land: LandSpec,
    /// Roller drag.
    #[serde(default)]
    pub drag: RollerDragSpec,
    /// Inner-ring inertia (default none: the rotor node carries it).
    #[serde(default)]
    pub inner_ring: Option<RingInertia>,
    /// Body of the outer ring: `ground` (default) or a rigid body defined before the bearing.
    #[serde(default)]
    pub outer_ring: Option<String>,
    /// Initial state.
    #[serde(default)]
    pub initial: InitialSpec,
}

/// The roller end as the flange contact sees it: a sphere of radius `radius` whose centre sits
/// `axial` from the roller centre along its axis and `offset` from the axis towards the
/// flange's ring (0 for a spherical end, D/2 − r_k for the corner torus of a flat end).
#[derive(Clone, Copy, Debug)]
pub struct EndSphere {
    /// Radius (m).
    pub radius: f64,
    /// Axial distance of its centre from the roller centre (m).
    pub axial: f64,
    /// Its centre's offset from the roller axis towards the flange's ring (m).
    pub offset: f64,
}

/// A dynamic roller bearing prepared once by its component and shared (`Arc`) by its elements.
#[derive(Debug)]
pub struct PreparedRollerDynamics {
    /// The checked geometry.
    pub geometry: RollerGeometry,
    /// The `dynamics` table, the traction law given the bearing's lubricant.
    pub spec: RollerDynamicsSpec,
    /// The line-contact film law of the raceways (the component's `film`).
    pub film: Box<dyn LineFilmThickness>,
    /// Raceway radii r_i, r_o (m).
    pub raceway_radii: (f64, f64),
    /// Roller inertias (axial, transverse) about its centre (kg m²).
    pub roller_inertia: (f64, f64),
    /// The roller end for the flanges, if the geometry has flanges.
    pub end: Option<EndSphere>,
}

impl PreparedRollerDynamics {
    /// Prepare `spec` for `geometry` with the raceway film law `film` (default Dowson–Higginson)
    /// and the flanges' roller end `end` (from the geometry table).
    pub fn new(
        geometry: RollerGeometry,
        spec: &RollerDynamicsSpec,
        film: Option<Box<dyn LineFilmThickness>>,
        end: Option<RollerEndSpec>,
    ) -> Self {
        let mut spec = spec.clone();
        let l = &geometry.lubricant;
        let lubricant =
            Lubricant { viscosity: l.viscosity.value(), pressure_viscosity: l.pressure_viscosity.value() };
        if let Some(law) = spec.traction.for_lubricant(&lubricant) {
            spec.traction = law;
        }
        let film = film.unwrap_or_else(|| Box::new(DowsonHigginson::default()));
        let r = 0.5 * geometry.roller_diameter;
        let (di, d_o) = geometry.raceway_diameters;
        let m = geometry.roller_mass;
        let lt = geometry.roller_total_length;
        let end = geometry.flange.and(end).map(|e| match e {
            RollerEndSpec::Spherical { radius } => {
                EndSphere { radius: radius.value(), axial: 0.5 * lt - radius.value(), offset: 0.0 }
            }
            RollerEndSpec::Flat { corner_radius } => {
                let rk = corner_radius.value();
                EndSphere { radius: rk, axial: 0.5 * lt - rk, offset: r - rk }
            }
        });
        PreparedRollerDynamics {
            raceway_radii: (0.5 * di, 0.5 * d_o),
            roller_inertia: (0.5 * m * r * r, m * (3.0 * r * r + lt * lt) / 12.0),
            geometry,
            spec,
            film,
            end,
        }
    }
}

/// Surface speeds (u_roller, u_ring) along `e` at the contact point `p`, relative to the point
/// itself as it orbits with the roller at `orbit` (rad/s about `axis` through the ring centre
/// `o`): the entrainment speed is half their sum (shared by the race and flange contacts).
pub(crate) fn surface_speeds(
    roller: &raceway_core::model::Kinematics,
    ring: &raceway_core::model::Kinematics,
    o: raceway_core::math::Vec3,
    axis: raceway_core::math::Vec3,
    orbit: f64,
    p: raceway_core::math::Vec3,
    e: raceway_core::math::Vec3,
) -> (f64, f64) {
    let v_cp = ring.velocity + (axis * orbit).cross(&(p - o));
    ((roller.point_velocity(&p) - v_cp).dot(&e), (ring.point_velocity(&p) - v_cp).dot(&e))
}

/// The bodies of a dynamic roller bearing as the component made them: roller j sits in pocket j
/// at azimuth 2πj/Z of the cage.
#[derive(Clone, Debug)]
pub struct RollerBodies {
    /// Rigid-body index of every roller.
    pub rollers: Vec<usize>,
    /// Rigid-body index of the cage.
    pub cage: usize,
    /// The inner ring (attached body on the node).
    pub inner: RingFrame,
    /// The outer ring.
    pub outer: RingFrame,
}
