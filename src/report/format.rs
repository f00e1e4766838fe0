//! Small formatting and statistics helpers of the report.

use super::html::Block;
use crate::plot::channels::display_unit;
use crate::plot::run_data::Channel;

/// Min and max over channels, sample by sample (NaN samples skipped).
pub(super) fn envelope(ch: &[Channel]) -> (Vec<f64>, Vec<f64>) {
    let n = ch.iter().map(|c| c.values.len()).min().unwrap_or(0);
    let mut lo = vec![f64::NAN; n];
    let mut hi = vec![f64::NAN; n];
    for c in ch {
        for (i, &v) in c.values.iter().take(n).enumerate() {
            if v.is_finite() {
                lo[i] = if lo[i].is_nan() { v } else { lo[i].min(v) };
                hi[i] = if hi[i].is_nan() { v } else { hi[i].max(v) };
            }
        }
    }
    (lo, hi)
}

/// Mean of the finite values (NaN if none).
pub(super) fn mean(v: &[f64]) -> f64 {
    let f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    f.iter().sum::<f64>() / f.len() as f64
}

/// Mean, min, max and peak-to-peak of channels, in units that suit them.
pub(super) fn stats_table(ch: &[&Channel]) -> Block {
    let rows: Vec<Vec<String>> = ch
        .iter()
        .map(|c| {
            let (k, unit) = display_unit(&c.unit, &c.values);
            let finite: Vec<f64> = c.values.iter().copied().filter(|v| v.is_finite()).collect();
            let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            vec![
                format!("`{}`", c.name),
                format!("{:.4}", mean(&finite) * k),
                format!("{:.4}", lo * k),
                format!("{:.4}", hi * k),
                format!("{:.4}", (hi - lo) * k),
                unit,
            ]
        })
        .collect();
    let header = ["channel", "mean", "min", "max", "peak to peak", "unit"].map(String::from).to_vec();
    Block::Table(header, rows)
}

/// A file-name-safe version of a component name.
pub(super) fn file_stem(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect()
}

pub(super) fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().collect::<String>() + c.as_str()).unwrap_or_default()
}

/// A time in s or ms.
pub(super) fn fmt_time(t: f64) -> String {
    if t.abs() < 1.0 { format!("{} ms", trim(t * 1e3)) } else { format!("{} s", trim(t)) }
}

pub(super) fn fmt_rate(r: f64) -> String {
    if r >= 1e3 { format!("{} kHz", trim(r / 1e3)) } else { format!("{} Hz", trim(r)) }
}

/// Up to 4 decimals, trailing zeros dropped.
pub(super) fn trim(x: f64) -> String {
    let s = format!("{x:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// `a … b ms` of the sample times.
pub(super) fn span(time: &[f64]) -> String {
    match (time.first(), time.last()) {
        (Some(a), Some(b)) => format!("{} … {} ms", trim(a * 1e3), trim(b * 1e3)),
        _ => "(no samples)".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn helpers() {
        assert_eq!(fmt_time(0.002), "2 ms");
        assert_eq!(fmt_time(1.5), "1.5 s");
        assert_eq!(fmt_rate(20_000.0), "20 kHz");
        assert_eq!(file_stem("left/1"), "left_1");
        let c = |v: Vec<f64>| Channel { name: "a".into(), unit: "m".into(), values: v };
        let (lo, hi) = envelope(&[c(vec![1.0, f64::NAN, 3.0]), c(vec![2.0, 5.0, -1.0])]);
        assert_eq!(lo, vec![1.0, 5.0, -1.0]);
        assert_eq!(hi, vec![2.0, 5.0, 3.0]);
        assert_eq!(super::super::html::text("a `b<c` d"), "a <code>b&lt;c</code> d");
    }
}
