//! The `graspfn` command: a thin layer over the library, per the conventions' "Command
//! line": `analyze`, `plan`, `report` and `serve` (the web page, in `graspfn-web`), tables for people or `--json`, and exit status
//! 0 (success), 1 (the part has no plan) or 2 (bad input or usage). Never a panic.

use clap::{Parser, Subcommand};
use graspfn::report::{json, table};
use graspfn::{analyze, read, Analysis, PlanKind};
use std::process::ExitCode;

mod batch;

/// Sensorless orienting of flat parts with a parallel-jaw gripper: diameter and radius
/// functions, squeeze, push and push-grasp functions, and optimal plans.
#[derive(Parser)]
#[command(name = "graspfn", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Extrema of the diameter and radius functions, and the transfer functions.
    Analyze {
        /// The part file (`.json`, `.svg`, `.dxf`), or `-` for JSON on standard input.
        part: String,
        /// Print the report JSON instead of a table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// The shortest plan that orients the part from any orientation.
    Plan {
        /// The part file (`.json`, `.svg`, `.dxf`), or `-` for JSON on standard input.
        part: String,
        /// Plan push-grasps (orienting up to the push-grasp symmetry, usually 360°)
        /// instead of squeezes (at best up to 180°).
        #[arg(long)]
        push_grasp: bool,
        /// Print the plan JSON instead of a table.
        #[arg(long)]
        json: bool,
        /// The shortest plan that works when every action's gripper angle is off by up to
        /// ±DEG degrees, independently (and among those the most robust).
        #[arg(long, value_name = "DEG", default_value_t = 0.0)]
        angle_error: f64,
        /// The shortest plan that works for every center of mass within LEN (the part's
        /// units) of the nominal one (push-grasp plans of polygons without rotational
        /// symmetry; a squeeze does not depend on the center of mass).
        #[arg(long, value_name = "LEN", default_value_t = 0.0)]
        com_error: f64,
        /// The shortest plan that works for every polygon whose vertices are each within
        /// LEN (the part's units) of their places, its center of mass moving with them
        /// (and by --com-error more); it orients every such part to within the band the
        /// plan reports (polygons without rotational symmetry).
        #[arg(long, value_name = "LEN", default_value_t = 0.0)]
        shape_tolerance: f64,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// Plan length against gripper angle error, for squeeze and push-grasp plans (for
    /// each length, the largest error a plan of that length tolerates), and against
    /// shape tolerance (polygons without rotational symmetry).
    Robustness {
        /// The part file (`.json`, `.svg`, `.dxf`), or `-` for JSON on standard input.
        part: String,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// Pictures (SVG) and one self-contained HTML page: the part and its extrema, the
    /// diameter and radius functions, the transfer functions, and traces of both plans.
    Report {
        /// The part file (`.json`, `.svg`, `.dxf`), or `-` for JSON on standard input.
        part: String,
        /// The directory to write into (created if missing).
        #[arg(short = 'o', long = "out", value_name = "DIR")]
        out: std::path::PathBuf,
        /// Initial world orientations of the plan traces, degrees, comma-separated.
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            value_name = "DEG,…"
        )]
        starts: Option<Vec<f64>>,
        #[command(flatten)]
        read: ReadArgs,
    },
    /// A local web page (draw or drop a part, see its functions, watch its plans) and a
    /// JSON API (`POST /api/analyze`, `/api/plan`, `/api/report`).
    Serve(ServeArgs),
    /// Every part of a catalog, in parallel: one JSON line per part (its analysis and
    /// both plans, or its error) and a CSV summary.
    Batch(batch::BatchArgs),
}

/// `graspfn serve`'s options.
#[derive(clap::Args)]
struct ServeArgs {
    /// The port (0: any free one; the address is printed).
    #[arg(long, default_value_t = 8080)]
    port: u16,
    /// The address to listen on; only this machine by default.
    #[arg(long, default_value = "127.0.0.1")]
    host: String,
    /// The largest part file a request may carry, MiB.
    #[arg(long, default_value_t = 16.0, value_name = "MIB")]
    max_body_mib: f64,
    /// The longest one computation may take, seconds.
    #[arg(long, default_value_t = 20.0, value_name = "SECONDS")]
    time_limit: f64,
    /// How many computations run at once (default: one per core).
    #[arg(long, value_name = "N")]
    workers: Option<usize>,
    /// A host name (or address) the server answers for besides this machine's own
    /// (`localhost`, `127.0.0.1`, `[::1]` and the --host address); repeat for more, `*` for
    /// any. Requests for other names are refused, against DNS rebinding.
    #[arg(long, value_name = "NAME")]
    allow_host: Vec<String>,
    /// How many requests may wait for a worker or run at once; past it, 503 at once.
    #[arg(long, default_value_t = 128, value_name = "N")]
    queue: usize,
    /// How many MiB of bodies the requests waiting or running may hold; past it, 503 at
    /// once.
    #[arg(long, default_value_t = 256.0, value_name = "MIB")]
    queue_mib: f64,
    /// The longest a request's body may take to arrive, seconds (past it: 408).
    #[arg(long, default_value_t = 60.0, value_name = "SECONDS")]
    body_timeout: f64,
    /// The longest a request's headers may take to arrive, seconds.
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS")]
    header_timeout: f64,
    /// Closes a connection on which nothing is read for this long, seconds (at least
    /// the time limit and 10 s more).
    #[arg(long, default_value_t = 60.0, value_name = "SECONDS")]
    idle_timeout: f64,
    /// Drops an answer (and its connection) the client does not read for this long,
    /// seconds.
    #[arg(long, default_value_t = 30.0, value_name = "SECONDS")]
    write_timeout: f64,
    /// The most connections open at once; one more gets 503.
    #[arg(long, default_value_t = 256, value_name = "N")]
    max_connections: usize,
    /// The longest part name or units taken, bytes.
    #[arg(long, default_value_t = 1024, value_name = "BYTES")]
    max_name: usize,
    /// The largest answer, MiB.
    #[arg(long, default_value_t = 128.0, value_name = "MIB")]
    max_answer_mib: f64,
}

/// How to read a drawing.
#[derive(clap::Args)]
struct ReadArgs {
    /// SVG: the id of the element (or group) whose outline is the part; by default the
    /// closed outline of largest area.
    #[arg(long, value_name = "ID")]
    element: Option<String>,
    /// DXF: the layer whose entities make the part; by default every layer.
    #[arg(long, value_name = "NAME")]
    layer: Option<String>,
    /// The unit of length (mm, cm, m, in, ft, pt, px, …): coordinates are converted to it
    /// where the file says how long its unit is, and taken to be in it where not.
    #[arg(long, value_name = "U")]
    units: Option<String>,
    /// SVG and DXF: ends of pieces this close (a length in the part's units) are joined
    /// into one outline; by default 1e-6 of the drawing's size.
    #[arg(long, value_name = "LEN")]
    join_tolerance: Option<f64>,
}

impl ReadArgs {
    fn options(self) -> read::ReadOptions {
        read::ReadOptions {
            element: self.element,
            layer: self.layer,
            units: self.units,
            join_tolerance: self.join_tolerance,
        }
    }
}

fn main() -> ExitCode {
    // A bug must still end in a message, not a backtrace.
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".into());
        eprintln!("error: internal error in graspfn ({msg}); please report it with the part file");
    }));
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match std::panic::catch_unwind(|| run(cli)) {
        Ok(code) => code,
        Err(_) => ExitCode::from(2),
    }
}

/// Reads a part (printing the reader's warnings) and analyses it; errors are printed and
/// become exit status 2.
fn load(path: &str, opts: &read::ReadOptions) -> Result<(graspfn::Part, Analysis), ExitCode> {
    let loaded = read::read_file_with(path, opts).map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(2)
    })?;
    for w in &loaded.warnings {
        eprintln!("warning: {path}: {w}");
    }
    match analyze(&loaded.part) {
        Ok(a) => Ok((loaded.part, a)),
        Err(e) => {
            match e {
                graspfn::Error::Part(p) => eprintln!("error: {path}: {}", loaded.rename(p)),
                graspfn::Error::Analysis(a) => eprintln!("error: {path}: {a}"),
            }
            Err(ExitCode::from(2))
        }
    }
}

/// Checks the analysis against the part by the independent path (`graspfn::verify`); a
/// disagreement is printed and becomes exit status 3.
fn check<'a>(
    path: &str,
    part: &'a graspfn::Part,
    a: &'a Analysis,
) -> Result<graspfn::verify::Checked<'a>, ExitCode> {
    graspfn::verify::check(part, a).map_err(|d| {
        eprintln!("error: {path}: {d}");
        ExitCode::from(3)
    })
}

/// `graspfn report`: every file written, exit 0 even without a plan (the pictures say so).
fn report(
    path: &str,
    out: &std::path::Path,
    starts: Option<Vec<f64>>,
    read: &read::ReadOptions,
) -> ExitCode {
    let mut opts = graspfn::report::ReportOptions::default();
    if let Some(s) = starts {
        if s.is_empty() || s.len() > 24 || s.iter().any(|x| !x.is_finite()) {
            eprintln!("error: --starts: give 1 to 24 finite angles in degrees, e.g. 0,90,40,180");
            return ExitCode::from(2);
        }
        opts.starts_deg = s;
    }
    let (part, a) = match load(path, read) {
        Ok(x) => x,
        Err(c) => return c,
    };
    if let Err(c) = check(path, &part, &a) {
        return c;
    }
    match graspfn::report::write_report(&part, &a, &opts, out) {
        Ok(files) => {
            println!("wrote {} files to {}", files.len(), out.display());
            for f in files {
                println!("  {}", f.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {}: {e}", out.display());
            ExitCode::from(2)
        }
    }
}

/// `graspfn serve`: runs until Ctrl-C; exit 2 when the address cannot be had.
fn serve(args: ServeArgs) -> ExitCode {
    let secs = |name: &str, x: f64| {
        if x.is_finite() && x > 0.0 && x < 1e9 {
            Ok(std::time::Duration::from_secs_f64(x))
        } else {
            Err(format!("--{name} must be a positive number of seconds"))
        }
    };
    let mib = |name: &str, x: f64| {
        if x.is_finite() && x > 0.0 {
            Ok((x * 1024.0 * 1024.0).min(usize::MAX as f64) as usize)
        } else {
            Err(format!("--{name} must be a positive number"))
        }
    };
    let d = graspfn_web::Config::default();
    let workers = args.workers.filter(|&n| n > 0).unwrap_or(d.workers);
    let config = (|| -> Result<graspfn_web::Config, String> {
        Ok(graspfn_web::Config {
            body_limit: mib("max-body-mib", args.max_body_mib)?,
            time_limit: secs("time-limit", args.time_limit)?,
            workers,
            queue: args.queue.max(1),
            queue_bytes: mib("queue-mib", args.queue_mib)?,
            body_timeout: secs("body-timeout", args.body_timeout)?,
            header_timeout: secs("header-timeout", args.header_timeout)?,
            idle_timeout: secs("idle-timeout", args.idle_timeout)?,
            write_timeout: secs("write-timeout", args.write_timeout)?,
            max_connections: args.max_connections.max(1),
            max_name: args.max_name,
            answer_limit: mib("max-answer-mib", args.max_answer_mib)?,
            allowed_hosts: args.allow_host.clone(),
        })
    })();
    let config = match config {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let (host, port) = (args.host, args.port);
    match graspfn_web::run(&host, port, config) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: graspfn serve on {host}:{port}: {e}");
            ExitCode::from(2)
        }
    }
}

fn print_json<T: serde::Serialize>(v: &T) -> ExitCode {
    match serde_json::to_string_pretty(v) {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: could not write JSON: {e}");
            ExitCode::from(2)
        }
    }
}

/// Keeps glibc's malloc from mapping and unmapping afresh the blocks of tens of
/// megabytes that a command on a large part allocates and frees stage after stage: by
/// default each is mapped on allocation and given back when freed, and every new one
/// faults in zeroed pages again (a third of a 10⁶-gon's analysis went to page faults).
/// Blocks up to the largest threshold glibc allows (32 MiB) come from the heap, whose
/// free pages are kept for the next stage. Not for `serve`, which tunes malloc the other
/// way for a long life.
fn tune_malloc() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets allocator parameters; no other thread exists yet.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, i32::MAX);
        libc::mallopt(libc::M_TOP_PAD, 64 << 20);
    }
}

/// Lets a closed standard output (`graspfn plan big.json | head`) end the command
/// quietly, as it ends other tools, instead of a print failing as an internal error.
fn quiet_broken_pipe() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: restores the default action of one signal; no other thread exists yet.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn run(cli: Cli) -> ExitCode {
    if !matches!(cli.command, Command::Serve(_)) {
        tune_malloc();
        quiet_broken_pipe();
    }
    match cli.command {
        Command::Analyze { part, json, read } => {
            let (p, a) = match load(&part, &read.options()) {
                Ok(x) => x,
                Err(c) => return c,
            };
            if let Err(c) = check(&part, &p, &a) {
                return c;
            }
            if json {
                print_json(&json::analysis_report(&a))
            } else {
                print!("{}", table::analysis_table(&a));
                ExitCode::SUCCESS
            }
        }
        Command::Plan {
            part,
            push_grasp,
            json,
            angle_error,
            com_error,
            shape_tolerance,
            read,
        } => {
            if !(angle_error.is_finite() && (0.0..90.0).contains(&angle_error)) {
                eprintln!("error: --angle-error must be a number of degrees in [0, 90)");
                return ExitCode::from(2);
            }
            if !(com_error.is_finite() && com_error >= 0.0) {
                eprintln!("error: --com-error must be a length, 0 or more");
                return ExitCode::from(2);
            }
            if !(shape_tolerance.is_finite() && shape_tolerance >= 0.0) {
                eprintln!("error: --shape-tolerance must be a length, 0 or more");
                return ExitCode::from(2);
            }
            let (p, a) = match load(&part, &read.options()) {
                Ok(x) => x,
                Err(c) => return c,
            };
            let checked = match check(&part, &p, &a) {
                Ok(c) => c,
                Err(c) => return c,
            };
            let kind = if push_grasp {
                PlanKind::PushGrasp
            } else {
                PlanKind::Squeeze
            };
            let eps = angle_error.to_radians();
            match checked.plan_for_tolerances(kind, eps, com_error, shape_tolerance) {
                Ok(p) => {
                    if json {
                        print_json(&json::plan_report(&p))
                    } else {
                        print!("{}", table::plan_table(&a.name, &p));
                        ExitCode::SUCCESS
                    }
                }
                Err(graspfn::verify::Refusal::NoPlan(e)) => {
                    eprintln!("graspfn: {part}: {e}");
                    if shape_tolerance > 0.0 {
                        match a.largest_shape_tolerance(&p, kind, com_error, eps) {
                            Some(top) => eprintln!(
                                "graspfn: {part}: the largest shape tolerance a {} plan tolerates{} is {top:.6}",
                                kind.name(),
                                if angle_error > 0.0 || com_error > 0.0 {
                                    format!(" with ±{angle_error}° of angle error and {com_error} of center-of-mass error")
                                } else {
                                    String::new()
                                }
                            ),
                            None => eprintln!("graspfn: {part}: no shape tolerance is certified (see above)"),
                        }
                    } else if com_error > 0.0 && kind == PlanKind::PushGrasp {
                        match a.largest_com_error(angle_error.to_radians()) {
                            Some(top) => eprintln!(
                                "graspfn: {part}: the largest center-of-mass error a push-grasp plan tolerates{} is {top:.6}",
                                if angle_error > 0.0 { format!(" with ±{angle_error}° of angle error") } else { String::new() }
                            ),
                            None => eprintln!("graspfn: {part}: no center-of-mass error is tolerated (see above)"),
                        }
                    }
                    if angle_error > 0.0 && com_error == 0.0 && shape_tolerance == 0.0 {
                        if let Some(top) = graspfn::plan::largest_angle_error(a.transfer(kind)) {
                            eprintln!(
                                "graspfn: {part}: the largest gripper angle error a {} plan tolerates is ±{:.4}°",
                                kind.name(),
                                top.to_degrees()
                            );
                        }
                    }
                    ExitCode::from(1)
                }
                Err(graspfn::verify::Refusal::Disagreement(d)) => {
                    eprintln!("error: {part}: {d}");
                    ExitCode::from(3)
                }
            }
        }
        Command::Robustness { part, json, read } => {
            let (p, a) = match load(&part, &read.options()) {
                Ok(x) => x,
                Err(c) => return c,
            };
            if let Err(c) = check(&part, &p, &a) {
                return c;
            }
            let r = json::robustness_report(&a, &p);
            if json {
                print_json(&r)
            } else {
                print!("{}", table::robustness_table(&a.name, &r));
                ExitCode::SUCCESS
            }
        }
        Command::Report {
            part,
            out,
            starts,
            read,
        } => report(&part, &out, starts, &read.options()),
        Command::Serve(args) => serve(args),
        Command::Batch(args) => batch::run(args),
    }
}
