//! The report's pictures, each an SVG document as a `String`:
//!
//! * [`part_svg`]: the part with its hull, center of mass, the contact chord of every
//!   diameter extremum and the jaws at the first minimum (Figs. 7, 10); beside it the
//!   radius extrema as lines from the center of mass (Fig. 14);
//! * [`function_svg`]: the diameter or radius function with its extrema and ramps
//!   (Fig. 2 top);
//! * [`transfer_svg`]: a squeeze, push or push-grasp function as steps and ramps, with
//!   the planner's intervals shaded (Fig. 2 bottom, Figs. 11, 15, 16);
//! * [`plan_svg`]: traces of a plan from several initial orientations (Figs. 12, 17).
//!
//! Every mark that a reader or a test may look for carries a `class` and `data-*`
//! attributes: `class="extremum max"` (or `min`) with `data-angle-deg`, `class="ramp"`,
//! `class="piece step"`, `class="plan-interval"`, `class="trace-cell"`,
//! `class="no-plan"`. Angles in `data-*` attributes are degrees in full precision.
//!
//! | module | picture |
//! |---|---|
//! | [`part`] | `part.svg` |
//! | [`function`] | `diameter.svg`, `radius.svg` |
//! | [`transfer`] | `squeeze.svg`, `push.svg`, `push_grasp.svg` |
//! | [`plan`] | `plan-squeeze.svg`, `plan-push-grasp.svg` |
//! | [`common`] | what they share |

pub mod common;
pub mod function;
pub mod part;
pub mod plan;
pub mod robustness;
pub mod transfer;

pub use common::max_radius;
pub use function::{function_svg, Function};
pub use part::part_svg;
pub use plan::plan_svg;
pub use robustness::robustness_svg;
pub use transfer::transfer_svg;
