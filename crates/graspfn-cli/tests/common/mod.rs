//! Running the `graspfn` binary from the tests.
#![allow(dead_code)]

use serde_json::Value;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The repository's root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `graspfn ARGS` in `dir`, with `stdin` written to its standard input (closed when
/// `None`).
pub fn run_in(dir: &Path, args: &[&str], stdin: Option<&[u8]>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_graspfn"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("graspfn runs");
    let mut input = child.stdin.take().expect("stdin");
    if let Some(s) = stdin {
        input.write_all(s).expect("write stdin");
    }
    drop(input);
    child.wait_with_output().expect("graspfn finishes")
}

/// `graspfn ARGS` at the repository's root.
pub fn graspfn(args: &[&str], stdin: Option<&str>) -> Output {
    run_in(&root(), args, stdin.map(str::as_bytes))
}

/// The JSON on standard output of a run that succeeded.
pub fn json(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}
