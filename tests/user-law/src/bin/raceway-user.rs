//! The raceway command line with this crate's plugins linked in (docs/plugins.md, "Ship your
//! binary"): `raceway-user run scene.toml --out DIR` accepts `user_linear` and
//! `user_sliding_puck` next to every built-in type.

// Naming the crate links it, so typetag registers its law and element in this binary.
use raceway_user_law as _;

fn main() -> std::process::ExitCode {
    raceway::cli::main()
}
