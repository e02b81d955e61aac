//! A corpus of DXF drawings written the way LibreCAD, ezdxf, SolidWorks and AutoCAD
//! write them (`tests/data/corpus/dxf/`), each read as the part a user expects: its area
//! and diameter extrema against the oracle's dense flattening of the shape meant
//! ([`dxf_common`]), or refused with its message.
//!
//! The files are written by [`corpus`] below (each case's shape, then the program's
//! habit); `GRASPFN_WRITE_SAMPLES=1 cargo test --release -p graspfn --test dxf_corpus`
//! writes them again, and the test checks that the committed files are what it writes.

mod dxf_common;

use dxf_common::{bezier_blob, circle, rounded_rect, with_gaps, Dxf, Seg, Shape, Truth};
use graspfn::read::{self, ReadOptions};

/// What a file must give.
enum Expect {
    /// This part, its area to a relative `area`, its widths to `width`; and these words
    /// in its warnings.
    Part {
        shape: Shape,
        area: f64,
        width: f64,
        warns: &'static [&'static str],
        opts: ReadOptions,
    },
    /// Refused with a message containing this.
    Refused(&'static str),
}

/// A part read exactly: the oracle's flattening (20 000 points a piece) is off the
/// curves by at most the sagitta `r(π/20000)²/2`, `1.3e-6` for the largest radius here
/// (108), so widths agree to `3e-6`; areas to `1e-7` relative.
fn part(shape: Shape, warns: &'static [&'static str]) -> Expect {
    Expect::Part {
        shape,
        area: 1e-7,
        width: 3e-6,
        warns,
        opts: ReadOptions::default(),
    }
}

fn shape(outline: Vec<Seg>, holes: Vec<Vec<Seg>>) -> Shape {
    Shape { outline, holes }
}

/// The plate of several cases: 120 × 80 with corners rounded to 10.
fn plate() -> Vec<Seg> {
    rounded_rect(0.0, 0.0, 120.0, 80.0, 10.0)
}

/// An obround slot from (x0, y) to (x1, y), half-width r.
fn slot(x0: f64, x1: f64, y: f64, r: f64) -> Vec<Seg> {
    vec![
        Seg::Line((x0, y - r), (x1, y - r)),
        Seg::Arc((x1, y), r, 270.0, 90.0),
        Seg::Line((x1, y + r), (x0, y + r)),
        Seg::Arc((x0, y), r, 90.0, 270.0),
    ]
}

/// The vertices `(x, y, bulge)` of the plate as one polyline: a fillet of 90° has bulge
/// tan(22.5°).
fn plate_vertices() -> Vec<(f64, f64, f64)> {
    let b = (22.5f64).to_radians().tan();
    vec![
        (10.0, 0.0, 0.0),
        (110.0, 0.0, b),
        (120.0, 10.0, 0.0),
        (120.0, 70.0, b),
        (110.0, 80.0, 0.0),
        (10.0, 80.0, b),
        (0.0, 70.0, 0.0),
        (0.0, 10.0, b),
    ]
}

/// A clamped cubic B-spline of several spans through a wavy loop (knots of
/// multiplicity 1 inside): a genuine NURBS, evaluated by the oracle with de Boor.
fn wavy_spline(r: f64) -> Seg {
    let n = 10;
    let mut ctrl: Vec<(f64, f64)> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let rr = r * (1.0 + 0.15 * (2.0 * a).cos());
            (rr * a.cos(), rr * a.sin())
        })
        .collect();
    // Closed by repeating the first control point (clamped ends meet there).
    ctrl.push(ctrl[0]);
    let spans = ctrl.len() - 3;
    let mut knots = vec![0.0; 4];
    knots.extend((1..spans).map(|i| i as f64));
    knots.extend(vec![spans as f64; 4]);
    let w = vec![1.0; ctrl.len()];
    Seg::Spline(3, knots, ctrl, w)
}

/// Every case: file name, text, what it must give.
fn corpus() -> Vec<(&'static str, String, Expect)> {
    let mut out = Vec::new();

    // ---- LibreCAD: R12 (AC1009), a minimal header, no handles, LINE and ARC outlines.
    let mut d = Dxf::r12().var("$INSUNITS", 70, "4");
    d.entities_of("0", &plate());
    out.push((
        "librecad_plate_r12.dxf",
        d.finish(),
        part(shape(plate(), vec![]), &[]),
    ));

    let mut d = Dxf::r12();
    d.entities_of("0", &plate());
    d.circle("0", (30.0, 40.0), 8.0)
        .circle("0", (90.0, 40.0), 8.0);
    for x in [30.0, 90.0] {
        d.line("0", (x - 12.0, 40.0), (x + 12.0, 40.0));
        d.line("0", (x, 28.0), (x, 52.0));
    }
    out.push((
        "librecad_plate_holes_centre_lines_r12.dxf",
        d.finish(),
        part(
            shape(
                plate(),
                vec![circle((30.0, 40.0), 8.0), circle((90.0, 40.0), 8.0)],
            ),
            &["LINE at line", "entities that make no closed loop"],
        ),
    ));

    // The slot drawn in shuffled order, some pieces backwards.
    let s = slot(0.0, 60.0, 0.0, 10.0);
    let mut d = Dxf::r12();
    d.arc("0", (60.0, 0.0), 10.0, 270.0, 90.0, false);
    d.line("0", (0.0, 10.0), (60.0, 10.0));
    d.line("0", (0.0, -10.0), (60.0, -10.0));
    d.arc("0", (0.0, 0.0), 10.0, 90.0, 270.0, false);
    out.push((
        "librecad_slot_shuffled_r12.dxf",
        d.finish(),
        part(shape(s, vec![]), &[]),
    ));

    // LibreCAD's R2000: handles and subclass markers; a flange with six bolt holes.
    let mut d = Dxf::new("AC1015", true, true).var("$INSUNITS", 70, "4");
    d.circle("0", (0.0, 0.0), 50.0);
    d.circle("0", (0.0, 0.0), 15.0);
    let mut holes = vec![circle((0.0, 0.0), 15.0)];
    for k in 0..6 {
        let a = (60.0 * k as f64).to_radians();
        let c = (35.0 * a.cos(), 35.0 * a.sin());
        d.circle("0", c, 5.0);
        holes.push(circle(c, 5.0));
    }
    out.push((
        "librecad_flange_r2000.dxf",
        d.finish(),
        part(shape(circle((0.0, 0.0), 50.0), holes), &[]),
    ));

    // ---- ezdxf: R2010 (AC1024), LWPOLYLINE with bulges, SPLINE with knots and weights.
    let mut d = Dxf::new("AC1024", true, true).var("$INSUNITS", 70, "4");
    d.lwpolyline("0", &plate_vertices(), true);
    d.lwpolyline("0", &[(50.0, 30.0, 1.0), (70.0, 30.0, 1.0)], true);
    out.push((
        "ezdxf_lwpolyline_bulges.dxf",
        d.finish(),
        part(shape(plate(), vec![circle((60.0, 30.0), 10.0)]), &[]),
    ));

    // Not flagged closed, the last vertex repeating the first (a common habit).
    let mut v = plate_vertices();
    v.push(v[0]);
    let mut d = Dxf::new("AC1024", true, true);
    d.lwpolyline("0", &v, false);
    out.push((
        "ezdxf_lwpolyline_closed_by_vertex.dxf",
        d.finish(),
        part(shape(plate(), vec![]), &[]),
    ));

    let sp = wavy_spline(40.0);
    let mut d = Dxf::new("AC1024", true, true).var("$INSUNITS", 70, "4");
    d.entities_of("0", std::slice::from_ref(&sp));
    out.push((
        "ezdxf_spline_clamped_multispan.dxf",
        d.finish(),
        part(shape(vec![sp], vec![]), &[]),
    ));

    // The rational NURBS circle of degree 2 (nine control points, weights √2/2).
    let s2 = std::f64::consts::FRAC_1_SQRT_2;
    let r = 25.0;
    let ctrl: Vec<(f64, f64)> = [
        (1., 0.),
        (1., 1.),
        (0., 1.),
        (-1., 1.),
        (-1., 0.),
        (-1., -1.),
        (0., -1.),
        (1., -1.),
        (1., 0.),
    ]
    .iter()
    .map(|&(x, y)| (r * x, r * y))
    .collect();
    let w = vec![1., s2, 1., s2, 1., s2, 1., s2, 1.];
    let knots = vec![0., 0., 0., 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1., 1., 1.];
    let mut d = Dxf::new("AC1024", true, true);
    d.spline("0", 2, &knots, &ctrl, &w, 8 | 1);
    d.circle("0", (0.0, 0.0), 40.0);
    out.push((
        "ezdxf_rational_spline_hole.dxf",
        d.finish(),
        part(
            shape(circle((0.0, 0.0), 40.0), vec![circle((0.0, 0.0), 25.0)]),
            &[],
        ),
    ));

    let mut d = Dxf::new("AC1024", true, true);
    d.ellipse(
        "0",
        (0.0, 0.0),
        (60.0, 0.0),
        0.5,
        0.0,
        std::f64::consts::TAU,
    );
    let u = (10.0 * 0.6f64.cos(), 10.0 * 0.6f64.sin());
    d.ellipse("0", (20.0, 0.0), u, 0.4, 0.0, std::f64::consts::TAU);
    out.push((
        "ezdxf_ellipses.dxf",
        d.finish(),
        part(
            shape(
                vec![Seg::Ellipse((0.0, 0.0), (60.0, 0.0), 0.5, 0.0, 0.0)],
                vec![vec![Seg::Ellipse((20.0, 0.0), u, 0.4, 0.0, 0.0)]],
            ),
            &[],
        ),
    ));

    // A loop of a LINE, an ARC, a SPLINE and half an ELLIPSE.
    let mixed = vec![
        Seg::Line((0.0, 0.0), (80.0, 0.0)),
        Seg::Arc((80.0, 20.0), 20.0, 270.0, 90.0),
        Seg::Spline(
            3,
            vec![0., 0., 0., 0., 1., 1., 1., 1.],
            vec![(80.0, 40.0), (60.0, 60.0), (30.0, 20.0), (0.0, 40.0)],
            vec![1.0; 4],
        ),
        Seg::Ellipse((0.0, 20.0), (0.0, 20.0), 0.5, 0.0, std::f64::consts::PI),
    ];
    let mut d = Dxf::new("AC1024", true, true);
    d.entities_of("0", &mixed);
    out.push((
        "ezdxf_mixed_loop.dxf",
        d.finish(),
        part(shape(mixed, vec![]), &[]),
    ));

    // ---- SolidWorks: SPLINEs fitted to a tolerance (gaps at the joints), $INSUNITS,
    // layers "0" and "Defpoints", eight decimals.
    let blob = bezier_blob(16, 100.0, 0.08);
    for (name, gap) in [
        ("solidworks_panel_gaps_3e-7.dxf", 3.4e-7),
        ("solidworks_panel_gaps_1e-4.dxf", 1.3e-4),
    ] {
        let mut d = Dxf::new("AC1015", true, true).var("$INSUNITS", 70, "4");
        d.decimals = Some(8);
        d.crlf = true;
        d.entities_of("0", &with_gaps(&blob, gap));
        d.circle("0", (0.0, 0.0), 20.0);
        d.point("Defpoints", (0.0, 0.0));
        out.push((
            name,
            d.finish(),
            Expect::Part {
                shape: shape(blob.clone(), vec![circle((0.0, 0.0), 20.0)]),
                area: 1e-5,
                width: 2.0 * gap + 3e-6,
                warns: &["closed 16 gaps", "1 POINT"],
                opts: ReadOptions::default(),
            },
        ));
    }

    // The part in a block, inserted once, moved and turned; a SPLINE hole in it.
    let mut d = Dxf::new("AC1015", true, true).var("$INSUNITS", 70, "4");
    d.block("PART-1", (10.0, 5.0));
    d.entities_of("0", &plate());
    d.entities_of("0", &slot(40.0, 80.0, 40.0, 6.0));
    d.end_block();
    d.insert("0", "PART-1", (200.0, 100.0), (1.0, 1.0), 30.0);
    let m = |p: (f64, f64)| {
        let (s, c) = 30f64.to_radians().sin_cos();
        let (x, y) = (p.0 - 10.0, p.1 - 5.0);
        (200.0 + c * x - s * y, 100.0 + s * x + c * y)
    };
    let moved = |l: Vec<Seg>| -> Vec<Seg> {
        l.into_iter()
            .map(|s| match s {
                Seg::Line(a, b) => Seg::Line(m(a), m(b)),
                Seg::Arc(c, r, a0, a1) => Seg::Arc(m(c), r, a0 + 30.0, a1 + 30.0),
                other => other,
            })
            .collect()
    };
    out.push((
        "solidworks_block_insert.dxf",
        d.finish(),
        part(
            shape(moved(plate()), vec![moved(slot(40.0, 80.0, 40.0, 6.0))]),
            &[],
        ),
    ));

    // A mirrored insert (x scale −2, y scale 2): the block drawn twice as large, flipped.
    let mut d = Dxf::new("AC1015", true, true);
    d.block("TAB", (0.0, 0.0));
    d.entities_of("0", &slot(0.0, 30.0, 0.0, 10.0));
    d.end_block();
    d.insert("0", "TAB", (0.0, 0.0), (-2.0, 2.0), 0.0);
    out.push((
        "solidworks_mirrored_insert.dxf",
        d.finish(),
        part(shape(slot(-60.0, 0.0, 0.0, 20.0), vec![]), &[]),
    ));

    // The part on "0", a centre line on CENTER, dimension points on Defpoints.
    let mut d = Dxf::new("AC1015", true, true).var("$INSUNITS", 70, "4");
    d.entities_of("0", &plate());
    d.line("CENTER", (60.0, -5.0), (60.0, 85.0));
    d.point("Defpoints", (0.0, 0.0))
        .point("Defpoints", (120.0, 0.0));
    d.text("0", (10.0, 90.0), "PLATE 120x80");
    out.push((
        "solidworks_layers_defpoints.dxf",
        d.finish(),
        part(
            shape(plate(), vec![]),
            &[
                "LINE 28, open between (60, -5) and (60, 85)",
                "2 POINT",
                "1 TEXT",
            ],
        ),
    ));

    // Inches: $INSUNITS 1, $MEASUREMENT 0; read in mm, every length × 25.4.
    let inch = |l: Vec<Seg>, k: f64| -> Vec<Seg> {
        l.into_iter()
            .map(|s| match s {
                Seg::Line(a, b) => Seg::Line((a.0 * k, a.1 * k), (b.0 * k, b.1 * k)),
                Seg::Arc(c, r, a0, a1) => Seg::Arc((c.0 * k, c.1 * k), r * k, a0, a1),
                other => other,
            })
            .collect()
    };
    let mut d = Dxf::new("AC1015", true, true)
        .var("$INSUNITS", 70, "1")
        .var("$MEASUREMENT", 70, "0");
    d.entities_of("0", &rounded_rect(0.0, 0.0, 4.0, 3.0, 0.25));
    d.circle("0", (1.0, 1.5), 0.25);
    out.push((
        "solidworks_inches.dxf",
        d.finish(),
        Expect::Part {
            shape: shape(
                inch(rounded_rect(0.0, 0.0, 4.0, 3.0, 0.25), 25.4),
                vec![inch(circle((1.0, 1.5), 0.25), 25.4)],
            ),
            area: 1e-7,
            width: 3e-6,
            warns: &[],
            opts: ReadOptions {
                units: Some("mm".into()),
                ..ReadOptions::default()
            },
        },
    ));

    // ---- AutoCAD: POLYLINE/VERTEX/SEQEND, ELLIPSE arcs, CIRCLE holes, mirrored ARCs.
    let mut d = Dxf::new("AC1009", true, false);
    d.polyline("0", &plate_vertices(), 1);
    d.circle("0", (60.0, 40.0), 12.0);
    out.push((
        "autocad_polyline_vertex_r12.dxf",
        d.finish(),
        part(shape(plate(), vec![circle((60.0, 40.0), 12.0)]), &[]),
    ));

    let tri = [(0.0, 0.0, 0.0), (90.0, 0.0, 0.0), (30.0, 60.0, 0.0)];
    let mut d = Dxf::new("AC1018", true, true);
    d.polyline("0", &tri, 1 | 8);
    out.push((
        "autocad_3d_polyline.dxf",
        d.finish(),
        part(
            shape(
                vec![
                    Seg::Line((0.0, 0.0), (90.0, 0.0)),
                    Seg::Line((90.0, 0.0), (30.0, 60.0)),
                    Seg::Line((30.0, 60.0), (0.0, 0.0)),
                ],
                vec![],
            ),
            &[],
        ),
    ));

    // A rectangle with half-elliptical ends: two LINEs and two ELLIPSE arcs.
    let pi = std::f64::consts::PI;
    let ends = vec![
        Seg::Line((0.0, -15.0), (80.0, -15.0)),
        Seg::Ellipse((80.0, 0.0), (0.0, -15.0), 0.6, 0.0, pi),
        Seg::Line((80.0, 15.0), (0.0, 15.0)),
        Seg::Ellipse((0.0, 0.0), (0.0, 15.0), 0.6, 0.0, pi),
    ];
    let mut d = Dxf::new("AC1018", true, true);
    d.crlf = true;
    d.entities_of("0", &ends);
    d.circle("0", (40.0, 0.0), 5.0);
    out.push((
        "autocad_ellipse_arcs_crlf.dxf",
        d.finish(),
        part(shape(ends, vec![circle((40.0, 0.0), 5.0)]), &[]),
    ));

    // The slot with its arcs written mirrored (extrusion (0, 0, −1)), as AutoCAD writes
    // arcs after MIRROR.
    let mut d = Dxf::new("AC1018", true, true);
    d.line("0", (0.0, -10.0), (60.0, -10.0));
    d.arc("0", (60.0, 0.0), 10.0, 270.0, 90.0, true);
    d.line("0", (60.0, 10.0), (0.0, 10.0));
    d.arc("0", (0.0, 0.0), 10.0, 90.0, 270.0, true);
    out.push((
        "autocad_mirrored_arcs.dxf",
        d.finish(),
        part(shape(slot(0.0, 60.0, 0.0, 10.0), vec![]), &[]),
    ));

    // ---- Refused.
    let text = Dxf::r12().var("$INSUNITS", 70, "4").finish();
    let cut = text[..text.find("ENDSEC").unwrap()]
        .trim_end_matches("  0\n")
        .to_string();
    out.push((
        "refused_truncated_header.dxf",
        cut,
        Expect::Refused("not a valid DXF drawing: the file ends at line 12 inside the HEADER section begun at line 1, which has no 0/ENDSEC, and without the 0/EOF that ends a DXF file (truncated?)"),
    ));

    let mut d = Dxf::new("AC1015", true, true);
    d.line("0", (0.0, 0.0), (50.0, 0.0))
        .line("0", (50.0, 0.0), (50.0, 30.0));
    d.lwpolyline(
        "0",
        &[(60.0, 0.0, 0.0), (90.0, 0.0, 0.4), (90.0, 30.0, 0.0)],
        false,
    );
    out.push((
        "refused_no_closed_outline.dxf",
        d.finish(),
        Expect::Refused("the drawing has no closed outline (open, so not an outline: the chain of LINE 20, LINE 21, open between (0, 0) and (50, 30); LWPOLYLINE 22, open between (60, 0) and (90, 30)"),
    ));

    let mut d = Dxf::new("AC1015", true, true);
    d.fit_spline("0", &[(0.0, 0.0), (10.0, 5.0), (20.0, 0.0), (0.0, 0.0)]);
    out.push((
        "refused_fit_point_spline.dxf",
        d.finish(),
        Expect::Refused("SPLINE 20: a spline given by fit points alone is not supported"),
    ));

    let mut d = Dxf::new("AC1015", true, true);
    d.entities_of("0", &with_gaps(&bezier_blob(8, 50.0, 0.1), 0.02));
    out.push((
        "refused_gaps_too_wide.dxf",
        d.finish(),
        Expect::Refused("a --join-tolerance of 2.1e-2 would join them"),
    ));
    out
}

#[test]
fn the_corpus_reads_as_its_programs_mean() {
    let dir = format!("{}/tests/data/corpus/dxf", env!("CARGO_MANIFEST_DIR"));
    let cases = corpus();
    assert!(cases.len() >= 20, "{} files", cases.len());
    if std::env::var_os("GRASPFN_WRITE_SAMPLES").is_some() {
        std::fs::create_dir_all(&dir).unwrap();
        for (name, text, _) in &cases {
            std::fs::write(format!("{dir}/{name}"), text).unwrap();
        }
    }
    for (name, text, expect) in cases {
        let path = format!("{dir}/{name}");
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(
            committed == text,
            "{name}: not what the generator writes (GRASPFN_WRITE_SAMPLES=1)"
        );
        match expect {
            Expect::Part {
                shape,
                area,
                width,
                warns,
                opts,
            } => {
                let l =
                    read::read_file_with(&path, &opts).unwrap_or_else(|e| panic!("{name}: {e}"));
                assert_eq!(l.part.holes.len(), shape.holes.len(), "{name}: holes");
                dxf_common::assert_matches(&l.part, &Truth::of(&shape), area, width, name);
                let w = l.warnings.join("\n");
                for x in warns {
                    assert!(w.contains(x), "{name}: warnings without '{x}': {w}");
                }
            }
            Expect::Refused(msg) => {
                let e = read::read_file_with(&path, &ReadOptions::default())
                    .err()
                    .unwrap_or_else(|| panic!("{name}: read, but must be refused"))
                    .to_string();
                assert!(e.contains(msg), "{name}: {e}");
            }
        }
    }
}
