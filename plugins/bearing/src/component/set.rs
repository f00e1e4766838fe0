//! The scene component `ball_bearing_set`: a matched set of 2–4 identical angular-contact ball
//! bearings, one scene item that expands into `angular_contact_ball_bearing`s named
//! `<name>_1` … `<name>_n` (left to right) with the thrust directions of its arrangement and the
//! set's preload shared out.
//!
//! Arrangements (directions left to right, + carries thrust towards +x): `DB` back to back
//! (O: + −), `DF` face to face (X: − +), `DT` tandem (+ +); `TBT` (+ + −) and `TFT` (− − +) a
//! tandem pair against one; `TT` (+ + +); `QBC` (+ + − −), `QFC` (− − + +); `QT` (+ + + +).
//! Back to back puts the pressure centres outside the set (a wide effective span, stiff in
//! tilt), face to face inside it. A set's `thrust_direction` turns a tandem set only: in the
//! others the arrangement fixes every bearing's direction.
//!
//! Preload: the set's `preload` P is what each opposed group carries at rest, shared equally in
//! a tandem group (TBT: P/2, P/2 and P); `preload_kind` passes to every bearing. A tandem set
//! cannot be preloaded: nothing in it opposes the preload (the tandem mistake), and the error
//! says which bearings would need to.

use super::BallBearingComponent;
use crate::preload::PreloadKind;
use crate::thrust::ThrustDirection;
use raceway_core::model::{BodyRef, BuildError, Component, ModelBuilder, OperatingReport, OperatingRequest};
use raceway_core::units::Force;
use serde::{Deserialize, Serialize};

/// How the bearings of a set face each other.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Arrangement {
    /// back to back, O (+ −)
    DB,
    /// face to face, X (− +)
    DF,
    /// tandem (+ +)
    DT,
    /// tandem pair back to back with one (+ + −)
    TBT,
    /// tandem pair face to face with one (− − +)
    TFT,
    /// triple tandem (+ + +)
    TT,
    /// two tandem pairs back to back (+ + − −)
    QBC,
    /// two tandem pairs face to face (− − + +)
    QFC,
    /// quadruple tandem (+ + + +)
    QT,
}

impl Arrangement {
    /// Thrust sense of each bearing, left to right.
    pub fn senses(self) -> &'static [f64] {
        match self {
            Arrangement::DB => &[1.0, -1.0],
            Arrangement::DF => &[-1.0, 1.0],
            Arrangement::DT => &[1.0, 1.0],
            Arrangement::TBT => &[1.0, 1.0, -1.0],
            Arrangement::TFT => &[-1.0, -1.0, 1.0],
            Arrangement::TT => &[1.0, 1.0, 1.0],
            Arrangement::QBC => &[1.0, 1.0, -1.0, -1.0],
            Arrangement::QFC => &[-1.0, -1.0, 1.0, 1.0],
            Arrangement::QT => &[1.0; 4],
        }
    }

    fn tandem(self) -> bool {
        matches!(self, Arrangement::DT | Arrangement::TT | Arrangement::QT)
    }
}

/// A matched bearing set in a scene.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSetComponent {
    /// Name; the bearings are `<name>_1` … `<name>_n`, left to right.
    pub name: String,
    /// How the bearings face each other.
    pub arrangement: Arrangement,
    /// One node carrying every bearing of the set (a set mounted as one block).
    #[serde(default)]
    pub node: Option<String>,
    /// Or one node per bearing, by increasing x.
    #[serde(default)]
    pub nodes: Option<Vec<String>>,
    /// Direction of a tandem set (default "+x"); not with the other arrangements.
    #[serde(default)]
    pub thrust_direction: Option<ThrustDirection>,
    /// The set's axial preload.
    #[serde(default)]
    pub preload: Option<Force>,
    /// How the preload is held ([`crate::preload`]).
    #[serde(default)]
    pub preload_kind: PreloadKind,
    /// The keys of `angular_contact_ball_bearing` every bearing shares (geometry, cage, spring,
    /// dynamics, …), without `name`, `node`, `thrust_direction` and `preload`.
    pub bearing: toml::Table,
}

impl BearingSetComponent {
    /// The bearings the set expands into, checked (their node order too, given the builder).
    pub fn bearings(&self, b: Option<&ModelBuilder>) -> Result<Vec<BallBearingComponent>, BuildError> {
        let senses = self.arrangement.senses();
        let n = senses.len();
        let nodes: Vec<String> = match (&self.node, &self.nodes) {
            (Some(_), Some(_)) => return Err(BuildError::at("nodes", "give `node` or `nodes`, not both")),
            (Some(node), None) => vec![node.clone(); n],
            (None, Some(list)) if list.len() == n => list.clone(),
            (None, Some(list)) => {
                return Err(BuildError::at(
                    "nodes",
                    format!(
                        "a {:?} set has {n} bearings: give {n} nodes, not {}",
                        self.arrangement,
                        list.len()
                    ),
                ));
            }
            (None, None) => {
                return Err(BuildError::at("node", "give the set's `node` (or one per bearing: `nodes`)"));
            }
        };
        let mut last = f64::NEG_INFINITY;
        for (k, name) in nodes.iter().enumerate() {
            let Some(b) = b else { break };
            if let Some(BodyRef::Node { flex, node }) = b.structure().find(name) {
                let x = b.structure().flex[flex].nodes[node].position.x;
                if x < last {
                    return Err(BuildError::at(
                        &format!("nodes[{k}]"),
                        "list the nodes by increasing x (left to right)",
                    ));
                }
                last = x;
            }
        }
        let flip = match (self.thrust_direction, self.arrangement.tandem()) {
            (Some(t), true) => t.sense(),
            (None, _) => 1.0,
            (Some(_), false) => {
                return Err(BuildError::at(
                    "thrust_direction",
                    format!(
                        "the {:?} arrangement fixes every bearing's direction: only a tandem set takes one",
                        self.arrangement
                    ),
                ));
            }
        };
        let names: Vec<String> = (1..=n).map(|k| format!("{}_{k}", self.name)).collect();
        if let Some(p) = self.preload
            && self.arrangement.tandem()
        {
            let dir = if flip > 0.0 { "+x" } else { "-x" };
            let against = if flip > 0.0 { "-x" } else { "+x" };
            return Err(BuildError::at(
                "preload",
                format!(
                    "a tandem set ({:?}) carries thrust towards {dir} only: nothing in it holds the shaft towards \
                     {against}, so its {:.0} N preload has nothing to push against (the shaft would slide off \
                     axially). One of {} would need to carry {against} thrust (a DB or DF set), or another bearing \
                     on the shaft must oppose it (drop the set's preload then)",
                    self.arrangement,
                    p.value(),
                    names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
                ),
            ));
        }
        for key in ["name", "node", "thrust_direction", "preload", "preload_kind", "type"] {
            if self.bearing.contains_key(key) {
                return Err(BuildError::at(
                    &format!("bearing.{key}"),
                    "the set gives this to each bearing: write it on the set",
                ));
            }
        }
        let mut out = Vec::with_capacity(n);
        for (k, &s) in senses.iter().enumerate() {
            let s = s * flip;
            let group = senses.iter().filter(|&&o| o * flip == s).count() as f64;
            let mut t = self.bearing.clone();
            t.insert("name".into(), names[k].clone().into());
            t.insert("node".into(), nodes[k].clone().into());
            t.insert("thrust_direction".into(), (if s > 0.0 { "+x" } else { "-x" }).into());
            if let Some(p) = self.preload {
                t.insert("preload".into(), format!("{} N", p.value() / group).into());
            }
            let kind = match self.preload_kind {
                PreloadKind::Position => "position",
                PreloadKind::Spring => "spring",
            };
            t.insert("preload_kind".into(), kind.into());
            let c: BallBearingComponent = toml::Value::Table(t)
                .try_into()
                .map_err(|e: toml::de::Error| BuildError::at("bearing", e.message().to_string()))?;
            out.push(c);
        }
        Ok(out)
    }
}

#[typetag::serde(name = "ball_bearing_set")]
impl Component for BearingSetComponent {
    fn speed_keys(&self) -> Vec<String> {
        let q = self.bearing.get("quasistatic").and_then(toml::Value::as_table);
        q.and_then(|q| q.get("speed")).map(|_| "bearing.quasistatic.speed".to_string()).into_iter().collect()
    }

    fn build(&self, b: &mut ModelBuilder) -> Result<(), BuildError> {
        for c in self.bearings(Some(b))? {
            c.build(b).map_err(|mut e| {
                e.path = if e.path.is_empty() { "bearing".into() } else { format!("bearing.{}", e.path) };
                e.message = format!("{}: {}", c.name, e.message);
                e
            })?;
        }
        Ok(())
    }

    fn name(&self) -> Option<&str> {
        Some(&self.name)
    }

    /// Only at a system solution (`raceway static`): each bearing's state there, as one report
    /// {"name", "set": [each bearing's JSON]} (a set has no operating point of its own).
    fn operating_point(&self, request: &OperatingRequest<'_>) -> Option<Result<OperatingReport, BuildError>> {
        request.solution?;
        let reports = self.bearings(None).and_then(|list| {
            list.iter().filter_map(|c| c.operating_point(request)).collect::<Result<Vec<_>, _>>()
        });
        Some(reports.map(|reports| OperatingReport {
            name: self.name.clone(),
            json: serde_json::json!({
                "name": self.name,
                "set": reports.iter().map(|r| r.json.clone()).collect::<Vec<_>>(),
            }),
            text: reports.iter().map(|r| r.text.as_str()).collect(),
            frequencies: reports.into_iter().flat_map(|r| r.frequencies).collect(),
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str) -> BearingSetComponent {
        toml::from_str(text).unwrap()
    }

    const BEARING: &str = r#"bearing = { geometry = { ball_count = 12, ball_diameter = "12.3 mm", pitch_diameter = "65.004 mm", contact_angle = "15 deg", inner_conformity = 0.52, outer_conformity = 0.53 } }"#;

    #[test]
    fn a_tbt_set_shares_its_preload_in_the_tandem_pair() {
        let s = set(&format!(
            "name = \"f\"\narrangement = \"TBT\"\nnode = \"r.n0\"\npreload = \"300 N\"\n{BEARING}"
        ));
        let b = s.bearings(Some(&ModelBuilder::new())).unwrap();
        let dirs: Vec<_> = b.iter().map(|c| c.thrust_direction).collect();
        assert_eq!(dirs, [ThrustDirection::PlusX, ThrustDirection::PlusX, ThrustDirection::MinusX]);
        let p: Vec<_> = b.iter().map(|c| c.preload.unwrap().value()).collect();
        assert_eq!(p, [150.0, 150.0, 300.0]);
        let names: Vec<_> = b.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["f_1", "f_2", "f_3"]);
    }

    #[test]
    fn a_preloaded_tandem_set_is_the_tandem_mistake() {
        let s = set(&format!(
            "name = \"f\"\narrangement = \"DT\"\nnode = \"r.n0\"\npreload = \"300 N\"\n{BEARING}"
        ));
        let e = s.bearings(Some(&ModelBuilder::new())).unwrap_err();
        assert_eq!(e.path, "preload");
        assert!(e.message.contains("towards +x only") && e.message.contains("`f_1`, `f_2`"), "{}", e.message);
        let s = set(&format!("name = \"f\"\narrangement = \"DB\"\nnodes = [\"r.n0\"]\n{BEARING}"));
        assert!(s.bearings(Some(&ModelBuilder::new())).unwrap_err().message.contains("give 2 nodes"));
        let s = set(&format!(
            "name = \"f\"\narrangement = \"DB\"\nnode = \"r.n0\"\nthrust_direction = \"-x\"\n{BEARING}"
        ));
        assert_eq!(s.bearings(Some(&ModelBuilder::new())).unwrap_err().path, "thrust_direction");
    }
}
