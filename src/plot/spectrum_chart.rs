//! Amplitude spectra of recorded channels as charts (Hann window, mean removed, see
//! [`raceway_core::analysis::spectrum`]), with expected lines (1×, 2×, bearing frequencies,
//! natural frequencies) marked and labelled.
//!
//! ```no_run
//! use raceway::plot::run_data::RunData;
//! use raceway::plot::spectrum_chart::{Marker, spectrum_chart};
//! let run = RunData::open(std::path::Path::new("out/run"))?;
//! let y = run.channel("rotor.n5.u_y")?;
//! let marks = [Marker::new(90.0, "1×"), Marker::new(180.0, "2×")];
//! let s = spectrum_chart("spectrum of rotor.n5.u_y", 20_000.0, &[&y], &marks, Some(1000.0))?;
//! s.chart.save_png(std::path::Path::new("spectrum.png"), 1100, 420)?;
//! # Ok::<(), anyhow::Error>(())
//! ```

use super::channels::display_unit;
use super::run_data::Channel;
use super::{Chart, Series};
use raceway_core::analysis::spectrum::{Spectrum, SpectrumError, Window, amplitude_spectrum};

/// A vertical line to mark on a spectrum: a frequency (Hz) and its label.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Frequency (Hz).
    pub frequency: f64,
    /// Label written at the top of the line (`1×`, `f_VC left`).
    pub label: String,
}

impl Marker {
    /// A marker at `frequency` (Hz).
    pub fn new(frequency: f64, label: &str) -> Self {
        Marker { frequency, label: label.to_string() }
    }
}

/// A spectrum chart and the spectra it draws (in the channels' stored units, SI).
#[derive(Clone, Debug)]
pub struct SpectrumChart {
    pub chart: Chart,
    /// One spectrum per channel, in the order given.
    pub spectra: Vec<Spectrum>,
    /// Upper end of the frequency axis (Hz).
    pub f_max: f64,
    /// Bin width f_s / N (Hz).
    pub resolution: f64,
}

/// Dynamic range of the logarithmic amplitude axis: the lower end is this fraction of the
/// largest amplitude drawn.
const DYNAMIC_RANGE: f64 = 1e-5;

/// The one-sided Hann amplitude spectra (mean removed) of `channels`, sampled at `rate` (Hz),
/// as one chart with a logarithmic amplitude axis, the `markers` drawn as labelled vertical
/// lines. The frequency axis runs from 0 to `f_max` (Hz), at most the Nyquist frequency
/// (`None`: the Nyquist frequency). Amplitudes are shown in a unit that suits their size (µm
/// rather than m) when the channels share a unit; each series is labelled with the last part
/// of its channel name (`u_y`), or the whole name when those would clash.
///
/// # Errors
/// Those of [`amplitude_spectrum`] for any channel (fewer than 8 samples, a non-finite value,
/// a rate that is not positive).
pub fn spectrum_chart(
    title: &str,
    rate: f64,
    channels: &[&Channel],
    markers: &[Marker],
    f_max: Option<f64>,
) -> Result<SpectrumChart, SpectrumError> {
    let spectra: Vec<Spectrum> = channels
        .iter()
        .map(|c| amplitude_spectrum(&c.values, rate, Window::Hann, true))
        .collect::<Result<_, _>>()?;
    let nyquist = rate / 2.0;
    let f_max = f_max.filter(|f| *f > 0.0 && f.is_finite()).map_or(nyquist, |f| f.min(nyquist));
    let resolution = spectra.first().and_then(|s| s.frequencies.get(1).copied()).unwrap_or(nyquist);
    let same_unit = channels.windows(2).all(|w| w[0].unit == w[1].unit);
    let all: Vec<f64> = spectra.iter().flat_map(|s| s.amplitudes.iter().copied()).collect();
    let (k, unit) = match channels.first() {
        Some(c) if same_unit => display_unit(&c.unit, &all),
        _ => (1.0, String::new()),
    };
    let short: Vec<&str> = channels.iter().map(|c| c.name.rsplit('.').next().unwrap_or(&c.name)).collect();
    let clash = (1..short.len()).any(|i| short[..i].contains(&short[i]));
    let mut chart = Chart::new(
        title,
        "frequency (Hz)",
        &if unit.is_empty() || unit == "1" { "amplitude".to_string() } else { format!("amplitude ({unit})") },
    )
    .x_range(0.0, f_max);
    let mut top: f64 = 0.0;
    for ((c, s), name) in channels.iter().zip(&spectra).zip(short) {
        let label = if clash || channels.len() == 1 { c.name.as_str() } else { name };
        let label = if channels.len() == 1 { "" } else { label };
        let y: Vec<f64> = s.amplitudes.iter().map(|a| a * k).collect();
        top = s
            .frequencies
            .iter()
            .zip(&y)
            .filter(|(f, _)| **f <= f_max)
            .fold(top, |m, (_, a)| if a.is_finite() { m.max(*a) } else { m });
        chart = chart.series(Series::line(label, s.frequencies.clone(), y));
    }
    if top > 0.0 {
        chart = chart.log_y(true).y_range(top * DYNAMIC_RANGE, top * 2.0);
    }
    for m in markers {
        if m.frequency.is_finite() && m.frequency >= 0.0 {
            chart = chart.vline(m.frequency, &m.label);
        }
    }
    Ok(SpectrumChart { chart, spectra, f_max, resolution })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn tone(name: &str, f: f64, a: f64, rate: f64, n: usize) -> Channel {
        Channel {
            name: name.into(),
            unit: "m".into(),
            values: (0..n).map(|i| 1e-3 + a * (2.0 * PI * f * i as f64 / rate).sin()).collect(),
        }
    }

    #[test]
    fn marks_lines_and_scales_the_amplitude() {
        let (rate, n) = (1000.0, 1000);
        let y = tone("rotor.n5.u_y", 50.0, 2e-6, rate, n);
        let z = tone("rotor.n5.u_z", 120.0, 1e-6, rate, n);
        let s = spectrum_chart(
            "t",
            rate,
            &[&y, &z],
            &[Marker::new(50.0, "1×"), Marker::new(f64::NAN, "x")],
            None,
        )
        .unwrap();
        assert_eq!(s.spectra.len(), 2);
        assert_eq!(s.f_max, 500.0);
        assert_eq!(s.resolution, 1.0);
        assert_eq!(s.chart.y_label, "amplitude (µm)");
        assert_eq!(s.chart.vlines, vec![(50.0, "1×".to_string())]);
        assert_eq!(s.chart.series[0].label, "u_y");
        assert!(s.chart.log_y);
        let (lo, hi) = s.chart.y_range.unwrap();
        assert!((hi - 4.0).abs() < 1e-3 && (lo - 2e-5).abs() < 1e-7, "{lo} {hi}");
        // the peak reads 2 µm at 50 Hz
        let a = s.chart.series[0].y[50];
        assert!((a - 2.0).abs() < 1e-6, "{a}");
        s.chart.render_rgb(600, 300).unwrap();
        let s = spectrum_chart("t", rate, &[&y], &[], Some(100.0)).unwrap();
        assert_eq!(s.f_max, 100.0);
        assert_eq!(s.chart.series[0].label, "");
        let short = Channel { values: vec![0.0; 5], ..y };
        assert!(spectrum_chart("t", rate, &[&short], &[], None).is_err());
    }
}
