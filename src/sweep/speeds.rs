//! Setting the speed of one case: every speed the scene's components and elements declare
//! (`Component::speed_keys`, `ForceElement::speed_keys`), as overrides applied before the scene
//! is read and built.

use anyhow::{Result, bail};
use raceway_core::scene::{LoadedScene, Override};
use toml::Value;

/// The key paths of every declared speed of `scene` (`component.0.speed`,
/// `component.1.quasistatic.speed`, `element.2.speed`).
///
/// # Errors
/// "the scene has no speed to sweep" when nothing declares one, or an element that does not
/// read.
pub fn speed_keys(scene: &LoadedScene) -> Result<Vec<String>> {
    let keys = scene.speed_keys().map_err(|e| anyhow::anyhow!("{e}"))?;
    if keys.is_empty() {
        bail!(
            "the scene has no speed to sweep: no component or element declares one (a shaft's or a \
             rigid shaft's `speed`, a bearing's `quasistatic.speed`, an unbalance element's `speed`; \
             give one, e.g. the unbalance element's `speed = \"3000 rpm\"`)"
        );
    }
    Ok(keys)
}

/// The speed of a case as a constant the scene reads (`"5400 rpm"`).
pub fn speed_text(rpm: f64) -> String {
    format!("{} rpm", super::grid::fmt_number(rpm))
}

/// The overrides that set every key of `keys` to the constant `rpm` (ramps become constants).
pub fn speed_overrides(keys: &[String], rpm: f64) -> Vec<Override> {
    let value = Value::String(speed_text(rpm)).to_string();
    keys.iter().map(|path| Override { path: path.clone(), value: value.clone() }).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(text: &str) -> LoadedScene {
        LoadedScene::from_str(text, "test.toml", std::path::PathBuf::new(), &[]).unwrap()
    }

    const HEAD: &str = "[simulation]\nduration = \"1 ms\"\n";

    #[test]
    fn every_declared_speed_is_a_key() {
        let text = format!(
            r#"{HEAD}
            [[component]]
            type = "rigid_shaft"
            name = "shaft"
            mass = "1 kg"
            polar_inertia = "1e-3 kg m^2"
            diametral_inertia = "1e-3 kg m^2"
            speed = {{ from = "0 rpm", to = "1000 rpm", duration = "1 s" }}
            [[component]]
            type = "rigid_body"
            name = "disk"
            mass = "1 kg"
            inertia = ["1 kg m^2", "1 kg m^2", "1 kg m^2"]
            angular_velocity = ["3000 rpm", "0 rpm", "0 rpm"]
            [[element]]
            type = "gravity"
            [[element]]
            type = "unbalance"
            body = "disk"
            mass_eccentricity = "1 g mm"
            speed = "3000 rpm"
            [[element]]
            type = "unbalance"
            body = "disk"
            mass_eccentricity = "1 g mm"
            "#
        );
        let s = load(&text);
        // the rigid body's initial angular velocity is not a speed the sweep sets; an unbalance
        // without `speed` takes its body's
        assert_eq!(speed_keys(&s).unwrap(), ["component.0.speed", "element.1.speed"]);
        let o = speed_overrides(&speed_keys(&s).unwrap(), 5400.0);
        assert_eq!(o[0], Override { path: "component.0.speed".into(), value: "\"5400 rpm\"".into() });
        let swept = LoadedScene::from_str(&text, "test.toml", std::path::PathBuf::new(), &o);
        let swept = swept.unwrap();
        assert_eq!(
            swept.table["component"][0]["speed"].as_str(),
            Some("5400 rpm"),
            "the ramp becomes the constant"
        );
        assert_eq!(swept.table["element"][1]["speed"].as_str(), Some("5400 rpm"));
        assert!(swept.table["element"][2].get("speed").is_none(), "no key is added");
    }

    #[test]
    fn a_scene_without_speeds_is_an_error() {
        let s = load(&format!(
            "{HEAD}[[component]]\ntype = \"rigid_body\"\nname = \"b\"\nmass = \"1 kg\"\ninertia = [\"1 kg m^2\", \"1 kg m^2\", \"1 kg m^2\"]\n"
        ));
        let e = format!("{:#}", speed_keys(&s).unwrap_err());
        assert!(e.starts_with("the scene has no speed to sweep"), "{e}");
    }
}
