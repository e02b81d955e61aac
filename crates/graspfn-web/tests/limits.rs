//! The server's limits on a real connection (issue 16): a computation past its time
//! limit frees its worker, a full queue answers at once, slow and idle connections are
//! closed, oversized bodies sent whole still get their JSON 413, and the connection
//! limit holds.

mod common;

use common::{flint, http, parse, slow_part, start};
use graspfn_web::Config;
use serde_json::Value;
use std::time::{Duration, Instant};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::TcpStream;

fn kind(body: &[u8]) -> String {
    let v: Value = serde_json::from_slice(body)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(body)));
    v["kind"].as_str().unwrap_or("").to_string()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_computation_past_its_limit_frees_its_worker_at_once() {
    // It held the one worker for the whole half minute, and every request meanwhile
    // waited out the time limit for its 503.
    let addr = start(Config {
        time_limit: Duration::from_secs(2),
        workers: 1,
        ..Config::default()
    })
    .await;
    let t0 = Instant::now();
    let (status, body) = http(addr, "/api/plan?push_grasp=true", &slow_part()).await;
    assert_eq!(status, 504, "{}", String::from_utf8_lossy(&body));
    assert_eq!(kind(&body), "timeout");
    assert!(t0.elapsed() < Duration::from_secs(3), "{:?}", t0.elapsed());
    let t1 = Instant::now();
    let (status, body) = http(addr, "/api/plan", &flint()).await;
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
    assert!(
        t1.elapsed() < Duration::from_secs(1),
        "the next request took {:?}",
        t1.elapsed()
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_queue_answers_503_at_once() {
    let addr = start(Config {
        time_limit: Duration::from_secs(3),
        workers: 1,
        queue: 1,
        ..Config::default()
    })
    .await;
    let slow =
        tokio::spawn(async move { http(addr, "/api/plan?push_grasp=true", &slow_part()).await });
    tokio::time::sleep(Duration::from_millis(500)).await;
    let t0 = Instant::now();
    let (status, body) = http(addr, "/api/analyze", &flint()).await;
    let took = t0.elapsed();
    assert_eq!(status, 503, "{}", String::from_utf8_lossy(&body));
    assert_eq!(kind(&body), "busy");
    assert!(took < Duration::from_millis(100), "{took:?}");
    assert_eq!(slow.await.unwrap().0, 504);
    // Bodies count too: a queue of room for one 1 MiB body refuses a second one.
    let addr = start(Config {
        time_limit: Duration::from_secs(3),
        workers: 1,
        body_limit: 1 << 20,
        queue_bytes: 1 << 20,
        ..Config::default()
    })
    .await;
    let mut first = TcpStream::connect(addr).await.unwrap();
    let head = format!(
        "POST /api/analyze HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\n\r\n",
        1 << 20
    );
    first.write_all(head.as_bytes()).await.unwrap();
    first.write_all(b"{\"polygon\": ").await.unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    let (status, body) = http(addr, "/api/analyze", &flint()).await;
    assert_eq!(status, 503, "{}", String::from_utf8_lossy(&body));
    drop(first);
}

/// Reads until the server closes the connection; how long that took.
async fn until_closed(s: &mut TcpStream, limit: Duration) -> Option<Duration> {
    let t0 = Instant::now();
    let mut buf = [0u8; 4096];
    loop {
        match tokio::time::timeout(limit, s.read(&mut buf)).await {
            Err(_) => return None,
            Ok(Ok(0)) | Ok(Err(_)) => return Some(t0.elapsed()),
            Ok(Ok(_)) => {}
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn slow_and_idle_connections_are_closed_at_their_timeouts() {
    let addr = start(Config {
        time_limit: Duration::from_secs(1),
        header_timeout: Duration::from_secs(1),
        idle_timeout: Duration::from_secs(3),
        body_timeout: Duration::from_secs(1),
        ..Config::default()
    })
    .await;
    // Idle: connected, nothing sent.
    let mut idle = TcpStream::connect(addr).await.unwrap();
    let t = until_closed(&mut idle, Duration::from_secs(10)).await;
    assert!(t.is_some_and(|t| t < Duration::from_secs(5)), "idle: {t:?}");
    // Slow headers: a byte every 300 ms.
    let mut slow = TcpStream::connect(addr).await.unwrap();
    let t0 = Instant::now();
    let head = format!("POST /api/analyze HTTP/1.1\r\nHost: {addr}\r\nContent-Length: 10\r\n\r\n");
    let mut closed = false;
    for b in head.bytes() {
        if slow.write_all(&[b]).await.is_err() {
            closed = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(300)).await;
        if t0.elapsed() > Duration::from_secs(6) {
            break;
        }
    }
    let t = until_closed(&mut slow, Duration::from_secs(5)).await;
    assert!(closed || t.is_some(), "slow headers kept the connection");
    assert!(t0.elapsed() < Duration::from_secs(6), "{:?}", t0.elapsed());
    // A slow body: headers whole, then nothing: 408 at the body timeout.
    let mut s = TcpStream::connect(addr).await.unwrap();
    s.write_all(head.as_bytes()).await.unwrap();
    s.write_all(b"{\"po").await.unwrap();
    let t0 = Instant::now();
    let mut out = Vec::new();
    let _ = tokio::time::timeout(Duration::from_secs(5), s.read_to_end(&mut out)).await;
    let (status, body) = parse(&out);
    assert_eq!(status, 408, "{}", String::from_utf8_lossy(&out));
    assert_eq!(kind(&body), "timeout");
    assert!(t0.elapsed() < Duration::from_secs(3));
    // A keep-alive connection that asks once and then says nothing is closed when idle.
    let mut k = TcpStream::connect(addr).await.unwrap();
    let f = flint();
    let head = format!(
        "POST /api/analyze HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\n\r\n",
        f.len()
    );
    k.write_all(head.as_bytes()).await.unwrap();
    k.write_all(&f).await.unwrap();
    let t = until_closed(&mut k, Duration::from_secs(10)).await;
    assert!(
        t.is_some_and(|t| t < Duration::from_secs(6)),
        "keep-alive: {t:?}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn oversized_bodies_sent_whole_get_their_json_413() {
    // The connection was closed after about 64 KB, and clients that write the whole
    // body before reading saw EPIPE instead of the error.
    let addr = start(Config {
        body_limit: 1 << 20,
        ..Config::default()
    })
    .await;
    for size in [(1 << 20) + 1, 3 << 20] {
        let body = vec![b' '; size];
        let (status, out) = http(addr, "/api/analyze", &body).await;
        assert_eq!(status, 413, "{size}");
        assert_eq!(kind(&out), "too-large");
    }
    // Chunked, without a length: the same.
    let mut s = TcpStream::connect(addr).await.unwrap();
    s.write_all(format!("POST /api/analyze HTTP/1.1\r\nHost: {addr}\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n").as_bytes())
        .await
        .unwrap();
    let chunk = vec![b' '; 1 << 16];
    for _ in 0..40 {
        s.write_all(format!("{:x}\r\n", chunk.len()).as_bytes())
            .await
            .unwrap();
        s.write_all(&chunk).await.unwrap();
        s.write_all(b"\r\n").await.unwrap();
    }
    s.write_all(b"0\r\n\r\n").await.unwrap();
    let mut out = Vec::new();
    let _ = s.read_to_end(&mut out).await;
    let (status, body) = parse(&out);
    assert_eq!(status, 413);
    assert_eq!(kind(&body), "too-large");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn one_connection_past_the_limit_gets_503() {
    let addr = start(Config {
        max_connections: 4,
        ..Config::default()
    })
    .await;
    let mut held = Vec::new();
    for _ in 0..4 {
        held.push(TcpStream::connect(addr).await.unwrap());
    }
    tokio::time::sleep(Duration::from_millis(200)).await;
    let (status, body) = http(addr, "/api/analyze", &flint()).await;
    assert_eq!(status, 503, "{}", String::from_utf8_lossy(&body));
    assert_eq!(kind(&body), "busy");
    drop(held);
    tokio::time::sleep(Duration::from_millis(200)).await;
    let (status, _) = http(addr, "/api/analyze", &flint()).await;
    assert_eq!(status, 200);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn long_names_are_refused() {
    let addr = start(Config::default()).await;
    let name = "n".repeat(2000);
    let part = format!("{{\"name\": \"{name}\", \"polygon\": [[0,0],[4,0],[1,3]]}}");
    let (status, body) = http(addr, "/api/report", part.as_bytes()).await;
    assert_eq!(status, 400);
    assert!(String::from_utf8_lossy(&body).contains("name is 2000 bytes"));
}

/// Sends `raw` and reads the whole answer.
async fn raw(addr: std::net::SocketAddr, raw: &[u8]) -> (u16, Vec<u8>) {
    let mut s = TcpStream::connect(addr).await.unwrap();
    let _ = s.write_all(raw).await;
    let mut out = Vec::new();
    let _ = tokio::time::timeout(Duration::from_secs(5), s.read_to_end(&mut out)).await;
    parse(&out)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn protocol_errors_are_json_too() {
    // They came back with empty bodies, though every error is JSON.
    let addr = start(Config::default()).await;
    let long = format!(
        "GET /{} HTTP/1.1\r\nHost: localhost\r\n\r\n",
        "a".repeat(70_000)
    );
    let mut many = String::from("GET / HTTP/1.1\r\nHost: localhost\r\n");
    for i in 0..2000 {
        many.push_str(&format!("X-{i}: {}\r\n", "v".repeat(100)));
    }
    many.push_str("\r\n");
    for (what, request, status, want) in [
        ("garbage", "GARBAGE\r\n\r\n".to_string(), 400, "bad-request"),
        ("a long URL", long, 414, "uri-too-long"),
        ("many headers", many, 431, "headers-too-large"),
    ] {
        let (got, body) = raw(addr, request.as_bytes()).await;
        assert_eq!(got, status, "{what}: {}", String::from_utf8_lossy(&body));
        assert_eq!(kind(&body), want, "{what}");
    }
}
