//! Test-support code that a bench or an example also includes by `#[path]`.

pub mod large_scene;
pub mod roller_skid;
