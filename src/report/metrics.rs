//! The numbers of a run as data, written by `raceway run` as `DIR/metrics.json` beside
//! `summary.json` (and read by the Python package's `RunResult.metrics`):
//!
//! ```json
//! {"samples": n, "rate_hz": f,
//!  "channels": {"<name>": {"unit", "mean", "amplitude", "rms", "peaks": [{"frequency_hz", "amplitude"}]}},
//!  "cages": [{"bearing", "mean_speed_rad_s", "rms_fluctuation_rad_s"}],
//!  "components": {"<component>": {...}},
//!  "skipped": ["<name>: why", ...]}
//! ```
//!
//! `components` holds what each component derives from the run, under its own keys
//! ([`crate::sweep::results`]; the ball bearing's `life`: the reference rating life along the
//! run beside the quasi-static one, docs/life-friction.md); `{}` when none derives anything.
//!
//! Per channel the statistics a sweep measures ([`crate::sweep::metrics::analyse`]: mean, half
//! peak-to-peak amplitude, RMS about the mean, the dominant lines of the Hann spectrum); per
//! cage (a group a component declares in `model.json` as its cage's speed: one channel, per
//! cage, in rad/s) its mean speed and RMS fluctuation as the report's cage section states them
//! ([`mean_and_fluctuation`]). A channel with a non-finite sample,
//! or a record of fewer than 8 samples, is listed under `skipped` instead.

use crate::plot::run_data::RunData;
use crate::sweep::metrics::analyse;
use anyhow::{Context as _, Result};
use raceway_core::model::Per;
use serde_json::{Map, Value, json};
use std::path::Path;

/// The fewest samples a spectrum is taken of.
const MIN_SAMPLES: usize = 8;

/// Mean of a cage's speed (finite samples) and the RMS of its deviation from that mean.
pub fn mean_and_fluctuation(values: &[f64]) -> (f64, f64) {
    let finite: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let m = finite.iter().sum::<f64>() / finite.len() as f64;
    let dev: Vec<f64> = values.iter().map(|v| v - m).collect();
    let rms = (dev.iter().map(|d| d * d).sum::<f64>() / dev.len().max(1) as f64).sqrt();
    (m, rms)
}

/// The metrics of the run in `dir` (see the module documentation).
///
/// # Errors
/// An unreadable run directory.
pub fn run_metrics(dir: &Path) -> Result<Value> {
    let run = RunData::open(dir)?;
    let mut skipped = Vec::new();
    let mut names = Vec::new();
    let mut cages = Vec::new();
    let declared = super::scene::declared(dir).and_then(Result::ok).unwrap_or_default();
    let declared_cages: Vec<(&str, &str)> = (declared.components.iter())
        .flat_map(|d| d.groups.iter().map(move |g| (d, g)))
        .filter(|(_, g)| g.per == Per::Cage && g.unit == "rad/s" && g.channels.len() == 1)
        .map(|(d, g)| (d.name.as_str(), g.channels[0].as_str()))
        .collect();
    for (i, c) in run.columns().iter().enumerate().skip(1) {
        let x = run.column(i);
        if let Some((bearing, _)) = declared_cages.iter().find(|(_, ch)| *ch == c.name) {
            let (mean, rms) = mean_and_fluctuation(&x);
            cages.push(json!({"bearing": bearing, "mean_speed_rad_s": mean, "rms_fluctuation_rad_s": rms}));
        }
        if x.len() < MIN_SAMPLES {
            skipped.push(format!("{}: {} samples, fewer than {MIN_SAMPLES}", c.name, x.len()));
        } else if x.iter().any(|v| !v.is_finite()) {
            skipped.push(format!("{}: a sample is not finite", c.name));
        } else {
            names.push(c.name.clone());
        }
    }
    let mut channels = Map::new();
    let mut rate = Value::Null;
    if !names.is_empty() {
        let a = analyse(dir, &names)?;
        rate = json!(a.rate);
        for (name, s) in names.iter().zip(&a.stats) {
            let unit = &run.columns()[run.find(name)?].unit;
            let peaks: Vec<Value> = s
                .peaks
                .iter()
                .map(|p| json!({"frequency_hz": p.frequency, "amplitude": p.amplitude}))
                .collect();
            channels.insert(
                name.clone(),
                json!({"unit": unit, "mean": s.mean, "amplitude": s.amplitude, "rms": s.rms, "peaks": peaks}),
            );
        }
    }
    let components = match crate::sweep::results::run_results_in(dir) {
        Ok(r) => crate::sweep::results::results_object(&r),
        Err(e) => {
            skipped.push(format!("components: {e:#}"));
            json!({})
        }
    };
    Ok(json!({"samples": run.rows(), "rate_hz": rate, "channels": channels, "cages": cages,
              "components": components, "skipped": skipped}))
}

/// Writes [`run_metrics`] of `dir` as `dir/metrics.json`.
pub fn write_metrics(dir: &Path) -> Result<()> {
    let path = dir.join("metrics.json");
    let text = serde_json::to_string_pretty(&run_metrics(dir)?)? + "\n";
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))
}
