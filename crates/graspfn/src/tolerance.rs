//! The explicit tolerances of the pipeline, all relative to the part's size.
//!
//! Exact predicates decide the combinatorics that floating point could flip (orientation
//! of three points, in the hull and the simplicity test). What remains are
//! comparisons of computed quantities, and each has one named tolerance here:
//!
//! | name | meaning | value |
//! |---|---|---|
//! | `join` | distance under which two arc ends are the same point | `1e-9 · size` |
//! | `area` | signed area under which a boundary encloses nothing | `1e-12 · size²` |
//! | `angle` | normal angles closer than this are one angle (parallel edges, events that coincide) | `1e-12` rad |
//! | `value` | diameters or radii closer than this are equal (symmetry, ramps) | `1e-9 · size` |
//! | `point` | the rounding of a point or a support value: a length above it is certainly positive | `256 ε · size` |
//! | `sliver` | sign runs narrower than this are rounding noise and are dropped | `1e-9` rad |
//!
//! One more is an angle, not a field: [`SYMMETRY`], within which angles repeat for a
//! symmetry period to be judged (`1e-8` rad).
//!
//! `size` is the diagonal of the part's bounding box, so that scaling a part scales every
//! length tolerance with it and leaves every angle unchanged.

/// Tolerances for one part.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// The part's size: the diagonal of its bounding box.
    pub size: f64,
    /// Two arc ends closer than this meet.
    pub join: f64,
    /// A boundary whose signed area is smaller than this has zero area.
    pub area: f64,
    /// Normal angles (radians) closer than this coincide.
    pub angle: f64,
    /// Lengths (diameters, radii) closer than this are equal.
    pub value: f64,
    /// The rounding of a point or a support value computed from the part's coordinates:
    /// a length is certainly positive when it exceeds this (a thin part's width, `10⁻⁹`
    /// of its length, is far above it; `join` is not).
    pub point: f64,
    /// Sign runs (of `d'`, `r'`, or of the difference of two support functions)
    /// narrower than this, in radians, are rounding noise. Two neighbouring pieces of a
    /// long curved boundary each decide the sign near a shared root with their own
    /// rounding, and may disagree over a few `1e-12` rad (seen on a flower of 10⁵ cubic
    /// arcs), which would put a maximum, a minimum and a maximum at one angle. A genuine
    /// run this narrow is a step of the squeeze function no plan can use, between
    /// extrema whose values agree to far below `value`; for a hull, a feature winning
    /// over a run of width `w` stands out of the bitangent that replaces it by at most
    /// `size · w / 4`, under `join`.
    pub sliver: f64,
}

/// Relative join tolerance.
pub const JOIN_REL: f64 = 1e-9;
/// The default join tolerance of drawings, relative to the drawing's size: CAD exports
/// close their loops within `1e-7` to `1e-4` of a unit (coordinates written to six
/// decimals, splines fitted to a tolerance), far more than the rounding [`JOIN_REL`]
/// allows; the readers close such gaps (with a warning that gives the largest).
pub const JOIN_DRAWING_REL: f64 = 1e-6;
/// Relative area tolerance (of `size²`).
pub const AREA_REL: f64 = 1e-12;
/// Absolute angle tolerance, radians.
pub const ANGLE: f64 = 1e-12;
/// Relative value tolerance.
pub const VALUE_REL: f64 = 1e-9;
/// Relative rounding of points and support values (of `size`).
pub const POINT_REL: f64 = 256.0 * f64::EPSILON;
/// Angles that agree to this are the same when a symmetry is judged (radians): the
/// extrema of a part drawn at `10⁷` with its coordinates rounded to doubles (or of a
/// circle of 64 cubic arcs) repeat to a few `1e-9` rad; the plans made under such a
/// symmetry lose that much of their margin (`Transfer::symmetry_error`).
pub const SYMMETRY: f64 = 1e-8;
/// Sliver width of sign runs, radians.
pub const SLIVER: f64 = 1e-9;

impl Tolerance {
    /// The tolerances for a part of the given size.
    pub fn for_size(size: f64) -> Self {
        let size = if size.is_finite() && size > 0.0 {
            size
        } else {
            1.0
        };
        Tolerance {
            size,
            join: JOIN_REL * size,
            area: AREA_REL * size * size,
            angle: ANGLE,
            value: VALUE_REL * size,
            point: POINT_REL * size,
            sliver: SLIVER,
        }
    }
}
