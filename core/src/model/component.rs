//! Components: what a scene lists. Each expands itself into bodies, joints and force elements
//! in a `ModelBuilder` (a shaft, a disk, a bearing, a spring, ...). Plugins add components by
//! implementing this trait with `#[typetag::serde(name = "...")]`.

use super::ModelBuilder;
use crate::build_error::BuildError;
use std::fmt::Debug;

/// A scene component.
#[typetag::serde(tag = "type")]
pub trait Component: Send + Sync + Debug {
    /// Add this component's bodies, joints and elements to the builder.
    fn build(&self, builder: &mut ModelBuilder) -> Result<(), BuildError>;
}
