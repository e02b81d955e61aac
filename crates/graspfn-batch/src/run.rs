//! The parallel driver: a rayon pool of `jobs` threads, each taking the next part file
//! in input order, and the records handed back on the calling thread.

use crate::{process, Options, Record};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;

/// One thread per core.
pub fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Why [`run`] stopped before the end.
#[derive(Debug, PartialEq, Eq)]
pub enum Stopped<E> {
    /// `on_done` asked to stop (an interrupt, say).
    Asked,
    /// `sink` failed (the output could not be written).
    Sink(E),
}

/// Processes `files` ([`process`]) on `jobs` threads (at least one). On the calling
/// thread, `on_done(done, record)` is told of each part as it finishes (in the order
/// they finish: for a progress bar), and `sink` gets the records in input order, each as
/// soon as those before it are done. `on_done` returning `false`, or `sink` failing,
/// stops the batch: parts not yet started are not.
pub fn run<E>(
    files: &[String],
    opts: &Options,
    jobs: usize,
    mut on_done: impl FnMut(usize, &Record) -> bool,
    mut sink: impl FnMut(Record) -> Result<(), E>,
) -> Result<(), Stopped<E>> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .thread_name(|i| format!("graspfn-batch-{i}"))
        .build();
    if files.is_empty() {
        return Ok(());
    }
    let next = &AtomicUsize::new(0);
    let stop = &AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<(usize, Record)>();
    std::thread::scope(|s| {
        let workers = s.spawn(move || {
            let work = || loop {
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(f) = files.get(i) else { break };
                if tx.send((i, process(f, opts))).is_err() {
                    break;
                }
            };
            match &pool {
                Ok(pool) => pool.broadcast(|_| work()),
                // No threads to be had: this one is enough.
                Err(_) => vec![work()],
            };
            // `tx` is dropped here: the records end when the workers do.
        });
        let result = (|| {
            let mut pending = BTreeMap::new();
            let mut want = 0;
            for (done, (i, rec)) in rx.iter().enumerate() {
                if !on_done(done + 1, &rec) {
                    return Err(Stopped::Asked);
                }
                pending.insert(i, rec);
                while let Some(r) = pending.remove(&want) {
                    sink(r).map_err(Stopped::Sink)?;
                    want += 1;
                }
            }
            Ok(())
        })();
        stop.store(true, Ordering::Relaxed);
        drop(rx);
        // A panic in a worker is caught by `process`; the join cannot fail but by a bug.
        let _ = workers.join();
        result
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn examples() -> Vec<String> {
        let dir = format!("{}/../../examples", env!("CARGO_MANIFEST_DIR"));
        crate::expand(&[dir]).unwrap().files
    }

    #[test]
    fn records_come_in_input_order_whatever_the_jobs() {
        let files = examples();
        assert!(files.len() >= 10);
        for jobs in [1, 2, 5] {
            let mut got = vec![];
            let mut dones = vec![];
            run(
                &files,
                &Options::default(),
                jobs,
                |d, _| {
                    dones.push(d);
                    true
                },
                |r| {
                    got.push(r.file);
                    Ok::<_, ()>(())
                },
            )
            .unwrap();
            assert_eq!(got, files);
            assert_eq!(dones, (1..=files.len()).collect::<Vec<_>>());
        }
    }

    #[test]
    fn stopping_stops() {
        let files: Vec<String> = std::iter::repeat_n(examples()[0].clone(), 50).collect();
        let mut n = 0;
        let r = run(
            &files,
            &Options::default(),
            2,
            |d, _| d < 3,
            |_| {
                n += 1;
                Ok::<_, ()>(())
            },
        );
        assert_eq!(r, Err(Stopped::Asked));
        assert!(n < 3);
        let r = run(&files, &Options::default(), 1, |_, _| true, |_| Err("full"));
        assert_eq!(r, Err(Stopped::Sink("full")));
    }
}
