//! A user crate that brings its own tribology law (DESIGN.md idea 2, issue 4 "Show"): a
//! [`TractionLaw`] that lives in neither plugin crate, registered with typetag under a new tag,
//! together with a force element that reads any `TractionLaw` from its scene table.
//!
//! * [`UserLinear`] (`type = "user_linear"`): μ⃗ = −slope·v_s, a viscous-like law with the slope
//!   in s/m — a unit kind the engine does not define either, declared here through the engine's
//!   public `Kind` trait.
//! * [`SlidingPuck`] (`type = "user_sliding_puck"`): a body sliding on the ground plane z = 0
//!   under a constant normal load N; the traction force is N·μ⃗(v_x, v_y) from the scene's
//!   `traction` table. With `user_linear` it is a linear drag −slope·N·v, so the motion has the
//!   closed form v(t) = v0·e^(−slope·N·t/m) that the tests check.

//!
//! It is the worked example of docs/plugins.md: the plugin contract comes from
//! `raceway_core::prelude`, and `src/bin/raceway-user.rs` is the raceway CLI with this crate
//! linked in.

pub mod magnetic;

use raceway_core::prelude::*;
use raceway_core::units::{Dimension, Force, Kind};
use raceway_tribology::traction::{TractionInput, TractionLaw};
use serde::{Deserialize, Serialize};

/// Marker of an inverse speed (s/m), the unit of [`UserLinear::slope`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlownessKind;

impl Kind for SlownessKind {
    const DIM: Dimension = Dimension::new(0, -1, 1, 0);
    const NAME: &'static str = "an inverse speed";
    const EXAMPLE: &'static str = "0.1 s/m";
    const SI_UNIT: &'static str = "s/m";
}

/// Inverse speed (s/m).
pub type Slowness = Quantity<SlownessKind>;

/// μ⃗ = −slope·v_s, saturating at `max_mu` (scene tag `"user_linear"`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UserLinear {
    /// dμ/d|v_s| (s/m).
    pub slope: Slowness,
    /// Largest |μ⃗| (default: no limit).
    #[serde(default = "unlimited")]
    pub max_mu: f64,
}

fn unlimited() -> f64 {
    f64::INFINITY
}

#[typetag::serde(name = "user_linear")]
impl TractionLaw for UserLinear {
    fn coefficient(&self, input: &TractionInput) -> [f64; 2] {
        let [vx, vy] = input.slip_velocity;
        let speed = vx.hypot(vy);
        let mu = (self.slope.value() * speed).min(self.max_mu);
        if speed > 0.0 { [-mu * vx / speed, -mu * vy / speed] } else { [0.0, 0.0] }
    }
}

/// A body sliding on the ground plane z = 0 under a constant normal load, with traction from
/// any [`TractionLaw`] (scene tag `"user_sliding_puck"`). The normal load itself is not applied
/// (the plane carries it); only the tangential traction N·μ⃗ acts on the body.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlidingPuck {
    /// Name of the sliding body.
    pub body: String,
    /// Normal load N pressing the body on the plane.
    pub normal_load: Force,
    /// The traction law, by its `type` tag.
    pub traction: Box<dyn TractionLaw>,
    #[serde(skip)]
    target: Option<BodyRef>,
}

#[typetag::serde(name = "user_sliding_puck")]
impl ForceElement for SlidingPuck {
    fn name(&self) -> Option<&str> {
        Some("puck_traction")
    }
    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        self.target = Some(r.body("body", &self.body)?);
        Ok(())
    }
    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let Some(t) = self.target else { return };
        let v = ctx.kinematics(t).velocity;
        let input = TractionInput {
            slip_velocity: [v.x, v.y],
            entrainment_speed: 0.0,
            pressure: 0.0,
            film_thickness: 0.0,
        };
        let mu = self.traction.coefficient(&input);
        let n = self.normal_load.value();
        loads.add(t, Vec3::new(n * mu[0], n * mu[1], 0.0), Vec3::zeros());
    }
}
