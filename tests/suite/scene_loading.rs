//! Scene loading after the papercuts of issues 12 and 18: messages that show the right form with
//! the scene's own names, errors that name the key and quantity at fault, positions of invalid
//! UTF-8, and line numbers in large files (whose loading was quadratic; `benches/scene.rs`
//! measures it). Style of `tests/suite/scene_errors.rs`: a valid scene broken in one place.

use raceway_core::scene::{LoadedScene, SceneError};
use std::path::PathBuf;

// Link the facade (and through it every plugin), as the CLI does.
use raceway as _;

use crate::support::large_scene;

const FILE: &str = "test.toml";

/// A shaft named `spindle` on two pinned supports with an unbalance on a node.
const SHAFT: &str = r#"[simulation]
duration = "0.01 s"

[[component]]
type = "shaft"
name = "spindle"
material = "steel"
speed = "1000 rpm"
segments = [{ length = "200 mm", outer_diameter = "20 mm", elements = 4 }]
supports = [{ node = 0, fixed = ["u_x", "u_y", "u_z"] }, { node = 4, fixed = ["u_y", "u_z"] }]

[[element]]
type = "unbalance"
body = "spindle.n3"
mass_eccentricity = "1e-5 kg m"
"#;

/// A rigid body on a spring–damper.
const SPRING: &str = r#"[simulation]
duration = "0.01 s"

[[component]]
type = "rigid_body"
name = "disk"
mass = "1 kg"
inertia = ["1e-3 kg m^2", "1e-3 kg m^2", "1e-3 kg m^2"]

[[element]]
type = "spring_damper"
a = "ground"
b = "disk"
stiffness = { y = "1e5 N/m" }
damping = { y = "10 N s/m" }
"#;

fn with(base: &str, from: &str, to: &str) -> String {
    assert!(base.contains(from), "test bug: no {from:?}");
    base.replacen(from, to, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect("test bug: needle") + 1
}

/// The first error of loading or building `text`.
fn scene_err(text: &str) -> SceneError {
    match LoadedScene::from_str(text, FILE, PathBuf::new(), &[]) {
        Err(e) => e,
        Ok(s) => s.build().err().unwrap_or_else(|| panic!("expected an error:\n{text}")),
    }
}

#[track_caller]
fn check(e: &SceneError, line: usize, key: &str, words: &[&str]) {
    assert_eq!((e.file.as_str(), e.line, e.key.as_str()), (FILE, Some(line), key), "{e}");
    for w in words {
        assert!(e.message.contains(w), "message should contain {w:?}: {e}");
    }
}

#[test]
fn the_scenes_are_valid() {
    LoadedScene::from_str(SHAFT, FILE, PathBuf::new(), &[]).unwrap().build().unwrap();
    LoadedScene::from_str(SPRING, FILE, PathBuf::new(), &[]).unwrap().build().unwrap();
}

#[test]
fn a_node_given_as_a_number_shows_the_string_form_with_the_shafts_name() {
    let text = with(SHAFT, "body = \"spindle.n3\"", "body = 3");
    let e = scene_err(&text);
    check(&e, line_of(&text, "body = 3"), "element[0].body", &["expected a string", "body = \"spindle.n3\""]);

    // a bearing's `node`, on a scene whose flexible body has another name
    let text = r#"[simulation]
duration = "0.01 s"

[[component]]
type = "rigid_shaft"
name = "journal"
mass = "0.61 kg"
polar_inertia = "1.9e-4 kg m^2"
diametral_inertia = "1.8e-4 kg m^2"
speed = "10000 rpm"

[[component]]
type = "angular_contact_ball_bearing"
name = "left"
node = 0
geometry = { ball_count = 12, ball_diameter = "12.3 mm", pitch_diameter = "65.004 mm", contact_angle = "15 deg", inner_conformity = 0.52, outer_conformity = 0.53 }
"#;
    let e = scene_err(text);
    check(&e, line_of(text, "node = 0"), "component[1].node", &["node = \"journal.n0\""]);
}

#[test]
fn an_unknown_plugin_type_says_plugins_need_their_binary() {
    let text = with(SHAFT, "type = \"unbalance\"", "type = \"my_bearing\"");
    let e = scene_err(&text);
    check(
        &e,
        line_of(&text, "my_bearing"),
        "element[0].type",
        &["unknown type `my_bearing`", "`unbalance`", "`spring_damper`", "binary that links that plugin"],
    );
    // an ordinary choice is not a plugin type: no such note
    let text = with(SHAFT, "duration = \"0.01 s\"", "duration = \"0.01 s\"\nmethod = \"rk5\"");
    let e = scene_err(&text);
    check(&e, line_of(&text, "rk5"), "simulation.method", &["`dopri5`"]);
    assert!(!e.message.contains("plugin"), "{e}");
}

#[test]
fn an_unknown_traction_type_says_plugins_need_their_binary() {
    let scene =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/bearing-axial-preload.toml"))
            .unwrap();
    let text = with(&scene, "traction = { type = \"adore\" }", "traction = { type = \"my_traction\" }");
    let e = scene_err(&text);
    check(
        &e,
        line_of(&text, "my_traction"),
        "component[1].dynamics.traction.type",
        &["unknown type `my_traction`", "`adore`", "`eyring`", "binary that links that plugin"],
    );
}

#[test]
fn negative_damping_is_reported_as_damping() {
    let text = with(SPRING, "damping = { y = \"10 N s/m\" }", "damping = { y = \"-10 N s/m\" }");
    let e = scene_err(&text);
    check(&e, line_of(&text, "damping = "), "element[0].damping.y", &["damping must not be negative"]);
    assert!(!e.message.contains("stiffness"), "{e}");

    let text = with(SPRING, "damping = { y = \"10 N s/m\" }", "damping = { rz = \"-1 N m s/rad\" }");
    check(&scene_err(&text), line_of(&text, "damping = "), "element[0].damping.rz", &["damping"]);

    let text = with(SPRING, "stiffness = { y = \"1e5 N/m\" }", "stiffness = { y = \"-1e5 N/m\" }");
    check(
        &scene_err(&text),
        line_of(&text, "stiffness = "),
        "element[0].stiffness.y",
        &["stiffness must not"],
    );
}

#[test]
fn a_duplicate_key_is_named_at_its_second_line() {
    let text = with(SPRING, "mass = \"1 kg\"", "mass = \"1 kg\"\nmass = \"2 kg\"");
    let e = scene_err(&text);
    assert_eq!((e.line, e.key.as_str()), (Some(line_of(&text, "mass = \"2 kg\"")), ""), "{e}");
    assert!(e.message.contains("duplicate key `mass`"), "{e}");
}

#[test]
fn invalid_utf8_gives_the_line_and_byte_of_the_first_bad_byte() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("latin1.toml");
    // "µm" written in Latin-1 (0xb5) on the line of the mass
    let mut bytes = SPRING.as_bytes().to_vec();
    let at = SPRING.find("mass = \"1 kg\"").unwrap() + "mass = \"1 ".len();
    bytes.splice(at..at + 2, [0xb5, b'g']);
    std::fs::write(&path, &bytes).unwrap();
    let e = LoadedScene::from_file(&path, &[]).unwrap_err();
    assert_eq!(e.line, Some(line_of(SPRING, "mass = ")), "{e}");
    let column = at - SPRING[..at].rfind('\n').unwrap();
    for w in [format!("byte {at} "), format!("column {column}"), "0xb5".into(), "UTF-8".into()] {
        assert!(e.message.contains(&w), "message should contain {w:?}: {e}");
    }
    assert!(e.to_string().starts_with(&format!("{}:{}: not valid UTF-8", path.display(), e.line.unwrap())));
}

#[test]
fn a_large_generated_scene_loads_with_correct_line_numbers_in_errors() {
    let (text, links) = large_scene::chain_scene(1 << 20);
    assert!(text.len() >= 1 << 20 && links > 3000, "{} bytes, {links} links", text.len());
    let loaded = LoadedScene::from_str(&text, FILE, PathBuf::new(), &[]).expect("the generated scene loads");
    assert_eq!(loaded.scene.components.len(), links);

    // a mistake in the last body, near the end of the file
    let last = links - 1;
    let marker = format!("position = [\"{last} m\"");
    let broken = with(&text, &marker, &format!("position = [{last}"));
    let e = scene_err(&broken);
    check(
        &e,
        line_of(&broken, &format!("position = [{last},")),
        &format!("component[{last}].position[0]"),
        &["bare number"],
    );

    // and one in an element in the middle, found when the model is built
    let middle = links / 2;
    let broken = with(&text, &format!("b = \"b{middle}\"\n"), &format!("b = \"c{middle}\"\n"));
    let e = LoadedScene::from_str(&broken, FILE, PathBuf::new(), &[]).unwrap().build().unwrap_err();
    check(
        &e,
        line_of(&broken, &format!("b = \"c{middle}\"")),
        &format!("element[{middle}].b"),
        &[&format!("`c{middle}`")],
    );
}
