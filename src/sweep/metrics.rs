//! What a sweep measures in each case's record: per channel the mean, the half peak-to-peak
//! amplitude, the RMS about the mean and the dominant spectral lines, from the Hann amplitude
//! spectrum of `raceway_core::analysis::spectrum`; and the resampling of spectra onto the common
//! frequency grid of the waterfall.

use crate::plot::run_data::RunData;
use anyhow::{Context as _, Result};
use raceway_core::analysis::spectrum::{Peak, Spectrum, Window, amplitude_spectrum, peaks, rms};
use std::path::Path;

/// How many spectral lines `sweep.csv` reports per channel.
pub const PEAKS: usize = 3;
/// Lower end of the band searched for peaks (Hz): below it, drift and the record's length.
pub const MIN_PEAK_FREQUENCY: f64 = 0.5;

/// The statistics of one channel over the recorded window.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelStats {
    /// Mean.
    pub mean: f64,
    /// Half the peak-to-peak range, (max − min)/2.
    pub amplitude: f64,
    /// RMS about the mean.
    pub rms: f64,
    /// The [`PEAKS`] largest peaks of the Hann spectrum (mean removed) between
    /// [`MIN_PEAK_FREQUENCY`] and the Nyquist frequency, largest first (fewer if there are fewer).
    pub peaks: Vec<Peak>,
}

impl ChannelStats {
    /// Every value NaN: a case that did not complete.
    pub fn missing() -> Self {
        ChannelStats { mean: f64::NAN, amplitude: f64::NAN, rms: f64::NAN, peaks: Vec::new() }
    }
}

/// The record of one case, analysed.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// Per requested channel, in order.
    pub stats: Vec<ChannelStats>,
    /// Per requested channel, its Hann amplitude spectrum (mean removed).
    pub spectra: Vec<Spectrum>,
    /// Samples in the record.
    pub samples: usize,
    /// Sample rate (Hz).
    pub rate: f64,
}

/// The sample rate of a run directory: `rate_hz` of its `index.json`, else from the sample times.
fn sample_rate(dir: &Path, time: &[f64]) -> Result<f64> {
    let text = std::fs::read_to_string(dir.join("index.json"))
        .with_context(|| format!("cannot read {}", dir.join("index.json").display()))?;
    let index: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("{} is not a run index", dir.join("index.json").display()))?;
    if let Some(r) = index.get("rate_hz").and_then(serde_json::Value::as_f64)
        && r > 0.0
        && r.is_finite()
    {
        return Ok(r);
    }
    match (time.first(), time.last()) {
        (Some(a), Some(b)) if time.len() > 1 && b > a => Ok((time.len() - 1) as f64 / (b - a)),
        _ => anyhow::bail!("{}: cannot tell the sample rate", dir.display()),
    }
}

/// Analyses the channels `names` (exact column names) of the run in `dir`.
///
/// # Errors
/// An unreadable run directory, a missing channel, fewer than 8 samples or a non-finite sample.
pub fn analyse(dir: &Path, names: &[String]) -> Result<Analysis> {
    let run = RunData::open(dir)?;
    let time = run.time();
    let rate = sample_rate(dir, &time)?;
    let mut stats = Vec::with_capacity(names.len());
    let mut spectra = Vec::with_capacity(names.len());
    for name in names {
        let i = run.find(name)?;
        let x = run.column(i);
        let spectrum = amplitude_spectrum(&x, rate, Window::Hann, true).map_err(|e| {
            anyhow::anyhow!(
                "{}: channel `{name}`: {e} (record longer or faster: --duration, --settle, output.rate)",
                dir.display()
            )
        })?;
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        stats.push(ChannelStats {
            mean,
            amplitude: 0.5 * (hi - lo),
            rms: rms(&x),
            peaks: peaks(&spectrum, PEAKS, MIN_PEAK_FREQUENCY, 0.5 * rate),
        });
        spectra.push(spectrum);
    }
    Ok(Analysis { stats, spectra, samples: time.len(), rate })
}

/// `amplitudes` (at `frequencies`, increasing) linearly interpolated at `grid`; NaN outside
/// their range. Points that coincide are copied exactly.
pub fn resample(frequencies: &[f64], amplitudes: &[f64], grid: &[f64]) -> Vec<f64> {
    if frequencies == grid {
        return amplitudes.to_vec();
    }
    grid.iter()
        .map(|&f| {
            let k = frequencies.partition_point(|&x| x < f);
            if k < frequencies.len() && frequencies[k] == f {
                return amplitudes[k];
            }
            if k == 0 || k == frequencies.len() {
                return f64::NAN;
            }
            let (f0, f1) = (frequencies[k - 1], frequencies[k]);
            let w = (f - f0) / (f1 - f0);
            amplitudes[k - 1] + w * (amplitudes[k] - amplitudes[k - 1])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resampling_is_linear_and_exact_on_common_points() {
        let f = [0.0, 1.0, 2.0, 3.0];
        let a = [0.0, 10.0, 20.0, 0.0];
        assert_eq!(resample(&f, &a, &f), a);
        let r = resample(&f, &a, &[0.0, 0.5, 2.0, 2.75, 3.5]);
        assert_eq!(r[..4], [0.0, 5.0, 20.0, 5.0]);
        assert!(r[4].is_nan());
        assert!(resample(&f, &a, &[-1.0])[0].is_nan());
    }
}
