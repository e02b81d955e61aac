//! The part as every later stage sees it: one closed outline of arcs, counterclockwise,
//! optional holes, an optional center of mass, and the tolerances of its size. Only
//! [`Part::new`] (the validation, `validate.rs`) makes one.

use crate::curve::arc::{Arc, ArcOrigin};
use crate::geom::Point;
use crate::tolerance::Tolerance;

/// The largest magnitude of a coordinate that graspfn accepts.
pub const COORDINATE_LIMIT: f64 = 1e12;

/// The largest number of arcs (or polygon vertices) of one part, outline and holes
/// together.
pub const ARC_LIMIT: usize = 2_000_000;

/// One closed boundary as given: arcs, or a polygon's vertices.
#[derive(Clone, Debug, PartialEq)]
pub enum LoopInput {
    /// Arcs in boundary order, each running either way.
    Arcs(Vec<Arc>),
    /// The vertices of a polygon, in order; the closing edge is implied.
    Polygon(Vec<Point>),
}

/// A closed boundary after validation: arcs joined end to end, counterclockwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Loop {
    /// The arcs, each starting where the previous one ends.
    pub arcs: Vec<Arc>,
    /// Whether every arc is a straight segment.
    pub polygonal: bool,
    /// For each arc, where it came from in the file: its index there, and whether it
    /// was turned round (then the file's parameter is `1 − t`).
    pub origin: Vec<ArcOrigin>,
}

impl Loop {
    /// The vertices where consecutive arcs meet, starting with the first arc's start.
    pub fn vertices(&self) -> Vec<Point> {
        self.arcs.iter().map(Arc::start).collect()
    }
}

/// A validated part.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// The part's name.
    pub name: String,
    /// The unit of length of its coordinates, if the file says.
    pub units: Option<String>,
    /// The outer boundary, counterclockwise.
    pub outline: Loop,
    /// Holes, each counterclockwise (their area is subtracted).
    pub holes: Vec<Loop>,
    /// The center of mass given by the file, overriding the computed one.
    pub center_of_mass: Option<Point>,
    /// Tolerances for this part's size.
    pub tolerance: Tolerance,
}

impl Part {
    /// Every loop: the outline first, then the holes.
    pub fn loops(&self) -> impl Iterator<Item = &Loop> {
        std::iter::once(&self.outline).chain(&self.holes)
    }

    /// Whether every arc of the outline is a straight segment.
    pub fn is_polygon(&self) -> bool {
        self.outline.polygonal
    }
}
