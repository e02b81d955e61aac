//! What the server tests share: a real server on a free port, and a bare HTTP client.

#![allow(dead_code)]

mod slow;
#[allow(unused_imports)] // not every test crate that shares this module uses it
pub use slow::slow_part;

use graspfn_web::{listen, router, Config};
use std::net::SocketAddr;
use tokio::io::{AsyncReadExt, AsyncWriteExt};

/// A real server (this crate's accept loop) on a free port of 127.0.0.1.
pub async fn start(config: Config) -> SocketAddr {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    tokio::spawn(async move {
        listen::serve(
            listener,
            router(config.clone()),
            &config,
            std::future::pending(),
        )
        .await
    });
    addr
}

/// The status and the body of an HTTP/1.1 answer.
pub fn parse(out: &[u8]) -> (u16, Vec<u8>) {
    let text = String::from_utf8_lossy(out);
    let status: u16 = text
        .split(' ')
        .nth(1)
        .and_then(|c| c.parse().ok())
        .unwrap_or(0);
    let at = out
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .map(|i| i + 4)
        .unwrap_or(out.len());
    (status, out[at..].to_vec())
}

/// A bare HTTP/1.1 request over TCP; the status and the body.
pub async fn http(addr: SocketAddr, path: &str, body: &[u8]) -> (u16, Vec<u8>) {
    let mut s = tokio::net::TcpStream::connect(addr).await.unwrap();
    let head = format!(
        "POST {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).await.unwrap();
    s.write_all(body).await.unwrap();
    let mut out = Vec::new();
    let _ = s.read_to_end(&mut out).await;
    parse(&out)
}

/// The flint stone's file.
pub fn flint() -> Vec<u8> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    std::fs::read(root.join("examples/flint.json")).unwrap()
}
