//! Cage–guide-land contact of a land-riding roller cage (scene tag `roller_cage_land`): the ball
//! bearing's land ([`raceway_bearing::dynamics::land::LandGuide`], paper Eqs. 20–29) on the
//! roller bearing's bodies. The cage's guide surface (`cage.land_diameter`, `cage.land_width`)
//! rides with the diametral `cage.guide_clearance` on the ring `cage.guidance` names: the short
//! journal-bearing film of `dynamics.land.hydrodynamics` (default the π-film, with its Petroff
//! drag torque, the cage's main resistance at speed) and, where a strip touches, the line
//! contact with damping and friction. The land film is dissipative, so the frictionless energy
//! test runs a roller-guided cage.
//!
//! Signals (`NAME.land.…`): as the ball bearing's land element — `force.y|z`, `contact_force`,
//! `eccentricity_ratio`, `cage_centre.y|z`, `cage_speed`, `torque` (the land's torque on the
//! cage about the ring axis), `power_loss`, `drive_power` (0 here: the roller bearing keeps no
//! power ledger).

use super::{PreparedRollerDynamics, RollerBodies};
use raceway_bearing::dynamics::land::{LandGuide, land_signals};
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::model::{BuildError, Context, Loads};
use std::sync::Arc;

/// The land element of a land-riding roller cage.
#[derive(Debug)]
pub struct RollerCageLand {
    /// Element name (`<bearing>.land`).
    pub name: String,
    /// The bearing, shared with its other elements.
    pub bearing: Arc<PreparedRollerDynamics>,
    bodies: RollerBodies,
    guide: LandGuide,
    last: [f64; 10],
}

raceway_bearing::component_made_serde!(
    RollerCageLand,
    "roller_cage_land",
    "cylindrical_roller_bearing",
    "with a `dynamics` table and a land-riding cage"
);

impl RollerCageLand {
    /// The land of `bearing` on `bodies`, `outer` for an outer-ring land; `e_prime` is E′ of
    /// cage on ring. Errors name the missing cage keys.
    pub(crate) fn new(
        name: String,
        bearing: Arc<PreparedRollerDynamics>,
        bodies: RollerBodies,
        outer: bool,
        e_prime: f64,
    ) -> Result<Self, BuildError> {
        let g = &bearing.geometry;
        let need = |key: &str, v: Option<raceway_core::units::Length>| {
            v.map(|l| l.value()).ok_or_else(|| {
                BuildError::at(
                    &format!("cage.{key}"),
                    "a dynamic land-riding cage needs `land_diameter`, `land_width` and `guide_clearance`",
                )
            })
        };
        let diameter = need("land_diameter", g.cage.land_diameter)?;
        let width = need("land_width", g.cage.land_width)?;
        let clearance = need("guide_clearance", g.cage.guide_clearance)?;
        let guide = LandGuide::new(
            &bearing.spec.land,
            outer,
            0.5 * diameter,
            width,
            clearance,
            e_prime,
            bearing.spec.cage.inertia.mass.value(),
            g.lubricant.viscosity.value(),
        )?;
        Ok(RollerCageLand { name, bearing, bodies, guide, last: [0.0; 10] })
    }
}

#[typetag::serde(name = "roller_cage_land")]
impl ForceElement for RollerCageLand {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let ring = self.guide.ring(self.bodies.inner, self.bodies.outer);
        let l = self.guide.apply(&self.bearing.spec.land, ctx, self.bodies.cage, ring, loads);
        self.last = l.signals(0.0);
    }

    fn potential_energy(&self, ctx: &Context) -> f64 {
        let ring = self.guide.ring(self.bodies.inner, self.bodies.outer);
        self.guide.potential_energy(ctx, ctx.rigid(self.bodies.cage), ring)
    }

    fn signals(&self) -> Vec<SignalSpec> {
        land_signals()
    }

    fn write_signals(&self, out: &mut [f64]) {
        out[..10].copy_from_slice(&self.last);
    }
}
