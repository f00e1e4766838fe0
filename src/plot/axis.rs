//! Axis ranges, tick positions and tick labels.
//!
//! Everything here works in *axis coordinates*: the value itself on a linear axis, its base-10
//! logarithm on a logarithmic one. Nothing here draws; the renderer asks for ticks with a
//! predicate that says whether a candidate set of labels fits in the pixels it has.

/// Largest number of ticks any axis gets, whatever its length.
const MAX_TICKS: usize = 12;

/// Fraction of the data span added on each side of an automatic range.
const PAD: f64 = 0.03;

/// One tick: where it is (axis coordinate) and what it says.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tick {
    pub pos: f64,
    pub label: String,
}

/// The ticks of one axis: labelled major ticks, unlabelled minor grid positions and, for
/// linear axes in scientific notation, the common factor (`×10⁻⁶`) printed once beside the axis.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Ticks {
    pub major: Vec<Tick>,
    pub minor: Vec<f64>,
    pub multiplier: Option<String>,
}

/// Maps a value to its axis coordinate: `None` for values that cannot be shown (NaN, infinite,
/// and non-positive on a log axis).
pub(crate) fn to_axis(v: f64, log: bool) -> Option<f64> {
    if !v.is_finite() {
        return None;
    }
    if log { if v > 0.0 { Some(v.log10()) } else { None } } else { Some(v) }
}

/// The range of an axis in axis coordinates.
///
/// `user` is an explicit range in data units; `values` are all the data that should be visible.
/// An explicit range is used as given (its ends ordered; a non-positive lower end on a log axis is
/// replaced by the automatic one); otherwise the range spans the finite (and, on a log axis,
/// positive) values plus a small padding, without padding past zero when the data start or end
/// exactly there. Constant data get a range around the value; no data at all give (0, 1)
/// (1 to 10 on a log axis).
pub(crate) fn axis_range(
    values: impl Iterator<Item = f64>,
    log: bool,
    user: Option<(f64, f64)>,
) -> Result<(f64, f64), String> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut data_lo = f64::INFINITY;
    let mut data_hi = f64::NEG_INFINITY;
    for v in values {
        if let Some(a) = to_axis(v, log) {
            lo = lo.min(a);
            hi = hi.max(a);
            data_lo = data_lo.min(v);
            data_hi = data_hi.max(v);
        }
    }
    let auto = if lo > hi {
        (0.0, 1.0)
    } else if lo == hi {
        widen(lo, log)
    } else {
        let pad = PAD * (hi - lo);
        // A linear axis whose data start (or end) exactly at zero keeps zero as its edge.
        let lo_pad = if !log && data_lo == 0.0 { 0.0 } else { pad };
        let hi_pad = if !log && data_hi == 0.0 { 0.0 } else { pad };
        (lo - lo_pad, hi + hi_pad)
    };
    let Some((a, b)) = user else {
        return Ok(auto);
    };
    if !a.is_finite() || !b.is_finite() {
        return Err(format!("axis range ({a}, {b}) is not finite"));
    }
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    let (lo, hi) = if log {
        if b <= 0.0 {
            return Err(format!("axis range ({a}, {b}) has no positive values for a log scale"));
        }
        let hi = b.log10();
        let lo = if a > 0.0 { a.log10() } else { auto.0.min(hi - 1.0) };
        (lo, hi)
    } else {
        (a, b)
    };
    Ok(if lo == hi { widen(lo, log) } else { (lo, hi) })
}

/// A range around a single value (axis coordinates).
fn widen(v: f64, log: bool) -> (f64, f64) {
    if log {
        (v - 0.5, v + 0.5)
    } else if v == 0.0 {
        (-1.0, 1.0)
    } else {
        let d = 0.1 * v.abs();
        (v - d, v + d)
    }
}

/// Ticks of a linear axis over `[lo, hi]`: the densest "nice" step (1, 2 or 5 × 10ⁿ) that gives at
/// most `max_count` ticks and whose labels `fits` accepts. `fits` gets the positions and labels
/// of a candidate.
pub(crate) fn linear_ticks(lo: f64, hi: f64, max_count: usize, fits: &dyn Fn(&[Tick]) -> bool) -> Ticks {
    let max_count = max_count.clamp(2, MAX_TICKS);
    let span = hi - lo;
    if !span.is_finite() || span <= 0.0 {
        return Ticks::default();
    }
    let mut exp = (span / max_count as f64).log10().floor() as i32;
    let mut last: Option<Ticks> = None;
    for _ in 0..12 {
        for mant in [1.0, 2.0, 5.0] {
            let step = mant * 10f64.powi(exp);
            let Some(positions) = multiples(lo, hi, step) else { continue };
            if positions.len() > max_count {
                continue;
            }
            let ticks = label_linear(&positions, step);
            if positions.len() < 2 {
                // Steps only get coarser from here: keep the best we have.
                return last.unwrap_or(ticks);
            }
            if fits(&ticks.major) {
                return ticks;
            }
            last = Some(ticks);
        }
        exp += 1;
    }
    last.unwrap_or_default()
}

/// The multiples of `step` inside `[lo, hi]` (with a little tolerance), zero snapped to zero.
/// `None` when there would be more than a thousand.
fn multiples(lo: f64, hi: f64, step: f64) -> Option<Vec<f64>> {
    let eps = 1e-9;
    let k0 = (lo / step - eps).ceil();
    let k1 = (hi / step + eps).floor();
    if (k1 - k0).is_nan() || k1 - k0 >= 1000.0 {
        return None;
    }
    let (k0, k1) = (k0 as i64, k1 as i64);
    Some((k0..=k1).map(|k| if k == 0 { 0.0 } else { k as f64 * step }).collect())
}

/// Labels of linear ticks spaced by `step`, with as many decimals as the step needs; very large
/// or very small values get a common `×10ⁿ` factor instead.
fn label_linear(positions: &[f64], step: f64) -> Ticks {
    let max_abs = positions.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let sci = max_abs >= 1e6 || (max_abs > 0.0 && max_abs < 1e-3);
    let (scale, multiplier) = if sci {
        let e = max_abs.log10().floor() as i32;
        (10f64.powi(e), Some(format!("×10{}", superscript(e))))
    } else {
        (1.0, None)
    };
    let decimals = decimals_for(step / scale);
    let major =
        positions.iter().map(|&p| Tick { pos: p, label: format_fixed(p / scale, decimals) }).collect();
    Ticks { major, minor: Vec::new(), multiplier }
}

/// How many decimals show a step of this size exactly (1, 2 or 5 × 10ⁿ).
fn decimals_for(step: f64) -> usize {
    let e = (step.log10() + 1e-9).floor() as i32;
    if e >= 0 { 0 } else { (-e).min(15) as usize }
}

/// `v` with `decimals` decimals, a true minus sign, and no negative zero.
pub(crate) fn format_fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        return s.trim_start_matches('-').to_string();
    }
    s.replace('-', "−")
}

/// An integer in Unicode superscript digits (`-6` → `⁻⁶`).
fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}

/// Ticks of a logarithmic axis over `[lo, hi]` (base-10 exponents).
///
/// Over several decades the ticks are powers of ten (every second or fifth one if they do not
/// fit), with the 2…9 multiples as minor grid lines; over about a decade or less they are the
/// 1-2-5 or 1…9 multiples, and failing that, linear ticks of the values.
pub(crate) fn log_ticks(lo: f64, hi: f64, max_count: usize, fits: &dyn Fn(&[Tick]) -> bool) -> Ticks {
    let max_count = max_count.clamp(2, MAX_TICKS);
    if !lo.is_finite() || !hi.is_finite() || hi <= lo {
        return Ticks::default();
    }
    let eps = 1e-9;
    let d0 = (lo - eps).ceil() as i32;
    let d1 = (hi + eps).floor() as i32;
    let decades = d1 - d0 + 1;
    let plain = d0 >= -3 && d1 <= 4;
    let label = |m: u32, e: i32| -> String {
        if plain {
            let v = m as f64 * 10f64.powi(e);
            format_fixed(v, if e < 0 { (-e) as usize } else { 0 })
        } else if m == 1 {
            format!("10{}", superscript(e))
        } else {
            format!("{m}×10{}", superscript(e))
        }
    };
    let in_range = |p: f64| p >= lo - eps && p <= hi + eps;
    // Multiples m × 10^e inside the range, for the given mantissas.
    let multiples_of = |mants: &[u32]| -> Vec<(u32, i32)> {
        let mut out = Vec::new();
        for e in (lo.floor() as i32)..=(hi.ceil() as i32) {
            for &m in mants {
                if in_range((m as f64).log10() + e as f64) {
                    out.push((m, e));
                }
            }
        }
        out
    };
    let to_ticks = |ms: &[(u32, i32)]| -> Vec<Tick> {
        ms.iter().map(|&(m, e)| Tick { pos: (m as f64).log10() + e as f64, label: label(m, e) }).collect()
    };
    let decade_ticks = || -> Ticks {
        let all_minor: Vec<f64> = multiples_of(&[2, 3, 4, 5, 6, 7, 8, 9])
            .into_iter()
            .map(|(m, e)| (m as f64).log10() + e as f64)
            .collect();
        for every in [1i64, 2, 3, 5, 10, 20, 50, 100] {
            let es: Vec<(u32, i32)> =
                (d0..=d1).filter(|e| (*e as i64).rem_euclid(every) == 0).map(|e| (1, e)).collect();
            if es.len() > max_count || (es.len() < 2 && every > 1) {
                continue;
            }
            let major = to_ticks(&es);
            if fits(&major) || es.len() <= 2 {
                let minor = if every == 1 && decades <= 8 {
                    all_minor
                } else {
                    (d0..=d1).filter(|e| !es.iter().any(|(_, x)| x == e)).map(|e| e as f64).collect()
                };
                return Ticks { major, minor, multiplier: None };
            }
        }
        Ticks { major: to_ticks(&[(1, d0), (1, d1)]), minor: Vec::new(), multiplier: None }
    };
    let minor_of = |mants: &[u32]| -> Vec<f64> {
        multiples_of(mants).into_iter().map(|(m, e)| (m as f64).log10() + e as f64).collect()
    };
    if hi - lo > 1.5 && decades >= 2 {
        return decade_ticks();
    }
    let ms = multiples_of(&[1, 2, 5]);
    if ms.len() >= 3 {
        let major = to_ticks(&ms);
        if ms.len() <= max_count && fits(&major) {
            return Ticks { major, minor: minor_of(&[3, 4, 6, 7, 8, 9]), multiplier: None };
        }
        if decades >= 2 {
            return decade_ticks();
        }
    } else {
        let ms = multiples_of(&[1, 2, 3, 4, 5, 6, 7, 8, 9]);
        let major = to_ticks(&ms);
        if ms.len() >= 2 && ms.len() <= max_count && fits(&major) {
            return Ticks { major, minor: Vec::new(), multiplier: None };
        }
    }
    // Less than a factor of about two: linear ticks of the values, placed on the log axis.
    let (a, b) = (10f64.powf(lo), 10f64.powf(hi));
    let lin = linear_ticks(a, b, max_count, &|t: &[Tick]| {
        let mapped: Vec<Tick> =
            t.iter().map(|t| Tick { pos: t.pos.log10(), label: t.label.clone() }).collect();
        fits(&mapped)
    });
    Ticks {
        major: lin
            .major
            .into_iter()
            .filter(|t| t.pos > 0.0)
            .map(|t| Tick { pos: t.pos.log10(), label: t.label })
            .collect(),
        minor: Vec::new(),
        multiplier: lin.multiplier,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(t: &Ticks) -> Vec<&str> {
        t.major.iter().map(|t| t.label.as_str()).collect()
    }

    #[test]
    fn linear_labels_have_no_float_noise() {
        let t = linear_ticks(0.0, 1.0, 11, &|_| true);
        assert_eq!(labels(&t), ["0.0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1.0"]);
        let t = linear_ticks(-0.35, 0.35, 8, &|_| true);
        assert_eq!(labels(&t), ["−0.3", "−0.2", "−0.1", "0.0", "0.1", "0.2", "0.3"]);
        let t = linear_ticks(0.0, 30000.0, 7, &|_| true);
        assert_eq!(labels(&t), ["0", "5000", "10000", "15000", "20000", "25000", "30000"]);
    }

    #[test]
    fn tiny_and_huge_values_get_a_common_factor() {
        let t = linear_ticks(0.0, 3e-6, 4, &|_| true);
        assert_eq!(labels(&t), ["0", "1", "2", "3"]);
        assert_eq!(t.multiplier.as_deref(), Some("×10⁻⁶"));
        let t = linear_ticks(0.0, 2.5e7, 6, &|_| true);
        assert_eq!(labels(&t), ["0.0", "0.5", "1.0", "1.5", "2.0", "2.5"]);
        assert_eq!(t.multiplier.as_deref(), Some("×10⁷"));
    }

    #[test]
    fn fits_predicate_coarsens_the_step() {
        let t = linear_ticks(0.0, 10.0, 12, &|t| t.len() <= 3);
        assert_eq!(labels(&t), ["0", "5", "10"]);
    }

    #[test]
    fn ranges_handle_degenerate_data() {
        assert_eq!(axis_range([2.0, 2.0].into_iter(), false, None), Ok((1.8, 2.2)));
        assert_eq!(axis_range([0.0].into_iter(), false, None), Ok((-1.0, 1.0)));
        assert_eq!(axis_range([f64::NAN, f64::INFINITY].into_iter(), false, None), Ok((0.0, 1.0)));
        assert_eq!(axis_range([0.0, -1.0, 10.0].into_iter(), true, None), Ok((0.5, 1.5)));
        let (lo, hi) = axis_range([0.0, 10.0, f64::NAN].into_iter(), false, None).unwrap();
        assert_eq!(lo, 0.0);
        assert!((hi - 10.3).abs() < 1e-12);
        assert_eq!(axis_range([1.0].into_iter(), false, Some((5.0, 3.0))), Ok((3.0, 5.0)));
        assert!(axis_range([1.0].into_iter(), false, Some((f64::NAN, 3.0))).is_err());
        assert_eq!(axis_range([1.0].into_iter(), true, Some((0.0, 100.0))), Ok((-0.5, 2.0)));
    }

    #[test]
    fn log_ticks_over_decades_and_within_one() {
        let t = log_ticks(-6.2, -1.9, 10, &|_| true);
        assert_eq!(labels(&t), ["10⁻⁶", "10⁻⁵", "10⁻⁴", "10⁻³", "10⁻²"]);
        assert!(t.minor.len() > 20);
        let t = log_ticks(-1.0, 2.0, 10, &|_| true);
        assert_eq!(labels(&t), ["0.1", "1", "10", "100"]);
        let t = log_ticks(0.0, 1.0, 10, &|_| true);
        assert_eq!(labels(&t), ["1", "2", "5", "10"]);
        let t = log_ticks(3.0f64.log10(), 4.0f64.log10(), 10, &|_| true);
        assert!(t.major.len() >= 2, "{t:?}");
        let t = log_ticks(-20.0, 20.0, 6, &|_| true);
        assert!(t.major.len() <= 6 && t.major.len() >= 2, "{t:?}");
    }
}
