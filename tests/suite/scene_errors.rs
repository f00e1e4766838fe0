//! Scene-file mistakes: each must give one clear message naming the file, the line, the key
//! and what would be valid, and no input may make the loader or the model builder panic.
//!
//! Every test starts from a valid minimal scene (`BASE`) and breaks one thing. Errors may come
//! from loading (`LoadedScene::from_str`) or from building (`LoadedScene::build`): a user sees
//! both the same way, so the tests do not care which stage reports them.
//!
//! Why this file is over 600 lines: it is one catalogue (one broken scene, one expected message
//! per test, all from the same `BASE`); split by topic it would repeat the base and its helpers.

use raceway_core::scene::{LoadedScene, Override, SceneError};
use raceway_core::sim::{RunError, RunOptions, run};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

// Link the facade (and through it every plugin), as the CLI does, so that plugin types are
// registered and appear in lists of known types.
use raceway as _;

/// A valid minimal scene. Line numbers are found with `line_of`, not hard-coded.
const BASE: &str = r#"name = "minimal"

[simulation]
duration = "0.01 s"
rtol = 1e-6

[output]
rate = "1 kHz"

[[component]]
type = "rigid_body"
name = "disk"
mass = "1 kg"
inertia = ["1e-3 kg m^2", "1e-3 kg m^2", "1e-3 kg m^2"]

[[element]]
type = "spring_damper"
name = "shaft"
a = "ground"
b = "disk"
stiffness = { y = "1e5 N/m" }
"#;

const QUICKSTART: &str = include_str!("../../scenes/quickstart-jeffcott.toml");

const FILE: &str = "test.toml";

/// `BASE` with the first occurrence of `from` replaced by `to`.
fn base_with(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "test bug: BASE has no {from:?}");
    BASE.replacen(from, to, 1)
}

/// `BASE` followed by more text.
fn base_plus(more: &str) -> String {
    format!("{BASE}\n{more}")
}

/// 1-based line of the first line of `text` containing `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .unwrap_or_else(|| panic!("test bug: no line contains {needle:?}"))
        + 1
}

fn overrides(sets: &[&str]) -> Vec<Override> {
    sets.iter().map(|s| Override::parse(s).unwrap_or_else(|e| panic!("test bug: {s}: {e}"))).collect()
}

fn load(text: &str, sets: &[&str]) -> Result<LoadedScene, SceneError> {
    LoadedScene::from_str(text, FILE, PathBuf::new(), &overrides(sets))
}

/// The first error from loading or building; fails the test if both succeed.
fn scene_err(text: &str, sets: &[&str]) -> SceneError {
    match load(text, sets) {
        Err(e) => e,
        Ok(scene) => match scene.build() {
            Err(e) => e,
            Ok(_) => panic!("expected an error, but the scene loaded and built:\n{text}\n--set {sets:?}"),
        },
    }
}

/// Check the location and the key words of an error, and its one-line rendering
/// `file:line: `key`: message`.
#[track_caller]
fn check(e: &SceneError, line: Option<usize>, key: &str, words: &[&str]) {
    assert_eq!(e.file, FILE, "file of {e:?}");
    assert_eq!(e.line, line, "line of {e:?}");
    assert_eq!(e.key, key, "key of {e:?}");
    for w in words {
        assert!(e.message.contains(w), "message should contain {w:?}: {:?}", e.message);
    }
    let shown = e.to_string();
    let mut prefix = FILE.to_string();
    if let Some(l) = line {
        prefix.push_str(&format!(":{l}"));
    }
    if !key.is_empty() {
        prefix.push_str(&format!(": `{key}`"));
    }
    assert!(shown.starts_with(&prefix), "Display should start with {prefix:?}: {shown:?}");
}

#[test]
fn base_and_quickstart_scenes_are_valid() {
    load(BASE, &[]).expect("BASE loads").build().expect("BASE builds");
    load(QUICKSTART, &[]).expect("quickstart loads").build().expect("quickstart builds");
}

// ---------------------------------------------------------------------------------------------
// Syntax, unknown and missing keys

#[test]
fn toml_syntax_error_reports_its_line() {
    let text = base_with("rate = \"1 kHz\"", "rate = \"1 kHz");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "rate = ")), "", &["not valid TOML"]);

    let text = base_with("mass = \"1 kg\"", "mass = = \"1 kg\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "mass = =")), "", &["not valid TOML"]);

    // a second definition of a key is a TOML error too, reported where it is repeated
    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nrtol = 1e-7");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "rtol = 1e-7")), "", &["not valid TOML", "duplicate key `rtol`"]);
}

#[test]
fn unknown_top_level_key_lists_valid_keys() {
    let text = base_with("name = \"minimal\"", "name = \"minimal\"\ncolour = \"red\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "colour")),
        "colour",
        &["unknown key `colour`", "`simulation`", "`output`", "`component`", "`element`", "`description`"],
    );

    // a misspelt table header
    let text = base_with("[output]", "[outptu]");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "[outptu]")), "outptu", &["unknown key `outptu`", "`output`"]);
}

#[test]
fn unknown_key_in_simulation_lists_valid_keys() {
    let text = base_with("rtol = 1e-6", "rtol = 1e-6\ntolerance = 1e-6");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "tolerance")),
        "simulation.tolerance",
        &["unknown key `tolerance`", "`duration`", "`rtol`", "`atol`", "`method`"],
    );
}

#[test]
fn unknown_key_in_component_lists_valid_keys() {
    let text = base_with("mass = \"1 kg\"", "mass = \"1 kg\"\nmas = \"1 kg\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "mas = ")),
        "component[0].mas",
        &["unknown key `mas`", "`mass`", "`inertia`", "`position`"],
    );
}

#[test]
fn unknown_key_in_element_lists_valid_keys() {
    let text = base_with("b = \"disk\"", "b = \"disk\"\nc = \"disk\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "c = ")),
        "element[0].c",
        &["unknown key `c`", "`a`", "`b`", "`stiffness`", "`damping`"],
    );

    // inside an inline table
    let text = base_with("{ y = \"1e5 N/m\" }", "{ w = \"1e5 N/m\" }");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "stiffness")),
        "element[0].stiffness.w",
        &["unknown key `w`", "`x`", "`y`", "`rz`"],
    );
}

#[test]
fn missing_required_key_is_named() {
    let text = base_with("mass = \"1 kg\"\n", "");
    let e = scene_err(&text, &[]);
    // The key path may name the table or the missing key itself; the line is the table's.
    assert!(e.key == "component[0]" || e.key == "component[0].mass", "key of {e:?}");
    check(&e, Some(line_of(&text, "[[component]]")), &e.key.clone(), &["missing key `mass`", "required"]);

    let text = base_with("duration = \"0.01 s\"\n", "");
    let e = scene_err(&text, &[]);
    assert!(e.key == "simulation" || e.key == "simulation.duration", "key of {e:?}");
    check(&e, Some(line_of(&text, "[simulation]")), &e.key.clone(), &["missing key `duration`", "required"]);

    let text = base_with("b = \"disk\"\n", "");
    let e = scene_err(&text, &[]);
    assert!(e.key == "element[0]" || e.key == "element[0].b", "key of {e:?}");
    check(&e, Some(line_of(&text, "[[element]]")), &e.key.clone(), &["missing key `b`"]);
}

#[test]
fn scene_without_components_or_simulation_says_what_to_add() {
    let e = scene_err("[simulation]\nduration = \"1 s\"\n", &[]);
    assert_eq!(e.file, FILE);
    assert!(e.message.contains("[[component]]"), "{e:?}");

    let e = scene_err("", &[]);
    assert_eq!(e.file, FILE);
    assert!(e.message.contains("simulation"), "{e:?}");
}

// ---------------------------------------------------------------------------------------------
// Units

#[test]
fn bare_number_where_a_unit_belongs_is_an_error() {
    let text = base_with("mass = \"1 kg\"", "mass = 1");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "mass = 1")),
        "component[0].mass",
        &["bare number 1", "a mass", "\"2.5 kg\""],
    );

    let text = base_with("duration = \"0.01 s\"", "duration = 0.01");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "duration")),
        "simulation.duration",
        &["bare number 0.01", "a time", "\"0.5 s\""],
    );

    // one entry of an inline array
    let text = base_with("[\"1e-3 kg m^2\", \"1e-3", "[1e-3, \"1e-3");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "inertia")),
        "component[0].inertia[0]",
        &["bare number", "moment of inertia", "kg m^2"],
    );

    // inside an inline table
    let text = base_with("{ y = \"1e5 N/m\" }", "{ y = 1e5 }");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "stiffness")),
        "element[0].stiffness.y",
        &["bare number", "a stiffness", "N/m"],
    );

    // a number written as a string still lacks its unit
    let text = base_with("mass = \"1 kg\"", "mass = \"1\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "mass = ")),
        "component[0].mass",
        &["expected a mass", "no unit", "\"2.5 kg\""],
    );
}

#[test]
fn wrong_unit_dimension_is_an_error() {
    let text = base_with("mass = \"1 kg\"", "mass = \"5 N\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "mass = ")),
        "component[0].mass",
        &["expected a mass", "\"2.5 kg\"", "5 N"],
    );

    let text = base_with("duration = \"0.01 s\"", "duration = \"10 mm\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "duration")), "simulation.duration", &["expected a time", "10 mm"]);

    // an angular speed is not a frequency
    let text = base_with("rate = \"1 kHz\"", "rate = \"1000 rpm\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "rate = ")), "output.rate", &["expected a frequency", "1000 rpm"]);
}

#[test]
fn unknown_unit_symbol_lists_known_units() {
    let text = base_with("mass = \"1 kg\"", "mass = \"5 pound\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "mass = ")),
        "component[0].mass",
        &["unknown unit `pound`", "known units", "rpm"],
    );

    let text = base_with("{ y = \"1e5 N/m\" }", "{ y = \"1e5 N/furlong\" }");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "stiffness")),
        "element[0].stiffness.y",
        &["unknown unit `furlong`", "known units"],
    );
}

#[test]
fn absurd_unit_power_is_an_error_not_a_panic() {
    // `m^1e300` and `m^200000000` overflow the i32 exponent arithmetic of units.rs.
    for unit in ["1 kg^1e300", "1 kg^200000000", "1 kg^-1e300", "1 kg^(1e300/1)"] {
        let text = base_with("mass = \"1 kg\"", &format!("mass = \"{unit}\""));
        let got = catch_unwind(AssertUnwindSafe(|| scene_err(&text, &[])));
        let e =
            got.unwrap_or_else(|_| panic!("loading mass = {unit:?} panicked instead of reporting an error"));
        check(&e, Some(line_of(&text, "mass = ")), "component[0].mass", &[]);
    }
}

// ---------------------------------------------------------------------------------------------
// Types of components and elements

#[test]
fn unknown_component_type_lists_known_types() {
    let text = base_with("type = \"rigid_body\"", "type = \"rigid_bod\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "rigid_bod")),
        "component[0].type",
        &["unknown type `rigid_bod`", "`rigid_body`", "`linear_flexible_body`", "`attached_body`"],
    );
}

#[test]
fn unknown_element_type_lists_known_types() {
    let text = base_with("type = \"spring_damper\"", "type = \"spring\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "type = \"spring\"")),
        "element[0].type",
        &[
            "unknown type `spring`",
            "`spring_damper`",
            "`gravity`",
            "`point_force`",
            "`unbalance`",
            "`penalty_contact`",
        ],
    );

    // the same for the tagged shapes of a penalty contact
    let text = base_plus(
        "[[element]]\ntype = \"penalty_contact\"\na = \"ground\"\nb = \"disk\"\nshape_a = { kind = \"plane\", normal = [0, 0, 1] }\nshape_b = { kind = \"ball\", radius = \"1 cm\" }\nstiffness = \"1e9 N/m\"\n",
    );
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "shape_a")),
        "element[1].shape_a.kind",
        &["unknown type `plane`", "`half_space`", "`ball`"],
    );
}

#[test]
fn missing_type_lists_known_types() {
    // Without `type` the user needs to know which types exist, as for a misspelt one.
    let text = base_with("type = \"rigid_body\"\n", "");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "[[component]]")),
        "component[0]",
        &["missing key `type`", "`rigid_body`", "`linear_flexible_body`"],
    );

    let text = base_with("type = \"spring_damper\"\n", "");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "[[element]]")),
        "element[0]",
        &["missing key `type`", "`spring_damper`", "`gravity`"],
    );
}

#[test]
fn non_string_type_lists_known_types() {
    // `type = 1` is answered with "expected dyn Component" today: Rust jargon, no choices.
    let text = base_with("type = \"rigid_body\"", "type = 1");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "type = 1")), "component[0].type", &["`rigid_body`"]);
    assert!(!e.message.contains("dyn "), "message should not speak Rust: {:?}", e.message);
}

#[test]
fn type_errors_use_plain_words() {
    // serde's "expected f64", "a sequence", "map" mean nothing to a scene author.
    let cases = [
        (base_with("rtol = 1e-6", "rtol = \"1e-6\""), "rtol", "simulation.rtol", "number"),
        (
            base_with("rate = \"1 kHz\"", "rate = \"1 kHz\"\nchannels = \"disk\""),
            "channels",
            "output.channels",
            "array",
        ),
        (
            "[simulation]\nduration = \"1 s\"\n[component]\ntype = \"rigid_body\"\n".to_string(),
            "[component]",
            "component",
            "[[component]]",
        ),
    ];
    for (text, needle, key, word) in cases {
        let e = scene_err(&text, &[]);
        check(&e, Some(line_of(&text, needle)), key, &[word]);
        for jargon in ["f64", "sequence", "map,", "dyn "] {
            assert!(!e.message.contains(jargon), "message for `{key}` uses {jargon:?}: {:?}", e.message);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Names

#[test]
fn dangling_body_name_lists_valid_names() {
    let text = base_with("b = \"disk\"", "b = \"dsk\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "b = \"dsk\"")),
        "element[0].b",
        &["no body named `dsk`", "`disk`", "`ground`"],
    );

    let text = base_plus(
        "[[element]]\ntype = \"point_force\"\nbody = \"rotor\"\nforce = [\"0 N\", \"1 N\", \"0 N\"]\n",
    );
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "body = \"rotor\"")),
        "element[1].body",
        &["no body named `rotor`", "`disk`"],
    );
}

#[test]
fn attached_body_on_missing_node_explains_itself() {
    // With no flexible body in the scene the message used to end in "e.g. " and nothing.
    let text = base_plus(
        "[[component]]\ntype = \"attached_body\"\nname = \"ring\"\nhost = \"rotor.n1\"\nmass = \"1 kg\"\npolar_inertia = \"1e-3 kg m^2\"\ndiametral_inertia = \"1e-3 kg m^2\"\n",
    );
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "host")), "component[1].host", &["no node named `rotor.n1`"]);
    assert!(!e.message.trim_end().ends_with("e.g."), "message trails off without examples: {:?}", e.message);
    assert!(
        e.message.contains("flexible"),
        "message should say that the scene has no flexible body: {:?}",
        e.message
    );
}

#[test]
fn duplicate_names_are_rejected() {
    let text = base_plus(
        "[[component]]\ntype = \"rigid_body\"\nname = \"disk\"\nmass = \"2 kg\"\ninertia = [\"1e-3 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]\n",
    );
    let e = scene_err(&text, &[]);
    let second =
        text.lines().enumerate().filter(|(_, l)| l.contains("name = \"disk\"")).nth(1).map(|(i, _)| i + 1);
    check(&e, second, "component[1].name", &["`disk`", "already used", "component[0]", "unique"]);

    let text = base_plus("[[element]]\ntype = \"gravity\"\nname = \"shaft\"\n");
    let e = scene_err(&text, &[]);
    let second =
        text.lines().enumerate().filter(|(_, l)| l.contains("name = \"shaft\"")).nth(1).map(|(i, _)| i + 1);
    check(&e, second, "element[1].name", &["`shaft`", "already used", "element[0]"]);

    let text = base_with("name = \"disk\"", "name = \"ground\"");
    let e = scene_err(&text, &[]);
    check(
        &e,
        Some(line_of(&text, "name = \"ground\"")),
        "component[0].name",
        &["`ground`", "not a valid name"],
    );
}

// ---------------------------------------------------------------------------------------------
// Out-of-range values

#[test]
fn non_positive_duration_is_rejected() {
    for d in ["-1 s", "0 s"] {
        let text = base_with("duration = \"0.01 s\"", &format!("duration = \"{d}\""));
        let e = scene_err(&text, &[]);
        check(&e, Some(line_of(&text, "duration")), "simulation.duration", &["positive"]);
    }
}

#[test]
fn rtol_outside_its_range_is_rejected() {
    for r in ["0.1", "0.5", "0.0", "-1e-6", "nan"] {
        let text = base_with("rtol = 1e-6", &format!("rtol = {r}"));
        let e = scene_err(&text, &[]);
        check(&e, Some(line_of(&text, "rtol")), "simulation.rtol", &["0 < rtol < 0.1"]);
    }
}

#[test]
fn non_positive_output_rate_is_rejected() {
    for r in ["0 Hz", "-5 kHz"] {
        let text = base_with("rate = \"1 kHz\"", &format!("rate = \"{r}\""));
        let e = scene_err(&text, &[]);
        check(&e, Some(line_of(&text, "rate = ")), "output.rate", &["positive"]);
    }
    let text = base_with("rate = \"1 kHz\"", "rate = \"1 kHz\"\nstart = \"1 s\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "start")), "output.start", &["[0, duration)"]);
}

#[test]
fn negative_mass_is_rejected() {
    let text = base_with("mass = \"1 kg\"", "mass = \"-1 kg\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "mass = ")), "component[0].mass", &["mass must be positive", "-1"]);

    let text = base_with("mass = \"1 kg\"", "mass = \"0 kg\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "mass = ")), "component[0].mass", &["positive"]);
}

#[test]
fn inertia_violating_triangle_inequality_is_rejected() {
    let text = base_with(
        "[\"1e-3 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]",
        "[\"1e-3 kg m^2\", \"1e-3 kg m^2\", \"3e-3 kg m^2\"]",
    );
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "inertia")), "component[0].inertia", &["triangle inequality"]);

    let text = base_with(
        "[\"1e-3 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]",
        "[\"0 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]",
    );
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "inertia")), "component[0].inertia", &["positive"]);

    let text = base_with(
        "[\"1e-3 kg m^2\", \"1e-3 kg m^2\", \"1e-3 kg m^2\"]",
        "[\"1e-3 kg m^2\", \"1e-3 kg m^2\"]",
    );
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "inertia")), "component[0].inertia", &["length 2", "3"]);
}

#[test]
fn non_positive_steps_and_tolerances_are_rejected() {
    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nmax_step = \"-1 ms\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "max_step")), "simulation.max_step", &["positive"]);

    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nstep = \"0 s\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "step")), "simulation.step", &["positive"]);

    let text = base_with("rtol = 1e-6", "rtol = 1e-6\natol = { length = \"0 m\" }");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "atol")), "simulation.atol.length", &["positive"]);
}

#[test]
fn negative_min_step_is_rejected() {
    // Accepted silently today (only compared with max_step, when both are given).
    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nmin_step = \"-1 ms\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "min_step")), "simulation.min_step", &["positive"]);
}

#[test]
fn non_positive_blow_up_limit_is_rejected() {
    // Accepted silently today: the run would then stop at once with a solver "blow-up".
    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nlimits = { length = \"-1 m\" }");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "limits")), "simulation.limits.length", &["positive"]);
}

#[test]
fn unusable_flexible_body_matrix_is_located() {
    let one_node = "[{ name = \"n1\", position = [\"0 m\", \"0 m\", \"0 m\"] }]";
    let zero = "[[0.0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0], [0, 0, 0, 0, 0]]";
    let text = format!(
        "[simulation]\nduration = \"0.01 s\"\n\n[[component]]\ntype = \"linear_flexible_body\"\nname = \"rotor\"\nmatrices_in = \"SI\"\nnodes = {one_node}\nmass = {zero}\nstiffness = {zero}\n"
    );
    let e = scene_err(&text, &[]);
    // The mass matrix is singular: the user needs to be sent to `component[0].mass`, not to
    // an unlocated file-level message.
    check(&e, Some(line_of(&text, "mass = ")), "component[0].mass", &["positive definite"]);
}

// ---------------------------------------------------------------------------------------------
// Contradictions

#[test]
fn rk4_without_step_is_rejected() {
    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nmethod = \"rk4\"");
    let e = scene_err(&text, &[]);
    // `step` is not written, so the line is that of [simulation] or of `method`.
    assert!(
        e.line == Some(line_of(&text, "[simulation]")) || e.line == Some(line_of(&text, "method")),
        "line of {e:?}"
    );
    check(&e, e.line, "simulation.step", &["rk4", "step", "\"1 us\""]);

    let text = base_with("rtol = 1e-6", "rtol = 1e-6\nmethod = \"euler\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "method")), "simulation.method", &["`euler`", "`dopri5`", "`rk4`"]);
}

#[test]
fn unbalance_with_both_forms_is_rejected() {
    let text = base_plus(
        "[[element]]\ntype = \"unbalance\"\nbody = \"disk\"\nmass_eccentricity = \"26 g mm\"\nmass = \"1 g\"\neccentricity = \"26 mm\"\nspeed = \"3000 rpm\"\n",
    );
    let e = scene_err(&text, &[]);
    assert!(e.key.starts_with("element[1]"), "key of {e:?}");
    let table = line_of(&text, "type = \"unbalance\"") - 1;
    let line = e.line.expect("a line");
    assert!((table..table + 7).contains(&line), "line {line} is not in the unbalance table: {e:?}");
    check(&e, e.line, &e.key.clone(), &["`mass`", "`eccentricity`", "`mass_eccentricity`", "not both"]);

    // neither form
    let text = base_plus("[[element]]\ntype = \"unbalance\"\nbody = \"disk\"\nspeed = \"3000 rpm\"\n");
    let e = scene_err(&text, &[]);
    assert!(e.key.starts_with("element[1]"), "key of {e:?}");
    assert!(e.message.contains("`mass_eccentricity`"), "{e:?}");
}

#[test]
fn min_step_not_below_max_step_is_rejected() {
    for (lo, hi) in [("1 ms", "1 ms"), ("2 ms", "1 ms")] {
        let text =
            base_with("rtol = 1e-6", &format!("rtol = 1e-6\nmin_step = \"{lo}\"\nmax_step = \"{hi}\""));
        let e = scene_err(&text, &[]);
        check(
            &e,
            Some(line_of(&text, "min_step")),
            "simulation.min_step",
            &["min_step", "smaller than max_step"],
        );
    }
}

#[test]
fn spring_between_a_body_and_itself_is_rejected() {
    let text = base_with("a = \"ground\"", "a = \"disk\"");
    let e = scene_err(&text, &[]);
    check(&e, Some(line_of(&text, "b = ")), "element[0].b", &["both ends", "`disk`"]);
}

#[test]
fn non_finite_plain_numbers_are_rejected() {
    // TOML allows `inf` and `nan`; a rotation axis or a half-space normal of infinite length
    // normalises to NaN and would poison the state instead of failing with a message.
    let text = base_with(
        "mass = \"1 kg\"",
        "mass = \"1 kg\"\norientation = { axis = [inf, 0, 0], angle = \"1 deg\" }",
    );
    let e = scene_err(&text, &[]);
    assert!(e.key.starts_with("component[0].orientation"), "key of {e:?}");
    check(&e, Some(line_of(&text, "orientation")), &e.key.clone(), &["axis"]);

    let text = base_plus(
        "[[element]]\ntype = \"penalty_contact\"\na = \"ground\"\nb = \"disk\"\nshape_a = { kind = \"half_space\", normal = [0, 0, inf] }\nshape_b = { kind = \"ball\", radius = \"1 cm\" }\nstiffness = \"1e9 N/m\"\n",
    );
    let e = scene_err(&text, &[]);
    assert!(e.key.starts_with("element[1].shape_a"), "key of {e:?}");
    check(&e, Some(line_of(&text, "shape_a")), &e.key.clone(), &["normal"]);
}

// ---------------------------------------------------------------------------------------------
// --set

#[test]
fn set_overrides_values() {
    for set in [
        "disk.mass=\"2 kg\"",
        "component.0.mass=2kg",
        "component.disk.mass=2 kg",
        "component.0.mass=\"2000 g\"",
    ] {
        let scene = load(BASE, &[set]).unwrap_or_else(|e| panic!("--set {set}: {e}"));
        let model = scene.build().unwrap_or_else(|e| panic!("--set {set}: {e}"));
        approx::assert_relative_eq!(model.structure.rigid[0].mass, 2.0, max_relative = 1e-12);
    }
    // without --set the mass is the file's
    let model = load(BASE, &[]).unwrap().build().unwrap();
    approx::assert_relative_eq!(model.structure.rigid[0].mass, 1.0);

    // the quickstart disk
    let model = load(QUICKSTART, &["disk.mass=\"2 kg\""]).unwrap().build().unwrap();
    approx::assert_relative_eq!(model.structure.rigid[0].mass, 2.0, max_relative = 1e-12);

    // values of other kinds and inside arrays and inline tables
    let scene = load(
        BASE,
        &[
            "simulation.duration=\"0.5 s\"",
            "simulation.rtol=1e-9",
            "disk.inertia.0=\"2e-3 kg m^2\"",
            "shaft.stiffness.z=\"1e5 N/m\"",
        ],
    )
    .unwrap();
    approx::assert_relative_eq!(scene.scene.simulation.duration.value(), 0.5);
    approx::assert_relative_eq!(scene.scene.simulation.rtol, 1e-9);
    let model = scene.build().unwrap();
    approx::assert_relative_eq!(model.structure.rigid[0].inertia[(0, 0)], 2e-3, max_relative = 1e-12);
    // the echoed table shows the override
    assert_eq!(scene.table["component"][0]["mass"].as_str(), Some("1 kg"));
    let scene = load(BASE, &["disk.mass=3kg"]).unwrap();
    assert_eq!(scene.table["component"][0]["mass"].as_str(), Some("3kg"));

    // a contradiction can be resolved from the command line
    load(BASE, &["simulation.method=rk4", "simulation.step=1us"])
        .expect("rk4 with a step")
        .build()
        .expect("builds");
}

// "`--set path.to.key=value` overrides any value": also those the file does not write.

#[test]
fn set_can_give_an_unwritten_key_of_a_written_table() {
    let scene = load(BASE, &["simulation.step=\"1 us\""]).expect("simulation.step");
    approx::assert_relative_eq!(scene.scene.simulation.step.expect("step").value(), 1e-6);
    let scene = load(BASE, &["disk.position=[\"1 mm\", \"0 m\", \"0 m\"]"]).expect("disk.position");
    let model = scene.build().expect("builds");
    approx::assert_relative_eq!(model.structure.rigid[0].position.x, 1e-3);
}

#[test]
fn set_can_give_an_unwritten_top_level_key() {
    let scene = load(BASE, &["description=\"set from the command line\""])
        .unwrap_or_else(|e| panic!("--set description: {e}"));
    assert_eq!(scene.scene.description.as_deref(), Some("set from the command line"));
}

#[test]
fn set_can_give_a_key_of_an_unwritten_table() {
    let no_output = base_with("[output]\nrate = \"1 kHz\"\n", "");
    let scene = load(&no_output, &["output.rate=\"2 kHz\""])
        .unwrap_or_else(|e| panic!("--set output.rate without [output]: {e}"));
    approx::assert_relative_eq!(scene.scene.output.rate.value(), 2000.0);
}

#[test]
fn bad_set_path_is_reported_as_coming_from_set() {
    let e = scene_err(BASE, &["colour=red"]);
    check(&e, None, "colour", &["colour", "`simulation`", "`component`"]);
    assert!(e.from_override, "{e:?}");
    assert!(e.to_string().contains("(set with --set)"), "{e}");

    let e = scene_err(BASE, &["simulation.tolerance=1e-6"]);
    check(&e, None, "simulation.tolerance", &["unknown key `tolerance`", "`rtol`"]);
    assert!(e.from_override, "{e:?}");

    let e = scene_err(BASE, &["disk.mas=2kg"]);
    check(&e, None, "component[0].mas", &["unknown key `mas`", "`mass`"]);
    assert!(e.from_override, "{e:?}");

    let e = scene_err(BASE, &["component.3.mass=2kg"]);
    assert!(e.from_override && e.line.is_none(), "{e:?}");
    assert!(e.message.contains("index 3") && e.message.contains("1 entries"), "{e:?}");

    let e = scene_err(BASE, &["component.dsk.mass=2kg"]);
    assert!(e.from_override && e.line.is_none(), "{e:?}");
    assert!(e.message.contains("`dsk`") && e.message.contains("`disk`"), "{e:?}");

    let e = scene_err(BASE, &["simulation.duration.x=1"]);
    assert!(e.from_override && e.line.is_none(), "{e:?}");
    assert!(e.message.contains("not a table"), "{e:?}");

    // Override::parse itself
    let m = Override::parse("simulation.duration").unwrap_err();
    assert!(m.contains("path.to.key=value"), "{m}");
    let m = Override::parse("simulation..duration=1 s").unwrap_err();
    assert!(m.contains("empty segment"), "{m}");
}

#[test]
fn bad_set_value_is_reported_as_coming_from_set() {
    let e = scene_err(BASE, &["disk.mass=5 N"]);
    check(&e, None, "component[0].mass", &["expected a mass", "5 N"]);
    assert!(e.from_override, "{e:?}");
    assert!(e.to_string().starts_with("test.toml: `component[0].mass` (set with --set): "), "{e}");

    let e = scene_err(BASE, &["disk.mass=2"]);
    check(&e, None, "component[0].mass", &["bare number 2", "a mass"]);
    assert!(e.from_override, "{e:?}");

    let e = scene_err(BASE, &["simulation.duration=5"]);
    check(&e, None, "simulation.duration", &["bare number 5", "a time"]);
    assert!(e.from_override, "{e:?}");

    let e = scene_err(BASE, &["simulation.rtol=0.5"]);
    check(&e, None, "simulation.rtol", &["0 < rtol < 0.1"]);
    assert!(e.from_override, "{e:?}");

    let e = scene_err(BASE, &["shaft.b=dsk"]);
    check(&e, None, "element[0].b", &["no body named `dsk`", "`disk`"]);
    assert!(e.from_override, "{e:?}");

    // an error in a key next to an overridden one keeps the file's line
    let text = base_with("mass = \"1 kg\"", "mass = 1");
    let e = scene_err(&text, &["disk.inertia.0=\"1e-3 kg m^2\""]);
    check(&e, Some(line_of(&text, "mass = 1")), "component[0].mass", &["bare number"]);
    assert!(!e.from_override, "{e:?}");
}

// ---------------------------------------------------------------------------------------------
// Output channels (checked when the run starts)

#[test]
fn unknown_output_channel_lists_channels() {
    for (channel, expect) in [
        ("disk.positon", "`disk.position.x`"),
        ("shaft.forc", "`shaft.force.x`"),
        ("dsk", "`disk.position.x`"),
    ] {
        let text = base_with("rate = \"1 kHz\"", &format!("rate = \"1 kHz\"\nchannels = [\"{channel}\"]"));
        let scene = load(&text, &[]).expect("loads");
        let dir = tempfile::tempdir().expect("tempdir");
        let result = run(
            &scene,
            RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None },
        );
        match result {
            Err(RunError::Scene(e)) => {
                assert!(e.key.starts_with("output.channels"), "key of {e:?}");
                check(
                    &e,
                    Some(line_of(&text, "channels")),
                    &e.key.clone(),
                    &[&format!("no channel `{channel}`"), expect],
                );
            }
            Err(other) => panic!("channel {channel:?}: expected a scene error, got {other}"),
            Ok(_) => panic!("channel {channel:?}: the run succeeded"),
        }
    }
    // and a good one runs
    let text =
        base_with("rate = \"1 kHz\"", "rate = \"1 kHz\"\nchannels = [\"disk.position\", \"shaft.force.y\"]");
    let scene = load(&text, &[]).expect("loads");
    let dir = tempfile::tempdir().expect("tempdir");
    let summary = run(
        &scene,
        RunOptions { out_dir: dir.path().to_path_buf(), duration: None, progress: None, stop: None },
    )
    .expect("runs");
    assert_eq!(summary.channels, 4);
}

// ---------------------------------------------------------------------------------------------
// Every message is one line

#[test]
fn every_message_is_one_clear_line() {
    // The toml deserialiser appends "\nin `mass`\n\n\nin `component`\n" to serde errors; the
    // loader must not pass that on (it once did, and put " (it is required here)" after it).
    let cases: Vec<(String, Vec<&str>)> = vec![
        (base_with("name = \"minimal\"", "name = \"minimal\"\ncolour = 1"), vec![]),
        (base_with("rtol = 1e-6", "rtol = 1e-6\nfoo = 1"), vec![]),
        (base_with("mass = \"1 kg\"", "mas = \"1 kg\""), vec![]),
        (base_with("mass = \"1 kg\"\n", ""), vec![]),
        (base_with("duration = \"0.01 s\"\n", ""), vec![]),
        (base_with("mass = \"1 kg\"", "mass = 1"), vec![]),
        (base_with("duration = \"0.01 s\"", "duration = 0.01"), vec![]),
        (base_with("mass = \"1 kg\"", "mass = \"5 N\""), vec![]),
        (base_with("mass = \"1 kg\"", "mass = \"5 pound\""), vec![]),
        (base_with("type = \"rigid_body\"", "type = \"rigid_bod\""), vec![]),
        (base_with("type = \"spring_damper\"", "type = \"spring\""), vec![]),
        (base_with("type = \"rigid_body\"\n", ""), vec![]),
        (base_with("{ y = \"1e5 N/m\" }", "{ y = 1e5 }"), vec![]),
        (base_with("rtol = 1e-6", "rtol = 1e-6\nmethod = \"euler\""), vec![]),
        (BASE.to_string(), vec!["disk.mass=5 N"]),
        (BASE.to_string(), vec!["simulation.foo=1"]),
        (String::new(), vec![]),
    ];
    let mut bad = Vec::new();
    for (text, sets) in &cases {
        let e = scene_err(text, sets);
        let shown = e.to_string();
        if shown.contains('\n') || e.message.trim() != e.message {
            bad.push(format!("{:?} (key `{}`)", e.message, e.key));
        }
    }
    assert!(
        bad.is_empty(),
        "{} of {} messages are not one line:\n{}",
        bad.len(),
        cases.len(),
        bad.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// No panics

/// Load and build; Ok or Err are both fine, a panic is not.
fn no_panic(text: &str, sets: &[Override]) -> Result<(), String> {
    catch_unwind(AssertUnwindSafe(|| {
        if let Ok(scene) = LoadedScene::from_str(text, FILE, PathBuf::new(), sets) {
            let _ = scene.build();
        }
    }))
    .map_err(|p| {
        p.downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

#[test]
fn mangled_scenes_never_panic() {
    let mut variants: Vec<String> = Vec::new();
    for base in [QUICKSTART, BASE] {
        let lines: Vec<&str> = base.lines().collect();
        // every line deleted, one at a time
        for i in 0..lines.len() {
            let mut v = lines.clone();
            v.remove(i);
            variants.push(v.join("\n"));
        }
        // every value replaced
        let replacements = [
            "1",
            "\"x\"",
            "[]",
            "{}",
            "-1",
            "0",
            "nan",
            "inf",
            "1e308",
            "\"\"",
            "true",
            "\"-1 kg\"",
            "\"0 s\"",
            "\"1e999 m\"",
            "[1, 2, 3]",
            "[\"x\", \"y\", \"z\"]",
            "{ a = 1 }",
        ];
        for (i, line) in lines.iter().enumerate() {
            if let Some((key, _)) = line.split_once(" = ") {
                for r in replacements {
                    let mut v: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
                    v[i] = format!("{key} = {r}");
                    variants.push(v.join("\n"));
                }
            }
        }
        // every quoted string replaced (entries of inline arrays and tables too)
        let quotes: Vec<usize> = base.match_indices('"').map(|(i, _)| i).collect();
        for pair in quotes.chunks_exact(2) {
            for r in ["\"x\"", "1", "\"-1 kg\"", "\"0 N/m\""] {
                variants.push(format!("{}{r}{}", &base[..pair[0]], &base[pair[1] + 1..]));
            }
        }
        // every prefix of the file (truncations at every character)
        for (i, _) in base.char_indices() {
            variants.push(base[..i].to_string());
        }
        // a non-ASCII character inserted at every line start
        for i in 0..lines.len() {
            let mut v: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            v[i] = format!("µ{}", v[i]);
            variants.push(v.join("\n"));
        }
    }
    let mut panics = Vec::new();
    for v in &variants {
        if let Err(m) = no_panic(v, &[]) {
            panics.push(format!("panic {m:?} on:\n{v}"));
        }
    }
    assert!(
        panics.is_empty(),
        "{} of {} variants panicked; first:\n{}",
        panics.len(),
        variants.len(),
        panics[0]
    );
}

#[test]
fn odd_set_overrides_never_panic() {
    let sets = [
        "component=1",
        "component.0=1",
        "component.0.inertia.5=1",
        "component.0.inertia.x=1",
        "component.-1.mass=1 kg",
        "element.0.stiffness=1",
        "shaft=1",
        "disk=[]",
        "name.x=1",
        "simulation=1",
        "simulation.atol.length.x=1",
        "simulation.duration=[\"1 s\"]",
        "element.99=1",
        "output.channels.0=x",
        "unbalance.mass=1",
        "disk.mass=",
        "disk.mass=\"",
        "disk.mass=µ",
        "disk.type=gravity",
        "shaft.type=rigid_body",
    ];
    let mut panics = Vec::new();
    for base in [QUICKSTART, BASE] {
        for s in sets {
            let o = Override::parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
            if let Err(m) = no_panic(base, &[o]) {
                panics.push(format!("--set {s}: panic {m:?}"));
            }
        }
    }
    assert!(panics.is_empty(), "{}", panics.join("\n"));
}
