//! The case grid of a sweep: the speed grid `FROM:TO:STEP` with a unit, the `--vary KEY=V1,V2,...`
//! lists, and the product of the two as numbered cases with labels that name their directories.

use anyhow::{Result, bail};
use raceway_core::scene::Override;
use raceway_core::units::{AngularVelocity, Frequency};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Most cases a sweep may have (speeds × every `--vary` list).
pub const MAX_CASES: usize = 100_000;

/// What the unit of a speed grid may be, for messages.
const UNITS: &str = "rpm, Hz (revolutions per second), rad/s or rev/s";

/// Splits `"100rpm"` / `"100 rpm"` / `"1e2 rpm"` into its number and its unit (possibly empty).
fn split_number(s: &str) -> (&str, &str) {
    let s = s.trim();
    let b = s.as_bytes();
    let mut end = 0;
    while end < b.len() {
        let c = b[end];
        let exponent = (c == b'e' || c == b'E')
            && end > 0
            && b.get(end + 1).is_some_and(|&n| n.is_ascii_digit() || n == b'-' || n == b'+');
        let sign = (c == b'-' || c == b'+') && (end == 0 || matches!(b[end - 1], b'e' | b'E'));
        if c.is_ascii_digit() || c == b'.' || exponent || sign {
            end += 1;
        } else {
            break;
        }
    }
    let (n, u) = s.split_at(end);
    (n, u.trim())
}

/// One speed in rad/s from a number and a unit: an angular speed (rpm, rad/s, rev/s) or a
/// frequency (Hz, read as revolutions per second).
fn speed_rad_s(number: &str, unit: &str, whole: &str, what: &str) -> Result<f64> {
    if number.is_empty() {
        bail!("speed grid `{whole}`: cannot read a number in the {what} `{}`", number.to_string() + unit);
    }
    if unit.is_empty() {
        bail!(
            "speed grid `{whole}`: the {what} `{number}` has no unit: write e.g. 2000:10000:100rpm or \
             5400rpm (units: {UNITS})"
        );
    }
    let text = format!("{number} {unit}");
    match AngularVelocity::parse(&text) {
        Ok(w) => Ok(w.value()),
        Err(e) => match Frequency::parse(&text) {
            Ok(f) => Ok(2.0 * PI * f.value()),
            Err(_) => bail!("speed grid `{whole}`: {what} `{text}`: {e} (units: {UNITS})"),
        },
    }
}

/// rad/s to rpm, with the rounding of the unit conversions undone at 1e-9 rpm (5400.000000000001
/// → 5400).
fn rpm(rad_s: f64) -> f64 {
    let r = ((rad_s * 30.0 / PI) * 1e9).round() / 1e9;
    if r == 0.0 { 0.0 } else { r } // no -0
}

/// Parses the speed grid of `raceway sweep --speeds` into speeds in rpm.
///
/// `FROM:TO:STEP` with a unit after the step (`2000:10000:100rpm`, `10:50:2.5Hz`,
/// `100:1000:50 rad/s`) gives FROM, FROM + STEP, … up to TO, TO included when it falls on the
/// grid (to rounding: the count of steps is rounded when within 1e-9 of a whole number). FROM
/// and TO may carry their own unit (`0rpm:100Hz:500rpm`). A single speed (`5400rpm`) is a grid
/// of one. Hz is read as revolutions per second.
///
/// # Errors
/// A missing unit, a unit that is not a speed, TO below FROM, a step that is not positive, more
/// than [`MAX_CASES`] speeds.
pub fn parse_speeds(spec: &str) -> Result<Vec<f64>> {
    let spec = spec.trim();
    if spec.is_empty() {
        bail!("the speed grid is empty: write FROM:TO:STEP with a unit, e.g. 2000:10000:100rpm");
    }
    let parts: Vec<&str> = spec.split(':').collect();
    match parts.as_slice() {
        [one] => {
            let (n, u) = split_number(one);
            Ok(vec![rpm(speed_rad_s(n, u, spec, "speed")?)])
        }
        [from, to, step] => {
            let (sn, su) = split_number(step);
            let step = speed_rad_s(sn, su, spec, "step")?;
            let end = |part: &str, what: &str| -> Result<f64> {
                let (n, u) = split_number(part);
                speed_rad_s(n, if u.is_empty() { su } else { u }, spec, what)
            };
            let (from, to) = (end(from, "start")?, end(to, "end")?);
            if step.is_nan() || step <= 0.0 {
                bail!("speed grid `{spec}`: the step must be positive");
            }
            if to < from {
                bail!(
                    "speed grid `{spec}`: the end ({} rpm) is below the start ({} rpm): write FROM:TO:STEP \
                     with FROM ≤ TO",
                    rpm(to),
                    rpm(from)
                );
            }
            let steps = (to - from) / step;
            let whole = steps.round();
            let steps = if (steps - whole).abs() <= 1e-9 * whole.max(1.0) { whole } else { steps.floor() };
            if steps + 1.0 > MAX_CASES as f64 {
                bail!("speed grid `{spec}` has {} speeds; at most {MAX_CASES}", steps + 1.0);
            }
            Ok((0..=steps as usize).map(|i| rpm(from + i as f64 * step)).collect())
        }
        _ => bail!(
            "speed grid `{spec}`: write FROM:TO:STEP with a unit after the step (2000:10000:100rpm) or \
             one speed (5400rpm)"
        ),
    }
}

/// One `--vary KEY=V1,V2,...`: a scene key (as `--set` takes it) and the values it takes.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Vary {
    /// The key path, e.g. `left.quasistatic.load.axial`.
    pub key: String,
    /// Its values as typed, e.g. `["250N", "590N"]`.
    pub values: Vec<String>,
}

/// Splits at commas outside brackets, braces and quotes, so a value may be a TOML array
/// (`--vary a=[1,2],[3,4]`).
fn split_top_level(s: &str) -> Vec<String> {
    split_top_level_at(s, ',')
}

/// `s` split at each `sep` outside brackets, braces and quotes, the parts trimmed.
fn split_top_level_at(s: &str, sep: char) -> Vec<String> {
    let mut out = Vec::new();
    let (mut depth, mut quote, mut cur) = (0i32, None::<char>, String::new());
    for c in s.chars() {
        match (quote, c) {
            (Some(q), _) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '[' | '{') => depth += 1,
            (None, ']' | '}') => depth -= 1,
            (None, c) if c == sep && depth == 0 => {
                out.push(std::mem::take(&mut cur).trim().to_string());
                continue;
            }
            _ => {}
        }
        cur.push(c);
    }
    out.push(cur.trim().to_string());
    out
}

impl Vary {
    /// The scene keys set together: `KEY1+KEY2` sets each to the same value (two bearings'
    /// preloads varied as one).
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        self.key.split('+').map(str::trim)
    }

    /// The value each key takes for the typed `value`: the same for every key, or with linked
    /// keys and a value `A|B|...` (one part per key, `|` outside brackets and quotes) each key
    /// its own part: `preload.force+left.quasistatic.load.axial=["590 N","0 N","0 N"]|590N`.
    pub fn values_per_key(&self, value: &str) -> Vec<(String, String)> {
        let keys: Vec<&str> = self.keys().collect();
        let parts = split_top_level_at(value, '|');
        if keys.len() > 1 && parts.len() == keys.len() {
            keys.iter().zip(parts).map(|(k, v)| (k.to_string(), v)).collect()
        } else {
            keys.iter().map(|k| (k.to_string(), value.to_string())).collect()
        }
    }

    /// Parses `KEY=V1,V2,...` or `KEY1+KEY2=V1,V2,...` (commas inside `[...]`, `{...}` or
    /// quotes do not split); with linked keys a value may give each key its own part,
    /// `A|B` ([`Self::values_per_key`]).
    ///
    /// # Errors
    /// No `=`, an empty key segment, an empty value.
    pub fn parse(s: &str) -> Result<Self> {
        let Some((key, values)) = s.split_once('=') else {
            bail!(
                "`--vary {s}`: write `--vary KEY=V1,V2,...`, e.g. `--vary left.quasistatic.load.axial=250N,590N`"
            );
        };
        let key = key.trim();
        let values = split_top_level(values);
        for v in &values {
            if v.is_empty() {
                bail!("`--vary {s}`: a value is empty; separate the values by single commas");
            }
        }
        let vary = Vary { key: key.to_string(), values };
        for v in &vary.values {
            let parts = split_top_level_at(v, '|');
            let keys = vary.keys().count();
            if parts.len() > 1 && parts.len() != keys {
                bail!(
                    "`--vary {s}`: the value `{v}` has {} parts separated by `|` but {keys} key(s) are linked: give one part per key",
                    parts.len()
                );
            }
            // the same checks as --set, for each key set together
            for (k, x) in vary.values_per_key(v) {
                Override::parse(&format!("{k}={x}"))
                    .map_err(|e| anyhow::anyhow!("{}", e.replace("--set", "--vary")))?;
            }
        }
        Ok(vary)
    }
}

/// One case of a sweep: a speed and one value of each `--vary`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Case {
    /// Position in the sweep (rows of `sweep.csv`, `waterfall.npy`).
    pub index: usize,
    /// `5400rpm` or `5400rpm_left.quasistatic.load.axial=590N` (file-name safe).
    pub label: String,
    /// The directory under `cases/`: `<index>_<label>`, the index zero-padded.
    pub dir: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// The value of each `--vary`, in their order, as typed.
    pub values: Vec<String>,
}

/// A number as Rust writes it shortest (`5400`, `1234.5`), `-0` as `0`.
pub fn fmt_number(v: f64) -> String {
    if v == 0.0 { "0".into() } else { format!("{v}") }
}

/// Keeps ASCII letters, digits and `. _ = + -`; drops spaces, quotes, brackets and braces; µ
/// becomes `u`; anything else (`,` `/` ...) becomes `_`.
fn sanitize(s: &str) -> String {
    s.chars()
        .filter(|c| !c.is_whitespace() && !"\"'[]{}".contains(*c))
        .map(|c| match c {
            'µ' | 'μ' => 'u',
            c if c.is_ascii_alphanumeric() || "._=+-".contains(c) => c,
            _ => '_',
        })
        .collect()
}

/// Longest label kept in a directory name (file systems allow 255 bytes).
const MAX_LABEL: usize = 160;

/// The product grid: the first `--vary` varies slowest, the speed fastest (so each combination of
/// the varied values is a run of consecutive cases over the whole speed grid).
///
/// # Errors
/// More than [`MAX_CASES`] cases.
pub fn cases(speeds_rpm: &[f64], varies: &[Vary]) -> Result<Vec<Case>> {
    let total = varies.iter().try_fold(speeds_rpm.len(), |n, v| n.checked_mul(v.values.len()));
    let total = match total {
        Some(n) if n <= MAX_CASES => n,
        _ => bail!("the sweep has more than {MAX_CASES} cases (speeds × every --vary list)"),
    };
    let width = total.saturating_sub(1).to_string().len();
    let mut out = Vec::with_capacity(total);
    for index in 0..total {
        let mut rest = index;
        let speed_rpm = speeds_rpm[rest % speeds_rpm.len()];
        rest /= speeds_rpm.len();
        let mut values = vec![String::new(); varies.len()];
        for (k, v) in varies.iter().enumerate().rev() {
            values[k] = v.values[rest % v.values.len()].clone();
            rest /= v.values.len();
        }
        let mut label = format!("{}rpm", sanitize(&fmt_number(speed_rpm)));
        for (v, value) in varies.iter().zip(&values) {
            label.push('_');
            label.push_str(&sanitize(&format!("{}={value}", v.key)));
        }
        if label.len() > MAX_LABEL {
            let mut cut = MAX_LABEL;
            while !label.is_char_boundary(cut) {
                cut -= 1;
            }
            label.truncate(cut);
        }
        let dir = format!("{index:0width$}_{label}");
        out.push(Case { index, label, dir, speed_rpm, values });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_include_their_end_when_on_the_grid() {
        assert_eq!(parse_speeds("2000:10000:100rpm").unwrap().len(), 81);
        let g = parse_speeds("2000:2300:100rpm").unwrap();
        assert_eq!(g, vec![2000.0, 2100.0, 2200.0, 2300.0]);
        assert_eq!(parse_speeds("2000:2350:100 rpm").unwrap(), vec![2000.0, 2100.0, 2200.0, 2300.0]);
        // 0.1 is not exact in binary: 0.3/0.1 = 2.9999999999999996 still reaches 0.3
        assert_eq!(parse_speeds("0:0.3:0.1Hz").unwrap(), vec![0.0, 6.0, 12.0, 18.0]);
        assert_eq!(parse_speeds("10:50:20Hz").unwrap(), vec![600.0, 1800.0, 3000.0]);
        assert_eq!(parse_speeds("5400rpm").unwrap(), vec![5400.0]);
        assert_eq!(parse_speeds("90 Hz").unwrap(), vec![5400.0]);
        assert_eq!(parse_speeds("0rpm:100Hz:3000rpm").unwrap(), vec![0.0, 3000.0, 6000.0]);
        let r = parse_speeds("100:200:100rad/s").unwrap();
        assert!((r[1] - 200.0 * 30.0 / PI).abs() < 1e-8, "{r:?}");
        assert_eq!(parse_speeds("5:5:1rpm").unwrap(), vec![5.0]);
    }

    #[test]
    fn bad_grids_say_what_is_wrong() {
        let e = |s: &str| format!("{:#}", parse_speeds(s).unwrap_err());
        assert!(e("10:5:1rpm").contains("below the start"), "{}", e("10:5:1rpm"));
        assert!(e("2000:10000:100").contains("has no unit"), "{}", e("2000:10000:100"));
        assert!(e("5400").contains("has no unit"));
        assert!(e("1:2:0rpm").contains("step must be positive"));
        assert!(e("1:2:-1rpm").contains("step must be positive"));
        assert!(e("1:2:1 N").contains("expected an angular speed"), "{}", e("1:2:1 N"));
        assert!(e("1:2rpm").contains("FROM:TO:STEP"));
        assert!(e("a:2:1rpm").contains("cannot read a number"), "{}", e("a:2:1rpm"));
        assert!(e("0:1e9:1rpm").contains("at most"));
        assert!(e("").contains("empty"));
    }

    #[test]
    fn varies_split_at_top_level_commas() {
        let v = Vary::parse("left.quasistatic.load.axial=250N, 590 N,1180N").unwrap();
        assert_eq!(v.key, "left.quasistatic.load.axial");
        assert_eq!(v.values, ["250N", "590 N", "1180N"]);
        let v = Vary::parse(r#"a.b=["1 N","2 N"],"x,y""#).unwrap();
        assert_eq!(v.values, [r#"["1 N","2 N"]"#, r#""x,y""#]);
        assert!(format!("{:#}", Vary::parse("a.b").unwrap_err()).contains("--vary KEY=V1,V2"));
        assert!(format!("{:#}", Vary::parse("a.b=1,,2").unwrap_err()).contains("empty"));
        assert!(format!("{:#}", Vary::parse("a..b=1").unwrap_err()).contains("empty segment"));
        // keys joined by `+` take the same value
        let v = Vary::parse("left.dynamics.preload+right.dynamics.preload=250N,1180N").unwrap();
        assert_eq!(v.keys().collect::<Vec<_>>(), ["left.dynamics.preload", "right.dynamics.preload"]);
        // linked keys, each its own part
        let v = Vary::parse(
            r#"p.force+left.quasistatic.load.axial=["5 N","0 N","0 N"]|5N,["7 N","0 N","0 N"]|7N"#,
        )
        .unwrap();
        assert_eq!(v.values.len(), 2);
        assert_eq!(
            v.values_per_key(&v.values[1]),
            [
                ("p.force".to_string(), r#"["7 N","0 N","0 N"]"#.to_string()),
                ("left.quasistatic.load.axial".to_string(), "7N".to_string())
            ]
        );
        // one part is the same value for every key; a `|` inside quotes is not a separator
        assert_eq!(v.values_per_key("3N")[1].1, "3N");
        assert_eq!(v.values_per_key(r#""a|b""#)[0].1, r#""a|b""#);
        let e = Vary::parse("a+b+c=1|2").unwrap_err().to_string();
        assert!(e.contains("2 parts") && e.contains("3 key(s)"), "{e}");
        assert!(format!("{:#}", Vary::parse("a+=1").unwrap_err()).contains("empty"));
    }

    #[test]
    fn cases_are_a_product_with_the_speed_fastest() {
        let varies = vec![
            Vary { key: "a.m".into(), values: vec!["1 kg".into(), "2kg".into()] },
            Vary { key: "b".into(), values: vec!["x/y".into(), "5µm".into(), "3".into()] },
        ];
        assert_eq!(sanitize(r#"["590 N", "0 N"]"#), "590N_0N");
        let c = cases(&[1000.0, 1500.5], &varies).unwrap();
        assert_eq!(c.len(), 12);
        assert_eq!(c[0].dir, "00_1000rpm_a.m=1kg_b=x_y");
        assert_eq!(c[1].label, "1500.5rpm_a.m=1kg_b=x_y");
        assert_eq!(c[3].label, "1500.5rpm_a.m=1kg_b=5um");
        assert_eq!(c[11].dir, "11_1500.5rpm_a.m=2kg_b=3");
        assert_eq!(c[7].values, ["2kg", "x/y"]);
        assert!(c.iter().enumerate().all(|(i, c)| c.index == i));
        let single = cases(&[5400.0], &[]).unwrap();
        assert_eq!(single[0].dir, "0_5400rpm");
    }
}
