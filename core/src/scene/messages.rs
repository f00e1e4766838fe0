//! serde's and toml's wording turned into messages that say what is wrong and how to fix it.
//!
//! The deserialiser knows only the key path and its own wording; the scene table (after
//! overrides) tells what was actually written there, so a hint can show the right form with the
//! scene's own names.

use crate::element::ForceElement;
use crate::model::Component;
use toml::{Table, Value};

/// Keys that name a body or a node by a string (`node = "rotor.n3"`, `body = "disk"`).
const BODY_KEYS: [&str; 5] = ["node", "body", "host", "a", "b"];

/// The registered `type` names of a plugin trait (as typetag lists them for an unknown tag).
fn known_types<B: serde::de::DeserializeOwned>() -> String {
    let mut t = Table::new();
    t.insert("type".into(), Value::String("\u{1}".into()));
    match B::deserialize(Value::Table(t)) {
        Err(e) => e.message().split("expected ").nth(1).unwrap_or("").trim().to_string(),
        Ok(_) => String::new(),
    }
}

/// The value written at a key path (`component[1].dynamics.traction`), if any.
pub(crate) fn value_at<'a>(table: &'a Table, path: &str) -> Option<&'a Value> {
    let mut v: Option<&Value> = None;
    for seg in path.split('.') {
        let (name, indices) = match seg.find('[') {
            Some(i) => (&seg[..i], &seg[i..]),
            None => (seg, ""),
        };
        let mut cur = match v {
            None => table.get(name)?,
            Some(Value::Table(t)) => t.get(name)?,
            Some(_) => return None,
        };
        for idx in indices.split('[').filter(|s| !s.is_empty()) {
            let i: usize = idx.trim_end_matches(']').parse().ok()?;
            cur = cur.as_array()?.get(i)?;
        }
        v = Some(cur);
    }
    v
}

/// How the scene names node `index` of its first flexible body (`"spindle.n3"`); `rotor.n3`
/// when the scene has none.
fn node_example(table: &Table, index: i64) -> String {
    let components = table.get("component").and_then(Value::as_array).map(Vec::as_slice).unwrap_or(&[]);
    for c in components {
        let (Some(ty), Some(name)) =
            (c.get("type").and_then(Value::as_str), c.get("name").and_then(Value::as_str))
        else {
            continue;
        };
        match ty {
            "shaft" => return format!("{name}.n{index}"),
            "rigid_shaft" => return format!("{name}.n0"),
            "linear_flexible_body" => {
                let nodes = c.get("nodes").and_then(Value::as_array);
                let node = nodes.and_then(|n| n.get(usize::try_from(index).ok()?).or(n.first()));
                if let Some(n) = node.and_then(|n| n.get("name")).and_then(Value::as_str) {
                    return format!("{name}.{n}");
                }
            }
            _ => {}
        }
    }
    format!("rotor.n{index}")
}

/// Turn serde's wording into a message for users; `key` says where it arose and `table` (the
/// scene after overrides) what was written there.
pub(crate) fn friendly(msg: &str, key: &str, table: &Table) -> String {
    // toml's value deserializer appends "in `key`" lines; the key path is reported separately.
    let mut m = msg.split("\n\nin `").next().unwrap_or(msg).trim().to_string();
    let list = if key.starts_with("component") {
        Some(("component", known_types::<Box<dyn Component>>()))
    } else if key.starts_with("element") {
        Some(("element", known_types::<Box<dyn ForceElement>>()))
    } else {
        None
    };
    if (key == "component" || key == "element") && m.contains("expected a sequence") {
        return format!(
            "write [[{key}]] with double brackets: a scene lists each {key} as an entry of an array of tables"
        );
    }
    let written = value_at(table, key);
    if let Some((what, types)) = &list {
        if m == "missing field `type`" {
            return format!("missing key `type`: say which kind of {what} this is, {types}");
        }
        if m.contains("expected dyn ") {
            return format!("`type` must be a string naming the kind of {what}, {types}");
        }
    }
    if let Some(rest) = m.strip_prefix("unknown variant") {
        m = format!("unknown type{rest}");
        // a plugin object (its `type` key, or a table with one): its type may live in a crate
        // this binary lacks
        if key.ends_with(".type") || written.and_then(|v| v.get("type")).is_some() {
            m.push_str(
                "; types from a plugin crate exist only in a binary that links that plugin \
                 (a crate of your own must be named by the program that loads the scene)",
            );
        }
    }
    if m.starts_with("missing field") {
        m = m.replacen("missing field", "missing key", 1) + " (it is required here)";
    }
    if m.starts_with("unknown field") {
        m = m.replacen("unknown field", "unknown key", 1);
    }
    let last = key.rsplit('.').next().unwrap_or(key);
    if let (Some(Value::Integer(i)), true) = (written, BODY_KEYS.contains(&last)) {
        m = format!(
            "{m}: name the node with its body, as a string: {last} = \"{}\"",
            node_example(table, *i)
        );
    }
    m.replace("invalid type: integer", "invalid type: a number")
        .replace("invalid type: floating point", "invalid type: a number")
        .replace("expected f64", "expected a number")
        .replace("expected a sequence", "expected an array [...]")
        .replace("expected u64", "expected a whole number")
        .replace("expected usize", "expected a whole number")
        .replace("invalid type: map", "invalid type: a table")
        .replace("invalid type: sequence", "invalid type: an array")
}

/// The message of a TOML syntax error, with the key named where toml leaves it out.
pub(crate) fn toml_syntax(message: &str, text: &str, span: Option<std::ops::Range<usize>>) -> String {
    let m = message.trim();
    if m.starts_with("duplicate key")
        && let Some(s) = span
        && let Some(k) = text.get(s.clone())
    {
        let k = k.trim();
        if !k.is_empty() && !m.contains(&format!("`{k}`")) {
            return format!(
                "not valid TOML: duplicate key `{k}`: each key may be written once in a table; remove one of them"
            );
        }
    }
    format!("not valid TOML: {m}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_at_follows_keys_and_indices() {
        let t: Table = toml::from_str("[[component]]\nname = \"a\"\nm = [[1, 2], [3, 4]]\n").unwrap();
        assert_eq!(value_at(&t, "component[0].name").and_then(Value::as_str), Some("a"));
        assert_eq!(value_at(&t, "component[0].m[1][0]").and_then(Value::as_integer), Some(3));
        assert!(value_at(&t, "component[1]").is_none());
        assert!(value_at(&t, "component[0].name.x").is_none());
    }

    #[test]
    fn node_example_uses_the_scenes_flexible_body() {
        let shaft: Table = toml::from_str("[[component]]\ntype = \"shaft\"\nname = \"spindle\"\n").unwrap();
        assert_eq!(node_example(&shaft, 3), "spindle.n3");
        let flex: Table = toml::from_str(
            "[[component]]\ntype = \"linear_flexible_body\"\nname = \"f\"\nnodes = [{ name = \"left\" }, { name = \"right\" }]\n",
        )
        .unwrap();
        assert_eq!(node_example(&flex, 1), "f.right");
        assert_eq!(node_example(&Table::new(), 2), "rotor.n2");
    }
}
