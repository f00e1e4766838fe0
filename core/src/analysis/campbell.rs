//! Campbell diagram: modes over a speed range, and the critical speeds where a forward-whirl
//! mode's frequency crosses an excitation order (1× by default): f_i(Ω) = k·Ω/2π, found by
//! linear interpolation between neighbouring speeds. Backward-whirl crossings are listed apart
//! (an isotropic rotor's unbalance does not excite them), and so are axial ones.
//!
//! Heavily damped crossings are not critical speeds: each crossing carries the damping ratio ζ
//! of its mode there, and one with ζ ≥ [`MAX_CRITICAL_DAMPING_RATIO`] (0.5) is listed apart as
//! damped. At ζ = 0.5 the amplification factor Q = 1/(2ζ) of the resonance is 1 (the response
//! there is no larger than the quasi-static response to the same force), and above ζ = 1/√2 a
//! single mode's forced response has no peak at all; a rigid-body mode on soft, damped supports
//! reaches ζ ≈ 1 and crosses 1× at a few tens of rpm. API 684 is stricter
//! (amplification factor below 2.5, ζ > 0.2, counts as critically damped); the limit here
//! keeps those so that a reader sees them, with their ζ, and applies the rule of their code.

use super::linear::AnalysisError;
use super::modal::{ModalResult, Whirl, modal};
use crate::model::Model;
use serde::Serialize;
use std::f64::consts::PI;

/// A crossing of a mode with an order line.
#[derive(Clone, Debug, Serialize)]
pub struct Critical {
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Frequency there (Hz).
    pub frequency_hz: f64,
    /// Mode index (1-based, by frequency).
    pub mode: usize,
    /// Order k of the line f = kΩ/2π.
    pub order: f64,
    /// Whirl of the mode there.
    pub whirl: Whirl,
    /// Damping ratio of the mode there (interpolated like the frequency).
    pub damping_ratio: f64,
}

/// Crossings of modes at least this damped are not critical speeds (see the module notes).
pub const MAX_CRITICAL_DAMPING_RATIO: f64 = 0.5;

/// The Campbell diagram.
#[derive(Clone, Debug)]
pub struct CampbellResult {
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// Modal results at each speed.
    pub points: Vec<ModalResult>,
    /// Number of modes tracked (by frequency rank).
    pub modes: usize,
    /// Orders.
    pub orders: Vec<f64>,
    /// Forward-whirl crossings with a damping ratio below `max_damping_ratio`: the critical speeds.
    pub criticals: Vec<Critical>,
    /// Backward crossings (below the damping limit).
    pub backward: Vec<Critical>,
    /// Axial (and unlabelled) crossings (below the damping limit).
    pub other: Vec<Critical>,
    /// Crossings of any whirl whose damping ratio is at least `max_damping_ratio`.
    pub damped: Vec<Critical>,
    /// The damping limit the crossings were sorted by.
    pub max_damping_ratio: f64,
}

/// Run modal analyses at each speed (rpm) and find crossings with `orders`; crossings with a
/// damping ratio of [`MAX_CRITICAL_DAMPING_RATIO`] or more go to `damped`.
pub fn campbell(
    model: &mut Model,
    speeds_rpm: &[f64],
    modes: usize,
    orders: &[f64],
) -> Result<CampbellResult, AnalysisError> {
    campbell_with_damping_limit(model, speeds_rpm, modes, orders, MAX_CRITICAL_DAMPING_RATIO)
}

/// [`campbell`] with crossings of damping ratio ≥ `max_damping_ratio` listed apart as damped
/// (1 or more keeps every crossing: oscillating modes have ζ < 1).
pub fn campbell_with_damping_limit(
    model: &mut Model,
    speeds_rpm: &[f64],
    modes: usize,
    orders: &[f64],
    max_damping_ratio: f64,
) -> Result<CampbellResult, AnalysisError> {
    let mut points = Vec::with_capacity(speeds_rpm.len());
    for &rpm in speeds_rpm {
        let mut p = modal(model, rpm * PI / 30.0)?;
        p.speed_rpm = rpm;
        points.push(p);
    }
    let mut criticals = Vec::new();
    let mut backward = Vec::new();
    let mut other = Vec::new();
    let mut damped = Vec::new();
    for &order in orders {
        for m in 0..modes {
            for w in points.windows(2) {
                let (Some(a), Some(b)) = (w[0].modes.get(m), w[1].modes.get(m)) else { continue };
                let ga = a.frequency_hz - order * w[0].speed_rpm / 60.0;
                let gb = b.frequency_hz - order * w[1].speed_rpm / 60.0;
                // a crossing: a sign change, or the line touched exactly at the later speed
                let crosses = ga != 0.0 && (gb == 0.0 || ga.signum() != gb.signum());
                if !crosses {
                    continue;
                }
                let s = ga / (ga - gb);
                let rpm = w[0].speed_rpm + s * (w[1].speed_rpm - w[0].speed_rpm);
                let c = Critical {
                    speed_rpm: rpm,
                    frequency_hz: a.frequency_hz + s * (b.frequency_hz - a.frequency_hz),
                    mode: m + 1,
                    order,
                    // the label of the nearer end, unless that end is unlabelled (standstill)
                    whirl: match (a.whirl, b.whirl) {
                        (Whirl::Mixed, w) | (w, Whirl::Mixed) => w,
                        _ if s < 0.5 => a.whirl,
                        _ => b.whirl,
                    },
                    damping_ratio: a.damping_ratio + s * (b.damping_ratio - a.damping_ratio),
                };
                if c.damping_ratio >= max_damping_ratio {
                    damped.push(c);
                    continue;
                }
                match c.whirl {
                    Whirl::Forward => criticals.push(c),
                    Whirl::Backward => backward.push(c),
                    Whirl::Axial | Whirl::Mixed => other.push(c),
                }
            }
        }
    }
    criticals.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    backward.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    other.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    damped.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    Ok(CampbellResult {
        speeds_rpm: speeds_rpm.to_vec(),
        points,
        modes,
        orders: orders.to_vec(),
        criticals,
        backward,
        other,
        damped,
        max_damping_ratio,
    })
}

impl CampbellResult {
    /// `campbell.csv`: speed, then frequency, damping ratio and whirl of each mode.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("speed_rpm");
        for m in 1..=self.modes {
            s.push_str(&format!(",mode{m}_hz,mode{m}_damping_ratio,mode{m}_whirl"));
        }
        s.push('\n');
        for p in &self.points {
            s.push_str(&format!("{}", p.speed_rpm));
            for m in 0..self.modes {
                match p.modes.get(m) {
                    Some(md) => s.push_str(&format!(
                        ",{},{},{}",
                        md.frequency_hz,
                        md.damping_ratio,
                        md.whirl.as_str()
                    )),
                    None => s.push_str(",,,"),
                }
            }
            s.push('\n');
        }
        s
    }

    /// `criticals.json`: `{"critical_speeds_rpm": [...], ...details}`; every crossing with its
    /// speed, frequency, mode, order, whirl and damping ratio.
    pub fn criticals_json(&self) -> serde_json::Value {
        serde_json::json!({
            "critical_speeds_rpm": self.criticals.iter().map(|c| c.speed_rpm).collect::<Vec<_>>(),
            "orders": self.orders,
            "max_damping_ratio": self.max_damping_ratio,
            "crossings": self.criticals,
            "backward_crossings": self.backward,
            "axial_or_unlabelled_crossings": self.other,
            "damped_crossings": self.damped,
        })
    }
}
