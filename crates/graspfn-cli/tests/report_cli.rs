//! `graspfn report PART -o DIR [--starts …]` as users and scripts see it: every file
//! written, exit status 0 even without a plan, 2 with the library's message for bad
//! input or usage, never a panic.

mod common;

use common::graspfn;
use graspfn::report::FILES;
use std::path::{Path, PathBuf};
use std::process::Output;

const DISC: &str = r#"{"boundary":[{"type":"circular_arc","center":[0,0],"radius":1,"start_deg":0,"end_deg":360}]}"#;

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("graspfn-report-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn parse_all(dir: &Path) {
    for f in FILES {
        let text = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|_| panic!("{f} written"));
        let opt = roxmltree::ParsingOptions {
            allow_dtd: true,
            ..roxmltree::ParsingOptions::default()
        };
        if let Err(e) = roxmltree::Document::parse_with_options(&text, opt) {
            panic!("{f} parses as XML: {e}");
        }
    }
}

fn count(text: &str, needle: &str) -> usize {
    text.matches(needle).count()
}

#[test]
fn report_writes_every_file() {
    for name in ["flint", "pie", "lshape"] {
        let dir = temp_dir(name);
        let d = dir.to_str().expect("utf-8 path");
        let out = graspfn(&["report", &format!("examples/{name}.json"), "-o", d], None);
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(stdout.contains("index.html"), "{stdout}");
        parse_all(&dir);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn starts_set_the_columns_of_the_traces() {
    let dir = temp_dir("starts");
    let d = dir.to_str().expect("utf-8 path");
    let out = graspfn(
        &[
            "report",
            "examples/pie.json",
            "--out",
            d,
            "--starts",
            "-30,0,45.5",
        ],
        None,
    );
    assert!(out.status.success(), "{}", stderr(&out));
    let svg = std::fs::read_to_string(dir.join("plan-squeeze.svg")).expect("written");
    assert_eq!(count(&svg, "class=\"trace-start\""), 3);
    assert_eq!(
        count(&svg, "class=\"trace-cell\""),
        3 * 3,
        "the pie's plan has 3 squezes"
    );
    assert!(svg.contains("data-start-deg=\"-30\""));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_part_without_a_plan_gets_its_report_and_exit_status_0() {
    let dir = temp_dir("disc");
    let d = dir.to_str().expect("utf-8 path");
    let out = graspfn(&["report", "-", "-o", d], Some(DISC));
    assert!(out.status.success(), "{}", stderr(&out));
    parse_all(&dir);
    for f in ["plan-squeeze.svg", "plan-push-grasp.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).expect("written");
        assert_eq!(count(&svg, "class=\"no-plan\""), 1, "{f}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_and_usage_exit_2_with_a_message() {
    let dir = temp_dir("bad");
    let d = dir.to_str().expect("utf-8 path");
    let cases: Vec<(Vec<&str>, Option<&str>, &str)> = vec![
        (
            vec!["report", "-", "-o", d],
            Some("{\"polygon\": [[0,0],[1,0]]}"),
            "error: -: polygon",
        ),
        (vec!["report", "-", "-o", d], Some("not json"), "error: -"),
        (
            vec!["report", "no/such/part.json", "-o", d],
            None,
            "error: no/such/part.json",
        ),
        (vec!["report", "examples/pie.json"], None, "-o"),
        (
            vec!["report", "examples/pie.json", "-o", d, "--starts", "nan"],
            None,
            "--starts",
        ),
        (
            vec!["report", "examples/pie.json", "-o", d, "--starts", "x"],
            None,
            "--starts",
        ),
        // The output "directory" is a file.
        (
            vec!["report", "examples/pie.json", "-o", "examples/pie.json"],
            None,
            "error: examples/pie.json",
        ),
    ];
    for (args, stdin, msg) in cases {
        let out = graspfn(&args, stdin);
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(msg), "{args:?}: {err:?} should say {msg:?}");
        assert!(
            !err.contains("panicked") && !err.contains("internal error"),
            "{err}"
        );
    }
    assert!(!dir.exists(), "nothing written for bad input");
}
