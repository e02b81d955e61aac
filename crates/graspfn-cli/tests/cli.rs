//! The command line as users and scripts see it: the spec's JSON, tables, exit statuses
//! and error messages.

mod common;

use common::{graspfn, json};

const EXAMPLES: [&str; 7] = [
    "triangle",
    "rectangle",
    "square",
    "hexagon",
    "lshape",
    "star",
    "random12",
];

#[test]
fn analyze_json_has_the_spec_fields() {
    for name in EXAMPLES {
        let v = json(&graspfn(
            &["analyze", &format!("examples/{name}.json"), "--json"],
            None,
        ));
        assert!(v["name"].is_string());
        assert_eq!(v["center_of_mass"].as_array().unwrap().len(), 2);
        for (key, period) in [("diameter", 180.0), ("radius", 360.0)] {
            let f = &v[key];
            assert_eq!(f["period_deg"].as_f64(), Some(period), "{name} {key}");
            let sym = f["symmetry_deg"].as_f64().unwrap();
            assert!(sym > 0.0 && (period / sym - (period / sym).round()).abs() < 1e-9);
            let ex = f["extrema"].as_array().unwrap();
            assert!(!ex.is_empty());
            let mut last = -1.0;
            for e in ex {
                let a = e["angle_deg"].as_f64().unwrap();
                assert!(
                    (0.0..period).contains(&a) && a >= last,
                    "{name}: sorted, in range"
                );
                last = a;
                assert!(["max", "min"].contains(&e["kind"].as_str().unwrap()));
                let contact = e["contact"].as_str().unwrap();
                if key == "diameter" {
                    assert!(["vertex-vertex", "vertex-arc", "arc-arc"].contains(&contact));
                    assert_eq!(e["points"].as_array().unwrap().len(), 2);
                } else {
                    assert!(["vertex", "arc"].contains(&contact));
                }
                assert!(e["value"].as_f64().unwrap() > 0.0);
            }
            assert!(f["ramps"].as_array().unwrap().is_empty());
        }
        for (key, period) in [("squeeze", 180.0), ("push", 360.0), ("push_grasp", 360.0)] {
            let t = &v[key];
            assert_eq!(t["period_deg"].as_f64(), Some(period));
            let pieces = t["pieces"].as_array().unwrap();
            let mut covered = 0.0;
            for p in pieces {
                let (from, to) = (
                    p["from_deg"].as_f64().unwrap(),
                    p["to_deg"].as_f64().unwrap(),
                );
                assert!((0.0..period).contains(&from) && to > from);
                covered += to - from;
                assert_eq!(p["kind"], "step");
                let a = p["to_angle_deg"].as_f64().unwrap();
                assert!((0.0..period).contains(&a));
            }
            assert!(
                (covered - period).abs() < 1e-9,
                "{name} {key}: pieces cover the period"
            );
        }
    }
}

#[test]
fn plan_json_has_the_spec_fields_and_is_verified() {
    for name in EXAMPLES {
        for extra in [&[][..], &["--push-grasp"][..]] {
            let path = format!("examples/{name}.json");
            let mut args = vec!["plan", path.as_str(), "--json"];
            args.extend_from_slice(extra);
            let v = json(&graspfn(&args, None));
            let kind = if extra.is_empty() {
                "squeeze"
            } else {
                "push-grasp"
            };
            assert_eq!(v["kind"], kind);
            assert!(!v["actions_deg"].as_array().unwrap().is_empty());
            assert!(v["final_deg"].as_f64().unwrap() >= 0.0);
            assert!(v["final_deg"].as_f64().unwrap() < v["symmetry_deg"].as_f64().unwrap());
            assert!(v["margin_deg"].as_f64().unwrap() > 0.0);
            assert_eq!(v["verified"], true);
        }
    }
    let v = json(&graspfn(
        &["plan", "examples/rectangle.json", "--json"],
        None,
    ));
    assert_eq!(v["actions_deg"].as_array().unwrap().len(), 2);
}

#[test]
fn tables_show_angles_to_a_hundredth_and_units() {
    let out = graspfn(&["analyze", "examples/lshape.json"], None);
    assert!(out.status.success());
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("Diameter function") && s.contains("Squeeze function"));
    assert!(s.contains("53.13") && s.contains(" mm"), "{s}");
    let out = graspfn(&["plan", "examples/lshape.json"], None);
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(
        s.contains("gripper at") && s.contains("verified: yes"),
        "{s}"
    );
}

#[test]
fn a_byte_order_mark_is_taken_in_json_parts() {
    // Refused as "not valid JSON" (while the SVG reader took one).
    let v = json(&graspfn(
        &["analyze", "-", "--json"],
        Some("\u{feff}{\"name\": \"tri\", \"polygon\": [[0,0],[3,0],[0,2]]}"),
    ));
    assert_eq!(v["name"], "tri");
}

#[test]
fn standard_input_is_read_for_a_dash() {
    let v = json(&graspfn(
        &["analyze", "-", "--json"],
        Some(r#"{"name": "tri", "polygon": [[0,0],[3,0],[0,2]]}"#),
    ));
    assert_eq!(v["name"], "tri");
}

/// Bad input: exit status 2, a message naming the file and the place, never a panic.
#[test]
fn bad_input_exits_2_with_file_and_place() {
    let cases: &[(&str, &str)] = &[
        ("", "empty"),
        ("{\"polygon\": [[0,0],[1,0]", "truncated"),
        ("\u{0}\u{1}binary\u{ff}", "not valid JSON"),
        ("[1,2,3]", "JSON object"),
        // The last of two equal keys was taken without a word.
        (
            "{\"polygon\": [[0,0],[4,0],[1,3]],\n \"polygon\": [[0,0],[1,0],[0,1]]}",
            "line 2, column 10: ambiguous JSON: the key \"polygon\" is given twice",
        ),
        (
            r#"{"boundary": [{"type": "segment", "from": [0,0], "to": [1,0], "to": [2,0]}]}"#,
            "the key \"to\" is given twice",
        ),
        (r#"{"polygon": [[0,0],[1,0],[2,0]]}"#, "collinear"),
        (r#"{"polygon": [[0,0],[1,"x"],[0,1]]}"#, "polygon vertex 1"),
        (
            r#"{"polygon": [[0,0],[1,1],[1,0],[0,1]]}"#,
            "intersects itself",
        ),
        (
            r#"{"polygon": [[0,0],[1,0],[1,0],[0,1]]}"#,
            "polygon vertex 2",
        ),
        (r#"{"polygon": [[0,0],[2e12,0],[0,1]]}"#, "beyond the limit"),
        (
            r#"{"boundary": [{"type": "segment", "from": [0,0], "to": [1,0]},
                          {"type": "segment", "from": [1,0], "to": [1,1]},
                          {"type": "segment", "from": [1,1], "to": [0,0.5]}]}"#,
            "boundary arc 2",
        ),
        (r#"{"boundary": [{"type": "blob"}]}"#, "unknown arc type"),
        (
            r#"{"boundary": [{"type": "polynomial", "x": [0,1], "y": [0,1]}]}"#,
            "must be closed",
        ),
        (
            r#"{"boundary": [{"type": "rational", "x": [0,1,0], "y": [0,0,1], "w": [1,-3,1]},
                             {"type": "segment", "from": [0,1], "to": [0,0]}]}"#,
            "vanishes",
        ),
        (
            r#"{"polygon": [[0,0],[1,0],[0,1]], "center_of_mass": [5, 5]}"#,
            "center_of_mass",
        ),
        (
            r#"{"polygon": [[0,0],[4,0],[4,4],[0,4]], "holes": [{"polygon": [[3,3],[5,3],[5,5]]}]}"#,
            "holes[0]",
        ),
    ];
    for (text, expect) in cases {
        let out = graspfn(&["analyze", "-"], Some(text));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{text}: {err}");
        assert!(err.starts_with("error: -: "), "{text}: {err}");
        assert!(err.contains(expect), "{text}: expected '{expect}' in {err}");
        assert!(
            !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
            "{err}"
        );
    }
    let out = graspfn(&["plan", "no/such/file.json"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/file.json"));
    let out = graspfn(&["frobnicate"], None);
    assert_eq!(out.status.code(), Some(2));
}
