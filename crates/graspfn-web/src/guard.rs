//! Who may call this server: a middleware that refuses what a web page on another site
//! could send, and puts every answer under the page's security headers.
//!
//! A local server is reachable from every page the user visits: a form on another site
//! may post to it (`text/plain` and form bodies need no CORS preflight), and a DNS name
//! rebound to `127.0.0.1` makes the browser treat the server as that site. So:
//!
//! * the `Host` header must name this machine (`localhost`, `127.0.0.1`, `[::1]`, the
//!   address the server listens on) or a name given with `graspfn serve --allow-host`
//!   (`*` allows any: for serving to other hosts on purpose); a missing `Host` (not a
//!   browser) is let through;
//! * an `Origin` header, which browsers send with every cross-origin request and every
//!   `POST`, must be this server's own (`http://` and the request's `Host`), and a
//!   `Sec-Fetch-Site` other than `same-origin` or `none` is refused: 403;
//! * a `POST` must carry a part file's type (JSON, SVG, DXF or octet-stream), or none:
//!   415 for `text/plain`, form types and the rest;
//! * every answer gets `X-Content-Type-Options: nosniff`, the page's content security
//!   policy (so a report served by the API runs no script), and
//!   `Cross-Origin-Resource-Policy: same-origin`.

use crate::api::ApiError;
use crate::assets::CSP;
use crate::AppState;
use axum::extract::{Request, State};
use axum::http::{header, HeaderMap, HeaderName, HeaderValue, Method, StatusCode};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

/// The content types a part file may be posted with (before any `;` parameters).
pub const PART_TYPES: [&str; 8] = [
    "application/json",
    "image/svg+xml",
    "application/dxf",
    "image/vnd.dxf",
    "image/x-dxf",
    "application/x-dxf",
    "application/octet-stream",
    "text/json",
];

/// The host names of a request (`Host` or an origin's authority) without the port, in
/// lower case: `[::1]:8080` → `[::1]`, `Localhost:80` → `localhost`.
pub fn host_name(authority: &str) -> String {
    let a = authority.trim().to_ascii_lowercase();
    if let Some(end) = a.strip_prefix('[').and_then(|r| r.find(']')) {
        return a[..end + 2].to_string();
    }
    match a.rsplit_once(':') {
        Some((h, port)) if port.bytes().all(|b| b.is_ascii_digit()) => h.to_string(),
        _ => a,
    }
}

/// Whether `host` (a `Host` header's name, from [`host_name`]) names this server.
pub fn host_allowed(host: &str, allowed: &[String]) -> bool {
    matches!(host, "localhost" | "127.0.0.1" | "[::1]")
        || allowed.iter().any(|a| a == "*" || host_name(a) == host)
}

fn forbidden(msg: String) -> Response {
    ApiError::new(StatusCode::FORBIDDEN, "forbidden", msg).into_response()
}

/// Why the request may not be served, if it may not.
fn refusal(method: &Method, h: &HeaderMap, allowed: &[String]) -> Option<Response> {
    let text = |name: header::HeaderName| h.get(name).map(|v| v.to_str().unwrap_or("\u{fffd}"));
    let host = text(header::HOST);
    if let Some(host) = host {
        if !host_allowed(&host_name(host), allowed) {
            return Some(forbidden(format!(
                "this server answers requests for this machine only, not for host '{host}' \
                 (graspfn serve --allow-host NAME serves another name on purpose)"
            )));
        }
    }
    if let Some(origin) = text(header::ORIGIN) {
        let own = host.is_some_and(|host| {
            origin
                .strip_prefix("http://")
                .is_some_and(|o| o.eq_ignore_ascii_case(host))
        });
        if !own {
            return Some(forbidden(format!(
                "requests from other web pages are refused (Origin '{origin}'); only this \
                 server's own page may call its API"
            )));
        }
    }
    if let Some(site) = text(HeaderName::from_static("sec-fetch-site")) {
        if !matches!(site, "same-origin" | "none") {
            return Some(forbidden(format!(
                "requests from other web pages are refused (Sec-Fetch-Site '{site}')"
            )));
        }
    }
    if method == Method::POST {
        if let Some(ct) = text(header::CONTENT_TYPE) {
            let mime = ct
                .split(';')
                .next()
                .unwrap_or("")
                .trim()
                .to_ascii_lowercase();
            if !PART_TYPES.contains(&mime.as_str()) {
                return Some(
                    ApiError::new(
                        StatusCode::UNSUPPORTED_MEDIA_TYPE,
                        "unsupported-media-type",
                        format!(
                            "a part file is posted as application/json, image/svg+xml, \
                             application/dxf or application/octet-stream, not '{ct}'"
                        ),
                    )
                    .into_response(),
                );
            }
        }
    }
    None
}

/// The middleware: refuses what the module says, and adds the security headers to every
/// answer.
pub async fn guard(State(state): State<AppState>, req: Request, next: Next) -> Response {
    let mut r = match refusal(req.method(), req.headers(), &state.config.allowed_hosts) {
        Some(r) => r,
        None => next.run(req).await,
    };
    let h = r.headers_mut();
    h.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    h.entry(header::CONTENT_SECURITY_POLICY)
        .or_insert(HeaderValue::from_static(CSP));
    h.insert(
        HeaderName::from_static("cross-origin-resource-policy"),
        HeaderValue::from_static("same-origin"),
    );
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn host_names() {
        assert_eq!(host_name("127.0.0.1:8080"), "127.0.0.1");
        assert_eq!(host_name("[::1]:8080"), "[::1]");
        assert_eq!(host_name("[::1]"), "[::1]");
        assert_eq!(host_name("LocalHost"), "localhost");
        assert_eq!(host_name("evil.example:80"), "evil.example");
        assert!(host_allowed("localhost", &[]));
        assert!(!host_allowed("evil.example", &[]));
        assert!(!host_allowed("localhost.evil.example", &[]));
        assert!(host_allowed("192.168.1.5", &["192.168.1.5:8080".into()]));
        assert!(host_allowed("anything", &["*".into()]));
    }
}
