//! The dev profile's list of compile-time crates (root `Cargo.toml`, `[profile.dev.package]`)
//! is exactly the set of packages that only the build runs: proc macros, the crates they use,
//! and build-script helpers. Those compile unoptimised; everything else the tests link compiles
//! at opt-level 3. A new dependency that brings a proc macro would otherwise compile it at
//! opt-level 3 (slow to build, no faster to run), and a stale name would make cargo warn.
//!
//! "Only the build runs" is computed from `cargo metadata` for this host: walk from the
//! workspace members along normal and dev dependencies, never into a proc macro and never along
//! a build dependency; every package not reached is build-only.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

/// The packages no workspace member links at run time, for this host.
fn build_only_packages() -> BTreeSet<String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let host =
        String::from_utf8(Command::new("rustc").arg("-vV").output().expect("rustc -vV").stdout).unwrap();
    let host =
        host.lines().find_map(|l| l.strip_prefix("host: ")).expect("rustc -vV names the host").to_string();
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--offline", "--filter-platform", &host])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "cargo metadata failed: {}", String::from_utf8_lossy(&out.stderr));
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();

    let mut name = BTreeMap::new();
    let mut proc_macro = BTreeSet::new();
    for p in meta["packages"].as_array().unwrap() {
        let id = p["id"].as_str().unwrap().to_string();
        let kinds = p["targets"].as_array().unwrap().iter().flat_map(|t| t["kind"].as_array().unwrap());
        if kinds.into_iter().any(|k| k == "proc-macro") {
            proc_macro.insert(id.clone());
        }
        name.insert(id, p["name"].as_str().unwrap().to_string());
    }
    let nodes: BTreeMap<&str, &serde_json::Value> =
        meta["resolve"]["nodes"].as_array().unwrap().iter().map(|n| (n["id"].as_str().unwrap(), n)).collect();

    let mut linked = BTreeSet::new();
    let mut stack: Vec<&str> =
        meta["workspace_members"].as_array().unwrap().iter().map(|m| m.as_str().unwrap()).collect();
    while let Some(id) = stack.pop() {
        if !linked.insert(id) {
            continue;
        }
        for dep in nodes[id]["deps"].as_array().unwrap() {
            let to = dep["pkg"].as_str().unwrap();
            let run_time = dep["dep_kinds"]
                .as_array()
                .unwrap()
                .iter()
                .any(|k| k["kind"].is_null() || k["kind"] == "dev");
            if run_time && !proc_macro.contains(to) {
                stack.push(to);
            }
        }
    }
    let linked_names: BTreeSet<&String> = linked.iter().map(|id| &name[*id]).collect();
    nodes
        .keys()
        .filter(|id| !linked.contains(**id))
        .map(|id| name[*id].clone())
        .filter(|n| !linked_names.contains(n))
        .collect()
}

/// The names the root manifest's `[profile.dev.package]` sets to opt-level 0.
fn unoptimised_in_manifest() -> BTreeSet<String> {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml")).unwrap();
    let manifest: toml::Table = toml::from_str(&text).unwrap();
    let packages = manifest["profile"]["dev"]["package"].as_table().expect("[profile.dev.package]");
    assert_eq!(packages["*"]["opt-level"].as_integer(), Some(3), "dependencies run optimised");
    packages
        .iter()
        .filter(|(_, v)| v.get("opt-level").and_then(|o| o.as_integer()) == Some(0))
        .map(|(k, _)| k.clone())
        .collect()
}

#[test]
fn the_unoptimised_list_is_exactly_the_build_only_packages() {
    let (want, have) = (build_only_packages(), unoptimised_in_manifest());
    assert!(
        want.contains("syn") && want.contains("serde_derive"),
        "the walk finds the proc macros: {want:?}"
    );
    let add: Vec<String> = want.difference(&have).map(|n| format!("{n} = {{ opt-level = 0 }}")).collect();
    let remove: Vec<&String> = have.difference(&want).collect();
    assert!(
        add.is_empty() && remove.is_empty(),
        "root Cargo.toml [profile.dev.package]: add\n  {}\nand remove {remove:?}",
        add.join("\n  ")
    );
}
