//! Joints by elimination (DESIGN.md idea 4).
//!
//! - Fixed to ground: `BodyRef::Ground` is the inertial frame; a body "fixed to ground" is
//!   simply not a body — its loads go nowhere.
//! - Attached to a flexible-body node with a prescribed spin: the attached rigid body's
//!   translation and tilt are the node's, its spin angle about the x axis is prescribed by a
//!   speed profile. Its mass and diametral inertia are added to the node, its polar inertia
//!   spins as a gyroscopic term, and any load applied to it is returned to the node (the spin
//!   torque, about x, is taken by the drive and published as a signal).

pub mod speed;

pub use speed::{SpeedProfile, Spin};

use crate::kinematics::Kinematics;
use crate::math::{Vec3, tilt_rotation};
use nalgebra::UnitQuaternion;

/// Index of a speed profile in the model.
pub type SpeedRef = usize;

/// A rigid body attached to a flexible-body node, spinning about x at a prescribed speed.
#[derive(Clone, Debug)]
pub struct AttachedBody {
    /// Unique name in the model.
    pub name: String,
    /// Host flexible body index.
    pub flex: usize,
    /// Host node index.
    pub node: usize,
    /// Mass (kg), added to the node.
    pub mass: f64,
    /// Polar moment of inertia about the spin axis x (kg m²).
    pub polar_inertia: f64,
    /// Diametral moment of inertia (kg m²), added to the node tilts.
    pub diametral_inertia: f64,
    /// Prescribed spin.
    pub speed: SpeedRef,
}

impl AttachedBody {
    /// Kinematics of the attached body from the host node's displacement `u` = (u_x, u_y,
    /// u_z, θ_y, θ_z), its rate `du`, the node's undeformed position and the spin.
    pub fn kinematics(node_position: &Vec3, u: &[f64], du: &[f64], spin: &Spin) -> Kinematics {
        let tilt = tilt_rotation(u[3], u[4]);
        let spin_rot = UnitQuaternion::from_axis_angle(&Vec3::x_axis(), spin.angle);
        Kinematics {
            position: node_position + Vec3::new(u[0], u[1], u[2]),
            orientation: tilt * spin_rot,
            velocity: Vec3::new(du[0], du[1], du[2]),
            angular_velocity: Vec3::new(0.0, du[3], du[4]) + tilt * Vec3::new(spin.speed, 0.0, 0.0),
        }
    }
}
