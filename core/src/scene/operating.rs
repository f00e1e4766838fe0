//! The scene's quasi-static operating points: every component that has one
//! ([`crate::model::Component::operating_point`]) asked in scene order, for `raceway
//! quasistatic` and the Python package. The model is built only if a component asks for a
//! node's speed.

use super::{LoadedScene, SceneError};
use crate::model::{Model, OperatingReport, OperatingRequest, SolutionDisplacements};
use std::cell::OnceCell;

impl LoadedScene {
    /// The operating points at `speed` (rad/s; `None`: each component's own, else its node's
    /// shaft speed, else 0), of the component named `only` or of all of them. A name that no
    /// reporting component has is an error listing the names there are.
    pub fn operating_points(
        &self,
        speed: Option<f64>,
        traction: bool,
        only: Option<&str>,
    ) -> Result<Vec<OperatingReport>, SceneError> {
        self.operating_points_at(speed, traction, only, None)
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
        let model: OnceCell<Result<Model, SceneError>> = OnceCell::new();
        let node_speed = |node: &str| -> Option<f64> {
            let m = model.get_or_init(|| self.build()).as_ref().ok()?;
            let p = m.structure.speed_of(m.structure.find(node)?)?;
            Some(m.structure.speeds[p].at(0.0).speed)
        };
        let request = OperatingRequest { speed, traction, node_speed: &node_speed, solution };
        let mut out = Vec::new();
        for (i, c) in self.scene.components.iter().enumerate() {
            if only.is_some() && c.name() != only {
                continue;
            }
            if let Some(r) = c.operating_point(&request) {
                out.push(r.map_err(|e| self.build_error(e.within(&format!("component[{i}]"))))?);
            }
        }
        if let Some(Err(e)) = model.get() {
            return Err(e.clone());
        }
        if let (Some(n), true) = (only, out.is_empty()) {
            // Only on this error path are the others asked, for their names.
            let names: Vec<_> = (self.scene.components.iter())
                .filter(|c| c.operating_point(&request).is_some())
                .filter_map(|c| c.name().map(|n| format!("`{n}`")))
                .collect();
            return Err(self.error(
                "component",
                format!("no bearing named `{n}`: the scene's bearings are {}", names.join(", ")),
            ));
        }
        Ok(out)
    }
}
