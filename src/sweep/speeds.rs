//! Setting the speed of one case: every speed of the scene, on the parsed TOML table, before the
//! scene is read and built.

use anyhow::{Result, bail};
use raceway_core::scene::Override;
use toml::{Table, Value};

/// Sets every speed of a scene table to the constant `speed` (a string with a unit, e.g.
/// `"5400 rpm"`) and returns the key paths it changed, in the form `--set` takes them
/// (`component.0.speed`, `element.2.speed`, `component.1.quasistatic.speed`).
///
/// The speeds are the top-level `speed` key of every `[[component]]` and `[[element]]` table
/// that has one (a constant or a ramp table: a ramp is replaced by the constant), and the
/// `speed` of every `quasistatic` table of those entries that has one (the operating point of a
/// ball bearing). Keys that are absent stay absent (an element without `speed` takes its body's).
pub fn set_speeds(table: &mut Table, speed: &str) -> Vec<String> {
    let mut changed = Vec::new();
    for list in ["component", "element"] {
        let Some(Value::Array(entries)) = table.get_mut(list) else { continue };
        for (i, entry) in entries.iter_mut().enumerate() {
            let Value::Table(entry) = entry else { continue };
            if let Some(v) = entry.get_mut("speed") {
                *v = Value::String(speed.to_string());
                changed.push(format!("{list}.{i}.speed"));
            }
            if let Some(Value::Table(q)) = entry.get_mut("quasistatic")
                && let Some(v) = q.get_mut("speed")
            {
                *v = Value::String(speed.to_string());
                changed.push(format!("{list}.{i}.quasistatic.speed"));
            }
        }
    }
    changed
}

/// The speed of a case as a constant the scene reads (`"5400 rpm"`).
pub fn speed_text(rpm: f64) -> String {
    format!("{} rpm", super::grid::fmt_number(rpm))
}

/// The overrides that set every speed of `table` (the scene after `--set`) to `rpm`, found
/// with [`set_speeds`] on a copy; the table itself is not changed.
///
/// # Errors
/// "the scene has no speed to sweep" when no key would change.
pub fn speed_overrides(table: &Table, rpm: f64) -> Result<Vec<Override>> {
    let text = speed_text(rpm);
    let keys = set_speeds(&mut table.clone(), &text);
    if keys.is_empty() {
        bail!(
            "the scene has no speed to sweep: no [[component]] or [[element]] has a `speed` key, and no \
             `quasistatic` table a `speed` (give one, e.g. the unbalance element's `speed = \"3000 rpm\"`)"
        );
    }
    let value = Value::String(text).to_string();
    Ok(keys.into_iter().map(|path| Override { path, value: value.clone() }).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_speed_is_set_and_reported() {
        let mut t: Table = toml::from_str(
            r#"
            [simulation]
            duration = "1 s"
            [[component]]
            type = "shaft"
            speed = { from = "0 rpm", to = "1000 rpm", duration = "1 s" }
            [[component]]
            type = "rigid_body"
            angular_velocity = ["3000 rpm", "0 rpm", "0 rpm"]
            [[component]]
            type = "angular_contact_ball_bearing"
            quasistatic = { load = { axial = "1 N" }, speed = "5400 rpm" }
            [[element]]
            type = "gravity"
            [[element]]
            type = "unbalance"
            speed = "3000 rpm"
            "#,
        )
        .unwrap();
        let keys = set_speeds(&mut t, "1234 rpm");
        assert_eq!(keys, ["component.0.speed", "component.2.quasistatic.speed", "element.1.speed"]);
        let c = t["component"].as_array().unwrap();
        assert_eq!(c[0]["speed"].as_str(), Some("1234 rpm"), "the ramp becomes the constant");
        assert_eq!(c[1]["angular_velocity"][0].as_str(), Some("3000 rpm"), "initial conditions stay");
        assert_eq!(c[2]["quasistatic"]["speed"].as_str(), Some("1234 rpm"));
        assert!(c[2].get("speed").is_none(), "no key is added");
        assert_eq!(t["element"][1]["speed"].as_str(), Some("1234 rpm"));
    }

    #[test]
    fn a_scene_without_speeds_is_an_error() {
        let t: Table = toml::from_str("[[component]]\ntype = \"rigid_body\"\n").unwrap();
        let e = format!("{:#}", speed_overrides(&t, 100.0).unwrap_err());
        assert!(e.starts_with("the scene has no speed to sweep"), "{e}");
        let t: Table = toml::from_str("[[element]]\nspeed = \"1 rpm\"\n").unwrap();
        let o = speed_overrides(&t, 5400.0).unwrap();
        assert_eq!(o, [Override { path: "element.0.speed".into(), value: "\"5400 rpm\"".into() }]);
    }
}
