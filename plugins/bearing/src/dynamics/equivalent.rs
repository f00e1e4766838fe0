//! The quasi-static equivalent of a dynamic bearing, for static and linearised analyses
//! (`BuildPurpose::Analysis`): the Jones–Harris load of the balls on the inner ring at the
//! node's displacement and speed, every ball in its quasi-static equilibrium (physics-notes
//! §3.2, [`crate::quasistatic::JonesHarris::ring_reaction`]). Its derivative with respect to the
//! node's displacement, taken by the engine's linearisation, is the bearing's 5×5 stiffness at
//! its operating point — recomputed at every speed of a Campbell diagram. The outer ring is the
//! ground.

use super::{BearingData, build_error};
use crate::quasistatic::{JonesHarris, JonesHarrisOptions, RacewayControl};
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, Resolver};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug)]
struct Bound {
    node: BodyRef,
    flex: usize,
    index: usize,
    speed: usize,
    model: JonesHarris,
}

/// Jones–Harris bearing element on a rotor node (scene tag `ball_bearing_quasistatic`); the
/// bearing component adds it in place of the dynamic bearing when a model is built for analysis.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallBearingQuasiStatic {
    /// Element name.
    pub name: String,
    /// Node of the inner ring, `body.node`.
    pub node: String,
    /// The bearing.
    pub bearing: BearingData,
    /// Raceway control.
    #[serde(default)]
    pub control: RacewayControl,
    /// Include the balls' centrifugal force.
    pub centrifugal: bool,
    /// Include the balls' gyroscopic moment.
    pub gyroscopic: bool,
    #[serde(skip)]
    bound: Option<Bound>,
    #[serde(skip)]
    warm: Vec<[f64; 2]>,
    #[serde(skip)]
    last: Option<([f64; 5], f64, [f64; 5])>,
}

impl BallBearingQuasiStatic {
    /// A new element (the component's constructor).
    pub fn new(name: String, node: String, bearing: BearingData, options: JonesHarrisOptions) -> Self {
        BallBearingQuasiStatic {
            name,
            node,
            bearing,
            control: options.control,
            centrifugal: options.centrifugal,
            gyroscopic: options.gyroscopic,
            bound: None,
            warm: Vec::new(),
            last: None,
        }
    }
}

#[typetag::serde(name = "ball_bearing_quasistatic")]
impl ForceElement for BallBearingQuasiStatic {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn bind(&mut self, r: &mut Resolver) -> Result<(), BuildError> {
        let node = r.body("node", &self.node)?;
        let BodyRef::Node { flex, node: index } = node else {
            return Err(BuildError::at(
                "node",
                "a ball bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let Some(speed) = r.structure().speed_of(node) else {
            return Err(BuildError::at(
                "node",
                "the inner ring spins with its node: give its body a `speed`",
            ));
        };
        let g = self.bearing.geometry().map_err(build_error)?;
        let options = JonesHarrisOptions {
            control: self.control,
            centrifugal: self.centrifugal,
            gyroscopic: self.gyroscopic,
        };
        let shift = self.bearing.dynamics.preload_shift.map_or(0.0, |l| l.value());
        let model =
            JonesHarris::new(g, self.bearing.thrust_direction.sense(), options).with_preload_shift(shift);
        self.bound = Some(Bound { node, flex, index, speed, model });
        Ok(())
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let Some(b) = &self.bound else { return };
        let o = b.index * 5;
        let qs = &ctx.flex_q(b.flex)[o..o + 5];
        let q = [qs[0], qs[1], qs[2], qs[3], qs[4]];
        let w = ctx.spin(b.speed).speed;
        let f = match self.last {
            Some((lq, lw, lf)) if lq == q && lw == w => lf,
            _ => {
                // NaN makes the analysis stop with "a force became NaN" rather than use a wrong load
                let f = b.model.ring_reaction(&q, w, &mut self.warm).unwrap_or([f64::NAN; 5]);
                self.last = Some((q, w, f));
                f
            }
        };
        loads.add(b.node, Vec3::new(f[0], f[1], f[2]), Vec3::new(0.0, f[3], f[4]));
    }

    fn signals(&self) -> Vec<SignalSpec> {
        SignalSpec::node_load()
    }

    fn write_signals(&self, out: &mut [f64]) {
        if let Some((_, _, f)) = self.last {
            out[..5].copy_from_slice(&f);
        }
    }
}
