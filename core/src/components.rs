//! Scene components for the engine's own bodies: `rigid_body`, `linear_flexible_body` and
//! `attached_body`. Plugins add richer components (a shaft, a bearing) the same way.

use crate::body::{FlexNode, FlexibleBody, NODE_DOFS, RigidBody};
use crate::joint::SpeedProfile;
use crate::math::{DMatrix, Mat3, Quat, Vec3};
use crate::model::{BuildError, Component, ModelBuilder};
use crate::units::{Angle, AngularVelocity, Inertia, Length, Mass, Velocity};
use nalgebra::Unit;
use serde::{Deserialize, Serialize};

fn vec3<K: crate::units::Kind>(v: &Option<[crate::units::Quantity<K>; 3]>) -> Vec3 {
    v.map_or(Vec3::zeros(), |v| Vec3::new(v[0].value(), v[1].value(), v[2].value()))
}

/// Orientation as a rotation about an axis.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxisAngle {
    /// Rotation axis (any length, not zero).
    pub axis: [f64; 3],
    /// Rotation angle.
    pub angle: Angle,
}

/// A free rigid body (6 DOF).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidBodyComponent {
    /// Unique name.
    pub name: String,
    /// Mass.
    pub mass: Mass,
    /// Principal moments of inertia about the body axes x, y, z (centre of mass).
    pub inertia: [Inertia; 3],
    /// Products of inertia [I_xy, I_xz, I_yz] (tensor off-diagonals), default 0.
    #[serde(default)]
    pub products_of_inertia: Option<[Inertia; 3]>,
    /// Initial position of the centre of mass.
    #[serde(default)]
    pub position: Option<[Length; 3]>,
    /// Initial orientation.
    #[serde(default)]
    pub orientation: Option<AxisAngle>,
    /// Initial velocity (inertial axes).
    #[serde(default)]
    pub velocity: Option<[Velocity; 3]>,
    /// Initial angular velocity (body axes).
    #[serde(default)]
    pub angular_velocity: Option<[AngularVelocity; 3]>,
    /// Measure the angular velocity with the `spin` tolerance (fast-spinning bodies).
    #[serde(default)]
    pub spinning: bool,
}

#[typetag::serde(name = "rigid_body")]
impl Component for RigidBodyComponent {
    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let [ixx, iyy, izz] = self.inertia.map(|q| q.value());
        let [ixy, ixz, iyz] = self.products_of_inertia.map_or([0.0; 3], |p| p.map(|q| q.value()));
        let inertia = Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
        let mut body = RigidBody::new(&self.name, self.mass.value(), inertia).map_err(|m| {
            let key = if m.contains("mass") { "mass" } else { "inertia" };
            BuildError::at(key, m)
        })?;
        body.position = vec3(&self.position);
        body.velocity = vec3(&self.velocity);
        body.angular_velocity = vec3(&self.angular_velocity);
        body.spinning = self.spinning;
        if let Some(o) = &self.orientation {
            let axis = Vec3::from(o.axis);
            if !axis.iter().all(|v| v.is_finite()) || axis.norm() <= 0.0 {
                return Err(BuildError::at(
                    "orientation.axis",
                    "rotation axis must be a finite, non-zero vector",
                ));
            }
            body.orientation = Quat::from_axis_angle(&Unit::new_normalize(axis), o.angle.value());
        }
        b.add_rigid(body)?;
        Ok(())
    }
}

/// A node of a `linear_flexible_body`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeSpec {
    /// Name, unique within the body.
    pub name: String,
    /// Undeformed position.
    pub position: [Length; 3],
}

/// A linear flexible body given directly by its matrices (DOF order per node: u_x, u_y, u_z,
/// θ_y, θ_z). The matrices are plain numbers in SI units of each DOF pair (kg, kg m, kg m²,
/// N/m, N/rad, N m/rad, ...); `matrices_in = "SI"` says so explicitly.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlexibleBodyComponent {
    /// Unique name.
    pub name: String,
    /// Must be "SI".
    pub matrices_in: String,
    /// Nodes.
    pub nodes: Vec<NodeSpec>,
    /// Mass matrix.
    pub mass: Vec<Vec<f64>>,
    /// Stiffness matrix.
    pub stiffness: Vec<Vec<f64>>,
    /// Damping matrix (default zero).
    #[serde(default)]
    pub damping: Option<Vec<Vec<f64>>>,
    /// Gyroscopic matrix per rad/s of spin (default zero).
    #[serde(default)]
    pub gyroscopic: Option<Vec<Vec<f64>>>,
    /// Spin speed (scales the gyroscopic matrix; drives attached bodies and unbalances).
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
}

fn matrix(key: &str, rows: &[Vec<f64>], n: usize) -> Result<DMatrix<f64>, BuildError> {
    if rows.len() != n || rows.iter().any(|r| r.len() != n) {
        let found = match rows.iter().position(|r| r.len() != n) {
            Some(i) if rows.len() == n => format!("row {i} has {} entries", rows[i].len()),
            _ => format!("found {} rows", rows.len()),
        };
        return Err(BuildError::at(key, format!("must be {n}×{n} ({NODE_DOFS} DOF per node): {found}")));
    }
    Ok(DMatrix::from_fn(n, n, |i, j| rows[i][j]))
}

#[typetag::serde(name = "linear_flexible_body")]
impl Component for FlexibleBodyComponent {
    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        if self.matrices_in != "SI" {
            return Err(BuildError::at(
                "matrices_in",
                format!("only \"SI\" is supported, found \"{}\"", self.matrices_in),
            ));
        }
        let n = self.nodes.len() * NODE_DOFS;
        let nodes = self
            .nodes
            .iter()
            .map(|s| FlexNode {
                name: s.name.clone(),
                position: Vec3::new(s.position[0].value(), s.position[1].value(), s.position[2].value()),
            })
            .collect();
        let zero = DMatrix::zeros(n, n);
        let m = matrix("mass", &self.mass, n)?;
        let k = matrix("stiffness", &self.stiffness, n)?;
        let c = self.damping.as_ref().map_or(Ok(zero.clone()), |d| matrix("damping", d, n))?;
        let g = self.gyroscopic.as_ref().map_or(Ok(zero), |d| matrix("gyroscopic", d, n))?;
        let mut body = FlexibleBody::new(&self.name, nodes, m, c, k, g).map_err(|e| BuildError::at("", e))?;
        body.speed = self.speed.map(|p| b.add_speed(p));
        b.add_flexible(body)?;
        Ok(())
    }
}

/// A rigid body on a flexible-body node with a prescribed spin about x (an inner ring on its
/// journal, a disk): translation and tilt are the node's.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AttachedBodyComponent {
    /// Unique name.
    pub name: String,
    /// Host node, `body.node`.
    pub host: String,
    /// Mass.
    pub mass: Mass,
    /// Polar moment of inertia (about x).
    pub polar_inertia: Inertia,
    /// Diametral moment of inertia.
    pub diametral_inertia: Inertia,
    /// Spin speed (default: the host body's).
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
}

#[typetag::serde(name = "attached_body")]
impl Component for AttachedBodyComponent {
    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let host = b.structure().find(&self.host).ok_or_else(|| {
            let nodes: Vec<String> = b
                .structure()
                .flex
                .iter()
                .flat_map(|f| f.nodes.iter().map(move |n| format!("`{}.{}`", f.name, n.name)))
                .take(12)
                .collect();
            let hint = if nodes.is_empty() {
                "no flexible body is defined before this component: list the host body first".to_string()
            } else {
                format!("nodes are written `body.node`, e.g. {}", nodes.join(", "))
            };
            BuildError::at("host", format!("no node named `{}`: {hint}", self.host))
        })?;
        let speed = self.speed.map(|p| b.add_speed(p));
        b.add_attached(
            &self.name,
            host,
            self.mass.value(),
            self.polar_inertia.value(),
            self.diametral_inertia.value(),
            speed,
        )?;
        Ok(())
    }
}
