//! `graspfn analyze` and `plan` on drawings: `.svg` and `.dxf` like `.json`, with
//! `--element`, `--layer` and `--units`, and warnings on standard error.

mod common;

use common::{json, root, run_in};
use std::process::Output;

/// `graspfn ARGS` among the test drawings.
fn graspfn(args: &[&str]) -> Output {
    run_in(&root().join("crates/graspfn/tests/data"), args, None)
}

#[test]
fn analyze_and_plan_read_svg_and_dxf() {
    let v = json(&graspfn(&["analyze", "flint.svg", "--json"]));
    assert_eq!(v["name"], "flint stone");
    let a = v["diameter"]["extrema"][0]["angle_deg"].as_f64().unwrap();
    assert!((a - 9.0684730460).abs() < 1e-8);
    let p = json(&graspfn(&[
        "plan",
        "d_shape.dxf",
        "--layer",
        "OUTLINE",
        "--json",
    ]));
    assert_eq!(p["verified"], true);
    let p = json(&graspfn(&["plan", "stadium.dxf", "--push-grasp", "--json"]));
    assert_eq!(p["kind"], "push-grasp");
}

#[test]
fn warnings_go_to_standard_error_and_options_choose() {
    let out = graspfn(&["analyze", "shapes.svg"]);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("warning: shapes.svg: "), "{err}");
    assert!(err.contains("rect#turned"), "{err}");
    let out = graspfn(&["analyze", "shapes.svg", "--element", "ellipse", "--json"]);
    let v = json(&out);
    let d = &v["diameter"]["extrema"];
    assert_eq!(d.as_array().unwrap().len(), 2);
    assert!((d[1]["value"].as_f64().unwrap() - 10.0).abs() < 1e-9);
    // --units converts: the flint drawing's user unit is 10 mm.
    let v = json(&graspfn(&[
        "analyze",
        "flint.svg",
        "--units",
        "mm",
        "--json",
    ]));
    let m = v["diameter"]["extrema"][0]["value"].as_f64().unwrap();
    assert!((m - 108.597800073).abs() < 1e-6, "{m}");
    let out = graspfn(&["analyze", "flint.svg", "--units", "mm"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains(" mm"));
}

#[test]
fn a_drawing_on_standard_input_is_json_and_the_message_says_what_it_is() {
    let svg = std::fs::read(root().join("crates/graspfn/tests/data/flint.svg")).unwrap();
    let out = run_in(&root(), &["analyze", "-"], Some(&svg));
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("this is an SVG drawing: name the file .svg"),
        "{err}"
    );
}
