//! The transfer stage: transfer functions (paper §2.3 and the appendix): squeeze `S`, push `P` and
//! push-grasp `G`, each a circular sequence of *steps* and *ramps*.
//!
//! Fact 1 (grasping minimises diameter) and Fact 2 (pushing minimises radius) say that a
//! part starting at `θ` turns down its potential, `d` or `r`, to the bottom of its valley:
//! where the derivative is negative it turns towards larger `θ` and stops at the end of
//! its run; where positive, towards smaller `θ`, stopping at the run's start; where zero
//! (a ramp) it does not turn at all. So each run of the derivative's sign maps to one
//! angle, a run of negative sign and the positive run after it map to the minimum
//! between them and form one *step* `[max, next max)`, and a zero run is a *ramp*
//! where `F(θ) = θ`. Steps and ramps are left-closed and right-open (§2.3).
//!
//! Every function is kept *lifted*: angles on the real line, with
//! `F(θ + period) = F(θ) + period`, and `F` non-decreasing. The image of an interval
//! `[x, y]` is then simply `[F(x), F(y)]`, which is what the planner and the verifier
//! rely on.
//!
//! Fact 3 makes the push-grasp the composition `G = S ∘ P`, lifted: after the push the
//! part sits at `p = P(θ)` and the squeeze turns it, continuously, to the bottom of the
//! valley of `d` that holds `p`, so `G(θ) = S(p)` with `S` lifted. The conventions write
//! this as `p + δ` with `δ = S(p mod 180°) − (p mod 180°)` wrapped into `(−90°, 90°]`;
//! the two agree wherever the squeeze turns the part by at most 90°, and where a
//! valley is wider than that (a part with a single step, such as the flint stone) the
//! lifted composition follows the part's real rotation and the wrapped one does not.
//!
//! Takes the extrema of `d` and `r` and gives the [`Transfer`] functions.
//!
//! | module | what |
//! |---|---|
//! | [`function`] | the lifted function and what plans ask of it |
//! | [`build`] | the functions from sign runs, and the push-grasp composition |

pub mod build;
pub mod function;

pub use build::pieces_of_runs;
pub use function::{
    largest_jump, Breakpoint, PieceKind, Transfer, TransferKind, TransferPiece, PIECE_ANGLE,
};
