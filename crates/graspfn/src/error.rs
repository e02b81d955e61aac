//! Errors: those that name the place in the input where something is wrong, and those
//! of an analysis that cannot answer to the promised precision.

use thiserror::Error;

/// Something wrong with a part: where (`boundary arc 3`, `polygon vertex 5`,
/// `holes[1] arc 0`, `center_of_mass`, …) and what. Arcs and vertices are counted from 0,
/// as the arrays of the part file are.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("{}{message}", if place.is_empty() { String::new() } else { format!("{place}: ") })]
pub struct PartError {
    /// Where, in the terms of the part file (empty for the file as a whole).
    pub place: String,
    /// What is wrong.
    pub message: String,
}

impl PartError {
    /// A new error at `place`.
    pub fn new(place: impl Into<String>, message: impl Into<String>) -> Self {
        PartError {
            place: place.into(),
            message: message.into(),
        }
    }
}

/// A part file that could not be read: the file's name and what is wrong in it.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("{file}: {error}")]
pub struct ReadError {
    /// The file, as the user named it (`-` for standard input).
    pub file: String,
    /// What is wrong, and where.
    pub error: PartError,
}

/// Why a part has no plan.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("no plan: {reason}")]
pub struct NoPlan {
    /// The reason, for people.
    pub reason: String,
}

/// A computation that cannot give its answer to the promised precision (a function
/// flat to rounding where its extrema must be located, say), or a numerical breakdown:
/// the part is refused rather than answered wrongly.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("{0}")]
pub struct AnalysisError(pub String);

/// Why a part could not be analysed.
#[derive(Clone, Debug, thiserror::Error, PartialEq, Eq)]
pub enum Error {
    /// The part is not valid (bad input).
    #[error(transparent)]
    Part(#[from] PartError),
    /// The computation broke down.
    #[error("analysis failed: {0}")]
    Analysis(#[from] AnalysisError),
}

/// The analysis (or a plan) and the part itself disagree, by the independent check of
/// `graspfn::verify`: graspfn refuses to answer.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error("the analysis and its independent check disagree: {0}")]
pub struct Disagreement(pub String);
