//! The SVG document: its XML walked element by element (groups, transforms, what is
//! not drawn), the view box and its units, and the outlines of every drawn element
//! handed to the choice of the part.

use crate::error::PartError;
use crate::part::ARC_LIMIT;
use crate::read::drawing::{self, is_degenerate, transform_arc, Curve, Outline};
use crate::read::input::{Loaded, ReadOptions};
use crate::read::svg::attribute::{absolute_mm, name_of, one_line, short, unit_name};
use crate::read::svg::path::{Local, Sub};
use crate::read::svg::shape::shape;
use kurbo::Affine;
use roxmltree::{Document, Node, NodeId, ParsingOptions};
use std::str::FromStr;
use svgtypes::{Length, Transform, ViewBox};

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

/// What the walk found.
struct Found {
    outlines: Vec<drawing::Outline>,
    /// For each outline, the element it came from.
    sources: Vec<NodeId>,
    /// Open subpaths: name and the gap between their ends.
    open: Vec<String>,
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
    let mut found = Found {
        outlines: vec![],
        sources: vec![],
        open: vec![],
        warnings: vec![],
        count: 0,
    };
    walk(&doc, root, flip, &mut found)?;
    warnings.append(&mut found.warnings);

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
            let c: Vec<usize> = (0..found.outlines.len())
                .filter(|&i| {
                    doc.get_node(found.sources[i])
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
    let open: Vec<&str> = found.open.iter().map(String::as_str).collect();
    if found.outlines.is_empty() {
        let mut msg = "the drawing has no closed outline".to_string();
        if !found.open.is_empty() {
            msg.push_str(&format!(
                " (open, so not an outline: {})",
                drawing::list_at_most(&open, 5, "; ")
            ));
        }
        return Err(PartError::new("", msg));
    }
    if !found.open.is_empty() {
        warnings.push(format!(
            "open subpaths and lines bound nothing, so are not read: {}",
            drawing::list_at_most(&open, 5, "; ")
        ));
    }
    let asm = drawing::assemble(found.outlines, candidates.as_deref(), "--element ID")?;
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
        let size = |key: &str| -> Result<Option<Length>, PartError> {
            match root.attribute(key) {
                None => Ok(None),
                Some(s) => {
                    let l = Length::from_str(s.trim()).map_err(|e| {
                        PartError::new(&place, format!("bad {key} '{}': {e}", short(s)))
                    })?;
                    Ok(Some(l).filter(|l| l.number.is_finite() && l.number > 0.0))
                }
            }
        };
        let (w, h) = (size("width")?, size("height")?);
        let abs = |l: &Length| absolute_mm(l.unit).map(|mm| (l.number * mm, l.unit));
        let mut warnings = vec![];
        // mm per user unit, from the width (or the height), and the width's own unit.
        let phys = match vb {
            Some(v) => {
                let sx = w.as_ref().and_then(abs).map(|(mm, u)| (mm / v.w, u));
                let sy = h.as_ref().and_then(abs).map(|(mm, u)| (mm / v.h, u));
                if let (Some((x, _)), Some((y, _))) = (sx, sy) {
                    if (x - y).abs() > 1e-9 * x.max(y) {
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
            (None, Some(l)) => match absolute_mm(l.unit) {
                Some(mm) => l.number * mm * 96.0 / 25.4,
                None => 0.0,
            },
            (None, None) => 0.0,
        };
        let (mut units_name, mut unit_warning) = (None, None);
        if let Some((mm, u)) = phys {
            let (name, unit_mm) = unit_name(u);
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

pub fn hidden(n: &Node) -> bool {
    if n.attribute("display").map(str::trim) == Some("none") {
        return true;
    }
    n.attribute("style").is_some_and(|s| {
        s.split(';').any(|decl| {
            let mut kv = decl.splitn(2, ':');
            let k = kv.next().unwrap_or("").trim();
            let v = kv.next().unwrap_or("").trim();
            k == "display" && v.trim_end_matches("!important").trim() == "none"
        })
    })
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

/// Walks the drawn elements with their transforms, depth first, without recursion.
fn walk(doc: &Document, root: Node, flip: Affine, found: &mut Found) -> Result<(), PartError> {
    let mut stack: Vec<(Node, Affine, usize)> = vec![(root, flip * transform_of(doc, root)?, 0)];
    let mut skipped_use = Vec::new();
    while let Some((node, ctm, depth)) = stack.pop() {
        if depth > DEPTH_LIMIT {
            return Err(PartError::new(
                name_of(doc, node),
                format!("elements are nested more than {DEPTH_LIMIT} deep"),
            ));
        }
        let mut children: Vec<Node> = node.children().filter(is_svg).collect();
        children.reverse();
        for c in children {
            let tag = c.tag_name().name();
            if NOT_DRAWN.contains(&tag) || hidden(&c) {
                continue;
            }
            match tag {
                "g" | "a" | "switch" => {
                    let m = ctm * transform_of(doc, c)?;
                    stack.push((c, m, depth + 1));
                }
                "svg" => {
                    return Err(PartError::new(
                        name_of(doc, c),
                        "an <svg> inside the drawing is not supported (its viewBox would rescale it): move its content into a <g>",
                    ))
                }
                "use" => skipped_use.push(name_of(doc, c)),
                "path" | "rect" | "circle" | "ellipse" | "polygon" | "polyline" | "line" => {
                    let m = ctm * transform_of(doc, c)?;
                    let subs = shape(doc, c, &mut found.warnings)?;
                    add_subpaths(doc, c, subs, m, found)?;
                }
                _ => {}
            }
        }
    }
    if !skipped_use.is_empty() {
        found.warnings.push(format!(
            "<use> elements are not followed, so not read: {}",
            skipped_use.join(", ")
        ));
    }
    Ok(())
}

/// The subpaths of a shape, transformed into the part's frame and sorted into closed
/// outlines and open subpaths.
fn add_subpaths(
    doc: &Document,
    node: Node,
    subs: Vec<Sub>,
    m: Affine,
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
        let closed = sub.closed || drawing::closes_at(&curves, m * sub.start, m * sub.end);
        if closed {
            found.outlines.push(Outline::new(sub_name, curves));
            found.sources.push(node.id());
        } else {
            let gap = (m * sub.start - m * sub.end).hypot();
            found.open.push(if node.tag_name().name() == "line" {
                format!("{sub_name} (a line)")
            } else {
                format!("{sub_name}, whose ends are {gap:.6e} apart")
            });
        }
    }
    Ok(())
}
