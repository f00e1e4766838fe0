//! Fault injection for the reliability tests: failures that are hard to cause on demand (a disk
//! that fills mid-row, a kill in the middle of a checkpoint write), switched on by environment
//! variables that a test sets for one child process. Unset, they cost one cached look-up.
//!
//! - `RACEWAY_FAULT_WRITE_BYTES=N`: `channels.npy` accepts N bytes of rows, then its writes
//!   fail as on a full disk (part of the last write lands).
//! - `RACEWAY_FAULT_ABORT_IN_CHECKPOINT=K`: the process aborts half-way through writing its K-th
//!   checkpoint (1-based), as a kill -9 at that moment would leave it.

use std::sync::OnceLock;

fn env_u64(name: &str) -> Option<u64> {
    std::env::var(name).ok()?.trim().parse().ok()
}

/// Bytes of rows `channels.npy` may take before its writes fail.
pub(crate) fn write_budget() -> Option<u64> {
    static V: OnceLock<Option<u64>> = OnceLock::new();
    *V.get_or_init(|| env_u64("RACEWAY_FAULT_WRITE_BYTES"))
}

/// The checkpoint (1-based) in whose write the process aborts.
pub(crate) fn abort_in_checkpoint() -> Option<u64> {
    static V: OnceLock<Option<u64>> = OnceLock::new();
    *V.get_or_init(|| env_u64("RACEWAY_FAULT_ABORT_IN_CHECKPOINT"))
}
