//! Components: what a scene lists. Each expands itself into bodies, joints and force elements
//! in a `ModelBuilder` (a shaft, a disk, a bearing, a spring, ...). Plugins add components by
//! implementing this trait with `#[typetag::serde(name = "...")]`.

use super::ModelBuilder;
use super::operating::{OperatingReport, OperatingRequest, RunRecord};
use crate::build_error::BuildError;
use std::fmt::Debug;

/// A scene component.
#[typetag::serde(tag = "type")]
pub trait Component: Send + Sync + Debug {
    /// Add this component's bodies, joints and elements to the builder.
    fn build(&self, builder: &mut ModelBuilder) -> Result<(), BuildError>;

    /// The component's name in the scene, if it has one (what the front end selects by).
    fn name(&self) -> Option<&str> {
        None
    }

    /// The component's quasi-static operating point (`raceway quasistatic`), or `None` if it
    /// has none (a shaft, a body). An error's key is relative to the component's table.
    fn operating_point(
        &self,
        _request: &OperatingRequest<'_>,
    ) -> Option<Result<OperatingReport, BuildError>> {
        None
    }

    /// What the component derives from a completed run's record (a bearing's rating life along
    /// the run), as a JSON object of its plugin's keys, or `None` if it derives nothing. The
    /// `request` is as for [`Self::operating_point`] (for a comparison at the component's own
    /// quasi-static point); the front end writes the object into the run's `metrics.json` and a
    /// sweep's table, and declared report sections show it. An error's key is relative to the
    /// component's table.
    fn run_results(
        &self,
        _record: &RunRecord<'_>,
        _request: &OperatingRequest<'_>,
    ) -> Option<Result<serde_json::Value, BuildError>> {
        None
    }

    /// The keys of this component's scene table that hold a speed a sweep sets to each case's
    /// speed (`speed`, `quasistatic.speed`), relative to the table; only keys the table has.
    fn speed_keys(&self) -> Vec<String> {
        Vec::new()
    }

    /// A check of the component against the whole scene (`scene`: its table after overrides),
    /// made after every component and element is built: e.g. a bearing preloaded against nothing
    /// on its shaft. An error's key is relative to the component's table. Default: none.
    fn check_scene(&self, _scene: &toml::Table) -> Result<(), BuildError> {
        Ok(())
    }
}
