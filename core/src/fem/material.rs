//! Elastic materials: by name (`"steel"`) or by values.

use crate::units::{Density, Pressure};
use serde::{Deserialize, Serialize};

/// An isotropic elastic material.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Young's modulus E.
    pub youngs_modulus: Pressure,
    /// Poisson's ratio ν.
    pub poisson_ratio: f64,
    /// Density ρ.
    pub density: Density,
}

/// Named materials (physics-notes §8).
pub const NAMED: [(&str, f64, f64, f64, &str); 3] = [
    ("steel", 208e9, 0.3, 7800.0, "the paper's Table 2 steel"),
    ("rig_steel", 211e9, 0.3, 7950.0, "the paper's Table 1 rig rotor (ν assumed 0.3)"),
    ("aisi_52100", 201.3e9, 0.277, 7827.0, "bearing steel at 295 K"),
];

impl Material {
    /// A material from SI values.
    pub fn new(e: f64, nu: f64, rho: f64) -> Self {
        Material { youngs_modulus: Pressure::si(e), poisson_ratio: nu, density: Density::si(rho) }
    }
    /// A named material.
    pub fn named(name: &str) -> Option<Self> {
        NAMED.iter().find(|m| m.0 == name).map(|m| Material::new(m.1, m.2, m.3))
    }
    /// Shear modulus G = E / (2 (1 + ν)).
    pub fn shear_modulus(&self) -> f64 {
        self.youngs_modulus.value() / (2.0 * (1.0 + self.poisson_ratio))
    }
    /// Check the values are physical.
    pub fn check(&self) -> Result<(), String> {
        if !(self.youngs_modulus.value() > 0.0 && self.density.value() > 0.0) {
            return Err("Young's modulus and density must be positive".into());
        }
        if !(self.poisson_ratio > -1.0 && self.poisson_ratio < 0.5) {
            return Err(format!("Poisson's ratio {} is outside (-1, 0.5)", self.poisson_ratio));
        }
        Ok(())
    }
}

/// A material as a scene writes it: a name (`"steel"`) or a table of values.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum MaterialSpec {
    /// One of `NAMED`.
    Named(String),
    /// Values.
    Values(Material),
}

impl MaterialSpec {
    /// Resolve to a material.
    pub fn resolve(&self) -> Result<Material, String> {
        let m = match self {
            MaterialSpec::Named(n) => Material::named(n).ok_or_else(|| {
                let names: Vec<_> = NAMED.iter().map(|m| format!("`{}`", m.0)).collect();
                format!(
                    "unknown material `{n}`: named materials are {}, or give {{ youngs_modulus = \"208 GPa\", poisson_ratio = 0.3, density = \"7800 kg/m^3\" }}",
                    names.join(", ")
                )
            })?,
            MaterialSpec::Values(m) => *m,
        };
        m.check()?;
        Ok(m)
    }
}

impl<'de> Deserialize<'de> for MaterialSpec {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = MaterialSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(
                    "a material name such as \"steel\", or { youngs_modulus, poisson_ratio, density }",
                )
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<MaterialSpec, E> {
                Ok(MaterialSpec::Named(v.to_string()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<MaterialSpec, A::Error> {
                Material::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    .map(MaterialSpec::Values)
            }
        }
        d.deserialize_any(V)
    }
}
