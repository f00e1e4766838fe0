//! A ball bearing's quasi-static state at a system solution (`raceway static`): the Jones–Harris
//! solution at the inner ring's displacement relative to its outer ring that the system's static
//! solve found (`OperatingRequest::solution`), at the system's speed, with the keys of the
//! `quasistatic` JSON ([`super::report`]) plus `"at_system_solution": true` and `"warnings"`
//! (strings; docs/scenes.md, "Warnings at the system solution").
//!
//! A spring-preloaded bearing keeps its constant axial force (the outer ring floats), the other
//! DOFs at the solution's displacement. The system solve uses each bearing's own model: a
//! `ball_bearing_spring` has no ball inertia, so at speed the Jones–Harris reaction at the same
//! displacement differs from `bearings[].force_n` by the centrifugal and gyroscopic terms (the
//! state reports what the balls see there; a dynamic bearing's analysis equivalent is this same
//! Jones–Harris model, so its two agree).
//!
//! Warnings and their limits (documented in docs/scenes.md):
//! - a position preload whose axial load at the solution exceeds [`PRELOAD_GROWTH_FACTOR`] × the
//!   preload (centrifugal growth at speed, thermal or external thrust on a clamped set);
//! - balls carrying no load at the inner race at speed (they may skid);
//! - a contact angle beyond [`CONTACT_ANGLE_LIMIT_DEG`];
//! - a peak pressure beyond [`PRESSURE_LIMIT_PA`] (ISO 76's static-capacity pressure for ball
//!   bearings: permanent deformation 1e-4 D);
//! - a contact ellipse truncated by a shoulder (when the geometry gives `inner_shoulder_diameter`
//!   / `outer_shoulder_diameter`): the ellipse's end α + asin(a/(f D)) past the groove's edge.

use super::{BallBearingComponent, build_error, report};
use crate::geometry::BearingGeometry;
use crate::prepared::Preload;
use crate::quasistatic::{Operating, QuasiStaticSolution, RingDof};
use raceway_core::model::{BuildError, OperatingReport, OperatingRequest};
use serde_json::Value;

/// A position preload growing past this factor of its value at the solution is flagged.
pub const PRELOAD_GROWTH_FACTOR: f64 = 2.0;
/// Contact angles (inner or outer, magnitude) beyond this are flagged (deg).
pub const CONTACT_ANGLE_LIMIT_DEG: f64 = 45.0;
/// Peak Hertz pressures beyond this are flagged (Pa): ISO 76's 4.2 GPa for ball bearings.
pub const PRESSURE_LIMIT_PA: f64 = 4.2e9;

impl BallBearingComponent {
    /// The state at the system solution `solution` (node and body displacements).
    pub(super) fn report_at_solution(
        &self,
        request: &OperatingRequest<'_>,
        solution: &dyn Fn(&str) -> Option<[f64; 5]>,
        node: &str,
    ) -> Result<OperatingReport, BuildError> {
        let name = self.name.clone();
        let missing = |n: &str| {
            BuildError::at("node", format!("bearing `{name}`: `{n}` is not in the system solution"))
        };
        let mut q = solution(node).ok_or_else(|| missing(node))?;
        if let Some(body) = self.outer_ring().map_err(build_error)? {
            let h = solution(&body).ok_or_else(|| missing(&body))?;
            for i in 0..5 {
                q[i] -= h[i];
            }
        }
        let speed = request.speed_for(None, Some(node));
        let prepared = self.prepare().map_err(build_error)?;
        let mounting = self.mounting(&prepared).map_err(build_error)?;
        let mut jh = prepared.jones_harris.clone();
        if let Some(s) = self.spring.preload_shift {
            jh = jh.with_preload_shift(s.value());
        }
        let mut dofs = q.map(RingDof::Displacement);
        if let Some(t) = mounting.float_target {
            dofs[0] = RingDof::Force(-t);
        }
        let s = jh
            .solve(&Operating { speed, dofs })
            .map_err(|e| BuildError::at("", format!("bearing `{name}` at the system solution: {e}")))?;
        let extra = self.quasistatic_outputs(&s).map_err(build_error)?;
        let warnings = self.warnings(&s, &jh.geometry)?;
        let mut json = report::bearing_json(&name, &s, self.quasistatic.control, &extra, &jh.geometry);
        json["at_system_solution"] = Value::Bool(true);
        json["warnings"] = warnings.iter().map(|w| Value::String(w.clone())).collect();
        let mut text = report::table_text(&name, &s, &extra);
        for w in &warnings {
            text.push_str(&format!("  warning: {w}\n"));
        }
        let how = report::operating_angles(&s);
        let frequencies = report::pass_frequencies(s.balls.len(), speed, s.cage_speed, "ball", &how);
        Ok(OperatingReport { name, json, text, frequencies })
    }

    /// The warnings of a solution (module docs).
    fn warnings(&self, s: &QuasiStaticSolution, g: &BearingGeometry) -> Result<Vec<String>, BuildError> {
        let mut out = Vec::new();
        let axial = s.reaction[0].abs();
        if let (Preload::Force(p), crate::preload::PreloadKind::Position) =
            (self.preload().map_err(build_error)?, self.preload_kind)
            && axial > PRELOAD_GROWTH_FACTOR * p
        {
            out.push(format!(
                "its position preload of {p:.0} N has grown to an axial load of {axial:.0} N ({:.2}×, more than \
                 {PRELOAD_GROWTH_FACTOR}×) at {:.0} rpm: a spring preload would hold {p:.0} N",
                axial / p,
                s.shaft_speed * 30.0 / std::f64::consts::PI
            ));
        }
        let unloaded = s.balls.iter().filter(|b| b.load_inner <= 0.0).count();
        if unloaded > 0 && s.shaft_speed != 0.0 {
            out.push(format!(
                "{unloaded} of {} balls carry no load at the inner race at {:.0} rpm: they may skid",
                s.balls.len(),
                s.shaft_speed * 30.0 / std::f64::consts::PI
            ));
        }
        let angle = s
            .balls
            .iter()
            .map(|b| b.contact_angle_inner.abs().max(b.contact_angle_outer.abs()))
            .fold(0.0, f64::max)
            .to_degrees();
        if angle > CONTACT_ANGLE_LIMIT_DEG {
            out.push(format!("a contact angle of {angle:.1}° exceeds {CONTACT_ANGLE_LIMIT_DEG}°"));
        }
        let p = s.balls.iter().map(|b| b.peak_pressure_inner.max(b.peak_pressure_outer)).fold(0.0, f64::max);
        if p > PRESSURE_LIMIT_PA {
            out.push(format!(
                "a peak contact pressure of {:.2} GPa exceeds {:.1} GPa (ISO 76's static-capacity pressure)",
                p * 1e-9,
                PRESSURE_LIMIT_PA * 1e-9
            ));
        }
        for (inner, edge) in [(true, g.shoulder_edge_angle(true)), (false, g.shoulder_edge_angle(false))] {
            let Some(edge) = edge else { continue };
            let f = if inner { g.inner_conformity } else { g.outer_conformity };
            let worst = s
                .balls
                .iter()
                .map(|b| {
                    let (alpha, a) = if inner {
                        (b.contact_angle_inner, b.semi_axes_inner.0)
                    } else {
                        (b.contact_angle_outer, b.semi_axes_outer.0)
                    };
                    alpha.abs() + (a / (f * g.ball_diameter)).min(1.0).asin()
                })
                .fold(0.0, f64::max);
            if worst > edge {
                out.push(format!(
                    "the {} contact ellipse reaches {:.1}° from the radial line, past the {} shoulder's edge at {:.1}°: it is truncated",
                    if inner { "inner" } else { "outer" },
                    worst.to_degrees(),
                    if inner { "inner ring" } else { "outer ring" },
                    edge.to_degrees()
                ));
            }
        }
        Ok(out)
    }
}
