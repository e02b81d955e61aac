//! graspfn over a whole catalog of parts: `graspfn batch` on the command line and
//! `graspfn.batch` in Python share this crate.
//!
//! - [`expand`] turns files, folders (recursively) and globs into the part files to read,
//!   sorted for a stable order;
//! - [`process`] reads, analyses, checks (`graspfn::verify::check`) and plans one part
//!   file into a [`Record`], the JSON line of `graspfn batch`; it never panics and never
//!   fails: whatever goes wrong is the record's [`Failure`];
//! - [`run`] processes the files on a pool of threads (rayon), handing the records back
//!   in input order as they come;
//! - [`csv`] the one-line-per-part summary.
//!
//! The library `graspfn` stays free of threads; this crate adds rayon and glob.
//!
//! ```
//! let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
//! let r = graspfn_batch::process(dir.join("lshape.json").to_str().unwrap(), &Default::default());
//! assert!(r.error.is_none());
//! assert!(r.squeeze.as_ref().unwrap().plan().unwrap().verified);
//! ```

pub mod csv;
mod expand;
mod run;

pub use expand::{expand, is_part_file, Expanded};
pub use run::{default_jobs, run, Stopped};

use graspfn::read::{self, Loaded, ReadOptions};
use graspfn::report::json::{self, PlanReport};
use graspfn::verify::{Checked, Refusal};
use graspfn::{Analysis, Part, PlanKind};
use serde::Serialize;

/// What kind of thing went wrong, as `graspfn`'s exit statuses tell them apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FailureKind {
    /// The file cannot be read, or the part cannot be analysed to the promised
    /// precision (the command line's exit status 2).
    BadInput,
    /// The part has no plan of this kind (exit status 1).
    NoPlan,
    /// The analysis or a plan and its independent check disagree (exit status 3).
    Disagreement,
    /// A bug in graspfn (a panic, caught): please report it with the part file.
    Internal,
    /// The part took longer than the batch's time limit per part (`--time-limit`), and
    /// its computation was stopped (`graspfn::cancel`).
    Timeout,
}

/// A part that could not be answered, or a plan that could not be made.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Failure {
    /// What kind of failure.
    pub kind: FailureKind,
    /// The message as the command line prints it after `error: `, naming the file and
    /// the place (`part.json: polygon vertex 1: expected a number, not a string`).
    pub message: String,
    /// The place in the file (`polygon vertex 1`, `path#outline command 3 (C)`, `LINE 1F`;
    /// empty for the file as a whole, or when the failure has no place).
    pub place: String,
}

impl Failure {
    fn new(kind: FailureKind, file: &str, place: &str, what: impl std::fmt::Display) -> Self {
        let message = if place.is_empty() {
            format!("{file}: {what}")
        } else {
            format!("{file}: {place}: {what}")
        };
        Failure {
            kind,
            message,
            place: place.to_string(),
        }
    }

    /// A part error (reader, validation, analysis) in the file's own terms.
    pub fn bad_input(file: &str, e: &graspfn::PartError) -> Self {
        Failure::new(FailureKind::BadInput, file, &e.place, &e.message)
    }

    /// A caught panic.
    pub fn internal(file: &str, payload: &(dyn std::any::Any + Send)) -> Self {
        let msg = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".into());
        Failure::new(
            FailureKind::Internal,
            file,
            "",
            format!("internal error in graspfn ({msg}); please report it with the part file"),
        )
    }
}

/// Reads a part file as `graspfn analyze` does; the error names the file and the place.
pub fn read(path: &str, opts: &ReadOptions) -> Result<Loaded, Failure> {
    read::read_file_with(path, opts).map_err(|e| Failure::bad_input(&e.file, &e.error))
}

/// Analyses a part that was read from `file`, as `graspfn analyze` does: its errors in
/// the file's terms (`loaded.rename`), an analysis that cannot answer to its precision as
/// bad input.
pub fn analyze(file: &str, part: &Part, loaded: Option<&Loaded>) -> Result<Analysis, Failure> {
    graspfn::analyze(part).map_err(|e| match e {
        graspfn::Error::Part(p) => {
            let p = loaded.map_or(p.clone(), |l| l.rename(p));
            Failure::bad_input(file, &p)
        }
        graspfn::Error::Analysis(a) => Failure::new(FailureKind::BadInput, file, "", a),
    })
}

/// Checks an analysis against its part by the independent path
/// (`graspfn::verify::check`).
pub fn check<'a>(file: &str, part: &'a Part, a: &'a Analysis) -> Result<Checked<'a>, Failure> {
    graspfn::verify::check(part, a)
        .map_err(|d| Failure::new(FailureKind::Disagreement, file, "", d))
}

/// The verified plan of `kind` for gripper angle errors up to `±angle_error` radians
/// (`Checked::plan_for`).
pub fn plan(
    file: &str,
    checked: &Checked<'_>,
    kind: PlanKind,
    angle_error: f64,
) -> Result<graspfn::Plan, Failure> {
    plan_for_class(file, checked, kind, angle_error, 0.0)
}

/// The verified plan of `kind` for gripper angle errors up to `±angle_error` radians and
/// a center of mass anywhere within `com_error` of the nominal one
/// (`Checked::plan_for_class`).
pub fn plan_for_class(
    file: &str,
    checked: &Checked<'_>,
    kind: PlanKind,
    angle_error: f64,
    com_error: f64,
) -> Result<graspfn::Plan, Failure> {
    plan_for_tolerances(file, checked, kind, angle_error, com_error, 0.0)
}

/// The verified plan of `kind` for gripper angle errors up to `±angle_error` radians, a
/// center-of-mass error `com_error` and every vertex within `shape_tolerance` of its place
/// (`Checked::plan_for_tolerances`).
pub fn plan_for_tolerances(
    file: &str,
    checked: &Checked<'_>,
    kind: PlanKind,
    angle_error: f64,
    com_error: f64,
    shape_tolerance: f64,
) -> Result<graspfn::Plan, Failure> {
    checked
        .plan_for_tolerances(kind, angle_error, com_error, shape_tolerance)
        .map_err(|r| match r {
            Refusal::NoPlan(n) => Failure::new(FailureKind::NoPlan, file, "", n),
            Refusal::Disagreement(d) => Failure::new(FailureKind::Disagreement, file, "", d),
        })
}

/// How every part of a batch is read and planned.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Options {
    /// The unit of length (`--units`), for every part.
    pub units: Option<String>,
    /// The gripper angle error both plans must tolerate, radians (`--angle-error`).
    pub angle_error: f64,
    /// The longest one part may take (`--time-limit`): past it the part is stopped at
    /// its next checkpoint and its record says `timeout`, so that one part never holds
    /// up the run. `None`: no limit.
    pub time_limit: Option<std::time::Duration>,
}

/// One part of a batch: the JSON line of `graspfn batch`.
#[derive(Clone, Debug, Serialize)]
pub struct Record {
    /// The file, as given or as found under a folder or glob.
    pub file: String,
    /// The part's name (`null` when the file could not be read).
    pub name: Option<String>,
    /// The reader's warnings.
    pub warnings: Vec<String>,
    /// The analysis, briefly (`null` when the part could not be read or analysed).
    pub analysis: Option<Summary>,
    /// The squeeze plan (the plan JSON of `graspfn plan --json`), or why there is none.
    pub squeeze: Option<Outcome>,
    /// The push-grasp plan, or why there is none.
    pub push_grasp: Option<Outcome>,
    /// Why the part could not be read, analysed or checked (`null` when it was).
    pub error: Option<Failure>,
}

/// A plan, or why there is none.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Outcome {
    /// The verified plan.
    Plan(Box<PlanReport>),
    /// Why there is none.
    Refused {
        /// The failure: `no-plan`, `disagreement` or `internal`.
        error: Failure,
    },
}

impl Outcome {
    /// The plan, if there is one.
    pub fn plan(&self) -> Option<&PlanReport> {
        match self {
            Outcome::Plan(p) => Some(p),
            Outcome::Refused { .. } => None,
        }
    }

    /// The failure, if there is no plan.
    pub fn failure(&self) -> Option<&Failure> {
        match self {
            Outcome::Plan(_) => None,
            Outcome::Refused { error } => Some(error),
        }
    }
}

/// A part's analysis, briefly.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// Arcs of the outline and its holes (for a polygon, its vertices).
    pub arcs: usize,
    /// Holes.
    pub holes: usize,
    /// Whether every arc is a segment.
    pub polygon: bool,
    /// The unit of length, when known.
    pub units: Option<String>,
    /// The region's area.
    pub area: f64,
    /// The center of mass used.
    pub center_of_mass: [f64; 2],
    /// Vertices of the convex hull.
    pub hull_vertices: usize,
    /// The diameter function's extrema, briefly.
    pub diameter: FunctionSummary,
    /// The radius function's extrema, briefly.
    pub radius: FunctionSummary,
    /// Symmetry period of the squeeze function, degrees.
    pub squeeze_symmetry_deg: f64,
    /// Symmetry period of the push-grasp function, degrees.
    pub push_grasp_symmetry_deg: f64,
}

/// A diameter or radius function, briefly.
#[derive(Clone, Debug, Serialize)]
pub struct FunctionSummary {
    /// Symmetry period, degrees.
    pub symmetry_deg: f64,
    /// Local maxima (ends of ramps among them).
    pub maxima: usize,
    /// Local minima (ends of ramps among them).
    pub minima: usize,
    /// Intervals of constant value.
    pub ramps: usize,
}

fn function_summary(r: &json::FunctionReport) -> FunctionSummary {
    let count = |k: &str| r.extrema.iter().filter(|e| e.kind == k).count();
    FunctionSummary {
        symmetry_deg: r.symmetry_deg,
        maxima: count("max"),
        minima: count("min"),
        ramps: r.ramps.len(),
    }
}

/// The summary of an analysis of `part`.
pub fn summary(part: &Part, a: &Analysis) -> Summary {
    let r = json::analysis_report(a);
    Summary {
        arcs: part.loops().map(|l| l.arcs.len()).sum(),
        holes: part.holes.len(),
        polygon: part.is_polygon(),
        units: r.units,
        area: r.area,
        center_of_mass: r.center_of_mass,
        hull_vertices: r.hull.vertices,
        diameter: function_summary(&r.diameter),
        radius: function_summary(&r.radius),
        squeeze_symmetry_deg: r.squeeze.symmetry_deg,
        push_grasp_symmetry_deg: r.push_grasp.symmetry_deg,
    }
}

impl Record {
    fn new(file: &str) -> Record {
        Record {
            file: file.to_string(),
            name: None,
            warnings: vec![],
            analysis: None,
            squeeze: None,
            push_grasp: None,
            error: None,
        }
    }

    fn unread(file: &str, error: Failure) -> Record {
        Record {
            error: Some(error),
            ..Record::new(file)
        }
    }

    /// Every failure of this record: the part's, then the plans'.
    pub fn failures(&self) -> impl Iterator<Item = &Failure> {
        self.error.iter().chain(
            [&self.squeeze, &self.push_grasp]
                .into_iter()
                .flatten()
                .filter_map(Outcome::failure),
        )
    }

    /// The record as one line of JSON (no newline).
    pub fn to_json_line(&self) -> String {
        // Every field is a string, a finite number, a bool or a list of them.
        serde_json::to_string(self).unwrap_or_else(|e| {
            let f = Failure::new(FailureKind::Internal, &self.file, "", e);
            serde_json::to_string(&Record::unread(&self.file, f)).unwrap_or_default()
        })
    }
}

/// A caught panic's payload, unless it is the time limit's stop
/// ([`graspfn::cancel::Cancelled`]), which goes on unwinding to the deadline that set it.
fn passed_on(p: Box<dyn std::any::Any + Send>) -> Box<dyn std::any::Any + Send> {
    if p.is::<graspfn::cancel::Cancelled>() {
        std::panic::resume_unwind(p);
    }
    p
}

/// Reads, analyses, checks and plans one part file (both plans); whatever goes wrong,
/// even a panic, is in the record.
pub fn process(path: &str, opts: &Options) -> Record {
    let run = || {
        std::panic::catch_unwind(|| process_inner(path, opts)).unwrap_or_else(|p| {
            Record::unread(path, Failure::internal(path, passed_on(p).as_ref()))
        })
    };
    match opts.time_limit {
        None => run(),
        Some(limit) => graspfn::cancel::with_deadline(std::time::Instant::now() + limit, run)
            .unwrap_or_else(|_| {
                let f = Failure::new(
                    FailureKind::Timeout,
                    path,
                    "",
                    format!(
                        "stopped after the time limit of {} s per part (--time-limit raises it)",
                        limit.as_secs_f64()
                    ),
                );
                Record::unread(path, f)
            }),
    }
}

fn process_inner(path: &str, opts: &Options) -> Record {
    let read_opts = ReadOptions {
        units: opts.units.clone(),
        ..ReadOptions::default()
    };
    let loaded = match read(path, &read_opts) {
        Ok(l) => l,
        Err(f) => return Record::unread(path, f),
    };
    let mut rec = Record::new(path);
    rec.name = Some(loaded.part.name.clone());
    rec.warnings = loaded.warnings.clone();
    let part = &loaded.part;
    let a = match analyze(path, part, Some(&loaded)) {
        Ok(a) => a,
        Err(f) => {
            rec.error = Some(f);
            return rec;
        }
    };
    rec.analysis = Some(summary(part, &a));
    let checked = match check(path, part, &a) {
        Ok(c) => c,
        Err(f) => {
            rec.error = Some(f);
            return rec;
        }
    };
    let outcome = |kind| {
        let planned = std::panic::catch_unwind(|| plan(path, &checked, kind, opts.angle_error))
            .unwrap_or_else(|p| Err(Failure::internal(path, passed_on(p).as_ref())));
        Some(match planned {
            Ok(p) => Outcome::Plan(Box::new(json::plan_report(&p))),
            Err(error) => Outcome::Refused { error },
        })
    };
    rec.squeeze = outcome(PlanKind::Squeeze);
    rec.push_grasp = outcome(PlanKind::PushGrasp);
    rec
}

/// How a batch went: counts of its records.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Counts {
    /// Part files.
    pub parts: usize,
    /// Parts read, analysed and checked.
    pub analysed: usize,
    /// Parts with both plans.
    pub planned: usize,
    /// Parts without a squeeze or a push-grasp plan (no plan exists).
    pub no_plan: usize,
    /// Bad input: files that could not be read or analysed (or not within the time
    /// limit per part).
    pub bad_input: usize,
    /// Parts with a disagreement or an internal error (a bug: please report it).
    pub refused: usize,
}

impl Counts {
    /// Counts one record.
    pub fn add(&mut self, r: &Record) {
        self.parts += 1;
        match &r.error {
            None => self.analysed += 1,
            // A part past the time limit was not answered, as a bad file is not.
            Some(f) if matches!(f.kind, FailureKind::BadInput | FailureKind::Timeout) => {
                self.bad_input += 1
            }
            Some(_) => self.refused += 1,
        }
        let fails: Vec<FailureKind> = r.failures().map(|f| f.kind).collect();
        if r.error.is_none() && fails.is_empty() {
            self.planned += 1;
        }
        if fails.contains(&FailureKind::NoPlan) {
            self.no_plan += 1;
        }
        if r.error.is_none()
            && fails
                .iter()
                .any(|k| matches!(k, FailureKind::Disagreement | FailureKind::Internal))
        {
            self.refused += 1;
        }
    }

    /// The exit status of `graspfn batch`: 3 when any part or plan was refused by its
    /// check (or hit a bug), else 2 when any file was bad input, else 0 (parts without a
    /// plan are answered: their records say so).
    pub fn exit_status(&self) -> u8 {
        if self.refused > 0 {
            3
        } else if self.bad_input > 0 {
            2
        } else {
            0
        }
    }
}

impl std::fmt::Display for Counts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s =
            |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
        write!(
            f,
            "{}: {} analysed, {} with both plans, {} without a plan, {} bad input, {} refused",
            s(self.parts, "part", "parts"),
            self.analysed,
            self.planned,
            self.no_plan,
            self.bad_input,
            self.refused,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example(name: &str) -> String {
        format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"))
    }

    #[test]
    fn a_good_part_has_its_summary_and_both_plans() {
        let r = process(&example("lshape.json"), &Options::default());
        assert!(r.error.is_none(), "{:?}", r.error);
        let s = r.analysis.as_ref().unwrap();
        assert_eq!((s.arcs, s.holes, s.polygon), (6, 0, true));
        assert!(r.squeeze.as_ref().unwrap().plan().unwrap().verified);
        assert!(r.push_grasp.as_ref().unwrap().plan().unwrap().verified);
        let mut c = Counts::default();
        c.add(&r);
        assert_eq!((c.planned, c.exit_status()), (1, 0));
    }

    #[test]
    fn a_disc_has_no_plan_and_is_not_bad_input() {
        let r = process(&example("disc.json"), &Options::default());
        assert!(r.error.is_none());
        let f = r.squeeze.as_ref().unwrap().failure().unwrap();
        assert_eq!(f.kind, FailureKind::NoPlan);
        assert!(
            f.message.starts_with(&example("disc.json")),
            "{}",
            f.message
        );
        let mut c = Counts::default();
        c.add(&r);
        assert_eq!((c.no_plan, c.planned, c.exit_status()), (1, 0, 0));
    }

    #[test]
    fn a_bad_file_is_a_record_with_its_file_and_place() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.json");
        std::fs::write(&p, r#"{"polygon": [[0, 0], [1, "x"], [0, 1]]}"#).unwrap();
        let file = p.to_str().unwrap();
        let r = process(file, &Options::default());
        let e = r.error.as_ref().unwrap();
        assert_eq!(e.kind, FailureKind::BadInput);
        assert_eq!(e.place, "polygon vertex 1");
        assert_eq!(
            e.message,
            format!("{file}: polygon vertex 1: expected a number, not a string")
        );
        assert!(r.name.is_none() && r.analysis.is_none() && r.squeeze.is_none());
        let line = r.to_json_line();
        let v: serde_json::Value = serde_json::from_str(&line).unwrap();
        assert_eq!(v["error"]["kind"], "bad-input");
        assert_eq!(v["squeeze"], serde_json::Value::Null);
        let mut c = Counts::default();
        c.add(&r);
        assert_eq!((c.bad_input, c.exit_status()), (1, 2));
    }

    #[test]
    fn a_missing_file_is_bad_input() {
        let r = process("/nonexistent/part.json", &Options::default());
        assert_eq!(
            r.error.unwrap().message,
            "/nonexistent/part.json: no such file"
        );
    }
}
