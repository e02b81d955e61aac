//! What the page shows, in one answer (`POST /api/view`): the analysis and both plans
//! as the command line prints them, the report's pictures, the part's outline and hull
//! for drawing, and the animation of both plans.
//!
//! The animation is computed here, with the exact transfer functions, not in the page.
//! For each initial world rotation `φ₀` and each action `α` of a plan (conventions,
//! "Actions and plans"):
//!
//! ```text
//! θ = α − φ,   θ' = F(θ) (lifted),   φ' = α − θ'
//! ```
//!
//! with `F` the squeeze function `S`, or the push-grasp function `G`, whose push phase
//! ends at `p = P(θ)` (the push function, lifted) before the squeeze takes it from `p`
//! to `θ' = G(θ) = S(p)`. During an action the part turns continuously down its
//! potential (Facts 1 and 2: the diameter, or the radius, never rises on the way), so
//! its jaw direction `θ(t)` runs monotonically from `θ` to `p` to `θ'` and its world
//! rotation is `φ(t) = α − θ(t)`. Each phase is sent as samples `(θ, r(θ), r(θ + 180°))`
//! at most 1° apart, `r` the radius function about the center of mass: the jaw on the
//! `+n(α)` side touches the part at distance `r(θ)` from the center of mass, the other
//! at `r(θ + 180°)`, so that the jaws the page draws touch the part at every frame.

use graspfn::geom::deg;
use graspfn::read::Loaded;
use graspfn::report::json::{analysis_report, plan_report, AnalysisReport, PlanReport};
use graspfn::report::plot::{loop_points, simplify_closed};
use graspfn::report::trace::trace;
use graspfn::report::{build_pictures, ReportOptions};
use graspfn::{Analysis, Plan, PlanKind};
use serde::Serialize;

/// The animation's initial world rotations when none are asked for (the paper's four,
/// 0°, 90°, 40°, 180°, and four more between them), degrees.
pub const DEFAULT_STARTS: [f64; 8] = [0.0, 40.0, 90.0, 130.0, 180.0, 230.0, 270.0, 320.0];

/// The page's data.
#[derive(Clone, Debug, Serialize)]
pub struct View {
    /// The part's name.
    pub name: String,
    /// The reader's warnings.
    pub warnings: Vec<String>,
    /// `graspfn analyze --json`.
    pub analysis: AnalysisReport,
    /// Both plans.
    pub plans: Plans,
    /// The report's pictures (every file but `index.html`), in the report's order.
    pub pictures: Vec<Picture>,
    /// The part's outline and hull.
    pub geometry: Geometry,
    /// The animation of both plans.
    pub animation: Animations,
}

/// A squeeze plan and a push-grasp plan, or why not.
#[derive(Clone, Debug, Serialize)]
pub struct Plans {
    /// Squeeze.
    pub squeeze: PlanView,
    /// Push-grasp.
    pub push_grasp: PlanView,
}

/// A plan (`graspfn plan --json`) or the reason there is none.
#[derive(Clone, Debug, Serialize)]
pub struct PlanView {
    /// The plan.
    pub plan: Option<PlanReport>,
    /// Why there is none.
    pub no_plan: Option<String>,
}

/// One picture of the report.
#[derive(Clone, Debug, Serialize)]
pub struct Picture {
    /// Its file name in the report (`part.svg`, …).
    pub name: String,
    /// The SVG document.
    pub svg: String,
}

/// The part for drawing, in its own frame and units.
#[derive(Clone, Debug, Serialize)]
pub struct Geometry {
    /// The center of mass used.
    pub center_of_mass: [f64; 2],
    /// The outline, then the holes, as closed polylines (curves sampled finely enough
    /// for a picture of about a thousand pixels).
    pub loops: Vec<Vec<[f64; 2]>>,
    /// The convex hull, a closed polyline.
    pub hull: Vec<[f64; 2]>,
    /// The largest distance from the center of mass to the hull.
    pub r_max: f64,
    /// `[min x, min y, max x, max y]` of the outline.
    pub bbox: [f64; 4],
}

/// The animations.
#[derive(Clone, Debug, Serialize)]
pub struct Animations {
    /// Of the squeeze plan (`null` without a plan).
    pub squeeze: Option<Animation>,
    /// Of the push-grasp plan.
    pub push_grasp: Option<Animation>,
}

/// A plan carried out from several initial orientations.
#[derive(Clone, Debug, Serialize)]
pub struct Animation {
    /// `squeeze` or `push-grasp`.
    pub kind: &'static str,
    /// The plan's world gripper angles, degrees.
    pub actions_deg: Vec<f64>,
    /// The final jaw direction in the part's frame, degrees.
    pub final_deg: f64,
    /// The symmetry period up to which the part ends oriented, degrees.
    pub symmetry_deg: f64,
    /// Initial world rotations `φ₀`, degrees.
    pub starts_deg: Vec<f64>,
    /// For each start, one step per action.
    pub traces: Vec<Vec<AnimStep>>,
}

/// One action met by one part. Angles in degrees, lifted (not wrapped), so that
/// `phi_after_deg − phi_before_deg` is the part's real turn.
#[derive(Clone, Debug, Serialize)]
pub struct AnimStep {
    /// World gripper angle `α`.
    pub alpha_deg: f64,
    /// World rotation before, `φ`.
    pub phi_before_deg: f64,
    /// Jaw direction in the part's frame before, `θ = α − φ`.
    pub theta_deg: f64,
    /// Push-grasp: the jaw direction after the push phase, `p = P(θ)`.
    pub push_deg: Option<f64>,
    /// Jaw direction after, `θ' = F(θ)`.
    pub theta_after_deg: f64,
    /// World rotation after, `φ' = α − θ'`.
    pub phi_after_deg: f64,
    /// Push-grasp: the push phase, samples `[θ, r(θ), r(θ + 180°)]` from `θ` to `p`.
    pub push: Vec<[f64; 3]>,
    /// The squeeze phase, samples `[θ, r(θ), r(θ + 180°)]` from `θ` (or `p`) to `θ'`.
    pub squeeze: Vec<[f64; 3]>,
}

/// Samples of `[θ°, r(θ), r(θ + π)]` from `a` to `b` (radians), at most 1° apart, both
/// ends included.
fn motion(an: &Analysis, a: f64, b: f64) -> Vec<[f64; 3]> {
    let n = ((b - a).abs().to_degrees().ceil() as usize).clamp(1, 720);
    (0..=n)
        .map(|k| {
            let t = if k == n {
                b
            } else {
                a + (b - a) * k as f64 / n as f64
            };
            [
                deg(t),
                an.radius_at(t),
                an.radius_at(t + std::f64::consts::PI),
            ]
        })
        .collect()
}

/// The steps of one part through a plan, from `start` (radians).
pub fn anim_trace(an: &Analysis, kind: PlanKind, plan: &Plan, start: f64) -> Vec<AnimStep> {
    trace(an.transfer(kind), &plan.actions, start)
        .into_iter()
        .map(|s| {
            let (theta, after) = (s.theta_before, s.theta_after);
            let (push_deg, push, squeeze) = match kind {
                PlanKind::Squeeze => (None, vec![], motion(an, theta, after)),
                PlanKind::PushGrasp => {
                    let p = an.push.eval(theta);
                    (Some(deg(p)), motion(an, theta, p), motion(an, p, after))
                }
            };
            AnimStep {
                alpha_deg: deg(s.action),
                phi_before_deg: deg(s.phi_before),
                theta_deg: deg(theta),
                push_deg,
                theta_after_deg: deg(after),
                phi_after_deg: deg(s.phi_after),
                push,
                squeeze,
            }
        })
        .collect()
}

fn animation(an: &Analysis, kind: PlanKind, plan: &Plan, starts_deg: &[f64]) -> Animation {
    Animation {
        kind: kind.name(),
        actions_deg: plan.actions.iter().map(|&a| deg(a)).collect(),
        final_deg: deg(plan.final_angle),
        symmetry_deg: graspfn::report::json::symmetry_deg(plan.period, plan.symmetry),
        starts_deg: starts_deg.to_vec(),
        traces: starts_deg
            .iter()
            .map(|&s| anim_trace(an, kind, plan, s.to_radians()))
            .collect(),
    }
}

/// The outline and hull for drawing.
pub fn geometry(loaded: &Loaded, an: &Analysis) -> Geometry {
    let part = &loaded.part;
    let corners: Vec<graspfn::Point> = part.outline.arcs.iter().flat_map(|a| a.sample(8)).collect();
    let (lo, hi) = graspfn::geom::bounding_box(corners.iter().copied());
    let size = (hi - lo).hypot().max(1e-300);
    // About 1000 pixels across; polylines simplified to a quarter of such a pixel.
    let scale = 1000.0 / size;
    let tol = 0.25 / scale;
    let pt = |p: (f64, f64)| [p.0, p.1];
    let loops = part
        .loops()
        .map(|l| {
            let pts: Vec<(f64, f64)> = loop_points(&l.arcs, scale)
                .iter()
                .map(|p| (p.x, p.y))
                .collect();
            simplify_closed(&pts, tol).into_iter().map(pt).collect()
        })
        .collect();
    let hull_pts: Vec<(f64, f64)> = an
        .hull
        .outline_points(64)
        .iter()
        .map(|p| (p.x, p.y))
        .collect();
    let c = an.center_of_mass;
    let r_max = graspfn::report::svg::max_radius(an);
    Geometry {
        center_of_mass: [c.x, c.y],
        loops,
        hull: simplify_closed(&hull_pts, tol)
            .into_iter()
            .map(pt)
            .collect(),
        r_max,
        bbox: [lo.x, lo.y, hi.x, hi.y],
    }
}

fn plan_view(p: &Result<Plan, graspfn::NoPlan>) -> PlanView {
    match p {
        Ok(p) => PlanView {
            plan: Some(plan_report(p)),
            no_plan: None,
        },
        Err(e) => PlanView {
            plan: None,
            no_plan: Some(e.reason.clone()),
        },
    }
}

/// Everything the page shows. `starts` (degrees) sets the animation's initial
/// orientations and the report's traces; by default [`DEFAULT_STARTS`] and the
/// report's own four. `class` is the plans' tolerance class: the gripper angle error in
/// degrees, the center-of-mass error and the shape tolerance in the part's units
/// (`(0, 0, 0)`: the nominal part and exact actions).
pub fn view(
    loaded: &Loaded,
    an: &Analysis,
    starts: Option<&[f64]>,
    class: (f64, f64, f64),
) -> View {
    let mut opts = ReportOptions::default();
    if let Some(s) = starts {
        opts.starts_deg = s.to_vec();
    }
    // The tolerance class of the plans: gripper angle error (degrees), center-of-mass
    // error (the part's units).
    opts.angle_error = class.0.to_radians();
    opts.com_error = class.1;
    opts.shape_tolerance = class.2;
    let report = build_pictures(&loaded.part, an, &opts);
    let anim_starts: Vec<f64> = starts
        .map(<[f64]>::to_vec)
        .unwrap_or(DEFAULT_STARTS.to_vec());
    let anim = |kind: PlanKind, p: &Result<Plan, graspfn::NoPlan>| {
        p.as_ref()
            .ok()
            .map(|p| animation(an, kind, p, &anim_starts))
    };
    View {
        name: an.name.clone(),
        warnings: loaded.warnings.clone(),
        analysis: analysis_report(an),
        plans: Plans {
            squeeze: plan_view(&report.squeeze),
            push_grasp: plan_view(&report.push_grasp),
        },
        animation: Animations {
            squeeze: anim(PlanKind::Squeeze, &report.squeeze),
            push_grasp: anim(PlanKind::PushGrasp, &report.push_grasp),
        },
        geometry: geometry(loaded, an),
        pictures: report
            .files
            .into_iter()
            .map(|(name, svg)| Picture { name, svg })
            .collect(),
    }
}
