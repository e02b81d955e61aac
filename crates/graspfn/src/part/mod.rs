//! The part stage: a part file's arcs made into a part that every later stage may rely
//! on (paper §2.2, "Part Assumptions"), with its area and center of mass.
//!
//! Takes the loops that a reader (`read`) gives, as arcs or polygon vertices,
//! and gives a [`Part`]: one simple, closed, counterclockwise outline of positive area,
//! holes inside it, the tolerances of its size; or an error that names the place.
//!
//! | module | what |
//! |---|---|
//! | [`boundary`] | the part's types: loops of arcs, the part, its limits |
//! | [`validate`] | [`Part::new`]: joining, orienting and checking the loops |
//! | [`simple`] | the simplicity test (a linear star test, then the Shamos–Hoey sweep; exact predicates) |
//! | [`clearance`] | how far the boundary is from crossing itself |
//! | [`flatten`] | curved loops flattened for the simplicity test |
//! | [`frame`] | the part's own frame: moved to its middle, scaled to unit size |
//! | [`mass`] | area and center of mass of the region, by Green's theorem |

pub mod boundary;
pub mod clearance;
pub mod flatten;
pub mod frame;
pub mod mass;
pub mod simple;
pub mod validate;

pub use boundary::{Loop, LoopInput, Part, ARC_LIMIT, COORDINATE_LIMIT};
pub use flatten::inside_polygon;
pub use frame::Frame;
pub use mass::region_moments;
