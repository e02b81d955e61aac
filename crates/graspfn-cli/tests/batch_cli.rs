//! `graspfn batch INPUTS… -o RESULTS [--csv SUMMARY] [--jobs N]` as scripts see it: one
//! JSON line per part in input order, its plans exactly those of `graspfn plan --json`,
//! one bad file never stopping the run, the CSV summary, the exit status.

mod common;
// The same slow part as the server's time-limit tests.
#[path = "../../graspfn-web/tests/common/slow.rs"]
mod slow;

use common::{graspfn, json, root, run_in};
use serde_json::Value;
use slow::slow_part;
use std::path::PathBuf;

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("graspfn-batch-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("sub")).unwrap();
    d
}

fn lines(path: &std::path::Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn a_folder_of_good_and_bad_files() {
    let dir = temp_dir("folder");
    let ex = root().join("examples");
    for f in ["lshape.json", "disc.json", "square.json"] {
        std::fs::copy(ex.join(f), dir.join(f)).unwrap();
    }
    std::fs::copy(ex.join("flint.json"), dir.join("sub/flint.json")).unwrap();
    std::fs::write(
        dir.join("sub/bad.json"),
        r#"{"polygon": [[0, 0], [1, "x"], [0, 1]]}"#,
    )
    .unwrap();
    std::fs::write(dir.join("notes.txt"), "not a part").unwrap();
    for jobs in ["1", "2"] {
        let out = run_in(
            &dir,
            &[
                "batch", ".", "-o", "r.jsonl", "--csv", "s.csv", "--jobs", jobs,
            ],
            None,
        );
        assert_eq!(out.status.code(), Some(2), "bad input: exit 2");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(
                "error: ./sub/bad.json: polygon vertex 1: expected a number, not a string"
            ),
            "{err}"
        );
        let last = err.lines().last().unwrap();
        assert!(
            last.starts_with("graspfn batch: 5 parts: 4 analysed, 3 with both plans, 1 without a plan, 1 bad input, 0 refused;"),
            "{last}"
        );
        let recs = lines(&dir.join("r.jsonl"));
        let files: Vec<&str> = recs.iter().map(|r| r["file"].as_str().unwrap()).collect();
        assert_eq!(
            files,
            [
                "./disc.json",
                "./lshape.json",
                "./square.json",
                "./sub/bad.json",
                "./sub/flint.json"
            ]
        );
        assert_eq!(recs[0]["squeeze"]["error"]["kind"], "no-plan");
        assert_eq!(recs[3]["error"]["kind"], "bad-input");
        assert_eq!(recs[3]["error"]["place"], "polygon vertex 1");
        assert_eq!(recs[4]["analysis"]["arcs"], 3);
        assert_eq!(recs[4]["analysis"]["diameter"]["maxima"], 1);
        let csv = std::fs::read_to_string(dir.join("s.csv")).unwrap();
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows.len(), 6);
        assert!(rows[0].starts_with("part,file,arcs,holes,"));
        assert!(
            rows[2].starts_with("L-shape,./lshape.json,6,0,180,360,3,"),
            "{}",
            rows[2]
        );
        assert!(rows[4].ends_with(",\"polygon vertex 1: expected a number, not a string\""));
    }
}

#[test]
fn plans_are_those_of_graspfn_plan() {
    let dir = temp_dir("plans");
    let out = run_in(
        &root(),
        &[
            "batch",
            "examples",
            "-o",
            dir.join("r.jsonl").to_str().unwrap(),
        ],
        None,
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let recs = lines(&dir.join("r.jsonl"));
    assert_eq!(
        recs.len(),
        std::fs::read_dir(root().join("examples")).unwrap().count()
    );
    for r in &recs {
        let file = r["file"].as_str().unwrap();
        for (key, extra) in [("squeeze", None), ("push_grasp", Some("--push-grasp"))] {
            let mut args = vec!["plan", file, "--json"];
            args.extend(extra);
            let p = graspfn(&args, None);
            if p.status.code() == Some(1) {
                assert_eq!(r[key]["error"]["kind"], "no-plan", "{file} {key}");
            } else {
                assert_eq!(r[key], json(&p), "{file} {key}");
            }
        }
        let a = json(&graspfn(&["analyze", file, "--json"], None));
        assert_eq!(r["name"], a["name"]);
        assert_eq!(r["analysis"]["area"], a["area"]);
        assert_eq!(r["analysis"]["center_of_mass"], a["center_of_mass"]);
        assert_eq!(r["analysis"]["hull_vertices"], a["hull"]["vertices"]);
        assert_eq!(
            r["analysis"]["diameter"]["symmetry_deg"],
            a["diameter"]["symmetry_deg"]
        );
    }
}

#[test]
fn globs_standard_output_and_usage() {
    let out = graspfn(
        &["batch", "examples/s*.json", "-o", "-", "--jobs", "2"],
        None,
    );
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8(out.stdout).unwrap();
    let files: Vec<String> = text
        .lines()
        .map(|l| {
            serde_json::from_str::<Value>(l).unwrap()["file"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    assert_eq!(files, ["examples/square.json", "examples/star.json"]);

    let out = graspfn(&["batch", "examples/*.nothing", "-o", "-"], None);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning: examples/*.nothing: matches no part file"),
        "{err}"
    );
    assert!(err.contains("error: no part file to read"), "{err}");

    let out = graspfn(&["batch", "examples", "-o", "-", "--jobs", "0"], None);
    assert_eq!(out.status.code(), Some(2));
    let out = graspfn(
        &["batch", "examples", "-o", "/nonexistent/dir/r.jsonl"],
        None,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr)
        .starts_with("error: /nonexistent/dir/r.jsonl: cannot be written"));
    let help = graspfn(&["batch", "--help"], None);
    assert!(String::from_utf8_lossy(&help.stdout).contains("Exit status: 0 every part was read"));
}

#[test]
fn a_slow_part_times_out_and_the_results_are_not_read_back() {
    // Found in review: one slow file held the run with nothing written, and a second run
    // in the same folder read its own results as a part.
    let dir = temp_dir("slow");
    std::fs::copy(root().join("examples/lshape.json"), dir.join("a.json")).unwrap();
    std::fs::write(dir.join("b-slow.json"), slow_part()).unwrap();
    let started = std::time::Instant::now();
    for _ in 0..2 {
        let out = run_in(
            &dir,
            &["batch", ".", "-o", "results.json", "--time-limit", "1"],
            None,
        );
        assert_eq!(
            out.status.code(),
            Some(2),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let recs = lines(&dir.join("results.json"));
        assert_eq!(recs.len(), 2, "{recs:?}");
        assert!(
            recs[0]["error"].is_null() && recs[0]["file"].as_str().unwrap().ends_with("a.json")
        );
        assert_eq!(recs[1]["error"]["kind"], "timeout", "{}", recs[1]);
    }
    assert!(
        started.elapsed() < std::time::Duration::from_secs(20),
        "{:?}",
        started.elapsed()
    );
}
