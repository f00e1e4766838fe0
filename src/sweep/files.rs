//! Writing a sweep's files: numbers as text that reads back to the same f64, CSV fields, NPY
//! arrays (little-endian f64, format 1.0), and files that appear whole (written under a
//! temporary name, then renamed).

use anyhow::{Context as _, Result};
use std::path::Path;

/// A number as text: the shortest that reads back to the same f64, in exponent notation when
/// very small or large (`1.25e-7`), `NaN`, `inf` and `-inf` for the non-finite.
pub fn num(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf".into() } else { "-inf".into() }
    } else if v == 0.0 {
        "0".into()
    } else if (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A CSV field, quoted (with doubled quotes) when it holds a comma, a quote or a line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s.to_string() }
}

/// Writes `bytes` to `path` whole: under a temporary name beside it, then renamed (the run
/// folder's [`write_atomic`](raceway_core::record::run_dir::write_atomic), with the path in the
/// error).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    raceway_core::record::run_dir::write_atomic(path, bytes)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// An NPY file (format 1.0, little-endian f64, C order) of the given shape (1-D or 2-D).
pub fn npy_bytes(shape: &[usize], data: &[f64]) -> Vec<u8> {
    debug_assert_eq!(shape.iter().product::<usize>(), data.len());
    let dims = match shape {
        [n] => format!("({n},)"),
        _ => format!("({})", shape.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")),
    };
    let mut dict = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {dims}, }}");
    // magic (6) + version (2) + length (2) + dict + '\n', padded to a multiple of 64
    let total = (10 + dict.len() + 1).div_ceil(64) * 64;
    while 10 + dict.len() + 1 < total {
        dict.push(' ');
    }
    dict.push('\n');
    let mut out = Vec::with_capacity(total + 8 * data.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    for v in data {
        out.extend_from_slice(&v.to_le_bytes());
    }
    out
}

/// Reads a 1-D or 2-D f64 NPY file written by [`npy_bytes`]: (shape, data).
pub fn read_npy(path: &Path) -> Result<(Vec<usize>, Vec<f64>)> {
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    let bad = || anyhow::anyhow!("{} is not an f64 NPY file", path.display());
    if bytes.len() < 10 || &bytes[..6] != b"\x93NUMPY" {
        return Err(bad());
    }
    let hl = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let dict = bytes.get(10..10 + hl).and_then(|d| std::str::from_utf8(d).ok()).ok_or_else(bad)?;
    let shape = dict.split("'shape': (").nth(1).and_then(|s| s.split(')').next()).ok_or_else(bad)?;
    let shape: Vec<usize> = shape.split(',').filter_map(|s| s.trim().parse().ok()).collect();
    let n: usize = shape.iter().product();
    let data: Vec<f64> = bytes[10 + hl..]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    if data.len() != n {
        return Err(bad());
    }
    Ok((shape, data))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        for v in [0.1, 1.0 / 3.0, 5400.0, -2.5e-7, 1.2345678901234567e-12, 6.02e23, 1e-4, 123456.789] {
            assert_eq!(num(v).parse::<f64>().unwrap(), v, "{}", num(v));
        }
        assert_eq!(num(5400.0), "5400");
        assert_eq!(num(-2.5e-7), "-2.5e-7");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_field("590N"), "590N");
    }

    #[test]
    fn npy_round_trips_with_an_aligned_header() {
        let dir = tempfile::tempdir().unwrap();
        for shape in [vec![3], vec![2, 3], vec![0, 4]] {
            let data: Vec<f64> = (0..shape.iter().product::<usize>()).map(|i| i as f64 * 0.5).collect();
            let b = npy_bytes(&shape, &data);
            assert_eq!((b.len() - 8 * data.len()) % 64, 0);
            let p = dir.path().join("a.npy");
            write_atomic(&p, &b).unwrap();
            assert_eq!(read_npy(&p).unwrap(), (shape, data));
        }
        let b = npy_bytes(&[3], &[1.0, 2.0, 3.0]);
        assert!(String::from_utf8_lossy(&b[..64]).contains("'shape': (3,)"));
    }
}
