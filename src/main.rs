//! The `raceway` command-line tool.

// Name every plugin crate so typetag registers their types in this binary.
use raceway_bearing as _;
use raceway_roller as _;
use raceway_tribology as _;

fn main() -> std::process::ExitCode {
    // Die quietly when stdout is a closed pipe (`raceway info scene.toml | head`), as Unix tools do,
    // instead of panicking in println!.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    raceway::cli::main()
}
