//! Static deflection under gravity and constant loads (excitations left out), at a speed.

use super::linear::{AnalysisError, free_dofs, static_equilibrium};
use super::modal::node_table;
use crate::model::Model;
use serde::Serialize;

/// Static displacements of every node.
#[derive(Clone, Debug, Serialize)]
pub struct StaticResult {
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Node labels.
    pub nodes: Vec<String>,
    /// Axial positions (m).
    pub x: Vec<f64>,
    /// (u_x, u_y, u_z, θ_y, θ_z) per node (m, rad).
    pub displacement: Vec<[f64; 5]>,
    /// Rigid bodies (housings, sleeves): their displacements from the scene's pose.
    pub bodies: Vec<BodyDisplacement>,
    /// Bearing-like elements (those publishing a node load, `force.{x,y,z}`, `moment.{y,z}`):
    /// their load on the shaft at the solution.
    pub bearings: Vec<NodeReaction>,
    /// The full state at the solution.
    #[serde(skip)]
    pub state: Vec<f64>,
}

/// The load a bearing-like element puts on its node at the static solution.
#[derive(Clone, Debug, Serialize)]
pub struct NodeReaction {
    /// Element name.
    pub name: String,
    /// Force on the shaft (N), inertial x, y, z.
    pub force_n: [f64; 3],
    /// Moment on the shaft (N m) about y and z.
    pub moment_n_m: [f64; 2],
}

/// The node loads of every element that publishes one ([`crate::element::SignalSpec::node_load`]),
/// evaluated at state `y` (excitations off).
pub fn node_reactions(model: &mut Model, y: &[f64]) -> Vec<NodeReaction> {
    let shape = crate::element::SignalSpec::node_load();
    let filter = model.elements_filter();
    model.set_element_filter(crate::model::ElementFilter::NoExcitations);
    model.element_loads(0.0, y);
    model.set_element_filter(filter);
    let mut out = Vec::new();
    for (i, specs) in model.element_signals.iter().enumerate() {
        if specs.len() != shape.len() || specs.iter().zip(&shape).any(|(a, b)| a.name != b.name) {
            continue;
        }
        let mut v = [0.0; 5];
        model.elements[i].write_signals(&mut v);
        out.push(NodeReaction {
            name: model.element_names[i].clone(),
            force_n: [v[0], v[1], v[2]],
            moment_n_m: [v[3], v[4]],
        });
    }
    out
}

/// A rigid body's static displacement.
#[derive(Clone, Debug, Serialize)]
pub struct BodyDisplacement {
    /// Body name.
    pub name: String,
    /// Centre-of-mass displacement (u_x, u_y, u_z) (m) and small rotation (θ_x, θ_y, θ_z)
    /// (rad, inertial axes) from the scene's pose.
    pub displacement: [f64; 6],
}

/// Static deflection at `omega` (rad/s).
pub fn static_deflection(model: &mut Model, omega: f64) -> Result<StaticResult, AnalysisError> {
    let y = static_equilibrium(model, omega, true)?;
    let _ = free_dofs(model)?;
    let bodies = model
        .rigid_poses(&y)
        .into_iter()
        .zip(&model.structure.rigid)
        .map(|((name, p, q), b)| {
            let u = p - b.position;
            let phi = (q * b.orientation.inverse()).scaled_axis();
            BodyDisplacement { name, displacement: [u.x, u.y, u.z, phi.x, phi.y, phi.z] }
        })
        .collect();
    let (nodes, x) = node_table(model);
    let mut displacement = Vec::new();
    for (fi, f) in model.structure.flex.iter().enumerate() {
        let o = model.structure.layout.flex_offset[fi];
        for n in 0..f.nodes.len() {
            let b = o + n * 5;
            displacement.push([y[b], y[b + 1], y[b + 2], y[b + 3], y[b + 4]]);
        }
    }
    let bearings = node_reactions(model, &y);
    Ok(StaticResult {
        speed_rpm: omega * 30.0 / std::f64::consts::PI,
        nodes,
        x,
        displacement,
        bodies,
        bearings,
        state: y,
    })
}

impl StaticResult {
    /// CSV: node, x, and the five displacements (rigid bodies follow, their x empty and θ_x
    /// left out).
    pub fn to_csv(&self) -> String {
        let mut s = String::from("node,x_m,u_x_m,u_y_m,u_z_m,theta_y_rad,theta_z_rad\n");
        for ((n, x), d) in self.nodes.iter().zip(&self.x).zip(&self.displacement) {
            s.push_str(&format!("{n},{x},{},{},{},{},{}\n", d[0], d[1], d[2], d[3], d[4]));
        }
        for b in &self.bodies {
            let d = &b.displacement;
            s.push_str(&format!("{},,{},{},{},{},{}\n", b.name, d[0], d[1], d[2], d[4], d[5]));
        }
        s
    }
}
