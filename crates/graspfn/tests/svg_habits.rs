//! SVG drawings as programs write them (issue 12): filled outlines without `Z`, rounded
//! rectangles by SVG 2's rules, ends that miss by a CAD export's rounding, units in
//! every CSS spelling, elements without ids, and a guide circle across a gear. Every
//! expected number is in closed form; the drawings are written here.

mod svg_oracle;

use graspfn::read::{self, Loaded, ReadOptions};
use graspfn::{analyze, PartError};
use std::f64::consts::PI;

fn svg(text: &str, opts: &ReadOptions) -> Result<Loaded, PartError> {
    read::parse_bytes(text.as_bytes(), read::Format::Svg, "t", opts)
}

fn ok(text: &str) -> Loaded {
    svg(text, &ReadOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn area(l: &Loaded) -> f64 {
    analyze(&l.part).unwrap().area
}

/// Whether a warning of `l` contains `s`.
fn warned(l: &Loaded, s: &str) -> bool {
    l.warnings.iter().any(|w| w.contains(s))
}

fn err(text: &str) -> String {
    svg(text, &ReadOptions::default())
        .map(|_| ())
        .unwrap_err()
        .to_string()
}

fn wrap(body: &str) -> String {
    format!(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 50 40">{body}</svg>"#)
}

/// A logo's main shape, filled, without `Z`: a 20 × 20 square with a half disc of radius
/// 10 on top (in the file, below: y down), whose last point `gap` above its first lies on
/// its left side, so that the closing line adds nothing: area `400 + 50π`. Beside it a
/// small closed disc of radius 2, the "side shape" the reader took before.
fn logo(gap: &str) -> String {
    wrap(&format!(
        r##"<g style="fill:#e30613"><path d="M 0 0 H 20 V 20 A 10 10 0 0 1 0 20 L 0 {gap}"/><circle id="dot" cx="40" cy="5" r="2"/></g>"##
    ))
}

#[test]
fn a_filled_logo_without_z_is_the_whole_shape() {
    let whole = 400.0 + 50.0 * PI;
    // 1e-5 apart: within the join tolerance (1e-6 of the drawing's size, 5.2e-5 here),
    // so the ends are snapped together.
    let l = ok(&logo("0.00001"));
    assert!((area(&l) - whole).abs() < 1e-9 * whole, "{}", area(&l));
    let w = l.warnings.join("\n");
    assert!(
        w.contains("joined the ends of 1 subpath that missed each other by up to 1.000e-5"),
        "{w}"
    );
    // 1e-3 apart: beyond it; filled, so closed by a straight line, as renderers fill it.
    let l = ok(&logo("0.001"));
    assert!((area(&l) - whole).abs() < 1e-9 * whole, "{}", area(&l));
    let w = l.warnings.join("\n");
    assert!(
        w.contains("filled but open (no Z), so closed by a straight line")
            && w.contains("a gap of 1.000e-3"),
        "{w}"
    );
    // The same path unfilled bounds nothing: the disc is the part, and the message
    // names the option that would join the ends.
    let l = ok(&logo("0.001").replace("style=\"fill:#e30613\"", "fill=\"none\" stroke=\"black\""));
    assert!((area(&l) - 4.0 * PI).abs() < 1e-9, "{}", area(&l));
    let w = l.warnings.join("\n");
    assert!(
        w.contains("whose ends are 1.000000e-3 apart (more than the join tolerance")
            && w.contains("--join-tolerance 1.0e-3 would join them"),
        "{w}"
    );
    // And --join-tolerance joins them (a length in the part's units).
    let opts = ReadOptions {
        join_tolerance: Some(0.002),
        ..ReadOptions::default()
    };
    let l = svg(
        &logo("0.001").replace("style=\"fill:#e30613\"", "fill=\"none\" stroke=\"black\""),
        &opts,
    )
    .unwrap();
    assert!((area(&l) - whole).abs() < 1e-9 * whole);
}

/// The last piece a curve: a cubic ends 1e-5 off its start (snapped by moving its last
/// control point), and a circular arc (kept exact; a segment is put across).
#[test]
fn ends_are_snapped_whatever_the_last_piece() {
    // A 20 × 20 square whose last side is a straight cubic ending 1e-5 short.
    let l = ok(&wrap(
        r#"<path fill="none" stroke="black" d="M 0 20 V 0 H 20 V 20 C 20 20 0 20 0.00001 20"/>"#,
    ));
    assert!((area(&l) - 400.0).abs() < 1e-9 * 400.0, "{}", area(&l));
    // A disc of radius 10 drawn by two arcs, the second stopping 1e-5 short.
    let l = ok(&wrap(
        r#"<path fill="none" stroke="black" d="M 30 20 A 10 10 0 0 1 10 20 A 10 10 0 0 1 30 19.99999"/>"#,
    ));
    assert!(l
        .part
        .outline
        .arcs
        .iter()
        .any(|a| matches!(a, graspfn::curve::Arc::Circular(_))));
    assert!(
        (area(&l) - 100.0 * PI).abs() < 1e-6 * 100.0 * PI,
        "{}",
        area(&l)
    );
}

/// `rect` by SVG 2: `auto` takes the other radius, both clamp to half the side, a zero
/// radius gives square corners; the area is `w h − (4 − π) rx ry` for the used radii.
#[test]
fn rects_by_every_rule_of_rx_and_ry() {
    let (w, h) = (160.0, 100.0);
    let cases: &[(&str, f64, f64)] = &[
        ("", 0.0, 0.0),
        (r#"rx="20""#, 20.0, 20.0),
        (r#"ry="20""#, 20.0, 20.0),
        (r#"rx="20" ry="10""#, 20.0, 10.0),
        (r#"rx="10" ry="20""#, 10.0, 20.0),
        (r#"rx="0" ry="20""#, 0.0, 0.0),
        (r#"rx="20" ry="0""#, 0.0, 0.0),
        (r#"rx="0""#, 0.0, 0.0),
        (r#"rx="auto" ry="15""#, 15.0, 15.0),
        (r#"rx="12" ry="auto""#, 12.0, 12.0),
        (r#"rx="100" ry="30""#, 80.0, 30.0),
        (r#"rx="70""#, 70.0, 50.0),
        (r#"rx="200" ry="200""#, 80.0, 50.0),
        (r#"rx="80" ry="50""#, 80.0, 50.0),
        (r#"rx="2mm" ry="1mm""#, 2.0 * 96.0 / 25.4, 96.0 / 25.4),
    ];
    for &(attrs, rx, ry) in cases {
        let text = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200"><rect id="r" x="10" y="10" width="160" height="100" {attrs}/></svg>"#
        );
        let l = svg(&text, &ReadOptions::default()).unwrap_or_else(|e| panic!("{attrs}: {e}"));
        let a = analyze(&l.part).unwrap();
        let expect = w * h - (4.0 - PI) * rx * ry;
        assert!(
            (a.area - expect).abs() < 1e-9 * expect,
            "{attrs}: area {} expected {expect}",
            a.area
        );
        // The widths across the jaws at 0° and 90° are the sides, whatever the corners.
        let d = |t: f64| {
            a.diameter
                .extrema
                .iter()
                .find(|e| (e.angle - t).abs() < 1e-9)
                .map(|e| e.value)
        };
        assert!(
            d(0.0).is_some_and(|v| (v - h).abs() < 1e-9),
            "{attrs}: {:?}",
            d(0.0)
        );
        assert!(d(PI / 2.0).is_some_and(|v| (v - w).abs() < 1e-9), "{attrs}");
    }
    // Errors speak of the rect's own attributes.
    let e = err(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><rect id="r" width="10" height="10" rx="-2"/></svg>"#,
    );
    assert_eq!(e, "rect#r: rx is negative");
    let e = err(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><rect id="r" width="10" height="10" ry="x2"/></svg>"#,
    );
    assert_eq!(e, "rect#r: bad ry 'x2': 'x2' is not a number");
}

#[test]
fn relative_units_are_refused_in_one_sentence() {
    for (v, unit, to) in [
        ("5vw", "vw", "the viewport"),
        ("5vh", "vh", "the viewport"),
        ("5vmin", "vmin", "the viewport"),
        ("5vmax", "vmax", "the viewport"),
        ("2rem", "rem", "the root element's font size"),
        ("3ch", "ch", "the font's width of a zero"),
        ("1lh", "lh", "the line height"),
        ("2em", "em", "the font size"),
        ("2ex", "ex", "the font's x-height"),
        ("10%", "%", "the viewport"),
    ] {
        let e = err(&format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg"><rect id="r" x="{v}" width="10" height="10"/></svg>"#
        ));
        assert_eq!(
            e,
            format!("rect#r: x '{v}' is in {unit}, a unit relative to {to}, which a part does not have: give it in an absolute unit (px or none, mm, cm, Q, in, pt, pc)"),
        );
    }
    let e = err(r#"<svg xmlns="http://www.w3.org/2000/svg"><circle id="c" r="5furlong"/></svg>"#);
    assert_eq!(
        e,
        "circle#c: bad r '5furlong': 'furlong' is not a unit of length"
    );
}

/// `Q`, quarter-millimetres, is an absolute unit: as a length (40Q = 10 mm), and as the
/// drawing's width (400Q over a viewBox 100 wide: a user unit is 4 Q, 1 mm).
#[test]
fn quarter_millimetres_are_an_absolute_unit() {
    let l = ok(r#"<svg xmlns="http://www.w3.org/2000/svg"><rect width="40Q" height="40q"/></svg>"#);
    let side = 10.0 * 96.0 / 25.4;
    assert!((area(&l) - side * side).abs() < 1e-9 * side * side);
    let text = r#"<svg xmlns="http://www.w3.org/2000/svg" width="400Q" height="400Q" viewBox="0 0 100 100"><rect width="10" height="20"/></svg>"#;
    let l = ok(text);
    assert!(
        warned(&l, "one user unit of the drawing is 4 q"),
        "{:?}",
        l.warnings
    );
    let mm = svg(
        text,
        &ReadOptions {
            units: Some("mm".into()),
            ..ReadOptions::default()
        },
    )
    .unwrap();
    assert_eq!(mm.part.units.as_deref(), Some("mm"));
    assert!((area(&mm) - 200.0).abs() < 1e-9);
}

/// A width and height that scale the viewBox alike up to the digits a program writes
/// (3e-9 relative) say nothing; a real difference still warns.
#[test]
fn width_and_height_that_agree_to_rounding_do_not_warn() {
    let text = |vh: &str| {
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="210mm" height="297mm" viewBox="0 0 210 {vh}"><rect width="10" height="10"/></svg>"#
        )
    };
    let l = ok(&text("297.0000009"));
    assert!(!warned(&l, "differently"), "{:?}", l.warnings);
    assert_eq!(l.part.units.as_deref(), Some("mm"));
    let l = ok(&text("290"));
    assert!(l
        .warnings
        .iter()
        .any(|w| w.contains("scale the viewBox differently")));
}

/// Elements without an id, on one line as programs write them, are told apart by tag,
/// line and column.
#[test]
fn unnamed_elements_are_told_apart_by_line_and_column() {
    let text = r#"<svg xmlns="http://www.w3.org/2000/svg"><path fill="none" stroke="black" d="M 0 0 L 5 5"/><path fill="none" stroke="black" d="M 0 1 L 5 6"/>
  <rect width="10" height="10"/><rect x="20" width="1" height="1"/></svg>"#;
    let w = ok(text).warnings.join("\n");
    assert!(w.contains("path at 1:41, whose ends"), "{w}");
    assert!(w.contains("path at 1:91, whose ends"), "{w}");
    assert!(w.contains("rect at 2:33"), "{w}");
    let e = err(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0 H 1 V 1 Z"/><path d="M 0 0 L"/></svg>"#,
    );
    assert!(e.starts_with("path at 1:68: bad path data"), "{e}");
}

/// A text path's guide circle across a gear's teeth: the hole meets the outline, and
/// the message names `--element` and the ids; `--element gear` reads the gear with its
/// hub, setting the circle aside.
#[test]
fn a_guide_across_a_gear_suggests_element() {
    let text = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="-30 -30 60 60">
      <path id="gear" d="M 20 0 L 10 5 L 0 20 L -5 10 L -20 0 L -10 -5 L 0 -20 L 5 -10 Z M 3 0 A 3 3 0 0 0 -3 0 A 3 3 0 0 0 3 0 Z"/>
      <circle id="guide" r="15" fill="none" stroke="#ccc"/>
    </svg>"##;
    let e = err(text);
    assert!(e.contains("the hole meets the outline"), "{e}");
    assert!(
        e.ends_with("(if one of circle#guide, path#gear is a guide, not part of the part, choose the part with --element ID, which sets aside the other elements' outlines that cross it: guide, gear)"),
        "{e}"
    );
    let l = svg(
        text,
        &ReadOptions {
            element: Some("gear".into()),
            ..ReadOptions::default()
        },
    )
    .unwrap();
    // The star of eight edges about the origin, less the hub of radius 3: its area by
    // the shoelace formula of its vertices.
    let star = [
        (20.0, 0.0),
        (10.0, 5.0),
        (0.0, 20.0),
        (-5.0, 10.0),
        (-20.0, 0.0),
        (-10.0, -5.0),
        (0.0, -20.0),
        (5.0, -10.0),
    ];
    let shoelace = svg_oracle::area(&star).abs();
    assert!(
        (area(&l) - (shoelace - 9.0 * PI)).abs() < 1e-9 * shoelace,
        "{}",
        area(&l)
    );
    assert!(l.warnings.iter().any(|w| w
        .contains("circle#guide crosses path#gear subpath 0, the outline chosen with --element")));
}

/// Illustrator's classes: a cut line styled `fill:none` by a class in CDATA is a stroke,
/// not a filled outline, and stays open.
#[test]
fn classes_of_a_style_sheet_decide_the_fill() {
    let text = r#"<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><defs><style><![CDATA[.cls-1{fill:none;stroke:#231f20;}.cls-2{fill:#fff}]]></style></defs>
<path class="cls-1" d="M 0 0 H 90 V 90"/><rect class="cls-2" x="50" y="10" width="20" height="30"/></svg>"#;
    let l = ok(text);
    assert!((area(&l) - 600.0).abs() < 1e-9, "{}", area(&l));
    assert!(l
        .warnings
        .iter()
        .any(|w| w.contains("open subpaths and lines bound nothing")));
    // Without the sheet, the same path is filled (black by default) and is the part: a
    // triangle, the rect inside it its hole.
    let l = ok(&text.replace(".cls-1{fill:none;stroke:#231f20;}", ""));
    assert!(
        (area(&l) - (90.0 * 90.0 / 2.0 - 600.0)).abs() < 1e-9,
        "{}",
        area(&l)
    );
}

/// A line drawn there and back, filled, bounds nothing: not an outline.
#[test]
fn a_filled_open_path_that_bounds_nothing_is_not_an_outline() {
    let l = ok(&wrap(
        r#"<path id="stroke" d="M 0 0 L 10 10"/><rect width="4" height="4"/>"#,
    ));
    assert!((area(&l) - 16.0).abs() < 1e-12);
    assert!(warned(&l, "path#stroke, whose ends"), "{:?}", l.warnings);
    let e = err(
        r#"<svg xmlns="http://www.w3.org/2000/svg"><path fill="none" stroke="black" d="M 0 0 L 10 10 L 10 0"/></svg>"#,
    );
    assert!(e.starts_with("the drawing has no closed outline"), "{e}");
}

#[test]
fn a_join_tolerance_that_is_not_a_length_is_refused() {
    let e = svg(
        &logo("0"),
        &ReadOptions {
            join_tolerance: Some(-1.0),
            ..ReadOptions::default()
        },
    )
    .map(|_| ())
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "--join-tolerance: -1 is not a positive length"
    );
}

#[test]
fn hidden_elements_and_switch_alternatives_are_not_read() {
    // Found in review: a hidden square inside the part became a hole (area 6000), and
    // both alternatives of a <switch> were read.
    let hidden = ok(
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><rect x="10" y="10" width="80" height="80"/><rect visibility="hidden" x="30" y="30" width="20" height="20"/></svg>"#,
    );
    assert!((area(&hidden) - 6400.0).abs() < 1e-9, "{}", area(&hidden));
    assert!(warned(&hidden, "hidden by visibility"));
    // Inherited, and a child may be visible again.
    let again = ok(
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><g visibility="hidden"><rect x="10" y="10" width="80" height="80"/><rect visibility="visible" x="30" y="30" width="20" height="20"/></g></svg>"#,
    );
    assert!((area(&again) - 400.0).abs() < 1e-9, "{}", area(&again));
    let switch = ok(
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><switch><rect x="10" y="10" width="80" height="80"/><rect x="30" y="30" width="20" height="20"/></switch></svg>"#,
    );
    assert!((area(&switch) - 6400.0).abs() < 1e-9, "{}", area(&switch));
    assert!(warned(&switch, "only the first child of a <switch>"));
}
