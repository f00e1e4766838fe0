//! Steady unbalance response against speed, in the frequency domain. At each speed Ω the model
//! is linearised (M q̈ + C_eff q̇ + K_eff q = F̂ e^{iΩt}, `linear`), the excitations (unbalances)
//! give the complex amplitude F̂ at 1×, and the steady response X solves
//! (K_eff − Ω² M + iΩ C_eff) X = F̂.
//! Amplitude |X| and phase arg X (the response is Re(X e^{iΩt}), phase relative to the
//! unbalance's spin angle φ = Ωt).

use super::linear::{AnalysisError, harmonic_excitation, linearize};
use crate::math::DMatrix;
use crate::model::Model;
use nalgebra::Complex;
use std::f64::consts::PI;

/// Response of one node over speed.
#[derive(Clone, Debug)]
pub struct UnbalanceResponse {
    /// The node (`rotor.n6`).
    pub node: String,
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Complex amplitude of u_y (m).
    pub y: Vec<Complex<f64>>,
    /// Complex amplitude of u_z (m).
    pub z: Vec<Complex<f64>>,
}

/// Unbalance response of `node` (a node index into the model's node table) at each speed.
pub fn unbalance_response(
    model: &mut Model,
    node: usize,
    speeds_rpm: &[f64],
) -> Result<UnbalanceResponse, AnalysisError> {
    let (names, _) = super::modal::node_table(model);
    let node_name = names.get(node).cloned().ok_or_else(|| {
        AnalysisError::Unsupported(format!(
            "node {node} does not exist: the model has nodes 0 to {}",
            names.len().saturating_sub(1)
        ))
    })?;
    if !model.elements.iter().any(|e| e.is_excitation()) {
        return Err(AnalysisError::Unsupported(
            "the scene has no unbalance (or other excitation element): add an `unbalance` element".into(),
        ));
    }
    // (flexible body, node within it) of the node-table index
    let mut node_in_flex = node;
    let mut flex = 0;
    for (fi, f) in model.structure.flex.iter().enumerate() {
        if node_in_flex < f.nodes.len() {
            flex = fi;
            break;
        }
        node_in_flex -= f.nodes.len();
    }
    let (mut ys, mut zs) = (Vec::new(), Vec::new());
    for &rpm in speeds_rpm {
        let w = rpm * PI / 30.0;
        let lin = linearize(model, w)?;
        let a = harmonic_excitation(model, &lin);
        let n = lin.dofs.len();
        let h = DMatrix::from_fn(n, n, |i, j| {
            Complex::new(lin.stiffness[(i, j)] - w * w * lin.mass[(i, j)], w * lin.damping[(i, j)])
        });
        let x = h.lu().solve(&a).ok_or_else(|| {
            AnalysisError::Singular(format!(
                "the dynamic stiffness is singular at {rpm} rpm (undamped resonance?)"
            ))
        })?;
        let find = |c: usize| {
            lin.dofs
                .iter()
                .position(|d| d.node() == Some((flex, node_in_flex, c)))
                .map_or(Complex::new(0.0, 0.0), |k| x[k])
        };
        ys.push(find(1));
        zs.push(find(2));
    }
    Ok(UnbalanceResponse { node: node_name, speeds_rpm: speeds_rpm.to_vec(), y: ys, z: zs })
}

impl UnbalanceResponse {
    /// `response.csv`: speed, amplitude and phase per lateral direction.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("speed_rpm,amplitude_y_m,phase_y_deg,amplitude_z_m,phase_z_deg\n");
        for ((rpm, y), z) in self.speeds_rpm.iter().zip(&self.y).zip(&self.z) {
            s.push_str(&format!(
                "{rpm},{},{},{},{}\n",
                y.norm(),
                y.arg().to_degrees(),
                z.norm(),
                z.arg().to_degrees()
            ));
        }
        s
    }
}
