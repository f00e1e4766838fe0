//! raceway-core: the generic multibody engine of raceway. It knows nothing about bearings.
//!
//! Data flows scene → model → state → solver → record (see ARCHITECTURE.md):
//! - [`scene`]: the TOML schema, `--set` overrides, validation, errors with file and line;
//! - [`model`]: components expand into bodies, joints and force elements in a
//!   [`model::ModelBuilder`]; the compiled [`model::Model`] evaluates the right-hand side;
//! - [`body`], [`joint`], [`element`]: rigid and flexible bodies, joints by elimination,
//!   force elements;
//! - [`fem`]: Timoshenko shaft elements, disks, materials, the `shaft` component;
//! - [`analysis`]: static deflection, modal analysis, Campbell diagram, unbalance response;
//! - [`solver`]: Dormand–Prince 5(4) with dense output, fixed-step RK4;
//! - [`record`]: NPY output of declared channels and `summary.json`;
//! - [`sim`]: one run from a loaded scene, wiring the pieces together.

pub mod analysis;
pub mod body;
pub mod components;
pub mod element;
pub mod fem;
pub mod joint;
pub mod math;
pub mod model;
pub mod record;
pub mod scene;
pub mod sim;
pub mod solver;
pub mod state;
pub mod units;
