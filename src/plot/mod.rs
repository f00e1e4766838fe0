//! Plots: line and scatter charts written as PNG or SVG, for the commands that draw Campbell
//! diagrams, unbalance responses, mode shapes, static deflection, orbits and spectra.
//!
//! A [`Chart`] is built with a builder and saved with [`Chart::save_png`] or
//! [`Chart::save_svg`]; [`save_grid_png`] puts several charts in one image as panels.
//! [`run_data::RunData`] reads a run directory back, and [`channels`] draws its channels as time
//! traces and orbits (`raceway plot`); [`rotor_model`] draws a scene's rotor to scale.
//!
//! ```no_run
//! use raceway::plot::Chart;
//! let speed = vec![0.0, 1000.0, 2000.0, 3000.0];
//! let f1 = vec![50.0, 49.0, 48.5, 48.0];
//! Chart::new("Campbell diagram", "speed (rpm)", "frequency (Hz)")
//!     .line("mode 1 (BW)", speed.clone(), f1)
//!     .dashed("1×", speed.clone(), speed.iter().map(|n| n / 60.0).collect::<Vec<_>>())
//!     .vline(2880.0, "2880 rpm")
//!     .save_png(std::path::Path::new("campbell.png"), 1200, 800)?;
//! # Ok::<(), anyhow::Error>(())
//! ```
//!
//! Data are drawn as given: NaN (or infinite) values break a line into pieces, and on a
//! logarithmic axis non-positive values are skipped the same way. Axis ranges are automatic
//! (the finite data and the marker lines, plus a little padding) unless set. Text is drawn with
//! the DejaVu Sans font embedded in the binary, so no system font is needed; SVG files name the
//! generic `sans-serif` family and leave the font to the viewer.

mod axis;
pub mod channels;
mod font;
mod render;
pub mod results;
pub mod rotor_model;
pub mod run_data;
pub mod spectrum_chart;

pub use results::SavePng;

use std::path::Path;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{Context, Result, anyhow, bail};
use plotters::prelude::*;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Style {
    /// A solid line through the points.
    #[default]
    Line,
    /// A dashed line through the points.
    Dashed,
    /// A marker at each point, no line.
    Points,
}

/// One data series: points (x[i], y[i]) drawn in one colour with one label.
///
/// NaN or infinite values (and non-positive y on a log axis) are not drawn and break the line.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// Abscissae, as many as `y`.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    pub style: Style,
    /// RGB colour; `None` takes the next colour of the palette.
    pub color: Option<[u8; 3]>,
}

impl Series {
    /// A series drawn as `style`, coloured from the palette.
    pub fn new(label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>, style: Style) -> Self {
        Series { label: label.to_string(), x: x.into(), y: y.into(), style, color: None }
    }

    /// A solid line.
    pub fn line(label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>) -> Self {
        Self::new(label, x, y, Style::Line)
    }

    /// A dashed line.
    pub fn dashed(label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>) -> Self {
        Self::new(label, x, y, Style::Dashed)
    }

    /// Markers only.
    pub fn points(label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>) -> Self {
        Self::new(label, x, y, Style::Points)
    }

    /// Sets a fixed colour (for example black for a reference line) instead of the palette's.
    pub fn color(mut self, rgb: [u8; 3]) -> Self {
        self.color = Some(rgb);
        self
    }
}

/// A 2-D chart: series, marker lines, axis labels (with their units) and a title.
///
/// The legend lists the series with a non-empty label and is left out when there are none. It
/// goes in the corner of the plot area where it covers no data, or to the right of the plot
/// when every corner is taken and there is room.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Chart {
    /// Title above the plot; empty for none.
    pub title: String,
    /// Axis labels, with their units (`speed (rpm)`); empty for none.
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Vertical marker lines (x, label): critical speeds, expected spectrum lines.
    pub vlines: Vec<(f64, String)>,
    /// Horizontal marker lines (y, label): limits, reference levels.
    pub hlines: Vec<(f64, String)>,
    /// Logarithmic y axis (non-positive y values are skipped).
    pub log_y: bool,
    /// Fixed x range; `None` fits the data.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range; `None` fits the data (those inside `x_range` when it is set).
    pub y_range: Option<(f64, f64)>,
    /// Equal scaling: one unit spans as many pixels along x as along y (orbits), the ranges
    /// (automatic or fixed) widened about their centres to fill the plot. Ignored on a log axis.
    pub equal_aspect: bool,
}

impl Chart {
    /// An empty chart with a title and axis labels (put the unit in the label: `speed (rpm)`).
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Chart {
            title: title.to_string(),
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            ..Chart::default()
        }
    }

    /// Adds a series.
    pub fn series(mut self, s: Series) -> Self {
        self.series.push(s);
        self
    }

    /// Adds a solid line.
    pub fn line(self, label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>) -> Self {
        self.series(Series::line(label, x, y))
    }

    /// Adds a dashed line.
    pub fn dashed(self, label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>) -> Self {
        self.series(Series::dashed(label, x, y))
    }

    /// Adds markers without a line.
    pub fn points(self, label: &str, x: impl Into<Vec<f64>>, y: impl Into<Vec<f64>>) -> Self {
        self.series(Series::points(label, x, y))
    }

    /// Adds a vertical marker line at `x`, its label (if any) written near the top of the plot.
    /// A line at the x of an earlier one (within 1e-9 relative: two identical bearings' f_VC) is
    /// drawn once, labelled with both (`f_VC left = f_VC right`), so one label does not hide the other.
    pub fn vline(mut self, x: f64, label: &str) -> Self {
        let same = |x0: f64| (x0 - x).abs() <= 1e-9 * x0.abs().max(x.abs());
        match self.vlines.iter_mut().find(|(x0, _)| same(*x0)) {
            Some((_, l)) if label.is_empty() || l.split(" = ").any(|p| p == label) => {}
            Some((_, l)) if l.is_empty() => *l = label.to_string(),
            Some((_, l)) => *l = format!("{l} = {label}"),
            None => self.vlines.push((x, label.to_string())),
        }
        self
    }

    /// Adds a horizontal marker line at `y`, its label (if any) written at the right end.
    pub fn hline(mut self, y: f64, label: &str) -> Self {
        self.hlines.push((y, label.to_string()));
        self
    }

    /// Sets a logarithmic (or linear) y axis.
    pub fn log_y(mut self, log: bool) -> Self {
        self.log_y = log;
        self
    }

    /// Fixes the x range (ends in either order). Data outside are clipped.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixes the y range (ends in either order). On a log axis a non-positive lower end is
    /// replaced by the automatic one.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// Sets equal scaling of the two axes (see [`equal_aspect`](Self::equal_aspect)).
    pub fn equal_aspect(mut self, equal: bool) -> Self {
        self.equal_aspect = equal;
        self
    }

    /// Writes the chart as a PNG of `width` × `height` pixels.
    ///
    /// The file is written under a temporary name and renamed, so a failed write leaves no
    /// partial image. Fails (with the path in the message) when the chart is inconsistent (a
    /// series whose x and y differ in length, a non-finite range), the size is unusable, or the
    /// file cannot be written.
    pub fn save_png(&self, path: &Path, width: u32, height: u32) -> Result<()> {
        let image = self.render_rgb(width, height).with_context(|| plot_failed(path))?;
        write_png(path, &image, width, height)
    }

    /// Writes the chart as an SVG of `width` × `height` pixels (errors as for
    /// [`save_png`](Self::save_png)).
    pub fn save_svg(&self, path: &Path, width: u32, height: u32) -> Result<()> {
        let svg = self.render_svg(width, height).with_context(|| plot_failed(path))?;
        std::fs::write(path, svg).with_context(|| format!("cannot write plot {}", path.display()))
    }

    /// The chart as an SVG document.
    pub fn render_svg(&self, width: u32, height: u32) -> Result<String> {
        check_size(width, height)?;
        register_font()?;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
            render::render(&root, self, &render::SVG_TEXT, 1)?;
            root.present().map_err(render::drawing_error)?;
        }
        Ok(svg)
    }

    /// The chart as RGB pixels (3 bytes a pixel, rows from the top).
    pub fn render_rgb(&self, width: u32, height: u32) -> Result<Vec<u8>> {
        render_panels_rgb(std::slice::from_ref(self), 1, width, height)
    }
}

/// Writes several charts in one PNG, as panels of `panel_width` × `panel_height` pixels in rows
/// of `columns` (the last row may be partly empty), for example the first six mode shapes.
pub fn save_grid_png(
    path: &Path,
    charts: &[Chart],
    columns: usize,
    panel_width: u32,
    panel_height: u32,
) -> Result<()> {
    let (width, height) =
        grid_size(charts.len(), columns, panel_width, panel_height).with_context(|| plot_failed(path))?;
    let image =
        render_panels_rgb(charts, columns, panel_width, panel_height).with_context(|| plot_failed(path))?;
    write_png(path, &image, width, height)
}

fn plot_failed(path: &Path) -> String {
    format!("cannot draw plot {}", path.display())
}

/// Largest image side, and largest image, in pixels.
const MAX_SIDE: u32 = 16384;
const MAX_PIXELS: u64 = 64_000_000;

fn check_size(width: u32, height: u32) -> Result<()> {
    if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
        bail!("image size {width}×{height} is outside 1…{MAX_SIDE} pixels a side");
    }
    if u64::from(width) * u64::from(height) > MAX_PIXELS {
        bail!("image size {width}×{height} is more than {MAX_PIXELS} pixels");
    }
    Ok(())
}

/// Size of a grid image, checked.
fn grid_size(n: usize, columns: usize, panel_width: u32, panel_height: u32) -> Result<(u32, u32)> {
    if n == 0 {
        bail!("no charts to draw");
    }
    if columns == 0 {
        bail!("a grid needs at least one column");
    }
    let columns = columns.min(n);
    let rows = n.div_ceil(columns);
    let width = u64::from(panel_width) * columns as u64;
    let height = u64::from(panel_height) * rows as u64;
    if width > u64::from(MAX_SIDE) || height > u64::from(MAX_SIDE) {
        bail!("grid image size {width}×{height} is more than {MAX_SIDE} pixels a side");
    }
    check_size(width as u32, height as u32)?;
    Ok((width as u32, height as u32))
}

/// Supersampling of bitmaps: charts are drawn at this many times the size and reduced, which
/// smooths lines (plotters draws them without anti-aliasing). Images of more than
/// `SUPERSAMPLE_MAX_PIXELS` are drawn directly.
const SUPERSAMPLE: u32 = 2;
const SUPERSAMPLE_MAX_PIXELS: u64 = 16_000_000;

/// Charts as panels of one RGB image.
fn render_panels_rgb(
    charts: &[Chart],
    columns: usize,
    panel_width: u32,
    panel_height: u32,
) -> Result<Vec<u8>> {
    let (width, height) = grid_size(charts.len(), columns, panel_width, panel_height)?;
    register_font()?;
    let columns = columns.min(charts.len());
    let rows = charts.len().div_ceil(columns);
    let ss = if u64::from(width) * u64::from(height) <= SUPERSAMPLE_MAX_PIXELS { SUPERSAMPLE } else { 1 };
    let (big_w, big_h) = (width * ss, height * ss);
    let mut big = vec![255u8; big_w as usize * big_h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut big, (big_w, big_h)).into_drawing_area();
        let panels = root.split_evenly((rows, columns));
        for (i, (chart, panel)) in charts.iter().zip(&panels).enumerate() {
            render::render(panel, chart, &render::BITMAP_TEXT, ss).with_context(|| {
                if charts.len() > 1 { format!("panel {} ({:?})", i + 1, chart.title) } else { String::new() }
            })?;
        }
        root.present().map_err(render::drawing_error)?;
    }
    Ok(downsample(&big, big_w as usize, big_h as usize, ss as usize))
}

/// Averages `ss` × `ss` blocks of an RGB image.
fn downsample(big: &[u8], big_w: usize, big_h: usize, ss: usize) -> Vec<u8> {
    let (w, h) = (big_w / ss, big_h / ss);
    let mut out = vec![0u8; w * h * 3];
    let n = (ss * ss) as u32;
    for y in 0..h {
        for x in 0..w {
            let mut sum = [0u32; 3];
            for dy in 0..ss {
                let row = (y * ss + dy) * big_w;
                for dx in 0..ss {
                    let i = (row + x * ss + dx) * 3;
                    for (s, v) in sum.iter_mut().zip(&big[i..i + 3]) {
                        *s += u32::from(*v);
                    }
                }
            }
            let o = (y * w + x) * 3;
            for (d, s) in out[o..o + 3].iter_mut().zip(sum) {
                *d = ((s + n / 2) / n) as u8;
            }
        }
    }
    out
}

/// Writes RGB pixels as a PNG: encoded to a temporary `.png` beside the target, then renamed.
fn write_png(path: &Path, rgb: &[u8], width: u32, height: u32) -> Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name =
        path.file_name().ok_or_else(|| anyhow!("cannot write plot {}: not a file name", path.display()))?;
    let tmp = path.with_file_name(format!(
        ".{}.{}-{}.tmp.png",
        name.to_string_lossy(),
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let written = (|| -> Result<()> {
        let mut backend = BitMapBackend::new(&tmp, (width, height));
        backend.blit_bitmap((0, 0), (width, height), rgb).map_err(|e| anyhow!("{e}"))?;
        backend.present().map_err(|e| anyhow!("{e}"))?;
        drop(backend);
        std::fs::rename(&tmp, path)?;
        Ok(())
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written.with_context(|| format!("cannot write plot {}", path.display()))
}

/// The embedded font, registered once with plotters as `sans-serif`.
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

fn register_font() -> Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_ok());
    if ok { Ok(()) } else { Err(anyhow!("the embedded font DejaVuSans.ttf cannot be read")) }
}

#[cfg(test)]
mod tests;
