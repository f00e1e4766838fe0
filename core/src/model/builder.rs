//! `ModelBuilder`: components add bodies, attachments and elements; `finish` binds element
//! names to indices, merges attached inertias, factors flexible-body mass matrices and lays
//! out the state.

use super::compiled::{ElementFilter, Model, Workspace};
use crate::body::{FlexibleBody, RigidBody, SpinningInertia};
use crate::build_error::BuildError;
use crate::element::{ForceElement, Loads, Resolver};
use crate::joint::{AttachedBody, SpeedProfile, SpeedRef, Spin};
use crate::kinematics::Kinematics;
use crate::math::{DVector, Quat, Vec3};
use crate::structure::{BodyRef, Structure};

/// What a model is built for. Components whose fast internal dynamics a linearised analysis
/// cannot take (a dynamic ball bearing's free balls and cage) build a quasi-static equivalent
/// for `Analysis` (for the bearing: the Jones–Harris reaction of its ring, whose derivative is
/// the bearing's stiffness at its operating point).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BuildPurpose {
    /// Time integration (default): every body as the scene describes it.
    #[default]
    Simulation,
    /// Static and linearised analyses: quasi-static equivalents where components have them.
    Analysis,
}

/// Builds a [`Model`].
#[derive(Default)]
pub struct ModelBuilder {
    purpose: BuildPurpose,
    /// Displacements q of flexible bodies (by name) known before the build, e.g. a static
    /// equilibrium: `finish` starts the bodies there, and components may read them
    /// (a bearing places its balls for its ring's displacement).
    flex_hints: Vec<(String, Vec<f64>)>,
    /// Poses (position, orientation) of rigid bodies (by name) known before the build: `finish`
    /// starts the bodies there (after binding, so elements keep the scene's configuration as
    /// their reference), and components may read them (a bearing whose outer ring is a sleeve).
    rigid_hints: Vec<(String, Vec3, Quat)>,
    structure: Structure,
    elements: Vec<(Box<dyn ForceElement>, String)>,
    origin: String,
    names: Vec<(String, String)>,
    flex_origins: Vec<String>,
    declarations: Vec<super::Declarations>,
}

impl ModelBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty builder for `purpose`.
    pub fn for_purpose(purpose: BuildPurpose) -> Self {
        ModelBuilder { purpose, ..Self::default() }
    }

    /// What the model is built for.
    pub fn purpose(&self) -> BuildPurpose {
        self.purpose
    }

    /// Start flexible body `name` at displacements `q` (all its DOFs, in order); components can
    /// read it with [`ModelBuilder::flex_hint`].
    pub fn hint_flex(&mut self, name: &str, q: Vec<f64>) {
        self.flex_hints.push((name.to_string(), q));
    }

    /// Start rigid body `name` at `position` and `orientation`; components can read it with
    /// [`ModelBuilder::rigid_hint`].
    pub fn hint_rigid(&mut self, name: &str, position: Vec3, orientation: Quat) {
        self.rigid_hints.push((name.to_string(), position, orientation));
    }

    /// The pose hint of rigid body `body` (an index of a body already added), if any.
    pub fn rigid_hint(&self, body: usize) -> Option<(Vec3, Quat)> {
        let name = &self.structure.rigid.get(body)?.name;
        self.rigid_hints.iter().find(|(n, _, _)| n == name).map(|(_, p, q)| (*p, *q))
    }

    /// The displacement hint of flexible body `flex` (an index of a body already added), if any.
    pub fn flex_hint(&self, flex: usize) -> Option<&[f64]> {
        let name = &self.structure.flex.get(flex)?.name;
        self.flex_hints.iter().find(|(n, _)| n == name).map(|(_, q)| q.as_slice())
    }

    /// Set the scene path that errors and elements added from now on are attributed to.
    pub fn set_origin(&mut self, origin: impl Into<String>) {
        self.origin = origin.into();
    }

    fn claim_name(&mut self, name: &str, key: &str) -> Result<(), BuildError> {
        if name.is_empty() || name == "ground" || name.contains(char::is_whitespace) || name.contains('.') {
            return Err(BuildError::at(
                key,
                format!(
                    "`{name}` is not a valid name: use a non-empty word without spaces or dots, other than `ground`"
                ),
            ));
        }
        if let Some((_, first)) = self.names.iter().find(|(n, _)| n == name) {
            return Err(BuildError::at(
                key,
                format!("name `{name}` is already used by `{first}`: names must be unique"),
            ));
        }
        self.names.push((name.to_string(), self.origin.clone()));
        Ok(())
    }

    /// The structure built so far.
    pub fn structure(&self) -> &Structure {
        &self.structure
    }

    /// Add a free rigid body.
    pub fn add_rigid(&mut self, body: RigidBody) -> Result<BodyRef, BuildError> {
        self.claim_name(&body.name, "name")?;
        self.structure.rigid.push(body);
        Ok(BodyRef::Rigid(self.structure.rigid.len() - 1))
    }

    /// Add a flexible body.
    pub fn add_flexible(&mut self, body: FlexibleBody) -> Result<usize, BuildError> {
        self.claim_name(&body.name, "name")?;
        self.flex_origins.push(self.origin.clone());
        self.structure.flex.push(body);
        Ok(self.structure.flex.len() - 1)
    }

    /// Set the initial displacement `u` = (u_x, u_y, u_z, θ_y, θ_z) of a flexible-body node
    /// (e.g. a bearing component placing its inner ring at the quasi-static solution). Fixed
    /// DOFs keep 0.
    pub fn set_node_displacement(&mut self, flex: usize, node: usize, u: &[f64; 5]) {
        let f = &mut self.structure.flex[flex];
        for (k, &v) in u.iter().enumerate() {
            let i = node * crate::body::NODE_DOFS + k;
            if !f.fixed[i] {
                f.q0[i] = v;
            }
        }
    }

    /// Register a speed profile.
    pub fn add_speed(&mut self, p: SpeedProfile) -> SpeedRef {
        self.structure.speeds.push(p);
        self.structure.speeds.len() - 1
    }

    /// Attach a rigid body to a flexible-body node (`host` must be a node), spinning about x
    /// at `speed` (None: the host body's speed). Returns its reference.
    pub fn add_attached(
        &mut self,
        name: &str,
        host: BodyRef,
        mass: f64,
        polar_inertia: f64,
        diametral_inertia: f64,
        speed: Option<SpeedRef>,
    ) -> Result<BodyRef, BuildError> {
        let BodyRef::Node { flex, node } = host else {
            return Err(BuildError::at(
                "host",
                "an attached body must sit on a flexible-body node, written `body.node`",
            ));
        };
        if !(mass >= 0.0 && polar_inertia >= 0.0 && diametral_inertia >= 0.0) {
            return Err(BuildError::at("", "mass and inertias of an attached body must not be negative"));
        }
        let speed = match speed.or(self.structure.flex[flex].speed) {
            Some(s) => s,
            None => {
                return Err(BuildError::at(
                    "speed",
                    format!(
                        "attached body `{name}` needs a `speed`, or its host body `{}` a `speed`",
                        self.structure.flex[flex].name
                    ),
                ));
            }
        };
        self.claim_name(name, "name")?;
        self.structure.attached.push(AttachedBody {
            name: name.to_string(),
            flex,
            node,
            mass,
            polar_inertia,
            diametral_inertia,
            speed,
        });
        Ok(BodyRef::Attached(self.structure.attached.len() - 1))
    }

    /// Add a force element; it binds its names when the model is finished.
    pub fn add_element(&mut self, element: Box<dyn ForceElement>) {
        self.elements.push((element, self.origin.clone()));
    }

    /// Declare a component's signal groups and report sections (see [`super::Declarations`]);
    /// the model keeps them in the order declared.
    pub fn declare(&mut self, declarations: super::Declarations) {
        self.declarations.push(declarations);
    }

    /// Build a component, attributing errors to `origin`.
    pub fn add_component(
        &mut self,
        component: &dyn super::Component,
        origin: &str,
    ) -> Result<(), BuildError> {
        self.set_origin(origin);
        component.build(self).map_err(|e| e.within(origin))
    }

    /// Bind elements, merge attachments, factor mass matrices, lay out the state.
    pub fn finish(mut self) -> Result<Model, BuildError> {
        let s = &mut self.structure;
        // Merge attached bodies into their host nodes.
        for a in s.attached.clone() {
            let f = &mut s.flex[a.flex];
            f.add_attached_inertia(a.node, a.mass, a.diametral_inertia);
            if a.polar_inertia > 0.0 {
                f.spinning.push(SpinningInertia { node: a.node, polar: a.polar_inertia, speed: a.speed });
            }
        }
        for (f, origin) in s.flex.iter_mut().zip(&self.flex_origins) {
            let name = f.name.clone();
            f.factor()
                .map_err(|m| BuildError::at("mass", format!("flexible body `{name}`: {m}")).within(origin))?;
        }
        s.build_layout();
        let mut elements = Vec::with_capacity(self.elements.len());
        let mut element_names = Vec::with_capacity(self.elements.len());
        let mut seen: Vec<(String, String)> = Vec::new();
        for (i, (mut e, origin)) in self.elements.into_iter().enumerate() {
            let mut r = Resolver::new(s);
            e.bind(&mut r).map_err(|err| err.within(&origin))?;
            let name = match e.name() {
                Some(n) if !n.is_empty() => n.to_string(),
                _ => format!("{}#{i}", e.typetag_name()),
            };
            if let Some((_, first)) = seen.iter().find(|(n, _)| *n == name) {
                return Err(BuildError::at(
                    "name",
                    format!("element name `{name}` is already used by `{first}`"),
                )
                .within(&origin));
            }
            seen.push((name.clone(), origin.clone()));
            element_names.push(name);
            elements.push(e);
        }
        // Hints last: the elements bound above took the scene's configuration as their reference
        // (a spring is unstretched where the scene puts its ends, not where the hint starts them).
        for (name, q) in &self.flex_hints {
            if let Some(f) = s.flex.iter_mut().find(|f| &f.name == name)
                && q.len() == f.dofs()
            {
                for (i, &v) in q.iter().enumerate() {
                    if !f.fixed[i] {
                        f.q0[i] = v;
                    }
                }
            }
        }
        for (name, p, q) in &self.rigid_hints {
            if let Some(b) = s.rigid.iter_mut().find(|b| &b.name == name) {
                b.position = *p;
                b.orientation = *q;
            }
        }
        let element_signals = elements.iter().map(|e| e.signals()).collect();
        let s = self.structure;
        let ws = Workspace {
            rigid_kin: vec![Kinematics::GROUND; s.rigid.len()],
            attached_kin: vec![Kinematics::GROUND; s.attached.len()],
            spins: vec![Spin::default(); s.speeds.len()],
            loads: Loads::for_structure(&s),
            flex_rhs: s.flex.iter().map(|f| DVector::zeros(f.dofs())).collect(),
        };
        Ok(Model {
            structure: s,
            elements,
            element_names,
            element_signals,
            ws,
            evaluations: 0,
            elements_on: ElementFilter::All,
            declarations: self.declarations,
        })
    }
}
