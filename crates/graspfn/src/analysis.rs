//! The whole analysis of a part, the pipeline run from its hull to its transfer
//! functions: what `graspfn analyze` prints and what plans are made from.

use crate::error::{Error, NoPlan, PartError};
use crate::extrema::{self, Extrema};
use crate::geom::{self, Point};
use crate::hull::feature::Hull;
use crate::part::boundary::Part;
use crate::part::mass;
use crate::plan::{self, Plan, PlanKind};
use crate::tolerance::Tolerance;
use crate::transfer::{Transfer, TransferKind};

/// Everything graspfn knows about a part: hull, center of mass, the extrema of its
/// diameter and radius functions, and its squeeze, push and push-grasp functions.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// The part's name.
    pub name: String,
    /// The unit of its coordinates, if known.
    pub units: Option<String>,
    /// The center of mass used (the file's, or the region's area centroid).
    pub center_of_mass: Point,
    /// The area of the part's region (outline minus holes).
    pub area: f64,
    /// The convex hull.
    pub hull: Hull,
    /// Tolerances of this part.
    pub tolerance: Tolerance,
    /// Extrema of the diameter function.
    pub diameter: Extrema,
    /// Extrema of the radius function about the center of mass.
    pub radius: Extrema,
    /// The squeeze function.
    pub squeeze: Transfer,
    /// The push function.
    pub push: Transfer,
    /// The push-grasp function.
    pub push_grasp: Transfer,
}

/// Analyses a validated part.
pub fn analyze(part: &Part) -> Result<Analysis, Error> {
    let tol = part.tolerance;
    let hull = Hull::of_part(part)?;
    let (area, centroid) = mass::region_moments(part);
    let center_of_mass = part.center_of_mass.unwrap_or(centroid);
    let outside = || -> Error {
        PartError::new(
            "center_of_mass",
            format!(
                "({}, {}) is not inside the part's convex hull, so pushing is undefined",
                center_of_mass.x, center_of_mass.y
            ),
        )
        .into()
    };
    if !strictly_inside(&hull, center_of_mass, &tol) {
        return Err(outside());
    }
    let diameter = extrema::diameter_extrema(&hull, &tol)?;
    let radius = extrema::radius_extrema(&hull, center_of_mass, &tol)?;
    // Inside the hull exactly when the radius is positive everywhere: its minima (and
    // ramps) decide it, also where a curved edge passes near the point.
    let lowest = radius
        .extrema
        .iter()
        .map(|e| e.value)
        .chain(radius.ramps.iter().map(|r| r.value))
        .fold(f64::INFINITY, f64::min);
    if lowest <= tol.join {
        return Err(outside());
    }
    let squeeze = Transfer::from_extrema(TransferKind::Squeeze, &diameter);
    let push = Transfer::from_extrema(TransferKind::Push, &radius);
    let push_grasp = Transfer::push_grasp(&push, &squeeze);
    Ok(Analysis {
        name: part.name.clone(),
        units: part.units.clone(),
        center_of_mass,
        area,
        hull,
        tolerance: tol,
        diameter,
        radius,
        squeeze,
        push,
        push_grasp,
    })
}

/// Is `p` inside every supporting line of the hull where a feature's normal range
/// starts, by more than the join tolerance? (For a polygon: every edge line.)
fn strictly_inside(hull: &Hull, p: Point, tol: &Tolerance) -> bool {
    (0..hull.feature_count()).all(|f| {
        // The outward normal at breaks[f] is the tangent there turned clockwise.
        let t = hull.tangents[f];
        let q = hull.support_point(f, hull.breaks[f]);
        (q - p).dot(geom::Vec2::new(t.y, -t.x)) > tol.join
    })
}

impl Analysis {
    /// The transfer function that plans of `kind` are made of: the squeeze or the
    /// push-grasp function.
    pub fn transfer(&self, kind: PlanKind) -> &Transfer {
        match kind {
            PlanKind::Squeeze => &self.squeeze,
            PlanKind::PushGrasp => &self.push_grasp,
        }
    }

    /// The optimal squeeze or push-grasp plan.
    pub fn plan(&self, kind: PlanKind) -> Result<Plan, NoPlan> {
        plan::plan(self.transfer(kind))
    }

    /// `d(θ)` (θ in radians).
    pub fn diameter_at(&self, theta: f64) -> f64 {
        extrema::diameter_at(&self.hull, theta)
    }

    /// `r(θ)` about the center of mass (θ in radians).
    pub fn radius_at(&self, theta: f64) -> f64 {
        extrema::radius_at(&self.hull, self.center_of_mass, theta)
    }
}
