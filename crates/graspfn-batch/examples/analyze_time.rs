//! The time of one analysis and its check (what `graspfn.Part.analyze()` computes) in
//! Rust alone, for the Python call overhead of crates/graspfn-py/bench/bench.py:
//! `cargo run --release -p graspfn-batch --example analyze_time -- PART [N]`.

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(path) = args.next() else {
        eprintln!("usage: analyze_time PART [N]");
        std::process::exit(2);
    };
    let n: u32 = args.next().and_then(|s| s.parse().ok()).unwrap_or(2000);
    let loaded = match graspfn_batch::read(&path, &Default::default()) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("error: {}", e.message);
            std::process::exit(2);
        }
    };
    let once = || {
        let a = graspfn_batch::analyze(&path, &loaded.part, Some(&loaded)).ok()?;
        graspfn_batch::check(&path, &loaded.part, &a).ok()?;
        Some(graspfn::report::json::analysis_report(&a))
    };
    for _ in 0..n / 10 {
        std::hint::black_box(once());
    }
    let t = std::time::Instant::now();
    for _ in 0..n {
        std::hint::black_box(once());
    }
    let us = t.elapsed().as_secs_f64() * 1e6 / f64::from(n);
    println!("{us:.3}");
}
