//! DXF drawings (ASCII or binary), read by the `dxf` crate; coordinates as they are (y
//! up), the geometry kept exact:
//!
//! * `LINE`: a segment; `ARC`, `CIRCLE`: circular arcs; bulges of `LWPOLYLINE` and 2D
//!   `POLYLINE` vertices: circular arcs;
//! * `ELLIPSE`: exact rational quadratic arcs (circular arcs where it is a circle);
//! * `SPLINE`: rational Bézier pieces by knot insertion ([`crate::read::nurbs`]).
//!
//! Entities that are closed by themselves (a `CIRCLE`, a closed polyline or spline, a
//! whole ellipse) are loops; the others are joined end to end into loops, where their
//! ends meet within the join tolerance (`1e-9` of the drawing's size). An end that meets
//! no other end, or more than one, is an error naming the entities by their handles.
//! `--layer` chooses a layer; the outer loop of largest area is the part, the loops
//! inside it its holes.
//!
//! Entities in an object coordinate system with extrusion `(0, 0, −1)` are mirrored into
//! the world's; other extrusions (entities not parallel to the XY plane) are refused.
//! Block references (`INSERT`) are not expanded (a warning says so); paper-space
//! entities are not read.

use crate::curve::arc::{Arc, CircularArc, RationalBezier, MAX_DEGREE};
use crate::error::PartError;
use crate::geom::{bounding_box, Point, Vec2};
use crate::part::ARC_LIMIT;
use crate::read::drawing::{self, closes, is_degenerate, transform_arc, Curve, Ellipse, Outline};
use crate::read::input::{Loaded, ReadOptions};
use crate::read::nurbs;
use crate::tolerance::JOIN_REL;
use dxf::entities::{Entity, EntityType};
use dxf::enums::Units;
use dxf::Drawing;
use kurbo::Affine;
use std::collections::{BTreeMap, HashMap};
use std::f64::consts::TAU;

/// The most vertices, control points or knots of one entity.
pub const ENTITY_LIMIT: usize = 1_000_000;

/// An entity's geometry: closed by itself, or a piece to be joined with others.
struct Piece {
    curves: Vec<Curve>,
    closed: bool,
    name: String,
}

impl Piece {
    fn start(&self) -> Point {
        self.curves[0].arc.start()
    }
    fn end(&self) -> Point {
        self.curves[self.curves.len() - 1].arc.end()
    }
}

/// How errors name an entity: its type and handle (`ARC 2F`), or its position in the
/// ENTITIES section where it has no handle.
fn entity_name(kind: &str, e: &Entity, index: usize) -> String {
    if e.common.handle.0 != 0 {
        format!("{kind} {:X}", e.common.handle.0)
    } else {
        format!("{kind} (entity {index})")
    }
}

fn type_name(e: &EntityType) -> String {
    let s = format!("{e:?}");
    s.split(['(', ' ', '{'])
        .next()
        .unwrap_or("entity")
        .to_uppercase()
}

/// Reads a DXF drawing.
pub fn parse(bytes: &[u8], default_name: &str, opts: &ReadOptions) -> Result<Loaded, PartError> {
    // The `dxf` crate takes a file that stops between entities for a whole drawing:
    // every DXF ends with `0 / EOF`, so one that does not was cut short.
    let end = bytes
        .iter()
        .rposition(|b| !b.is_ascii_whitespace() && *b != 0)
        .map_or(&bytes[..0], |i| &bytes[..=i]);
    if !bytes.starts_with(b"AutoCAD DXB") && !end.ends_with(b"EOF") {
        return Err(PartError::new(
            "",
            "not a valid DXF drawing: it does not end with 0/EOF (truncated?)",
        ));
    }
    let drawing = Drawing::load(&mut std::io::Cursor::new(bytes))
        .map_err(|e| PartError::new("", format!("not a valid DXF drawing: {e}")))?;
    let mut warnings = Vec::new();
    let mut pieces = Vec::new();
    let mut ignored: BTreeMap<String, usize> = BTreeMap::new();
    let mut inserts = Vec::new();
    let mut layers: BTreeMap<String, usize> = BTreeMap::new();
    let mut count = 0usize;
    for (index, e) in drawing.entities().enumerate() {
        if e.common.is_in_paper_space {
            continue;
        }
        *layers.entry(e.common.layer.clone()).or_default() += 1;
        if let Some(l) = &opts.layer {
            if !e.common.layer.eq_ignore_ascii_case(l) {
                continue;
            }
        }
        match entity(e, index)? {
            Some(p) => {
                count += p.curves.len();
                if count > ARC_LIMIT {
                    return Err(PartError::new(
                        p.name,
                        format!("the drawing has more than {ARC_LIMIT} arcs, the limit"),
                    ));
                }
                pieces.push(p);
            }
            None => match &e.specific {
                EntityType::Insert(i) => inserts.push(format!(
                    "{} (block '{}')",
                    entity_name("INSERT", e, index),
                    i.name
                )),
                other => *ignored.entry(type_name(other)).or_default() += 1,
            },
        }
    }
    if !inserts.is_empty() {
        warnings.push(format!(
            "block references are not expanded, so not read: {}",
            inserts.join(", ")
        ));
    }
    if !ignored.is_empty() {
        let list: Vec<String> = ignored.iter().map(|(k, n)| format!("{n} {k}")).collect();
        warnings.push(format!(
            "entities that bound no region are not read: {}",
            list.join(", ")
        ));
    }
    if let Some(l) = &opts.layer {
        if !layers.keys().any(|k| k.eq_ignore_ascii_case(l)) {
            let names: Vec<&str> = layers.keys().map(String::as_str).collect();
            return Err(PartError::new(
                "--layer",
                format!(
                    "no entity is on layer '{l}' (the drawing's layers with entities: {})",
                    if names.is_empty() {
                        "none".to_string()
                    } else {
                        names.join(", ")
                    }
                ),
            ));
        }
    }
    if pieces.is_empty() {
        return Err(PartError::new(
            "",
            format!(
                "the drawing has no lines, arcs, circles, ellipses, polylines or splines{}",
                if opts.layer.is_some() {
                    " on the layer chosen"
                } else {
                    ""
                }
            ),
        ));
    }
    let outlines = loops(pieces)?;
    let how = if layers.len() > 1 && opts.layer.is_none() {
        "--layer NAME"
    } else {
        "--layer NAME, after putting it on a layer of its own"
    };
    let asm = drawing::assemble(outlines, None, how)?;
    let (units_name, mm) = match units(drawing.header.default_drawing_units) {
        Some((n, mm)) => (Some(n.to_string()), Some(mm)),
        None => (None, None),
    };
    drawing::finish(
        default_name.to_string(),
        units_name,
        mm,
        asm,
        warnings,
        opts,
    )
}

/// `$INSUNITS`: the unit's name and its length in millimetres.
fn units(u: Units) -> Option<(&'static str, f64)> {
    Some(match u {
        Units::Unitless => return None,
        Units::Inches => ("in", 25.4),
        Units::Feet => ("ft", 304.8),
        Units::Miles => ("mi", 1_609_344.0),
        Units::Millimeters => ("mm", 1.0),
        Units::Centimeters => ("cm", 10.0),
        Units::Meters => ("m", 1000.0),
        Units::Kilometers => ("km", 1e6),
        Units::Microinches => ("microinch", 25.4e-6),
        Units::Mils => ("mil", 0.0254),
        Units::Yards => ("yd", 914.4),
        Units::Angstroms => ("angstrom", 1e-7),
        Units::Nanometers => ("nm", 1e-6),
        Units::Microns => ("um", 1e-3),
        Units::Decimeters => ("dm", 100.0),
        Units::Decameters => ("dam", 1e4),
        Units::Hectometers => ("hm", 1e5),
        Units::Gigameters => ("Gm", 1e12),
        Units::AstronomicalUnits => ("au", 1.495_978_707e14),
        Units::LightYears => ("ly", 9.460_730_472_580_8e18),
        Units::Parsecs => ("pc (parsec)", 3.085_677_581_491_367e19),
        Units::USSurveyFeet => ("US survey ft", 1200.0 / 3937.0 * 1000.0),
        Units::USSurveyInch => ("US survey in", 1000.0 / 39.37),
        Units::USSurveyYard => ("US survey yd", 3600.0 / 3937.0 * 1000.0),
        Units::USSurveyMile => ("US survey mi", 6_336_000.0 / 3937.0 * 1000.0),
    })
}

/// The map from an entity's object coordinate system to the world's, for an extrusion
/// direction along ±z; `None` for any other.
fn ocs(n: &dxf::Vector) -> Option<Affine> {
    let len = (n.x * n.x + n.y * n.y + n.z * n.z).sqrt();
    if !len.is_finite() || len == 0.0 {
        return None;
    }
    if n.x.abs() > 1e-9 * len || n.y.abs() > 1e-9 * len {
        return None;
    }
    Some(if n.z > 0.0 {
        Affine::IDENTITY
    } else {
        // The arbitrary axis algorithm for N = (0, 0, −1): x → −x, y → y.
        Affine::new([-1.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    })
}

fn p2(p: &dxf::Point) -> Point {
    Point::new(p.x, p.y)
}

fn finite(name: &str, xs: &[f64]) -> Result<(), PartError> {
    if xs.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(PartError::new(name, "a number is not finite"))
    }
}

/// A circular arc from `a` to `b` with the polyline bulge `tan(θ/4)` (θ the included
/// angle, counterclockwise where positive).
fn bulge_arc(a: Point, b: Point, bulge: f64) -> Arc {
    if bulge == 0.0 {
        return Arc::Segment { from: a, to: b };
    }
    let d = b - a;
    let mid = a.midpoint(b);
    let center = mid + Vec2::new(-d.y, d.x) * ((1.0 - bulge * bulge) / (4.0 * bulge));
    let radius = d.hypot() * (1.0 + bulge * bulge) / (4.0 * bulge.abs());
    let start = (a - center).atan2();
    Arc::Circular(CircularArc {
        center,
        radius,
        start,
        sweep: 4.0 * bulge.atan(),
    })
}

/// Curves from arcs in an entity's coordinates, mapped into the world's, degenerate
/// pieces dropped.
fn push(curves: &mut Vec<Curve>, arc: Arc, m: Affine, place: &str) {
    for a in transform_arc(&arc, m) {
        if !is_degenerate(&a) {
            curves.push(Curve {
                arc: a,
                place: place.to_string(),
            });
        }
    }
}

/// A polyline's pieces from `(point, bulge)` vertices.
fn polyline(
    name: &str,
    verts: &[(Point, f64)],
    closed: bool,
    m: Affine,
) -> Result<Option<Piece>, PartError> {
    if verts.len() > ENTITY_LIMIT {
        return Err(PartError::new(
            name,
            format!(
                "{} vertices, more than the limit of {ENTITY_LIMIT}",
                verts.len()
            ),
        ));
    }
    let mut curves = Vec::new();
    let n = verts.len();
    let edges = if closed { n } else { n.saturating_sub(1) };
    for i in 0..edges {
        let (a, bulge) = verts[i];
        let b = verts[(i + 1) % n].0;
        let place = format!("{name} vertex {i}");
        finite(&place, &[a.x, a.y, b.x, b.y, bulge])?;
        if a == b {
            continue;
        }
        push(&mut curves, bulge_arc(a, b, bulge), m, &place);
    }
    if curves.is_empty() {
        return Ok(None);
    }
    let closed = closed || closes(&curves);
    Ok(Some(Piece {
        curves,
        closed,
        name: name.to_string(),
    }))
}

/// The geometry of one entity, `None` for entities that bound nothing.
fn entity(e: &Entity, index: usize) -> Result<Option<Piece>, PartError> {
    let off_plane = |name: &str| {
        PartError::new(
            name,
            "does not lie in the XY plane (its extrusion direction is not ±z)",
        )
    };
    let piece = |name: String, curves: Vec<Curve>, closed: bool| {
        if curves.is_empty() {
            None
        } else {
            let closed = closed || closes(&curves);
            Some(Piece {
                curves,
                closed,
                name,
            })
        }
    };
    Ok(match &e.specific {
        EntityType::Line(l) => {
            let name = entity_name("LINE", e, index);
            let (a, b) = (p2(&l.p1), p2(&l.p2));
            finite(&name, &[a.x, a.y, b.x, b.y])?;
            let mut curves = vec![];
            push(
                &mut curves,
                Arc::Segment { from: a, to: b },
                Affine::IDENTITY,
                &name,
            );
            piece(name, curves, false)
        }
        EntityType::Arc(a) => {
            let name = entity_name("ARC", e, index);
            let m = ocs(&a.normal).ok_or_else(|| off_plane(&name))?;
            finite(
                &name,
                &[a.center.x, a.center.y, a.radius, a.start_angle, a.end_angle],
            )?;
            if a.radius <= 0.0 {
                return Err(PartError::new(name, "the radius must be positive"));
            }
            let sweep = (a.end_angle - a.start_angle).rem_euclid(360.0);
            if sweep == 0.0 {
                return Err(PartError::new(
                    name,
                    "the arc has zero length (its start and end angles are equal)",
                ));
            }
            let arc = Arc::Circular(CircularArc {
                center: p2(&a.center),
                radius: a.radius,
                start: a.start_angle.to_radians(),
                sweep: sweep.to_radians(),
            });
            let mut curves = vec![];
            push(&mut curves, arc, m, &name);
            piece(name, curves, false)
        }
        EntityType::Circle(c) => {
            let name = entity_name("CIRCLE", e, index);
            let m = ocs(&c.normal).ok_or_else(|| off_plane(&name))?;
            finite(&name, &[c.center.x, c.center.y, c.radius])?;
            if c.radius <= 0.0 {
                return Err(PartError::new(name, "the radius must be positive"));
            }
            let arc = Arc::Circular(CircularArc {
                center: p2(&c.center),
                radius: c.radius,
                start: 0.0,
                sweep: TAU,
            });
            let mut curves = vec![];
            push(&mut curves, arc, m, &name);
            piece(name, curves, true)
        }
        EntityType::Ellipse(el) => {
            let name = entity_name("ELLIPSE", e, index);
            let n = &el.normal;
            ocs(n).ok_or_else(|| off_plane(&name))?;
            let u = Vec2::new(el.major_axis.x, el.major_axis.y);
            let r = el.minor_axis_ratio;
            finite(
                &name,
                &[
                    el.center.x,
                    el.center.y,
                    u.x,
                    u.y,
                    r,
                    el.start_parameter,
                    el.end_parameter,
                ],
            )?;
            if u.hypot() == 0.0 {
                return Err(PartError::new(name, "the major axis has zero length"));
            }
            if !(r > 0.0 && r <= 1.0 + 1e-9) {
                return Err(PartError::new(
                    name,
                    format!("the minor-to-major axis ratio {r} is not in (0, 1]"),
                ));
            }
            let s = if n.z > 0.0 { 1.0 } else { -1.0 };
            let v = Vec2::new(-u.y, u.x) * (s * r);
            let (t0, t1) = (el.start_parameter, el.end_parameter);
            let mut dt = (t1 - t0).rem_euclid(TAU);
            let full = dt == 0.0 || (TAU - dt) <= 1e-12 || (t1 - t0 - TAU).abs() <= 1e-12;
            if full {
                dt = TAU;
            }
            let ell = Ellipse {
                c: p2(&el.center),
                u,
                v,
                t0,
                dt,
            };
            let mut curves = vec![];
            for a in ell.to_arcs(None, if full { Some(ell.start()) } else { None }) {
                push(&mut curves, a, Affine::IDENTITY, &name);
            }
            piece(name, curves, full)
        }
        EntityType::LwPolyline(p) => {
            let name = entity_name("LWPOLYLINE", e, index);
            let m = ocs(&p.extrusion_direction).ok_or_else(|| off_plane(&name))?;
            let verts: Vec<(Point, f64)> = p
                .vertices
                .iter()
                .map(|v| (Point::new(v.x, v.y), v.bulge))
                .collect();
            polyline(&name, &verts, p.flags & 1 != 0, m)?
        }
        EntityType::Polyline(p) => {
            let name = entity_name("POLYLINE", e, index);
            if p.flags & (16 | 64) != 0 {
                return Err(PartError::new(
                    name,
                    "a polygon or polyface mesh is a surface, not an outline",
                ));
            }
            let three_d = p.flags & 8 != 0;
            let m = if three_d {
                Affine::IDENTITY
            } else {
                ocs(&p.normal).ok_or_else(|| off_plane(&name))?
            };
            let verts: Vec<(Point, f64)> = p
                .vertices()
                .filter(|v| v.flags & 16 == 0)
                .map(|v| (p2(&v.location), if three_d { 0.0 } else { v.bulge }))
                .collect();
            polyline(&name, &verts, p.flags & 1 != 0, m)?
        }
        EntityType::Spline(s) => {
            let name = entity_name("SPLINE", e, index);
            spline(&name, s)?
        }
        _ => None,
    })
}

fn spline(name: &str, s: &dxf::entities::Spline) -> Result<Option<Piece>, PartError> {
    if s.control_points.is_empty() {
        return Err(PartError::new(
            name,
            if s.fit_points.is_empty() {
                "the spline has no control points"
            } else {
                "a spline given by fit points alone is not supported (its curve depends on the CAD program's fitting): save it with control points"
            },
        ));
    }
    let n = s.control_points.len();
    if n > ENTITY_LIMIT || s.knot_values.len() > ENTITY_LIMIT + MAX_DEGREE + 1 {
        return Err(PartError::new(
            name,
            format!("{n} control points, more than the limit of {ENTITY_LIMIT}"),
        ));
    }
    if s.degree_of_curve < 1 {
        return Err(PartError::new(
            name,
            format!(
                "degree {}: a spline has degree 1 or more",
                s.degree_of_curve
            ),
        ));
    }
    if s.degree_of_curve as usize > MAX_DEGREE {
        return Err(PartError::new(
            name,
            format!(
                "degree {} is above the limit of {MAX_DEGREE}",
                s.degree_of_curve
            ),
        ));
    }
    let p = s.degree_of_curve as usize;
    let weights: Vec<f64> = if s.weight_values.is_empty() {
        vec![1.0; n]
    } else if s.weight_values.len() == n {
        s.weight_values.clone()
    } else {
        return Err(PartError::new(
            name,
            format!("{} weights for {n} control points", s.weight_values.len()),
        ));
    };
    if let Some(i) = weights.iter().position(|w| !(w.is_finite() && *w > 0.0)) {
        return Err(PartError::new(
            name,
            format!("weight {i} is {}: weights must be positive", weights[i]),
        ));
    }
    let ctrl: Vec<[f64; 3]> = s
        .control_points
        .iter()
        .zip(&weights)
        .map(|(c, &w)| [w * c.x, w * c.y, w])
        .collect();
    finite(name, &ctrl.iter().flatten().copied().collect::<Vec<_>>())?;
    let pieces = nurbs::to_beziers(p, &s.knot_values, &ctrl)
        .map_err(|m| PartError::new(name, format!("bad spline: {m}")))?;
    let mut curves = Vec::new();
    for (k, b) in pieces.into_iter().enumerate() {
        let arc = Arc::Bezier(RationalBezier { ctrl: b });
        let place = format!("{name} piece {k}");
        if !is_degenerate(&arc) {
            curves.push(Curve { arc, place });
        }
    }
    if curves.is_empty() {
        return Ok(None);
    }
    let closed = closes(&curves);
    Ok(Some(Piece {
        curves,
        closed,
        name: name.to_string(),
    }))
}

/// The closed loops: entities closed by themselves, and chains of the others joined end
/// to end.
fn loops(pieces: Vec<Piece>) -> Result<Vec<Outline>, PartError> {
    let pts: Vec<Point> = pieces
        .iter()
        .flat_map(|p| p.curves.iter().flat_map(|c| c.arc.sample(4)))
        .collect();
    let (lo, hi) = bounding_box(pts);
    let size = (hi - lo).hypot();
    let tol = JOIN_REL * size;
    let far = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
    if !(far.is_finite() && size.is_finite()) {
        return Err(PartError::new("", "a coordinate is not finite"));
    }
    let mut outlines = Vec::new();
    let mut open: Vec<Piece> = Vec::new();
    for p in pieces {
        if p.closed {
            outlines.push(Outline::new(p.name, p.curves));
        } else {
            open.push(p);
        }
    }
    if open.is_empty() {
        return Ok(outlines);
    }
    if tol == 0.0 || far / tol > 1e15 {
        return Err(PartError::new(
            &open[0].name,
            format!("the drawing lies too far from the origin for its size ({size:e}) to join its entities"),
        ));
    }
    // Ends: 2i is piece i's start, 2i + 1 its end; a grid of cells of the tolerance.
    let ends: Vec<Point> = open.iter().flat_map(|p| [p.start(), p.end()]).collect();
    let cell = |p: Point| ((p.x / tol).floor() as i64, (p.y / tol).floor() as i64);
    let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for (i, &p) in ends.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(i);
    }
    let mut mate = vec![usize::MAX; ends.len()];
    for (i, &p) in ends.iter().enumerate() {
        let (cx, cy) = cell(p);
        let mut found = Vec::new();
        'cells: for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(list) = grid.get(&(cx + dx, cy + dy)) {
                    for &j in list {
                        if j != i && (ends[j] - p).hypot() <= tol {
                            found.push(j);
                            if found.len() > 2 {
                                break 'cells;
                            }
                        }
                    }
                }
            }
        }
        match found.len() {
            0 => {
                let nearest = ends
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .map(|(_, q)| (*q - p).hypot())
                    .fold(f64::INFINITY, f64::min);
                return Err(PartError::new(
                    &open[i / 2].name,
                    format!(
                        "the outline is open: the {} at ({}, {}) meets no other entity ({}; ends must meet within {tol:.3e})",
                        if i % 2 == 0 { "start" } else { "end" },
                        p.x,
                        p.y,
                        if nearest.is_finite() {
                            format!("the nearest end of another is {nearest:.3e} away")
                        } else {
                            "it is the only open entity".into()
                        }
                    ),
                ));
            }
            1 => mate[i] = found[0],
            _ => {
                let names: Vec<&str> = found.iter().map(|&j| open[j / 2].name.as_str()).collect();
                return Err(PartError::new(
                    &open[i / 2].name,
                    format!(
                        "at ({}, {}) it meets {} other ends, of {}: an outline may not branch (duplicate or overlapping entities?)",
                        p.x,
                        p.y,
                        found.len(),
                        names.join(", ")
                    ),
                ));
            }
        }
    }
    // Walk the chains.
    let mut used = vec![false; open.len()];
    let mut slots: Vec<Option<Piece>> = open.into_iter().map(Some).collect();
    for first in 0..slots.len() {
        if used[first] {
            continue;
        }
        let mut order = vec![(first, false)];
        used[first] = true;
        let mut at = 2 * first + 1; // the end we leave from
        loop {
            let m = mate[at];
            let (j, forward) = (m / 2, m % 2 == 0);
            if j == first {
                break;
            }
            if used[j] {
                return Err(PartError::new(
                    slots[j]
                        .as_ref()
                        .map(|p| p.name.clone())
                        .unwrap_or_default(),
                    "an outline may not branch",
                ));
            }
            used[j] = true;
            order.push((j, !forward));
            at = if forward { 2 * j + 1 } else { 2 * j };
        }
        let mut curves: Vec<Curve> = Vec::new();
        let mut names = Vec::new();
        for (j, reversed) in order {
            let p = slots[j].take().expect("each piece once");
            names.push(p.name);
            let mut cs = p.curves;
            if reversed {
                cs.reverse();
                for c in &mut cs {
                    c.arc = c.arc.reversed();
                }
            }
            if let (Some(prev), Some(c)) = (curves.last(), cs.first_mut()) {
                c.arc.snap_start(prev.arc.end());
            }
            curves.extend(cs);
        }
        let name = if names.len() <= 3 {
            format!("the loop of {}", names.join(", "))
        } else {
            format!(
                "the loop of {}, {} and {} more",
                names[0],
                names[1],
                names.len() - 2
            )
        };
        outlines.push(Outline::new(name, curves));
    }
    Ok(outlines)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bulge_of_one_is_a_half_circle_to_the_left() {
        let Arc::Circular(c) = bulge_arc(Point::new(0.0, 0.0), Point::new(2.0, 0.0), 1.0) else {
            panic!()
        };
        assert!((c.center - Point::new(1.0, 0.0)).hypot() < 1e-15);
        assert!((c.radius - 1.0).abs() < 1e-15);
        assert!((c.sweep - std::f64::consts::PI).abs() < 1e-15);
        // Counterclockwise from (0, 0) to (2, 0) about (1, 0) passes below: (1, −1).
        assert!((c.point(0.5) - Point::new(1.0, -1.0)).hypot() < 1e-15);
        let Arc::Circular(c) = bulge_arc(Point::new(0.0, 0.0), Point::new(2.0, 0.0), -0.5) else {
            panic!()
        };
        assert!((Arc::Circular(c).end() - Point::new(2.0, 0.0)).hypot() < 1e-14);
        assert!(c.sweep < 0.0);
    }
}
