//! The compiled, immutable system (DESIGN.md idea 1): bodies, joints, force elements and the
//! state layout, built once from components by a [`ModelBuilder`]. Building resolves every
//! name to an index; the right-hand side never looks anything up by name.
//!
//! This is the level above the element contract: it uses `element/`, `body/`, `joint/`,
//! `structure` and `kinematics`, none of which uses it. The `pub use` of their types here keeps
//! the paths `raceway_core::model::{BodyRef, Context, ...}` working; new code (and plugins, via
//! [`crate::prelude`]) names them where they live.

mod builder;
mod channel;
mod compiled;
mod component;
mod declare;
mod energy;
mod operating;

pub use builder::{BuildPurpose, ModelBuilder};
pub use channel::{Channel, ChannelSource};
pub use compiled::{ElementFilter, Model};
pub use component::Component;
pub use declare::{
    Declarations, Limit, ModelDeclarations, Per, Reference, ResultValue, SectionDecl, SectionItem,
    SignalGroup,
};
pub use energy::Energy;
pub use operating::{Frequency, OperatingReport, OperatingRequest, RunRecord, SolutionDisplacements};

pub use crate::build_error::BuildError;
pub use crate::element::{Context, Loads, Resolver};
pub use crate::kinematics::Kinematics;
pub use crate::structure::{BodyRef, Structure};
