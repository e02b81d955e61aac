//! The part's own frame: its coordinates moved to its own middle and scaled by a power
//! of two to a size near one, so that no computation depends on where the part sits or
//! how large it is drawn.
//!
//! A CAD drawing puts a part of 1 mm at its machine coordinates, `(10⁹, 10⁹)`: every
//! product of coordinates there carries rounding of `10⁻⁷` of the part, and a support
//! value `P·u(φ)` is the small difference of two large numbers. Moved by the middle `o`
//! of its bounding box, the part's coordinates are exact differences `x − o` wherever
//! `x` and `o` are within a factor of two of each other (Sterbenz's lemma), which is
//! every coordinate of a part far from the origin, and otherwise within an ulp of the
//! part's size. The scale `2ᵏ` is exact, and keeps a part of `10⁻¹²⁰` (or of `10⁹`) from
//! underflowing (or overflowing) in the products of the predicates and the error bounds.
//! Angles are the same in both frames; lengths scale by `2ᵏ`, areas by `4ᵏ`. A part
//! within a few of its sizes of the origin is not moved, only scaled: its coordinates
//! then stay exactly as given.

use crate::curve::arc::{Arc, CircularArc, RationalBezier};
use crate::geom::Point;
use crate::part::boundary::{Loop, Part};
use crate::tolerance::Tolerance;

/// The map from a part file's frame to the part's own: `p ↦ (p − origin) · scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The point that becomes the origin.
    pub origin: Point,
    /// The scale, an exact power of two.
    pub scale: f64,
}

impl Frame {
    /// The identity.
    pub const IDENTITY: Frame = Frame {
        origin: Point::ZERO,
        scale: 1.0,
    };

    /// The frame of points whose bounding box is `(lo, hi)`.
    pub fn of_box(lo: Point, hi: Point) -> Frame {
        let origin = lo.midpoint(hi);
        // f64::hypot, not kurbo's: the squares of a part of 1e-300 underflow.
        let size = (hi.x - lo.x).hypot(hi.y - lo.y);
        let scale = if size.is_finite() && size > 0.0 {
            2f64.powi(-(size.log2().round() as i32))
        } else {
            1.0
        };
        // Near the origin already (within a few sizes), the coordinates are kept as they
        // are, only scaled (exactly): a move would round away details below an ulp of the
        // size, such as a vertex 1e-300 off a line, which the exact predicates decide.
        if origin.x.abs().max(origin.y.abs()) <= 8.0 * size {
            // Every bound of the pipeline is relative to the part's size, so a part of
            // ordinary size needs no scaling either: it is analysed as it is.
            if (1e-100..=1e100).contains(&size) {
                return Frame::IDENTITY;
            }
            return Frame {
                origin: Point::ZERO,
                scale,
            };
        }
        Frame { origin, scale }
    }

    /// A point into the part's frame.
    pub fn to_local(&self, p: Point) -> Point {
        Point::new(
            (p.x - self.origin.x) * self.scale,
            (p.y - self.origin.y) * self.scale,
        )
    }

    /// A point back into the file's frame.
    pub fn to_file(&self, p: Point) -> Point {
        Point::new(
            p.x / self.scale + self.origin.x,
            p.y / self.scale + self.origin.y,
        )
    }

    /// A length back into the file's frame (exact).
    pub fn length_to_file(&self, l: f64) -> f64 {
        l / self.scale
    }

    /// An area back into the file's frame (exact).
    pub fn area_to_file(&self, a: f64) -> f64 {
        a / (self.scale * self.scale)
    }

    fn bezier(&self, b: &RationalBezier, inverse: bool) -> RationalBezier {
        RationalBezier {
            ctrl: b
                .ctrl
                .iter()
                .map(|&[x, y, w]| {
                    // The projected point is moved; the weight stays.
                    let p = Point::new(x / w, y / w);
                    let q = if inverse {
                        self.to_file(p)
                    } else {
                        self.to_local(p)
                    };
                    [q.x * w, q.y * w, w]
                })
                .collect(),
        }
    }

    /// A Bézier curve into the part's frame.
    pub fn bezier_to_local(&self, b: &RationalBezier) -> RationalBezier {
        self.bezier(b, false)
    }

    /// A Bézier curve back into the file's frame.
    pub fn bezier_to_file(&self, b: &RationalBezier) -> RationalBezier {
        self.bezier(b, true)
    }

    /// An arc into the part's frame.
    pub fn arc_to_local(&self, a: &Arc) -> Arc {
        self.arc(a)
    }

    fn arc(&self, a: &Arc) -> Arc {
        match a {
            Arc::Segment { from, to } => Arc::Segment {
                from: self.to_local(*from),
                to: self.to_local(*to),
            },
            Arc::Bezier(b) => Arc::Bezier(self.bezier_to_local(b)),
            Arc::Circular(c) => Arc::Circular(CircularArc {
                center: self.to_local(c.center),
                radius: c.radius * self.scale,
                ..*c
            }),
        }
    }

    /// Arcs into the part's frame.
    pub fn arcs_to_local(&self, arcs: &[Arc]) -> Vec<Arc> {
        arcs.iter().map(|a| self.arc(a)).collect()
    }

    /// A loop into the part's frame.
    pub fn loop_to_local(&self, l: &Loop) -> Loop {
        Loop {
            arcs: self.arcs_to_local(&l.arcs),
            polygonal: l.polygonal,
            origin: l.origin.clone(),
        }
    }
}

impl Part {
    /// The part's own frame ([`Frame`]).
    pub fn own_frame(&self) -> Frame {
        // The arcs' ends are enough: the frame need only be near the part, its scale
        // within a factor of the size.
        let (lo, hi) = crate::geom::bounding_box(self.outline.arcs.iter().map(Arc::start));
        Frame::of_box(lo, hi)
    }

    /// The part in the frame `frame`: the same part, validated as it is, moved and
    /// scaled exactly where the numbers allow.
    pub fn in_frame(&self, frame: &Frame) -> Part {
        Part {
            name: self.name.clone(),
            units: self.units.clone(),
            outline: frame.loop_to_local(&self.outline),
            holes: self.holes.iter().map(|h| frame.loop_to_local(h)).collect(),
            center_of_mass: self.center_of_mass.map(|c| frame.to_local(c)),
            tolerance: Tolerance::for_size(self.tolerance.size * frame.scale),
        }
    }
}
