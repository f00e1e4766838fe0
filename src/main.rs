//! The `raceway` command-line tool.

// Name every plugin crate so typetag registers their types in this binary.
use raceway_bearing as _;
use raceway_tribology as _;

fn main() -> std::process::ExitCode {
    raceway::cli::main()
}
