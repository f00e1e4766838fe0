//! Force elements: everything that produces load. The `ForceElement` trait, and the generic
//! elements every machine can reuse (gravity, linear spring–damper, point force, rotating
//! unbalance, linear bearing, penalty contact between parry3d shapes). Plugins add elements by implementing
//! the trait with `#[typetag::serde(name = "...")]`; a scene lists them under `[[element]]`.
//!
//! An element is deserialised with names (`body = "disk"`), then `bind` resolves those names
//! to indices once through a [`Resolver`]; `apply` runs in the right-hand side, reads a
//! [`Context`], writes [`Loads`] and must not allocate. The contract (`force_element.rs`,
//! `context.rs`, `resolver.rs`) depends only on the levels below: `structure`, `kinematics`,
//! `body`, `joint`, `build_error`.

mod contact;
mod context;
mod force_element;
mod gravity;
mod linear_bearing;
mod point_force;
mod resolver;
mod spring_damper;
mod unbalance;

pub use contact::{ContactShape, PenaltyContact};
pub use context::{Context, Loads};
pub(crate) use force_element::unbound;
pub use force_element::{ForceElement, SignalSpec};
pub use gravity::Gravity;
pub use linear_bearing::{Coefficients, LinearBearing, TableRow};
pub use point_force::PointForce;
pub use resolver::Resolver;
pub use spring_damper::{Axes6, SpringDamper};
pub use unbalance::Unbalance;
