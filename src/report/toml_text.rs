//! The scene table that `summary.json` echoes (JSON), written back as TOML text so that
//! [`LoadedScene::from_str`](raceway_core::scene::LoadedScene::from_str) can load the scene
//! exactly as it ran (after `--set` overrides).
//!
//! Top-level values come first, then each table as a `[section]` and each array of tables as
//! `[[section]]` entries; everything below those is written inline (`{ a = 1 }`, `[1, 2]`).

use anyhow::{Result, bail};
use serde_json::{Map, Value};
use std::fmt::Write as _;

/// The TOML text of a JSON object. Fails on `null` (TOML has none), which a table read from
/// TOML never holds.
pub fn to_toml(table: &Map<String, Value>) -> Result<String> {
    let mut out = String::new();
    let is_table_array =
        |v: &Value| matches!(v, Value::Array(a) if !a.is_empty() && a.iter().all(Value::is_object));
    for (k, v) in table {
        if !v.is_object() && !is_table_array(v) {
            writeln!(out, "{} = {}", key(k), inline(v, k)?)?;
        }
    }
    for (k, v) in table {
        if let Value::Object(t) = v {
            writeln!(out, "\n[{}]", key(k))?;
            for (kk, vv) in t {
                writeln!(out, "{} = {}", key(kk), inline(vv, kk)?)?;
            }
        }
    }
    for (k, v) in table {
        if let Value::Array(items) = v
            && is_table_array(v)
        {
            for item in items {
                writeln!(out, "\n[[{}]]", key(k))?;
                for (kk, vv) in item.as_object().into_iter().flatten() {
                    writeln!(out, "{} = {}", key(kk), inline(vv, kk)?)?;
                }
            }
        }
    }
    Ok(out)
}

/// A key, bare when it can be.
fn key(k: &str) -> String {
    if !k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
        k.to_string()
    } else {
        string(k)
    }
}

/// A basic string with TOML escapes.
fn string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A float as TOML writes it (`0.52`, `1e-6`, `2.0`, `nan`, `-inf`).
fn float(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        // Debug gives the shortest text that reads back exactly, with a `.0` or an exponent.
        format!("{x:?}")
    }
}

/// A value written inline; `at` names its key for errors.
fn inline(v: &Value, at: &str) -> Result<String> {
    Ok(match v {
        Value::Null => bail!("`{at}` is null, which TOML cannot hold"),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => i.to_string(),
            // beyond TOML's 64-bit signed integers
            (None, Some(u), _) => float(u as f64),
            (None, None, Some(x)) => float(x),
            _ => bail!("`{at}`: the number {n} has no TOML form"),
        },
        Value::String(s) => string(s),
        Value::Array(a) => {
            let items: Vec<String> = a.iter().map(|x| inline(x, at)).collect::<Result<_>>()?;
            format!("[{}]", items.join(", "))
        }
        Value::Object(t) => {
            if t.is_empty() {
                "{}".into()
            } else {
                let items: Vec<String> = t
                    .iter()
                    .map(|(k, x)| Ok(format!("{} = {}", key(k), inline(x, &format!("{at}.{k}"))?)))
                    .collect::<Result<_>>()?;
                format!("{{ {} }}", items.join(", "))
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use raceway_core::scene::LoadedScene;

    #[test]
    fn a_scene_survives_the_round_trip_through_json() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/bearing-axial-preload.toml");
        let first = LoadedScene::from_file(std::path::Path::new(path), &[]).unwrap();
        let json = serde_json::to_value(&first.table).unwrap();
        let text = to_toml(json.as_object().unwrap()).unwrap();
        let again = LoadedScene::from_str(&text, "echo", std::path::PathBuf::new(), &[]).unwrap();
        assert_eq!(serde_json::to_value(&again.table).unwrap(), json, "{text}");
        assert_eq!(again.scene.components.len(), first.scene.components.len());
    }

    #[test]
    fn scalars_strings_and_keys() {
        let v = serde_json::json!({
            "name": "a \"quoted\" \\ name\n",
            "x": 1e-6, "y": 2.0, "n": -3, "big": 18446744073709551615u64, "ok": true,
            "odd key": [1, 2.5, "s"],
            "t": { "inner": { "a": [] }, "e": {} },
            "list": [{ "type": "k", "v": 0.52 }, { "type": "j" }],
        });
        let text = to_toml(v.as_object().unwrap()).unwrap();
        assert!(text.contains("x = 1e-6\n") && text.contains("y = 2.0\n"), "{text}");
        assert!(text.contains("\"odd key\" = [1, 2.5, \"s\"]"), "{text}");
        assert!(text.contains("name = \"a \\\"quoted\\\" \\\\ name\\n\""), "{text}");
        assert!(text.contains("\n[t]\ne = {}\ninner = { a = [] }\n"), "{text}");
        assert!(text.contains("big = 1.8446744073709552e19\n"), "{text}");
        assert_eq!(text.matches("[[list]]").count(), 2, "{text}");
        assert_eq!(float(f64::NEG_INFINITY), "-inf");
        assert!(to_toml(serde_json::json!({"a": null}).as_object().unwrap()).is_err());
    }
}
