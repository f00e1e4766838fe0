//! The dynamic ball bearing (paper Eqs. 1–32): every ball and the cage are free rigid bodies
//! (6 DOF each, Newton–Euler in the engine, paper Eqs. 30–32), the inner ring rides on a rotor
//! node (an attached body: the node's translation and tilt, the node's prescribed spin), the
//! outer ring is the ground (or a housing rigid body). Three batch force elements couple them:
//!
//! - [`race::BallRaceContact`] (`ball_race_contact`, one per race, paper Eqs. 1–12): groove
//!   curvature centres and contact angles from the current positions, Hertz ellipse sliced into
//!   strips across its major axis, slip per strip from the full kinematics, traction from the
//!   scene's `TractionLaw` with the film from its `FilmThickness`, contact damping;
//! - [`pocket::BallPocketContact`] (`ball_pocket_contact`, Eqs. 13–19): cylindrical pockets,
//!   hydrodynamic film above the composite roughness, Hertz + damping + friction below;
//! - [`land::CageLandContact`] (`cage_land_contact`, Eqs. 20–29): the guide land in axial strips,
//!   short journal bearing film, line contact K δ^(10/9) with friction where it touches;
//! - [`power::BearingPower`] (`ball_bearing_power`, no loads): the bearing's power loss and drive
//!   from what the three write at every evaluation (issue 16).
//!
//! The component `angular_contact_ball_bearing` expands into all of this when its table has a
//! `dynamics` sub-table, and starts the bodies from the Jones–Harris solution
//! ([`crate::quasistatic`]): ball centres, orbital and spin velocities, cage position and speed,
//! and (by default) the inner ring's displacement on its node — or, when the model is built with
//! a displacement hint for the node's body (a run started from the static equilibrium), the balls'
//! Jones–Harris state for that displacement. Built for analysis, the bearing is its quasi-static
//! equivalent [`equivalent::BallBearingQuasiStatic`] instead.
//!
//! Choices where the paper is silent (each written in `docs/scenes.md`):
//! - strip loads follow the Hertz line load q(x) ∝ 1 − x²/a² (notes §2.4), integrated exactly over
//!   each strip so that they sum to the contact load; the strip point lies on the pressure surface
//!   of radius R̄ = 2fD/(2f + 1) (Eq. 5); the traction law sees the strip's mean pressure
//!   (π/4)·p_max·√(1 − ξ²) and the central film of the contact;
//! - contact damping c = 2ζ√(k_c m) with k_c the tangent contact stiffness and m the ball's mass
//!   (notes §2.5), and the normal force clipped at zero (no adhesion);
//! - a contact line turned to zero or negative contact angle meets the relieved shoulder and
//!   carries nothing (as the spring and Jones–Harris models);
//! - ball–pocket: the hydrodynamic force is evaluated at max(h, σ), and the Hertz contact adds to
//!   it below σ, so the normal force is continuous where the paper's Eq. 17 switches;
//! - cage land: each strip carries the short-bearing force of the whole land at the strip's own
//!   eccentricity, weighted by its share ∫(L²/4 − z²)dz of the parabolic axial pressure profile
//!   (so with a centred, untilted cage the strips sum to the short-bearing force of the land);
//!   the short-bearing theory is cubic in the width, so slicing the width itself would be wrong.

pub mod equivalent;
pub mod land;
pub mod pocket;
pub mod power;
pub mod race;

use crate::geometry::{BearingGeometry, TABLE_NODES};
use crate::prepared::PreparedBearing;
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Kinematics};
use raceway_core::units::{Force, Inertia, Length, Mass, Velocity};
use raceway_tribology::ehl::{FilmThickness, HamrockDowson};
use raceway_tribology::hertz::PointContact;
use raceway_tribology::hydro::{BreweHamrock, LandHydrodynamics, PocketHydrodynamics, ShortBearingPiFilm};
use raceway_tribology::traction::{Adore, AdoreParams, Lubricant, TractionLaw};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

fn default_strips() -> usize {
    9
}
fn default_land_strips() -> usize {
    4
}
fn default_damping_ratio() -> f64 {
    0.05
}
/// The default traction law of the dynamic rolling-element bearings: ADORE with the notes' §4.2
/// coefficients (shared by the ball and roller plugins).
pub fn default_traction() -> Arc<dyn TractionLaw> {
    Arc::new(Adore::new(AdoreParams::default()).expect("default ADORE parameters are valid"))
}
fn default_film() -> Arc<dyn FilmThickness> {
    Arc::new(HamrockDowson::default())
}
fn default_pocket_law() -> Arc<dyn PocketHydrodynamics> {
    Arc::new(BreweHamrock::default())
}
fn default_land_law() -> Arc<dyn LandHydrodynamics> {
    Arc::new(ShortBearingPiFilm { max_eccentricity_ratio: 0.995 })
}
fn default_roughness() -> Length {
    // composite of 0.1 µm rms per surface (notes §8): √2 × 0.1 µm
    Length::si(0.1414e-6)
}
fn default_cage_friction() -> f64 {
    0.08
}
fn default_friction_speed() -> Velocity {
    Velocity::si(1e-3)
}
fn yes() -> bool {
    true
}

/// Ball–pocket interaction (paper Eqs. 13–19).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PocketSpec {
    /// Film law above the roughness threshold (default `brewe_hamrock`; `none` for contact only).
    #[serde(default = "default_pocket_law")]
    pub hydrodynamics: Arc<dyn PocketHydrodynamics>,
    /// Composite roughness σ_bd: below this film the ball touches the pocket (default 0.1414 µm).
    #[serde(default = "default_roughness")]
    pub roughness: Length,
    /// Boundary friction coefficient μ_bc in contact (default 0.08, notes §8).
    #[serde(default = "default_cage_friction")]
    pub friction: f64,
    /// Damping ratio of the contact (default 0.05).
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Sliding speed below which friction is regularised linearly (default 1 mm/s).
    #[serde(default = "default_friction_speed")]
    pub friction_regularisation: Velocity,
}

impl Default for PocketSpec {
    fn default() -> Self {
        PocketSpec {
            hydrodynamics: default_pocket_law(),
            roughness: default_roughness(),
            friction: default_cage_friction(),
            damping_ratio: default_damping_ratio(),
            friction_regularisation: default_friction_speed(),
        }
    }
}

/// Which ring guides the cage.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Guide {
    /// The cage's outside diameter runs on the outer ring's land (default; high-speed bearings).
    #[default]
    Outer,
    /// The cage's bore runs on the inner ring's land.
    Inner,
}

/// Cage–guide-land interaction (paper Eqs. 20–29).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandSpec {
    /// Guiding ring: "outer" (default) or "inner". (The roller bearing takes its guiding ring
    /// from its `cage.guidance` and accepts here only the same ring.)
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide: Option<Guide>,
    /// Axial strips of the guide surface (default 4).
    #[serde(default = "default_land_strips")]
    pub strips: usize,
    /// Film law (default `short_bearing_pi_film`; `none` for contact only).
    #[serde(default = "default_land_law")]
    pub hydrodynamics: Arc<dyn LandHydrodynamics>,
    /// Boundary friction μ_cr in contact (default 0.08).
    #[serde(default = "default_cage_friction")]
    pub friction: f64,
    /// Damping ratio of the contact (default 0.05).
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Sliding speed below which friction is regularised linearly (default 1 mm/s).
    #[serde(default = "default_friction_speed")]
    pub friction_regularisation: Velocity,
}

impl Default for LandSpec {
    fn default() -> Self {
        LandSpec {
            guide: None,
            strips: default_land_strips(),
            hydrodynamics: default_land_law(),
            friction: default_cage_friction(),
            damping_ratio: default_damping_ratio(),
            friction_regularisation: default_friction_speed(),
        }
    }
}

/// Mass and inertia of the inner ring (added to its node).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingInertia {
    /// Mass.
    pub mass: Mass,
    /// Polar moment of inertia.
    pub polar_inertia: Inertia,
    /// Diametral moment of inertia.
    pub diametral_inertia: Inertia,
}

/// How the bodies start.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialSpec {
    /// Put the inner ring's node at the Jones–Harris ring displacement (default true). Turn it
    /// off when the node's initial displacement comes from elsewhere.
    #[serde(default = "yes")]
    pub place_ring: bool,
}

impl Default for InitialSpec {
    fn default() -> Self {
        InitialSpec { place_ring: true }
    }
}

/// The `dynamics` table of an `angular_contact_ball_bearing`: present, it makes the bearing
/// dynamic (every ball and the cage as bodies).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicsSpec {
    /// Strips across each ball–race contact ellipse (default 9).
    #[serde(default = "default_strips")]
    pub strips: usize,
    /// Ball–race traction law (default `adore` with the notes' §4.2 coefficients).
    #[serde(default = "default_traction")]
    pub traction: Arc<dyn TractionLaw>,
    /// Ball–race film law (default `hamrock_dowson`).
    #[serde(default = "default_film")]
    pub film: Arc<dyn FilmThickness>,
    /// Damping ratio ζ of the ball–race contacts (default 0.05, notes §2.5).
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Ball–pocket interaction.
    #[serde(default)]
    pub pocket: PocketSpec,
    /// Cage–land interaction.
    #[serde(default)]
    pub land: LandSpec,
    /// Inner-ring inertia (default none: the rotor node carries it).
    #[serde(default)]
    pub inner_ring: Option<RingInertia>,
    /// Body of the outer ring: `ground` (default; centred on the node's undeformed position) or a
    /// rigid body (a housing; its centre of mass is the bearing centre, its axes the ring's).
    #[serde(default)]
    pub outer_ring: Option<String>,
    /// Initial state.
    #[serde(default)]
    pub initial: InitialSpec,
    /// Axial preload by displacement: the inner ring's mounting shift in the thrust direction at
    /// zero node displacement (a fixed-position preload by spacers; default 0). Used by the
    /// contact elements and by every Jones–Harris solution of this bearing.
    #[serde(default)]
    pub preload_shift: Option<Length>,
    /// Axial preload by force, the usual way to state it: converted, when the scene is built, to
    /// the `preload_shift` under which this bearing carries that axial force alone at rest (the
    /// static Jones–Harris axial displacement at the force). Two bearings of a pair given the
    /// same preload then both carry it at the rotor's axial equilibrium, whatever their
    /// geometries. Not with `preload_shift`.
    #[serde(default)]
    pub preload: Option<Force>,
}

/// A dynamic bearing prepared once by its component and shared (`Arc`) by its elements and its
/// traction equilibrium: the prepared bearing (geometry, resolved preload, Jones–Harris) and the
/// `dynamics` table with the preload written as its shift and the traction law given the
/// bearing's lubricant ([`TractionLaw::for_lubricant`]).
#[derive(Debug)]
pub struct PreparedDynamics {
    /// Geometry, thrust direction, preload shift, Jones–Harris.
    pub bearing: PreparedBearing,
    /// The `dynamics` table, resolved: `preload` is None, `preload_shift` the bearing's shift,
    /// `traction` reads the bearing's lubricant where its own table leaves it out.
    pub spec: DynamicsSpec,
    /// The elements' power parts of their last evaluation ([`power`]); behind a pointer, so that
    /// the prepared bearing itself holds no interior mutability.
    pub(crate) power: Arc<power::PowerLedger>,
}

impl PreparedDynamics {
    /// Resolve `spec` for `bearing`.
    pub fn new(bearing: PreparedBearing, spec: &DynamicsSpec) -> Self {
        let mut spec = spec.clone();
        spec.preload = None;
        spec.preload_shift = Some(Length::si(bearing.preload_shift));
        let l = &bearing.geometry().lubricant;
        let lubricant =
            Lubricant { viscosity: l.viscosity.value(), pressure_viscosity: l.pressure_viscosity.value() };
        if let Some(law) = spec.traction.for_lubricant(&lubricant) {
            spec.traction = law;
        }
        PreparedDynamics { bearing, spec, power: Arc::default() }
    }

    /// The checked geometry.
    pub fn geometry(&self) -> &BearingGeometry {
        self.bearing.geometry()
    }
}

/// The cage of a dynamic bearing for its cage elements (pockets, land), with a check of their
/// friction and damping coefficients (keys under `dynamics.<table>`).
pub(crate) fn checked_cage(
    bearing: &PreparedDynamics,
    table: &str,
    coefficients: [(&str, f64); 2],
) -> Result<crate::geometry::Cage, BuildError> {
    let Some(cage) = bearing.geometry().cage else {
        return Err(BuildError::at("cage", "a dynamic bearing needs its `cage` table"));
    };
    for (key, v) in coefficients {
        if !(v >= 0.0 && v.is_finite()) {
            return Err(BuildError::at(&format!("dynamics.{table}.{key}"), "must not be negative"));
        }
    }
    Ok(cage)
}

/// A ring's frame: the body it is, and for the ground the bearing centre.
#[derive(Clone, Copy, Debug)]
pub struct RingFrame {
    /// The ring's body.
    pub body: BodyRef,
    /// The bearing centre when the ring is the ground.
    pub centre: Vec3,
}

impl RingFrame {
    /// The ring's kinematics (the ground's at the bearing centre).
    #[inline]
    pub fn kinematics(&self, ctx: &Context) -> Kinematics {
        match self.body {
            BodyRef::Ground => Kinematics { position: self.centre, ..Kinematics::GROUND },
            BodyRef::Rigid(i) => *ctx.rigid(i),
            BodyRef::Attached(i) => *ctx.attached(i),
            b => ctx.kinematics(b),
        }
    }
}

/// The bodies of a bearing, as the component made them: ball and cage rigid-body indices (ball
/// j sits in pocket j at azimuth 2πj/Z of the cage), the inner ring (an attached body on the
/// rotor node) and the outer ring (`ground` centred on the node, or a rigid body).
#[derive(Clone, Debug)]
pub(crate) struct BoundBodies {
    pub balls: Vec<usize>,
    pub cage: usize,
    pub inner: RingFrame,
    pub outer: RingFrame,
}

/// Hertz data of one race tabulated in cos α: K, and the semi-axes per √δ (with Q = K δ^1.5,
/// a = a₁ Q^(1/3) = a₁ K^(1/3) √δ: no cube root in the right-hand side), and the point contacts
/// for the film law.
#[derive(Clone, Debug)]
pub(crate) struct ContactTable {
    stiffness: [f64; TABLE_NODES],
    a_coef: [f64; TABLE_NODES],
    b_coef: [f64; TABLE_NODES],
    contacts: Vec<PointContact>,
}

impl ContactTable {
    pub fn new(g: &BearingGeometry, inner: bool) -> Result<Self, BuildError> {
        let mut t = ContactTable {
            stiffness: [0.0; TABLE_NODES],
            a_coef: [0.0; TABLE_NODES],
            b_coef: [0.0; TABLE_NODES],
            contacts: Vec::with_capacity(TABLE_NODES),
        };
        for n in 0..TABLE_NODES {
            let c = n as f64 / (TABLE_NODES - 1) as f64;
            let pc = g.contact(inner, c).map_err(|e| BuildError::at("geometry", e.to_string()))?;
            let (a, b) = pc.semi_axes(1.0);
            let k3 = pc.stiffness.cbrt();
            t.stiffness[n] = pc.stiffness;
            t.a_coef[n] = a * k3;
            t.b_coef[n] = b * k3;
            t.contacts.push(pc);
        }
        Ok(t)
    }
    #[inline]
    pub fn stiffness(&self, cos_alpha: f64) -> f64 {
        crate::geometry::cos_table_value(&self.stiffness, cos_alpha)
    }
    /// Semi-axes (a, b) of the contact under the elastic load of an overlap δ, given √δ.
    #[inline]
    pub fn semi_axes(&self, cos_alpha: f64, root_overlap: f64) -> (f64, f64) {
        let r = root_overlap.max(0.0);
        (
            crate::geometry::cos_table_value(&self.a_coef, cos_alpha) * r,
            crate::geometry::cos_table_value(&self.b_coef, cos_alpha) * r,
        )
    }
    /// The tabulated contact nearest to `cos_alpha` (for the film law, which varies slowly).
    #[inline]
    pub fn nearest(&self, cos_alpha: f64) -> &PointContact {
        let i = (cos_alpha.clamp(0.0, 1.0) * (TABLE_NODES - 1) as f64).round() as usize;
        &self.contacts[i]
    }
}

/// Mass and inertias (polar, diametral) of the cage: an annulus of the cage's bore, outside
/// diameter and width, less Z cylindrical pockets of diameter D + C_p through its wall; the
/// inertias are those of the full annulus scaled by the mass ratio (an approximation within a
/// few per cent for the paper's cages).
pub fn cage_inertia(g: &BearingGeometry) -> Option<(f64, f64, f64)> {
    let c = g.cage.as_ref()?;
    let (ro, ri, w) = (0.5 * c.outer_diameter, 0.5 * c.inner_diameter, c.width);
    let rho = c.material.density.value();
    let annulus = PI * (ro * ro - ri * ri) * w;
    let dp = g.ball_diameter + c.pocket_clearance;
    let pockets = g.ball_count as f64 * 0.25 * PI * dp * dp * (ro - ri);
    let m = rho * (annulus - pockets).max(0.1 * annulus);
    let polar = 0.5 * m * (ro * ro + ri * ri);
    let diametral = m * (3.0 * (ro * ro + ri * ri) + w * w) / 12.0;
    Some((m, polar, diametral))
}

/// A race's groove curvature centre in a ball's load plane with the rings undisplaced (paper
/// Eq. 1): (f − ½)D, and the centre's (axial offset, locus radius) from the bearing centre. The
/// free contact line through both centres makes the free contact angle; each race's clearance
/// moves its centre along it, and the inner one shifts axially by the mounting `shift` (m) in the
/// thrust direction `sense`.
pub(crate) fn groove_centre(g: &BearingGeometry, inner: bool, sense: f64, shift: f64) -> (f64, [f64; 2]) {
    let (f, clearance) = if inner {
        (g.inner_conformity, g.race_clearance.0)
    } else {
        (g.outer_conformity, g.race_clearance.1)
    };
    let free_distance = (f - 0.5) * g.ball_diameter;
    let l0 = free_distance - clearance;
    let (sa, ca) = g.free_contact_angle.sin_cos();
    let centre = if inner {
        [sense * (l0 * sa + shift), 0.5 * g.pitch_diameter + l0 * ca]
    } else {
        [-sense * l0 * sa, 0.5 * g.pitch_diameter - l0 * ca]
    };
    (free_distance, centre)
}

/// Exact shares of the Hertz line load q(ξ) ∝ 1 − ξ² over `n` equal strips of ξ ∈ [−1, 1], and
/// the strips' mid-points.
pub(crate) fn strip_weights(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut w = Vec::with_capacity(n);
    let mut x = Vec::with_capacity(n);
    let h = 2.0 / n as f64;
    let cum = |xi: f64| 0.75 * (xi - xi * xi * xi / 3.0);
    for k in 0..n {
        let (a, b) = (-1.0 + k as f64 * h, -1.0 + (k + 1) as f64 * h);
        w.push(cum(b) - cum(a));
        x.push(0.5 * (a + b));
    }
    (w, x)
}

/// Regularised direction of a sliding velocity: v/max(|v|, v_reg).
#[inline]
pub fn regularised(v: &Vec3, v_reg: f64) -> Vec3 {
    let n = v.norm().max(v_reg);
    if n > 0.0 && n.is_finite() { v / n } else { Vec3::zeros() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::LubricantSpec;
    use crate::geometry::tests::table2;
    use crate::prepared::Preload;
    use crate::quasistatic::JonesHarrisOptions;
    use crate::thrust::ThrustDirection;
    use raceway_core::units::{Density, PressureViscosity, Viscosity};
    use raceway_tribology::traction::{Eyring, TractionInput};

    /// The traction law of `dynamics` prepared for the Table-2 bearing with `lubricant`.
    fn prepared_law(dynamics: &str, lubricant: LubricantSpec) -> Arc<dyn TractionLaw> {
        let mut g = table2(12, 65.004);
        g.lubricant = lubricant;
        let bearing =
            PreparedBearing::new(g, ThrustDirection::PlusX, JonesHarrisOptions::default(), Preload::None)
                .unwrap();
        let spec: DynamicsSpec = toml::from_str(dynamics).unwrap();
        PreparedDynamics::new(bearing, &spec).spec.traction
    }

    #[test]
    fn traction_laws_read_the_bearings_lubricant_unless_the_scene_gives_theirs() {
        let oil = LubricantSpec {
            viscosity: Viscosity::si(0.05),
            pressure_viscosity: PressureViscosity::si(2.0e-8),
            density: Density::si(900.0),
            temperature_law: None,
        };
        // a point of Newtonian Eyring shear: μ ∝ η0 e^(α p), so both properties show
        let input = TractionInput {
            slip_velocity: [1e-3, 0.0],
            entrainment_speed: 1.0,
            pressure: 1e5,
            film_thickness: 1e-6,
        };
        let eyring = |eta: f64, alpha: f64| Eyring {
            viscosity: Some(Viscosity::si(eta)),
            pressure_viscosity: Some(PressureViscosity::si(alpha)),
            ..Eyring::default()
        };
        let law = prepared_law(r#"traction = { type = "eyring" }"#, oil);
        assert_eq!(law.coefficient(&input), eyring(0.05, 2.0e-8).coefficient(&input));
        assert_ne!(law.coefficient(&input), eyring(0.033, 1.28e-8).coefficient(&input));
        // the scene's own value wins; what it leaves out still comes from the bearing
        let law = prepared_law(r#"traction = { type = "eyring", viscosity = "0.02 Pa s" }"#, oil);
        assert_eq!(law.coefficient(&input), eyring(0.02, 2.0e-8).coefficient(&input));
        // a law that reads no lubricant is used as it is
        let law = prepared_law(r#"traction = { type = "coulomb", mu = 0.1 }"#, oil);
        assert!((law.coefficient(&input)[0] + 0.1).abs() < 1e-15);
    }

    #[test]
    fn strip_weights_sum_to_one_and_are_symmetric() {
        for n in [1, 2, 5, 9, 20] {
            let (w, x) = strip_weights(n);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "{n}");
            for k in 0..n {
                assert!((w[k] - w[n - 1 - k]).abs() < 1e-15);
                assert!((x[k] + x[n - 1 - k]).abs() < 1e-15);
            }
        }
        // one strip of the parabola holds everything; the centre of 3 strips holds 13/27
        assert!((strip_weights(3).0[1] - 13.0 / 27.0).abs() < 1e-14);
    }
}
