//! The few math types the engine uses everywhere (nalgebra, f64), and small rotation helpers.

pub use nalgebra::{DMatrix, DVector, Matrix3, UnitQuaternion, Vector3};

/// A 3-vector in metres, newtons, radians per second, ... (SI).
pub type Vec3 = Vector3<f64>;
/// A 3×3 matrix.
pub type Mat3 = Matrix3<f64>;
/// A unit quaternion (orientation of a body frame in the inertial frame).
pub type Quat = UnitQuaternion<f64>;

/// Orientation of a flexible-body node from its two small tilts (θ_y, θ_z) about the inertial
/// y and z axes. The rotation vector (0, θ_y, θ_z) is exact to first order, which is all a
/// linear finite-element body knows.
pub fn tilt_rotation(theta_y: f64, theta_z: f64) -> Quat {
    UnitQuaternion::from_scaled_axis(Vec3::new(0.0, theta_y, theta_z))
}

/// Quaternion stored as [w, x, y, z] in a state vector → unit quaternion (normalised).
pub fn quat_from_slice(q: &[f64]) -> Quat {
    UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]))
}

/// Unit quaternion → [w, x, y, z].
pub fn quat_to_array(q: &Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}
