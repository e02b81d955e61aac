//! The whole analysis of a part, the pipeline run from its hull to its transfer
//! functions: what `graspfn analyze` prints and what plans are made from.

use crate::error::{Error, NoPlan, PartError};
use crate::extrema::{self, Extrema};
use crate::geom::{self, Point};
use crate::hull::feature::Edge;
use crate::hull::feature::Hull;
use crate::part::boundary::Part;
use crate::part::frame::Frame;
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
    /// The part's own frame, in which everything above was computed before its points
    /// and lengths were mapped back into the file's frame.
    pub frame: Frame,
    /// The hull in the part's own frame, for evaluating `d` and `r` without the
    /// cancellation of coordinates far from the origin (none where that frame is the
    /// file's).
    local_hull: Option<Hull>,
    /// The center of mass in the part's own frame, as the analysis used it (mapping it
    /// back and forth would round it, by `10⁻⁷` at `10⁹`).
    local_center: Point,
}

/// Analyses a validated part: in its own frame ([`Frame`]), whatever its position and
/// size, the results mapped back into the file's frame.
pub fn analyze(part: &Part) -> Result<Analysis, Error> {
    let frame = part.own_frame();
    // The hull and the moments in the part's own frame: a polygon's vertices moved one by
    // one as they are read, a curved part moved whole (and dropped once read).
    let (tol, hull, (area, centroid), given) = if frame == Frame::IDENTITY {
        let moments = mass::region_moments(part);
        (
            part.tolerance,
            Hull::of_part(part)?,
            moments,
            part.center_of_mass,
        )
    } else if part.loops().all(|l| l.polygonal) {
        (
            Tolerance::for_size(part.tolerance.size * frame.scale),
            Hull::of_polygon_in(part, &frame),
            mass::region_moments_in(part, &frame),
            part.center_of_mass.map(|c| frame.to_local(c)),
        )
    } else {
        let local = part.in_frame(&frame);
        let moments = mass::region_moments(&local);
        (
            local.tolerance,
            Hull::of_part(&local)?,
            moments,
            local.center_of_mass,
        )
    };
    let center_of_mass = given.unwrap_or(centroid);
    let outside = || -> Error {
        let c = frame.to_file(center_of_mass);
        PartError::new(
            "center_of_mass",
            format!(
                "({}, {}) is not inside the part's convex hull, so pushing is undefined",
                c.x, c.y
            ),
        )
        .into()
    };
    if !strictly_inside(&hull, center_of_mass) {
        return Err(outside());
    }
    let diameter = extrema::diameter_extrema(&hull, &tol)?;
    let radius = extrema::radius_extrema(&hull, center_of_mass, &tol)?;
    // Inside the hull exactly when the radius is positive everywhere: its minima (and
    // ramps) decide it, also where a curved edge passes near the point; each is
    // certified positive when it exceeds the rounding of the support values.
    let lowest = radius
        .extrema
        .iter()
        .map(|e| e.value)
        .chain(radius.ramps.iter().map(|r| r.value))
        .fold(f64::INFINITY, f64::min);
    if lowest <= tol.point {
        return Err(outside());
    }
    let squeeze = Transfer::from_extrema(TransferKind::Squeeze, &diameter);
    let push = Transfer::from_extrema(TransferKind::Push, &radius);
    let push_grasp = Transfer::push_grasp(&push, &squeeze);
    let (hull, local_hull) = if frame == Frame::IDENTITY {
        (hull, None)
    } else {
        (hull_to_file(&hull, &frame), Some(hull))
    };
    Ok(Analysis {
        name: part.name.clone(),
        units: part.units.clone(),
        center_of_mass: frame.to_file(center_of_mass),
        area: frame.area_to_file(area),
        hull,
        tolerance: part.tolerance,
        diameter: extrema_to_file(diameter, &frame),
        radius: extrema_to_file(radius, &frame),
        squeeze,
        push,
        push_grasp,
        frame,
        local_hull,
        local_center: center_of_mass,
    })
}

/// The hull mapped back into the file's frame (its normals are the same).
fn hull_to_file(hull: &Hull, frame: &Frame) -> Hull {
    Hull {
        vertices: hull.vertices.iter().map(|&p| frame.to_file(p)).collect(),
        edges: hull
            .edges
            .iter()
            .map(|e| match e {
                Edge::Segment => Edge::Segment,
                Edge::Arc(a) => Edge::Arc(Box::new(crate::curve::convex::ConvexArc::new(
                    frame.bezier_to_file(&a.bez),
                    a.circle.map(|c| crate::curve::piece::Circle {
                        center: frame.to_file(c.center),
                        radius: frame.length_to_file(c.radius),
                    }),
                    a.source,
                ))),
            })
            .collect(),
        breaks: hull.breaks.clone(),
        tangents: hull.tangents.clone(),
    }
}

/// Extrema mapped back into the file's frame: values, contact points, the center.
fn extrema_to_file(mut e: Extrema, frame: &Frame) -> Extrema {
    if *frame == Frame::IDENTITY {
        return e;
    }
    if let extrema::Which::Radius(c) = e.which {
        e.which = extrema::Which::Radius(frame.to_file(c));
    }
    for x in &mut e.extrema {
        x.value = frame.length_to_file(x.value);
        for p in &mut x.contact.points {
            *p = frame.to_file(*p);
        }
    }
    for r in &mut e.ramps {
        r.value = frame.length_to_file(r.value);
    }
    e
}

/// Is `p` strictly inside the hull? For a polygon, by the exact orientation of `p`
/// against every edge; for a curved hull, also against the supporting line where each
/// feature's normal range starts, by more than the rounding of a support value (the
/// radius function's minima then decide where a curved edge passes near `p`).
fn strictly_inside(hull: &Hull, p: Point) -> bool {
    let n = hull.len();
    let curved = hull.edges.iter().any(|e| matches!(e, Edge::Arc(_)));
    if !curved {
        // The wedge from vertex 0 that holds p, by binary search, then its edge: O(log n)
        // exact orientations.
        let v = &hull.vertices;
        if n < 3 || geom::orient(v[0], v[1], p) <= 0.0 || geom::orient(v[n - 1], v[0], p) <= 0.0 {
            return false;
        }
        let (mut lo, mut hi) = (1, n - 1);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if geom::orient(v[0], v[mid], p) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return geom::orient(v[lo], v[hi], p) > 0.0;
    }
    let scale = hull
        .vertices
        .iter()
        .map(|q| q.x.abs().max(q.y.abs()))
        .fold(p.x.abs().max(p.y.abs()), f64::max);
    let err = 64.0 * f64::EPSILON * scale;
    (0..hull.feature_count()).all(|f| {
        // The outward normal at breaks[f] is the tangent there turned clockwise.
        let t = hull.tangent(f);
        let q = hull.support_point(f, hull.breaks[f]);
        (q - p).dot(geom::Vec2::new(t.y, -t.x)) > err
    })
}

impl Analysis {
    /// The hull's perimeter, measured in the part's own frame and mapped back: measured in
    /// the file's, the lengths of a part `10⁻³⁰⁰` across underflow (`x² + y²`) to zero.
    pub fn perimeter(&self) -> f64 {
        match &self.local_hull {
            Some(h) => self.frame.length_to_file(h.perimeter()),
            None => self.hull.perimeter(),
        }
    }

    /// The center of mass in the part's own frame ([`Analysis::frame`]).
    pub fn center_in_own_frame(&self) -> Point {
        self.local_center
    }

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

    /// The shortest (then most robust) plan for gripper angle errors up to `±eps`
    /// radians ([`plan::plan_for`]).
    pub fn plan_for(&self, kind: PlanKind, eps: f64) -> Result<Plan, NoPlan> {
        plan::plan_for(self.transfer(kind), eps)
    }

    /// The shortest plan for gripper angle errors up to `±eps` radians and a center of
    /// mass anywhere within `rho` of this one: a squeeze does not depend on the center
    /// of mass ([`plan::plan_for`]); a push-grasp plan for `rho > 0` is made on the
    /// envelope of the class ([`plan::com::plan_for_com`], polygons only).
    pub fn plan_for_class(&self, kind: PlanKind, eps: f64, rho: f64) -> Result<Plan, NoPlan> {
        for (x, what) in [(rho, "center-of-mass error"), (eps, "angle error")] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(NoPlan {
                    reason: format!("the {what} must be a finite number, 0 or more, not {x}"),
                });
            }
        }
        match kind {
            PlanKind::PushGrasp if rho > 0.0 => plan::com::plan_for_com(self.com_part(), rho, eps),
            _ => {
                let mut p = self.plan_for(kind, eps)?;
                if kind == PlanKind::Squeeze {
                    p.com_error = rho;
                }
                Ok(p)
            }
        }
    }

    /// The shortest plan for gripper angle errors up to `±eps` radians, a center of mass
    /// within `rho` of this one (or, with a shape tolerance, of where the shape moves it)
    /// and every vertex of `part` (this analysis's part) within `t` of its place: for
    /// `t > 0` made on the class's envelope ([`plan::shape::plan_for_shape`], polygons
    /// only), else as [`Analysis::plan_for_class`].
    pub fn plan_for_tolerances(
        &self,
        part: &Part,
        kind: PlanKind,
        eps: f64,
        rho: f64,
        t: f64,
    ) -> Result<Plan, NoPlan> {
        if t != 0.0 {
            // Refuses a tolerance that is not a finite length, 0 or more.
            plan::shape::plan_for_shape(&self.shape_part(part), kind, t, rho, eps)
        } else {
            self.plan_for_class(kind, eps, rho)
        }
    }

    /// What the shape planner takes of this analysis and its `part` ([`plan::shape`]).
    pub fn shape_part<'a>(&'a self, part: &Part) -> plan::shape::ShapePart<'a> {
        plan::shape::ShapePart::new(
            part,
            &self.hull,
            self.center_of_mass,
            self.area,
            (self.squeeze.symmetry, self.push_grasp.symmetry),
        )
    }

    /// The largest shape tolerance a plan of `kind` tolerates under a center-of-mass
    /// error `rho` and gripper angle errors of `±eps`
    /// ([`plan::shape::largest_shape_tolerance`]).
    pub fn largest_shape_tolerance(
        &self,
        part: &Part,
        kind: PlanKind,
        rho: f64,
        eps: f64,
    ) -> Option<f64> {
        plan::shape::largest_shape_tolerance(&self.shape_part(part), kind, rho, eps)
    }

    /// What the center-of-mass planner takes of this analysis ([`plan::com`]).
    pub fn com_part(&self) -> plan::com::ComPart<'_> {
        plan::com::ComPart {
            hull: &self.hull,
            center_of_mass: self.center_of_mass,
            squeeze: &self.squeeze,
            push_grasp_symmetry: self.push_grasp.symmetry,
        }
    }

    /// The largest center-of-mass error a push-grasp plan tolerates under gripper angle
    /// errors of `±eps` ([`plan::com::largest_com_error`]).
    pub fn largest_com_error(&self, eps: f64) -> Option<f64> {
        plan::com::largest_com_error(self.com_part(), eps)
    }

    /// `d(θ)` (θ in radians).
    pub fn diameter_at(&self, theta: f64) -> f64 {
        let hull = self.local_hull.as_ref().unwrap_or(&self.hull);
        self.frame.length_to_file(extrema::diameter_at(hull, theta))
    }

    /// `r(θ)` about the center of mass (θ in radians).
    pub fn radius_at(&self, theta: f64) -> f64 {
        let hull = self.local_hull.as_ref().unwrap_or(&self.hull);
        let c = self.local_center;
        self.frame
            .length_to_file(extrema::radius_at(hull, c, theta))
    }
}
