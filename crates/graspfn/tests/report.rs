//! `graspfn report` from the library: every file is written and parses as XML, and holds
//! the marks it must (one per extremum, one trace cell per start and action, the
//! planner's intervals, ramps, the "no plan" panel), with the numbers of the analysis.

mod common;

use common::curves::flower;
use common::ellipse_polygon;
use graspfn::geom::{deg, wrap, Point};
use graspfn::part::{LoopInput, Part};
use graspfn::report::{build_report, write_report, Report, ReportOptions, FILES};
use graspfn::{analyze, read, Analysis, PlanKind};
use roxmltree::{Document, Node};
use std::f64::consts::TAU;
use std::path::PathBuf;
use std::time::Instant;

const EXAMPLES: [&str; 9] = [
    "triangle",
    "rectangle",
    "square",
    "hexagon",
    "lshape",
    "star",
    "random12",
    "flint",
    "pie",
];

const DISC: &str = r#"{"name": "disc", "boundary": [{"type": "circular_arc", "center": [0, 0], "radius": 1, "start_deg": 0, "end_deg": 360}]}"#;

fn example(name: &str) -> (Part, Analysis) {
    let path = format!("{}/../../examples/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let part = read::read_file(&path).expect("example reads");
    let a = analyze(&part).expect("example analyses");
    (part, a)
}

fn parse_str(text: &str) -> (Part, Analysis) {
    let part = read::json::parse_part(text).expect("part parses");
    let a = analyze(&part).expect("part analyses");
    (part, a)
}

fn has_class(n: &Node, class: &str) -> bool {
    n.attribute("class")
        .is_some_and(|c| c.split_whitespace().any(|w| w == class))
}

fn with_class<'a, 'i>(doc: &'a Document<'i>, class: &str) -> Vec<Node<'a, 'i>> {
    doc.descendants()
        .filter(|n| n.is_element() && has_class(n, class))
        .collect()
}

fn num_attr(n: &Node, name: &str) -> f64 {
    n.attribute(name)
        .unwrap_or_else(|| panic!("attribute {name}"))
        .parse()
        .unwrap_or_else(|_| panic!("attribute {name} is a number"))
}

/// Parses XML; the page's `<!DOCTYPE html>` is allowed.
fn parse(text: &str) -> Result<Document<'_>, roxmltree::Error> {
    let opt = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    Document::parse_with_options(text, opt)
}

fn doc<'i>(r: &'i Report, name: &str) -> Document<'i> {
    let text = r
        .file(name)
        .unwrap_or_else(|| panic!("{name} in the report"));
    parse(text).unwrap_or_else(|e| panic!("{name} is not well-formed XML: {e}"))
}

fn angle_close(a: f64, b: f64, period: f64, tol: f64) -> bool {
    let d = wrap(a - b, period);
    d.min(period - d) <= tol
}

/// The extremum marks of `which` in a picture, against the analysis: one per extremum,
/// at its angle, of its kind.
fn check_extremum_marks(d: &Document, which: &str, e: &graspfn::Extrema, what: &str) {
    let marks: Vec<Node> = with_class(d, "extremum")
        .into_iter()
        .filter(|n| n.attribute("data-function") == Some(which))
        .collect();
    assert_eq!(
        marks.len(),
        e.extrema.len(),
        "{what}: one {which} marker per extremum"
    );
    for (m, x) in marks.iter().zip(&e.extrema) {
        assert!(
            (num_attr(m, "data-angle-deg") - deg(x.angle)).abs() < 1e-9,
            "{what}"
        );
        assert_eq!(m.attribute("data-kind"), Some(x.kind.name()), "{what}");
        assert!(has_class(m, x.kind.name()), "{what}");
        assert_eq!(m.attribute("data-contact"), Some(x.contact.kind.name()));
    }
}

#[test]
fn every_file_is_written_and_parses_as_xml() {
    let mut parts: Vec<(String, Part, Analysis)> = EXAMPLES
        .iter()
        .map(|n| {
            let (p, a) = example(n);
            (n.to_string(), p, a)
        })
        .collect();
    let (p, a) = parse_str(DISC);
    parts.push(("disc".into(), p, a));
    for (name, part, a) in &parts {
        let r = build_report(part, a, &ReportOptions::default());
        let names: Vec<&str> = r.files.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, FILES, "{name}");
        for (file, text) in &r.files {
            assert!(!text.is_empty(), "{name}/{file} is empty");
            let d =
                parse(text).unwrap_or_else(|e| panic!("{name}/{file} is not well-formed XML: {e}"));
            let root = d.root_element();
            if file.ends_with(".svg") {
                assert_eq!(root.tag_name().name(), "svg", "{name}/{file}");
                assert_eq!(
                    root.tag_name().namespace(),
                    Some("http://www.w3.org/2000/svg")
                );
                assert!(root.attribute("viewBox").is_some());
            } else {
                assert_eq!(root.tag_name().name(), "html");
                // Every picture inline, nothing to fetch.
                let svgs = d
                    .descendants()
                    .filter(|n| n.is_element() && n.tag_name().name() == "svg")
                    .count();
                // Eight pictures and the robustness table's (issue 13).
                assert_eq!(svgs, 9, "{name}: all nine pictures inline");
                for n in d.descendants().filter(|n| n.is_element()) {
                    for at in ["src", "href"] {
                        if let Some(v) = n.attribute(at) {
                            assert!(!v.contains("://"), "{name}: index.html refers outside: {v}");
                        }
                    }
                    assert_ne!(n.tag_name().name(), "script");
                }
            }
            // Ids are unique across the page, which holds every picture.
            if file == "index.html" {
                let mut ids: Vec<&str> =
                    d.descendants().filter_map(|n| n.attribute("id")).collect();
                let before = ids.len();
                ids.sort_unstable();
                ids.dedup();
                assert_eq!(ids.len(), before, "{name}: duplicate ids in index.html");
            }
        }
    }
}

#[test]
fn the_pictures_mark_every_extremum() {
    for name in EXAMPLES {
        let (part, a) = example(name);
        let r = build_report(&part, &a, &ReportOptions::default());
        let d = doc(&r, "diameter.svg");
        check_extremum_marks(&d, "diameter", &a.diameter, name);
        let d = doc(&r, "radius.svg");
        check_extremum_marks(&d, "radius", &a.radius, name);
        // The part picture: a chord per diameter extremum, a line per radius extremum,
        // the jaws at the first minimum, the center of mass, the hull.
        let d = doc(&r, "part.svg");
        check_extremum_marks(&d, "diameter", &a.diameter, name);
        check_extremum_marks(&d, "radius", &a.radius, name);
        for m in with_class(&d, "extremum") {
            let line = m
                .children()
                .find(|c| c.tag_name().name() == "line")
                .expect("a chord or line");
            let dash = line.attribute("stroke-dasharray");
            match m.attribute("data-kind") {
                Some("max") => assert!(dash.is_some(), "{name}: maxima dashed"),
                _ => assert!(dash.is_none(), "{name}: minima solid"),
            }
        }
        let first_min = a
            .diameter
            .extrema
            .iter()
            .find(|x| x.kind == graspfn::extrema::Kind::Min)
            .expect("a minimum");
        let jaws = with_class(&d, "jaws");
        assert_eq!(jaws.len(), 1, "{name}");
        assert!((num_attr(&jaws[0], "data-angle-deg") - deg(first_min.angle)).abs() < 1e-9);
        assert_eq!(
            with_class(&d, "com").len(),
            2,
            "{name}: a center of mass per panel"
        );
        assert_eq!(with_class(&d, "hull").len(), 2, "{name}");
        assert_eq!(with_class(&d, "part").len(), 2, "{name}");
    }
}

#[test]
fn the_pie_shows_its_ramp() {
    let (part, a) = example("pie");
    assert_eq!(a.diameter.ramps.len(), 1, "the pie has a ramp of d");
    let r = build_report(&part, &a, &ReportOptions::default());
    let d = doc(&r, "diameter.svg");
    let ramps = with_class(&d, "ramp");
    assert_eq!(ramps.len(), 1);
    assert!((num_attr(&ramps[0], "data-from-deg") - 70.0).abs() < 1e-6);
    assert!((num_attr(&ramps[0], "data-to-deg") - 110.0).abs() < 1e-6);
    let d = doc(&r, "part.svg");
    assert_eq!(
        with_class(&d, "ramp")
            .iter()
            .filter(|n| n.attribute("data-function") == Some("diameter"))
            .count(),
        1
    );
    let d = doc(&r, "squeeze.svg");
    let ramps: Vec<Node> = with_class(&d, "piece")
        .into_iter()
        .filter(|n| has_class(n, "ramp"))
        .collect();
    assert_eq!(ramps.len(), 1, "the squeeze function's ramp is drawn");
    assert_eq!(with_class(&d, "step").len(), 2);
    // A part without ramps shows none.
    let (part, a) = example("flint");
    let r = build_report(&part, &a, &ReportOptions::default());
    assert!(with_class(&doc(&r, "diameter.svg"), "ramp").is_empty());
}

#[test]
fn transfer_pictures_draw_every_piece_and_shade_the_planners_intervals() {
    for name in EXAMPLES {
        let (part, a) = example(name);
        let r = build_report(&part, &a, &ReportOptions::default());
        for (file, t, plan) in [
            ("squeeze.svg", &a.squeeze, &r.squeeze),
            ("push.svg", &a.push, &r.push_grasp),
            ("push_grasp.svg", &a.push_grasp, &r.push_grasp),
        ] {
            let d = doc(&r, file);
            let pieces = with_class(&d, "piece");
            assert_eq!(pieces.len(), t.pieces.len(), "{name}/{file}");
            for (n, p) in pieces.iter().zip(&t.pieces) {
                assert!((num_attr(n, "data-from-deg") - deg(p.from)).abs() < 1e-9);
                assert!((num_attr(n, "data-to-deg") - deg(p.to)).abs() < 1e-9);
            }
            let plan = plan.as_ref().expect("the examples have plans");
            let expected: Vec<_> = plan
                .stages
                .iter()
                .enumerate()
                .filter(|(_, s)| s.interval.1 - s.interval.0 < plan.symmetry - 1e-9)
                .collect();
            let shaded = with_class(&d, "plan-interval");
            assert_eq!(shaded.len(), expected.len(), "{name}/{file}");
            for (n, (i, s)) in shaded.iter().zip(&expected) {
                assert_eq!(num_attr(n, "data-action") as usize, i + 1);
                assert!((num_attr(n, "data-from-deg") - deg(s.interval.0)).abs() < 1e-9);
                assert!((num_attr(n, "data-to-deg") - deg(s.interval.1)).abs() < 1e-9);
                // Shaded: at least one band rectangle.
                assert!(n.children().any(|c| c.tag_name().name() == "rect"));
            }
        }
    }
    // The pie's squeeze plan has three actions, the last two with narrower intervals.
    let (part, a) = example("pie");
    let r = build_report(&part, &a, &ReportOptions::default());
    assert_eq!(
        with_class(&doc(&r, "squeeze.svg"), "plan-interval").len(),
        2
    );
}

/// The trace cells of a plan picture: one per start and action, each with the exact
/// transfer function's numbers, and all columns ending in one orientation up to the
/// plan's symmetry.
fn check_traces(r: &Report, a: &Analysis, kind: PlanKind, starts: &[f64]) {
    let (file, f, plan) = match kind {
        PlanKind::Squeeze => ("plan-squeeze.svg", &a.squeeze, &r.squeeze),
        PlanKind::PushGrasp => ("plan-push-grasp.svg", &a.push_grasp, &r.push_grasp),
    };
    let plan = plan.as_ref().expect("a plan");
    let d = doc(r, file);
    let cells = with_class(&d, "trace-cell");
    assert_eq!(cells.len(), starts.len() * plan.actions.len(), "{file}");
    assert_eq!(with_class(&d, "trace-start").len(), starts.len());
    let mut finals = Vec::new();
    for (j, &s) in starts.iter().enumerate() {
        let mut phi = s;
        for (i, &alpha) in plan.actions.iter().enumerate() {
            let c = &cells[j * plan.actions.len() + i];
            assert_eq!(num_attr(c, "data-start-deg"), s);
            assert_eq!(num_attr(c, "data-action") as usize, i + 1);
            assert!((num_attr(c, "data-alpha-deg") - deg(alpha)).abs() < 1e-9);
            let theta = num_attr(c, "data-theta-deg");
            let theta_after = num_attr(c, "data-theta-after-deg");
            // θ = α − φ, θ' = F(θ) exactly, φ' = α − θ'.
            assert!(angle_close(theta, deg(alpha) - phi, 360.0, 1e-7));
            assert!((theta_after - deg(f.eval(theta.to_radians()))).abs() < 1e-7);
            let phi_after = num_attr(c, "data-phi-after-deg");
            assert!(angle_close(
                phi_after,
                deg(alpha) - theta_after,
                360.0,
                1e-7
            ));
            assert!(angle_close(
                num_attr(c, "data-phi-before-deg"),
                phi,
                360.0,
                1e-7
            ));
            // The jaws, and in push-grasps the pushing jaw.
            let pushing = c
                .descendants()
                .filter(|n| has_class(n, "pushing-jaw"))
                .count();
            assert_eq!(pushing, usize::from(kind == PlanKind::PushGrasp), "{file}");
            assert_eq!(c.descendants().filter(|n| has_class(n, "jaw")).count(), 2);
            // The part before and after.
            assert_eq!(
                c.descendants()
                    .filter(|n| n.tag_name().name() == "use")
                    .count(),
                2
            );
            phi = phi_after;
        }
        finals.push(phi);
    }
    let t = deg(plan.symmetry);
    for &p in &finals {
        assert!(
            angle_close(p, finals[0], t, 1e-6),
            "{file}: traces end at {finals:?}, not one orientation up to {t}°"
        );
    }
}

#[test]
fn plan_pictures_hold_one_trace_cell_per_start_and_action() {
    for name in EXAMPLES {
        let (part, a) = example(name);
        let opts = ReportOptions::default();
        let r = build_report(&part, &a, &opts);
        check_traces(&r, &a, PlanKind::Squeeze, &opts.starts_deg);
        check_traces(&r, &a, PlanKind::PushGrasp, &opts.starts_deg);
    }
    // Other starts: as many columns.
    let (part, a) = example("pie");
    let opts = ReportOptions {
        starts_deg: vec![-30.0, 0.0, 123.4, 359.0, 720.0, 15.0],
        ..ReportOptions::default()
    };
    let r = build_report(&part, &a, &opts);
    check_traces(&r, &a, PlanKind::Squeeze, &opts.starts_deg);
    check_traces(&r, &a, PlanKind::PushGrasp, &opts.starts_deg);
    // Push-grasps put the pie into one orientation: every column ends alike mod 360°.
    let pg = r.push_grasp.as_ref().expect("a push-grasp plan");
    assert!((deg(pg.symmetry) - 360.0).abs() < 1e-9);
}

#[test]
fn a_part_without_a_plan_gets_its_report_with_no_plan_panels() {
    let (part, a) = parse_str(DISC);
    let r = build_report(&part, &a, &ReportOptions::default());
    assert!(r.squeeze.is_err() && r.push_grasp.is_err());
    assert_eq!(r.files.len(), FILES.len());
    for file in ["plan-squeeze.svg", "plan-push-grasp.svg"] {
        let d = doc(&r, file);
        let panels = with_class(&d, "no-plan");
        assert_eq!(panels.len(), 1, "{file}");
        assert!(panels[0]
            .attribute("data-reason")
            .is_some_and(|s| s.contains("constant")));
        assert!(with_class(&d, "trace-cell").is_empty());
        assert!(r.file(file).unwrap().contains("No "));
    }
    let d = doc(&r, "index.html");
    assert_eq!(
        with_class(&d, "no-plan")
            .iter()
            .filter(|n| n.tag_name().name() == "p")
            .count(),
        2,
        "both plans say 'no plan' in the page"
    );
    // The ramps that make the disc plan-less are drawn.
    assert_eq!(with_class(&doc(&r, "diameter.svg"), "ramp").len(), 1);
    assert_eq!(with_class(&doc(&r, "radius.svg"), "ramp").len(), 1);
}

#[test]
fn the_page_holds_the_tables() {
    let (part, a) = example("flint");
    let r = build_report(&part, &a, &ReportOptions::default());
    let d = doc(&r, "index.html");
    let tables = |class: &str| {
        d.descendants()
            .filter(|n| n.tag_name().name() == "table" && has_class(n, class))
            .collect::<Vec<_>>()
    };
    let ex = tables("extrema");
    assert_eq!(ex.len(), 2, "diameter and radius extrema");
    let rows = |t: &Node| {
        t.descendants()
            .filter(|n| n.tag_name().name() == "tr")
            .count()
            - 1
    };
    assert_eq!(rows(&ex[0]), a.diameter.extrema.len());
    assert_eq!(rows(&ex[1]), a.radius.extrema.len());
    let text: String = d
        .descendants()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect();
    for contact in ["vertex-arc", "arc-arc"] {
        assert!(text.contains(contact), "contact kinds in the tables");
    }
    assert!(
        text.contains("97.49"),
        "the flint's minimum at 97.49° (Fig. 7)"
    );
    assert_eq!(tables("pieces").len(), 3);
    assert_eq!(tables("plan").len(), 2);
    assert!(text.contains("margin"));
}

#[test]
fn a_part_with_a_hole_draws_the_hole() {
    let (part, a) = parse_str(
        r#"{"name": "frame", "polygon": [[0,0],[4,0],[4,3],[0,3]],
            "holes": [{"polygon": [[1,1],[2,1],[2,2],[1,2]]}]}"#,
    );
    let r = build_report(&part, &a, &ReportOptions::default());
    let d = doc(&r, "part.svg");
    assert_eq!(with_class(&d, "part").len(), 2, "the part on both panels");
    for p in with_class(&d, "part") {
        let path = p.attribute("d").expect("path data");
        assert_eq!(path.matches('M').count(), 2, "outline and hole: {path}");
        assert_eq!(p.attribute("fill-rule"), Some("evenodd"));
    }
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("graspfn-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn a_ten_thousand_arc_part_gets_a_small_report() {
    small_report(ellipse_polygon(10_000, 7), "ellipse");
}

#[test]
fn a_ten_thousand_cubic_arc_curved_part_gets_a_small_report() {
    small_report(flower(10_000), "flower");
}

fn small_report(part: Part, name: &str) {
    assert_eq!(part.outline.arcs.len(), 10_000);
    let dir = temp_dir(name);
    let t0 = Instant::now();
    let a = analyze(&part).expect("analysis");
    let written = write_report(&part, &a, &ReportOptions::default(), &dir).expect("written");
    let elapsed = t0.elapsed();
    eprintln!("10^4-arc part: analysis and report in {elapsed:?}");
    assert_eq!(written.len(), FILES.len());
    for p in &written {
        let len = std::fs::metadata(p).expect("written").len();
        eprintln!("  {}: {len} bytes", p.display());
        let limit = if p.ends_with("index.html") {
            400_000
        } else {
            100_000
        };
        assert!(
            len < limit,
            "{} is {len} bytes: curves are not simplified to the picture",
            p.display()
        );
        let text = std::fs::read_to_string(p).expect("readable");
        parse(&text).expect("well-formed");
    }
    // The outline is drawn with far fewer points than the part has vertices.
    let svg = std::fs::read_to_string(dir.join("part.svg")).expect("part.svg");
    let d = Document::parse(&svg).expect("well-formed");
    let path = with_class(&d, "part")[0]
        .attribute("d")
        .expect("path")
        .to_string();
    let points = path
        .split(['M', 'L', ' '])
        .filter(|s| !s.is_empty())
        .count()
        / 2;
    assert!(points < 1000, "{points} points drawn for the outline");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn write_report_creates_the_directory_and_every_file() {
    let (part, a) = example("flint");
    let dir = temp_dir("flint").join("nested");
    let written = write_report(&part, &a, &ReportOptions::default(), &dir).expect("written");
    for name in FILES {
        let p = dir.join(name);
        assert!(written.contains(&p));
        assert!(std::fs::metadata(&p).expect("exists").len() > 500);
    }
    let _ = std::fs::remove_dir_all(dir.parent().expect("parent"));
}

#[test]
fn dense_extrema_are_drawn_at_the_pictures_resolution() {
    // A regular 10⁴-gon: 10⁴ extrema of d, 2·10⁴ of r, thousands of steps. Marking each
    // would write megabytes that no one could tell apart.
    let n = 10_000;
    let pts = (0..n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            Point::new(t.cos(), t.sin())
        })
        .collect();
    let part = Part::new("regular", None, LoopInput::Polygon(pts), vec![], None).expect("valid");
    let a = analyze(&part).expect("analysis");
    assert!(
        a.diameter.extrema.len() >= 5_000,
        "{}",
        a.diameter.extrema.len()
    );
    let t0 = Instant::now();
    let r = build_report(&part, &a, &ReportOptions::default());
    eprintln!("regular 10^4-gon: report in {:?}", t0.elapsed());
    for (name, text) in &r.files {
        eprintln!("  {name}: {} bytes", text.len());
        let limit = if name == "index.html" {
            600_000
        } else {
            150_000
        };
        assert!(text.len() < limit, "{name} is {} bytes", text.len());
    }
    let d = doc(&r, "diameter.svg");
    let dense = with_class(&d, "extrema-dense");
    assert_eq!(dense.len(), 1);
    assert_eq!(
        num_attr(&dense[0], "data-count") as usize,
        a.diameter.extrema.len()
    );
    assert_eq!(with_class(&d, "envelope").len(), 1);
    assert!(with_class(&d, "extremum").is_empty());
    let d = doc(&r, "squeeze.svg");
    let dense = with_class(&d, "pieces-dense");
    assert_eq!(dense.len(), 1);
    assert_eq!(
        num_attr(&dense[0], "data-count") as usize,
        a.squeeze.pieces.len()
    );
    let d = doc(&r, "part.svg");
    let drawn = with_class(&d, "extremum-sample").len();
    assert!(drawn > 20 && drawn < 200, "{drawn} chords and lines drawn");
    let page = doc(&r, "index.html");
    assert!(
        page.descendants().any(|n| has_class(&n, "more")),
        "long tables say how many rows were left off"
    );
}

#[test]
fn a_unit_that_is_markup_is_escaped_in_the_page() {
    let part = read::json::parse_part(
        r#"{"name": "t", "units": "<script>alert(1)</script>", "polygon": [[0,0],[2,0],[1,1]]}"#,
    )
    .expect("reads");
    let a = analyze(&part).expect("analysis");
    let r = build_report(&part, &a, &ReportOptions::default());
    for (name, text) in &r.files {
        assert!(
            !text.contains("<script>alert"),
            "{name} carries the unit as markup"
        );
    }
    assert!(r.file("index.html").unwrap().contains("&lt;script&gt;"));
}
