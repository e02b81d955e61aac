//! `graspfn serve`: a local web page and a JSON API over the graspfn library.
//!
//! The page (`GET /`) lets a user draw a polygon or drop a part file and shows the part,
//! its functions, tables and an animation of both plans; its script and styles are in
//! `assets/`, compiled into the binary. The API takes a part file's content as the
//! request body and answers what the command line prints:
//!
//! | route | answer |
//! |---|---|
//! | `POST /api/analyze` | `graspfn analyze PART --json` |
//! | `POST /api/plan[?push_grasp=true]` | `graspfn plan PART [--push-grasp] --json` |
//! | `POST /api/report[?bundle=json]` | the report's `index.html` (or every file, as JSON) |
//! | `POST /api/view` | what the page shows: all of the above, the outline, the hull and the animation traces |
//!
//! Errors are JSON, `{"error": "...", "place": "...", "kind": "..."}`, with the status
//! codes of [`api::ApiError`]. Each computation runs on a blocking thread, at most
//! [`Config::workers`] at once, under a time limit ([`Config::time_limit`]); bodies are
//! limited to [`Config::body_limit`] bytes.

pub mod api;
pub mod assets;
pub mod guard;
pub mod view;

use axum::Router;
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;

/// The limits of a server.
#[derive(Clone, Debug)]
pub struct Config {
    /// The largest request body, in bytes (a larger one gets 413).
    pub body_limit: usize,
    /// The longest a computation may take (past it: 504), and the longest a request
    /// waits for a free worker (past it: 503).
    pub time_limit: Duration,
    /// How many computations run at once; the others wait.
    pub workers: usize,
    /// Host names (or addresses) served besides this machine's own ([`guard`]); `*`
    /// serves any.
    pub allowed_hosts: Vec<String>,
}

/// The default body limit: 16 MiB.
pub const DEFAULT_BODY_LIMIT: usize = 16 * 1024 * 1024;

/// The default time limit: 20 s.
pub const DEFAULT_TIME_LIMIT: Duration = Duration::from_secs(20);

impl Default for Config {
    fn default() -> Self {
        Config {
            body_limit: DEFAULT_BODY_LIMIT,
            time_limit: DEFAULT_TIME_LIMIT,
            workers: std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(2)
                .max(1),
            allowed_hosts: Vec::new(),
        }
    }
}

/// What every handler shares.
#[derive(Clone, Debug)]
pub struct AppState {
    /// The limits.
    pub config: Arc<Config>,
    /// One permit per worker. A permit is held by the blocking computation itself, so a
    /// computation that ran past its time limit (and was answered with 504) still holds
    /// its worker until it ends: no more than `workers` computations ever run at once.
    pub workers: Arc<Semaphore>,
}

impl AppState {
    /// The state for a configuration.
    pub fn new(config: Config) -> Self {
        let n = config.workers.max(1);
        AppState {
            config: Arc::new(config),
            workers: Arc::new(Semaphore::new(n)),
        }
    }
}

/// The router: the page, its assets and the API.
pub fn router(config: Config) -> Router {
    let state = AppState::new(config);
    Router::new()
        .merge(assets::routes())
        .merge(api::routes())
        .fallback(api::not_found)
        .method_not_allowed_fallback(api::method_not_allowed)
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            guard::guard,
        ))
        .with_state(state)
}

/// Serves on `host:port` until Ctrl-C; prints the address (`port` 0 picks a free one).
pub async fn serve(host: &str, port: u16, mut config: Config) -> std::io::Result<()> {
    let listener = tokio::net::TcpListener::bind((host, port)).await?;
    let addr = listener.local_addr()?;
    // The address it listens on names it too (a LAN address given with --host); the
    // unspecified address names no host, so serving to others takes --allow-host.
    if !addr.ip().is_unspecified() {
        config.allowed_hosts.push(match addr {
            std::net::SocketAddr::V6(a) => format!("[{}]", a.ip()),
            std::net::SocketAddr::V4(a) => a.ip().to_string(),
        });
    }
    let shown = if addr.is_ipv6() {
        format!("[{}]:{}", addr.ip(), addr.port())
    } else {
        addr.to_string()
    };
    println!(
        "graspfn serve: listening on http://{shown}/ (body limit {} bytes, time limit {} s, {} workers); Ctrl-C stops",
        config.body_limit,
        config.time_limit.as_secs_f64(),
        config.workers
    );
    let app = router(config);
    axum::serve(listener, app)
        .with_graceful_shutdown(async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
}

/// [`serve`] on a new multi-threaded runtime, for the command line.
pub fn run(host: &str, port: u16, config: Config) -> std::io::Result<()> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()?
        .block_on(serve(host, port, config))
}
