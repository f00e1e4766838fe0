//! raceway-bearing: the angular-contact ball bearing plugin.
//!
//! - [`geometry`]: the bearing's scene description, checked and derived geometry (physics-notes
//!   §2.1), Hertz constants per race, characteristic frequencies (§7);
//! - [`deep_groove`]: the deep-groove (radial) bearing's clearance, free contact angle and axial
//!   play (geometry `radial_clearance`);
//! - [`spring`]: the quasi-static 5-DOF nonlinear spring (§3.1) with its analytic tangent
//!   stiffness;
//! - [`quasistatic`]: the Jones–Harris quasi-static model at speed (§3.2);
//! - [`ball_contacts`]: a ball's two contacts at a Jones–Harris solution (spin, roll,
//!   entrainment, EHL film), shared by the report and the friction loss;
//! - [`rating_life`]: ISO 281 / ISO/TS 16281 lives at a quasi-static solution
//!   (`raceway_tribology::life`);
//! - [`friction_loss`]: friction torque, power loss by mechanism and heat split at a
//!   quasi-static solution (`raceway_tribology::friction`);
//! - [`dynamics`]: the dynamic bearing (paper Eqs. 1–32): balls and cage as rigid bodies, the
//!   ball–race, ball–pocket and cage–land contact elements, the initial state from Jones–Harris;
//! - [`traction_equilibrium`]: the steady state of a ball under pure axial load with its friction
//!   from the traction law (no raceway-control hypothesis), the dynamic bearing's reference;
//! - [`broad_phase`]: which balls need the pocket narrow phase;
//! - [`thrust`]: which way of shaft thrust a bearing carries (read by every model above);
//! - [`prepared`]: a bearing prepared once (geometry, resolved preload, Jones–Harris), shared
//!   by the elements of its component;
//! - [`spring_element`]: the spring's force element `ball_bearing_spring`;
//! - [`component`]: the scene component `angular_contact_ball_bearing` (spring or dynamic) and
//!   the scene reader used by `raceway quasistatic`.

#![warn(missing_docs)]

pub mod ball_contacts;
pub mod broad_phase;
pub mod component;
mod component_made;
pub mod deep_groove;
pub mod dynamics;
pub mod friction_loss;
pub mod geometry;
pub mod housing;
pub mod preload;
pub mod prepared;
pub mod quasistatic;
pub mod rating_life;
pub mod spring;
pub mod spring_element;
pub mod thrust;
pub mod traction_equilibrium;

pub use component::BallBearingComponent;
pub use geometry::BearingGeometry;
pub use prepared::{Preload, PreparedBearing};
pub use quasistatic::{
    JonesHarris, JonesHarrisOptions, Operating, QuasiStaticSolution, RacewayControl, RingDof,
};
pub use spring::SpringModel;
pub use spring_element::BallBearingSpring;
pub use thrust::ThrustDirection;
