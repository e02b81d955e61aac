//! graspfn: how to orient a flat part without sensors, with a parallel-jaw gripper.
//!
//! The pipeline follows Rao and Goldberg, "Computing grasp functions" (the seed paper),
//! and Goldberg, "Orienting polygonal parts without sensors" (1993), stage by stage. Each
//! stage is a folder, and depends only on the stages above it in this drawing:
//!
//! ```text
//!  geom, tolerance, error, cancel  the ground: points, angles, exact orientation, tolerances,
//!                                  deadlines
//!        │
//!  curve/                          arcs, rational Bézier geometry, Bernstein roots, pieces    §2.2
//!        │
//!  part/  ◄── read/                the validated part, its simplicity, area, center of mass   §2.2
//!        │
//!  pair/                           the certified sign of a pair function: eqs. (1), (2)       §3.1
//!        │
//!  hull/                           the convex hull, its features, antipodal pairs             §2.2, §3.2
//!        │
//!  extrema/                        extrema and ramps of d and r, their contacts, symmetry     §3.1, App.
//!        │
//!  transfer/                       squeeze, push and push-grasp functions                     §2.3, App.
//!        │
//!  analysis                        the whole analysis of one part
//!        │
//!  plan/                           the shortest plan (Goldberg), its verification            §2.4
//!        │
//!  verify/                         the same answers checked on the part itself, by a second path
//!        │
//!  report/                         the JSON of the conventions, tables, pictures, the page
//! ```
//!
//! ```
//! use graspfn::{read, analyze, PlanKind};
//! let part = read::json::parse_part(r#"{"name": "L", "polygon": [[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]}"#).unwrap();
//! let analysis = analyze(&part).unwrap();
//! // The analysis checked against the part by a second, independent path; only then
//! // can a plan be verified.
//! let checked = graspfn::verify::check(&part, &analysis).unwrap();
//! let plan = checked.plan(PlanKind::Squeeze).unwrap();
//! assert!(plan.verified);
//! ```
//!
//! Angles are radians inside the library and degrees at its edges (the JSON and the
//! tables), as `../shared/spec/conventions.md` fixes: counterclockwise, in the part's
//! frame, the jaw direction `θ` with jaw normal `n(θ) = (−sin θ, cos θ)`.

pub mod analysis;
pub mod cancel;
pub mod curve;
pub mod error;
pub mod extrema;
pub mod geom;
pub mod hull;
pub mod pair;
pub mod part;
pub mod plan;
pub mod read;
pub mod report;
pub mod tolerance;
pub mod transfer;
pub mod verify;

pub use analysis::{analyze, Analysis};
pub use error::{AnalysisError, Error, NoPlan, PartError, ReadError};
pub use extrema::Extrema;
pub use geom::Point;
pub use hull::Hull;
pub use part::Part;
pub use plan::{Plan, PlanKind};
pub use transfer::{Transfer, TransferKind};
