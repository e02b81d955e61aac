//! `graspfn batch`: every part of a catalog, in parallel, one JSON line each
//! ([`graspfn_batch`]), a CSV summary, and a progress bar on a terminal.

use graspfn_batch::{Counts, FailureKind, Options, Record};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::process::ExitCode;
use std::time::Instant;

/// `graspfn batch`'s arguments.
#[derive(clap::Args)]
#[command(after_help = "\
Each part file gets one JSON line in RESULTS, in input order: {file, name, warnings, \
analysis (arcs, holes, area, center of mass, hull vertices, symmetries, counts of extrema), \
squeeze, push_grasp (each the plan JSON of `graspfn plan --json`, or {error}), error}; an \
error is {kind: bad-input | no-plan | disagreement | internal, message, place}. One bad file \
never stops the run.

Exit status: 0 every part was read (parts without a plan included: their lines say so); \
2 some file was bad input (or usage: no part file found, an output not writable); 3 some \
analysis or plan disagreed with its independent check, or graspfn hit a bug (please report it \
with the part file).")]
pub struct BatchArgs {
    /// Part files (`.json`, `.svg`, `.dxf`), folders (every part file under them,
    /// recursively, sorted) or globs (`parts/**/*.dxf`; quote them).
    #[arg(required = true, value_name = "INPUTS")]
    inputs: Vec<String>,
    /// The JSON lines, one per part (`-`: standard output).
    #[arg(short = 'o', long = "out", value_name = "RESULTS")]
    out: String,
    /// A CSV summary: part, file, arcs, holes, symmetries, plan lengths and margins, error.
    #[arg(long, value_name = "SUMMARY")]
    csv: Option<String>,
    /// How many parts at once (default: one per core).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// The unit of length of every part (as `graspfn analyze --units`).
    #[arg(long, value_name = "U")]
    units: Option<String>,
    /// Plans that tolerate a gripper angle error of ±DEG degrees (as `graspfn plan
    /// --angle-error`).
    #[arg(long, value_name = "DEG", default_value_t = 0.0)]
    angle_error: f64,
    /// The longest one part may take, seconds: past it the part is stopped and its record
    /// says `timeout` (counted with the bad input), so that one part never holds up the
    /// run; 0 for no limit.
    #[arg(long, value_name = "SECONDS", default_value_t = 60.0)]
    time_limit: f64,
}

fn create(path: &str) -> Result<Box<dyn Write>, String> {
    if path == "-" {
        return Ok(Box::new(BufWriter::new(std::io::stdout().lock())));
    }
    File::create(path)
        .map(|f| Box::new(BufWriter::new(f)) as Box<dyn Write>)
        .map_err(|e| format!("error: {path}: cannot be written: {e}"))
}

/// Where progress goes: a bar on a terminal, else a line at every tenth.
enum Progress {
    Bar(ProgressBar),
    Lines { total: usize, next: usize },
}

impl Progress {
    fn new(total: usize) -> Progress {
        if std::io::stderr().is_terminal() {
            let bar =
                ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template(
                "{prefix} [{elapsed_precise}] {wide_bar} {pos}/{len} parts ({per_sec}, {eta} left)",
            ) {
                bar.set_style(style);
            }
            bar.set_prefix("graspfn batch");
            Progress::Bar(bar)
        } else {
            Progress::Lines { total, next: 1 }
        }
    }

    fn done(&mut self, done: usize, rec: &Record) {
        for f in rec.failures() {
            if f.kind != FailureKind::NoPlan {
                self.println(&format!("error: {}", f.message));
            }
        }
        match self {
            Progress::Bar(bar) => bar.set_position(done as u64),
            Progress::Lines { total, next } => {
                if done * 10 >= *next * *total {
                    eprintln!("graspfn batch: {done}/{total} parts");
                    while *next * *total <= done * 10 {
                        *next += 1;
                    }
                }
            }
        }
    }

    fn println(&self, line: &str) {
        match self {
            Progress::Bar(bar) => bar.println(line),
            Progress::Lines { .. } => eprintln!("{line}"),
        }
    }

    fn finish(&self) {
        if let Progress::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}

/// `graspfn batch`.
pub fn run(args: BatchArgs) -> ExitCode {
    let usage = |msg: String| {
        eprintln!("{msg}");
        ExitCode::from(2)
    };
    if !(args.angle_error.is_finite() && (0.0..90.0).contains(&args.angle_error)) {
        return usage("error: --angle-error must be a number of degrees in [0, 90)".into());
    }
    if args.jobs == Some(0) {
        return usage("error: --jobs must be at least 1".into());
    }
    if args.out == "-" && args.csv.as_deref() == Some("-") {
        return usage("error: -o and --csv cannot both be standard output".into());
    }
    let expanded = match graspfn_batch::expand(&args.inputs) {
        Ok(e) => e,
        Err(e) => return usage(format!("error: {e}")),
    };
    for w in &expanded.warnings {
        eprintln!("warning: {w}");
    }
    // The results are not inputs (a second run in the same folder read its own output).
    let same = |a: &str, b: &str| {
        let canon = |p: &str| std::fs::canonicalize(p).unwrap_or_else(|_| p.into());
        canon(a) == canon(b)
    };
    let files: Vec<String> = expanded
        .files
        .into_iter()
        .filter(|f| !(same(f, &args.out) || args.csv.as_deref().is_some_and(|c| same(f, c))))
        .collect();
    if files.is_empty() {
        return usage("error: no part file to read".into());
    }
    let mut out = match create(&args.out) {
        Ok(o) => o,
        Err(e) => return usage(e),
    };
    let mut csv = match args.csv.as_deref().map(create).transpose() {
        Ok(c) => c,
        Err(e) => return usage(e),
    };
    if !(args.time_limit.is_finite() && args.time_limit >= 0.0) {
        return usage("error: --time-limit must be a number of seconds, 0 or more".into());
    }
    let opts = Options {
        units: args.units,
        angle_error: args.angle_error.to_radians(),
        time_limit: (args.time_limit > 0.0)
            .then(|| std::time::Duration::from_secs_f64(args.time_limit)),
    };
    let jobs = args.jobs.unwrap_or_else(graspfn_batch::default_jobs);
    let start = Instant::now();
    let mut counts = Counts::default();
    let mut progress = Progress::new(files.len());
    let written = (|| -> Result<(), (String, std::io::Error)> {
        let csv_err = |e| (args.csv.clone().unwrap_or_default(), e);
        if let Some(c) = csv.as_mut() {
            writeln!(c, "{}", graspfn_batch::csv::HEADER).map_err(csv_err)?;
        }
        graspfn_batch::run(
            &files,
            &opts,
            jobs,
            |done, rec| {
                progress.done(done, rec);
                true
            },
            |rec| {
                counts.add(&rec);
                // Each record flushed as it is written: a run stopped by hand keeps
                // every part it finished.
                writeln!(out, "{}", rec.to_json_line())
                    .and_then(|()| out.flush())
                    .map_err(|e| (args.out.clone(), e))?;
                if let Some(c) = csv.as_mut() {
                    writeln!(c, "{}", graspfn_batch::csv::row(&rec)).map_err(csv_err)?;
                }
                Ok(())
            },
        )
        .map_err(|s| match s {
            graspfn_batch::Stopped::Sink(e) => e,
            // `on_done` never asks to stop.
            graspfn_batch::Stopped::Asked => (args.out.clone(), std::io::Error::other("stopped")),
        })?;
        out.flush().map_err(|e| (args.out.clone(), e))?;
        if let Some(c) = csv.as_mut() {
            c.flush().map_err(csv_err)?;
        }
        Ok(())
    })();
    progress.finish();
    if let Err((file, e)) = written {
        return usage(format!("error: {file}: could not be written: {e}"));
    }
    let secs = start.elapsed().as_secs_f64();
    let wrote = match &args.csv {
        Some(c) => format!("{} and {c}", args.out),
        None => args.out.clone(),
    };
    eprintln!(
        "graspfn batch: {counts}; {secs:.1} s, {:.1} parts/s on {jobs} thread{}; wrote {wrote}",
        counts.parts as f64 / secs.max(1e-9),
        if jobs == 1 { "" } else { "s" },
    );
    ExitCode::from(counts.exit_status())
}
