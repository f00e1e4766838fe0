//! What a plugin author needs, in one `use raceway_core::prelude::*;` (docs/plugins.md): the
//! two plugin traits ([`Component`], [`ForceElement`]) and what their methods take and return —
//! the builder, the binding resolver, the instant's [`Context`] and the [`Loads`] an element
//! writes, body references and kinematics, errors, signals — plus the engine's bodies, speed
//! profiles, vector types and quantities with units that components and elements are made of.
//!
//! A crate implementing the traits also depends on `typetag` and `serde` itself: the
//! `#[typetag::serde(name = "...")]` attribute expands to paths of those crates.

pub use crate::body::{FlexNode, FlexibleBody, NODE_DOFS, RigidBody};
pub use crate::build_error::BuildError;
pub use crate::element::{Context, ForceElement, Loads, Resolver, SignalSpec};
pub use crate::joint::{SpeedProfile, SpeedRef, Spin};
pub use crate::kinematics::Kinematics;
pub use crate::math::{Mat3, Quat, Vec3};
pub use crate::model::{
    BuildPurpose, Component, Declarations, Frequency, Limit, ModelBuilder, OperatingReport, OperatingRequest,
    Per, Reference, SectionDecl, SectionItem, SignalGroup,
};
pub use crate::structure::{BodyRef, Structure};
pub use crate::units::{self, Quantity};
