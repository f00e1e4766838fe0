//! raceway-roller: the cylindrical roller bearing plugin (physics-notes-2 §1).
//!
//! - [`geometry`]: the scene description (rollers, profile, flanges for NU/N/NJ/NUP, roller
//!   ends, cage, materials, lubricant), checked and derived geometry;
//! - [`model`]: the quasi-static bearing, rigid rings and sliced rollers in equilibrium with
//!   their centrifugal force, the ring load and its analytic 5×5 tangent stiffness;
//! - [`solve`]: the operating point (loads or displacements per ring DOF, speed) by Newton;
//! - [`spring_element`]: the model as the force element `roller_bearing_spring`;
//! - [`component`]: the scene component `cylindrical_roller_bearing`;
//! - [`output`]: the quasi-static JSON and table of `raceway quasistatic`;
//! - [`dynamics`]: the dynamic bearing (every roller and the cage as 6-DOF bodies, sliced
//!   roller–race contacts with traction and film, end–flange, pocket, land and drag elements);
//! - [`edge_pressure`]: the pressure along one roller–race contact on an elastic half-space
//!   (influence coefficients: the edge stress the independent slices cannot show).
//!
//! What it shares rather than copies: the lubricant table, line-contact film and slice laws
//! (`raceway_tribology`), the ring load/displacement tables, `RingDof`/`Operating`, the thrust
//! direction, the geometry error and the component-made element serde (`raceway_bearing`).

#![warn(missing_docs)]

pub mod component;
pub mod dynamics;
pub mod edge_pressure;
pub mod geometry;
pub mod model;
pub mod output;
pub mod solve;
pub mod spring_element;

pub use component::RollerBearingComponent;
pub use geometry::{Design, RollerGeometry};
pub use model::RollerModel;
pub use solve::RollerSolution;
