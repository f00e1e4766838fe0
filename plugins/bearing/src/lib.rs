//! raceway-bearing: the angular-contact ball bearing plugin.
//!
//! Built so far (issue 4, first half of the crate):
//! - [`geometry`]: the bearing's scene description, checked and derived geometry (physics-notes
//!   §2.1), Hertz constants per race, characteristic frequencies (§7);
//! - [`spring`]: the quasi-static 5-DOF nonlinear spring (§3.1) with its analytic tangent
//!   stiffness;
//! - [`quasistatic`]: the Jones–Harris quasi-static model at speed (§3.2);
//! - [`component`]: the scene component `angular_contact_ball_bearing` and its force element
//!   `ball_bearing_spring` (the paper's spring–rotor model), and the scene reader used by
//!   `raceway quasistatic`.
//!
//! Not yet written: the dynamic ball–race, ball–pocket and cage–land contact elements.

#![warn(missing_docs)]

pub mod component;
pub mod geometry;
pub mod quasistatic;
pub mod spring;

pub use component::{BallBearingComponent, BallBearingSpring};
pub use geometry::BearingGeometry;
pub use quasistatic::{
    JonesHarris, JonesHarrisOptions, Operating, QuasiStaticSolution, RacewayControl, RingDof,
};
pub use spring::SpringModel;
