//! The waterfall picture: stacked spectra, frequency against speed. Each case's amplitude
//! spectrum is drawn as a line standing on its speed (y = speed + height × A / A_max), so lines
//! of constant order (1×, 2×: f = k n / 60) run diagonally through the peaks they cause and
//! resonances stay at one frequency. The frequency axis covers 2.5 orders of the top speed and
//! every line above 1 % of the tallest peak. With `--vary`, one panel per combination of the
//! varied values.

use crate::plot::channels::display_unit;
use crate::plot::{Chart, Series, save_grid_png};
use anyhow::Result;
use std::path::Path;

/// Line colour of the spectra, and of the order lines 1× and 2×.
const SPECTRUM: [u8; 3] = [31, 83, 180];
const ORDERS: [[u8; 3]; 2] = [[200, 40, 40], [230, 140, 20]];
/// The tallest peak of a panel rises this many speed steps above its base line.
const HEIGHT_STEPS: f64 = 2.5;
/// The frequency axis shows at least this many orders of the highest running speed, and
/// everything above `SIGNIFICANT` of the tallest peak with a quarter more room (up to Nyquist).
const ORDERS_SHOWN: f64 = 2.5;
const SIGNIFICANT: f64 = 0.01;
/// Panel size (pixels).
const PANEL: (u32, u32) = (1100, 800);

/// One panel: the rows (cases) of one combination of the varied values.
#[derive(Clone, Debug)]
pub struct Panel {
    /// `key=value, ...`, empty without `--vary`.
    pub title: String,
    /// Speed of each row (rpm), increasing.
    pub speeds_rpm: Vec<f64>,
    /// Amplitudes of each row on the common frequency grid (NaN where a case has none).
    pub rows: Vec<Vec<f64>>,
}

/// Draws the waterfall of `channel` (stored in `unit`) over the common `frequencies` (Hz).
pub fn save(path: &Path, channel: &str, unit: &str, frequencies: &[f64], panels: &[Panel]) -> Result<()> {
    let charts: Vec<Chart> = panels.iter().map(|p| chart(channel, unit, frequencies, p)).collect();
    let columns = if charts.len() > 1 { 2 } else { 1 };
    save_grid_png(path, &charts, columns, PANEL.0, PANEL.1)
}

fn chart(channel: &str, unit: &str, frequencies: &[f64], p: &Panel) -> Chart {
    let finite_max = |v: &[f64]| v.iter().copied().filter(|a| a.is_finite()).fold(0.0f64, f64::max);
    let a_max = p.rows.iter().map(|r| finite_max(r)).fold(0.0f64, f64::max);
    let (lo, hi) = (
        p.speeds_rpm.iter().copied().fold(f64::INFINITY, f64::min),
        p.speeds_rpm.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let step = if p.speeds_rpm.len() > 1 && hi > lo {
        (hi - lo) / (p.speeds_rpm.len() - 1) as f64
    } else {
        (0.1 * hi.abs()).max(1.0)
    };
    let height = HEIGHT_STEPS * step;
    let scale = if a_max > 0.0 { height / a_max } else { 0.0 };
    let nyquist = frequencies.last().copied().unwrap_or(1.0);
    let top_speed_hz = lo.abs().max(hi.abs()) / 60.0;
    let significant = p
        .rows
        .iter()
        .flat_map(|r| frequencies.iter().zip(r))
        .filter(|(_, a)| **a > SIGNIFICANT * a_max)
        .fold(0.0f64, |f, (x, _)| f.max(*x));
    let f_end = (1.25 * significant).max(ORDERS_SHOWN * top_speed_hz).min(nyquist);
    let f_end = if f_end > 0.0 { f_end } else { nyquist };
    let (k, shown_unit) = display_unit(unit, std::iter::once(&a_max));
    let mut title = format!(
        "Waterfall of {channel}: peak height {HEIGHT_STEPS} speed steps = {:.4} {shown_unit}",
        a_max * k
    );
    if !p.title.is_empty() {
        title = format!("{title} ({})", p.title);
    }
    let mut chart = Chart::new(&title, "frequency (Hz)", "speed (rpm), spectra stacked")
        .x_range(0.0, f_end.max(1e-9))
        .y_range(lo - 0.5 * step, hi + height + 0.5 * step);
    for (speed, row) in p.speeds_rpm.iter().zip(&p.rows) {
        let y: Vec<f64> = row.iter().map(|a| speed + a * scale).collect();
        chart = chart.series(Series::line("", frequencies.to_vec(), y).color(SPECTRUM));
    }
    for (k, color) in ORDERS.iter().enumerate() {
        let order = (k + 1) as f64;
        let f: Vec<f64> = [lo, hi].iter().map(|n| order * n / 60.0).collect();
        chart = chart.series(Series::dashed(&format!("{order}× speed"), f, vec![lo, hi]).color(*color));
    }
    chart
}
