//! SIGTERM and SIGINT (a scheduler's time limit, Ctrl-C) as a stop request: the run finishes
//! its step, writes a checkpoint and `status = "interrupted"`, and the command exits with code 3.
//! The handler is installed with `SA_RESETHAND`, so a second signal kills the process as
//! usual (for a user who does not want to wait for the checkpoint).

use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

#[cfg(unix)]
extern "C" fn on_signal(_: libc::c_int) {
    // only an atomic store: async-signal-safe
    STOP.store(true, Ordering::SeqCst);
}

/// Install the handlers (idempotent) and return the flag they set.
pub fn stop_flag() -> &'static AtomicBool {
    #[cfg(unix)]
    for sig in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: a zeroed sigaction with a handler that only stores an atomic is valid; the
        // previous disposition is not needed.
        unsafe {
            let mut action: libc::sigaction = std::mem::zeroed();
            action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
            action.sa_flags = libc::SA_RESETHAND;
            libc::sigemptyset(&mut action.sa_mask);
            libc::sigaction(sig, &action, std::ptr::null_mut());
        }
    }
    &STOP
}

/// Whether a stop was requested.
pub fn stopped() -> bool {
    STOP.load(Ordering::SeqCst)
}
