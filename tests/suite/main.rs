//! The integration tests, one binary (`cargo test --workspace --test suite`). Each file of this
//! folder is a module: one subject (the CLI, the paper's results, reliability, ...), its tests
//! filtered by the module name (`cargo test --workspace --test suite reliability::`).
//!
//! Why one binary and not one per file: every integration test binary links the whole
//! simulator and its dependencies, and compiles its own copies of the generic code it uses.
//! With 29 binaries that was a large part of CI's build; and each binary ran alone, so one long
//! test (the Python package's build, a paper figure) left the other core idle. In one binary
//! the test harness spreads every test over the cores. Nothing here changes process-wide state
//! (no `set_current_dir`, no environment writes), which one process for all tests requires.

// Link the facade (and through it every plugin), as the CLI does.
use raceway as _;

mod common;
mod support;

mod build_profile;
mod cli;
mod cli_analyses;
mod cli_plot;
mod cli_sweep;
mod coupled_system;
mod custom_element;
mod deep_groove_dynamic;
mod dynamic_bearing;
mod engine_physics;
mod fuzz_scenes;
mod layout;
mod life_runs;
mod module_graph;
mod paper_results;
mod penalty_contact;
mod performance;
mod power_balance;
mod python_package;
mod quasistatic;
mod rapier_crosscheck;
mod reliability;
mod report;
mod roller_dynamics;
mod roller_scenes;
mod rotor;
mod rotor_model;
mod rotor_outputs;
mod scene_errors;
mod scene_loading;
