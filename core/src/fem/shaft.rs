//! The `shaft` scene component: an elastic rotor of Timoshenko elements (solid, hollow or
//! stepped segments), rigid disks, supports and damping, assembled into one flexible body whose
//! nodes are named `n0`, `n1`, ... from the shaft's start along +x.
//!
//! Damping (the paper gives none; each choice is the scene's): Rayleigh C = α M + β K, and/or
//! modal damping ratios ζ_i applied to the undamped modes of the shaft on its own supports at
//! zero speed, C = M Φ diag(2 ζ_i ω_i) Φᵀ M (mass-normalised Φ; the last ratio is used for every
//! higher mode; rigid-body modes get none).

use super::beam::{BeamElement, ShearModel};
use super::disk::{Disk, DiskSpec, Placement};
use super::mass_properties::MassProperties;
use super::material::MaterialSpec;
use crate::body::flexible::NODE_DOF_NAMES;
use crate::body::{FlexNode, FlexibleBody, NODE_DOFS};
use crate::element::{Coefficients, LinearBearing, TableRow};
use crate::joint::SpeedProfile;
use crate::math::{DMatrix, Vec3};
use crate::model::{BuildError, Component, ModelBuilder};
use crate::units::{AngularDamping, AngularStiffness, Damping, Force, Frequency, Length, Stiffness, Time};
use serde::{Deserialize, Serialize};

/// Most elements a shaft may have. Its matrices are dense (n = 5 (elements + 1) DOFs, a dozen
/// n × n matrices between the body and the analyses): 500 elements are 2505 DOFs, 50 MB a
/// matrix; 4000 would be 16 GB and more, which a scene typo must not be able to ask for.
pub const MAX_SHAFT_ELEMENTS: usize = 500;

/// A uniform stretch of shaft.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Length of the segment.
    pub length: Length,
    /// Outer diameter.
    pub outer_diameter: Length,
    /// Inner diameter (hollow shaft), default 0.
    #[serde(default)]
    pub inner_diameter: Option<Length>,
    /// Number of elements the segment is divided into.
    pub elements: usize,
    /// Material, default the shaft's.
    #[serde(default)]
    pub material: Option<MaterialSpec>,
}

/// A support of a shaft node: pinned DOFs and/or a linear bearing to ground.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSpec {
    /// Optional name (its bearing element's name; default `<shaft>_support<i>`).
    #[serde(default)]
    pub name: Option<String>,
    /// Node index.
    #[serde(default)]
    pub node: Option<usize>,
    /// Or axial position.
    #[serde(default)]
    pub at: Option<Length>,
    /// DOFs held at zero: any of "u_x", "u_y", "u_z", "theta_y", "theta_z".
    #[serde(default)]
    pub fixed: Vec<String>,
    /// Stiffness of a linear bearing.
    #[serde(default)]
    pub stiffness: Option<Coefficients<Stiffness, AngularStiffness>>,
    /// Damping of a linear bearing.
    #[serde(default)]
    pub damping: Option<Coefficients<Damping, AngularDamping>>,
    /// Speed-dependent coefficients instead.
    #[serde(default)]
    pub table: Vec<TableRow>,
}

/// Rotor damping.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorDamping {
    /// Rayleigh α (C += α M), in 1/s.
    #[serde(default)]
    pub mass_proportional: Option<Frequency>,
    /// Rayleigh β (C += β K), in s.
    #[serde(default)]
    pub stiffness_proportional: Option<Time>,
    /// Modal damping ratios of the first modes, counted by distinct frequency (the two planes
    /// of a bending mode are one entry; rigid-body modes none); the last ratio applies to all
    /// higher modes.
    #[serde(default)]
    pub modal: Vec<f64>,
}

/// An elastic rotor.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftComponent {
    /// Unique name; nodes are `<name>.n0`, `<name>.n1`, ...
    pub name: String,
    /// Material of every segment that names none.
    pub material: MaterialSpec,
    /// Shear coefficient: "cowper" (default), "hutchinson", or "none" (Euler–Bernoulli).
    #[serde(default)]
    pub shear: ShearModel,
    /// Axial position of node 0 (default 0).
    #[serde(default)]
    pub start: Option<Length>,
    /// Segments from the start along +x.
    pub segments: Vec<Segment>,
    /// Rigid disks.
    #[serde(default)]
    pub disks: Vec<DiskSpec>,
    /// Supports.
    #[serde(default)]
    pub supports: Vec<SupportSpec>,
    /// Spin speed (constant or ramp).
    #[serde(default)]
    pub speed: Option<SpeedProfile>,
    /// Constant axial force P in every element (tension positive), for the geometric stiffness.
    #[serde(default)]
    pub axial_force: Option<Force>,
    /// Damping.
    #[serde(default)]
    pub damping: Option<RotorDamping>,
}

/// The assembled matrices and nodes of a shaft (before supports and damping).
#[derive(Clone, Debug)]
pub struct AssembledShaft {
    /// Node positions along x.
    pub x: Vec<f64>,
    /// Mass.
    pub mass: DMatrix<f64>,
    /// Stiffness (bending, axial, geometric).
    pub stiffness: DMatrix<f64>,
    /// The geometric (axial-force) part of `stiffness`.
    pub geometric: DMatrix<f64>,
    /// Gyroscopic per unit speed.
    pub gyroscopic: DMatrix<f64>,
}

/// A disk where it sits on its shaft.
#[derive(Clone, Debug)]
pub struct PlacedDisk {
    /// Its name in the scene, if any.
    pub name: Option<String>,
    /// Node index.
    pub node: usize,
    /// Axial position of the node (m).
    pub x: f64,
    /// Mass and inertias.
    pub disk: Disk,
}

/// A shaft's mass properties: the shaft alone, with its disks, and the disks.
#[derive(Clone, Debug)]
pub struct ShaftMassSummary {
    /// The shaft's elements only.
    pub shaft: MassProperties,
    /// Shaft and disks.
    pub rotor: MassProperties,
    /// The disks, in the order written.
    pub disks: Vec<PlacedDisk>,
}

impl ShaftComponent {
    fn node_of(&self, p: Placement, x: &[f64], key: &str) -> Result<usize, BuildError> {
        match (p.node, p.at) {
            (Some(n), None) if n < x.len() => Ok(n),
            (Some(n), None) => Err(BuildError::at(
                &format!("{key}.node"),
                format!("node {n} does not exist: the shaft has nodes 0 to {}", x.len() - 1),
            )),
            (None, Some(at)) => {
                let (i, d) = x
                    .iter()
                    .enumerate()
                    .map(|(i, xi)| (i, (xi - at.value()).abs()))
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
                if d > 1e-6 {
                    let near: Vec<String> =
                        x.iter().enumerate().map(|(i, v)| format!("n{i} at {:.4} mm", v * 1e3)).collect();
                    return Err(BuildError::at(
                        &format!("{key}.at"),
                        format!(
                            "no node within 1 µm of {:.4} mm (nearest n{i}, {:.4} mm away); nodes: {}",
                            at.value() * 1e3,
                            d * 1e3,
                            near.join(", ")
                        ),
                    ));
                }
                Ok(i)
            }
            _ => Err(BuildError::at(key, "give exactly one of `node` (index) or `at` (axial position)")),
        }
    }

    /// Assemble shaft elements and disks (supports and damping not included).
    ///
    /// # Errors
    /// No segment, a bad segment, more than [`MAX_SHAFT_ELEMENTS`] elements in all.
    pub fn assemble(&self) -> Result<AssembledShaft, BuildError> {
        if self.segments.is_empty() {
            return Err(BuildError::at("segments", "a shaft needs at least one segment"));
        }
        let base = self.material.resolve().map_err(|m| BuildError::at("material", m))?;
        let x0 = self.start.map_or(0.0, |s| s.value());
        let mut x = vec![x0];
        let mut elements = Vec::new();
        let mut total = 0usize;
        for (i, s) in self.segments.iter().enumerate() {
            total = total.saturating_add(s.elements);
            if total > MAX_SHAFT_ELEMENTS {
                let dofs = total.saturating_add(1).saturating_mul(NODE_DOFS);
                return Err(BuildError::at(
                    &format!("segments[{i}].elements"),
                    format!(
                        "the shaft would have {total} elements or more ({dofs} DOFs, dense matrices of {} each); \
                         at most {MAX_SHAFT_ELEMENTS} elements are supported: rotors converge with far fewer \
                         (tens), so use fewer, longer elements",
                        crate::record::run_dir::human_bytes((dofs as f64).powi(2) * 8.0)
                    ),
                ));
            }
        }
        for (i, s) in self.segments.iter().enumerate() {
            let key = format!("segments[{i}]");
            let (l, od) = (s.length.value(), s.outer_diameter.value());
            let id = s.inner_diameter.map_or(0.0, |d| d.value());
            if !(l > 0.0 && od > 0.0 && id >= 0.0 && id < od) {
                return Err(BuildError::at(&key, "need length > 0 and outer_diameter > inner_diameter ≥ 0"));
            }
            if s.elements == 0 {
                return Err(BuildError::at(
                    &format!("{key}.elements"),
                    "a segment needs at least one element",
                ));
            }
            let mat = match &s.material {
                Some(m) => m.resolve().map_err(|e| BuildError::at(&format!("{key}.material"), e))?,
                None => base,
            };
            let le = l / s.elements as f64;
            for _ in 0..s.elements {
                elements.push(BeamElement::new(le, od, id, &mat, self.shear));
                x.push(x.last().unwrap() + le);
            }
        }
        let n = x.len() * NODE_DOFS;
        let mut mass = DMatrix::zeros(n, n);
        let mut stiffness = DMatrix::zeros(n, n);
        let mut geometric = DMatrix::zeros(n, n);
        let mut gyroscopic = DMatrix::zeros(n, n);
        let p = self.axial_force.map_or(0.0, |f| f.value());
        for (e, el) in elements.iter().enumerate() {
            let o = e * NODE_DOFS;
            let view = |m: &mut DMatrix<f64>, a: &DMatrix<f64>, s: f64| {
                let mut blk = m.view_mut((o, o), (10, 10));
                blk += a * s;
            };
            view(&mut mass, &el.mass, 1.0);
            view(&mut stiffness, &el.stiffness, 1.0);
            view(&mut stiffness, &el.axial_force_stiffness, p);
            view(&mut geometric, &el.axial_force_stiffness, p);
            view(&mut gyroscopic, &el.gyroscopic, 1.0);
        }
        for (i, d) in self.disks.iter().enumerate() {
            let key = format!("disks[{i}]");
            let node = self.node_of(d.placement(), &x, &key)?;
            let props = d.properties(base.density.value()).map_err(|(k, m)| {
                BuildError::at(&if k.is_empty() { key.clone() } else { format!("{key}.{k}") }, m)
            })?;
            let b = node * NODE_DOFS;
            for k in 0..3 {
                mass[(b + k, b + k)] += props.mass;
            }
            mass[(b + 3, b + 3)] += props.diametral;
            mass[(b + 4, b + 4)] += props.diametral;
            gyroscopic[(b + 3, b + 4)] += props.polar;
            gyroscopic[(b + 4, b + 3)] -= props.polar;
        }
        Ok(AssembledShaft { x, mass, stiffness, geometric, gyroscopic })
    }

    /// The mass properties of the shaft alone and with its disks, and each disk on its node
    /// (what `raceway info` reports).
    pub fn mass_summary(&self) -> Result<ShaftMassSummary, BuildError> {
        let with = self.assemble()?;
        let bare = ShaftComponent { disks: Vec::new(), ..self.clone() }.assemble()?;
        let density = self.material.resolve().map_err(|m| BuildError::at("material", m))?.density.value();
        let mut disks = Vec::new();
        for (i, d) in self.disks.iter().enumerate() {
            let key = format!("disks[{i}]");
            let node = self.node_of(d.placement(), &with.x, &key)?;
            let disk = d.properties(density).map_err(|(k, m)| BuildError::at(&format!("{key}.{k}"), m))?;
            disks.push(PlacedDisk { name: d.name.clone(), node, x: with.x[node], disk });
        }
        Ok(ShaftMassSummary {
            shaft: MassProperties::of_matrices(&bare.mass, &bare.gyroscopic, &bare.x),
            rotor: MassProperties::of_matrices(&with.mass, &with.gyroscopic, &with.x),
            disks,
        })
    }

    fn support_name(&self, i: usize, s: &SupportSpec) -> String {
        s.name.clone().unwrap_or_else(|| format!("{}_support{i}", self.name))
    }
}

/// Modal damping matrix C = M Φ diag(2 ζ_i ω_i) Φᵀ M on the free DOFs, from K and M.
fn modal_damping(
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
    free: &[usize],
    ratios: &[f64],
) -> Result<DMatrix<f64>, String> {
    let n = m.nrows();
    let nf = free.len();
    let mf = DMatrix::from_fn(nf, nf, |i, j| m[(free[i], free[j])]);
    let kf = DMatrix::from_fn(nf, nf, |i, j| 0.5 * (k[(free[i], free[j])] + k[(free[j], free[i])]));
    let chol = mf.clone().cholesky().ok_or("mass matrix is not positive definite")?;
    let l = chol.l();
    let linv = l.clone().try_inverse().ok_or("mass matrix is singular")?;
    let a = &linv * &kf * linv.transpose();
    let a = 0.5 * (&a + a.transpose());
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..nf).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let phi = linv.transpose() * &eig.eigenvectors; // mass-normalised modes
    let scale = eig.eigenvalues.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    // Rigid-body modes (ω² ≈ 0) get no damping and take no entry of the list. Modes whose
    // frequencies agree to 1e-6 (the y and z planes of one bending mode) form one group and
    // share one entry, so the damping stays isotropic whatever basis the eigensolver returns.
    let mut d = DMatrix::zeros(nf, nf);
    let mut rank = 0usize;
    let mut previous: Option<f64> = None;
    for &i in &order {
        let w2 = eig.eigenvalues[i];
        if w2 <= 1e-12 * scale {
            continue;
        }
        let w = w2.sqrt();
        if let Some(p) = previous
            && (w - p).abs() > 1e-6 * w
        {
            rank += 1;
        }
        previous = Some(w);
        let zeta = ratios.get(rank).or(ratios.last()).copied().unwrap_or(0.0);
        d[(i, i)] = 2.0 * zeta * w;
    }
    let mphi = &mf * &phi;
    let cf = &mphi * d * mphi.transpose();
    let mut c = DMatrix::zeros(n, n);
    for i in 0..nf {
        for j in 0..nf {
            c[(free[i], free[j])] = 0.5 * (cf[(i, j)] + cf[(j, i)]);
        }
    }
    Ok(c)
}

#[typetag::serde(name = "shaft")]
impl Component for ShaftComponent {
    fn speed_keys(&self) -> Vec<String> {
        self.speed.iter().map(|_| "speed".to_string()).collect()
    }

    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        let asm = self.assemble()?;
        let n = asm.mass.nrows();
        let nodes: Vec<FlexNode> = asm
            .x
            .iter()
            .enumerate()
            .map(|(i, &x)| FlexNode { name: format!("n{i}"), position: Vec3::new(x, 0.0, 0.0) })
            .collect();
        // supports: fixed DOFs on the body, bearings as elements
        let mut fixed = Vec::new();
        let mut bearings = Vec::new();
        let mut k_supports = DMatrix::zeros(n, n);
        for (i, s) in self.supports.iter().enumerate() {
            let key = format!("supports[{i}]");
            let node = self.node_of(Placement { node: s.node, at: s.at }, &asm.x, &key)?;
            for f in &s.fixed {
                let k = NODE_DOF_NAMES.iter().position(|d| d == f).ok_or_else(|| {
                    BuildError::at(
                        &format!("{key}.fixed"),
                        format!("unknown DOF `{f}`: DOFs are {}", NODE_DOF_NAMES.join(", ")),
                    )
                })?;
                fixed.push(node * NODE_DOFS + k);
            }
            let has_bearing = s.stiffness.is_some() || s.damping.is_some() || !s.table.is_empty();
            if !has_bearing && s.fixed.is_empty() {
                return Err(BuildError::at(
                    &key,
                    "a support needs `fixed` DOFs, or `stiffness`/`damping`/`table`",
                ));
            }
            if has_bearing {
                let mut lb = LinearBearing::constant(
                    Some(self.support_name(i, s)),
                    format!("{}.n{node}", self.name),
                    s.stiffness.unwrap_or_default(),
                    s.damping.unwrap_or_default(),
                );
                lb.table = s.table.clone();
                let (k0, _) = lb.coefficients_at(0.0);
                let bb = node * NODE_DOFS;
                k_supports[(bb, bb)] += k0[0];
                k_supports[(bb + 1, bb + 1)] += k0[1];
                k_supports[(bb + 2, bb + 2)] += k0[2];
                k_supports[(bb + 1, bb + 2)] += k0[3];
                k_supports[(bb + 2, bb + 1)] += k0[4];
                k_supports[(bb + 3, bb + 3)] += k0[5];
                k_supports[(bb + 4, bb + 4)] += k0[5];
                bearings.push(lb);
            }
        }
        let free: Vec<usize> = (0..n).filter(|i| !fixed.contains(i)).collect();
        let mut damping = DMatrix::zeros(n, n);
        if let Some(d) = &self.damping {
            if let Some(a) = d.mass_proportional {
                damping += &asm.mass * a.value();
            }
            if let Some(bk) = d.stiffness_proportional {
                // proportional to the elastic stiffness: an axial force must not change damping
                damping += (&asm.stiffness - &asm.geometric) * bk.value();
            }
            if d.modal.iter().any(|z| !(0.0..1.0).contains(z)) {
                return Err(BuildError::at("damping.modal", "modal damping ratios must lie in [0, 1)"));
            }
            if !d.modal.is_empty() {
                let k_total = &asm.stiffness + &k_supports;
                damping += modal_damping(&asm.mass, &k_total, &free, &d.modal)
                    .map_err(|m| BuildError::at("damping.modal", m))?;
            }
        }
        let mut body = FlexibleBody::new(&self.name, nodes, asm.mass, damping, asm.stiffness, asm.gyroscopic)
            .map_err(|m| BuildError::at("", m))?;
        for f in fixed {
            body.fix(f);
        }
        body.speed = self.speed.map(|p| b.add_speed(p));
        b.add_flexible(body)?;
        for lb in bearings {
            b.add_element(Box::new(lb));
        }
        Ok(())
    }
}
