//! The basic shapes (`rect`, `circle`, `ellipse`, `polygon`, `polyline`) as subpaths
//! of exact arcs: rounded corners and ellipses as exact rational quadratic arcs.

use crate::error::PartError;
use crate::geom::Point;
use crate::read::svg::attribute::name_of;
use crate::read::svg::length::length;
use crate::read::svg::path::path;
use crate::read::svg::path::{ellipse_piece, seg, Local, Sub};
use roxmltree::{Document, Node};
use std::f64::consts::{FRAC_PI_2, TAU};

/// The subpaths of one shape element, in its own coordinates.
pub fn shape(doc: &Document, n: Node, warnings: &mut Vec<String>) -> Result<Vec<Sub>, PartError> {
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
            // SVG 2, "The rect element": a missing (`auto`) radius is the other one, both
            // are clamped to half the side, and a zero radius makes square corners.
            let (rx, ry) = (length(doc, n, "rx")?, length(doc, n, "ry")?);
            if let Some(r) = rx {
                negative("rx", r)?;
            }
            if let Some(r) = ry {
                negative("ry", r)?;
            }
            let (rx, ry) = match (rx, ry) {
                (None, None) => (0.0, 0.0),
                (Some(r), None) | (None, Some(r)) => (r, r),
                (Some(a), Some(b)) => (a, b),
            };
            let (rx, ry) = if rx > 0.0 && ry > 0.0 {
                (rx.min(w / 2.0), ry.min(h / 2.0))
            } else {
                (0.0, 0.0)
            };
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
            let round = rx > 0.0;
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
