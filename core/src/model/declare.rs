//! What a component declares to the front end when the model is built: its signal groups
//! (with their meaning and units), the report sections it wants (made of generic section
//! kinds: time traces of a group, statistics, an orbit, a spectrum, a deviation from the mean,
//! a table or a curve of what the component derives from the run)
//! and, as scene input, the keys a sweep sets to a case's speed.
//!
//! A component calls [`super::ModelBuilder::declare`] in its `build`; the built
//! [`super::Model`] holds the declarations in scene order, the run folder keeps them as
//! `model.json`, and the report and the sweep read only them: the front end names no plugin's
//! channel. Speed keys are scene input, not model state, so they come from
//! [`super::Component::speed_keys`] and `ForceElement::speed_keys` instead (the sweep sets
//! them before the scene is read).

use serde::{Deserialize, Serialize};

/// One component's declarations.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Declarations {
    /// The component's name (the prefix of its channels), `left`.
    pub name: String,
    /// Its scene type, `angular_contact_ball_bearing`.
    pub kind: String,
    /// The body whose spin speed drives it (`rotor`), for references given per shaft speed.
    #[serde(default)]
    pub body: Option<String>,
    /// Its signal groups.
    #[serde(default)]
    pub groups: Vec<SignalGroup>,
    /// The report sections it contributes to, in its order.
    #[serde(default)]
    pub sections: Vec<SectionDecl>,
}

/// What the members of a group are one of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Per {
    /// One channel per rolling element (ball, roller), in element order.
    Element,
    /// One channel per contact.
    Contact,
    /// The cage.
    Cage,
    /// A ring.
    Ring,
    /// One channel for the whole component.
    Component,
}

/// A set of channels that mean the same thing for several members (the inner contact angle
/// of every ball) or one channel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SignalGroup {
    /// Identifier within the component, `inner_contact_angle`.
    pub id: String,
    /// What it is, for captions and tables: `inner race contact angle`.
    pub label: String,
    /// Short legend of its traces: `inner`.
    pub legend: String,
    /// What a member is called, for legends: `ball` (`inner, ball 0`, `min…max of 12 balls`).
    pub member: String,
    /// SI unit of every member (`rad`, `m/s`, `N`).
    pub unit: String,
    /// What a member is one of.
    pub per: Per,
    /// Full channel names of the members, in order (`left.inner_race.ball0.contact_angle`, ...).
    pub channels: Vec<String>,
}

/// A report section a component asks for. Sections with the same `id` from several
/// components are drawn as one section with a sub-heading per component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SectionDecl {
    /// Anchor in the page, `balls`.
    pub id: String,
    /// Heading, `Ball contact angles and sliding speeds`.
    pub title: String,
    /// Caption of the component's figure (what it shows); the report adds measured figures.
    #[serde(default)]
    pub caption: String,
    /// The panels, drawn in one figure in this order.
    pub items: Vec<SectionItem>,
}

/// A panel of a section, by kind; groups are named by their `id`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SectionItem {
    /// Time traces of the first member of each group, with the envelope (min … max over the
    /// members) when `envelope` is set and the group has more than one; one panel, one y axis.
    Traces {
        /// Panel title.
        title: String,
        /// The quantity on the y axis, without unit (`contact angle`); angles are drawn in
        /// degrees, other units scaled to suit the values.
        y_label: String,
        /// The groups drawn (same unit).
        groups: Vec<String>,
        /// Draw the envelope over the members.
        #[serde(default)]
        envelope: bool,
        /// Add the mean over the members and time of each group to the caption.
        #[serde(default)]
        mean_in_caption: bool,
    },
    /// The orbit of two one-member groups (y, z), with an optional limit circle.
    Orbit {
        /// Panel title.
        title: String,
        /// Group of the y coordinate.
        y: String,
        /// Group of the z coordinate.
        z: String,
        /// Radius of a clearance circle the orbit is compared against (m), with its name.
        #[serde(default)]
        limit: Option<Limit>,
    },
    /// A one-member group minus its mean against time, its mean and RMS fluctuation in the
    /// caption, and the mean's ratio to a reference given per shaft speed.
    Deviation {
        /// Panel title.
        title: String,
        /// The group.
        group: String,
        /// A reference value per unit of the driving body's speed (rad/s per rad/s).
        #[serde(default)]
        reference: Option<Reference>,
    },
    /// The amplitude spectrum of each member, with the expected lines and a table of peaks;
    /// its own figure.
    Spectrum {
        /// The group.
        group: String,
    },
    /// Mean, min, max and peak to peak of the first member of each group, as a table.
    Stats {
        /// The groups.
        groups: Vec<String>,
    },
    /// The largest finite value of a group over its members and time, in the caption.
    Largest {
        /// The group.
        group: String,
    },
    /// Numbers the component derived from the run ([`super::Component::run_results`]), as a
    /// table: one row per value, each named by a JSON pointer into the component's run results.
    Results {
        /// Table title.
        title: String,
        /// The rows.
        rows: Vec<ResultValue>,
    },
    /// A curve of two equally long arrays of the component's run results: `y` against `x`.
    ResultCurve {
        /// Panel title.
        title: String,
        /// The abscissa (an array of numbers).
        x: ResultValue,
        /// The ordinate (an array of numbers).
        y: ResultValue,
    },
}

/// A value of a component's run results ([`super::Component::run_results`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ResultValue {
    /// JSON pointer into the component's object, `/life/reference_rating_life_mrev`.
    pub pointer: String,
    /// What it is, `reference rating life L10r`.
    pub label: String,
    /// Its unit as written (`Mrev`, `s`, `1`).
    pub unit: String,
}

impl ResultValue {
    /// The value at `pointer`, with its label and unit.
    pub fn new(pointer: &str, label: &str, unit: &str) -> Self {
        ResultValue { pointer: pointer.into(), label: label.into(), unit: unit.into() }
    }
}

/// A clearance circle on an orbit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Limit {
    /// Radius (m).
    pub radius: f64,
    /// What it is, `radial guide clearance`.
    pub label: String,
}

/// A reference value proportional to the driving body's speed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// Reference per unit of the body's speed.
    pub per_shaft_speed: f64,
    /// What it is, `kinematic at α0`.
    pub label: String,
}

impl Declarations {
    /// An empty declaration for the component `name` of type `kind`.
    pub fn new(name: impl Into<String>, kind: impl Into<String>) -> Self {
        Declarations { name: name.into(), kind: kind.into(), ..Self::default() }
    }

    /// Adds a group whose members are `channels`.
    pub fn add_group(&mut self, group: SignalGroup) -> &mut Self {
        self.groups.push(group);
        self
    }

    /// The group with identifier `id`.
    pub fn group(&self, id: &str) -> Option<&SignalGroup> {
        self.groups.iter().find(|g| g.id == id)
    }
}

/// The model's declarations as the run folder keeps them (`model.json`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelDeclarations {
    /// Format version of this file.
    pub version: u32,
    /// Per declaring component, in scene order.
    pub components: Vec<Declarations>,
}

impl SignalGroup {
    /// A group of `channels` with the given identifier, label, legend, unit, kind and member
    /// noun.
    pub fn new(
        id: &str,
        label: &str,
        legend: &str,
        unit: &str,
        per: Per,
        member: &str,
        channels: Vec<String>,
    ) -> Self {
        SignalGroup {
            id: id.into(),
            label: label.into(),
            legend: legend.into(),
            member: member.into(),
            unit: unit.into(),
            per,
            channels,
        }
    }
}

impl ModelDeclarations {
    /// This file format's version.
    pub const VERSION: u32 = 1;
}
