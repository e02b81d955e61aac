//! The SVG document: its XML walked element by element (groups, transforms, what is
//! not drawn), the view box and its units, and the outlines of every drawn element
//! handed to the choice of the part.

use crate::error::PartError;
use crate::geom::bounding_box;
use crate::part::ARC_LIMIT;
use crate::read::drawing::{self, is_degenerate, transform_arc, Curve, Outline};
use crate::read::input::{Loaded, ReadOptions};
use crate::read::svg::attribute::{name_of, one_line, short};
use crate::read::svg::close::{Closures, Drawn};
use crate::read::svg::css::StyleSheet;
use crate::read::svg::length::{Length, Unit};
use crate::read::svg::path::{Local, Sub};
use crate::read::svg::shape::shape;
use crate::read::svg::style::{self, Fill};
use crate::read::units;
use kurbo::Affine;
use roxmltree::{Document, Node, NodeId, ParsingOptions};
use std::str::FromStr;
use svgtypes::{Transform, ViewBox};

const SVG_NS: &str = "http://www.w3.org/2000/svg";

/// Elements more deeply nested than this are refused.
pub const DEPTH_LIMIT: usize = 1024;

/// Elements whose content is not drawn where it stands.
const NOT_DRAWN: &[&str] = &[
    "defs",
    "symbol",
    "clipPath",
    "mask",
    "marker",
    "pattern",
    "linearGradient",
    "radialGradient",
    "filter",
    "text",
    "foreignObject",
    "style",
    "script",
    "title",
    "desc",
    "metadata",
    "image",
];

/// Relative difference under which the width and the height scale the viewBox alike:
/// programs write the three to six or so digits, so `width="210mm"` over a viewBox
/// `210.0000006` wide is the same scale written twice, not two scales.
const SAME_SCALE_REL: f64 = 1e-6;

/// What the walk found.
struct Found {
    /// Every drawn subpath with a piece, and the element it came from.
    drawn: Vec<(Drawn, NodeId)>,
    warnings: Vec<String>,
    count: usize,
}

/// Reads an SVG drawing.
pub fn parse(bytes: &[u8], default_name: &str, opts: &ReadOptions) -> Result<Loaded, PartError> {
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let text = std::str::from_utf8(bytes).map_err(|e| {
        PartError::new(
            "",
            format!(
                "not an SVG drawing: not UTF-8 text (byte {} is not)",
                e.valid_up_to()
            ),
        )
    })?;
    let options = ParsingOptions {
        allow_dtd: true,
        nodes_limit: 4_000_000,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, options).map_err(|e| {
        let what = if matches!(e, roxmltree::Error::UnexpectedEndOfStream) {
            "the XML ends too early (truncated?)".to_string()
        } else {
            let m = e.to_string();
            let m = m.rsplit_once(" at ").map_or(m.as_str(), |(a, _)| a);
            format!("not valid XML: {}", one_line(m))
        };
        let pos = e.pos();
        PartError::new(format!("line {}, column {}", pos.row, pos.col), what)
    })?;
    let root = doc.root_element();
    if root.tag_name().name() != "svg" {
        return Err(PartError::new(
            "",
            format!(
                "not an SVG drawing: the root element is <{}>, not <svg>",
                root.tag_name().name()
            ),
        ));
    }
    let view = View::of(&doc, root)?;
    let mut warnings = view.warnings.clone();

    let flip = Affine::new([1.0, 0.0, 0.0, -1.0, 0.0, view.bottom]);
    let sheet = StyleSheet::of(&doc);
    if !sheet.unsupported.is_empty() {
        let names: Vec<&str> = sheet.unsupported.iter().map(String::as_str).collect();
        warnings.push(format!(
            "style sheet rules not read (only selectors of types, classes and ids are): {}; fill, stroke and display are taken without them",
            drawing::list_at_most(&names, 5, ", ")
        ));
    }
    let mut found = Found {
        drawn: vec![],
        warnings: vec![],
        count: 0,
    };
    walk(&doc, root, flip, &sheet, &mut found)?;
    warnings.append(&mut found.warnings);

    // The drawing's size, and the join tolerance relative to it.
    let (lo, hi) = bounding_box(
        found
            .drawn
            .iter()
            .flat_map(|(d, _)| d.curves.iter().flat_map(|c| c.arc.sample(4))),
    );
    let size = if found.drawn.is_empty() {
        0.0
    } else {
        (hi - lo).hypot()
    };
    let joining = drawing::JoinTolerance::new(opts, size, view.mm_per_user)?;
    let mut closures = Closures::default();
    let mut outlines = Vec::new();
    let mut sources = Vec::new();
    for (d, node) in found.drawn {
        let name = d.name.clone();
        if let Some(curves) = closures.close(d, &joining) {
            outlines.push(Outline::new(name, curves));
            sources.push(node);
        }
    }
    warnings.extend(closures.warnings(&joining, !outlines.is_empty()));

    let candidates: Option<Vec<usize>> = match &opts.element {
        None => None,
        Some(id) => {
            let Some(target) = doc
                .descendants()
                .find(|n| n.is_element() && n.attribute("id") == Some(id.as_str()))
            else {
                return Err(PartError::new(
                    "--element",
                    format!("the drawing has no element with id '{id}'"),
                ));
            };
            let c: Vec<usize> = (0..outlines.len())
                .filter(|&i| {
                    doc.get_node(sources[i])
                        .is_some_and(|n| n.ancestors().any(|a| a.id() == target.id()))
                })
                .collect();
            if c.is_empty() {
                return Err(PartError::new(
                    name_of(&doc, target),
                    "has no closed outline that is drawn (chosen with --element)",
                ));
            }
            Some(c)
        }
    };
    if outlines.is_empty() {
        let open: Vec<&str> = closures.open.iter().map(String::as_str).collect();
        let mut msg = "the drawing has no closed outline".to_string();
        if !open.is_empty() {
            msg.push_str(&format!(
                " (open, so not an outline: {})",
                drawing::list_at_most(&open, 5, "; ")
            ));
        }
        return Err(PartError::new("", msg));
    }
    let (outlines, sources, candidates) =
        without_crossing(outlines, sources, candidates, &mut warnings);
    let element_of: Vec<(String, NodeId)> = outlines
        .iter()
        .zip(&sources)
        .map(|(o, &n)| (o.name.clone(), n))
        .collect();
    let asm = drawing::assemble(outlines, candidates.as_deref(), "--element ID")?;
    let hint = element_hint(&doc, &asm, &element_of, opts);
    let name = root
        .children()
        .find(|n| n.has_tag_name((SVG_NS, "title")) || n.has_tag_name("title"))
        .and_then(|n| n.text())
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(str::to_string)
        .unwrap_or_else(|| default_name.to_string());
    if let (None, Some(w)) = (&opts.units, &view.unit_warning) {
        warnings.push(w.clone());
    }
    drawing::finish(
        name,
        view.units_name.clone(),
        view.mm_per_user,
        asm,
        warnings,
        opts,
    )
    .map_err(|mut e| {
        if e.message.starts_with("the hole meets") {
            if let Some(h) = hint {
                e.message.push_str(&h);
            }
        }
        e
    })
}

/// With `--element`, the outlines of other elements that cross the chosen outline (the
/// largest of the element's) are not holes of it, which lie inside: a guide circle of a
/// text path across a gear's teeth, say. They are set aside with a warning; without
/// `--element` they stay, for validation to say where they meet (and [`element_hint`]
/// to suggest `--element`).
fn without_crossing(
    outlines: Vec<Outline>,
    sources: Vec<NodeId>,
    candidates: Option<Vec<usize>>,
    warnings: &mut Vec<String>,
) -> (Vec<Outline>, Vec<NodeId>, Option<Vec<usize>>) {
    let Some(c) = candidates else {
        return (outlines, sources, None);
    };
    let main = c
        .iter()
        .copied()
        .max_by(|&a, &b| {
            outlines[a]
                .sampled_area()
                .total_cmp(&outlines[b].sampled_area())
        })
        .expect("candidates are not empty");
    let crossing: Vec<usize> = (0..outlines.len())
        .filter(|i| !c.contains(i) && outlines[main].is_crossed_by(&outlines[*i]))
        .collect();
    if crossing.is_empty() {
        return (outlines, sources, Some(c));
    }
    let names: Vec<&str> = crossing
        .iter()
        .map(|&i| outlines[i].name.as_str())
        .collect();
    warnings.push(format!(
        "{} cross{} {}, the outline chosen with --element, so {} not a hole of it: not read",
        drawing::list_at_most(&names, 5, ", "),
        if names.len() == 1 { "es" } else { "" },
        outlines[main].name,
        if names.len() == 1 { "is" } else { "are" },
    ));
    let mut kept = (Vec::new(), Vec::new(), Vec::new());
    for (i, (o, n)) in outlines.into_iter().zip(sources).enumerate() {
        if crossing.contains(&i) {
            continue;
        }
        if c.contains(&i) {
            kept.2.push(kept.0.len());
        }
        kept.0.push(o);
        kept.1.push(n);
    }
    (kept.0, kept.1, Some(kept.2))
}

/// What to say when a hole of the part meets its outline or another hole, and the
/// hole is another element's: perhaps it is not a hole at all but a guide (a text
/// path's circle, a construction line made closed), and `--element` chooses the part.
fn element_hint(
    doc: &Document,
    asm: &drawing::Assembly,
    element_of: &[(String, NodeId)],
    opts: &ReadOptions,
) -> Option<String> {
    let node = |name: &str| {
        element_of
            .iter()
            .find(|(n, _)| n == name)
            .and_then(|&(_, id)| doc.get_node(id))
    };
    let main = node(&asm.outline.name)?;
    let mut involved = vec![main];
    for n in asm.holes.iter().filter_map(|h| node(&h.name)) {
        if !involved.iter().any(|m| m.id() == n.id()) {
            involved.push(n);
        }
    }
    if involved.len() < 2 {
        return None;
    }
    let names: Vec<String> = involved.iter().map(|&n| name_of(doc, n)).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    // The ids by which the part could be chosen: each element's, or its group's.
    let mut ids: Vec<&str> = Vec::new();
    for n in &involved {
        let id = n
            .ancestors()
            .filter(|a| a.is_element() && a.parent_element().is_some())
            .find_map(|a| a.attribute("id").filter(|id| !id.is_empty()));
        if let Some(id) = id.filter(|id| opts.element.as_deref() != Some(*id)) {
            if !ids.contains(&id) {
                ids.push(id);
            }
        }
    }
    let whose = drawing::list_at_most(&names, 4, ", ");
    let how = "which sets aside the other elements' outlines that cross it";
    Some(if ids.is_empty() {
        format!(
            " (if one of {whose} is a guide, not part of the part, give the part's element an id and choose it with --element ID, {how})"
        )
    } else {
        format!(
            " (if one of {whose} is a guide, not part of the part, choose the part with --element ID, {how}: {})",
            ids.join(", ")
        )
    })
}

/// The root element's view: where the bottom edge is, and how long a user unit is.
struct View {
    bottom: f64,
    mm_per_user: Option<f64>,
    units_name: Option<String>,
    unit_warning: Option<String>,
    warnings: Vec<String>,
}

impl View {
    fn of(doc: &Document, root: Node) -> Result<View, PartError> {
        let place = name_of(doc, root);
        let vb =
            match root.attribute("viewBox") {
                None => None,
                Some(s) => Some(ViewBox::from_str(s).map_err(|e| {
                    PartError::new(&place, format!("bad viewBox '{}': {e}", short(s)))
                })?),
            };
        if let Some(v) = vb {
            if ![v.x, v.y, v.w, v.h].iter().all(|x| x.is_finite()) {
                return Err(PartError::new(&place, "the viewBox is not finite"));
            }
        }
        // A root width or height relative to the viewport (`100%`) gives no size.
        let size = |key: &str| -> Result<Option<(f64, Unit)>, PartError> {
            match root.attribute(key) {
                None => Ok(None),
                Some(s) => {
                    let l = Length::from_str(s).map_err(|e| {
                        PartError::new(&place, format!("bad {key} '{}': {}", short(s), e.0))
                    })?;
                    Ok(Some((l.number, l.unit))
                        .filter(|(x, u)| x.is_finite() && *x > 0.0 && u.mm().is_some()))
                }
            }
        };
        let (w, h) = (size("width")?, size("height")?);
        let abs = |&(x, u): &(f64, Unit)| u.mm().map(|mm| (x * mm, u));
        let mut warnings = vec![];
        // mm per user unit, from the width (or the height), and the width's own unit.
        let phys = match vb {
            Some(v) => {
                let sx = w.as_ref().and_then(abs).map(|(mm, u)| (mm / v.w, u));
                let sy = h.as_ref().and_then(abs).map(|(mm, u)| (mm / v.h, u));
                if let (Some((x, _)), Some((y, _))) = (sx, sy) {
                    if (x - y).abs() > SAME_SCALE_REL * x.max(y) {
                        warnings.push(format!(
                            "the width and height scale the viewBox differently ({} and {} mm per user unit): lengths use the width's",
                            x, y
                        ));
                    }
                }
                sx.or(sy)
            }
            None => w
                .as_ref()
                .or(h.as_ref())
                .and_then(abs)
                .map(|(_, u)| (25.4 / 96.0, u)),
        };
        let bottom = match (vb, &h) {
            (Some(v), _) => v.y + v.h,
            (None, Some((x, u))) => x * u.px().unwrap_or(0.0),
            (None, None) => 0.0,
        };
        let (mut units_name, mut unit_warning) = (None, None);
        if let Some((mm, Unit::Absolute(name))) = phys {
            let unit_mm = units::mm_per_unit(name).unwrap_or(1.0);
            let factor = mm / unit_mm;
            if (factor - 1.0).abs() <= 1e-9 {
                units_name = Some(name.to_string());
            } else {
                unit_warning = Some(format!(
                    "one user unit of the drawing is {factor} {name}: lengths are in user units (--units {name} gives them in {name})"
                ));
            }
        }
        Ok(View {
            bottom,
            mm_per_user: phys.map(|p| p.0),
            units_name,
            unit_warning,
            warnings,
        })
    }
}

fn is_svg(n: &Node) -> bool {
    n.is_element() && matches!(n.tag_name().namespace(), None | Some(SVG_NS))
}

fn transform_of(doc: &Document, n: Node) -> Result<Affine, PartError> {
    let Some(s) = n.attribute("transform") else {
        return Ok(Affine::IDENTITY);
    };
    let t = Transform::from_str(s).map_err(|e| {
        PartError::new(
            name_of(doc, n),
            format!("bad transform '{}': {e}", short(s)),
        )
    })?;
    let m = Affine::new([t.a, t.b, t.c, t.d, t.e, t.f]);
    let det = m.determinant();
    if !m.as_coeffs().iter().all(|x| x.is_finite()) || !det.is_finite() || det == 0.0 {
        return Err(PartError::new(
            name_of(doc, n),
            format!(
                "the transform '{}' flattens the drawing (its determinant is {det})",
                short(s)
            ),
        ));
    }
    Ok(m)
}

/// An element still to walk: its node, transform, depth, inherited fill and stroke, and
/// whether it is visible.
type Walked<'a, 'i> = (Node<'a, 'i>, Affine, usize, (Fill, Fill), bool);

/// Walks the drawn elements with their transforms, depth first, without recursion.
fn walk(
    doc: &Document,
    root: Node,
    flip: Affine,
    sheet: &StyleSheet,
    found: &mut Found,
) -> Result<(), PartError> {
    let root_paint = (
        style::paint(sheet, root, "fill", Fill::Paint),
        style::paint(sheet, root, "stroke", Fill::None),
    );
    let root_visible = style::visible(sheet, root, true);
    let mut stack: Vec<Walked> = vec![(
        root,
        flip * transform_of(doc, root)?,
        0,
        root_paint,
        root_visible,
    )];
    let mut skipped_use = Vec::new();
    let mut warnings_switch = Vec::new();
    let mut invisible = Vec::new();
    while let Some((node, ctm, depth, (fill, stroke), visible)) = stack.pop() {
        if depth > DEPTH_LIMIT {
            return Err(PartError::new(
                name_of(doc, node),
                format!("elements are nested more than {DEPTH_LIMIT} deep"),
            ));
        }
        let mut children: Vec<Node> = node.children().filter(is_svg).collect();
        if node.tag_name().name() == "switch" && children.len() > 1 {
            // A renderer draws the first child whose conditions hold; graspfn does not
            // judge conditions, so it reads the first and says so.
            warnings_switch.push(name_of(doc, node));
            children.truncate(1);
        }
        children.reverse();
        for c in children {
            let tag = c.tag_name().name();
            if NOT_DRAWN.contains(&tag) || style::hidden(sheet, c) {
                continue;
            }
            // `visibility: hidden` draws nothing, inherited, though a child may be
            // visible again: an invisible element is read as unpainted.
            let visible = style::visible(sheet, c, visible);
            let painted = (
                style::paint(sheet, c, "fill", fill),
                style::paint(sheet, c, "stroke", stroke),
            );
            let (fill, stroke) = if visible {
                painted
            } else {
                (Fill::None, Fill::None)
            };
            match tag {
                "g" | "a" | "switch" => {
                    let m = ctm * transform_of(doc, c)?;
                    stack.push((c, m, depth + 1, painted, visible));
                }
                "svg" => {
                    return Err(PartError::new(
                        name_of(doc, c),
                        "an <svg> inside the drawing is not supported (its viewBox would rescale it): move its content into a <g>",
                    ))
                }
                "use" => skipped_use.push(name_of(doc, c)),
                "path" | "rect" | "circle" | "ellipse" | "polygon" | "polyline" | "line"
                    if fill == Fill::None && stroke == Fill::None =>
                {
                    invisible.push(name_of(doc, c));
                }
                "path" | "rect" | "circle" | "ellipse" | "polygon" | "polyline" | "line" => {
                    let m = ctm * transform_of(doc, c)?;
                    let subs = shape(doc, c, &mut found.warnings)?;
                    add_subpaths(doc, c, subs, m, fill == Fill::Paint, found)?;
                }
                _ => {}
            }
        }
    }
    if !invisible.is_empty() {
        let names: Vec<&str> = invisible.iter().map(String::as_str).collect();
        found.warnings.push(format!(
            "neither filled nor stroked (or hidden by visibility), so not drawn and not read: {}",
            drawing::list_at_most(&names, 5, ", ")
        ));
    }
    if !skipped_use.is_empty() {
        found.warnings.push(format!(
            "<use> elements are not followed, so not read: {}",
            skipped_use.join(", ")
        ));
    }
    if !warnings_switch.is_empty() {
        found.warnings.push(format!(
            "only the first child of a <switch> is read (its conditions are not judged): {}",
            warnings_switch.join(", ")
        ));
    }
    Ok(())
}

/// The subpaths of a shape, transformed into the part's frame, pieces that are single
/// points dropped.
fn add_subpaths(
    doc: &Document,
    node: Node,
    subs: Vec<Sub>,
    m: Affine,
    filled: bool,
    found: &mut Found,
) -> Result<(), PartError> {
    let name = name_of(doc, node);
    let many = subs.len() > 1;
    for (j, sub) in subs.into_iter().enumerate() {
        let sub_name = if many {
            format!("{name} subpath {j}")
        } else {
            name.clone()
        };
        let mut curves = Vec::with_capacity(sub.pieces.len());
        for (piece, place) in sub.pieces {
            let arcs = match piece {
                Local::Arc(a) => transform_arc(&a, m),
                Local::Ellipse(e, from, to) => {
                    e.transformed(m).to_arcs(Some(m * from), Some(m * to))
                }
            };
            for arc in arcs {
                if !is_degenerate(&arc) {
                    curves.push(Curve {
                        arc,
                        place: place.clone(),
                    });
                }
            }
        }
        found.count += curves.len();
        if found.count > ARC_LIMIT {
            return Err(PartError::new(
                name,
                format!("the drawing has more than {ARC_LIMIT} arcs, the limit"),
            ));
        }
        if curves.is_empty() {
            continue;
        }
        found.drawn.push((
            Drawn {
                name: sub_name,
                curves,
                closed: sub.closed,
                filled,
                line: node.tag_name().name() == "line",
            },
            node.id(),
        ));
    }
    Ok(())
}
