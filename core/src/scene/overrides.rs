//! `--set path.to.key=value` overrides applied to the parsed scene before it is read.
//!
//! A path is a dotted list of keys. Inside an array a segment is an index (`component.0`) or
//! the `name` of an element (`component.disk.mass`). The first segment may also be the name
//! of a component or element directly (`disk.mass`). The value is read as TOML if it parses
//! (`1e-6`, `true`, `["a", "b"]`, `"2 kg"`), otherwise as a string (`2kg`, `5400 rpm`).

use toml::{Table, Value};

/// One override, as typed.
#[derive(Clone, Debug, PartialEq)]
pub struct Override {
    /// Dotted path as given.
    pub path: String,
    /// Value text as given.
    pub value: String,
}

impl Override {
    /// Parse `path=value`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let (p, v) = s.split_once('=').ok_or_else(|| {
            format!(
                "`--set {s}`: write `--set path.to.key=value`, e.g. `--set simulation.duration=\"0.5 s\"`"
            )
        })?;
        let p = p.trim();
        if p.is_empty() || p.split('.').any(|seg| seg.is_empty()) {
            return Err(format!("`--set {s}`: the key path `{p}` has an empty segment"));
        }
        Ok(Override { path: p.to_string(), value: v.trim().to_string() })
    }
}

fn parse_value(text: &str) -> Value {
    let doc = format!("v = {text}");
    match toml::from_str::<Table>(&doc) {
        Ok(mut t) => t.remove("v").unwrap_or(Value::String(text.to_string())),
        Err(_) => Value::String(text.to_string()),
    }
}

/// Apply one override. Returns the canonical serde path of the key it set
/// (e.g. `component[1].mass`), for error messages.
pub fn apply(root: &mut Table, o: &Override) -> Result<String, String> {
    let mut segs: Vec<&str> = o.path.split('.').collect();
    // Shorthand: a first segment naming a component or element (any other first segment is a
    // top-level key of the schema, written in the file or not).
    const TOP_LEVEL: [&str; 6] = ["name", "description", "simulation", "output", "component", "element"];
    if !root.contains_key(segs[0]) && !TOP_LEVEL.contains(&segs[0]) {
        let mut found = Vec::new();
        for list in ["component", "element"] {
            if let Some(Value::Array(a)) = root.get(list) {
                for item in a {
                    if item.get("name").and_then(Value::as_str) == Some(segs[0]) {
                        found.push(list);
                    }
                }
            }
        }
        match found.as_slice() {
            [list] => segs.insert(0, list),
            [] => {
                let keys: Vec<_> = root.keys().map(|k| format!("`{k}`")).collect();
                return Err(format!(
                    "the scene has no key or named component `{}`; top-level keys are {}",
                    segs[0],
                    keys.join(", ")
                ));
            }
            _ => {
                return Err(format!(
                    "`{}` names both a component and an element; write `component.{}` or `element.{}`",
                    segs[0], segs[0], segs[0]
                ));
            }
        }
    }
    let value = parse_value(&o.value);
    let mut canonical = String::new();
    set_in_table(root, &segs, value, &mut canonical, &o.path)?;
    Ok(canonical)
}

fn set_in_table(
    t: &mut Table,
    segs: &[&str],
    value: Value,
    canonical: &mut String,
    path: &str,
) -> Result<(), String> {
    let seg = segs[0];
    if !canonical.is_empty() {
        canonical.push('.');
    }
    canonical.push_str(seg);
    if segs.len() == 1 {
        t.insert(seg.to_string(), value);
        return Ok(());
    }
    if !t.contains_key(seg) {
        t.insert(seg.to_string(), Value::Table(Table::new()));
    }
    set_in_value(t.get_mut(seg).expect("present"), &segs[1..], value, canonical, path)
}

fn set_in_value(
    cur: &mut Value,
    segs: &[&str],
    value: Value,
    canonical: &mut String,
    path: &str,
) -> Result<(), String> {
    let seg = segs[0];
    match cur {
        Value::Table(t) => set_in_table(t, segs, value, canonical, path),
        Value::Array(a) => {
            let idx = match seg.parse::<usize>() {
                Ok(i) if i < a.len() => i,
                Ok(i) => {
                    return Err(format!("index {i} is past the end of `{canonical}` ({} entries)", a.len()));
                }
                Err(_) => a
                    .iter()
                    .position(|v| v.get("name").and_then(Value::as_str) == Some(seg))
                    .ok_or_else(|| {
                        let names: Vec<_> = a
                            .iter()
                            .filter_map(|v| v.get("name").and_then(Value::as_str))
                            .map(|n| format!("`{n}`"))
                            .collect();
                        format!("no entry named `{seg}` in `{canonical}`; names are {}", names.join(", "))
                    })?,
            };
            canonical.push_str(&format!("[{idx}]"));
            if segs.len() == 1 {
                a[idx] = value;
                return Ok(());
            }
            set_in_value(&mut a[idx], &segs[1..], value, canonical, path)
        }
        _ => Err(format!("`{canonical}` is a value, not a table, so it has no key `{seg}`")),
    }
}
