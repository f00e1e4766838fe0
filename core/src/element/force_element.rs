//! The element contract: the `ForceElement` trait every load-producing element implements, and
//! `SignalSpec`, what it publishes for the recorder.

use super::{Context, Loads, Resolver};
use crate::build_error::BuildError;
use std::fmt::Debug;

/// A signal an element publishes for the recorder, e.g. `force.y` in N.
#[derive(Clone, Debug, PartialEq)]
pub struct SignalSpec {
    /// Name after the element name: `<element>.<name>`.
    pub name: String,
    /// SI unit.
    pub unit: String,
}

impl SignalSpec {
    /// A signal spec.
    pub fn new(name: impl Into<String>, unit: impl Into<String>) -> Self {
        SignalSpec { name: name.into(), unit: unit.into() }
    }

    /// The signals of a load on a flexible-body node, in the node's DOF order: `force.{x,y,z}`
    /// and `moment.{y,z}` (there is no torsion DOF), for bearing-like elements.
    pub fn node_load() -> Vec<SignalSpec> {
        vec![
            SignalSpec::new("force.x", "N"),
            SignalSpec::new("force.y", "N"),
            SignalSpec::new("force.z", "N"),
            SignalSpec::new("moment.y", "N m"),
            SignalSpec::new("moment.z", "N m"),
        ]
    }
}

/// A force element.
#[typetag::serde(tag = "type")]
pub trait ForceElement: Send + Sync + Debug {
    /// The element's name, if the scene gave one (used for signals and messages).
    fn name(&self) -> Option<&str> {
        None
    }
    /// Resolve names to indices and precompute constants. Called once, after every body
    /// exists. Errors name the offending key relative to the element's table.
    fn bind(&mut self, _resolver: &mut Resolver) -> Result<(), BuildError> {
        Ok(())
    }
    /// Add this element's loads at the instant `ctx`.
    fn apply(&mut self, ctx: &Context, loads: &mut Loads);
    /// Whether this element is an excitation (a prescribed time-varying load, e.g. an
    /// unbalance) rather than a reaction to the motion. Static and linearised analyses leave
    /// excitations out of the operating point and treat them as harmonic inputs at 1× speed.
    fn is_excitation(&self) -> bool {
        false
    }
    /// Potential energy stored in the element (J), for energy checks; 0 if non-conservative.
    fn potential_energy(&self, _ctx: &Context) -> f64 {
        0.0
    }
    /// Signals this element publishes.
    fn signals(&self) -> Vec<SignalSpec> {
        Vec::new()
    }
    /// Write the signals' values from the last `apply`, in the order of `signals`.
    fn write_signals(&self, _out: &mut [f64]) {}
    /// The keys of this element's scene table (when listed in `[[element]]`) that hold a speed
    /// a sweep sets to each case's speed (`speed`), relative to the table; only keys it has.
    fn speed_keys(&self) -> Vec<String> {
        Vec::new()
    }
}

/// Serde helper: `#[serde(skip)]` fields of bound elements.
pub(crate) fn unbound<T: Default>() -> T {
    T::default()
}
