//! `raceway quasistatic`: the quasi-static operating point of every component of a scene that
//! has one (`Component::operating_point`: for the built-in ball bearing, Jones–Harris at its
//! `quasistatic` operating point, or with `--traction` the traction-law equilibrium), printed
//! as each component's table or as JSON `{"bearings": [...]}`, one object per component with
//! the keys its plugin documents (the ball bearing's: `raceway_bearing::component`'s `report`).
//!
//! The speed is `--speed`, else the component's own operating speed, else its node's shaft
//! speed, else 0.

use super::load_scene;
use anyhow::{Result, bail};
use raceway_core::units::AngularVelocity;
use serde_json::json;
use std::path::Path;

/// `raceway quasistatic`.
pub fn quasistatic(
    scene: &Path,
    bearing: Option<&str>,
    speed: Option<&str>,
    json: bool,
    traction: bool,
    set: &[String],
) -> Result<()> {
    let loaded = load_scene(scene, set)?;
    let speed = match speed {
        Some(s) => {
            Some(AngularVelocity::parse(s).map_err(|e| anyhow::anyhow!("--speed `{s}`: {e}"))?.value())
        }
        None => None,
    };
    let reports = loaded.operating_points(speed, traction, bearing).map_err(|e| anyhow::anyhow!("{e}"))?;
    if reports.is_empty() {
        bail!(
            "{}: no component of the scene has a quasi-static operating point (a bearing)",
            scene.display()
        );
    }
    if json {
        let list: Vec<_> = reports.into_iter().map(|r| r.json).collect();
        println!("{}", serde_json::to_string_pretty(&json!({ "bearings": list }))?);
    } else {
        for r in reports {
            print!("{}", r.text);
        }
    }
    Ok(())
}
