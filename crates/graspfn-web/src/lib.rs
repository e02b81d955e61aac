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
//! [`Config::workers`] at once, under a time limit ([`Config::time_limit`]) at which it
//! stops ([`graspfn::cancel`]); requests take a place in a bounded queue before their
//! body (at most [`Config::body_limit`] bytes) is read. Requests that only another web
//! page would send are refused ([`guard`]), and connections are accepted under a limit
//! and timeouts ([`listen`]).
//!
//! | module | what |
//! |---|---|
//! | [`guard`] | who may call: `Host`, `Origin`, content types; the security headers |
//! | [`listen`] | the accept loop: connection limit, header, idle and write timeouts |
//! | [`protocol`] | hyper's own error answers (400, 414, 431) made JSON |
//! | [`api`] | the routes, the queue, the workers |
//! | [`view`] | what the page shows |
//! | [`assets`] | the page, its script and styles, the examples |

pub mod api;
pub mod assets;
pub mod guard;
pub mod listen;
pub mod protocol;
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
    /// How many requests may wait for a worker or run at once; past it, 503 at once,
    /// before the body is read.
    pub queue: usize,
    /// How many bytes of bodies the requests waiting or running may hold (each counted
    /// by its declared length, else the body limit); past it, 503 at once.
    pub queue_bytes: usize,
    /// The longest a request's body may take to arrive (past it: 408).
    pub body_timeout: Duration,
    /// The longest a request's headers may take to arrive; the connection is closed past
    /// it.
    pub header_timeout: Duration,
    /// The longest a connection may wait with nothing read (between requests, say);
    /// it is closed past it. At least the time limit and 2 s more.
    pub idle_timeout: Duration,
    /// The longest an answer may wait for the client to read it; the connection is
    /// closed past it.
    pub write_timeout: Duration,
    /// The most connections open at once; one more gets 503 and is closed.
    pub max_connections: usize,
    /// The longest part name (and `units`) taken, in bytes (past it: 400): a name is
    /// written into every picture and page of a report.
    pub max_name: usize,
    /// The largest answer, in bytes (past it: 422 `answer-too-large`).
    pub answer_limit: usize,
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
        let workers = std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(2)
            .max(1);
        Config {
            body_limit: DEFAULT_BODY_LIMIT,
            time_limit: DEFAULT_TIME_LIMIT,
            workers,
            queue: 128,
            queue_bytes: 256 * 1024 * 1024,
            body_timeout: Duration::from_secs(60),
            header_timeout: Duration::from_secs(10),
            idle_timeout: Duration::from_secs(60),
            write_timeout: Duration::from_secs(30),
            max_connections: 256,
            max_name: 1024,
            answer_limit: 128 * 1024 * 1024,
            allowed_hosts: Vec::new(),
        }
    }
}

/// What every handler shares.
#[derive(Clone, Debug)]
pub struct AppState {
    /// The limits.
    pub config: Arc<Config>,
    /// One permit per place in the queue ([`Config::queue`]), taken before the body is
    /// read and held until the answer is computed.
    pub queue: Arc<Semaphore>,
    /// One permit per KiB of [`Config::queue_bytes`].
    pub queue_bytes: Arc<Semaphore>,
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
            queue: Arc::new(Semaphore::new(config.queue.max(n))),
            queue_bytes: Arc::new(Semaphore::new(queue_kib(&config))),
            config: Arc::new(config),
            workers: Arc::new(Semaphore::new(n)),
        }
    }
}

/// [`Config::queue_bytes`] in KiB, at least one body's worth.
pub fn queue_kib(c: &Config) -> usize {
    (c.queue_bytes.max(c.body_limit) / 1024).clamp(1, u32::MAX as usize >> 1)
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
    let app = router(config.clone());
    tokio::spawn(async {
        let mut tick = tokio::time::interval(Duration::from_secs(1));
        loop {
            tick.tick().await;
            let _ = tokio::task::spawn_blocking(release_memory).await;
        }
    });
    listen::serve(listener, app, &config, async {
        let _ = tokio::signal::ctrl_c().await;
    })
    .await;
    Ok(())
}

/// Keeps glibc's malloc from holding on to what a long-running server frees: by default
/// it raises its mmap threshold each time a large block is freed, so that later answers
/// and bodies of a few MiB come from the heap and its high-water mark stays resident (a
/// soak of 2 000 requests grew by a third). A fixed threshold keeps every block above
/// 1 MiB mapped and given back when freed, and two arenas per worker bound the rest.
fn tune_malloc(workers: usize) {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets allocator parameters; it is called before any thread
    // of the runtime exists.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 1 << 20);
        libc::mallopt(
            libc::M_ARENA_MAX,
            (2 * workers + 2).min(i32::MAX as usize) as i32,
        );
    }
    let _ = workers;
}

/// Gives the pages that finished requests freed back to the system (glibc keeps free
/// pages inside its heaps, so a server's resident memory would sit at its busiest
/// moment's). [`serve`] calls it once a second while requests come.
pub fn release_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only returns free memory to the system.
    unsafe {
        libc::malloc_trim(0);
    }
}

/// [`serve`] on a new multi-threaded runtime, for the command line.
pub fn run(host: &str, port: u16, config: Config) -> std::io::Result<()> {
    tune_malloc(config.workers);
    // The computations' threads live on between requests (tokio would end them after
    // 10 s idle): every new thread gets a new malloc arena, and a busy server's memory
    // crept up with them.
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .max_blocking_threads(config.workers.max(1) + 1)
        .thread_keep_alive(Duration::from_secs(24 * 3600))
        .build()?
        .block_on(serve(host, port, config))
}
