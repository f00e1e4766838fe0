//! `Resolver`: the name lookups a force element may do while it binds (`ForceElement::bind`),
//! once, after every body exists; the right-hand side then works on indices only.

use crate::build_error::BuildError;
use crate::joint::{SpeedProfile, SpeedRef};
use crate::structure::{BodyRef, Structure};

/// Name lookups available to elements while they bind (`ForceElement::bind`).
pub struct Resolver<'a> {
    structure: &'a mut Structure,
}

impl<'a> Resolver<'a> {
    /// A resolver over the finished structure (the builder makes one per element).
    pub(crate) fn new(structure: &'a mut Structure) -> Self {
        Resolver { structure }
    }
}

impl Resolver<'_> {
    /// Resolve a body name (`ground`, a rigid or attached body, or `flex.node`). The error
    /// names the valid choices.
    pub fn body(&self, key: &str, name: &str) -> Result<BodyRef, BuildError> {
        self.structure.find(name).ok_or_else(|| {
            let names = self.structure.body_names();
            let shown: Vec<_> = names.iter().take(12).map(|n| format!("`{n}`")).collect();
            let more =
                if names.len() > 12 { format!(" and {} more", names.len() - 12) } else { String::new() };
            BuildError::at(key, format!("no body named `{name}`: valid names are {}{more}", shown.join(", ")))
        })
    }
    /// The structure built so far (all bodies exist when elements bind).
    pub fn structure(&self) -> &Structure {
        self.structure
    }
    /// Register a speed profile and return its index.
    pub fn add_speed(&mut self, p: SpeedProfile) -> SpeedRef {
        self.structure.speeds.push(p);
        self.structure.speeds.len() - 1
    }
}
