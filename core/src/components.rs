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
    fn speed_keys(&self) -> Vec<String> {
        self.speed.iter().map(|_| "speed".to_string()).collect()
    }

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
    fn speed_keys(&self) -> Vec<String> {
        self.speed.iter().map(|_| "speed".to_string()).collect()
    }

    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let host = b.structure().find(&self.host).ok_or_else(|| {
            let hint = match b.structure().node_names_hint(12) {
                None => {
                    "no flexible body is defined before this component: list the host body first".to_string()
                }
                Some(nodes) => format!("nodes are written `body.node`, e.g. {nodes}"),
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

/// A rigid shaft: one node `<name>.n0` carrying the shaft's mass and diametral inertia on its
/// five DOFs (u_x, u_y, u_z, θ_y, θ_z), its polar inertia spinning at `speed` (gyroscopic), and
/// no stiffness. It is a one-node flexible body, so anything that sits on a rotor node (an
/// inner ring, a bearing, a point force, a spring to ground) sits on it too. `fixed` holds
/// chosen DOFs at zero (e.g. `["u_y", "u_z", "theta_y", "theta_z"]` for a shaft guided
/// elsewhere).
///
/// ```toml
/// [[component]]
/// type = "rigid_shaft"
/// name = "shaft"
/// mass = "2 kg"
/// polar_inertia = "6e-4 kg m^2"
/// diametral_inertia = "4e-3 kg m^2"
/// speed = "10000 rpm"
/// ```
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidShaftComponent {
    /// Unique name; the node is `<name>.n0`.
    pub name: String,
    /// Mass.
    pub mass: Mass,
    /// Polar moment of inertia (about x).
    pub polar_inertia: Inertia,
    /// Diametral moment of inertia about the node.
    pub diametral_inertia: Inertia,
    /// Undeformed position of the node (default the origin).
    #[serde(default)]
    pub position: Option<[Length; 3]>,
    /// Spin speed.
    pub speed: SpeedProfile,
    /// DOFs held at zero, by name: `u_x`, `u_y`, `u_z`, `theta_y`, `theta_z`.
    #[serde(default)]
    pub fixed: Vec<String>,
}

#[typetag::serde(name = "rigid_shaft")]
impl Component for RigidShaftComponent {
    fn speed_keys(&self) -> Vec<String> {
        vec!["speed".to_string()]
    }

    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let (m, ip, id) = (self.mass.value(), self.polar_inertia.value(), self.diametral_inertia.value());
        if !(m > 0.0 && m.is_finite()) {
            return Err(BuildError::at("mass", "must be positive"));
        }
        if !(id > 0.0 && id.is_finite() && ip >= 0.0 && ip.is_finite()) {
            return Err(BuildError::at(
                "diametral_inertia",
                "inertias must be finite, the diametral one positive",
            ));
        }
        let mass = DMatrix::from_diagonal(&crate::math::DVector::from_vec(vec![m, m, m, id, id]));
        let zero = DMatrix::zeros(NODE_DOFS, NODE_DOFS);
        let node = FlexNode { name: "n0".into(), position: vec3(&self.position) };
        let mut body = FlexibleBody::new(&self.name, vec![node], mass, zero.clone(), zero.clone(), zero)
            .map_err(|e| BuildError::at("", e))?;
        for (k, name) in self.fixed.iter().enumerate() {
            let Some(i) = crate::body::flexible::NODE_DOF_NAMES.iter().position(|n| n == name) else {
                return Err(BuildError::at(
                    &format!("fixed[{k}]"),
                    format!(
                        "unknown DOF `{name}`: use {}",
                        crate::body::flexible::NODE_DOF_NAMES.map(|n| format!("`{n}`")).join(", ")
                    ),
                ));
            };
            body.fix(i);
        }
        let speed = b.add_speed(self.speed);
        body.speed = Some(speed);
        let flex = b.add_flexible(body)?;
        if ip > 0.0 {
            // The polar inertia spins as an attached body of no mass (joints by elimination).
            let host = crate::model::BodyRef::Node { flex, node: 0 };
            b.add_attached(&format!("{}_spin", self.name), host, 0.0, ip, 0.0, Some(speed))?;
        }
        Ok(())
    }
}
