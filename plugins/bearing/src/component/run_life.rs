//! What a dynamic ball bearing derives from a completed run
//! ([`raceway_core::model::Component::run_results`]): the ISO/TS 16281 reference rating life
//! along the run from its recorded contact loads ([`crate::rating_life::run_reference_life`]),
//! beside the quasi-static reference life at the bearing's `quasistatic` operating point (the
//! point a run starts from) for comparison. The front end writes it into `metrics.json`
//! (`components.<bearing>`), a sweep's `sweep.csv` and the report's `life` section.
//!
//! The object (docs/life-friction.md): `{"life": {"reference_rating_life_mrev",
//! "reference_rating_life_h", "quasistatic_reference_rating_life_mrev", "ratio_to_quasistatic",
//! "speed_rpm", "samples", "from_s", "to_s", "inner_equivalent_load_n", "outer_equivalent_load_n",
//! "along_run": {"time_s": [...], "reference_rating_life_mrev": [...]}, "note"}}`. A run that
//! did not record every contact load has `null` run values and says which channel it lacks.

use super::{BallBearingComponent, build_error};
use crate::rating_life::{bearing_life, contact_load_channels, run_reference_life, run_reference_life_along};
use raceway_core::model::{BuildError, OperatingRequest, RunRecord};
use raceway_tribology::life::life_hours;
use serde_json::{Value, json};

/// How many points of the running life `along_run` holds.
pub const ALONG_POINTS: usize = 40;

impl BallBearingComponent {
    /// The `life` run results (module documentation).
    pub(super) fn run_life(
        &self,
        record: &RunRecord<'_>,
        request: &OperatingRequest<'_>,
    ) -> Result<Value, BuildError> {
        let g = self.geometry().map_err(build_error)?;
        let speed = request.speed_for(self.quasistatic.speed.map(|s| s.value()), self.node.as_deref());
        let rpm = speed.abs() * 30.0 / std::f64::consts::PI;
        let jh = self.jones_harris().map_err(build_error)?;
        let op = self.operating(speed).map_err(build_error)?;
        let quasi = jh
            .solve(&op)
            .ok()
            .and_then(|s| bearing_life(&g, &s, &self.life).ok())
            .map(|l| l.reference_rating_life_mrev);
        let mut life = json!({
            "reference_rating_life_mrev": null,
            "reference_rating_life_h": null,
            "quasistatic_reference_rating_life_mrev": quasi,
            "ratio_to_quasistatic": null,
            "speed_rpm": rpm,
            "samples": record.time.len(),
            "from_s": record.time.first(),
            "to_s": record.time.last(),
        });
        let (names_i, names_o) = contact_load_channels(&self.name, g.ball_count);
        let fetch = |names: &[String]| -> Result<Vec<Vec<f64>>, String> {
            names.iter().map(|n| (record.channel)(n).ok_or_else(|| n.clone())).collect()
        };
        let (hi, ho) = match (fetch(&names_i), fetch(&names_o)) {
            (Ok(hi), Ok(ho)) if !record.time.is_empty() => (hi, ho),
            (Err(n), _) | (_, Err(n)) => {
                life["note"] = json!(format!(
                    "the run did not record `{n}`: record `{0}.inner_race` and `{0}.outer_race` (output.channels)",
                    self.name
                ));
                return Ok(json!({ "life": life }));
            }
            _ => {
                life["note"] = json!("the run recorded no samples");
                return Ok(json!({ "life": life }));
            }
        };
        let vi: Vec<&[f64]> = hi.iter().map(Vec::as_slice).collect();
        let vo: Vec<&[f64]> = ho.iter().map(Vec::as_slice).collect();
        let fail = |e: raceway_tribology::life::LifeError| {
            BuildError::at("life", format!("bearing `{}`: {e}", self.name))
        };
        let run = run_reference_life(&g, &vi, &vo, &self.life).map_err(fail)?;
        let along = run_reference_life_along(&g, &vi, &vo, &self.life, ALONG_POINTS).map_err(fail)?;
        life["reference_rating_life_mrev"] = json!(run.life_mrev);
        life["reference_rating_life_h"] = json!(life_hours(run.life_mrev, rpm));
        life["ratio_to_quasistatic"] = json!(quasi.map(|q| run.life_mrev / q));
        life["inner_equivalent_load_n"] = json!(run.inner.equivalent_load_n);
        life["outer_equivalent_load_n"] = json!(run.outer.equivalent_load_n);
        life["along_run"] = json!({
            "time_s": along.iter().map(|(k, _)| record.time[k - 1]).collect::<Vec<_>>(),
            "reference_rating_life_mrev": along.iter().map(|(_, l)| *l).collect::<Vec<_>>(),
        });
        life["note"] = json!(
            "ISO/TS 16281 reference life from each ball's recorded contact loads (time-equivalent: cubic mean on the rotating ring, 10/3 on the stationary), over the recorded window; the quasi-static value is at the bearing's `quasistatic` operating point"
        );
        Ok(json!({ "life": life }))
    }
}
