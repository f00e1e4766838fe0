//! The motion of a body's reference point (its centre of mass, or a flexible-body node) at one
//! instant: what bodies and joints compute from the state and force elements read. It sits at
//! the bottom of the engine's levels, below `body/`, `joint/` and `element/`.

use crate::math::{Quat, Vec3};

/// Position, orientation, velocity and angular velocity (inertial axes) of a body's
/// reference point (its centre of mass, or the node).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kinematics {
    /// position (m)
    pub position: Vec3,
    /// orientation, body → inertial
    pub orientation: Quat,
    /// velocity (m/s)
    pub velocity: Vec3,
    /// angular velocity in inertial axes (rad/s)
    pub angular_velocity: Vec3,
}

impl Kinematics {
    /// The ground frame.
    pub const GROUND: Kinematics = Kinematics {
        position: Vec3::new(0.0, 0.0, 0.0),
        orientation: Quat::new_unchecked(nalgebra::Quaternion::new(1.0, 0.0, 0.0, 0.0)),
        velocity: Vec3::new(0.0, 0.0, 0.0),
        angular_velocity: Vec3::new(0.0, 0.0, 0.0),
    };
    /// Velocity of a material point at `p` (inertial position) moving with the body.
    #[inline]
    pub fn point_velocity(&self, p: &Vec3) -> Vec3 {
        self.velocity + self.angular_velocity.cross(&(p - self.position))
    }
}
