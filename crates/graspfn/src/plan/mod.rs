//! The plan stage: the shortest sequence of grasp actions that orients the part up to
//! symmetry (paper §2.4; Goldberg 1993, with ramps as in Rao & Goldberg 1995), and its
//! verification.
//!
//! Takes a squeeze or push-grasp [`Transfer`](crate::transfer::Transfer) function and
//! gives a [`Plan`]: world gripper angles, the final orientation, the symmetry up to
//! which it orients, its margin against angle errors, and whether it was verified.
//!
//! | module | what |
//! |---|---|
//! | [`goldberg`] | the planner, backwards from the widest step |
//! | [`verify`] | every orientation propagated through the plan, and the margin |

pub mod goldberg;
pub mod verify;

pub use goldberg::{plan, Plan, PlanKind, Stage, STRICT};
