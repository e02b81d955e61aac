//! Connections: the accept loop of `graspfn serve`, with the limits that a server left
//! running on a workstation needs ([`Config`]): at most
//! [`max_connections`](Config::max_connections) open at once (one more gets a JSON 503
//! and is closed), headers within [`header_timeout`](Config::header_timeout), nothing
//! read for [`idle_timeout`](Config::idle_timeout) closes a connection, and an answer
//! the client does not read within [`write_timeout`](Config::write_timeout) is dropped
//! with its connection, so that unread answers never pile up in memory.
//!
//! Written on hyper directly because `axum::serve` offers none of these.

use crate::protocol::JsonErrors;
use crate::Config;
use axum::Router;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::service::TowerToHyperService;
use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;
use tokio::io::{AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::Semaphore;
use tokio::time::{sleep, Sleep};

/// A stream whose reads fail after `idle` without progress, and whose writes after
/// `write` without progress.
pub struct Timed<S> {
    inner: S,
    idle: Duration,
    write: Duration,
    reading: Option<Pin<Box<Sleep>>>,
    writing: Option<Pin<Box<Sleep>>>,
}

impl<S> Timed<S> {
    /// `inner` under the two timeouts.
    pub fn new(inner: S, idle: Duration, write: Duration) -> Self {
        Timed {
            inner,
            idle,
            write,
            reading: None,
            writing: None,
        }
    }
}

/// `r` as it is when ready (and the timer stopped); else `Pending` until `timer`
/// (started at the first wait) rings, then the error.
fn timed<T>(
    r: Poll<io::Result<T>>,
    timer: &mut Option<Pin<Box<Sleep>>>,
    limit: Duration,
    cx: &mut Context<'_>,
    what: &str,
) -> Poll<io::Result<T>> {
    if r.is_ready() {
        *timer = None;
        return r;
    }
    let t = timer.get_or_insert_with(|| Box::pin(sleep(limit)));
    match t.as_mut().poll(cx) {
        Poll::Ready(()) => Poll::Ready(Err(io::Error::new(
            io::ErrorKind::TimedOut,
            format!("{what} for {} s", limit.as_secs_f64()),
        ))),
        Poll::Pending => Poll::Pending,
    }
}

impl<S: AsyncRead + Unpin> AsyncRead for Timed<S> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let this = &mut *self;
        let r = Pin::new(&mut this.inner).poll_read(cx, buf);
        timed(r, &mut this.reading, this.idle, cx, "nothing read")
    }
}

impl<S: AsyncWrite + Unpin> AsyncWrite for Timed<S> {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let this = &mut *self;
        let r = Pin::new(&mut this.inner).poll_write(cx, buf);
        timed(r, &mut this.writing, this.write, cx, "the answer unread")
    }
    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        let this = &mut *self;
        let r = Pin::new(&mut this.inner).poll_flush(cx);
        timed(r, &mut this.writing, this.write, cx, "the answer unread")
    }
    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }
}

/// The 503 for a connection past the limit, written before it is closed.
fn too_many(limit: usize) -> Vec<u8> {
    let body = format!(
        "{{\n  \"error\": \"the server has {limit} connections open, its limit (graspfn serve \
         --max-connections raises it): try again later\",\n  \"place\": null,\n  \"kind\": \"busy\"\n}}\n"
    );
    format!(
        "HTTP/1.1 503 Service Unavailable\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\
         connection: close\r\nx-content-type-options: nosniff\r\n\r\n{body}",
        body.len()
    )
    .into_bytes()
}

/// The idle timeout in force: at least the time limit and 2 s more, so that a
/// connection is never closed while its computation runs (hyper watches the connection
/// for its end meanwhile, a read that waits).
pub fn idle_timeout(config: &Config) -> Duration {
    config
        .idle_timeout
        .max(config.time_limit + Duration::from_secs(2))
}

/// Serves `app` on `listener` until `shutdown` completes.
pub async fn serve(
    listener: TcpListener,
    app: Router,
    config: &Config,
    shutdown: impl Future<Output = ()>,
) {
    let slots = Arc::new(Semaphore::new(config.max_connections.max(1)));
    let (idle, write, header) = (
        idle_timeout(config),
        config.write_timeout,
        config.header_timeout,
    );
    let limit = config.max_connections;
    tokio::pin!(shutdown);
    loop {
        let (stream, _) = tokio::select! {
            r = listener.accept() => match r {
                Ok(s) => s,
                // Out of file descriptors, say: wait a little rather than spin.
                Err(_) => {
                    sleep(Duration::from_millis(50)).await;
                    continue;
                }
            },
            () = &mut shutdown => return,
        };
        let Ok(slot) = slots.clone().try_acquire_owned() else {
            tokio::spawn(refuse(stream, too_many(limit), write));
            continue;
        };
        let _ = stream.set_nodelay(true);
        let service = TowerToHyperService::new(app.clone());
        tokio::spawn(async move {
            let _slot = slot;
            let io = TokioIo::new(JsonErrors::new(Timed::new(stream, idle, write)));
            let _ = hyper::server::conn::http1::Builder::new()
                .timer(TokioTimer::new())
                .header_read_timeout(header)
                .keep_alive(true)
                .serve_connection(io, service)
                .await;
        });
    }
}

/// Answers a connection past the limit: what the client sends at once is read first (up
/// to 1 MiB, until it pauses for 100 ms), so that a client that writes its request whole
/// before reading sees the 503 rather than a broken pipe.
async fn refuse(mut stream: TcpStream, answer: Vec<u8>, write: Duration) {
    let mut buf = vec![0u8; 64 * 1024];
    let mut seen = 0;
    while seen < 1 << 20 {
        match tokio::time::timeout(Duration::from_millis(100), stream.read(&mut buf)).await {
            Ok(Ok(n)) if n > 0 => seen += n,
            _ => break,
        }
    }
    let _ = tokio::time::timeout(write, async {
        let _ = stream.write_all(&answer).await;
        let _ = stream.shutdown().await;
    })
    .await;
}
