//! The SVG corpus (issue 12): drawings of our own making under `tests/data/corpus/svg/`
//! (written by `generate.py` there) that imitate the habits of the programs that write
//! them: Inkscape (its namespaces, layers with transforms, `style` attributes, relative
//! commands, arcs), Illustrator (the `<?xml` prolog and DOCTYPE, CDATA style sheets with
//! classes, basic shapes), font outlines (quadratic curves, counters, subpaths closed by
//! the next `M` alone), icon sets (`viewBox="0 0 24 24"`, many subpaths, a transparent
//! bounding box, strokes), transforms of every kind, and CAD exports whose ends miss by
//! rounding.
//!
//! Each file is read as the part a user would expect, checked against the independent
//! reading of `svg_oracle` (every curve flattened densely, the part chosen by the
//! README's rule): the area to `1e-5` relative, each diameter extremum's value against
//! the flat part's width at its angle to `1e-5` of the size, and the largest and
//! smallest width over 20 000 angles against the largest and smallest extremum (the
//! flattening's sagitta is below `1e-6` of a radius). Files that must be refused are
//! asserted refused, with their message.

mod svg_oracle;

use graspfn::analyze;
use graspfn::read::{self, ReadOptions};
use std::f64::consts::PI;

fn path(name: &str) -> String {
    format!(
        "{}/tests/data/corpus/svg/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// What a file is expected to give: the number of holes of its part and a warning the
/// reader must give (empty for none required).
const READ: &[(&str, usize, &str)] = &[
    ("inkscape_plate_holes.svg", 3, ""),
    ("inkscape_relative_commands.svg", 0, ""),
    ("inkscape_slot_arcs.svg", 1, ""),
    ("inkscape_px_to_mm_scale.svg", 1, ""),
    (
        "inkscape_filled_logo_no_z.svg",
        0,
        "joined the ends of 1 subpath",
    ),
    (
        "inkscape_cut_and_construction.svg",
        0,
        "open subpaths and lines bound nothing",
    ),
    ("inkscape_circle_as_arcs.svg", 0, ""),
    ("inkscape_rounded_rects.svg", 1, ""),
    ("inkscape_gear_evenodd.svg", 1, ""),
    ("inkscape_compact_numbers.svg", 1, "outside it is not read"),
    ("inkscape_nested_transforms.svg", 0, ""),
    ("inkscape_hidden_layer.svg", 0, ""),
    ("illustrator_polygon_classes.svg", 1, ""),
    (
        "illustrator_cut_lines_cdata.svg",
        0,
        "open subpaths and lines bound nothing",
    ),
    ("illustrator_ellipse_rotated.svg", 0, ""),
    ("illustrator_rect_rotate.svg", 0, ""),
    ("illustrator_compound_path.svg", 2, ""),
    (
        "illustrator_filled_polyline.svg",
        0,
        "filled but open (no Z)",
    ),
    ("illustrator_circles_in_rect.svg", 3, ""),
    ("illustrator_entities_doctype.svg", 0, ""),
    ("illustrator_style_attrs_mixed.svg", 1, ""),
    ("glyph_O.svg", 1, ""),
    ("glyph_A_no_z.svg", 1, ""),
    ("glyph_smooth_T.svg", 0, ""),
    ("glyph_B_two_counters.svg", 2, ""),
    ("glyph_evenodd_attr.svg", 1, ""),
    ("glyph_font_units_flipped.svg", 0, ""),
    ("glyph_o_no_z_gap.svg", 0, "filled but open (no Z)"),
    ("icon_material_bbox.svg", 2, "neither filled nor stroked"),
    (
        "icon_feather_strokes.svg",
        0,
        "open subpaths and lines bound nothing",
    ),
    ("icon_grid_subpaths.svg", 9, ""),
    ("icon_heart_arcs.svg", 0, ""),
    ("icon_ring_evenodd.svg", 1, ""),
    ("icon_simple_icons_no_z.svg", 1, "filled but open (no Z)"),
    ("icon_bootstrap_16.svg", 1, ""),
    ("icon_compact_arc_flags.svg", 0, ""),
    ("transform_matrix_shear.svg", 0, ""),
    ("transform_rotate_about.svg", 0, ""),
    ("transform_scale_circle.svg", 0, ""),
    ("transform_skew_x.svg", 0, ""),
    ("transform_skew_y.svg", 0, ""),
    ("transform_chain.svg", 0, ""),
    ("transform_mirror.svg", 0, ""),
    ("cad_gap_rounding.svg", 0, "joined the ends of 1 subpath"),
    ("cad_gap_too_big.svg", 0, "--join-tolerance"),
    (
        "cad_per_entity_paths.svg",
        1,
        "open subpaths and lines bound nothing",
    ),
];

/// Files refused, and the start of their message (after the file's name).
const REFUSED: &[(&str, &str)] = &[
    ("refused_viewport_unit.svg", "rect#r: x '10vw' is in vw, a unit relative to the viewport, which a part does not have"),
    ("refused_only_open.svg", "the drawing has no closed outline (open, so not an outline: line#b (a line); path#a, whose ends are 1.131371e1 apart)"),
    ("refused_nested_svg.svg", "svg#inner: an <svg> inside the drawing is not supported"),
    ("refused_guide_across_gear.svg", "path#gear command 6 (L): the hole meets the outline at circle#guide (if one of circle#guide, path#gear is a guide"),
    ("refused_negative_rx.svg", "rect#r: rx is negative"),
];

#[test]
fn every_corpus_file_is_read_as_the_oracle_reads_it() {
    let mut failures = Vec::new();
    for &(name, holes, warning) in READ {
        let text = std::fs::read_to_string(path(name)).unwrap();
        let l = match read::read_file_with(&path(name), &ReadOptions::default()) {
            Ok(l) => l,
            Err(e) => {
                failures.push(format!("{name}: refused: {e}"));
                continue;
            }
        };
        let w = l.warnings.join("\n");
        if !w.contains(warning) {
            failures.push(format!("{name}: no warning '{warning}' in: {w}"));
        }
        if l.part.holes.len() != holes {
            failures.push(format!(
                "{name}: {} holes, expected {holes}",
                l.part.holes.len()
            ));
        }
        let a = analyze(&l.part).unwrap_or_else(|e| panic!("{name}: {e}"));
        let o = svg_oracle::part(&text, graspfn::tolerance::JOIN_DRAWING_REL);
        if o.holes != holes {
            failures.push(format!(
                "{name}: the oracle has {} holes, expected {holes}",
                o.holes
            ));
        }
        if (a.area - o.area).abs() > 1e-5 * o.area {
            failures.push(format!(
                "{name}: area {} but the oracle's is {}",
                a.area, o.area
            ));
        }
        let size = a.tolerance.size;
        let mut worst: f64 = 0.0;
        for e in &a.diameter.extrema {
            worst = worst.max((svg_oracle::width(&o.outline, e.angle) - e.value).abs());
        }
        // Ramps (a disc's constant width) are values of d as extrema are.
        let values: Vec<f64> = a
            .diameter
            .extrema
            .iter()
            .map(|e| e.value)
            .chain(a.diameter.ramps.iter().map(|r| r.value))
            .collect();
        for r in &a.diameter.ramps {
            for t in [r.from, (r.from + r.to) / 2.0, r.to] {
                worst = worst.max((svg_oracle::width(&o.outline, t) - r.value).abs());
            }
        }
        // No width of the flat part (whose points lie on the curves) above the largest
        // extremum or below the smallest: the minima of polygons are kinks, which a
        // grid of angles finds only to its step, so the check is one-sided.
        let n = 20_000;
        let ws: Vec<f64> = (0..n)
            .map(|i| svg_oracle::width(&o.outline, PI * i as f64 / n as f64))
            .collect();
        let omax = ws.iter().copied().fold(f64::MIN, f64::max);
        let omin = ws.iter().copied().fold(f64::MAX, f64::min);
        let gmax = values.iter().copied().fold(f64::MIN, f64::max);
        let gmin = values.iter().copied().fold(f64::MAX, f64::min);
        worst = worst.max(omax - gmax).max(gmin - omin);
        if worst > 1e-5 * size {
            failures.push(format!(
                "{name}: the diameter extrema differ from the oracle's widths by {worst:e} (size {size})"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn corpus_files_that_must_be_refused_are_refused_with_their_message() {
    for &(name, message) in REFUSED {
        let e = read::read_file_with(&path(name), &ReadOptions::default())
            .map(|_| ())
            .unwrap_err();
        assert!(e.error.to_string().starts_with(message), "{name}: {e}");
    }
    // The gear's message suggests --element, and --element gear reads it.
    let name = "refused_guide_across_gear.svg";
    let e = read::read_file_with(&path(name), &ReadOptions::default())
        .map(|_| ())
        .unwrap_err();
    assert!(
        e.to_string().contains("choose the part with --element ID"),
        "{e}"
    );
    let opts = ReadOptions {
        element: Some("gear".into()),
        ..ReadOptions::default()
    };
    let l = read::read_file_with(&path(name), &opts).unwrap();
    let text = std::fs::read_to_string(path(name)).unwrap();
    let o = svg_oracle::part(&text.replace("<circle", "<circle display=\"none\""), 1e-6);
    assert!((analyze(&l.part).unwrap().area - o.area).abs() < 1e-9 * o.area);
}

/// Each of the corpus's files is named in one of the tables: none is left unchecked.
#[test]
fn the_tables_name_every_corpus_file() {
    let dir = std::fs::read_dir(path("")).unwrap();
    let mut names: Vec<String> = dir
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".svg"))
        .collect();
    names.sort();
    for n in &names {
        assert!(
            READ.iter().any(|r| r.0 == n) || REFUSED.iter().any(|r| r.0 == n),
            "{n} is in no table"
        );
    }
    assert!(names.len() >= 40, "{} files", names.len());
}
