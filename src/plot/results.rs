//! Pictures of the analyses' results objects, so that library users get the same plots as the
//! CLI: `use raceway::plot::SavePng; campbell_result.save_png(path)?`.

use super::{Chart, Series, save_grid_png};
use anyhow::Result;
use raceway_core::analysis::{CampbellResult, ModalResult, StaticResult, UnbalanceResponse, Whirl};
use std::path::Path;

/// A results object that draws itself as a PNG.
pub trait SavePng {
    /// Draw into `path`.
    fn save_png(&self, path: &Path) -> Result<()>;
}

/// Mode shapes as signed lateral amplitude along the shaft: √(|u_y|² + |u_z|²) at each node,
/// signed by the phase of its motion relative to the node that moves most (a whirling mode has
/// u_z = ∓i u_y, so a plot of real parts would show only one plane); axial modes show u_x.
pub fn mode_shape_charts(r: &ModalResult, modes: usize) -> Vec<Chart> {
    let x_mm: Vec<f64> = r.node_x.iter().map(|x| x * 1e3).collect();
    r.modes
        .iter()
        .take(modes)
        .enumerate()
        .map(|(k, m)| {
            let amp = |s: &[nalgebra::Complex<f64>; 5]| (s[1].norm_sqr() + s[2].norm_sqr()).sqrt();
            let reference =
                m.shape.iter().copied().max_by(|a, b| amp(a).total_cmp(&amp(b))).unwrap_or_default();
            let lateral: Vec<f64> = m
                .shape
                .iter()
                .map(|s| {
                    let proj = (s[1] * reference[1].conj() + s[2] * reference[2].conj()).re;
                    amp(s) * if proj < 0.0 { -1.0 } else { 1.0 }
                })
                .collect();
            let big = lateral.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(f64::MIN_POSITIVE);
            let lateral: Vec<f64> = lateral.iter().map(|v| v / big).collect();
            let axial: Vec<f64> = m.shape.iter().map(|s| s[0].re).collect();
            let title = format!(
                "mode {} — {:.2} Hz, ζ = {:.4}, {}",
                k + 1,
                m.frequency_hz,
                m.damping_ratio,
                m.whirl.as_str()
            );
            let (label, y) =
                if m.whirl == Whirl::Axial { ("axial u_x", axial) } else { ("lateral", lateral) };
            // zero on the axis: a near-constant shape (a rigid or axial mode) autoscaled to its
            // own range would look like a strongly bent one (0.984 to 1.000)
            let lo = y.iter().fold(0.0f64, |a, v| a.min(*v));
            let hi = y.iter().fold(0.0f64, |a, v| a.max(*v));
            let pad = 0.05 * (hi - lo).max(f64::MIN_POSITIVE);
            Chart::new(&title, "axial position (mm)", "normalised displacement")
                .line(label, x_mm.clone(), y)
                .y_range(lo - pad, hi + pad)
        })
        .collect()
}

impl SavePng for ModalResult {
    /// The first six mode shapes, two per row.
    fn save_png(&self, path: &Path) -> Result<()> {
        save_grid_png(path, &mode_shape_charts(self, 6), 2, 640, 380)
    }
}

/// The Campbell chart: each tracked mode, the order lines, the critical speeds.
pub fn campbell_chart(c: &CampbellResult, title: &str) -> Chart {
    let speeds = c.speeds_rpm.clone();
    let mut chart = Chart::new(title, "speed (rpm)", "frequency (Hz)");
    for m in 0..c.modes {
        let f: Vec<f64> =
            c.points.iter().map(|p| p.modes.get(m).map_or(f64::NAN, |md| md.frequency_hz)).collect();
        let whirl =
            c.points.iter().filter_map(|p| p.modes.get(m)).map(|md| md.whirl).find(|w| *w != Whirl::Mixed);
        let label = format!("mode {} ({})", m + 1, whirl.map_or("mixed", |w| w.as_str()));
        chart = chart.series(Series::line(&label, speeds.clone(), f));
    }
    let fmax = c
        .points
        .iter()
        .flat_map(|p| p.modes.iter().take(c.modes))
        .map(|m| m.frequency_hz)
        .fold(0.0, f64::max);
    for &k in &c.orders {
        let line: Vec<f64> = speeds.iter().map(|s| k * s / 60.0).collect();
        chart = chart.series(Series::dashed(&format!("{k}×"), speeds.clone(), line).color([0, 0, 0]));
    }
    for cr in &c.criticals {
        chart = chart.vline(cr.speed_rpm, &format!("{:.0} rpm", cr.speed_rpm));
    }
    chart.y_range(0.0, fmax.max(1.0) * 1.05)
}

impl SavePng for CampbellResult {
    fn save_png(&self, path: &Path) -> Result<()> {
        campbell_chart(self, "Campbell diagram").save_png(path, 1100, 700)
    }
}

impl SavePng for UnbalanceResponse {
    /// Amplitude (log scale) over phase.
    fn save_png(&self, path: &Path) -> Result<()> {
        let speeds = self.speeds_rpm.clone();
        let y: Vec<f64> = self.y.iter().map(|c| c.norm() * 1e6).collect();
        let z: Vec<f64> = self.z.iter().map(|c| c.norm() * 1e6).collect();
        let amp =
            Chart::new(&format!("unbalance response at {}", self.node), "speed (rpm)", "amplitude (µm)")
                .line("u_y", speeds.clone(), y)
                .dashed("u_z", speeds.clone(), z)
                .log_y(true);
        let py: Vec<f64> = self.y.iter().map(|c| c.arg().to_degrees()).collect();
        let pz: Vec<f64> = self.z.iter().map(|c| c.arg().to_degrees()).collect();
        let phase = Chart::new("phase (relative to the unbalance)", "speed (rpm)", "phase (deg)")
            .line("u_y", speeds.clone(), py)
            .dashed("u_z", speeds, pz)
            .y_range(-180.0, 180.0);
        save_grid_png(path, &[amp, phase], 1, 1000, 420)
    }
}

impl SavePng for StaticResult {
    fn save_png(&self, path: &Path) -> Result<()> {
        let x: Vec<f64> = self.x.iter().map(|v| v * 1e3).collect();
        Chart::new("static deflection", "axial position (mm)", "displacement (µm)")
            .line("u_y", x.clone(), self.displacement.iter().map(|d| d[1] * 1e6).collect::<Vec<_>>())
            .line("u_z", x, self.displacement.iter().map(|d| d[2] * 1e6).collect::<Vec<_>>())
            .save_png(path, 1000, 500)
    }
}
