//! The page, its script and its styles, compiled into the binary. A content security
//! policy keeps the page to its own origin: nothing is fetched from other hosts.

use crate::AppState;
use axum::extract::Path;
use axum::http::{header, HeaderValue};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::Router;

/// The page.
pub const INDEX_HTML: &str = include_str!("../assets/index.html");
/// Its script.
pub const APP_JS: &str = include_str!("../assets/app.js");
/// Its styles.
pub const STYLE_CSS: &str = include_str!("../assets/style.css");
/// Its icon.
pub const FAVICON_SVG: &str = include_str!("../assets/favicon.svg");

/// The policy: scripts, styles, fetches and images from this server only (inline style
/// attributes allowed, for the report's SVG pictures; `blob:` for the downloads).
pub const CSP: &str = "default-src 'none'; script-src 'self'; style-src 'self' 'unsafe-inline'; \
                       img-src 'self' data: blob:; connect-src 'self'; base-uri 'none'; \
                       form-action 'none'; frame-ancestors 'none'";

/// The bundled example parts (the repository's `examples/`), by file name.
pub const EXAMPLES: [(&str, &str); 11] = [
    ("flint.json", include_str!("../../../examples/flint.json")),
    ("lshape.json", include_str!("../../../examples/lshape.json")),
    (
        "triangle.json",
        include_str!("../../../examples/triangle.json"),
    ),
    (
        "rectangle.json",
        include_str!("../../../examples/rectangle.json"),
    ),
    ("square.json", include_str!("../../../examples/square.json")),
    (
        "hexagon.json",
        include_str!("../../../examples/hexagon.json"),
    ),
    ("star.json", include_str!("../../../examples/star.json")),
    (
        "random12.json",
        include_str!("../../../examples/random12.json"),
    ),
    ("pie.json", include_str!("../../../examples/pie.json")),
    ("disc.json", include_str!("../../../examples/disc.json")),
    (
        "reuleaux.json",
        include_str!("../../../examples/reuleaux.json"),
    ),
];

fn asset(body: &'static str, mime: &'static str) -> Response {
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(mime)),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
            (
                header::X_CONTENT_TYPE_OPTIONS,
                HeaderValue::from_static("nosniff"),
            ),
            (
                header::CONTENT_SECURITY_POLICY,
                HeaderValue::from_static(CSP),
            ),
        ],
        body,
    )
        .into_response()
}

async fn examples_list() -> Response {
    let names: Vec<&str> = EXAMPLES.iter().map(|(n, _)| *n).collect();
    (
        [(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/json"),
        )],
        serde_json::to_string(&names).unwrap_or_default(),
    )
        .into_response()
}

async fn example(Path(name): Path<String>) -> Response {
    match EXAMPLES.iter().find(|(n, _)| *n == name) {
        Some((_, body)) => asset(body, "application/json"),
        None => crate::api::not_found().await.into_response(),
    }
}

/// `GET /`, `/app.js`, `/style.css`, `/favicon.svg`, `/examples/` (a list of names) and
/// `/examples/NAME`.
pub fn routes() -> Router<AppState> {
    Router::new()
        .route("/examples/", get(examples_list))
        .route("/examples/{name}", get(example))
        .route(
            "/",
            get(|| async { asset(INDEX_HTML, "text/html; charset=utf-8") }),
        )
        .route(
            "/index.html",
            get(|| async { asset(INDEX_HTML, "text/html; charset=utf-8") }),
        )
        .route(
            "/app.js",
            get(|| async { asset(APP_JS, "text/javascript; charset=utf-8") }),
        )
        .route(
            "/style.css",
            get(|| async { asset(STYLE_CSS, "text/css; charset=utf-8") }),
        )
        .route(
            "/favicon.svg",
            get(|| async { asset(FAVICON_SVG, "image/svg+xml") }),
        )
}
