//! The JSON API: a part file's content as the request body, the command line's answers
//! (`graspfn analyze --json`, `graspfn plan [--push-grasp] --json`, `graspfn report`)
//! as the response.
//!
//! Query parameters, all optional:
//!
//! * `format=json|svg|dxf`: the part file's format; else the extension of `name`
//!   (`.json`, `.svg`, `.dxf`), else sniffed from the content ([`sniff`]);
//! * `name=FILE`: the file's name: its stem names a part whose file gives no name (as
//!   the command line names it after its file), its extension may give the format;
//! * `element=ID`, `layer=NAME`, `units=U`, `join_tolerance=LEN`: the command line's
//!   `--element`, `--layer`, `--units`, `--join-tolerance`;
//! * `/api/plan`: `push_grasp=true` (or `kind=push-grasp`) for a push-grasp plan,
//!   `angle_error=DEG`, `com_error=LEN` and `shape_tolerance=LEN` for the shortest plan
//!   that tolerates that gripper angle error, center-of-mass error and shape tolerance
//!   (`graspfn plan --angle-error --com-error --shape-tolerance`; also on `/api/view`);
//! * `/api/report`: `bundle=json` for every file of the report as JSON instead of the
//!   HTML page, `starts=0,90,40,180` for the traces (`--starts`);
//! * `/api/view`: `starts=…` for the animation and the traces.
//!
//! An unknown parameter is an error (400), so that a misspelt option is never ignored.

use crate::view;
use crate::AppState;
use axum::body::{Body, Bytes};
use axum::extract::rejection::QueryRejection;
use axum::extract::{Query, State};
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::Router;
use graspfn::read::{self, Format, Loaded, ReadOptions};
use graspfn::report::{self, json, ReportOptions};
use graspfn::{analyze, Analysis, PlanKind};
use http_body_util::BodyExt;
use serde::Serialize;
use std::path::Path;
use tokio::sync::OwnedSemaphorePermit;

/// The API's routes.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/api/analyze", post(analyze_route))
        .route("/api/plan", post(plan_route))
        .route("/api/report", post(report_route))
        .route("/api/view", post(view_route))
        .route("/api/limits", get(limits_route))
}

/// An error answer: a status code and `{"error", "place", "kind", …}`.
///
/// | status | kind | when |
/// |---|---|---|
/// | 400 | `bad-input` | the reader's or the part's error (the command line's exit status 2), a bad query parameter, an unreadable body |
/// | 404 | `not-found` | no such route |
/// | 403 | `forbidden` | a request from another web page or for another host ([`crate::guard`]) |
/// | 405 | `method-not-allowed` | e.g. `GET /api/analyze` |
/// | 408 | `timeout` | the body did not arrive within the body timeout |
/// | 413 | `too-large` | the body is larger than the limit |
/// | 415 | `unsupported-media-type` | a body that is not posted as a part file's type ([`crate::guard`]) |
/// | 422 | `no-plan` | the part has no plan (exit status 1), with the reason |
/// | 500 | `disagreement` | the analysis and its independent check disagree (exit status 3) |
/// | 422 | `analysis-failed` | the computation broke down on this part |
/// | 500 | `internal` | a bug (a panic in the computation) |
/// | 503 | `busy` | every worker stayed busy for the whole time limit |
/// | 504 | `timeout` | the computation ran past the time limit |
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ApiError {
    /// The status code.
    pub status: StatusCode,
    /// A word for programs.
    pub kind: &'static str,
    /// The message, for people (a reader's error as `place: message`).
    pub error: String,
    /// The place in the part file, when known.
    pub place: Option<String>,
    /// Why there is no plan (`no-plan` only).
    pub reason: Option<String>,
}

#[derive(Serialize)]
struct ErrorBody<'a> {
    error: &'a str,
    place: Option<&'a str>,
    kind: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<&'a str>,
}

impl ApiError {
    pub(crate) fn new(status: StatusCode, kind: &'static str, error: impl Into<String>) -> Self {
        ApiError {
            status,
            kind,
            error: error.into(),
            place: None,
            reason: None,
        }
    }

    /// 400 for a part file's error.
    pub fn part(e: graspfn::PartError) -> Self {
        ApiError {
            place: (!e.place.is_empty()).then(|| e.place.clone()),
            ..ApiError::new(StatusCode::BAD_REQUEST, "bad-input", e.to_string())
        }
    }

    /// 400 for a bad request (a parameter, say).
    pub fn bad(place: &str, msg: impl Into<String>) -> Self {
        let msg = msg.into();
        ApiError {
            place: Some(place.to_string()),
            ..ApiError::new(
                StatusCode::BAD_REQUEST,
                "bad-input",
                format!("{place}: {msg}"),
            )
        }
    }

    /// 422: no plan.
    pub fn no_plan(e: &graspfn::NoPlan) -> Self {
        ApiError {
            reason: Some(e.reason.clone()),
            ..ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, "no-plan", e.to_string())
        }
    }

    /// 500: the analysis and its independent check disagree.
    pub fn disagreement(d: &graspfn::verify::Disagreement) -> Self {
        ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "disagreement",
            d.to_string(),
        )
    }

    fn too_large(limit: usize) -> Self {
        ApiError::new(
            StatusCode::PAYLOAD_TOO_LARGE,
            "too-large",
            format!("the part file is larger than this server's limit of {limit} bytes (graspfn serve --max-body-mib raises it)"),
        )
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = ErrorBody {
            error: &self.error,
            place: self.place.as_deref(),
            kind: self.kind,
            reason: self.reason.as_deref(),
        };
        let mut s = serde_json::to_string_pretty(&body).unwrap_or_else(|_| "{}".into());
        s.push('\n');
        let mut r = (self.status, s).into_response();
        r.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        );
        r
    }
}

/// 404 for any other path.
pub async fn not_found() -> ApiError {
    ApiError::new(
        StatusCode::NOT_FOUND,
        "not-found",
        "no such page or API route",
    )
}

/// 405 for a known path with another method.
pub async fn method_not_allowed() -> ApiError {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        "method-not-allowed",
        "method not allowed here: the API routes take POST with a part file as the body",
    )
}

/// The request's options, from the query string.
#[derive(Clone, Debug, Default)]
pub struct Params {
    /// The format, if given (`format`, or the extension of `name`).
    pub format: Option<Format>,
    /// The default name of the part (the stem of `name`, else `part`).
    pub stem: String,
    /// `element`, `layer`, `units`.
    pub read: ReadOptions,
    /// `/api/plan`: push-grasp.
    pub push_grasp: bool,
    /// `/api/plan`: the gripper angle error the plan must tolerate, degrees.
    pub angle_error_deg: f64,
    /// `/api/plan`: the center-of-mass error the plan must tolerate (the part's units).
    pub com_error: f64,
    /// `/api/plan`: the shape tolerance the plan must tolerate (the part's units).
    pub shape_tolerance: f64,
    /// `/api/report`: every file as JSON.
    pub bundle_json: bool,
    /// Initial orientations of the traces and the animation, degrees.
    pub starts: Option<Vec<f64>>,
}

/// Which parameters a route takes besides the readers' ones.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Route {
    Analyze,
    Plan,
    Report,
    View,
}

fn truthy(key: &str, v: &str) -> Result<bool, ApiError> {
    match v.to_ascii_lowercase().as_str() {
        "" | "1" | "true" | "yes" | "on" => Ok(true),
        "0" | "false" | "no" | "off" => Ok(false),
        _ => Err(ApiError::bad(key, format!("'{v}' is not true or false"))),
    }
}

fn parse_params(
    q: Result<Query<Vec<(String, String)>>, QueryRejection>,
    route: Route,
) -> Result<Params, ApiError> {
    let Query(pairs) = q.map_err(|e| ApiError::bad("query", e.body_text()))?;
    let mut p = Params {
        stem: "part".into(),
        ..Params::default()
    };
    let mut seen: Vec<&str> = Vec::new();
    let mut format_given = false;
    let mut name_format = None;
    for (k, v) in &pairs {
        if seen.contains(&k.as_str()) {
            return Err(ApiError::bad(k, "given twice"));
        }
        seen.push(k);
        match (k.as_str(), route) {
            ("format", _) => {
                format_given = true;
                p.format = Some(Format::of_name(v).ok_or_else(|| {
                    ApiError::bad("format", format!("'{v}' is not json, svg or dxf"))
                })?);
            }
            ("name", _) => {
                let path = Path::new(v.as_str());
                if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
                    if !stem.trim().is_empty() {
                        p.stem = stem.to_string();
                    }
                }
                name_format = path
                    .extension()
                    .and_then(|e| e.to_str())
                    .and_then(Format::of_name);
            }
            ("element", _) => p.read.element = Some(v.clone()),
            ("layer", _) => p.read.layer = Some(v.clone()),
            ("units", _) => p.read.units = Some(v.clone()),
            ("join_tolerance" | "join-tolerance", _) => {
                p.read.join_tolerance = match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() && x > 0.0 => Some(x),
                    _ => return Err(ApiError::bad(k, format!("'{v}' is not a positive length"))),
                }
            }
            ("push_grasp" | "push-grasp", Route::Plan) => p.push_grasp = truthy(k, v)?,
            ("com_error" | "com-error", Route::Plan | Route::View) => {
                p.com_error = match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() && x >= 0.0 => x,
                    _ => return Err(ApiError::bad(k, format!("'{v}' is not a length"))),
                }
            }
            ("shape_tolerance" | "shape-tolerance", Route::Plan | Route::View) => {
                p.shape_tolerance = match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() && x >= 0.0 => x,
                    _ => return Err(ApiError::bad(k, format!("'{v}' is not a length"))),
                }
            }
            ("angle_error" | "angle-error", Route::Plan | Route::View) => {
                p.angle_error_deg = match v.trim().parse::<f64>() {
                    Ok(x) if x.is_finite() && (0.0..90.0).contains(&x) => x,
                    _ => {
                        return Err(ApiError::bad(
                            k,
                            format!("'{v}' is not a number of degrees in [0, 90)"),
                        ))
                    }
                }
            }
            ("kind", Route::Plan) => {
                p.push_grasp = match v.as_str() {
                    "squeeze" => false,
                    "push-grasp" | "push_grasp" => true,
                    _ => {
                        return Err(ApiError::bad(
                            "kind",
                            format!("'{v}' is not squeeze or push-grasp"),
                        ))
                    }
                }
            }
            ("bundle", Route::Report) => {
                p.bundle_json = match v.as_str() {
                    "json" => true,
                    "html" | "" => false,
                    _ => {
                        return Err(ApiError::bad(
                            "bundle",
                            format!("'{v}' is not json or html"),
                        ))
                    }
                }
            }
            ("starts", Route::Report | Route::View) => {
                let s: Result<Vec<f64>, _> =
                    v.split(',').map(|x| x.trim().parse::<f64>()).collect();
                match s {
                    Ok(s) if !s.is_empty() && s.len() <= 24 && s.iter().all(|x| x.is_finite()) => {
                        p.starts = Some(s)
                    }
                    _ => {
                        return Err(ApiError::bad(
                            "starts",
                            "give 1 to 24 finite angles in degrees, e.g. 0,90,40,180",
                        ))
                    }
                }
            }
            _ => {
                return Err(ApiError::bad(
                    k,
                    format!(
                        "unknown parameter for this route (it takes {})",
                        known(route)
                    ),
                ))
            }
        }
    }
    if !format_given {
        p.format = name_format;
    }
    Ok(p)
}

fn known(route: Route) -> &'static str {
    match route {
        Route::Analyze => "format, name, element, layer, units, join_tolerance",
        Route::Plan => {
            "format, name, element, layer, units, join_tolerance, push_grasp, kind, angle_error, \
             com_error, shape_tolerance"
        }
        Route::Report => "format, name, element, layer, units, join_tolerance, bundle, starts",
        Route::View => {
            "format, name, element, layer, units, join_tolerance, starts, angle_error, com_error, \
             shape_tolerance"
        }
    }
}

/// The format of a part file's content: the binary DXF sentinel or an ASCII DXF's first
/// group code (a line of digits, such as `0` before `SECTION`, or `999` before a
/// comment) → DXF; `<` → SVG; anything else → JSON. A byte-order mark and leading white
/// space are skipped.
pub fn sniff(bytes: &[u8]) -> Format {
    if bytes.starts_with(b"AutoCAD Binary DXF") {
        return Format::Dxf;
    }
    let b = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let start = b
        .iter()
        .position(|c| !c.is_ascii_whitespace())
        .unwrap_or(b.len());
    let b = &b[start..];
    if b.starts_with(b"<") {
        return Format::Svg;
    }
    let line_end = b.iter().position(|&c| c == b'\n').unwrap_or(b.len());
    let first = b[..line_end].trim_ascii();
    if !first.is_empty()
        && first.len() <= 4
        && first.iter().all(u8::is_ascii_digit)
        && line_end < b.len()
    {
        return Format::Dxf;
    }
    Format::Json
}

/// Reads the body, at most [`Config::body_limit`](crate::Config::body_limit) bytes,
/// within [`Config::body_timeout`](crate::Config::body_timeout) (408 past it).
///
/// A larger body gets 413, but only after it has been read and thrown away, up to
/// [`DRAIN`] times the limit: a client that sends its body whole before reading the
/// answer (Python's urllib, Node's `fetch`) would otherwise find the connection closed
/// under it and never see the error. A client that waits for `100 Continue`, or declares
/// a body beyond the drain, is answered at once.
async fn read_body(
    headers: &HeaderMap,
    body: Body,
    config: &crate::Config,
) -> Result<Bytes, ApiError> {
    let limit = config.body_limit;
    let drain = limit.saturating_mul(DRAIN) as u64;
    let declared = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    let waits = headers
        .get(header::EXPECT)
        .is_some_and(|v| v.as_bytes().eq_ignore_ascii_case(b"100-continue"));
    if declared.is_some_and(|n| n > limit as u64 && (waits || n > drain)) {
        return Err(ApiError::too_large(limit));
    }
    let read = async move {
        let mut body = body;
        let mut buf: Vec<u8> = Vec::new();
        let mut seen = 0u64;
        while let Some(frame) = body.frame().await {
            let frame = frame
                .map_err(|e| ApiError::bad("body", format!("could not read the request: {e}")))?;
            if let Ok(data) = frame.into_data() {
                seen += data.len() as u64;
                if seen > limit as u64 {
                    buf = Vec::new();
                    if seen > drain {
                        break;
                    }
                } else {
                    buf.extend_from_slice(&data);
                }
            }
        }
        if seen > limit as u64 {
            Err(ApiError::too_large(limit))
        } else {
            Ok(Bytes::from(buf))
        }
    };
    match tokio::time::timeout(config.body_timeout, read).await {
        Ok(r) => r,
        Err(_) => Err(ApiError::new(
            StatusCode::REQUEST_TIMEOUT,
            "timeout",
            format!(
                "the request's body did not arrive within {} s (graspfn serve --body-timeout)",
                config.body_timeout.as_secs_f64()
            ),
        )),
    }
}

/// How many times the body limit an oversized body is read (and thrown away) before its
/// 413 is sent.
pub const DRAIN: usize = 4;

/// A part read and analysed.
pub struct Analysed {
    /// The part as read, with the reader's warnings.
    pub loaded: Loaded,
    /// Its analysis.
    pub analysis: Analysis,
}

/// Reads a part from a body and analyses it (on a worker thread): 400 for the reader's
/// errors, renamed into the file's own places for the analysis's.
pub fn load(bytes: &[u8], p: &Params, max_name: usize) -> Result<Analysed, ApiError> {
    let format = p.format.unwrap_or_else(|| sniff(bytes));
    let loaded = read::parse_bytes(bytes, format, &p.stem, &p.read).map_err(ApiError::part)?;
    let part = &loaded.part;
    for (what, text) in [("name", Some(&part.name)), ("units", part.units.as_ref())] {
        if let Some(t) = text.filter(|t| t.len() > max_name) {
            return Err(ApiError::bad(
                what,
                format!(
                    "the part's {what} is {} bytes long; this server takes up to {max_name} \
                     (it is written into every picture of a report)",
                    t.len()
                ),
            ));
        }
    }
    let analysis = match analyze(&loaded.part) {
        Ok(analysis) => analysis,
        Err(graspfn::Error::Part(e)) => return Err(ApiError::part(loaded.rename(e))),
        Err(graspfn::Error::Analysis(e)) => {
            return Err(ApiError::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "analysis-failed",
                e.to_string(),
            ))
        }
    };
    // The analysis checked against the part by the independent path, as the command
    // line does (its exit status 3): a disagreement is this server's failure, never an
    // answer.
    graspfn::verify::check(&loaded.part, &analysis).map_err(|d| ApiError::disagreement(&d))?;
    Ok(Analysed { loaded, analysis })
}

/// A request's place in the queue: one of [`Config::queue`](crate::Config::queue)
/// places and its body's share of [`Config::queue_bytes`](crate::Config::queue_bytes).
pub struct Place {
    _count: OwnedSemaphorePermit,
    _bytes: OwnedSemaphorePermit,
}

/// Takes a place in the queue of requests for a computation before the body is read: 503
/// at once when `queue` requests already wait or run, or when their bodies (by their
/// declared length, else the body limit) would pass `queue_bytes`, so that a crowd of
/// bodies never piles up in memory.
pub fn queue_place(state: &AppState, headers: &HeaderMap) -> Result<Place, ApiError> {
    let c = &state.config;
    let busy = |why: String| {
        ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "busy",
            format!("the server is busy: {why}: try again later"),
        )
    };
    let count = state.queue.clone().try_acquire_owned().map_err(|_| {
        busy(format!(
            "{} requests are already waiting or running (graspfn serve --queue raises it)",
            c.queue
        ))
    })?;
    let len = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok())
        .map_or(c.body_limit, |n| n.min(c.body_limit as u64) as usize);
    let kib = len.div_ceil(1024).clamp(1, crate::queue_kib(c)) as u32;
    let bytes = state
        .queue_bytes
        .clone()
        .try_acquire_many_owned(kib)
        .map_err(|_| {
            busy(format!(
                "the bodies of the requests waiting or running hold its {} MiB for them \
             (graspfn serve --queue-mib raises it)",
                c.queue_bytes >> 20
            ))
        })?;
    Ok(Place {
        _count: count,
        _bytes: bytes,
    })
}

/// Runs `f` on a blocking worker thread, holding its place in the queue: waits at most
/// the time limit for a free worker (503 past it), then at most the time limit for the
/// answer (504 past it). The computation runs under the same deadline
/// ([`graspfn::cancel`]), so past its limit it stops at its next checkpoint and frees
/// its worker at once.
pub async fn compute<T, F>(state: &AppState, place: Place, f: F) -> Result<T, ApiError>
where
    T: Send + 'static,
    F: FnOnce() -> Result<T, ApiError> + Send + 'static,
{
    let limit = state.config.time_limit;
    let secs = limit.as_secs_f64();
    let permit = match tokio::time::timeout(limit, state.workers.clone().acquire_owned()).await {
        Ok(Ok(p)) => p,
        Ok(Err(_)) => {
            return Err(ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "busy",
                "the server is shutting down",
            ))
        }
        Err(_) => {
            return Err(ApiError::new(
                StatusCode::SERVICE_UNAVAILABLE,
                "busy",
                format!(
                "every worker stayed busy for {secs} s, this server's time limit: try again later"
            ),
            ))
        }
    };
    let timeout = move || {
        ApiError::new(
            StatusCode::GATEWAY_TIMEOUT,
            "timeout",
            format!(
                "the computation took longer than this server's time limit of {secs} s \
                 (graspfn serve --time-limit raises it; the command line has no limit)"
            ),
        )
    };
    let deadline = std::time::Instant::now() + limit;
    let task = tokio::task::spawn_blocking(move || {
        let _permits = (permit, place);
        graspfn::cancel::with_deadline(deadline, f).unwrap_or_else(|_| Err(timeout()))
    });
    match tokio::time::timeout(limit, task).await {
        Ok(Ok(r)) => r,
        Ok(Err(e)) => {
            let msg = if e.is_panic() {
                let p = e.into_panic();
                p.downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| p.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown".into())
            } else {
                "cancelled".into()
            };
            Err(ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "internal",
                format!("internal error in graspfn ({msg}); please report it with the part file"),
            ))
        }
        Err(_) => Err(timeout()),
    }
}

/// An answer of `content_type`, unless it is larger than
/// [`Config::answer_limit`](crate::Config::answer_limit) (422 `answer-too-large`).
fn answer(body: String, content_type: &'static str, limit: usize) -> Result<Response, ApiError> {
    if body.len() > limit {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "answer-too-large",
            format!(
                "the answer would be {} bytes, more than this server's limit of {limit} \
                 (the command line has no limit)",
                body.len()
            ),
        ));
    }
    Ok((
        [(header::CONTENT_TYPE, HeaderValue::from_static(content_type))],
        body,
    )
        .into_response())
}

/// Pretty JSON and a newline, as the command line prints it, within the answer limit.
fn json_response<T: Serialize>(v: &T, limit: usize) -> Result<Response, ApiError> {
    match serde_json::to_string_pretty(v) {
        Ok(mut s) => {
            s.push('\n');
            answer(s, "application/json", limit)
        }
        Err(e) => Err(ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            format!("could not write JSON: {e}"),
        )),
    }
}

type Q = Result<Query<Vec<(String, String)>>, QueryRejection>;

/// The request's parameters, its place in the queue and its body.
async fn prepare(
    state: &AppState,
    q: Q,
    route: Route,
    headers: &HeaderMap,
    body: Body,
) -> Result<(Params, Place, Bytes), ApiError> {
    let p = parse_params(q, route)?;
    let place = queue_place(state, headers)?;
    let bytes = read_body(headers, body, &state.config).await?;
    Ok((p, place, bytes))
}

async fn analyze_route(
    State(state): State<AppState>,
    q: Q,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    let (p, place, bytes) = prepare(&state, q, Route::Analyze, &headers, body).await?;
    let max_name = state.config.max_name;
    let r = compute(&state, place, move || {
        load(&bytes, &p, max_name).map(|a| json::analysis_report(&a.analysis))
    })
    .await?;
    json_response(&r, state.config.answer_limit)
}

async fn plan_route(
    State(state): State<AppState>,
    q: Q,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    let (p, place, bytes) = prepare(&state, q, Route::Plan, &headers, body).await?;
    let max_name = state.config.max_name;
    let r = compute(&state, place, move || {
        let a = load(&bytes, &p, max_name)?;
        let kind = if p.push_grasp {
            PlanKind::PushGrasp
        } else {
            PlanKind::Squeeze
        };
        let checked = graspfn::verify::check(&a.loaded.part, &a.analysis)
            .map_err(|d| ApiError::disagreement(&d))?;
        match checked.plan_for_tolerances(
            kind,
            p.angle_error_deg.to_radians(),
            p.com_error,
            p.shape_tolerance,
        ) {
            Ok(plan) => Ok(json::plan_report(&plan)),
            Err(graspfn::verify::Refusal::NoPlan(e)) => Err(ApiError::no_plan(&e)),
            Err(graspfn::verify::Refusal::Disagreement(d)) => Err(ApiError::disagreement(&d)),
        }
    })
    .await?;
    json_response(&r, state.config.answer_limit)
}

/// One file of a report bundle.
#[derive(Serialize)]
struct BundleFile {
    name: String,
    content: String,
}

/// `/api/report?bundle=json`.
#[derive(Serialize)]
struct Bundle {
    files: Vec<BundleFile>,
    warnings: Vec<String>,
}

async fn report_route(
    State(state): State<AppState>,
    q: Q,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    let (p, place, bytes) = prepare(&state, q, Route::Report, &headers, body).await?;
    let bundle = p.bundle_json;
    let max_name = state.config.max_name;
    let r = compute(&state, place, move || {
        let a = load(&bytes, &p, max_name)?;
        let mut opts = ReportOptions::default();
        if let Some(s) = &p.starts {
            opts.starts_deg = s.clone();
        }
        let rep = report::build_report(&a.loaded.part, &a.analysis, &opts);
        Ok((rep, a.loaded.warnings))
    })
    .await?;
    let (rep, warnings) = r;
    if bundle {
        let files = rep
            .files
            .into_iter()
            .map(|(name, content)| BundleFile { name, content });
        return json_response(
            &Bundle {
                files: files.collect(),
                warnings,
            },
            state.config.answer_limit,
        );
    }
    let page = rep.file("index.html").unwrap_or_default().to_string();
    answer(page, "text/html; charset=utf-8", state.config.answer_limit)
}

async fn view_route(
    State(state): State<AppState>,
    q: Q,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    let (p, place, bytes) = prepare(&state, q, Route::View, &headers, body).await?;
    let max_name = state.config.max_name;
    let r = compute(&state, place, move || {
        let a = load(&bytes, &p, max_name)?;
        let class = (p.angle_error_deg, p.com_error, p.shape_tolerance);
        Ok(view::view(
            &a.loaded,
            &a.analysis,
            p.starts.as_deref(),
            class,
        ))
    })
    .await?;
    json_response(&r, state.config.answer_limit)
}

/// `GET /api/limits`.
#[derive(Serialize)]
struct Limits {
    body_limit_bytes: usize,
    time_limit_s: f64,
    workers: usize,
    queue: usize,
    max_name_bytes: usize,
    answer_limit_bytes: usize,
    version: &'static str,
}

async fn limits_route(State(state): State<AppState>) -> Result<Response, ApiError> {
    let c = &state.config;
    let limits = Limits {
        body_limit_bytes: c.body_limit,
        time_limit_s: c.time_limit.as_secs_f64(),
        workers: c.workers,
        queue: c.queue,
        max_name_bytes: c.max_name,
        answer_limit_bytes: c.answer_limit,
        version: env!("CARGO_PKG_VERSION"),
    };
    json_response(&limits, usize::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sniffing() {
        assert_eq!(sniff(b"{\"polygon\": []}"), Format::Json);
        assert_eq!(
            sniff(b"\xef\xbb\xbf  <?xml version='1.0'?><svg/>"),
            Format::Svg
        );
        assert_eq!(sniff(b"  0\nSECTION\n  2\nHEADER\n"), Format::Dxf);
        assert_eq!(sniff(b"0\r\nSECTION\r\n"), Format::Dxf);
        assert_eq!(sniff(b"999\ncomment\n  0\nSECTION\n"), Format::Dxf);
        assert_eq!(sniff(b"AutoCAD Binary DXF\r\n\x1a\x00"), Format::Dxf);
        assert_eq!(sniff(b"12"), Format::Json);
        assert_eq!(sniff(b""), Format::Json);
    }
}
