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
//! | [`pairs`] | a chain's stages by the pairs of starts and ends that can be widest, proved equal to the scan |
//! | [`widest`] | one stage by the scan: the widest interval under a limit, and the rule of its ties |
//! | [`envelope`] | the envelope of a tolerance class, and Goldberg's planner on it |
//! | [`com`] | push-grasp plans for a center of mass anywhere in a disc (polygons) |
//! | [`shape`] | plans for vertices anywhere in discs about their places (polygons) |
//! | [`queues`] | the pair search's first-index tree and its wake-up buckets |
//! | [`propagate`] | every orientation propagated through the transfer function, and the margin |
//! | [`robustness`] | plan length against gripper angle error |

pub mod com;
pub mod envelope;
pub mod goldberg;
pub mod pairs;
pub mod propagate;
pub mod queues;
pub mod robustness;
pub mod shape;
pub mod widest;

pub use goldberg::{largest_angle_error, plan, plan_for, Plan, PlanKind, Stage, STRICT};
