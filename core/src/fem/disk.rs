//! Rigid disk on a rotor node (ROSS `DiskElement`, physics-notes §6): M_D = diag(m, m, m, I_d,
//! I_d) on (u_x, u_y, u_z, θ_y, θ_z) and G_D[θ_y, θ_z] = +I_p, G_D[θ_z, θ_y] = −I_p. An
//! annular disk of width h and radii R_o, r_i has m = ρπ(R_o² − r_i²)h, I_p = m(R_o² + r_i²)/2,
//! I_d = m(3(R_o² + r_i²) + h²)/12. Give the annulus outside the shaft so the shaft segment
//! under the disk is not counted twice.

use super::material::MaterialSpec;
use crate::units::{Inertia, Length, Mass};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Mass properties of a rigid disk.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disk {
    /// mass (kg)
    pub mass: f64,
    /// diametral moment of inertia (kg m²)
    pub diametral: f64,
    /// polar moment of inertia (kg m²)
    pub polar: f64,
}

impl Disk {
    /// An annular disk.
    pub fn annular(density: f64, outer_diameter: f64, inner_diameter: f64, width: f64) -> Self {
        let (ro, ri) = (outer_diameter / 2.0, inner_diameter / 2.0);
        let mass = density * PI * (ro * ro - ri * ri) * width;
        Disk {
            mass,
            polar: mass * (ro * ro + ri * ri) / 2.0,
            diametral: mass * (3.0 * (ro * ro + ri * ri) + width * width) / 12.0,
        }
    }
}

/// Where a disk or support sits on a shaft: a node index or an axial position.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Placement {
    /// Node index (0-based).
    #[serde(default)]
    pub node: Option<usize>,
    /// Axial position x (the frame of the node positions, so the shaft's `start` included);
    /// the nearest node is used and must lie within 1 µm.
    #[serde(default)]
    pub at: Option<Length>,
}

/// A disk as a scene writes it: geometry and material, or mass properties.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiskSpec {
    /// Optional name (for messages).
    #[serde(default)]
    pub name: Option<String>,
    /// Node index.
    #[serde(default)]
    pub node: Option<usize>,
    /// Or axial position.
    #[serde(default)]
    pub at: Option<Length>,
    /// Outer diameter (geometry form).
    #[serde(default)]
    pub outer_diameter: Option<Length>,
    /// Inner diameter (geometry form), usually the shaft diameter.
    #[serde(default)]
    pub inner_diameter: Option<Length>,
    /// Axial width (geometry form).
    #[serde(default)]
    pub width: Option<Length>,
    /// Material (geometry form; default the shaft's).
    #[serde(default)]
    pub material: Option<MaterialSpec>,
    /// Mass (mass-properties form).
    #[serde(default)]
    pub mass: Option<Mass>,
    /// Polar inertia (mass-properties form).
    #[serde(default)]
    pub polar_inertia: Option<Inertia>,
    /// Diametral inertia (mass-properties form).
    #[serde(default)]
    pub diametral_inertia: Option<Inertia>,
}

impl DiskSpec {
    /// Placement of the disk.
    pub fn placement(&self) -> Placement {
        Placement { node: self.node, at: self.at }
    }
    /// Mass properties; `density` is the shaft material's, used when the disk names none.
    pub fn properties(&self, shaft_density: f64) -> Result<Disk, (String, String)> {
        let geometry = [self.outer_diameter.is_some(), self.width.is_some()];
        let props = [self.mass.is_some(), self.polar_inertia.is_some(), self.diametral_inertia.is_some()];
        match (geometry, props) {
            ([true, true], [false, false, false]) => {
                let od = self.outer_diameter.unwrap().value();
                let id = self.inner_diameter.map_or(0.0, |d| d.value());
                let w = self.width.unwrap().value();
                if !(od > 0.0 && w > 0.0 && id >= 0.0 && id < od) {
                    return Err(("outer_diameter".into(), "need outer_diameter > inner_diameter ≥ 0 and width > 0".into()));
                }
                let rho = match &self.material {
                    Some(m) => m.resolve().map_err(|e| ("material".to_string(), e))?.density.value(),
                    None => shaft_density,
                };
                Ok(Disk::annular(rho, od, id, w))
            }
            ([false, false], [true, true, true]) if self.inner_diameter.is_none() && self.material.is_none() => {
                let d = Disk {
                    mass: self.mass.unwrap().value(),
                    polar: self.polar_inertia.unwrap().value(),
                    diametral: self.diametral_inertia.unwrap().value(),
                };
                if !(d.mass >= 0.0 && d.polar >= 0.0 && d.diametral >= 0.0) {
                    return Err(("mass".into(), "mass and inertias must not be negative".into()));
                }
                Ok(d)
            }
            _ => Err((
                String::new(),
                "give a disk either by geometry (outer_diameter, width, optional inner_diameter and material) or by mass properties (mass, polar_inertia, diametral_inertia), not a mix".into(),
            )),
        }
    }
}
