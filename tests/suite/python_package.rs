//! The Python package (python/): `scripts/python-check.sh` builds it in a venv under target/
//! and runs its pytest suite (results equal to this CLI's byte for byte, errors, run folders,
//! the examples), so that `cargo test --workspace` runs the Python tests too. It fails, never
//! skips, when Python or PyPI is missing.

use std::process::Command;

#[test]
fn python_package_builds_and_its_tests_pass() {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("bash")
        .arg(format!("{root}/scripts/python-check.sh"))
        .env("RACEWAY_BIN", env!("CARGO_BIN_EXE_raceway"))
        .output()
        .expect("bash runs scripts/python-check.sh");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "scripts/python-check.sh failed:\n{text}");
    println!("{text}");
}
