//! Output: the report JSON of the conventions, tables for people, and the pictures and
//! HTML page of `graspfn report`.
//!
//! ```
//! use graspfn::{read, analyze, report};
//! let part = read::json::parse_part(r#"{"name": "L", "polygon": [[0,0],[2,0],[2,1],[1,1],[1,2],[0,2]]}"#).unwrap();
//! let analysis = analyze(&part).unwrap();
//! let r = report::build_report(&part, &analysis, &report::ReportOptions::default());
//! assert_eq!(r.files.len(), 10); // eight pictures of the paper, robustness.svg, index.html
//! assert!(r.file("diameter.svg").unwrap().contains("class=\"extremum"));
//! ```

pub mod files;
pub mod html;
pub mod json;
pub mod plot;
pub mod svg;
pub mod table;
pub mod trace;

use crate::analysis::Analysis;
use crate::error::NoPlan;
use crate::part::Part;
use crate::plan::PlanKind;
use crate::transfer::TransferKind;
pub use files::{Report, ReportOptions, FILES};
use std::io;
use std::path::{Path, PathBuf};

/// Every picture and the page, in memory. A part without a plan gets its report, with
/// "no plan" panels where the plans would be.
pub fn build_report(part: &Part, a: &Analysis, opts: &ReportOptions) -> Report {
    let mut r = build_pictures(part, a, opts);
    r.files
        .push(("robustness.svg".into(), svg::robustness_svg(a, part)));
    let page = html::index_html(
        a,
        &r.squeeze,
        &r.push_grasp,
        &html::Pictures { files: &r.files },
    );
    r.files.push(("index.html".into(), page));
    r
}

/// The SVG pictures of [`build_report`] and the plans, without the page (for a caller
/// that lays them out itself, as `graspfn serve` does).
pub fn build_pictures(part: &Part, a: &Analysis, opts: &ReportOptions) -> Report {
    // The plans as the command line gives them: simulated on the part, whose extrema
    // are checked first; a disagreement is shown where the plan would be.
    let (squeeze, push_grasp) = match crate::verify::check(part, a) {
        Ok(checked) => (
            checked
                .plan_for_tolerances(
                    PlanKind::Squeeze,
                    opts.angle_error,
                    opts.com_error,
                    opts.shape_tolerance,
                )
                .map_err(NoPlan::from),
            checked
                .plan_for_tolerances(
                    PlanKind::PushGrasp,
                    opts.angle_error,
                    opts.com_error,
                    opts.shape_tolerance,
                )
                .map_err(NoPlan::from),
        ),
        Err(d) => {
            let refused = || {
                Err(NoPlan {
                    reason: d.to_string(),
                })
            };
            (refused(), refused())
        }
    };
    let starts = if opts.starts_deg.is_empty() {
        ReportOptions::default().starts_deg
    } else {
        opts.starts_deg.clone()
    };
    let files: Vec<(String, String)> = vec![
        ("part.svg".into(), svg::part_svg(part, a)),
        (
            "diameter.svg".into(),
            svg::function_svg(a, svg::Function::Diameter),
        ),
        (
            "radius.svg".into(),
            svg::function_svg(a, svg::Function::Radius),
        ),
        (
            "squeeze.svg".into(),
            svg::transfer_svg(a, TransferKind::Squeeze, Some(&squeeze)),
        ),
        (
            "push.svg".into(),
            svg::transfer_svg(a, TransferKind::Push, Some(&push_grasp)),
        ),
        (
            "push_grasp.svg".into(),
            svg::transfer_svg(a, TransferKind::PushGrasp, Some(&push_grasp)),
        ),
        (
            "plan-squeeze.svg".into(),
            svg::plan_svg(part, a, PlanKind::Squeeze, &squeeze, &starts),
        ),
        (
            "plan-push-grasp.svg".into(),
            svg::plan_svg(part, a, PlanKind::PushGrasp, &push_grasp, &starts),
        ),
    ];
    Report {
        files,
        squeeze,
        push_grasp,
    }
}

/// Writes the report into `dir` (created if missing) and returns the paths written.
pub fn write_report(
    part: &Part,
    a: &Analysis,
    opts: &ReportOptions,
    dir: &Path,
) -> io::Result<Vec<PathBuf>> {
    let r = build_report(part, a, opts);
    std::fs::create_dir_all(dir)?;
    let mut out = Vec::with_capacity(r.files.len());
    for (name, contents) in &r.files {
        let p = dir.join(name);
        std::fs::write(&p, contents)?;
        out.push(p);
    }
    Ok(out)
}
