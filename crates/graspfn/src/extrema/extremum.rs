//! What the extrema stage gives: extrema of the diameter or radius function with their
//! contacts, ramps, and the sign runs of the derivative.

pub use crate::error::AnalysisError;
use crate::geom::Point;
use crate::hull::feature::Feature;
use crate::pair::run::Run;

/// A local maximum or minimum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Local maximum.
    Max,
    /// Local minimum.
    Min,
}

impl Kind {
    /// `"max"` or `"min"`.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Max => "max",
            Kind::Min => "min",
        }
    }
}

/// Which features touch the jaws at an extremum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ContactKind {
    /// Two vertices (diameter).
    VertexVertex,
    /// A vertex and an arc or a straight edge lying flush (diameter).
    VertexArc,
    /// Two arcs or edges (diameter).
    ArcArc,
    /// A vertex (radius).
    Vertex,
    /// An arc or a flush edge (radius).
    Arc,
}

impl ContactKind {
    /// The spec's name: `vertex-vertex`, `vertex-arc`, `arc-arc`, `vertex`, `arc`.
    pub fn name(self) -> &'static str {
        match self {
            ContactKind::VertexVertex => "vertex-vertex",
            ContactKind::VertexArc => "vertex-arc",
            ContactKind::ArcArc => "arc-arc",
            ContactKind::Vertex => "vertex",
            ContactKind::Arc => "arc",
        }
    }
}

/// The features touching a jaw, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// The kind of contact.
    pub kind: ContactKind,
    /// The contact points: a vertex before an arc; otherwise the `+n` jaw's first.
    pub points: Vec<Point>,
    /// The features, in the order of `points`.
    pub features: Vec<Feature>,
    /// The curve parameter of each point on an arc (`None` for vertices and segments).
    pub params: Vec<Option<f64>>,
}

/// An extremum of the diameter or radius function.
#[derive(Clone, Debug, PartialEq)]
pub struct Extremum {
    /// Maximum or minimum.
    pub kind: Kind,
    /// Jaw direction `θ`, radians, in `[0, period)`.
    pub angle: f64,
    /// The diameter or radius there.
    pub value: f64,
    /// What touches the jaws.
    pub contact: Contact,
}

/// An interval of constant value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ramp {
    /// Start jaw direction, in `[0, period)`.
    pub from: f64,
    /// End jaw direction, `from < to ≤ from + period`.
    pub to: f64,
    /// The constant value.
    pub value: f64,
}

/// Which function: the diameter (period π) or the radius about a center (period 2π).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Which {
    /// `d(θ)`.
    Diameter,
    /// `r(θ)` about this center of mass.
    Radius(Point),
}

/// The extrema of one function, with the sign runs that the transfer functions are made
/// of.
#[derive(Clone, Debug, PartialEq)]
pub struct Extrema {
    /// Which function.
    pub which: Which,
    /// π for the diameter, 2π for the radius.
    pub period: f64,
    /// Extrema sorted by angle, in `[0, period)`.
    pub extrema: Vec<Extremum>,
    /// Intervals of constant value.
    pub ramps: Vec<Ramp>,
    /// Sign runs of the derivative over one period (circular: the last run continues
    /// to the first run's start plus the period). Adjacent runs differ in sign.
    pub runs: Vec<Run>,
    /// The smallest `T` dividing the period with `f(θ + T) = f(θ)`, judged from the
    /// extrema and ramps.
    pub symmetry: f64,
}
