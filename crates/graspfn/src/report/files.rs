//! A report as files in memory: their names, the options that shape them, and the
//! lookup of one by name.

use crate::error::NoPlan;
use crate::plan::Plan;

/// What a report shows.
#[derive(Clone, Debug, PartialEq)]
pub struct ReportOptions {
    /// The initial world rotations of the plan traces, degrees (the paper's Figs. 12 and
    /// 17 use 0°, 90°, 40°, 180°).
    pub starts_deg: Vec<f64>,
    /// The gripper angle error the plans must tolerate, radians
    /// ([`Checked::plan_for_class`](crate::verify::Checked::plan_for_class)).
    pub angle_error: f64,
    /// The center-of-mass error the push-grasp plan must tolerate (the part's units).
    pub com_error: f64,
    /// The shape tolerance the plans must tolerate (the part's units).
    pub shape_tolerance: f64,
}

impl Default for ReportOptions {
    fn default() -> Self {
        ReportOptions {
            starts_deg: vec![0.0, 90.0, 40.0, 180.0],
            angle_error: 0.0,
            com_error: 0.0,
            shape_tolerance: 0.0,
        }
    }
}

/// The report's files, in memory.
#[derive(Clone, Debug)]
pub struct Report {
    /// `(file name, contents)`: the pictures, then `index.html`.
    pub files: Vec<(String, String)>,
    /// The squeeze plan, or why there is none.
    pub squeeze: Result<Plan, NoPlan>,
    /// The push-grasp plan, or why there is none.
    pub push_grasp: Result<Plan, NoPlan>,
}

impl Report {
    /// The contents of a file by name.
    pub fn file(&self, name: &str) -> Option<&str> {
        file_in(&self.files, name)
    }
}

/// The contents of the file `name` among `(name, contents)` pairs.
pub fn file_in<'a>(files: &'a [(String, String)], name: &str) -> Option<&'a str> {
    files
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, s)| s.as_str())
}

/// The names of the files of a report, in the order they are written.
pub const FILES: [&str; 10] = [
    "part.svg",
    "diameter.svg",
    "radius.svg",
    "squeeze.svg",
    "push.svg",
    "push_grasp.svg",
    "plan-squeeze.svg",
    "plan-push-grasp.svg",
    "robustness.svg",
    "index.html",
];
