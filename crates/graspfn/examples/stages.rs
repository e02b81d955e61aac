//! The whole-process cost of one part file, stage by stage (issue 15): reading the
//! bytes, parsing them into a part not yet validated, validating it, the analysis, the
//! independent check and the push-grasp plan, each timed once, with the peak of the
//! bytes held by the allocator during it.
//!
//! `cargo run --release -p graspfn --example stages -- part.json`

use graspfn::read::json::input_from_bytes;
use graspfn::{analyze, verify, PlanKind};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
use std::time::Instant;

/// The system allocator, counting the bytes held and their peak since the last lap.
struct Counting;

static HELD: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

// SAFETY: every call is passed on to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let held = HELD.fetch_add(l.size(), Relaxed) + l.size();
        PEAK.fetch_max(held, Relaxed);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        HELD.fetch_sub(l.size(), Relaxed);
        System.dealloc(p, l)
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// The process's resident size now and at its peak, from `/proc/self/status` (Linux).
fn resident() -> String {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|kb| kb.parse::<f64>().ok())
            .map_or("?".to_string(), |kb| format!("{:.1} MB", kb / 1e3))
    };
    format!("resident {}, peak {}", field("VmRSS:"), field("VmHWM:"))
}

fn main() {
    let path = std::env::args().nth(1).expect("usage: stages part.json");
    let mut t = Instant::now();
    let mut lap = |what: &str| {
        let mb = |a: &AtomicUsize| a.load(Relaxed) as f64 / 1e6;
        eprintln!(
            "{what:>10}: {:7.1} ms, peak {:6.1} MB, held after {:6.1} MB, {}",
            t.elapsed().as_secs_f64() * 1e3,
            mb(&PEAK),
            mb(&HELD),
            resident()
        );
        PEAK.store(HELD.load(Relaxed), Relaxed);
        t = Instant::now();
    };
    let bytes = std::fs::read(&path).expect("readable file");
    lap("read");
    let input = input_from_bytes(&bytes, "part").expect("a part file");
    drop(bytes);
    lap("parse");
    let part = input.build().expect("a valid part");
    lap("validate");
    let a = analyze(&part).expect("an analysis");
    lap("analyse");
    let checked = verify::check(&part, &a).expect("agreement");
    lap("check");
    let plan = checked.plan(PlanKind::PushGrasp);
    lap("plan");
    let table = graspfn::report::table::analysis_table(&a);
    lap("table");
    eprintln!("{} bytes of table", table.len());
    eprintln!("{} actions", plan.map(|p| p.actions.len()).unwrap_or(0));
}
