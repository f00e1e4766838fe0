//! The quasi-static equivalent of a dynamic bearing, for static and linearised analyses
//! (`BuildPurpose::Analysis`): the Jones–Harris load of the balls on the inner ring at the
//! node's displacement and speed, every ball in its quasi-static equilibrium (physics-notes
//! §3.2, [`crate::quasistatic::JonesHarris::ring_reaction`]). Its derivative with respect to the
//! node's displacement, taken by the engine's linearisation, is the bearing's 5×5 stiffness at
//! its operating point — recomputed at every speed of a Campbell diagram. The outer ring is the
//! ground or the dynamic bearing's `outer_ring` body ([`crate::housing`]); a spring preload
//! floats it axially ([`crate::preload`]).

use super::PreparedDynamics;
use crate::component_made::component_made_serde;
use crate::housing::Housing;
use crate::preload::float_axial;
use raceway_core::element::{ForceElement, SignalSpec};
use raceway_core::math::Vec3;
use raceway_core::model::{BodyRef, BuildError, Context, Loads, Structure};
use std::sync::Arc;

/// Jones–Harris bearing element on a rotor node (scene tag `ball_bearing_quasistatic`); the
/// bearing component makes it, bound to its node, in place of the dynamic bearing when a model
/// is built for analysis. Its Jones–Harris model (scene options, preload shift) is the prepared
/// bearing's.
#[derive(Debug)]
pub struct BallBearingQuasiStatic {
    /// Element name.
    pub name: String,
    /// The bearing.
    pub bearing: Arc<PreparedDynamics>,
    node: BodyRef,
    flex: usize,
    index: usize,
    speed: usize,
    housing: Option<Housing>,
    float_target: Option<f64>,
    warm: Vec<[f64; 2]>,
    last: Option<([f64; 5], f64, [f64; 5])>,
}

component_made_serde!(
    BallBearingQuasiStatic,
    "ball_bearing_quasistatic",
    "with a `dynamics` table, built for analysis"
);

impl BallBearingQuasiStatic {
    /// The element of `bearing` on `node` of `structure` (the component's constructor).
    pub(crate) fn new(
        name: String,
        node: BodyRef,
        structure: &Structure,
        bearing: Arc<PreparedDynamics>,
        outer_ring: Option<&str>,
        float_target: Option<f64>,
    ) -> Result<Self, BuildError> {
        let BodyRef::Node { flex, node: index } = node else {
            return Err(BuildError::at(
                "node",
                "a ball bearing sits on a flexible-body node, written `body.node`",
            ));
        };
        let Some(speed) = structure.speed_of(node) else {
            return Err(BuildError::at(
                "node",
                "the inner ring spins with its node: give its body a `speed`",
            ));
        };
        let centre = structure.flex[flex].nodes[index].position;
        let housing = match outer_ring {
            Some(o) => Housing::find(structure, "dynamics.outer_ring", o, centre)?,
            None => None,
        };
        Ok(BallBearingQuasiStatic {
            name,
            bearing,
            node,
            flex,
            index,
            speed,
            housing,
            float_target,
            warm: Vec::new(),
            last: None,
        })
    }
}

#[typetag::serde(name = "ball_bearing_quasistatic")]
impl ForceElement for BallBearingQuasiStatic {
    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    fn apply(&mut self, ctx: &Context, loads: &mut Loads) {
        let o = self.index * 5;
        let qs = &ctx.flex_q(self.flex)[o..o + 5];
        let mut q = [qs[0], qs[1], qs[2], qs[3], qs[4]];
        if let Some(h) = &self.housing {
            h.relative(ctx, &mut q, &mut [0.0; 5]);
        }
        let w = ctx.spin(self.speed).speed;
        let f = match self.last {
            Some((lq, lw, lf)) if lq == q && lw == w => lf,
            _ => {
                // NaN makes the analysis stop with "a force became NaN" rather than use a wrong load
                let jh = &self.bearing.bearing.jones_harris;
                let warm = &mut self.warm;
                let mut at = q;
                if let Some(target) = self.float_target {
                    at[0] += float_axial(&q, target, |p| jh.ring_reaction(p, w, warm).map(|f| f[0]))
                        .unwrap_or(f64::NAN);
                }
                let f = jh.ring_reaction(&at, w, warm).unwrap_or([f64::NAN; 5]);
                self.last = Some((q, w, f));
                f
            }
        };
        loads.add(self.node, Vec3::new(f[0], f[1], f[2]), Vec3::new(0.0, f[3], f[4]));
        if let Some(h) = &self.housing {
            h.react(loads, &f);
        }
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
