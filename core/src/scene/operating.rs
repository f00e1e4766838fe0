//! The scene's quasi-static operating points: every component that has one
//! ([`crate::model::Component::operating_point`]) asked in scene order, for `raceway
//! quasistatic` and the Python package, and what they derive from a completed run. The model is
//! built only if a component asks for a node's speed.

use super::{LoadedScene, SceneError};
use crate::model::{Model, OperatingReport, OperatingRequest, RunRecord, SolutionDisplacements};
use std::cell::OnceCell;

impl LoadedScene {
    /// The key paths of every speed the scene's components and listed elements declare
    /// ([`crate::model::Component::speed_keys`], `ForceElement::speed_keys`), as `--set` takes
    /// them: `component.0.speed`, `component.2.quasistatic.speed`, `element.1.speed`.
    pub fn speed_keys(&self) -> Result<Vec<String>, SceneError> {
        let mut keys = Vec::new();
        for (i, c) in self.scene.components.iter().enumerate() {
            keys.extend(c.speed_keys().into_iter().map(|k| format!("component.{i}.{k}")));
        }
        let listed = self.table.get("element").and_then(toml::Value::as_array).map_or(0, Vec::len);
        for i in 0..listed {
            let e = self.listed_element(i)?;
            keys.extend(e.speed_keys().into_iter().map(|k| format!("element.{i}.{k}")));
        }
        Ok(keys)
    }

    /// The operating points at `speed` (rad/s; `None`: each component's own, else its node's
    /// shaft speed, else 0), of the component named `only` or of all of them. A name that no
    /// reporting component has is an error listing the names there are.
    pub fn operating_points(
        &self,
        speed: Option<f64>,
        traction: bool,
        only: Option<&str>,
    ) -> Result<Vec<OperatingReport>, SceneError> {
        self.operating_points_of(speed, traction, only, None, true)
    }

    /// [`Self::operating_points`] at a system solution: `solution` gives the displacement of a
    /// node or rigid body there ([`OperatingRequest::solution`]).
    pub fn operating_points_at(
        &self,
        speed: Option<f64>,
        traction: bool,
        only: Option<&str>,
        solution: Option<SolutionDisplacements<'_>>,
    ) -> Result<Vec<OperatingReport>, SceneError> {
        self.operating_points_of(speed, traction, only, solution, true)
    }

    /// The operating point at `speed` of the component named `name`, or `None` if it has none
    /// (or there is no such component).
    pub fn operating_point_of(
        &self,
        name: &str,
        speed: Option<f64>,
    ) -> Result<Option<OperatingReport>, SceneError> {
        Ok(self.operating_points_of(speed, false, Some(name), None, false)?.into_iter().next())
    }

    fn operating_points_of(
        &self,
        speed: Option<f64>,
        traction: bool,
        only: Option<&str>,
        solution: Option<SolutionDisplacements<'_>>,
        named: bool,
    ) -> Result<Vec<OperatingReport>, SceneError> {
        self.with_request(speed, traction, solution, |request| {
            let mut out = Vec::new();
            for (i, c) in self.scene.components.iter().enumerate() {
                if only.is_some() && c.name() != only {
                    continue;
                }
                if let Some(r) = c.operating_point(request) {
                    out.push(r.map_err(|e| self.build_error(e.within(&format!("component[{i}]"))))?);
                }
            }
            if let (Some(n), true, true) = (only, out.is_empty(), named) {
                // Only on this error path are the others asked, for their names.
                let names: Vec<_> = (self.scene.components.iter())
                    .filter(|c| c.operating_point(request).is_some())
                    .filter_map(|c| c.name().map(|n| format!("`{n}`")))
                    .collect();
                return Err(self.error(
                    "component",
                    format!("no bearing named `{n}`: the scene's bearings are {}", names.join(", ")),
                ));
            }
            Ok(out)
        })
    }

    /// What the components derive from a completed run's `record`
    /// ([`crate::model::Component::run_results`]), in scene order: each deriving component's
    /// name (`component[i]` if it has none) and its object, or its error as text (a bad record
    /// is the run's matter, not the scene's, so one component's error leaves the others).
    pub fn run_results(&self, record: &RunRecord<'_>) -> Vec<(String, Result<serde_json::Value, String>)> {
        let asked = self.with_request(None, false, None, |request| {
            let mut out = Vec::new();
            for (i, c) in self.scene.components.iter().enumerate() {
                if let Some(r) = c.run_results(record, request) {
                    let name = c.name().map_or_else(|| format!("component[{i}]"), str::to_string);
                    let r = r.map_err(|e| self.build_error(e.within(&format!("component[{i}]"))).to_string());
                    out.push((name, r));
                }
            }
            Ok(out)
        });
        asked.unwrap_or_else(|e| vec![("scene".to_string(), Err(e.to_string()))])
    }

    /// Calls `f` with a request at `speed` whose node speeds come from the scene's model, built
    /// only if a component asks; a failed build is the error.
    fn with_request<R>(
        &self,
        speed: Option<f64>,
        traction: bool,
        solution: Option<SolutionDisplacements<'_>>,
        f: impl FnOnce(&OperatingRequest<'_>) -> Result<R, SceneError>,
    ) -> Result<R, SceneError> {
        let model: OnceCell<Result<Model, SceneError>> = OnceCell::new();
        let node_speed = |node: &str| -> Option<f64> {
            let m = model.get_or_init(|| self.build()).as_ref().ok()?;
            let p = m.structure.speed_of(m.structure.find(node)?)?;
            Some(m.structure.speeds[p].at(0.0).speed)
        };
        let request = OperatingRequest { speed, traction, node_speed: &node_speed, solution };
        let out = f(&request)?;
        if let Some(Err(e)) = model.get() {
            return Err(e.clone());
        }
        Ok(out)
    }
}
