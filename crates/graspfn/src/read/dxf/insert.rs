//! Block references (`INSERT`) expanded: the block's entities mapped by the insert's
//! transform, exactly (an affine map of an arc is [`transform_arc`]). SolidWorks and
//! other exporters put a part's geometry in a block inserted once; a drawing program
//! shows it where the insert puts it, so it is read there.
//!
//! A point `p` of the block lands at `E · (L + R(θ) · (A + S · (p − B)))`: `B` the
//! block's base point, `S` the scale factors, `A` the offset of the copy in a
//! rectangular array (column and row spacing), `R(θ)` the rotation, `L` the insertion
//! point, `E` the insert's object coordinate system. Blocks may insert blocks, to a
//! depth of [`DEPTH`].

use super::entity::{self, dxf_type, Piece};
use crate::error::PartError;
use crate::part::ARC_LIMIT;
use crate::read::drawing::{is_degenerate, transform_arc, Curve};
use dxf::entities::{EntityType, Insert};
use dxf::Block;
use dxf::Drawing;
use kurbo::Affine;
use std::collections::HashMap;

/// How deep blocks may nest.
pub const DEPTH: usize = 16;

/// How many copies of entities the inserts of one drawing may place (every copy of an
/// array, every entity of each, through nested blocks), whether they make arcs or not.
pub const PLACE_LIMIT: usize = 1_000_000;

/// What the inserts have placed so far.
#[derive(Clone, Copy, Debug, Default)]
struct Count {
    /// Arcs made.
    arcs: usize,
    /// Copies of entities placed.
    placed: usize,
}

/// The drawing's blocks by name.
pub struct Blocks<'d> {
    by_name: HashMap<String, &'d Block>,
}

impl<'d> Blocks<'d> {
    /// The blocks of a drawing.
    pub fn new(drawing: &'d Drawing) -> Self {
        Blocks {
            by_name: drawing
                .blocks()
                .map(|b| (b.name.to_uppercase(), b))
                .collect(),
        }
    }

    /// The pieces that the insert named `name` places; warnings for blocks it does not
    /// find.
    pub fn expand(
        &self,
        i: &Insert,
        name: &str,
        warnings: &mut Vec<String>,
    ) -> Result<Vec<Piece>, PartError> {
        let mut out = Vec::new();
        let mut count = Count::default();
        self.place(i, name, Affine::IDENTITY, 0, &mut out, &mut count, warnings)?;
        Ok(out)
    }

    #[allow(clippy::too_many_arguments)]
    fn place(
        &self,
        i: &Insert,
        name: &str,
        outer: Affine,
        depth: usize,
        out: &mut Vec<Piece>,
        count: &mut Count,
        warnings: &mut Vec<String>,
    ) -> Result<(), PartError> {
        if depth >= DEPTH {
            return Err(PartError::new(
                name,
                format!(
                    "blocks nest deeper than {DEPTH} (does block '{}' insert itself?)",
                    i.name
                ),
            ));
        }
        let Some(block) = self.by_name.get(&i.name.to_uppercase()) else {
            warnings.push(format!(
                "{name} inserts block '{}', which the drawing does not define: not read",
                i.name
            ));
            return Ok(());
        };
        let n = &i.extrusion_direction;
        let e = if n.x.abs() <= 1e-9 * n.z.abs() && n.y.abs() <= 1e-9 * n.z.abs() {
            if n.z > 0.0 {
                Affine::IDENTITY
            } else {
                Affine::new([-1.0, 0.0, 0.0, 1.0, 0.0, 0.0])
            }
        } else {
            return Err(PartError::new(
                name,
                "does not lie in the XY plane (its extrusion direction is not ±z)",
            ));
        };
        let nums = [
            i.location.x,
            i.location.y,
            i.x_scale_factor,
            i.y_scale_factor,
            i.rotation,
            i.column_spacing,
            i.row_spacing,
            block.base_point.x,
            block.base_point.y,
        ];
        entity::finite(name, &nums)?;
        if i.x_scale_factor == 0.0 || i.y_scale_factor == 0.0 {
            return Err(PartError::new(
                name,
                "a scale factor is 0: the block would be drawn flat",
            ));
        }
        // In usize: a 200 × 200 array overflowed the i16 of the file's counts.
        let (cols, rows) = (i.column_count.max(1) as usize, i.row_count.max(1) as usize);
        let base = Affine::translate((-block.base_point.x, -block.base_point.y));
        let scale = Affine::scale_non_uniform(i.x_scale_factor, i.y_scale_factor);
        let turn = Affine::translate((i.location.x, i.location.y))
            * Affine::rotate(i.rotation.to_radians());
        for r in 0..rows {
            for c in 0..cols {
                // Every copy and every entity placed counts, arcs or not (an array of
                // a block of text placed 10⁹ copies before).
                count.placed += 1 + block.entities.len();
                if count.placed > PLACE_LIMIT {
                    return Err(PartError::new(
                        name,
                        format!(
                            "the insert places more than {PLACE_LIMIT} copies of entities \
                             (block '{}', an array of {cols} × {rows}, nested inserts): \
                             more than a part drawing holds",
                            block.name
                        ),
                    ));
                }
                let offset =
                    Affine::translate((c as f64 * i.column_spacing, r as f64 * i.row_spacing));
                let m = outer * e * turn * offset * scale * base;
                let copy = if cols * rows > 1 {
                    format!("{name} (copy {} of the array)", r * cols + c + 1)
                } else {
                    name.to_string()
                };
                for (k, be) in block.entities.iter().enumerate() {
                    let kind = dxf_type(&be.specific);
                    let own = entity::entity_name(&kind, be, None, k);
                    let inner = format!("{own} of block '{}' ({copy})", block.name);
                    if let EntityType::Insert(sub) = &be.specific {
                        self.place(sub, &inner, m, depth + 1, out, count, warnings)?;
                        continue;
                    }
                    let Some(p) = entity::piece(be, &inner)? else {
                        continue;
                    };
                    let curves: Vec<Curve> = p
                        .curves
                        .iter()
                        .flat_map(|cv| {
                            transform_arc(&cv.arc, m)
                                .into_iter()
                                .filter(|a| !is_degenerate(a))
                                .map(|arc| Curve {
                                    arc,
                                    place: cv.place.clone(),
                                })
                        })
                        .collect();
                    count.arcs += curves.len();
                    if count.arcs > ARC_LIMIT {
                        return Err(PartError::new(
                            name,
                            format!("the drawing has more than {ARC_LIMIT} arcs, the limit"),
                        ));
                    }
                    out.extend(Piece::new(&inner, curves, p.closed));
                }
            }
        }
        Ok(())
    }
}
