//! The hull stage: the convex hull of the part's outline (paper §2.2), whose diameter
//! and radius functions are the part's, as a circular list of features, and the
//! antipodal feature pairs that touch the jaws (§3.2).
//!
//! Takes a validated part and gives its [`Hull`]: vertices and edges (straight segments
//! and strictly convex arcs), each feature with the range of outward normals at which
//! it supports the part; and, from the hull, the contact feature pairs with the normals
//! over which each pair is in contact, in one linear pass.
//!
//! | module | what |
//! |---|---|
//! | [`feature`] | the hull's types, its features and support queries |
//! | [`polygon`] | the hull of a polygon (Melkman) |
//! | [`curved`] | the hull of a curved boundary (convex runs merged, bitangents) |
//! | [`bridge`] | near-G1 reflex joints bridged in place by their bitangents |
//! | [`antipodal`] | antipodal feature pairs by rotating calipers |

pub mod antipodal;
pub mod bridge;
pub mod chain;
pub mod curved;
pub mod feature;
pub mod polygon;
pub mod runs;

use crate::curve::piece::pieces_of_arcs;
use crate::error::PartError;
use crate::part::boundary::Part;
use crate::part::frame::Frame;
pub use feature::{Edge, Feature, Hull};

impl Hull {
    /// The hull of a polygon's outline moved into `frame`, each vertex moved as Melkman's
    /// algorithm reads it (the same hull as of the moved part, without a copy of it).
    pub fn of_polygon_in(part: &Part, frame: &Frame) -> Hull {
        let arcs = &part.outline.arcs;
        Hull::from_convex_polygon(polygon::melkman_by(arcs.len(), |i| {
            frame.to_local(arcs[i].start())
        }))
    }

    /// The hull of a part's outline: Melkman's algorithm for a polygon, the curved hull
    /// ([`curved::curved_hull`]) otherwise.
    pub fn of_part(part: &Part) -> Result<Hull, PartError> {
        let outline = &part.outline;
        let arcs = &outline.arcs;
        if outline.polygonal {
            return Ok(Hull::from_convex_polygon(polygon::melkman_by(
                arcs.len(),
                |i| arcs[i].start(),
            )));
        }
        let pieces = pieces_of_arcs(arcs, &outline.origin, "boundary")?;
        Ok(curved::curved_hull(&pieces, &part.tolerance))
    }
}
