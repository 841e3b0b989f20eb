//! Ctrl-C and SIGTERM during `vfmoor run`: the handler only raises a flag; the run loop sees it
//! after the coupling step in progress, and the run ends as an interrupted one with its outputs
//! written up to that step.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Makes SIGINT and SIGTERM ask the running loop to stop (once per process).
pub fn install() {
    // A second call (tests run several commands in one process) keeps the first handler.
    let _ = ctrlc::set_handler(request);
}

/// Asks the running loop to stop after its current step.
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Whether a stop was asked for.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}
