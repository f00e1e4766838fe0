//! The outer ring on a rigid body (a housing on springs, a sliding sleeve) for the bearing models
//! that act between the rings as one 5-DOF ring load: the spring (`ball_bearing_spring`) and the
//! dynamic bearing's quasi-static equivalent (`ball_bearing_quasistatic`). As for the dynamic
//! bearing's `dynamics.outer_ring`, the body's centre of mass is the bearing centre (it must sit
//! on the inner ring's node) and the ring moves with the body: the bearing sees the inner ring's
//! displacement relative to it,
//!
//!   q_rel = (u_node − (r − r₀), θ_node − φ_yz),
//!
//! with r₀ the body's position in the scene and φ its small rotation since its scene orientation;
//! the body takes the opposite of the load on the inner ring (force at its centre of mass, tilt
//! moments). The spin moment about x is not transmitted (no friction in these models).

use raceway_core::math::{Quat, Vec3};
use raceway_core::model::{BodyRef, BuildError, Context, Loads, Structure};

/// A rigid outer ring.
#[derive(Clone, Copy, Debug)]
pub struct Housing {
    body: BodyRef,
    position0: Vec3,
    orientation0: Quat,
}

impl Housing {
    /// The outer ring named `name` (`ground`: none) for a bearing whose inner ring sits at
    /// `centre`; the error (at `key`) names what is wrong.
    pub fn find(s: &Structure, key: &str, name: &str, centre: Vec3) -> Result<Option<Housing>, BuildError> {
        match s.find(name) {
            Some(BodyRef::Ground) => Ok(None),
            Some(BodyRef::Rigid(i)) => {
                let b = &s.rigid[i];
                let off = b.position - centre;
                if off.norm() > 1e-6 {
                    return Err(BuildError::at(
                        key,
                        format!(
                            "the outer ring's body `{name}` must have its centre of mass at the bearing centre (the node at \
                             x = {:.4} m, y = {:.4} m, z = {:.4} m); it is {:.3} mm away",
                            centre.x,
                            centre.y,
                            centre.z,
                            off.norm() * 1e3
                        ),
                    ));
                }
                Ok(Some(Housing {
                    body: BodyRef::Rigid(i),
                    position0: b.position,
                    orientation0: b.orientation,
                }))
            }
            _ => Err(BuildError::at(
                key,
                format!("`{name}` is not `ground` or a rigid body defined before this bearing"),
            )),
        }
    }

    /// The ring's displacement (u_x, u_y, u_z, θ_y, θ_z) and its rate.
    pub fn motion(&self, ctx: &Context) -> ([f64; 5], [f64; 5]) {
        let k = ctx.kinematics(self.body);
        let u = k.position - self.position0;
        let phi = (k.orientation * self.orientation0.inverse()).scaled_axis();
        let (v, w) = (k.velocity, k.angular_velocity);
        ([u.x, u.y, u.z, phi.y, phi.z], [v.x, v.y, v.z, w.y, w.z])
    }

    /// The inner ring's displacement `q` relative to the ring (and its rate `v`), in place.
    pub fn relative(&self, ctx: &Context, q: &mut [f64; 5], v: &mut [f64; 5]) {
        let (u, du) = self.motion(ctx);
        for i in 0..5 {
            q[i] -= u[i];
            v[i] -= du[i];
        }
    }

    /// The reaction of load `f` on the inner ring: −f on the body.
    pub fn react(&self, loads: &mut Loads, f: &[f64; 5]) {
        loads.add(self.body, -Vec3::new(f[0], f[1], f[2]), -Vec3::new(0.0, f[3], f[4]));
    }
}
