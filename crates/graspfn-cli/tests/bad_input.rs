//! The README's table of bad input, row by row: each command exits with status 2 and
//! prints exactly the message of its row (one line, naming the file and the place),
//! never a panic. The table and the program cannot drift apart.

mod common;

use common::{root, run_in};
use std::path::Path;

/// The table's rows: (bad input, command, message), backticks taken off.
fn rows() -> Vec<(String, String, String)> {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let start = readme
        .find("<!-- bad-input table")
        .expect("the README has the bad-input table");
    let end = readme[start..]
        .find("<!-- end of the bad-input table -->")
        .expect("the table ends")
        + start;
    let cell = |s: &str| s.trim().trim_matches('`').to_string();
    readme[start..end]
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| bad input"))
        .map(|l| {
            let cells: Vec<&str> = l.trim().trim_matches('|').split(" | ").collect();
            assert_eq!(cells.len(), 3, "a row of three cells: {l}");
            (cell(cells[0]), cell(cells[1]), cell(cells[2]))
        })
        .collect()
}

/// A polygon of one vertex more than the arc limit.
fn too_many(dir: &Path) {
    let n = graspfn::part::ARC_LIMIT + 1;
    let mut s = String::with_capacity(n * 16);
    s.push_str("{\"polygon\": [");
    for i in 0..n {
        if i > 0 {
            s.push(',');
        }
        s.push_str(&format!("[{i},{}]", (i * 7919) % 1000));
    }
    s.push_str("]}");
    std::fs::write(dir.join("too_many.json"), s).unwrap();
}

#[test]
fn every_row_of_the_bad_input_table_gets_its_message_and_exit_status_2() {
    let tmp = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad_input");
    std::fs::create_dir_all(&tmp).unwrap();
    too_many(&tmp);
    let tmp_s = tmp.to_str().unwrap().to_string();
    let rows = rows();
    assert!(rows.len() >= 30, "{} rows", rows.len());
    let data = root().join("crates/graspfn/tests/data");
    for (what, command, message) in rows {
        let args: Vec<String> = command
            .strip_prefix("graspfn ")
            .unwrap_or_else(|| panic!("{what}: a graspfn command: {command}"))
            .split_whitespace()
            .map(|a| a.replace("$TMP", &tmp_s))
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = run_in(&data, &args, None);
        let err = String::from_utf8_lossy(&out.stderr).replace(&tmp_s, "$TMP");
        assert_eq!(out.status.code(), Some(2), "{what}: {command}: {err}");
        assert_eq!(err.trim_end(), message, "{what}: {command}");
        assert!(out.stdout.is_empty(), "{what}: nothing on standard output");
    }
}

/// The drawings of the table exist, so that every bad-input file is in the repository.
#[test]
fn the_table_names_files_that_exist() {
    let data = root().join("crates/graspfn/tests/data");
    for (what, command, _) in rows() {
        for a in command.split_whitespace().filter(|a| a.starts_with("bad/")) {
            if a != "bad/missing.json" {
                assert!(data.join(a).exists(), "{what}: {a}");
            }
        }
    }
}
