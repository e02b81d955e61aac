//! DXF drawings as real programs write them (issue 12): loops closed only to the
//! exporter's precision, construction lines beside the part, files cut short. Each
//! drawing is DXF text of our own making ([`dxf_common::Dxf`]), and each part read is
//! checked against the oracle's dense flattening of the shape meant.

mod dxf_common;

use dxf_common::{bezier_blob, circle, rounded_rect, with_gaps, Dxf, Seg, Shape, Truth};
use graspfn::read::{self, Format, Loaded, ReadOptions};

fn read(text: &str, opts: &ReadOptions) -> Result<Loaded, String> {
    read::parse_bytes(text.as_bytes(), Format::Dxf, "t", opts).map_err(|e| e.to_string())
}

fn join(t: f64) -> ReadOptions {
    ReadOptions {
        join_tolerance: Some(t),
        ..ReadOptions::default()
    }
}

/// A SolidWorks-like export: a loop of twelve SPLINEs about `2r` across, $INSUNITS 4
/// (mm), each spline's last control point off the next one's first by `gap`.
fn spline_loop(r: f64, gap: f64) -> (String, Shape) {
    let exact = bezier_blob(12, r, 0.1);
    let mut d = Dxf::new("AC1015", true, true).var("$INSUNITS", 70, "4");
    d.entities_of("0", &with_gaps(&exact, gap));
    (
        d.finish(),
        Shape {
            outline: exact,
            holes: vec![],
        },
    )
}

/// Gaps of `1e-7` (a part about 60 across, whose rounding, `1e-9` of its size, is
/// `8e-8`), of `3.4e-7` and of `1.3e-4` (the widest seen in real exports; the part is
/// 110 across, its default tolerance `1.5e-4`) are closed by default, and the warning
/// states the widest. The area moves by at most about gap × perimeter (relative `5e-6`
/// at `1.3e-4`), the widths by at most the gap.
#[test]
fn spline_loops_with_export_gaps_are_closed() {
    for (r, gap) in [(30.0, 1e-7), (50.0, 3.4e-7), (50.0, 1.3e-4)] {
        let (text, shape) = spline_loop(r, gap);
        let l = read(&text, &ReadOptions::default()).unwrap_or_else(|e| panic!("{gap}: {e}"));
        let truth = Truth::of(&shape);
        dxf_common::assert_matches(
            &l.part,
            &truth,
            1e-5,
            2.0 * gap + 1e-6,
            &format!("gap {gap}"),
        );
        let w = l.warnings.join("\n");
        assert!(w.contains("closed 12 gaps"), "{gap}: {w}");
        assert!(w.contains(&format!("the widest {gap:.3e}")), "{gap}: {w}");
        assert!(w.contains("SPLINE"), "{w}");
    }
}

/// With `--join-tolerance` below the gap the loop does not close: refused, with the
/// option and a value that would close it.
#[test]
fn a_join_tolerance_below_the_gap_refuses_with_the_hint() {
    let (text, _) = spline_loop(50.0, 1.3e-4);
    let e = read(&text, &join(1e-5)).unwrap_err();
    assert!(e.contains("the drawing has no closed outline"), "{e}");
    assert!(e.contains("SPLINE 20"), "{e}");
    assert!(e.contains("within 1.000e-5"), "{e}");
    assert!(
        e.contains("some of these end within 1.300e-4 of another end: a --join-tolerance of 1.4e-4 would join them"),
        "{e}"
    );
    // And a tolerance above it reads the part.
    assert!(read(&text, &join(2e-4)).is_ok());
    // Not a length: refused as such.
    let e = read(&text, &join(-1.0)).unwrap_err();
    assert!(e.contains("--join-tolerance"), "{e}");
}

/// `--join-tolerance` is a length in the part's units: an inch drawing read in mm with
/// gaps of 1e-4 in joins with `--join-tolerance 0.003` (mm, 1.2e-4 in), not with 0.002.
#[test]
fn the_join_tolerance_is_in_the_parts_units() {
    let exact = bezier_blob(8, 2.0, 0.1);
    let mut d = Dxf::new("AC1015", true, true)
        .var("$INSUNITS", 70, "1")
        .var("$MEASUREMENT", 70, "0");
    d.entities_of("0", &with_gaps(&exact, 1e-4));
    let text = d.finish();
    let mm = |t: f64| ReadOptions {
        units: Some("mm".into()),
        join_tolerance: Some(t),
        ..ReadOptions::default()
    };
    let l = read(&text, &mm(0.003)).unwrap();
    assert_eq!(l.part.units.as_deref(), Some("mm"));
    let e = read(&text, &mm(0.002)).unwrap_err();
    assert!(e.contains("within 2.000e-3"), "{e}");
}

/// A lens of two ARCs (a half disc of radius 50 above the chord from (−50, 0) to (50, 0),
/// an arc of radius 50√2 about (0, 50) below it), the lower one drawn with its radius
/// 1e-6 too long: neither end can move off its circle, so the upper arc turns to the
/// angle of the lower's end and a short segment bridges what is left at each joint.
#[test]
fn a_gap_between_arcs_is_bridged() {
    let r = 50.0 * 2f64.sqrt();
    let mut d = Dxf::new("AC1015", true, true);
    d.arc("0", (0.0, 0.0), 50.0, 0.0, 180.0, false);
    d.arc("0", (0.0, 50.0), r + 1e-6, 225.0, 315.0, false);
    let l = read(&d.finish(), &ReadOptions::default()).unwrap();
    let truth = Truth::of(&Shape {
        outline: vec![
            Seg::Arc((0.0, 0.0), 50.0, 0.0, 180.0),
            Seg::Arc((0.0, 50.0), r, 225.0, 315.0),
        ],
        holes: vec![],
    });
    dxf_common::assert_matches(&l.part, &truth, 1e-7, 1e-5, "two arcs");
    assert_eq!(l.part.outline.arcs.len(), 4, "{:?}", l.part.outline.arcs);
    let w = l.warnings.join("\n");
    assert!(w.contains("closed 2 gaps"), "{w}");
}

/// A rectangle of four LINEs and a centre line across it: the rectangle is the part,
/// the centre line is skipped with a warning that names it by its handle.
#[test]
fn a_centre_line_is_skipped_and_named() {
    let mut d = Dxf::new("AC1015", true, true);
    let rect = [(0.0, 0.0), (120.0, 0.0), (120.0, 80.0), (0.0, 80.0)];
    for k in 0..4 {
        d.line("0", rect[k], rect[(k + 1) % 4]);
    }
    d.line("CENTER", (-10.0, 40.0), (130.0, 40.0));
    let l = read(&d.finish(), &ReadOptions::default()).unwrap();
    let a = graspfn::analyze(&l.part).unwrap();
    assert!((a.area - 9600.0).abs() < 1e-9, "{}", a.area);
    let w = l.warnings.join("\n");
    assert!(
        w.contains("entities that make no closed loop bound nothing, so are not read: LINE 24, open between (-10, 40) and (130, 40)"),
        "{w}"
    );
}

/// Without handles (LibreCAD's R12) an entity is named by the line it begins on.
#[test]
fn entities_without_handles_are_named_by_line() {
    let mut d = Dxf::r12();
    d.circle("0", (0.0, 0.0), 10.0);
    d.line("0", (-20.0, 0.0), (20.0, 0.0));
    let text = d.finish();
    let line = text.lines().position(|l| l == "LINE").unwrap(); // 0-based: the 1-based line of "  0"
    let l = read(&text, &ReadOptions::default()).unwrap();
    let w = l.warnings.join("\n");
    assert!(w.contains(&format!("LINE at line {line},")), "{w}");
}

/// Three circles and centre lines through them: the largest circle is the part, the two
/// inside it its holes, the lines skipped.
#[test]
fn three_circles_and_lines() {
    let mut d = Dxf::new("AC1015", true, true);
    d.circle("0", (0.0, 0.0), 40.0);
    d.circle("0", (-20.0, 0.0), 5.0);
    d.circle("0", (15.0, 10.0), 8.0);
    for (c, r) in [((0.0, 0.0), 40.0), ((-20.0, 0.0), 5.0), ((15.0, 10.0), 8.0)] {
        let e = r + 3.0;
        d.line("CENTER", (c.0 - e, c.1), (c.0 + e, c.1));
        d.line("CENTER", (c.0, c.1 - e), (c.0, c.1 + e));
    }
    let l = read(&d.finish(), &ReadOptions::default()).unwrap();
    assert_eq!(l.part.holes.len(), 2);
    let truth = Truth::of(&Shape {
        outline: circle((0.0, 0.0), 40.0),
        holes: vec![circle((-20.0, 0.0), 5.0), circle((15.0, 10.0), 8.0)],
    });
    dxf_common::assert_matches(&l.part, &truth, 1e-7, 1e-6, "three circles");
    let w = l.warnings.join("\n");
    assert!(w.contains("LINE 23") && w.contains("and 1 more"), "{w}");
}

/// Lines and arcs that make no loop at all: refused, saying what was found.
#[test]
fn a_drawing_of_open_entities_is_refused_with_what_was_found() {
    let mut d = Dxf::new("AC1015", true, true);
    d.line("0", (0.0, 0.0), (10.0, 0.0));
    d.arc("0", (10.0, 5.0), 5.0, 270.0, 90.0, false);
    let e = read(&d.finish(), &ReadOptions::default()).unwrap_err();
    assert!(
        e.contains("the drawing has no closed outline (open, so not an outline: the chain of LINE 20, ARC 21, open between (0, 0) and (10, 10); ends are joined where they lie within 1.803e-5 of each other, 1e-6 of the drawing's size (--join-tolerance sets it))"),
        "{e}"
    );
}

/// A header cut short (the file then ends with 0/EOF, as a writer that stopped early
/// leaves it): the message names the section, where it began and where the file ends.
/// Before, the `dxf` crate's "the code pair '[@17]0/EOF' was not expected at this time".
#[test]
fn a_truncated_header_names_its_section() {
    let text =
        "  0\nSECTION\n  2\nHEADER\n  9\n$ACADVER\n  1\nAC1009\n  9\n$DIMASZ\n 40\n2.5\n  0\nEOF\n";
    let e = read(text, &ReadOptions::default()).unwrap_err();
    assert_eq!(
        e,
        "not a valid DXF drawing: the file ends (0/EOF at line 13) inside the HEADER section begun at line 1, which has no 0/ENDSEC (truncated?)"
    );
    // Cut in the middle of a pair, without 0/EOF.
    let cut = &text[..text.find("2.5").unwrap()];
    let e = read(cut, &ReadOptions::default()).unwrap_err();
    assert!(
        e.contains("the file ends at line 11 (in the HEADER section begun at line 1) with group code 40, before its value (truncated?)"),
        "{e}"
    );
    // A number that is not one: the line, the section and the group code.
    let mut d = Dxf::new("AC1015", true, true);
    d.circle("0", (0.0, 0.0), 10.0);
    let bad = d.finish().replace("10.0\n", "1O.0\n");
    let e = read(&bad, &ReadOptions::default()).unwrap_err();
    assert!(
        e.contains("'1O.0' is not a number (the value of group code 40)"),
        "{e}"
    );
    assert!(e.contains("(in the ENTITIES section begun at line"), "{e}");
}

/// A polyline and a spline left open beside a closed part are skipped, each named.
#[test]
fn open_polylines_and_lone_arcs_are_skipped() {
    let mut d = Dxf::new("AC1024", true, true);
    d.lwpolyline(
        "0",
        &[
            (0.0, 0.0, 0.0),
            (100.0, 0.0, 0.0),
            (100.0, 50.0, 1.0),
            (0.0, 50.0, 0.0),
        ],
        true,
    );
    d.lwpolyline("0", &[(200.0, 0.0, 0.0), (210.0, 0.0, 0.5)], false);
    d.arc("0", (300.0, 0.0), 5.0, 0.0, 90.0, false);
    let l = read(&d.finish(), &ReadOptions::default()).unwrap();
    let truth = Truth::of(&Shape {
        outline: vec![
            Seg::Line((0.0, 0.0), (100.0, 0.0)),
            Seg::Line((100.0, 0.0), (100.0, 50.0)),
            Seg::Arc((50.0, 50.0), 50.0, 0.0, 180.0),
            Seg::Line((0.0, 50.0), (0.0, 0.0)),
        ],
        holes: vec![],
    });
    dxf_common::assert_matches(&l.part, &truth, 1e-7, 1e-6, "polyline");
    let w = l.warnings.join("\n");
    assert!(
        w.contains("LWPOLYLINE 21, open") && w.contains("ARC 22, open"),
        "{w}"
    );
    let _ = rounded_rect;
}

#[test]
fn inserts_that_would_place_billions_of_copies_are_refused() {
    // A 2 KB file hung the reader: an array of 32767 × 32767 copies of a block of text,
    // and blocks that insert the next ten times, fourteen deep (found in review).
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad");
    for file in ["insert_array.dxf", "insert_fan.dxf"] {
        let text = std::fs::read_to_string(dir.join(file)).unwrap();
        let e = read(&text, &ReadOptions::default()).expect_err(file);
        assert!(e.contains("places more than 1000000 copies"), "{file}: {e}");
    }
}
