//! The API against the library: every endpoint on every example part and on drawings,
//! bad inputs (400 with the reader's message), limits (413, 504, 503), routing errors
//! (404, 405), the page's assets, the animation's exactness, and fifty requests at once
//! on a real server.

mod common;

use axum::body::Body;
use axum::http::{header, Request, StatusCode};
use common::http;
use graspfn::read::{parse_bytes, Format, ReadOptions};
use graspfn::report::{build_report, json, ReportOptions};
use graspfn::{analyze, PlanKind};
use graspfn_web::{router, Config};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::time::Duration;
use tower::ServiceExt;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn examples() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    v.sort();
    assert!(v.len() >= 10, "the examples are there");
    v
}

fn data(name: &str) -> PathBuf {
    root().join("crates/graspfn/tests/data").join(name)
}

struct Answer {
    status: StatusCode,
    content_type: String,
    body: Vec<u8>,
}

impl Answer {
    fn text(&self) -> String {
        String::from_utf8(self.body.clone()).expect("UTF-8")
    }
    fn json(&self) -> Value {
        serde_json::from_slice(&self.body)
            .unwrap_or_else(|e| panic!("not JSON ({e}): {}", self.text()))
    }
}

async fn call_with(config: Config, method: &str, uri: &str, body: Body) -> Answer {
    let req = Request::builder()
        .method(method)
        .uri(uri)
        .body(body)
        .unwrap();
    let res = router(config).oneshot(req).await.unwrap();
    let status = res.status();
    let content_type = res
        .headers()
        .get(header::CONTENT_TYPE)
        .map(|v| v.to_str().unwrap().to_string())
        .unwrap_or_default();
    let body = axum::body::to_bytes(res.into_body(), usize::MAX)
        .await
        .unwrap()
        .to_vec();
    Answer {
        status,
        content_type,
        body,
    }
}

async fn post(uri: &str, body: impl Into<Vec<u8>>) -> Answer {
    call_with(Config::default(), "POST", uri, Body::from(body.into())).await
}

/// What `graspfn analyze --json` prints.
fn pretty<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string_pretty(v).unwrap() + "\n"
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_str().unwrap().to_string()
}

/// The library's own answers for a file: analysis JSON, both plans (or why not), and
/// the report page.
struct Expected {
    analysis: String,
    plans: [Result<String, String>; 2],
    index_html: String,
}

fn expected(bytes: &[u8], format: Format, name: &str) -> Expected {
    let loaded = parse_bytes(bytes, format, name, &ReadOptions::default()).unwrap();
    let a = analyze(&loaded.part).unwrap();
    let checked = graspfn::verify::check(&loaded.part, &a).expect("the independent check agrees");
    let plan = |k| {
        checked
            .plan(k)
            .map(|p| pretty(&json::plan_report(&p)))
            .map_err(|e| graspfn::NoPlan::from(e).reason)
    };
    let rep = build_report(&loaded.part, &a, &ReportOptions::default());
    Expected {
        analysis: pretty(&json::analysis_report(&a)),
        plans: [plan(PlanKind::Squeeze), plan(PlanKind::PushGrasp)],
        index_html: rep.file("index.html").unwrap().to_string(),
    }
}

async fn check_every_endpoint(bytes: &[u8], format: Format, name: &str, query: &str) {
    let want = expected(bytes, format, name);
    let sep = if query.is_empty() { "?" } else { "&" };
    let q = |extra: &str| {
        if extra.is_empty() {
            query.to_string()
        } else if query.is_empty() {
            format!("?{extra}")
        } else {
            format!("{query}{sep}{extra}")
        }
    };

    let r = post(&format!("/api/analyze{}", q("")), bytes).await;
    assert_eq!(r.status, StatusCode::OK, "{name}: {}", r.text());
    assert_eq!(r.content_type, "application/json");
    assert_eq!(
        r.text(),
        want.analysis,
        "{name}: analyze as the command line"
    );

    for (k, extra) in [(0, ""), (1, "push_grasp=true")] {
        let r = post(&format!("/api/plan{}", q(extra)), bytes).await;
        match &want.plans[k] {
            Ok(p) => {
                assert_eq!(r.status, StatusCode::OK, "{name} {extra}: {}", r.text());
                assert_eq!(&r.text(), p, "{name} {extra}: plan as the command line");
            }
            Err(reason) => {
                assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY, "{name}");
                let j = r.json();
                assert_eq!(j["kind"], "no-plan");
                assert_eq!(j["reason"], reason.as_str());
                assert_eq!(j["error"], format!("no plan: {reason}"));
            }
        }
    }
    // kind=push-grasp says the same as push_grasp=true.
    let r = post(&format!("/api/plan{}", q("kind=push-grasp")), bytes).await;
    match &want.plans[1] {
        Ok(p) => assert_eq!(&r.text(), p),
        Err(_) => assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY),
    }

    let r = post(&format!("/api/report{}", q("")), bytes).await;
    assert_eq!(r.status, StatusCode::OK, "{name}: {}", r.text());
    assert_eq!(r.content_type, "text/html; charset=utf-8");
    assert_eq!(r.text(), want.index_html, "{name}: the report's page");

    let r = post(&format!("/api/report{}", q("bundle=json")), bytes).await;
    assert_eq!(r.status, StatusCode::OK);
    let j = r.json();
    let names: Vec<&str> = j["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, graspfn::report::FILES.to_vec());
    let index = graspfn::report::FILES
        .iter()
        .position(|f| *f == "index.html")
        .unwrap();
    assert_eq!(j["files"][index]["content"], want.index_html.as_str());

    let r = post(&format!("/api/view{}", q("")), bytes).await;
    assert_eq!(r.status, StatusCode::OK, "{name}: {}", r.text());
    let v = r.json();
    let a: Value = serde_json::from_str(&want.analysis).unwrap();
    assert_eq!(v["analysis"], a, "{name}: the view's analysis is analyze's");
    assert_eq!(v["pictures"].as_array().unwrap().len(), 8);
    for (k, key) in [(0, "squeeze"), (1, "push_grasp")] {
        match &want.plans[k] {
            Ok(p) => {
                let p: Value = serde_json::from_str(p).unwrap();
                assert_eq!(v["plans"][key]["plan"], p);
                assert!(v["animation"][key].is_object());
            }
            Err(reason) => {
                assert_eq!(v["plans"][key]["no_plan"], reason.as_str());
                assert!(v["animation"][key].is_null());
            }
        }
    }
    assert!(v["geometry"]["loops"][0].as_array().unwrap().len() >= 3);
    assert!(v["geometry"]["hull"].as_array().unwrap().len() >= 3);
}

#[tokio::test]
async fn every_endpoint_on_every_example() {
    for p in examples() {
        let bytes = std::fs::read(&p).unwrap();
        let name = stem(&p);
        // Sniffed (no parameter), and named.
        check_every_endpoint(&bytes, Format::Json, "part", "").await;
        check_every_endpoint(&bytes, Format::Json, &name, &format!("?name={name}.json")).await;
    }
}

#[tokio::test]
async fn drawings_sniffed_named_or_given() {
    for (file, format, fname) in [
        ("flint.svg", Format::Svg, "svg"),
        ("shapes.svg", Format::Svg, "svg"),
        ("d_shape.dxf", Format::Dxf, "dxf"),
        ("stadium.dxf", Format::Dxf, "dxf"),
        ("flint_spline.dxf", Format::Dxf, "dxf"),
    ] {
        let p = data(file);
        let bytes = std::fs::read(&p).unwrap();
        let name = stem(&p);
        check_every_endpoint(&bytes, format, "part", "").await;
        check_every_endpoint(&bytes, format, &name, &format!("?name={file}")).await;
        check_every_endpoint(&bytes, format, "part", &format!("?format={fname}")).await;
    }
}

#[tokio::test]
async fn drawing_options_reach_the_reader() {
    let svg = std::fs::read(data("shapes.svg")).unwrap();
    let text = String::from_utf8_lossy(&svg).to_string();
    // Any id of the drawing's outlines, chosen with ?element=, reads like --element.
    let id = text
        .split("id=\"")
        .skip(1)
        .map(|s| s.split('"').next().unwrap().to_string())
        .find(|id| {
            let o = ReadOptions {
                element: Some(id.clone()),
                ..ReadOptions::default()
            };
            parse_bytes(&svg, Format::Svg, "shapes", &o).is_ok_and(|l| analyze(&l.part).is_ok())
        })
        .expect("an element of shapes.svg makes a part");
    let o = ReadOptions {
        element: Some(id.clone()),
        units: Some("mm".into()),
        ..ReadOptions::default()
    };
    let l = parse_bytes(&svg, Format::Svg, "shapes", &o).unwrap();
    let want = pretty(&json::analysis_report(&analyze(&l.part).unwrap()));
    let r = post(
        &format!("/api/analyze?name=shapes.svg&element={id}&units=mm"),
        svg.clone(),
    )
    .await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    assert_eq!(r.text(), want);
    // --layer does not apply to SVG: the reader says so, with 400.
    let r = post("/api/analyze?name=shapes.svg&layer=CUT", svg).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    assert_eq!(r.json()["place"], "--layer");
}

#[tokio::test]
async fn bad_inputs_give_400_with_the_readers_message() {
    let mut n = 0;
    for e in std::fs::read_dir(data("bad")).unwrap() {
        let p = e.unwrap().path();
        let file = p.file_name().unwrap().to_str().unwrap().to_string();
        let bytes = std::fs::read(&p).unwrap();
        let format = Format::of_path(&file);
        let want = match parse_bytes(&bytes, format, &stem(&p), &ReadOptions::default()) {
            Err(e) => e,
            Ok(l) => match analyze(&l.part) {
                Err(graspfn::Error::Part(e)) => l.rename(e),
                other => panic!("{file} is bad input: {other:?}"),
            },
        };
        for route in ["analyze", "plan", "report", "view"] {
            let r = post(&format!("/api/{route}?name={file}"), bytes.clone()).await;
            assert_eq!(r.status, StatusCode::BAD_REQUEST, "{file} {route}");
            assert_eq!(r.content_type, "application/json");
            let j = r.json();
            assert_eq!(j["kind"], "bad-input");
            assert_eq!(j["error"], want.to_string(), "{file}: the reader's message");
            if want.place.is_empty() {
                assert!(j["place"].is_null());
            } else {
                assert_eq!(j["place"], want.place.as_str());
            }
        }
        n += 1;
    }
    assert!(n >= 8);

    // Bad requests: empty body, unknown or misspelt parameters, bad values.
    let flint = std::fs::read(root().join("examples/flint.json")).unwrap();
    let r = post("/api/analyze", Vec::new()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    assert_eq!(r.json()["error"], "the file is empty");
    let r = post("/api/analyze", b"{\"polygon\": [[0, 0], [1, 0]".to_vec()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    for (uri, place) in [
        ("/api/analyze?formt=json", "formt"),
        ("/api/analyze?format=png", "format"),
        ("/api/analyze?push_grasp=true", "push_grasp"),
        ("/api/plan?push_grasp=maybe", "push_grasp"),
        ("/api/plan?kind=shake", "kind"),
        ("/api/report?starts=0,x", "starts"),
        ("/api/report?bundle=zip", "bundle"),
        ("/api/view?starts=", "starts"),
        ("/api/analyze?name=a&name=b", "name"),
    ] {
        let r = post(uri, flint.clone()).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{uri}");
        let j = r.json();
        assert_eq!(j["place"], place, "{uri}");
        assert_eq!(j["kind"], "bad-input");
    }
    // JSON given as SVG: the SVG reader's error.
    let r = post("/api/analyze?format=svg", flint).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
}

fn small_limit() -> Config {
    Config {
        body_limit: 1000,
        ..Config::default()
    }
}

#[tokio::test]
async fn oversized_bodies_give_413() {
    let flint = std::fs::read(root().join("examples/flint.json")).unwrap();
    assert!(flint.len() < 1000);
    let r = call_with(
        small_limit(),
        "POST",
        "/api/plan",
        Body::from(flint.clone()),
    )
    .await;
    assert_eq!(r.status, StatusCode::OK);
    // Padded past the limit with white space: declared length, then a stream without.
    let mut big = flint.clone();
    big.resize(1001, b' ');
    for route in ["analyze", "plan", "report", "view"] {
        let req = Request::builder()
            .method("POST")
            .uri(format!("/api/{route}"))
            .header(header::CONTENT_LENGTH, big.len())
            .body(Body::from(big.clone()))
            .unwrap();
        let res = router(small_limit()).oneshot(req).await.unwrap();
        assert_eq!(res.status(), StatusCode::PAYLOAD_TOO_LARGE, "{route}");
        let body = axum::body::to_bytes(res.into_body(), usize::MAX)
            .await
            .unwrap();
        let j: Value = serde_json::from_slice(&body).unwrap();
        assert_eq!(j["kind"], "too-large");
        assert!(j["error"].as_str().unwrap().contains("1000 bytes"));
    }
    let chunks: Vec<Result<Vec<u8>, std::io::Error>> =
        big.chunks(100).map(|c| Ok(c.to_vec())).collect();
    let stream = Body::from_stream(futures_stream(chunks));
    let r = call_with(small_limit(), "POST", "/api/analyze", stream).await;
    assert_eq!(r.status, StatusCode::PAYLOAD_TOO_LARGE);
    assert_eq!(r.json()["kind"], "too-large");
    // The default limit, 16 MiB.
    let mut huge = flint;
    huge.resize(16 * 1024 * 1024 + 1, b' ');
    let r = post("/api/analyze", huge).await;
    assert_eq!(r.status, StatusCode::PAYLOAD_TOO_LARGE);
}

/// A stream of chunks, without a declared length.
fn futures_stream(
    chunks: Vec<Result<Vec<u8>, std::io::Error>>,
) -> futures_util::stream::Iter<std::vec::IntoIter<Result<Vec<u8>, std::io::Error>>> {
    futures_util::stream::iter(chunks)
}

/// A regular polygon of `n` vertices, as a JSON part file.
fn regular(n: usize) -> Vec<u8> {
    let mut s = String::with_capacity(n * 44);
    s.push_str("{\"name\": \"big\", \"polygon\": [");
    for k in 0..n {
        let t = std::f64::consts::TAU * k as f64 / n as f64;
        if k > 0 {
            s.push(',');
        }
        s.push_str(&format!("[{},{}]", 100.0 * t.cos(), 100.0 * t.sin()));
    }
    s.push_str("]}");
    s.into_bytes()
}

#[tokio::test]
async fn too_slow_gives_504_and_frees_its_worker() {
    let big = regular(100_000);
    let config = Config {
        time_limit: Duration::from_millis(30),
        workers: 1,
        ..Config::default()
    };
    let app = router(config);
    let req = |b: Vec<u8>| {
        Request::builder()
            .method("POST")
            .uri("/api/plan")
            .body(Body::from(b))
            .unwrap()
    };
    let res = app.clone().oneshot(req(big)).await.unwrap();
    assert_eq!(res.status(), StatusCode::GATEWAY_TIMEOUT);
    let body = axum::body::to_bytes(res.into_body(), usize::MAX)
        .await
        .unwrap();
    let j: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(j["kind"], "timeout");
    assert!(
        j["error"]
            .as_str()
            .unwrap()
            .contains("time limit of 0.03 s"),
        "{j}"
    );
    // The slow computation stopped at its limit (graspfn::cancel): the one worker is
    // free for the next request at once (it used to hold it until the end, and the next
    // request waited out the limit for its 503).
    let flint = std::fs::read(root().join("examples/flint.json")).unwrap();
    let mut ok = false;
    let t0 = std::time::Instant::now();
    for _ in 0..20 {
        let res = app.clone().oneshot(req(flint.clone())).await.unwrap();
        if res.status() == StatusCode::OK {
            ok = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    assert!(ok, "the worker came back within {:?}", t0.elapsed());
}

#[tokio::test]
async fn routing_errors_are_json() {
    let r = call_with(Config::default(), "GET", "/api/analyze", Body::empty()).await;
    assert_eq!(r.status, StatusCode::METHOD_NOT_ALLOWED);
    assert_eq!(r.json()["kind"], "method-not-allowed");
    let r = call_with(Config::default(), "POST", "/", Body::empty()).await;
    assert_eq!(r.status, StatusCode::METHOD_NOT_ALLOWED);
    for uri in ["/api/nothing", "/nothing", "/examples/nothing.json"] {
        let r = call_with(Config::default(), "GET", uri, Body::empty()).await;
        assert_eq!(r.status, StatusCode::NOT_FOUND, "{uri}");
        assert_eq!(r.json()["kind"], "not-found");
    }
}

#[tokio::test]
async fn the_page_and_its_assets_come_from_this_server() {
    let r = call_with(Config::default(), "GET", "/", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.content_type, "text/html; charset=utf-8");
    let page = r.text();
    for id in [
        "id=\"board\"",
        "id=\"file\"",
        "id=\"error\"",
        "id=\"anim-squeeze\"",
        "id=\"anim-push-grasp\"",
        "id=\"dl-json\"",
        "id=\"dl-report\"",
        "/app.js",
        "/style.css",
    ] {
        assert!(page.contains(id), "{id}");
    }
    for (uri, mime) in [
        ("/app.js", "text/javascript; charset=utf-8"),
        ("/style.css", "text/css; charset=utf-8"),
        ("/favicon.svg", "image/svg+xml"),
        ("/examples/", "application/json"),
        ("/examples/flint.json", "application/json"),
        ("/api/limits", "application/json"),
    ] {
        let r = call_with(Config::default(), "GET", uri, Body::empty()).await;
        assert_eq!(r.status, StatusCode::OK, "{uri}");
        assert_eq!(r.content_type, mime, "{uri}");
    }
    // Nothing from other hosts: no address but the SVG namespace's in any asset.
    for (name, text) in [
        ("index.html", graspfn_web::assets::INDEX_HTML),
        ("app.js", graspfn_web::assets::APP_JS),
        ("style.css", graspfn_web::assets::STYLE_CSS),
        ("favicon.svg", graspfn_web::assets::FAVICON_SVG),
    ] {
        let stripped = text.replace("http://www.w3.org/2000/svg", "");
        for bad in ["http://", "https://", "//cdn", "@import"] {
            assert!(!stripped.contains(bad), "{name} names another host: {bad}");
        }
    }
    let req = Request::builder().uri("/").body(Body::empty()).unwrap();
    let res = router(Config::default()).oneshot(req).await.unwrap();
    let csp = res.headers()[header::CONTENT_SECURITY_POLICY]
        .to_str()
        .unwrap();
    assert!(csp.starts_with("default-src 'none'; script-src 'self'"));
}

/// Degrees equal within rounding.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

#[tokio::test]
async fn the_animation_follows_the_exact_transfer_functions() {
    for p in examples() {
        let bytes = std::fs::read(&p).unwrap();
        let part = parse_bytes(&bytes, Format::Json, "x", &ReadOptions::default())
            .unwrap()
            .part;
        let a = analyze(&part).unwrap();
        let r = post("/api/view?starts=0,40,90,130,180,230,270,320,17.5", bytes).await;
        assert_eq!(r.status, StatusCode::OK);
        let v = r.json();
        for (key, kind) in [
            ("squeeze", PlanKind::Squeeze),
            ("push_grasp", PlanKind::PushGrasp),
        ] {
            let Ok(plan) = a.plan(kind) else {
                assert!(v["animation"][key].is_null());
                continue;
            };
            let f = a.transfer(kind);
            let anim = &v["animation"][key];
            let starts = anim["starts_deg"].as_array().unwrap();
            assert_eq!(starts.len(), 9);
            let t = anim["symmetry_deg"].as_f64().unwrap();
            let mut finals = Vec::new();
            for (j, s) in starts.iter().enumerate() {
                let s = s.as_f64().unwrap();
                let want = graspfn::report::trace::trace(f, &plan.actions, s.to_radians());
                let steps = anim["traces"][j].as_array().unwrap();
                assert_eq!(steps.len(), plan.actions.len());
                for (st, w) in steps.iter().zip(&want) {
                    let g = |k: &str| st[k].as_f64().unwrap();
                    assert!(close(g("alpha_deg"), w.action.to_degrees()));
                    assert!(close(g("phi_before_deg"), w.phi_before.to_degrees()));
                    assert!(close(g("theta_deg"), w.theta_before.to_degrees()));
                    assert!(close(g("theta_after_deg"), w.theta_after.to_degrees()));
                    assert!(close(g("phi_after_deg"), w.phi_after.to_degrees()));
                    assert!(close(g("theta_deg"), g("alpha_deg") - g("phi_before_deg")));
                    assert!(close(
                        g("phi_after_deg"),
                        g("alpha_deg") - g("theta_after_deg")
                    ));
                    // The phases run from θ (to p) to θ', at most 1° apart, each down
                    // its potential: the pushing jaw's r, then the diameter.
                    let sq = st["squeeze"].as_array().unwrap();
                    let first = |ph: &Vec<Value>| ph[0][0].as_f64().unwrap();
                    let last = |ph: &Vec<Value>| ph[ph.len() - 1][0].as_f64().unwrap();
                    let tol = 1e-9 * a.hull.perimeter();
                    let check_phase = |ph: &Vec<Value>, from: f64, to: f64, push: bool| {
                        assert!(close(first(ph), from) && close(last(ph), to));
                        let mut prev: Option<f64> = None;
                        for w2 in ph.windows(2) {
                            let (x0, x1) = (w2[0][0].as_f64().unwrap(), w2[1][0].as_f64().unwrap());
                            assert!((x1 - x0).abs() <= 1.0 + 1e-9);
                            assert!((x1 - x0) * (to - from) >= 0.0, "monotone");
                        }
                        for s in ph {
                            let rp = s[1].as_f64().unwrap();
                            let rm = s[2].as_f64().unwrap();
                            let th = s[0].as_f64().unwrap().to_radians();
                            assert!((rp - a.radius_at(th)).abs() <= tol);
                            let pot = if push { rp } else { rp + rm };
                            if let Some(p) = prev {
                                assert!(pot <= p + tol, "the potential never rises");
                            }
                            prev = Some(pot);
                        }
                    };
                    match kind {
                        PlanKind::Squeeze => {
                            assert!(st["push_deg"].is_null());
                            check_phase(sq, g("theta_deg"), g("theta_after_deg"), false);
                        }
                        PlanKind::PushGrasp => {
                            let p = a.push.eval(w.theta_before).to_degrees();
                            assert!(close(g("push_deg"), p));
                            let ph = st["push"].as_array().unwrap();
                            check_phase(ph, g("theta_deg"), p, true);
                            check_phase(sq, p, g("theta_after_deg"), false);
                        }
                    }
                }
                finals.push(steps.last().unwrap()["phi_after_deg"].as_f64().unwrap());
            }
            // Every part ends in the same orientation, up to the symmetry period.
            for f in &finals {
                let d = (f - finals[0]).rem_euclid(t);
                assert!(
                    d.min(t - d) < 1e-6,
                    "{}: {key} ends at {finals:?}",
                    p.display()
                );
            }
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn fifty_requests_at_once_on_a_real_server() {
    let addr = common::start(Config::default()).await;
    let parts: Vec<(Vec<u8>, Expected)> = examples()
        .iter()
        .map(|p| {
            let b = std::fs::read(p).unwrap();
            let e = expected(&b, Format::Json, "part");
            (b, e)
        })
        .collect();
    let parts = std::sync::Arc::new(parts);
    let mut tasks = Vec::new();
    for i in 0..50 {
        let parts = parts.clone();
        tasks.push(tokio::spawn(async move {
            let (body, want) = &parts[i % parts.len()];
            let route = [
                "/api/analyze",
                "/api/plan",
                "/api/plan?push_grasp=true",
                "/api/view",
                "/api/report",
            ][i % 5];
            let (status, out) = http(addr, route, body).await;
            let out = String::from_utf8(out).unwrap();
            match route {
                "/api/analyze" => {
                    assert_eq!(status, 200);
                    assert_eq!(out, want.analysis);
                }
                "/api/report" => {
                    assert_eq!(status, 200);
                    assert_eq!(out, want.index_html);
                }
                "/api/view" => {
                    assert_eq!(status, 200);
                    let v: Value = serde_json::from_str(&out).unwrap();
                    assert_eq!(v["pictures"].as_array().unwrap().len(), 8);
                }
                _ => {
                    let k = usize::from(route.ends_with("true"));
                    match &want.plans[k] {
                        Ok(p) => {
                            assert_eq!(status, 200);
                            assert_eq!(&out, p);
                        }
                        Err(_) => assert_eq!(status, 422),
                    }
                }
            }
            status
        }));
    }
    let mut answered = 0;
    for t in tasks {
        let s = tokio::time::timeout(Duration::from_secs(120), t)
            .await
            .expect("answered in time")
            .expect("no panic");
        assert!(s == 200 || s == 422);
        answered += 1;
    }
    assert_eq!(answered, 50);
}

#[tokio::test]
async fn tolerance_classes_reach_the_planner() {
    let bytes = std::fs::read(root().join("examples/triangle.json")).unwrap();
    // The command line's plan for the same class, byte for byte.
    let loaded = parse_bytes(
        &bytes,
        Format::Json,
        "triangle.json",
        &ReadOptions::default(),
    )
    .unwrap();
    let a = analyze(&loaded.part).unwrap();
    let checked = graspfn::verify::check(&loaded.part, &a).unwrap();
    let want = checked
        .plan_for_tolerances(PlanKind::PushGrasp, 0.5f64.to_radians(), 0.0, 0.01)
        .unwrap();
    let r = post(
        "/api/plan?push_grasp=true&angle_error=0.5&shape_tolerance=0.01",
        bytes.clone(),
    )
    .await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    assert_eq!(r.text(), pretty(&json::plan_report(&want)));
    let v = r.json();
    assert_eq!(v["certified_for"]["shape_tolerance"], 0.01);
    assert!(v["final_within_deg"].as_f64().unwrap() > 0.0);
    // The view's plans are made for the class too.
    let r = post("/api/view?shape_tolerance=0.01", bytes.clone()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = r.json();
    assert_eq!(
        v["plans"]["squeeze"]["plan"]["certified_for"]["shape_tolerance"], 0.01,
        "{v}"
    );
    // Beyond the largest tolerance: 422 with the reason; not a length: 400.
    let r = post("/api/plan?shape_tolerance=5", bytes.clone()).await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY, "{}", r.text());
    assert!(r.text().contains("every vertex within 5"), "{}", r.text());
    let r = post("/api/plan?shape_tolerance=-1", bytes).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST, "{}", r.text());
    assert!(r.text().contains("shape_tolerance"), "{}", r.text());
}
