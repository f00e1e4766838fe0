//! Charts of recorded channels (see [`run_data`](super::run_data)): time traces and XY orbits,
//! with values shown in units that suit their size (µm rather than 1e-6 m).

use super::run_data::Channel;
use super::{Chart, Series};

/// Colours of the start and end marks of an orbit.
const START: [u8; 3] = [44, 160, 44];
const END: [u8; 3] = [214, 39, 40];

/// The factor and unit to show `values` (stored in `unit`) in: lengths and angles (`m`, `m/s`,
/// `rad`, …) go to µ… when every |value| is below 1e-3 and to m… below 1; angles of 0.01 rad
/// and more go to degrees; other units stay.
pub fn display_unit<'a>(unit: &str, values: impl IntoIterator<Item = &'a f64>) -> (f64, String) {
    let big = values.into_iter().filter(|v| v.is_finite()).fold(0.0f64, |a, v| a.max(v.abs()));
    // Lengths (`m`, `m/s`, `m/s^2`) and angles (`rad`, not the speed `rad/s`).
    let base = match unit {
        "rad" => "rad",
        u if u == "m" || u.starts_with("m/") => "m",
        _ => return (1.0, unit.to_string()),
    };
    let rest = &unit[base.len()..];
    // Angles of a degree or so and more (contact angles) read in degrees, as the ball plots
    // show them; small ones (tilts, misalignments) in mrad or µrad.
    if base == "rad" && big >= 1e-2 {
        return (180.0 / std::f64::consts::PI, "deg".to_string());
    }
    if big < 1e-3 {
        (1e6, format!("µ{base}{rest}"))
    } else if big < 1.0 {
        (1e3, format!("m{base}{rest}"))
    } else {
        (1.0, unit.to_string())
    }
}

/// `name (unit)`, or just the name for dimensionless values.
fn axis_label(name: &str, unit: &str) -> String {
    if unit.is_empty() || unit == "1" { name.to_string() } else { format!("{name} ({unit})") }
}

/// A time trace of `channel` over the samples `time[i]` (seconds), drawn against time in ms.
/// The chart's title is the channel name.
pub fn time_trace_chart(time: &[f64], channel: &Channel) -> Chart {
    let (k, unit) = display_unit(&channel.unit, &channel.values);
    let t_ms: Vec<f64> = time.iter().map(|t| t * 1e3).collect();
    let y: Vec<f64> = channel.values.iter().map(|v| v * k).collect();
    let last = channel.name.rsplit('.').next().unwrap_or(&channel.name);
    Chart::new(&channel.name, "time (ms)", &axis_label(last, &unit)).series(Series::line("", t_ms, y))
}

/// The orbit of (`x`, `y`) with its start (green) and end (red) marked. The two axes share one
/// scale when the channels share a unit (an orbit in µm is drawn round); `title` goes above.
pub fn orbit_chart(title: &str, x: &Channel, y: &Channel) -> Chart {
    let same = x.unit == y.unit;
    let (kx, ux) = display_unit(&x.unit, x.values.iter().chain(if same { &y.values[..] } else { &[] }));
    let (ky, uy) = if same { (kx, ux.clone()) } else { display_unit(&y.unit, &y.values) };
    let xs: Vec<f64> = x.values.iter().map(|v| v * kx).collect();
    let ys: Vec<f64> = y.values.iter().map(|v| v * ky).collect();
    let ends = |i: Option<usize>| i.map_or((Vec::new(), Vec::new()), |i| (vec![xs[i]], vec![ys[i]]));
    let (sx, sy) = ends(xs.iter().zip(&ys).position(|(a, b)| a.is_finite() && b.is_finite()));
    let (ex, ey) = ends(xs.iter().zip(&ys).rposition(|(a, b)| a.is_finite() && b.is_finite()));
    Chart::new(title, &axis_label(&x.name, &ux), &axis_label(&y.name, &uy))
        .series(Series::line("", xs.clone(), ys.clone()))
        .series(Series::points("start", sx, sy).color(START))
        .series(Series::points("end", ex, ey).color(END))
        .equal_aspect(same)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_scale_to_the_size_of_the_values() {
        assert_eq!(display_unit("m", &[2e-5, -3e-4]), (1e6, "µm".to_string()));
        assert_eq!(display_unit("m", &[0.02]), (1e3, "mm".to_string()));
        assert_eq!(display_unit("m", &[1.5, f64::NAN]), (1.0, "m".to_string()));
        assert_eq!(display_unit("m/s", &[1e-4]), (1e6, "µm/s".to_string()));
        assert_eq!(display_unit("rad", &[1e-5]), (1e6, "µrad".to_string()));
        assert_eq!(display_unit("rad", &[5e-3]), (1e3, "mrad".to_string()));
        // contact angles in degrees, as the ball plots (issue 15)
        assert_eq!(display_unit("rad", &[0.3, 0.35]), (180.0 / std::f64::consts::PI, "deg".to_string()));
        assert_eq!(display_unit("rad/s", &[1e-5]), (1.0, "rad/s".to_string()));
        assert_eq!(display_unit("N", &[1e-5]), (1.0, "N".to_string()));
        assert_eq!(display_unit("N m", &[1e-5]), (1.0, "N m".to_string()));
        assert_eq!(display_unit("mm", &[1e-5]), (1.0, "mm".to_string()));
    }

    #[test]
    fn orbit_marks_its_ends_and_shares_the_scale() {
        let ch =
            |name: &str, unit: &str, v: Vec<f64>| Channel { name: name.into(), unit: unit.into(), values: v };
        let x = ch("c.y", "m", vec![f64::NAN, 1e-5, 2e-5, 3e-5]);
        let y = ch("c.z", "m", vec![0.0, 1e-6, 2e-6, 3e-6]);
        let c = orbit_chart("orbit", &x, &y);
        assert!(c.equal_aspect);
        assert_eq!(c.x_label, "c.y (µm)");
        assert_eq!(c.y_label, "c.z (µm)");
        assert_eq!(c.series[1].x, vec![10.0]);
        assert_eq!(c.series[2].y, vec![3.0]);
        let f = ch("f", "N", vec![1.0, 2.0]);
        assert!(!orbit_chart("", &f, &ch("g", "m", vec![0.0, 1e-6])).equal_aspect);
    }
}
