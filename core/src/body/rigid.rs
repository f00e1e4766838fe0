//! Free rigid body with 6 DOF: position and velocity in the inertial frame, orientation as a
//! unit quaternion (body → inertial), angular velocity in the body frame. Newton–Euler
//! equations with the full inertia tensor about the centre of mass (paper Eqs. 30 and 32):
//!
//!   m·v̇ = F,    I·ω̇ + ω × (I·ω) = Rᵀ·τ,    q̇ = ½ q ⊗ (0, ω),    ṙ = v.

use crate::kinematics::Kinematics;
use crate::math::{Mat3, Quat, Vec3, quat_from_slice, quat_to_array};

/// State entries per rigid body: r (3), q = [w, x, y, z] (4), v (3), ω_body (3).
pub const RIGID_STATE_LEN: usize = 13;

/// A free rigid body.
#[derive(Clone, Debug)]
pub struct RigidBody {
    /// Unique name in the model.
    pub name: String,
    /// Mass (kg).
    pub mass: f64,
    /// Inertia tensor about the centre of mass, in body axes (kg m²).
    pub inertia: Mat3,
    /// Inverse of `inertia`.
    pub inertia_inv: Mat3,
    /// Initial position of the centre of mass (m).
    pub position: Vec3,
    /// Initial orientation.
    pub orientation: Quat,
    /// Initial velocity (m/s, inertial).
    pub velocity: Vec3,
    /// Initial angular velocity (rad/s, body axes).
    pub angular_velocity: Vec3,
    /// Use the "spin" absolute tolerance for the angular velocity (fast-spinning bodies such
    /// as balls) instead of the "angular_velocity" one.
    pub spinning: bool,
}

impl RigidBody {
    /// A body at rest at the origin. Fails if the mass is not positive or the inertia is not
    /// symmetric positive definite.
    pub fn new(name: impl Into<String>, mass: f64, inertia: Mat3) -> Result<Self, String> {
        if !(mass > 0.0 && mass.is_finite()) {
            return Err(format!("mass must be positive, got {mass} kg"));
        }
        if (inertia - inertia.transpose()).abs().max() > 1e-12 * inertia.abs().max() {
            return Err("inertia tensor must be symmetric".into());
        }
        let chol = inertia.cholesky().ok_or_else(|| {
            "inertia tensor (principal moments with any products_of_inertia) must be positive definite"
                .to_string()
        })?;
        let eig = inertia.symmetric_eigenvalues();
        let (a, b, c) = (eig[0], eig[1], eig[2]);
        if a > b + c + 1e-12 * (a + b + c)
            || b > a + c + 1e-12 * (a + b + c)
            || c > a + b + 1e-12 * (a + b + c)
        {
            return Err(format!(
                "principal moments {a:.4e}, {b:.4e}, {c:.4e} kg m^2 violate the triangle inequality: no real body has them"
            ));
        }
        Ok(RigidBody {
            name: name.into(),
            mass,
            inertia,
            inertia_inv: chol.inverse(),
            position: Vec3::zeros(),
            orientation: Quat::identity(),
            velocity: Vec3::zeros(),
            angular_velocity: Vec3::zeros(),
            spinning: false,
        })
    }

    /// Write the initial state into its 13-slot slice.
    pub fn write_initial(&self, y: &mut [f64]) {
        y[0..3].copy_from_slice(self.position.as_slice());
        y[3..7].copy_from_slice(&quat_to_array(&self.orientation));
        y[7..10].copy_from_slice(self.velocity.as_slice());
        y[10..13].copy_from_slice(self.angular_velocity.as_slice());
    }

    /// Kinematics from the body's state slice (angular velocity returned in inertial axes).
    pub fn kinematics(y: &[f64]) -> Kinematics {
        let q = quat_from_slice(&y[3..7]);
        let w_body = Vec3::new(y[10], y[11], y[12]);
        Kinematics {
            position: Vec3::new(y[0], y[1], y[2]),
            orientation: q,
            velocity: Vec3::new(y[7], y[8], y[9]),
            angular_velocity: q * w_body,
        }
    }

    /// Time derivative of the body's state under force `f` and torque `tau` about the centre
    /// of mass, both in inertial axes.
    pub fn derivative(&self, y: &[f64], f: &Vec3, tau: &Vec3, dy: &mut [f64]) {
        let (qw, qx, qy, qz) = (y[3], y[4], y[5], y[6]);
        let w = Vec3::new(y[10], y[11], y[12]);
        // ṙ = v
        dy[0] = y[7];
        dy[1] = y[8];
        dy[2] = y[9];
        // q̇ = ½ q ⊗ (0, ω)
        dy[3] = 0.5 * (-qx * w.x - qy * w.y - qz * w.z);
        dy[4] = 0.5 * (qw * w.x + qy * w.z - qz * w.y);
        dy[5] = 0.5 * (qw * w.y + qz * w.x - qx * w.z);
        dy[6] = 0.5 * (qw * w.z + qx * w.y - qy * w.x);
        // v̇ = F/m
        let a = f / self.mass;
        dy[7] = a.x;
        dy[8] = a.y;
        dy[9] = a.z;
        // I ω̇ = τ_b − ω × Iω
        let q = quat_from_slice(&y[3..7]);
        let tau_b = q.inverse_transform_vector(tau);
        let wdot = self.inertia_inv * (tau_b - w.cross(&(self.inertia * w)));
        dy[10] = wdot.x;
        dy[11] = wdot.y;
        dy[12] = wdot.z;
    }

    /// Kinetic energy ½ m v² + ½ ωᵀ I ω.
    pub fn kinetic_energy(&self, y: &[f64]) -> f64 {
        let v = Vec3::new(y[7], y[8], y[9]);
        let w = Vec3::new(y[10], y[11], y[12]);
        0.5 * self.mass * v.norm_squared() + 0.5 * w.dot(&(self.inertia * w))
    }

    /// Angular momentum about the centre of mass in inertial axes.
    pub fn angular_momentum(&self, y: &[f64]) -> Vec3 {
        let q = quat_from_slice(&y[3..7]);
        let w = Vec3::new(y[10], y[11], y[12]);
        q * (self.inertia * w)
    }
}
