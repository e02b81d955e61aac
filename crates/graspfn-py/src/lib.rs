//! `graspfn._graspfn`: the Python classes over the graspfn library (the package
//! `graspfn` re-exports them; its `__init__.pyi` documents them for editors).
//!
//! Every computation runs with the GIL released (`Python::detach`) and under
//! `catch_unwind`: a bug becomes `graspfn.InternalError`, never a panic across the
//! boundary. Errors are those of the command line, with the same messages
//! ([`graspfn_batch::Failure`]), raised as `graspfn.BadInput`, `graspfn.NoPlan`,
//! `graspfn.Disagreement`.

use graspfn::read::{Format, Loaded, ReadOptions};
use graspfn::report::json::{self as rj, AnalysisReport, PlanReport};
use graspfn::PlanKind;
use graspfn_batch::{Failure, FailureKind};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{PyArray2, PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

/// The Python exception for a failure (classes of `graspfn._errors`).
fn raise(py: Python<'_>, f: &Failure, file: &str) -> PyErr {
    let class = match f.kind {
        FailureKind::BadInput => "BadInput",
        FailureKind::NoPlan => "NoPlan",
        FailureKind::Disagreement => "Disagreement",
        FailureKind::Internal => "InternalError",
        // Python sets no time limit; a stopped part would be an internal error.
        FailureKind::Timeout => "InternalError",
    };
    let reason = f
        .message
        .strip_prefix(file)
        .and_then(|m| m.strip_prefix(": "))
        .unwrap_or(&f.message);
    let reason = reason
        .strip_prefix(f.place.as_str())
        .and_then(|m| m.strip_prefix(": "))
        .filter(|_| !f.place.is_empty())
        .unwrap_or(reason);
    let made = py.import("graspfn._errors").and_then(|m| {
        m.getattr(class)?
            .call1((f.message.as_str(), file, f.place.as_str(), reason))
    });
    match made {
        Ok(e) => PyErr::from_value(e),
        Err(e) => e,
    }
}

/// Runs `f` without the GIL and under `catch_unwind`; a panic becomes an internal error
/// about `file`.
fn compute<T: Send>(
    py: Python<'_>,
    file: &str,
    f: impl FnOnce() -> Result<T, Failure> + Send,
) -> PyResult<T> {
    py.detach(|| {
        catch_unwind(AssertUnwindSafe(f))
            .unwrap_or_else(|p| Err(Failure::internal(file, p.as_ref())))
    })
    .map_err(|e| raise(py, &e, file))
}

/// A bad input about `file` (in-memory parts: `<json>`, `<polygon>`).
fn bad(file: &str, place: &str, what: impl std::fmt::Display) -> Failure {
    Failure::bad_input(file, &graspfn::PartError::new(place, what.to_string()))
}

/// A part as read: its file (or `<json>`, `<polygon>`), the part and the reader's
/// warnings.
struct Source {
    file: String,
    loaded: Loaded,
}

/// A part: read from a file ([`read`]), from JSON ([`Part::from_json`]) or from points
/// ([`Part::polygon`]).
#[pyclass(frozen, module = "graspfn")]
struct Part {
    src: Arc<Source>,
}

fn parse_json(py: Python<'_>, file: &str, bytes: Vec<u8>, opts: ReadOptions) -> PyResult<Part> {
    let f = file.to_string();
    let loaded = compute(py, file, move || {
        graspfn::read::parse_bytes(&bytes, Format::Json, "part", &opts)
            .map_err(|e| Failure::bad_input(&f, &e))
    })?;
    Ok(Part {
        src: Arc::new(Source {
            file: file.to_string(),
            loaded,
        }),
    })
}

/// `obj` as JSON text, by `graspfn._errors._dumps` (numpy arrays and scalars allowed).
fn dumps(py: Python<'_>, file: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<u8>> {
    let text = py
        .import("graspfn._errors")?
        .getattr("_dumps")?
        .call1((obj,))
        .map_err(|e| {
            // An object of no JSON type is the caller's TypeError; numbers that JSON
            // cannot hold (NaN, infinities) are the part's.
            if e.is_instance_of::<pyo3::exceptions::PyTypeError>(py) {
                return e;
            }
            let what = format!("cannot be written as JSON: {}", e.value(py));
            raise(py, &bad(file, "", what), file)
        })?;
    Ok(text.extract::<String>()?.into_bytes())
}

fn units_opts(units: Option<String>) -> ReadOptions {
    ReadOptions {
        units,
        ..ReadOptions::default()
    }
}

#[pymethods]
impl Part {
    /// A part from the JSON part format of the conventions: a `str` or `bytes` of JSON
    /// text, or a `dict` as `json.loads` gives it.
    #[staticmethod]
    #[pyo3(signature = (data, *, units=None))]
    fn from_json(py: Python<'_>, data: &Bound<'_, PyAny>, units: Option<String>) -> PyResult<Part> {
        const FILE: &str = "<json>";
        let bytes = if let Ok(s) = data.cast::<PyString>() {
            s.to_cow()?.as_bytes().to_vec()
        } else if let Ok(b) = data.cast::<PyBytes>() {
            b.as_bytes().to_vec()
        } else {
            dumps(py, FILE, data)?
        };
        parse_json(py, FILE, bytes, units_opts(units))
    }

    /// A polygon from its vertices in boundary order: a list of `[x, y]` or an `(n, 2)`
    /// numpy array.
    #[staticmethod]
    #[pyo3(signature = (points, *, name=None, units=None))]
    fn polygon(
        py: Python<'_>,
        points: &Bound<'_, PyAny>,
        name: Option<String>,
        units: Option<String>,
    ) -> PyResult<Part> {
        const FILE: &str = "<polygon>";
        let np = py.import("numpy")?;
        let polygon: serde_json::Value = if points.is_instance(&np.getattr("ndarray")?)? {
            let arr = np.call_method1("asarray", (points, np.getattr("float64")?))?;
            let arr: PyReadonlyArrayDyn<'_, f64> = arr.extract()?;
            let shape = arr.shape().to_vec();
            if shape.len() != 2 || shape[1] != 2 {
                let e = bad(
                    FILE,
                    "polygon",
                    format!("must be an (n, 2) array of points, not one of shape {shape:?}"),
                );
                return Err(raise(py, &e, FILE));
            }
            let a = arr.as_array();
            let mut pts = Vec::with_capacity(shape[0]);
            for i in 0..shape[0] {
                let xy = [a[[i, 0]], a[[i, 1]]];
                let num = |x: f64| serde_json::Number::from_f64(x).map(serde_json::Value::Number);
                match (num(xy[0]), num(xy[1])) {
                    (Some(x), Some(y)) => pts.push(serde_json::Value::Array(vec![x, y])),
                    _ => {
                        let e = bad(
                            FILE,
                            &format!("polygon vertex {i}"),
                            "a number is not finite",
                        );
                        return Err(raise(py, &e, FILE));
                    }
                }
            }
            serde_json::Value::Array(pts)
        } else {
            serde_json::from_slice(&dumps(py, FILE, points)?)
                .map_err(|e| raise(py, &bad(FILE, "polygon", e), FILE))?
        };
        let mut obj = serde_json::Map::new();
        if let Some(n) = name {
            obj.insert("name".into(), n.into());
        }
        obj.insert("polygon".into(), polygon);
        let bytes = serde_json::to_vec(&obj).map_err(|e| raise(py, &bad(FILE, "", e), FILE))?;
        parse_json(py, FILE, bytes, units_opts(units))
    }

    /// The part's name (the file's, else the file's stem, else `"part"`).
    #[getter]
    fn name(&self) -> String {
        self.src.loaded.part.name.clone()
    }

    /// The unit of length, when known.
    #[getter]
    fn units(&self) -> Option<String> {
        self.src.loaded.part.units.clone()
    }

    /// The file it was read from (`"<json>"`, `"<polygon>"` for parts made in memory).
    #[getter]
    fn file(&self) -> String {
        self.src.file.clone()
    }

    /// What the reader had to say (outlines not read, elements ignored, …).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.src.loaded.warnings.clone()
    }

    /// Arcs of the outline and its holes (for a polygon, its vertices).
    #[getter]
    fn arcs(&self) -> usize {
        self.src.loaded.part.loops().map(|l| l.arcs.len()).sum()
    }

    /// Holes.
    #[getter]
    fn holes(&self) -> usize {
        self.src.loaded.part.holes.len()
    }

    /// Whether every arc is a segment.
    #[getter]
    fn is_polygon(&self) -> bool {
        self.src.loaded.part.is_polygon()
    }

    /// The outline's vertices (the ends of its arcs), an `(n, 2)` float64 array.
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        points_array(py, &self.src.loaded.part.outline.vertices())
    }

    /// The whole analysis, checked by the independent path (`graspfn::verify`), as
    /// `graspfn analyze` gives it. Raises `BadInput` (a part that cannot be analysed to
    /// the promised precision) or `Disagreement`.
    fn analyze(&self, py: Python<'_>) -> PyResult<Analysis> {
        analyze(py, &self.src)
    }

    /// The part, its hull, center of mass and extrema (`part.svg` of `graspfn report`),
    /// for notebooks; `None` where the part cannot be analysed.
    fn _repr_svg_(&self, py: Python<'_>) -> Option<String> {
        let a = analyze(py, &self.src).ok()?;
        picture(py, &a, false).ok()
    }

    fn __repr__(&self) -> String {
        let p = &self.src.loaded.part;
        format!(
            "<graspfn.Part {:?}: {} arcs{}{}, from {}>",
            p.name,
            self.arcs(),
            if p.is_polygon() { ", a polygon" } else { "" },
            match p.holes.len() {
                0 => String::new(),
                n => format!(", {n} holes"),
            },
            self.src.file
        )
    }
}

fn points_array<'py>(py: Python<'py>, pts: &[graspfn::Point]) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<Vec<f64>> = pts.iter().map(|p| vec![p.x, p.y]).collect();
    PyArray2::from_vec2(py, &rows).unwrap_or_else(|_| PyArray2::zeros(py, [0, 2], false))
}

/// Reads a part file (`.json`, `.svg`, `.dxf`; JSON for any other name) as
/// `graspfn analyze` does.
#[pyfunction(name = "read")]
#[pyo3(signature = (path, *, element=None, layer=None, units=None, join_tolerance=None))]
fn read_part(
    py: Python<'_>,
    path: std::path::PathBuf,
    element: Option<String>,
    layer: Option<String>,
    units: Option<String>,
    join_tolerance: Option<f64>,
) -> PyResult<Part> {
    let file = path.to_string_lossy().into_owned();
    let opts = ReadOptions {
        element,
        layer,
        units,
        join_tolerance,
    };
    let f = file.clone();
    let loaded = compute(py, &file, move || match path.to_str() {
        Some(p) => graspfn_batch::read(p, &opts),
        None => Err(bad(&f, "", "the file's name is not UTF-8")),
    })?;
    Ok(Part {
        src: Arc::new(Source { file, loaded }),
    })
}

fn analyze(py: Python<'_>, src: &Arc<Source>) -> PyResult<Analysis> {
    let s = src.clone();
    let (analysis, report) = compute(py, &src.file, move || {
        let part = &s.loaded.part;
        let a = graspfn_batch::analyze(&s.file, part, Some(&s.loaded))?;
        graspfn_batch::check(&s.file, part, &a)?;
        let r = rj::analysis_report(&a);
        Ok((a, r))
    })?;
    Ok(Analysis {
        src: src.clone(),
        analysis: Arc::new(analysis),
        report: Arc::new(report),
    })
}

/// The analysis of a part, checked: hull, center of mass, extrema and ramps of the
/// diameter and radius functions, and the squeeze, push and push-grasp functions.
/// Angles are degrees (as in the JSON), except the arguments of `diameter` and `radius`.
#[pyclass(frozen, module = "graspfn")]
struct Analysis {
    src: Arc<Source>,
    analysis: Arc<graspfn::Analysis>,
    report: Arc<AnalysisReport>,
}

/// An extremum of the diameter or radius function.
#[pyclass(frozen, get_all, module = "graspfn")]
#[derive(Clone)]
struct Extremum {
    /// `"max"` or `"min"`.
    kind: String,
    /// The jaw direction, degrees in `[0, period)`.
    angle_deg: f64,
    /// The diameter or radius there.
    value: f64,
    /// `"vertex-vertex"`, `"vertex-arc"`, `"arc-arc"` (diameter), `"vertex"`, `"arc"`
    /// (radius).
    contact: String,
    /// The contact points, `(x, y)` each.
    points: Vec<(f64, f64)>,
    /// Curve parameters of the contact points on curved arcs (`None` elsewhere), or
    /// `None` when no contact is on a curve.
    params: Option<Vec<Option<f64>>>,
}

#[pymethods]
impl Extremum {
    fn __repr__(&self) -> String {
        format!(
            "<graspfn.Extremum {} {} at {}°, {} contact>",
            self.kind, self.value, self.angle_deg, self.contact
        )
    }
}

/// An interval of constant diameter or radius.
#[pyclass(frozen, get_all, module = "graspfn")]
#[derive(Clone)]
struct Ramp {
    /// Start, degrees in `[0, period)`.
    from_deg: f64,
    /// End, degrees (may exceed the period).
    to_deg: f64,
    /// The constant value.
    value: f64,
}

#[pymethods]
impl Ramp {
    fn __repr__(&self) -> String {
        format!(
            "<graspfn.Ramp {} on [{}°, {}°]>",
            self.value, self.from_deg, self.to_deg
        )
    }
}

/// A piece of a transfer function: a step (`[from_deg, to_deg)` to `to_angle_deg`) or a
/// ramp (`to_angle_deg` is `None`: every angle stays).
#[pyclass(frozen, get_all, module = "graspfn")]
#[derive(Clone)]
struct Piece {
    /// `"step"` or `"ramp"`.
    kind: String,
    /// Start (included), degrees.
    from_deg: f64,
    /// End (excluded, may exceed the period), degrees.
    to_deg: f64,
    /// Where a step goes, degrees in `[0, period)`.
    to_angle_deg: Option<f64>,
}

#[pymethods]
impl Piece {
    fn __repr__(&self) -> String {
        match self.to_angle_deg {
            Some(t) => format!(
                "<graspfn.Piece step [{}°, {}°) → {t}°>",
                self.from_deg, self.to_deg
            ),
            None => format!(
                "<graspfn.Piece ramp [{}°, {}°)>",
                self.from_deg, self.to_deg
            ),
        }
    }
}

/// A transfer function (squeeze, push or push-grasp): its period, symmetry and pieces.
#[pyclass(frozen, get_all, module = "graspfn")]
#[derive(Clone)]
struct Transfer {
    /// 180 or 360.
    period_deg: f64,
    /// The symmetry period, degrees.
    symmetry_deg: f64,
    /// Steps and ramps, in order.
    pieces: Vec<Piece>,
}

#[pymethods]
impl Transfer {
    fn __repr__(&self) -> String {
        format!(
            "<graspfn.Transfer: {} pieces, period {}°, symmetry {}°>",
            self.pieces.len(),
            self.period_deg,
            self.symmetry_deg
        )
    }
}

/// The convex hull.
#[pyclass(frozen, module = "graspfn")]
struct Hull {
    analysis: Arc<graspfn::Analysis>,
}

#[pymethods]
impl Hull {
    /// Its vertices (the ends of its edges, segments or convex arcs): as many as the
    /// JSON's `hull.vertices`.
    #[getter]
    fn vertices(&self) -> usize {
        self.analysis.hull.len()
    }

    /// Its perimeter.
    #[getter]
    fn perimeter(&self) -> f64 {
        self.analysis.perimeter()
    }

    /// Its vertices, an `(n, 2)` float64 array, counterclockwise.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        points_array(py, &self.analysis.hull.vertices)
    }

    fn __repr__(&self) -> String {
        format!(
            "<graspfn.Hull: {} vertices, perimeter {}>",
            self.vertices(),
            self.perimeter()
        )
    }
}

/// One stage of a plan.
#[pyclass(frozen, get_all, module = "graspfn")]
#[derive(Clone)]
struct Stage {
    /// The world gripper angle, degrees.
    action_deg: f64,
    /// The jaw directions this action accepts, `[a, b)`, degrees.
    interval_deg: (f64, f64),
    /// Where the jaw directions are before the action, degrees.
    input_deg: (f64, f64),
    /// Where they are after it, degrees.
    output_deg: (f64, f64),
}

#[pymethods]
impl Stage {
    fn __repr__(&self) -> String {
        format!("<graspfn.Stage at {}°>", self.action_deg)
    }
}

/// A plan: world gripper angles that bring the part from any orientation to
/// `final_deg` (up to `symmetry_deg`); `verified` when its own propagation and the
/// independent simulation on the part both passed.
#[pyclass(frozen, module = "graspfn")]
struct Plan {
    report: PlanReport,
}

fn pair(p: [f64; 2]) -> (f64, f64) {
    (p[0], p[1])
}

#[pymethods]
impl Plan {
    /// `"squeeze"` or `"push-grasp"`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.report.kind
    }
    /// The world gripper angles, in order, degrees.
    #[getter]
    fn actions_deg(&self) -> Vec<f64> {
        self.report.actions_deg.clone()
    }
    /// The final jaw direction in the part's frame, degrees.
    #[getter]
    fn final_deg(&self) -> f64 {
        self.report.final_deg
    }
    /// The symmetry period up to which the part is oriented, degrees.
    #[getter]
    fn symmetry_deg(&self) -> f64 {
        self.report.symmetry_deg
    }
    /// The error every action may have, independently, degrees.
    #[getter]
    fn margin_deg(&self) -> f64 {
        self.report.margin_deg
    }
    /// The gripper angle error the plan was made and checked for, degrees.
    #[getter]
    fn angle_error_deg(&self) -> f64 {
        self.report.certified_for.angle_error_deg
    }
    /// The center-of-mass error the plan was made and checked for (the part's units).
    #[getter]
    fn com_error(&self) -> f64 {
        self.report.certified_for.com_error
    }
    /// The shape tolerance the plan was made and checked for (the part's units).
    #[getter]
    fn shape_tolerance(&self) -> f64 {
        self.report.certified_for.shape_tolerance
    }
    /// How far from `final_deg` a part of the class may end, degrees (0 without a shape
    /// tolerance).
    #[getter]
    fn final_within_deg(&self) -> f64 {
        self.report.final_within_deg
    }
    /// `margin_deg` less `angle_error_deg`.
    #[getter]
    fn margin_beyond_deg(&self) -> f64 {
        self.report.margin_beyond_deg
    }
    /// Checked by propagation and by the simulation on the part.
    #[getter]
    fn verified(&self) -> bool {
        self.report.verified
    }
    /// The stages, one per action.
    #[getter]
    fn stages(&self) -> Vec<Stage> {
        self.report
            .stages
            .iter()
            .map(|s| Stage {
                action_deg: s.action_deg,
                interval_deg: pair(s.interval_deg),
                input_deg: pair(s.input_deg),
                output_deg: pair(s.output_deg),
            })
            .collect()
    }
    /// Exactly what `graspfn plan PART [--push-grasp] --json` prints.
    fn to_json(&self) -> PyResult<String> {
        pretty(&self.report)
    }
    /// The plan JSON as a `dict`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        loads(py, &self.to_json()?)
    }
    fn __repr__(&self) -> String {
        format!(
            "<graspfn.Plan {} {:?} → {}° (up to {}°), margin {}°{}>",
            self.report.kind,
            self.report.actions_deg,
            self.report.final_deg,
            self.report.symmetry_deg,
            self.report.margin_deg,
            if self.report.verified {
                ", verified"
            } else {
                ""
            }
        )
    }
}

/// The JSON text as `graspfn … --json` prints it (with the newline).
fn pretty<T: serde::Serialize + ?Sized>(v: &T) -> PyResult<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

fn loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

fn extrema(f: &rj::FunctionReport) -> Vec<Extremum> {
    f.extrema
        .iter()
        .map(|e| Extremum {
            kind: e.kind.into(),
            angle_deg: e.angle_deg,
            value: e.value,
            contact: e.contact.into(),
            points: e.points.iter().map(|&p| pair(p)).collect(),
            params: e.params.clone(),
        })
        .collect()
}

fn ramps(f: &rj::FunctionReport) -> Vec<Ramp> {
    f.ramps
        .iter()
        .map(|r| Ramp {
            from_deg: r.from_deg,
            to_deg: r.to_deg,
            value: r.value,
        })
        .collect()
}

fn transfer(t: &rj::TransferReport) -> Transfer {
    Transfer {
        period_deg: t.period_deg,
        symmetry_deg: t.symmetry_deg,
        pieces: t
            .pieces
            .iter()
            .map(|p| Piece {
                kind: p.kind.into(),
                from_deg: p.from_deg,
                to_deg: p.to_deg,
                to_angle_deg: p.to_angle_deg,
            })
            .collect(),
    }
}

/// `width` and `height` of an SVG picture's root element.
fn svg_size(svg: &str) -> Option<(f64, f64)> {
    let head = &svg[svg.find("<svg")?..];
    let head = &head[..head.find('>')?];
    let attr = |name: &str| -> Option<f64> {
        let i = head.find(&format!(" {name}=\""))? + name.len() + 3;
        head[i..].split('"').next()?.parse().ok()
    };
    Some((attr("width")?, attr("height")?))
}

/// The part's picture, and with `diameter` the diameter function's beside it (one SVG,
/// the two side by side).
fn picture(py: Python<'_>, a: &Analysis, diameter: bool) -> PyResult<String> {
    let (src, analysis) = (a.src.clone(), a.analysis.clone());
    compute(py, &a.src.file, move || {
        let part = graspfn::report::svg::part_svg(&src.loaded.part, &analysis);
        if !diameter {
            return Ok(part);
        }
        let d =
            graspfn::report::svg::function_svg(&analysis, graspfn::report::svg::Function::Diameter);
        let (Some((w1, h1)), Some((w2, h2))) = (svg_size(&part), svg_size(&d)) else {
            return Ok(part);
        };
        let (w, h) = (w1 + w2, h1.max(h2));
        Ok(format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" \
             width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n{}\n{}\n</svg>\n",
            part.replacen("<svg ", "<svg x=\"0\" y=\"0\" ", 1),
            d.replacen("<svg ", &format!("<svg x=\"{w1}\" y=\"0\" "), 1)
        ))
    })
}

enum Which {
    Diameter,
    Radius,
}

fn evaluate<'py>(
    py: Python<'py>,
    a: &Analysis,
    theta: &Bound<'py, PyAny>,
    which: Which,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let scalar = !theta.is_instance(&np.getattr("ndarray")?)?;
    let arr = np.call_method1("asarray", (theta, np.getattr("float64")?))?;
    let arr: PyReadonlyArrayDyn<'_, f64> = arr.extract()?;
    let shape = arr.shape().to_vec();
    let xs: Vec<f64> = arr.as_array().iter().copied().collect();
    drop(arr);
    let analysis = a.analysis.clone();
    let ys = compute(py, &a.src.file, move || {
        Ok(xs
            .iter()
            .map(|&t| match (t.is_finite(), &which) {
                (false, _) => f64::NAN,
                (true, Which::Diameter) => analysis.diameter_at(t),
                (true, Which::Radius) => analysis.radius_at(t),
            })
            .collect::<Vec<f64>>())
    })?;
    if scalar && shape.is_empty() {
        return Ok(ys[0].into_pyobject(py)?.into_any());
    }
    let out = ArrayD::from_shape_vec(IxDyn(&shape), ys)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(PyArrayDyn::from_owned_array(py, out).into_any())
}

#[pymethods]
impl Analysis {
    /// The part analysed.
    #[getter]
    fn part(&self) -> Part {
        Part {
            src: self.src.clone(),
        }
    }
    /// The part's name.
    #[getter]
    fn name(&self) -> String {
        self.report.name.clone()
    }
    /// The unit of length, when known.
    #[getter]
    fn units(&self) -> Option<String> {
        self.report.units.clone()
    }
    /// The center of mass used, `(x, y)`.
    #[getter]
    fn center_of_mass(&self) -> (f64, f64) {
        pair(self.report.center_of_mass)
    }
    /// The area of the part's region (outline minus holes).
    #[getter]
    fn area(&self) -> f64 {
        self.report.area
    }
    /// The convex hull.
    #[getter]
    fn hull(&self) -> Hull {
        Hull {
            analysis: self.analysis.clone(),
        }
    }
    /// The diameter function's extrema, sorted by angle (ends of ramps among them).
    #[getter]
    fn diameter_extrema(&self) -> Vec<Extremum> {
        extrema(&self.report.diameter)
    }
    /// The radius function's extrema, sorted by angle.
    #[getter]
    fn radius_extrema(&self) -> Vec<Extremum> {
        extrema(&self.report.radius)
    }
    /// Intervals of constant diameter.
    #[getter]
    fn diameter_ramps(&self) -> Vec<Ramp> {
        ramps(&self.report.diameter)
    }
    /// Intervals of constant radius.
    #[getter]
    fn radius_ramps(&self) -> Vec<Ramp> {
        ramps(&self.report.radius)
    }
    /// 180.
    #[getter]
    fn diameter_period_deg(&self) -> f64 {
        self.report.diameter.period_deg
    }
    /// The diameter function's symmetry period, degrees.
    #[getter]
    fn diameter_symmetry_deg(&self) -> f64 {
        self.report.diameter.symmetry_deg
    }
    /// 360.
    #[getter]
    fn radius_period_deg(&self) -> f64 {
        self.report.radius.period_deg
    }
    /// The radius function's symmetry period, degrees.
    #[getter]
    fn radius_symmetry_deg(&self) -> f64 {
        self.report.radius.symmetry_deg
    }
    /// The squeeze function.
    #[getter]
    fn squeeze(&self) -> Transfer {
        transfer(&self.report.squeeze)
    }
    /// The push function.
    #[getter]
    fn push(&self) -> Transfer {
        transfer(&self.report.push)
    }
    /// The push-grasp function.
    #[getter]
    fn push_grasp(&self) -> Transfer {
        transfer(&self.report.push_grasp)
    }

    /// The diameter `d(θ)` at jaw directions `theta` in RADIANS (as numpy's functions
    /// take angles): a float for a Python number, an array of theta's shape for an
    /// array (float64; NaN where theta is not finite).
    fn diameter<'py>(
        &self,
        py: Python<'py>,
        theta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        evaluate(py, self, theta, Which::Diameter)
    }

    /// The radius `r(θ)` about the center of mass at jaw directions `theta` in
    /// RADIANS, as `diameter`.
    fn radius<'py>(
        &self,
        py: Python<'py>,
        theta: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        evaluate(py, self, theta, Which::Radius)
    }

    /// The shortest verified plan of `kind` (`"squeeze"` or `"push-grasp"`) that
    /// tolerates a gripper angle error of ±`angle_error` DEGREES (as `graspfn plan
    /// --angle-error`), checked on the part. Raises `NoPlan` when none exists (a disc),
    /// `Disagreement` when the check refuses it. `com_error` (the part's units): the plan
    /// holds for every center of mass within it of the nominal one (as `graspfn plan
    /// --com-error`: push-grasp plans of polygons without rotational symmetry; a squeeze
    /// does not depend on the center of mass). `shape_tolerance` (the part's units): the
    /// plan holds for every polygon whose vertices are each within it of their places
    /// (as `graspfn plan --shape-tolerance`), which it orients to within
    /// `Plan.final_within_deg`.
    #[pyo3(signature = (kind="squeeze", *, angle_error=0.0, com_error=0.0, shape_tolerance=0.0))]
    fn plan(
        &self,
        py: Python<'_>,
        kind: &str,
        angle_error: f64,
        com_error: f64,
        shape_tolerance: f64,
    ) -> PyResult<Plan> {
        let kind = match kind {
            "squeeze" => PlanKind::Squeeze,
            "push-grasp" | "push_grasp" => PlanKind::PushGrasp,
            other => {
                return Err(PyValueError::new_err(format!(
                    "kind: {other:?}: expected \"squeeze\" or \"push-grasp\""
                )))
            }
        };
        if !(angle_error.is_finite() && (0.0..90.0).contains(&angle_error)) {
            return Err(PyValueError::new_err(
                "angle_error must be a number of degrees in [0, 90)",
            ));
        }
        if !(com_error.is_finite() && com_error >= 0.0) {
            return Err(PyValueError::new_err(
                "com_error must be a length, 0 or more",
            ));
        }
        if !(shape_tolerance.is_finite() && shape_tolerance >= 0.0) {
            return Err(PyValueError::new_err(
                "shape_tolerance must be a length, 0 or more",
            ));
        }
        let (src, a) = (self.src.clone(), self.analysis.clone());
        let report = compute(py, &self.src.file, move || {
            let checked = graspfn_batch::check(&src.file, &src.loaded.part, &a)?;
            let p = graspfn_batch::plan_for_tolerances(
                &src.file,
                &checked,
                kind,
                angle_error.to_radians(),
                com_error,
                shape_tolerance,
            )?;
            Ok(rj::plan_report(&p))
        })?;
        Ok(Plan { report })
    }

    /// Writes the pictures and the page of `graspfn report` into `dir` (created if
    /// missing); `starts_deg` are the initial world orientations of the plan traces.
    /// Returns the paths written.
    #[pyo3(signature = (dir, *, starts_deg=None))]
    fn report(
        &self,
        py: Python<'_>,
        dir: std::path::PathBuf,
        starts_deg: Option<Vec<f64>>,
    ) -> PyResult<Vec<String>> {
        let mut opts = graspfn::report::ReportOptions::default();
        if let Some(s) = starts_deg {
            if s.is_empty() || s.len() > 24 || s.iter().any(|x| !x.is_finite()) {
                return Err(PyValueError::new_err(
                    "starts_deg: give 1 to 24 finite angles in degrees, e.g. [0, 90, 40, 180]",
                ));
            }
            opts.starts_deg = s;
        }
        let (src, a) = (self.src.clone(), self.analysis.clone());
        let d = dir.clone();
        let written = compute(py, &self.src.file, move || {
            Ok(graspfn::report::write_report(
                &src.loaded.part,
                &a,
                &opts,
                &d,
            ))
        })?;
        written
            .map(|files| {
                files
                    .iter()
                    .map(|p| p.to_string_lossy().into_owned())
                    .collect()
            })
            .map_err(|e| PyOSError::new_err(format!("{}: {e}", dir.display())))
    }

    /// Exactly what `graspfn analyze PART --json` prints.
    fn to_json(&self) -> PyResult<String> {
        pretty(&*self.report)
    }

    /// The report JSON as a `dict`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        loads(py, &self.to_json()?)
    }

    /// The part and its diameter function, side by side, for notebooks.
    fn _repr_svg_(&self, py: Python<'_>) -> PyResult<String> {
        picture(py, self, true)
    }

    fn __repr__(&self) -> String {
        let r = &*self.report;
        format!(
            "<graspfn.Analysis of {:?}: {} diameter and {} radius extrema, symmetry {}°>",
            r.name,
            r.diameter.extrema.len(),
            r.radius.extrema.len(),
            r.diameter.symmetry_deg
        )
    }
}

/// Every part file under `paths` (files, folders recursively, globs), analysed, checked
/// and planned on `jobs` threads: one dict per part, in input order, exactly the JSON
/// lines of `graspfn batch`. `progress(done, total)` is called on this thread as parts
/// finish (and once with 0 first).
#[pyfunction]
#[pyo3(signature = (paths, *, jobs=None, progress=None, units=None, angle_error=0.0))]
fn batch<'py>(
    py: Python<'py>,
    paths: &Bound<'py, PyAny>,
    jobs: Option<usize>,
    progress: Option<Py<PyAny>>,
    units: Option<String>,
    angle_error: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let inputs: Vec<String> =
        if paths.is_instance_of::<PyString>() || paths.hasattr("__fspath__")? {
            vec![paths
                .extract::<std::path::PathBuf>()?
                .to_string_lossy()
                .into_owned()]
        } else {
            paths
                .try_iter()?
                .map(|p| {
                    Ok(p?
                        .extract::<std::path::PathBuf>()?
                        .to_string_lossy()
                        .into_owned())
                })
                .collect::<PyResult<_>>()?
        };
    if jobs == Some(0) {
        return Err(PyValueError::new_err("jobs must be at least 1"));
    }
    if !(angle_error.is_finite() && (0.0..90.0).contains(&angle_error)) {
        return Err(PyValueError::new_err(
            "angle_error must be a number of degrees in [0, 90)",
        ));
    }
    let expanded = graspfn_batch::expand(&inputs).map_err(|message| {
        // `PATTERN: not a valid glob pattern: …`
        let f = Failure {
            kind: FailureKind::BadInput,
            message,
            place: String::new(),
        };
        raise(py, &f, "")
    })?;
    let warn = py.import("warnings")?;
    for w in &expanded.warnings {
        warn.call_method1("warn", (w.as_str(),))?;
    }
    let files = expanded.files;
    let total = files.len();
    if let Some(cb) = &progress {
        cb.call1(py, (0, total))?;
    }
    let opts = graspfn_batch::Options {
        units,
        angle_error: angle_error.to_radians(),
        time_limit: None,
    };
    let jobs = jobs.unwrap_or_else(graspfn_batch::default_jobs);
    let mut lines: Vec<String> = Vec::with_capacity(total);
    let mut failed: Option<PyErr> = None;
    let stopped = py.detach(|| {
        graspfn_batch::run(
            &files,
            &opts,
            jobs,
            |done, _| {
                Python::attach(|py| {
                    let r = match &progress {
                        Some(cb) => cb.call1(py, (done, total)).map(drop),
                        None => Ok(()),
                    };
                    match r.and_then(|()| py.check_signals()) {
                        Ok(()) => true,
                        Err(e) => {
                            failed = Some(e);
                            false
                        }
                    }
                })
            },
            |rec| {
                lines.push(rec.to_json_line());
                Ok::<_, ()>(())
            },
        )
    });
    if let Some(e) = failed {
        return Err(e);
    }
    if stopped.is_err() {
        return Err(PyOSError::new_err("graspfn.batch stopped"));
    }
    loads(py, &format!("[{}]", lines.join(",")))
}

/// graspfn's Python classes (`graspfn` re-exports them).
#[pymodule]
fn _graspfn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Part>()?;
    m.add_class::<Analysis>()?;
    m.add_class::<Extremum>()?;
    m.add_class::<Ramp>()?;
    m.add_class::<Piece>()?;
    m.add_class::<Transfer>()?;
    m.add_class::<Hull>()?;
    m.add_class::<Plan>()?;
    m.add_class::<Stage>()?;
    m.add_function(wrap_pyfunction!(read_part, m)?)?;
    m.add_function(wrap_pyfunction!(batch, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
