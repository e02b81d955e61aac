//! SVG drawings: the XML by `roxmltree`, path data, transforms, lengths and the view box
//! by `svgtypes`, and the geometry kept exact.
//!
//! * Path data with every command (`M L H V C S Q T A Z`, absolute and relative): lines
//!   stay segments, `Q`/`T` and `C`/`S` stay polynomial Bézier curves, and elliptical
//!   arcs (`A`) become exact rational quadratic arcs, or circular arcs where they are
//!   circles in the part's frame.
//! * The basic shapes `rect` (rounded corners: exact elliptical quarter arcs), `circle`,
//!   `ellipse`, `polygon`, and `polyline` where it closes on itself.
//! * `transform` on every element and group, composed exactly (an affine map of a
//!   Bézier curve is the curve of the mapped control points).
//! * The y axis turned up (the conventions, "Drawings"): the part is the drawing as seen
//!   on the screen, `y' = bottom − y` where `bottom` is the lower edge of the `viewBox`
//!   (else of the `height`, else 0).
//! * Which outline: `--element ID` (an element, or a group whose outlines are the
//!   candidates), else the closed outline of largest area; the closed outlines inside it
//!   are its holes; the others are named in a warning.
//! * Units: `width`/`height` with the `viewBox` say how long a user unit is.
//!
//! Not drawn, so not read: `defs`, `symbol`, `clipPath`, `mask`, `marker`, `pattern`,
//! text, and elements with `display: none`. `use` elements are not followed (a warning
//! says so); a nested `svg` element is refused.

use crate::curve::arc::{Arc, RationalBezier};
use crate::error::PartError;
use crate::geom::{Point, Vec2};
use crate::part::ARC_LIMIT;
use crate::read::drawing::{self, is_degenerate, transform_arc, Curve, Ellipse, Outline};
use crate::read::{units, Loaded, ReadOptions};
use kurbo::Affine;
use roxmltree::{Document, Node, NodeId, ParsingOptions};
use std::f64::consts::{FRAC_PI_2, TAU};
use std::str::FromStr;
use svgtypes::{Length, LengthUnit, PathParser, PathSegment, Transform, ViewBox};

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

/// A piece of a subpath in the element's own coordinates.
#[derive(Clone, Debug)]
enum Local {
    Arc(Arc),
    Ellipse(Ellipse, Point, Point),
}

/// A subpath in the element's coordinates: its pieces and their names.
#[derive(Clone, Debug, Default)]
struct Sub {
    pieces: Vec<(Local, String)>,
    start: Point,
    end: Point,
    closed: bool,
}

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

/// The length of an absolute unit in millimetres (a bare number is in px).
fn absolute_mm(u: LengthUnit) -> Option<f64> {
    match u {
        LengthUnit::Em | LengthUnit::Ex | LengthUnit::Percent => None,
        _ => Some(unit_name(u).1),
    }
}

fn unit_name(u: LengthUnit) -> (&'static str, f64) {
    let name = match u {
        LengthUnit::In => "in",
        LengthUnit::Cm => "cm",
        LengthUnit::Mm => "mm",
        LengthUnit::Pt => "pt",
        LengthUnit::Pc => "pc",
        _ => "px",
    };
    (name, units::mm_per_unit(name).unwrap_or(1.0))
}

/// Control characters shown as escapes, so that a message stays on one line.
fn one_line(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

fn short(s: &str) -> String {
    if s.chars().count() > 40 {
        format!("{}…", s.chars().take(40).collect::<String>())
    } else {
        s.to_string()
    }
}

/// How errors and warnings name an element: `path#outline`, or `path at line 12`.
fn name_of(doc: &Document, n: Node) -> String {
    let tag = n.tag_name().name();
    match n.attribute("id") {
        Some(id) if !id.is_empty() => format!("{tag}#{id}"),
        _ => format!("{tag} at line {}", doc.text_pos_at(n.range().start).row),
    }
}

fn is_svg(n: &Node) -> bool {
    n.is_element() && matches!(n.tag_name().namespace(), None | Some(SVG_NS))
}

fn hidden(n: &Node) -> bool {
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

/// A length attribute in user units (absolute units converted as CSS does: 96 px per
/// inch); `None` where the attribute is absent.
fn length(doc: &Document, n: Node, key: &str) -> Result<Option<f64>, PartError> {
    let Some(s) = n.attribute(key) else {
        return Ok(None);
    };
    let s = s.trim();
    if s == "auto" && (key == "rx" || key == "ry") {
        return Ok(None);
    }
    let l = Length::from_str(s)
        .map_err(|e| PartError::new(name_of(doc, n), format!("bad {key} '{}': {e}", short(s))))?;
    let Some(mm) = absolute_mm(l.unit) else {
        return Err(PartError::new(
            name_of(doc, n),
            format!(
                "{key} '{}': lengths relative to the font or the viewport are not supported",
                short(s)
            ),
        ));
    };
    let v = l.number * mm * 96.0 / 25.4;
    if !v.is_finite() {
        return Err(PartError::new(
            name_of(doc, n),
            format!("{key} '{}' is not a finite number", short(s)),
        ));
    }
    Ok(Some(v))
}

fn seg(from: Point, to: Point) -> Local {
    Local::Arc(Arc::Segment { from, to })
}

fn ellipse_piece(c: Point, rx: f64, ry: f64, t0: f64, dt: f64) -> Local {
    let e = Ellipse {
        c,
        u: Vec2::new(rx, 0.0),
        v: Vec2::new(0.0, ry),
        t0,
        dt,
    };
    Local::Ellipse(e, e.start(), e.end())
}

/// The subpaths of one shape element, in its own coordinates.
fn shape(doc: &Document, n: Node, warnings: &mut Vec<String>) -> Result<Vec<Sub>, PartError> {
    let name = name_of(doc, n);
    let num = |key: &str| length(doc, n, key).map(|v| v.unwrap_or(0.0));
    let closed = |pieces: Vec<(Local, String)>, p: Point| Sub {
        pieces,
        start: p,
        end: p,
        closed: true,
    };
    let negative = |key: &str, v: f64| -> Result<(), PartError> {
        if v < 0.0 {
            Err(PartError::new(&name, format!("{key} is negative")))
        } else {
            Ok(())
        }
    };
    match n.tag_name().name() {
        "path" => path(&name, n.attribute("d").unwrap_or("")),
        "rect" => {
            let (x, y, w, h) = (num("x")?, num("y")?, num("width")?, num("height")?);
            negative("width", w)?;
            negative("height", h)?;
            if w == 0.0 || h == 0.0 {
                warnings.push(format!("{name} has zero width or height, so is not drawn"));
                return Ok(vec![]);
            }
            let (rx, ry) = (length(doc, n, "rx")?, length(doc, n, "ry")?);
            let (rx, ry) = match (rx, ry) {
                (None, None) => (0.0, 0.0),
                (Some(r), None) | (None, Some(r)) => (r, r),
                (Some(a), Some(b)) => (a, b),
            };
            negative("rx", rx)?;
            negative("ry", ry)?;
            let (rx, ry) = (rx.min(w / 2.0), ry.min(h / 2.0));
            let p = |px: f64, py: f64| Point::new(px, py);
            let mut pieces = vec![];
            let sides = [
                ("top", p(x + rx, y), p(x + w - rx, y)),
                ("right", p(x + w, y + ry), p(x + w, y + h - ry)),
                ("bottom", p(x + w - rx, y + h), p(x + rx, y + h)),
                ("left", p(x, y + h - ry), p(x, y + ry)),
            ];
            let corners = [
                ("top-right", p(x + w - rx, y + ry)),
                ("bottom-right", p(x + w - rx, y + h - ry)),
                ("bottom-left", p(x + rx, y + h - ry)),
                ("top-left", p(x + rx, y + ry)),
            ];
            let round = rx > 0.0 && ry > 0.0;
            for k in 0..4 {
                let (side, a, b) = sides[k];
                pieces.push((seg(a, b), format!("{name} {side} side")));
                if round {
                    let (corner, c) = corners[k];
                    let t0 = -FRAC_PI_2 + k as f64 * FRAC_PI_2;
                    pieces.push((
                        ellipse_piece(c, rx, ry, t0, FRAC_PI_2),
                        format!("{name} {corner} corner"),
                    ));
                }
            }
            Ok(vec![closed(pieces, p(x + rx, y))])
        }
        "circle" | "ellipse" => {
            let (cx, cy) = (num("cx")?, num("cy")?);
            let (rx, ry) = if n.tag_name().name() == "circle" {
                let r = num("r")?;
                (r, r)
            } else {
                match (length(doc, n, "rx")?, length(doc, n, "ry")?) {
                    (None, None) => (0.0, 0.0),
                    (Some(r), None) | (None, Some(r)) => (r, r),
                    (Some(a), Some(b)) => (a, b),
                }
            };
            negative("the radius", rx.min(ry))?;
            if rx == 0.0 || ry == 0.0 {
                warnings.push(format!("{name} has a zero radius, so is not drawn"));
                return Ok(vec![]);
            }
            let piece = ellipse_piece(Point::new(cx, cy), rx, ry, 0.0, TAU);
            Ok(vec![closed(
                vec![(piece, name.clone())],
                Point::new(cx + rx, cy),
            )])
        }
        "polygon" | "polyline" => {
            let s = n.attribute("points").unwrap_or("");
            let nums = svgtypes::NumberListParser::from(s)
                .collect::<Result<Vec<f64>, _>>()
                .map_err(|e| PartError::new(&name, format!("bad points: {e}")))?;
            if nums.len() % 2 == 1 {
                return Err(PartError::new(
                    &name,
                    format!(
                        "{} numbers in 'points': x and y must come in pairs",
                        nums.len()
                    ),
                ));
            }
            let pts: Vec<Point> = nums.chunks(2).map(|c| Point::new(c[0], c[1])).collect();
            if pts.len() < 2 {
                return Ok(vec![]);
            }
            let is_polygon = n.tag_name().name() == "polygon";
            let mut pieces: Vec<(Local, String)> = pts
                .windows(2)
                .enumerate()
                .map(|(i, w)| (seg(w[0], w[1]), format!("{name} edge {i}")))
                .collect();
            let last = pts[pts.len() - 1];
            if is_polygon {
                pieces.push((seg(last, pts[0]), format!("{name} edge {}", pts.len() - 1)));
            }
            Ok(vec![Sub {
                pieces,
                start: pts[0],
                end: if is_polygon { pts[0] } else { last },
                closed: is_polygon,
            }])
        }
        "line" => {
            let a = Point::new(num("x1")?, num("y1")?);
            let b = Point::new(num("x2")?, num("y2")?);
            Ok(vec![Sub {
                pieces: vec![(seg(a, b), name.clone())],
                start: a,
                end: b,
                closed: false,
            }])
        }
        _ => Ok(vec![]),
    }
}

fn letter(s: &PathSegment) -> char {
    let (c, abs) = match *s {
        PathSegment::MoveTo { abs, .. } => ('M', abs),
        PathSegment::LineTo { abs, .. } => ('L', abs),
        PathSegment::HorizontalLineTo { abs, .. } => ('H', abs),
        PathSegment::VerticalLineTo { abs, .. } => ('V', abs),
        PathSegment::CurveTo { abs, .. } => ('C', abs),
        PathSegment::SmoothCurveTo { abs, .. } => ('S', abs),
        PathSegment::Quadratic { abs, .. } => ('Q', abs),
        PathSegment::SmoothQuadratic { abs, .. } => ('T', abs),
        PathSegment::EllipticalArc { abs, .. } => ('A', abs),
        PathSegment::ClosePath { abs } => ('Z', abs),
    };
    if abs {
        c
    } else {
        c.to_ascii_lowercase()
    }
}

/// The subpaths of path data. Commands are counted from 0 as they are written, an
/// implicit repetition (`L 1 2 3 4`) counting as a command of its own.
fn path(name: &str, d: &str) -> Result<Vec<Sub>, PartError> {
    let mut subs: Vec<Sub> = Vec::new();
    let mut cur: Option<Sub> = None;
    let mut pos = Point::ZERO;
    let mut started = false;
    // The reflected control points of S and T.
    let mut last_cubic: Option<Point> = None;
    let mut last_quad: Option<Point> = None;
    let mut count = 0usize;
    for (k, s) in PathParser::from(d).enumerate() {
        let s = s.map_err(|e| PartError::new(name, format!("bad path data: {e}")))?;
        count += 1;
        if count > ARC_LIMIT {
            return Err(PartError::new(
                name,
                format!("more than {ARC_LIMIT} path commands, the limit"),
            ));
        }
        let place = format!("{name} command {k} ({})", letter(&s));
        let at = |abs: bool, x: f64, y: f64| {
            if abs {
                Point::new(x, y)
            } else {
                Point::new(pos.x + x, pos.y + y)
            }
        };
        if let PathSegment::MoveTo { abs, x, y } = s {
            if let Some(sub) = cur.take() {
                subs.push(sub);
            }
            pos = at(abs, x, y);
            started = true;
            cur = Some(Sub {
                start: pos,
                end: pos,
                ..Sub::default()
            });
            last_cubic = None;
            last_quad = None;
            continue;
        }
        if !started {
            return Err(PartError::new(
                &place,
                "path data must begin with a moveto (M or m)",
            ));
        }
        let sub = cur.get_or_insert_with(|| Sub {
            start: pos,
            end: pos,
            ..Sub::default()
        });
        let (mut cubic, mut quad) = (None, None);
        let (piece, to) = match s {
            PathSegment::MoveTo { .. } => unreachable!("handled above"),
            PathSegment::LineTo { abs, x, y } => {
                let to = at(abs, x, y);
                (seg(pos, to), to)
            }
            PathSegment::HorizontalLineTo { abs, x } => {
                let to = Point::new(if abs { x } else { pos.x + x }, pos.y);
                (seg(pos, to), to)
            }
            PathSegment::VerticalLineTo { abs, y } => {
                let to = Point::new(pos.x, if abs { y } else { pos.y + y });
                (seg(pos, to), to)
            }
            PathSegment::CurveTo {
                abs,
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => {
                let (p1, p2, to) = (at(abs, x1, y1), at(abs, x2, y2), at(abs, x, y));
                cubic = Some(p2);
                (bezier(&[pos, p1, p2, to]), to)
            }
            PathSegment::SmoothCurveTo { abs, x2, y2, x, y } => {
                let p1 = last_cubic.map_or(pos, |c| reflect(c, pos));
                let (p2, to) = (at(abs, x2, y2), at(abs, x, y));
                cubic = Some(p2);
                (bezier(&[pos, p1, p2, to]), to)
            }
            PathSegment::Quadratic { abs, x1, y1, x, y } => {
                let (p1, to) = (at(abs, x1, y1), at(abs, x, y));
                quad = Some(p1);
                (bezier(&[pos, p1, to]), to)
            }
            PathSegment::SmoothQuadratic { abs, x, y } => {
                let p1 = last_quad.map_or(pos, |c| reflect(c, pos));
                let to = at(abs, x, y);
                quad = Some(p1);
                (bezier(&[pos, p1, to]), to)
            }
            PathSegment::EllipticalArc {
                abs,
                rx,
                ry,
                x_axis_rotation,
                large_arc,
                sweep,
                x,
                y,
            } => {
                let to = at(abs, x, y);
                (
                    svg_arc(pos, to, rx, ry, x_axis_rotation, large_arc, sweep),
                    to,
                )
            }
            PathSegment::ClosePath { .. } => {
                let from = pos;
                sub.pieces.push((seg(from, sub.start), place));
                sub.closed = true;
                sub.end = sub.start;
                pos = sub.start;
                if let Some(done) = cur.take() {
                    subs.push(done);
                }
                last_cubic = None;
                last_quad = None;
                continue;
            }
        };
        sub.pieces.push((piece, place));
        pos = to;
        sub.end = to;
        last_cubic = cubic;
        last_quad = quad;
    }
    if let Some(sub) = cur.take() {
        subs.push(sub);
    }
    Ok(subs)
}

fn reflect(c: Point, about: Point) -> Point {
    Point::new(2.0 * about.x - c.x, 2.0 * about.y - c.y)
}

fn bezier(p: &[Point]) -> Local {
    Local::Arc(Arc::Bezier(RationalBezier::from_points(p)))
}

/// An SVG elliptical arc from endpoint to center parameterisation (SVG 2, "Elliptical
/// arc implementation notes"): radii scaled up where too small, a segment where a radius
/// is zero.
fn svg_arc(
    from: Point,
    to: Point,
    rx: f64,
    ry: f64,
    rotation_deg: f64,
    large: bool,
    sweep: bool,
) -> Local {
    let (mut rx, mut ry) = (rx.abs(), ry.abs());
    if from == to {
        return seg(from, to);
    }
    if rx == 0.0 || ry == 0.0 || !rx.is_finite() || !ry.is_finite() {
        return seg(from, to);
    }
    let phi = rotation_deg.to_radians();
    let (sp, cp) = phi.sin_cos();
    let hx = (from.x - to.x) / 2.0;
    let hy = (from.y - to.y) / 2.0;
    let x1 = cp * hx + sp * hy;
    let y1 = -sp * hx + cp * hy;
    let lambda = (x1 / rx).powi(2) + (y1 / ry).powi(2);
    if lambda > 1.0 {
        let s = lambda.sqrt();
        rx *= s;
        ry *= s;
    }
    let (rx2, ry2) = (rx * rx, ry * ry);
    let num = rx2 * ry2 - rx2 * y1 * y1 - ry2 * x1 * x1;
    let den = rx2 * y1 * y1 + ry2 * x1 * x1;
    let mut coef = if den > 0.0 {
        (num / den).max(0.0).sqrt()
    } else {
        0.0
    };
    if large == sweep {
        coef = -coef;
    }
    let cxp = coef * rx * y1 / ry;
    let cyp = -coef * ry * x1 / rx;
    let c = Point::new(
        cp * cxp - sp * cyp + (from.x + to.x) / 2.0,
        sp * cxp + cp * cyp + (from.y + to.y) / 2.0,
    );
    let ang = |ux: f64, uy: f64| uy.atan2(ux);
    let t0 = ang((x1 - cxp) / rx, (y1 - cyp) / ry);
    let t1 = ang((-x1 - cxp) / rx, (-y1 - cyp) / ry);
    let mut dt = t1 - t0;
    if sweep && dt < 0.0 {
        dt += TAU;
    } else if !sweep && dt > 0.0 {
        dt -= TAU;
    }
    let e = Ellipse {
        c,
        u: Vec2::new(rx * cp, rx * sp),
        v: Vec2::new(-ry * sp, ry * cp),
        t0,
        dt,
    };
    Local::Ellipse(e, from, to)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn subs(d: &str) -> Vec<Sub> {
        path("path#p", d).unwrap()
    }

    fn end_of(l: &Local) -> Point {
        match l {
            Local::Arc(a) => a.end(),
            Local::Ellipse(_, _, to) => *to,
        }
    }

    #[test]
    fn relative_and_absolute_commands_agree() {
        let a = subs("M 10 10 L 20 10 H 30 V 20 C 30 30 20 30 20 25 S 10 20 10 15 Q 5 10 10 10 Z");
        let b =
            subs("m 10 10 l 10 0 h 10 v 10 c 0 10 -10 10 -10 5 s -10 -5 -10 -10 q -5 -5 0 -5 z");
        assert_eq!(a.len(), 1);
        assert_eq!(b.len(), 1);
        assert!(a[0].closed && b[0].closed);
        assert_eq!(a[0].pieces.len(), b[0].pieces.len());
        for (p, q) in a[0].pieces.iter().zip(&b[0].pieces) {
            assert!((end_of(&p.0) - end_of(&q.0)).hypot() < 1e-12);
        }
        assert_eq!(a[0].pieces[4].1, "path#p command 5 (S)");
        assert_eq!(b[0].pieces[4].1, "path#p command 5 (s)");
    }

    #[test]
    fn smooth_commands_reflect_the_previous_control_point() {
        let s = subs("M 0 0 C 1 1 2 1 3 0 S 5 -1 6 0 T 8 0");
        let Local::Arc(Arc::Bezier(b)) = &s[0].pieces[1].0 else {
            panic!()
        };
        assert_eq!(b.ctrl[1], [4.0, -1.0, 1.0]);
        // T after a cubic: no quadratic control point to reflect, so the current point.
        let Local::Arc(Arc::Bezier(t)) = &s[0].pieces[2].0 else {
            panic!()
        };
        assert_eq!(t.ctrl[1], [6.0, 0.0, 1.0]);
    }

    #[test]
    fn an_arc_command_has_the_right_center_and_sweep() {
        // Quarter of a circle of radius 10 about (0, 0), clockwise in y-down terms
        // (sweep-flag 1 = positive angle direction).
        let Local::Ellipse(e, _, _) = svg_arc(
            Point::new(10.0, 0.0),
            Point::new(0.0, 10.0),
            10.0,
            10.0,
            0.0,
            false,
            true,
        ) else {
            panic!()
        };
        assert!(e.c.to_vec2().hypot() < 1e-12);
        assert!((e.dt - FRAC_PI_2).abs() < 1e-12);
        // The large arc the other way round, with radii too small (scaled up).
        let Local::Ellipse(e, _, _) = svg_arc(
            Point::new(-1.0, 0.0),
            Point::new(1.0, 0.0),
            0.5,
            0.5,
            0.0,
            true,
            false,
        ) else {
            panic!()
        };
        assert!((e.u.hypot() - 1.0).abs() < 1e-12 && e.c.to_vec2().hypot() < 1e-12);
        assert!((e.dt + std::f64::consts::PI).abs() < 1e-12);
    }

    #[test]
    fn a_path_that_does_not_start_with_moveto_is_refused() {
        let e = path("path#p", "L 1 2").unwrap_err();
        assert!(
            e.to_string().contains("moveto") || e.message.contains("path data"),
            "{e}"
        );
    }
}
