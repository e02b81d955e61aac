//! The report JSON of the conventions ("Reports (JSON)"): angles in degrees, normalised
//! into `[0, period)`, numbers in full `f64` precision.

use crate::analysis::Analysis;
use crate::extrema::Extrema;
use crate::geom::{deg, wrap, wrap_snap, Point};
use crate::part::boundary::Part;
use crate::plan::{Plan, PlanKind};
use crate::transfer::{PieceKind, Transfer};
use serde::Serialize;

/// `graspfn analyze --json`.
#[derive(Clone, Debug, Serialize)]
pub struct AnalysisReport {
    /// The part's name.
    pub name: String,
    /// Units of length, when the file gives them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<String>,
    /// The center of mass used.
    pub center_of_mass: [f64; 2],
    /// The region's area.
    pub area: f64,
    /// The convex hull.
    pub hull: HullReport,
    /// Diameter function.
    pub diameter: FunctionReport,
    /// Radius function.
    pub radius: FunctionReport,
    /// Squeeze function.
    pub squeeze: TransferReport,
    /// Push function.
    pub push: TransferReport,
    /// Push-grasp function.
    pub push_grasp: TransferReport,
}

/// The hull, briefly.
#[derive(Clone, Debug, Serialize)]
pub struct HullReport {
    /// Number of vertices.
    pub vertices: usize,
    /// Perimeter (Cauchy: the integral of `d` over `[0, π)`).
    pub perimeter: f64,
}

/// A diameter or radius function.
#[derive(Clone, Debug, Serialize)]
pub struct FunctionReport {
    /// 180 or 360.
    pub period_deg: f64,
    /// Symmetry period.
    pub symmetry_deg: f64,
    /// Extrema sorted by angle.
    pub extrema: Vec<ExtremumReport>,
    /// Intervals of constant value.
    pub ramps: Vec<RampReport>,
}

/// One extremum.
#[derive(Clone, Debug, Serialize)]
pub struct ExtremumReport {
    /// `max` or `min`.
    pub kind: &'static str,
    /// Jaw direction.
    pub angle_deg: f64,
    /// Diameter or radius.
    pub value: f64,
    /// `vertex-vertex`, `vertex-arc`, `arc-arc`, `vertex` or `arc`.
    pub contact: &'static str,
    /// Contact points.
    pub points: Vec<[f64; 2]>,
    /// Curve parameters of the contact points on curved arcs (`null` elsewhere).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub params: Option<Vec<Option<f64>>>,
}

/// A ramp.
#[derive(Clone, Debug, Serialize)]
pub struct RampReport {
    /// Start.
    pub from_deg: f64,
    /// End (may exceed the period).
    pub to_deg: f64,
    /// The constant value.
    pub value: f64,
}

/// A transfer function.
#[derive(Clone, Debug, Serialize)]
pub struct TransferReport {
    /// 180 or 360.
    pub period_deg: f64,
    /// Symmetry period.
    pub symmetry_deg: f64,
    /// Steps and ramps.
    pub pieces: Vec<PieceReport>,
}

/// A step or a ramp.
#[derive(Clone, Debug, Serialize)]
pub struct PieceReport {
    /// `step` or `ramp`.
    pub kind: &'static str,
    /// Start (included).
    pub from_deg: f64,
    /// End (excluded; may exceed the period).
    pub to_deg: f64,
    /// Where a step goes, in `[0, period)`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub to_angle_deg: Option<f64>,
}

/// `graspfn plan --json`.
#[derive(Clone, Debug, Serialize)]
pub struct PlanReport {
    /// `squeeze` or `push-grasp`.
    pub kind: &'static str,
    /// World gripper angles in order.
    pub actions_deg: Vec<f64>,
    /// Final jaw direction in the part's frame.
    pub final_deg: f64,
    /// Symmetry period up to which the part is oriented.
    pub symmetry_deg: f64,
    /// Per-action error the plan tolerates.
    pub margin_deg: f64,
    /// The tolerance class the plan was made and checked for.
    pub certified_for: CertifiedFor,
    /// How much more angle error than its class the plan tolerates: `margin_deg` minus
    /// the class's `angle_error_deg`.
    pub margin_beyond_deg: f64,
    /// How far from `final_deg` a member of the class may end, degrees: the half width of
    /// the last squeeze's band (0 without a shape tolerance).
    pub final_within_deg: f64,
    /// Checked by propagating every orientation.
    pub verified: bool,
    /// The stages, for those who want to see why.
    pub stages: Vec<StageReport>,
}

/// A tolerance class (issue 13): every action's gripper angle off by up to
/// `±angle_error_deg`, independently, every vertex anywhere within `shape_tolerance` of
/// its place and the center of mass anywhere within `com_error` of the nominal one (of
/// where the shape moves it, with a shape tolerance).
#[derive(Clone, Copy, Debug, Serialize)]
pub struct CertifiedFor {
    /// The largest gripper angle error, degrees.
    pub angle_error_deg: f64,
    /// The largest distance of the center of mass from the nominal one (the part's
    /// units).
    pub com_error: f64,
    /// The largest distance of each vertex from its place (the part's units).
    pub shape_tolerance: f64,
}

/// One stage of a plan.
#[derive(Clone, Debug, Serialize)]
pub struct StageReport {
    /// World gripper angle.
    pub action_deg: f64,
    /// The interval of jaw directions this action accepts, `[a, b)`.
    pub interval_deg: [f64; 2],
    /// Where the jaw directions are before the action.
    pub input_deg: [f64; 2],
    /// Where they are after it.
    pub output_deg: [f64; 2],
}

fn pt(p: Point) -> [f64; 2] {
    [p.x, p.y]
}

/// The report of an analysis.
pub fn analysis_report(a: &Analysis) -> AnalysisReport {
    AnalysisReport {
        name: a.name.clone(),
        units: a.units.clone(),
        center_of_mass: pt(a.center_of_mass),
        area: a.area,
        hull: HullReport {
            vertices: a.hull.len(),
            perimeter: a.perimeter(),
        },
        diameter: function_report(&a.diameter),
        radius: function_report(&a.radius),
        squeeze: transfer_report(&a.squeeze),
        push: transfer_report(&a.push),
        push_grasp: transfer_report(&a.push_grasp),
    }
}

/// The report of a diameter or radius function.
pub fn function_report(e: &Extrema) -> FunctionReport {
    let period = deg(e.period);
    FunctionReport {
        period_deg: period.round(),
        symmetry_deg: symmetry_deg(e.period, e.symmetry),
        extrema: e
            .extrema
            .iter()
            .map(|x| ExtremumReport {
                kind: x.kind.name(),
                angle_deg: wrap(deg(x.angle), period.round()),
                value: x.value,
                contact: x.contact.kind.name(),
                points: x.contact.points.iter().map(|&p| pt(p)).collect(),
                params: x
                    .contact
                    .params
                    .iter()
                    .any(Option::is_some)
                    .then(|| x.contact.params.clone()),
            })
            .collect(),
        ramps: e
            .ramps
            .iter()
            .map(|r| {
                let from = wrap(deg(r.from), period.round());
                RampReport {
                    from_deg: from,
                    to_deg: from + deg(r.to - r.from),
                    value: r.value,
                }
            })
            .collect(),
    }
}

/// `symmetry` in degrees as an exact fraction of the period: `period_deg / m`.
pub fn symmetry_deg(period: f64, symmetry: f64) -> f64 {
    let m = (period / symmetry).round().max(1.0);
    deg(period).round() / m
}

/// Step targets less than this (radians) below a whole period are printed as 0°.
pub const STEP_SNAP: f64 = 1e-9;

/// The report of a transfer function.
pub fn transfer_report(t: &Transfer) -> TransferReport {
    let period = deg(t.period).round();
    TransferReport {
        period_deg: period,
        symmetry_deg: symmetry_deg(t.period, t.symmetry),
        pieces: t
            .pieces
            .iter()
            .map(|p| {
                let from = wrap(deg(p.from), period);
                let to = from + deg(p.width());
                match p.kind {
                    PieceKind::Step { to: v } => PieceReport {
                        kind: "step",
                        from_deg: from,
                        to_deg: to,
                        to_angle_deg: Some(wrap_snap(deg(v), period, deg(STEP_SNAP))),
                    },
                    PieceKind::Ramp => PieceReport {
                        kind: "ramp",
                        from_deg: from,
                        to_deg: to,
                        to_angle_deg: None,
                    },
                }
            })
            .collect(),
    }
}

/// The report of a plan.
pub fn plan_report(p: &Plan) -> PlanReport {
    PlanReport {
        kind: p.kind.name(),
        actions_deg: p.actions.iter().map(|&a| deg(a)).collect(),
        final_deg: deg(p.final_angle),
        symmetry_deg: symmetry_deg(p.period, p.symmetry),
        margin_deg: deg(p.margin),
        certified_for: CertifiedFor {
            angle_error_deg: deg(p.angle_error),
            com_error: p.com_error,
            shape_tolerance: p.shape_tolerance,
        },
        final_within_deg: deg(p.final_spread),
        margin_beyond_deg: deg(p.margin - p.angle_error),
        verified: p.verified,
        stages: p
            .stages
            .iter()
            .zip(&p.actions)
            .map(|(s, &a)| StageReport {
                action_deg: deg(a),
                interval_deg: [deg(s.interval.0), deg(s.interval.1)],
                input_deg: [deg(s.input.0), deg(s.input.1)],
                output_deg: [deg(s.output.0), deg(s.output.1)],
            })
            .collect(),
    }
}

/// One row of `graspfn robustness --json`.
#[derive(Clone, Debug, Serialize)]
pub struct RobustnessRow {
    /// Actions.
    pub length: usize,
    /// The largest gripper angle error a plan of this length (or shorter) tolerates.
    pub up_to_angle_error_deg: f64,
}

/// One row of plan length against shape tolerance.
#[derive(Clone, Debug, Serialize)]
pub struct ShapeRobustnessRow {
    /// Every vertex within this of its place (the part's units).
    pub shape_tolerance: f64,
    /// Actions of the shortest certified plan.
    pub length: usize,
    /// How far from its final direction a part of the class may end, degrees.
    pub final_within_deg: f64,
}

/// Plan length against shape tolerance, for one kind: plans at tolerances evenly spaced
/// up to the largest with a plan, or why there is none.
#[derive(Clone, Debug, Serialize)]
pub struct ShapeRobustnessReport {
    /// The largest shape tolerance with a plan (`null` with none).
    pub largest_shape_tolerance: Option<f64>,
    /// The plans, smallest tolerance first.
    pub rows: Vec<ShapeRobustnessRow>,
    /// Why there is no table (curved or symmetric part, …).
    pub refused: Option<String>,
}

/// `graspfn robustness --json`: plan length against gripper angle error and against
/// shape tolerance, per kind.
#[derive(Clone, Debug, Serialize)]
pub struct RobustnessReport {
    /// The part's name.
    pub name: String,
    /// Squeeze plans, shortest first (empty: no plan).
    pub squeeze: Vec<RobustnessRow>,
    /// Push-grasp plans.
    pub push_grasp: Vec<RobustnessRow>,
    /// Squeeze plans against shape tolerance.
    pub squeeze_shape: ShapeRobustnessReport,
    /// Push-grasp plans against shape tolerance.
    pub push_grasp_shape: ShapeRobustnessReport,
}

/// The table against shape tolerance ([`crate::plan::robustness::shape_robustness`]).
pub fn shape_robustness_report(a: &Analysis, part: &Part, kind: PlanKind) -> ShapeRobustnessReport {
    match crate::plan::robustness::shape_robustness(&a.shape_part(part), kind) {
        Ok(t) => ShapeRobustnessReport {
            largest_shape_tolerance: Some(t.largest),
            rows: t
                .rows
                .iter()
                .map(|r| ShapeRobustnessRow {
                    shape_tolerance: r.tolerance,
                    length: r.length,
                    final_within_deg: deg(r.final_spread),
                })
                .collect(),
            refused: None,
        },
        Err(e) => ShapeRobustnessReport {
            largest_shape_tolerance: None,
            rows: Vec::new(),
            refused: Some(e.reason),
        },
    }
}

/// The robustness report of an analysis of `part` ([`crate::plan::robustness`]).
pub fn robustness_report(a: &Analysis, part: &Part) -> RobustnessReport {
    let rows = |kind| {
        crate::plan::robustness::robustness(a.transfer(kind))
            .into_iter()
            .map(|r| RobustnessRow {
                length: r.length,
                up_to_angle_error_deg: deg(r.up_to),
            })
            .collect()
    };
    RobustnessReport {
        name: a.name.clone(),
        squeeze: rows(crate::plan::PlanKind::Squeeze),
        push_grasp: rows(crate::plan::PlanKind::PushGrasp),
        squeeze_shape: shape_robustness_report(a, part, PlanKind::Squeeze),
        push_grasp_shape: shape_robustness_report(a, part, PlanKind::PushGrasp),
    }
}
