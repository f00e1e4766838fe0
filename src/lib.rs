//! raceway: a simulator of rolling-element machines — ball bearings with every ball and cage,
//! elastic rotors, and the coupled system — as multibody dynamics in time.
//!
//! This facade re-exports the engine and names every plugin crate, so that their typetag
//! components, elements and laws are registered in any binary that links `raceway`.

pub use raceway_bearing as bearing;
pub use raceway_core as core;
pub use raceway_roller as roller;
pub use raceway_tribology as tribology;

pub mod cli;
pub mod plot;
pub mod report;
pub mod sweep;
