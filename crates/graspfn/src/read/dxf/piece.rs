//! An entity's geometry as the DXF reader hands it on (a [`Piece`]), and what every
//! entity's reading shares: the limit on its size and the check that its numbers are
//! finite. Below both the entities and the splines, which use it alike.

use crate::error::PartError;
use crate::geom::Point;
use crate::read::drawing::Curve;

/// The most vertices, control points or knots of one entity.
pub const ENTITY_LIMIT: usize = 1_000_000;

/// An entity's geometry: closed by its own construction (a `CIRCLE`, a closed polyline,
/// a whole ellipse), or a piece to be joined with others, or with itself where its ends
/// meet (a spline or an open polyline drawn round to its start).
pub struct Piece {
    /// The arcs, each starting where the previous ends.
    pub curves: Vec<Curve>,
    /// Closed by construction, exactly.
    pub closed: bool,
    /// The entity's name (`LINE 1F`, `ARC at line 120`).
    pub name: String,
}

impl Piece {
    /// A piece of the given curves, `None` where every one was degenerate.
    pub fn new(name: &str, curves: Vec<Curve>, closed: bool) -> Option<Piece> {
        (!curves.is_empty()).then(|| Piece {
            curves,
            closed,
            name: name.to_string(),
        })
    }
    /// The start point.
    pub fn start(&self) -> Point {
        self.curves[0].arc.start()
    }
    /// The end point.
    pub fn end(&self) -> Point {
        self.curves[self.curves.len() - 1].arc.end()
    }
}

/// Refuses numbers that are not finite, naming the entity.
pub fn finite(name: &str, xs: &[f64]) -> Result<(), PartError> {
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(PartError::new(name, "a number is not finite"))
    }
}
