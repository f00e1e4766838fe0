//! raceway-core: the generic multibody engine of raceway. It knows nothing about bearings.
//!
//! Data flows scene → model → state → solver → record (see ARCHITECTURE.md):
//! - [`scene`]: the TOML schema, `--set` overrides, validation, errors with file and line;
//! - [`model`]: components expand into bodies, joints and force elements in a
//!   [`model::ModelBuilder`]; the compiled [`model::Model`] evaluates the right-hand side;
//! - [`kinematics`], [`structure`], [`build_error`]: the vocabulary below everything else —
//!   a body's motion, the model's bodies and their [`structure::BodyRef`], build errors;
//! - [`body`], [`joint`], [`element`]: rigid and flexible bodies, joints by elimination,
//!   force elements and their contract (`ForceElement`, `Context`, `Loads`, `Resolver`);
//! - [`prelude`]: what a plugin author imports (docs/plugins.md);
//! - [`fem`]: Timoshenko shaft elements, disks, materials, the `shaft` component;
//! - [`analysis`]: static deflection, modal analysis, Campbell diagram, unbalance response;
//! - [`solver`]: Dormand–Prince 5(4) with dense output, fixed-step RK4;
//! - [`record`]: NPY output of declared channels and `summary.json`;
//! - [`sim`]: one run from a loaded scene, wiring the pieces together.

pub mod analysis;
pub mod body;
pub mod build_error;
pub mod components;
pub mod element;
pub mod fem;
pub mod joint;
pub mod kinematics;
pub mod math;
pub mod model;
pub mod prelude;
pub mod record;
pub mod scene;
pub mod sim;
pub mod solver;
pub mod state;
pub mod structure;
pub mod units;
