//! DXF drawings (ASCII or binary), read by the `dxf` crate; coordinates as they are (y
//! up), the geometry kept exact ([`entity`], [`spline`]).
//!
//! The file's text is checked first ([`syntax`]), so that a file cut short or malformed
//! is refused with the section that was open and the lines where it began and where the
//! file ends. Entities that are closed by themselves (a `CIRCLE`, a closed polyline, a
//! whole ellipse) are loops; the others are joined end to end into loops where their
//! ends meet within the join tolerance ([`join`]), the gaps closed; entities that make
//! no loop are skipped with a warning, and only a drawing with no closed loop at all is
//! refused. `--layer` chooses a layer; the outer loop of largest area is the part, the
//! loops inside it its holes. Block references (`INSERT`) are expanded ([`insert`]);
//! paper-space entities are not read.

mod entity;
mod header;
mod insert;
mod join;
mod piece;
mod spline;
mod syntax;

pub use entity::ENTITY_LIMIT;

use crate::error::PartError;
use crate::part::ARC_LIMIT;
use crate::read::drawing::{self, list_at_most, JoinTolerance};
use crate::read::input::{Loaded, ReadOptions};
use dxf::entities::EntityType;
use dxf::Drawing;
use entity::{dxf_type, entity_name, Piece};
use std::collections::BTreeMap;
use syntax::Layout;

/// Reads a DXF drawing.
pub fn parse(bytes: &[u8], default_name: &str, opts: &ReadOptions) -> Result<Loaded, PartError> {
    let invalid = |m: String| PartError::new("", format!("not a valid DXF drawing: {m}"));
    let mut layout = Layout::scan(bytes).map_err(invalid)?;
    let drawing =
        Drawing::load(&mut std::io::Cursor::new(bytes)).map_err(|e| invalid(layout.explain(&e)))?;
    let mut warnings = Vec::new();
    let mut pieces = Vec::new();
    let mut ignored: BTreeMap<String, usize> = BTreeMap::new();
    let mut layers: BTreeMap<String, usize> = BTreeMap::new();
    let mut count = 0usize;
    let blocks = insert::Blocks::new(&drawing);
    for (index, e) in drawing.entities().enumerate() {
        let kind = dxf_type(&e.specific);
        let name = entity_name(&kind, e, layout.next_entity(&kind), index);
        if e.common.is_in_paper_space {
            continue;
        }
        *layers.entry(e.common.layer.clone()).or_default() += 1;
        if let Some(l) = &opts.layer {
            if !e.common.layer.eq_ignore_ascii_case(l) {
                continue;
            }
        }
        let mut found = match &e.specific {
            EntityType::Insert(i) => blocks.expand(i, &name, &mut warnings)?,
            _ => entity::piece(e, &name)?.into_iter().collect(),
        };
        if found.is_empty() && !matches!(e.specific, EntityType::Insert(_)) {
            *ignored.entry(kind).or_default() += 1;
        }
        count += found.iter().map(|p| p.curves.len()).sum::<usize>();
        if count > ARC_LIMIT {
            return Err(PartError::new(
                name,
                format!("the drawing has more than {ARC_LIMIT} arcs, the limit"),
            ));
        }
        pieces.append(&mut found);
    }
    for kind in [
        "LINE",
        "ARC",
        "CIRCLE",
        "ELLIPSE",
        "LWPOLYLINE",
        "POLYLINE",
        "SPLINE",
        "INSERT",
    ] {
        let n = layout.left(kind);
        if n > 0 {
            return Err(PartError::new(
                "",
                format!("not a valid DXF drawing: {n} of its {kind} entities could not be read (malformed?)"),
            ));
        }
    }
    if !ignored.is_empty() {
        let list: Vec<String> = ignored.iter().map(|(k, n)| format!("{n} {k}")).collect();
        warnings.push(format!(
            "entities that bound no region are not read: {}",
            list.join(", ")
        ));
    }
    let layer_names: Vec<&str> = layers.keys().map(String::as_str).collect();
    if let Some(l) = &opts.layer {
        if !layers.keys().any(|k| k.eq_ignore_ascii_case(l)) {
            return Err(PartError::new(
                "--layer",
                format!(
                    "no entity is on layer '{l}' (the drawing's layers with entities: {})",
                    if layer_names.is_empty() {
                        "none".to_string()
                    } else {
                        layer_names.join(", ")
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
    let (units_name, mm) = match header::units(drawing.header.default_drawing_units) {
        Some((n, mm)) => (Some(n.to_string()), Some(mm)),
        None => (None, None),
    };
    let joined = join_pieces(pieces, opts, mm, &mut warnings)?;
    let several_layers = layers.len() > 1 && opts.layer.is_none();
    let how = if several_layers {
        "--layer NAME"
    } else {
        "--layer NAME, after putting it on a layer of its own"
    };
    let asm = drawing::assemble(joined, None, how)?;
    drawing::finish(
        default_name.to_string(),
        units_name,
        mm,
        asm,
        warnings,
        opts,
    )
    .map_err(|mut e| {
        // Outlines that meet may be entities of different layers drawn over each other.
        if several_layers && e.message.contains(" meets ") {
            e.message.push_str(&format!(
                " (if they are on different layers, --layer NAME reads one: {})",
                list_at_most(&layer_names, 10, ", ")
            ));
        }
        e
    })
}

/// The closed loops of the pieces, joined with the join tolerance; warnings for the gaps
/// closed and the entities skipped, an error where no loop closes.
fn join_pieces(
    pieces: Vec<Piece>,
    opts: &ReadOptions,
    mm: Option<f64>,
    warnings: &mut Vec<String>,
) -> Result<Vec<drawing::Outline>, PartError> {
    let (lo, hi) = join::extent(&pieces);
    let size = (hi - lo).hypot();
    let far = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
    if !(far.is_finite() && size.is_finite()) {
        return Err(PartError::new("", "a coordinate is not finite"));
    }
    let tol = JoinTolerance::new(opts, size, mm)?;
    if tol.rounding == 0.0 || far / tol.tol > 1e15 {
        return Err(PartError::new(
            &pieces[0].name,
            format!("the drawing lies too far from the origin for its size ({size:e}) to join its entities"),
        ));
    }
    let joined = join::join(pieces, &tol)?;
    let within = if tol.given {
        format!(
            "ends are joined where they lie within {} of each other, the --join-tolerance given",
            tol.show(tol.tol)
        )
    } else {
        format!(
            "ends are joined where they lie within {} of each other, {:.0e} of the drawing's size (--join-tolerance sets it)",
            tol.show(tol.tol),
            crate::tolerance::JOIN_DRAWING_REL
        )
    };
    let strays: Vec<String> = joined.strays.iter().map(join::Stray::describe).collect();
    let strays: Vec<&str> = strays.iter().map(String::as_str).collect();
    // A stray whose end is near another end is more likely a loop left open by a gap
    // wider than the tolerance than a construction line.
    let near = joined
        .strays
        .iter()
        .map(|s| s.nearest)
        .filter(|&d| d <= 1e-3 * size)
        .fold(f64::NEG_INFINITY, f64::max);
    let hint = if near.is_finite() {
        format!(
            "; some of these end within {} of another end: a --join-tolerance of {} would join them",
            tol.show(near),
            tol.suggest(near)
        )
    } else {
        String::new()
    };
    if joined.outlines.is_empty() {
        return Err(PartError::new(
            "",
            format!(
                "the drawing has no closed outline (open, so not an outline: {}; {within}{hint})",
                list_at_most(&strays, 5, "; ")
            ),
        ));
    }
    if !strays.is_empty() {
        warnings.push(format!(
            "entities that make no closed loop bound nothing, so are not read: {} ({within}{hint})",
            list_at_most(&strays, 5, "; ")
        ));
    }
    if let Some(g) = &joined.widest {
        warnings.push(format!(
            "closed {} gap{} between the ends of entities, the widest {} ({:.1e} of the drawing's size) between {} at {}; {within}",
            joined.gaps,
            if joined.gaps == 1 { "" } else { "s" },
            tol.show(g.len),
            g.len / size,
            g.between,
            join::show_point(g.at)
        ));
    }
    Ok(joined.outlines)
}
