//! Cooperative cancellation: a computation run under a deadline ([`with_deadline`]) stops
//! at the next [`checkpoint`] past it, so that a server's worker is free when its time
//! limit ends instead of when the computation would have.
//!
//! The long loops of the pipeline (feature pairs, extrema, the planner's stages, the
//! independent check's simulation) call [`checkpoint`]. Outside [`with_deadline`] it
//! costs a thread-local read; inside, it reads the clock every [`EVERY`] calls. Past the
//! deadline it unwinds with a private payload (by `resume_unwind`, which runs no panic
//! hook: nothing is printed), which [`with_deadline`] catches and turns into
//! [`Cancelled`]; every other panic goes on unwinding as it was. The computation's state
//! is its own and is dropped on the way, so nothing half-done is left behind.

use std::cell::Cell;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::time::Instant;

/// Checkpoints between two readings of the clock.
pub const EVERY: u32 = 64;

/// The computation ran past its deadline and was stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the computation ran past its deadline and was stopped")]
pub struct Cancelled;

thread_local! {
    /// This thread's deadline, and the checkpoints since the clock was read.
    static DEADLINE: Cell<Option<(Instant, u32)>> = const { Cell::new(None) };
}

/// Stops the computation if it runs under a deadline that has passed (see the module).
#[inline]
pub fn checkpoint() {
    DEADLINE.with(|d| {
        if let Some((at, n)) = d.get() {
            if n >= EVERY {
                if Instant::now() >= at {
                    resume_unwind(Box::new(Cancelled));
                }
                d.set(Some((at, 0)));
            } else {
                d.set(Some((at, n + 1)));
            }
        }
    })
}

/// Runs `f` on this thread, stopped at the first [`checkpoint`] past `deadline`.
pub fn with_deadline<T>(deadline: Instant, f: impl FnOnce() -> T) -> Result<T, Cancelled> {
    let before = DEADLINE.with(|d| d.replace(Some((deadline, EVERY))));
    let r = catch_unwind(AssertUnwindSafe(f));
    DEADLINE.with(|d| d.set(before));
    match r {
        Ok(t) => Ok(t),
        Err(p) if p.is::<Cancelled>() => Err(Cancelled),
        Err(p) => resume_unwind(p),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_loop_stops_at_its_deadline_and_others_run_on() {
        let t0 = Instant::now();
        let r = with_deadline(t0 + Duration::from_millis(50), || loop {
            checkpoint();
        });
        assert_eq!(r, Err::<(), _>(Cancelled));
        assert!(t0.elapsed() < Duration::from_secs(2));
        // Without a deadline, checkpoints do nothing.
        for _ in 0..10 * EVERY {
            checkpoint();
        }
        assert_eq!(with_deadline(t0 + Duration::from_secs(60), || 7), Ok(7));
        // Another panic is not a cancellation.
        let p = catch_unwind(|| with_deadline(t0 + Duration::from_secs(60), || panic!("bug")));
        assert!(p.is_err());
    }
}
