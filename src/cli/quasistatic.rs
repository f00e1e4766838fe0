//! `raceway quasistatic`: the quasi-static operating point of every component of a scene that
//! has one (`Component::operating_point`: for the built-in ball bearing, Jones–Harris at its
//! `quasistatic` operating point, or with `--traction` the traction-law equilibrium; for the
//! cylindrical roller bearing its sliced model), printed as each component's table or as JSON
//! `{"bearings": [...]}`, one object per component with the keys its plugin documents (the ball
//! bearing's: `raceway_bearing::component`'s `report`; the roller's: `raceway_roller::output`).
//!
//! The speed is `--speed`, else the component's own operating speed, else its node's shaft
//! speed, else 0.

use super::load_scene;
use anyhow::{Result, bail};
use raceway_core::model::OperatingReport;
use raceway_core::scene::LoadedScene;
use raceway_core::units::AngularVelocity;
use serde_json::{Value, json};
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
    let reports = operating_reports(&load_scene(scene, set)?, bearing, speed, traction)?;
    if json {
        println!("{}", serde_json::to_string_pretty(&reports_json(reports))?);
    } else {
        for r in reports {
            print!("{}", r.text);
        }
    }
    Ok(())
}

/// What `raceway quasistatic --json` prints for `loaded` (the Python package's `quasistatic`).
pub fn quasistatic_of(
    loaded: &LoadedScene,
    bearing: Option<&str>,
    speed: Option<&str>,
    traction: bool,
) -> Result<Value> {
    Ok(reports_json(operating_reports(loaded, bearing, speed, traction)?))
}

fn reports_json(reports: Vec<OperatingReport>) -> Value {
    json!({ "bearings": reports.into_iter().map(|r| r.json).collect::<Vec<_>>() })
}

/// The operating points of `loaded`'s components (of the one named `bearing`), at `speed`.
fn operating_reports(
    loaded: &LoadedScene,
    bearing: Option<&str>,
    speed: Option<&str>,
    traction: bool,
) -> Result<Vec<OperatingReport>> {
    let speed = match speed {
        Some(s) => {
            Some(AngularVelocity::parse(s).map_err(|e| anyhow::anyhow!("--speed `{s}`: {e}"))?.value())
        }
        None => None,
    };
    let reports = loaded.operating_points(speed, traction, bearing).map_err(|e| anyhow::anyhow!("{e}"))?;
    if reports.is_empty() {
        bail!("{}: no component of the scene has a quasi-static operating point (a bearing)", loaded.file);
    }
    Ok(reports)
}
