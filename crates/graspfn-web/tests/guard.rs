//! The server refuses what another web page could send (issue 16): hosts that are not
//! this machine, foreign origins, form and text bodies; every answer carries the page's
//! security headers; text from a part is escaped in every file of its report.

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use graspfn_web::{router, Config};
use serde_json::Value;
use tower::ServiceExt;

const TRIANGLE: &str = r#"{"name": "t", "polygon": [[0, 0], [4, 0], [1, 3]]}"#;

struct Answer {
    status: StatusCode,
    headers: axum::http::HeaderMap,
    body: String,
}

async fn call(
    config: Config,
    method: &str,
    uri: &str,
    headers: &[(&str, &str)],
    body: &str,
) -> Answer {
    let mut req = Request::builder().method(method).uri(uri);
    for (k, v) in headers {
        req = req.header(*k, *v);
    }
    let res = router(config)
        .oneshot(req.body(Body::from(body.to_string())).unwrap())
        .await
        .unwrap();
    let status = res.status();
    let headers = res.headers().clone();
    let bytes = axum::body::to_bytes(res.into_body(), usize::MAX)
        .await
        .unwrap();
    Answer {
        status,
        headers,
        body: String::from_utf8(bytes.to_vec()).unwrap(),
    }
}

async fn post(uri: &str, headers: &[(&str, &str)], body: &str) -> Answer {
    call(Config::default(), "POST", uri, headers, body).await
}

fn kind(a: &Answer) -> String {
    let v: Value = serde_json::from_str(&a.body).unwrap_or_else(|e| panic!("{e}: {}", a.body));
    v["kind"].as_str().unwrap_or("").to_string()
}

#[tokio::test]
async fn hosts_other_than_this_machine_are_refused() {
    for host in [
        "evil.example",
        "evil.example:8080",
        "localhost.evil.example",
        "127.0.0.2:8080",
    ] {
        let a = post("/api/analyze", &[("host", host)], TRIANGLE).await;
        assert_eq!(a.status, StatusCode::FORBIDDEN, "{host}: {}", a.body);
        assert_eq!(kind(&a), "forbidden");
        assert!(a.body.contains("--allow-host"), "{}", a.body);
        // The page too: a rebound name reads nothing.
        let a = call(Config::default(), "GET", "/", &[("host", host)], "").await;
        assert_eq!(a.status, StatusCode::FORBIDDEN, "{host}");
    }
    for host in ["127.0.0.1:8080", "localhost:9", "LOCALHOST", "[::1]:8080"] {
        let a = post("/api/analyze", &[("host", host)], TRIANGLE).await;
        assert_eq!(a.status, StatusCode::OK, "{host}: {}", a.body);
    }
    // Served to a LAN name on purpose.
    let config = Config {
        allowed_hosts: vec!["cell-7.plant".into()],
        ..Config::default()
    };
    let a = call(
        config,
        "POST",
        "/api/analyze",
        &[("host", "cell-7.plant:8080")],
        TRIANGLE,
    )
    .await;
    assert_eq!(a.status, StatusCode::OK, "{}", a.body);
}

#[tokio::test]
async fn foreign_origins_are_refused() {
    let host = ("host", "127.0.0.1:8080");
    for origin in [
        "http://evil.example",
        "http://127.0.0.1:3000",
        "https://127.0.0.1:8080",
        "null",
    ] {
        let a = post("/api/view", &[host, ("origin", origin)], TRIANGLE).await;
        assert_eq!(a.status, StatusCode::FORBIDDEN, "{origin}: {}", a.body);
        assert_eq!(kind(&a), "forbidden");
    }
    let a = post("/api/view", &[("sec-fetch-site", "same-site")], TRIANGLE).await;
    assert_eq!(a.status, StatusCode::FORBIDDEN);
    // The page's own requests.
    let own = [
        host,
        ("origin", "http://127.0.0.1:8080"),
        ("sec-fetch-site", "same-origin"),
    ];
    let a = call(Config::default(), "POST", "/api/view", &own, TRIANGLE).await;
    assert_eq!(a.status, StatusCode::OK, "{}", a.body);
}

#[tokio::test]
async fn only_part_file_types_are_taken() {
    for ct in [
        "text/plain",
        "text/plain;charset=UTF-8",
        "application/x-www-form-urlencoded",
        "multipart/form-data; boundary=x",
        "text/html",
    ] {
        let a = post("/api/plan", &[("content-type", ct)], TRIANGLE).await;
        assert_eq!(a.status, StatusCode::UNSUPPORTED_MEDIA_TYPE, "{ct}");
        assert_eq!(kind(&a), "unsupported-media-type");
    }
    for ct in [
        "application/json",
        "application/json; charset=utf-8",
        "application/octet-stream",
        "Application/JSON",
    ] {
        let a = post("/api/plan", &[("content-type", ct)], TRIANGLE).await;
        assert_eq!(a.status, StatusCode::OK, "{ct}: {}", a.body);
    }
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg"><rect width="4" height="2"/></svg>"#;
    let a = post("/api/analyze", &[("content-type", "image/svg+xml")], svg).await;
    assert_eq!(a.status, StatusCode::OK, "{}", a.body);
}

#[tokio::test]
async fn every_answer_has_the_security_headers() {
    for (method, uri, body) in [
        ("POST", "/api/report", TRIANGLE),
        ("POST", "/api/analyze", "{"),
        ("GET", "/nothing", ""),
        ("GET", "/", ""),
        ("GET", "/api/limits", ""),
    ] {
        let a = call(Config::default(), method, uri, &[], body).await;
        let h = |n: header::HeaderName| a.headers.get(n).map(|v| v.to_str().unwrap().to_string());
        assert_eq!(
            h(header::X_CONTENT_TYPE_OPTIONS).as_deref(),
            Some("nosniff"),
            "{uri}"
        );
        let csp = h(header::CONTENT_SECURITY_POLICY).unwrap_or_default();
        assert!(
            csp.contains("default-src 'none'") && csp.contains("script-src 'self'"),
            "{uri}: {csp}"
        );
    }
}

#[tokio::test]
async fn text_from_the_part_is_escaped_in_every_file_of_its_report() {
    let evil = r#"{"name": "<img src=x onerror=alert(1)>&\"'", "units": "<script>alert(2)</script>",
        "polygon": [[0, 0], [4, 0], [1, 3]]}"#;
    let a = post("/api/report?bundle=json", &[], evil).await;
    assert_eq!(a.status, StatusCode::OK, "{}", a.body);
    let v: Value = serde_json::from_str(&a.body).unwrap();
    let files = v["files"].as_array().unwrap();
    assert!(files.len() > 5);
    for f in files {
        let name = f["name"].as_str().unwrap();
        let content = f["content"].as_str().unwrap();
        if name.ends_with(".html") || name.ends_with(".svg") {
            for raw in ["<script", "<img", "onerror=alert(1)>"] {
                assert!(!content.contains(raw), "{name} holds '{raw}' unescaped");
            }
        }
    }
    let index = files.iter().find(|f| f["name"] == "index.html").unwrap()["content"]
        .as_str()
        .unwrap();
    assert!(
        index.contains("&lt;script&gt;alert(2)&lt;/script&gt;"),
        "the units are shown, escaped"
    );
    let a = post("/api/report", &[], evil).await;
    assert!(!a.body.contains("<script") && !a.body.contains("<img"));
}
