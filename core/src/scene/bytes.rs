//! A size in bytes written with its unit (`"10 GB"`, `"512 MiB"`, `"800 kB"`): the scene's cap
//! on how much a run may write.

use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

/// A number of bytes.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct ByteSize(pub f64);

impl ByteSize {
    /// Parse `"10 GB"`, `"1.5GiB"`, `"800 kB"`, `"4096 B"`.
    ///
    /// # Errors
    /// No number, an unknown unit, or a negative size.
    pub fn parse(s: &str) -> Result<Self, String> {
        let t = s.trim();
        let split = t.find(|c: char| c.is_ascii_alphabetic()).unwrap_or(t.len());
        let (num, unit) = (t[..split].trim(), t[split..].trim());
        let v: f64 = num.parse().map_err(|_| format!("{s:?} is not a size: write e.g. \"10 GB\""))?;
        let scale = match unit {
            "B" => 1.0,
            "kB" | "KB" => 1e3,
            "MB" => 1e6,
            "GB" => 1e9,
            "TB" => 1e12,
            "KiB" => 1024.0,
            "MiB" => 1024.0f64.powi(2),
            "GiB" => 1024.0f64.powi(3),
            "TiB" => 1024.0f64.powi(4),
            "" => return Err(format!("{s:?} needs a unit: B, kB, MB, GB, TB, KiB, MiB, GiB or TiB")),
            u => return Err(format!("unknown size unit {u:?}: use B, kB, MB, GB, TB, KiB, MiB, GiB or TiB")),
        };
        if v.is_nan() || v < 0.0 || !v.is_finite() {
            return Err(format!("{s:?}: a size must be zero or positive"));
        }
        Ok(ByteSize(v * scale))
    }
}

impl fmt::Display for ByteSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", crate::record::run_dir::human_bytes(self.0))
    }
}

impl Serialize for ByteSize {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&format!("{} B", self.0))
    }
}

impl<'de> Deserialize<'de> for ByteSize {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        ByteSize::parse(&s).map_err(serde::de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_decimal_and_binary_units() {
        assert_eq!(ByteSize::parse("10 GB").unwrap().0, 1e10);
        assert_eq!(ByteSize::parse("2KiB").unwrap().0, 2048.0);
        assert!(ByteSize::parse("10").unwrap_err().contains("needs a unit"));
        assert!(ByteSize::parse("1 GX").unwrap_err().contains("unknown size unit"));
        assert!(ByteSize::parse("-1 GB").is_err());
        let back: ByteSize = serde_json::from_value(serde_json::to_value(ByteSize(1234.5)).unwrap()).unwrap();
        assert_eq!(back.0, 1234.5);
    }
}
