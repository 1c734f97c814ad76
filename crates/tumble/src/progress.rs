//! Progress reporting for long computations, without tying the library to a terminal.
//!
//! Long operations take `&dyn Progress`; the CLI passes a progress bar, tests and library users
//! pass [`NoProgress`].

/// Receives progress of a long computation. Implementations must be cheap and thread-safe.
pub trait Progress: Sync {
    /// Announce the total amount of work (in the operation's own units, e.g. iterations).
    fn start(&self, total: u64);
    /// Report `done` more units finished.
    fn advance(&self, done: u64);
}

/// Ignores all progress.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoProgress;

impl Progress for NoProgress {
    fn start(&self, _total: u64) {}
    fn advance(&self, _done: u64) {}
}
