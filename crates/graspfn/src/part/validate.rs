//! Validation: [`Part::new`] is the only way to make a part, and it either returns a part that is a
//! simple, closed, counterclockwise boundary of positive area, or an error that names
//! the place. Its only silent repairs are the documented ones: a boundary given
//! clockwise is turned counterclockwise, and an arc that runs against its neighbours is
//! reversed (ends that meet within the join tolerance are snapped together).

use crate::curve::arc::{Arc, ArcOrigin, MAX_DEGREE};
use crate::curve::piece::positive_weights;
use crate::error::PartError;
use crate::geom::{bounding_box, orient, Point};
use crate::part::boundary::{Loop, LoopInput, Part, ARC_LIMIT, COORDINATE_LIMIT};
use crate::part::flatten::{flatten_loop, inside_polygon, FLATNESS};
use crate::part::frame::Frame;
use crate::part::mass::arc_moments;
use crate::part::simple::{find_crossing_in, star_simple_by};
use crate::tolerance::Tolerance;

/// A part must span at least this many ulps of its largest coordinate.
const MIN_ULPS: f64 = 4096.0;

/// Parts whose size is below this are validated scaled up by a power of two.
const TINY_PART: f64 = 1e-100;

/// Names a place within one boundary: `boundary arc 3`, `holes[0] vertex 2`, …
#[derive(Clone, Copy, Debug)]
struct Namer<'a> {
    prefix: &'a str,
    polygon: bool,
}

impl Namer<'_> {
    fn item(&self, i: usize) -> String {
        if self.polygon {
            format!("{} vertex {}", self.prefix, i)
        } else {
            format!("{} arc {}", self.prefix, i)
        }
    }

    fn whole(&self) -> String {
        self.prefix.to_string()
    }

    fn segment(&self, i: usize, n: usize) -> String {
        if self.polygon {
            format!(
                "{} edge {} (vertex {} to {})",
                self.prefix,
                i,
                i,
                (i + 1) % n
            )
        } else {
            self.item(i)
        }
    }
}

impl Part {
    /// Validates a part. Errors name the outline `polygon` or `boundary` (as the file
    /// gives it) and holes `holes[k]`; a loop given as a polygon has its places named by
    /// vertices and edges, any other by arcs.
    pub fn new(
        name: impl Into<String>,
        units: Option<String>,
        outline: LoopInput,
        holes: Vec<LoopInput>,
        center_of_mass: Option<Point>,
    ) -> Result<Part, PartError> {
        let outline_prefix = match outline {
            LoopInput::Polygon(_) => "polygon",
            LoopInput::Arcs(_) => "boundary",
        };
        let hole_prefixes: Vec<String> = (0..holes.len()).map(|k| format!("holes[{k}]")).collect();
        // Each loop's name, and whether the file gave it as a polygon (by input, not by
        // shape: a drawing's straight hole is still a loop of arcs).
        let loop_names: Vec<(String, bool)> = std::iter::once(&outline)
            .chain(&holes)
            .enumerate()
            .map(|(k, l)| {
                let name = if k == 0 {
                    outline_prefix.to_string()
                } else {
                    hole_prefixes[k - 1].clone()
                };
                (name, matches!(l, LoopInput::Polygon(_)))
            })
            .collect();
        let count = loop_len(&outline) + holes.iter().map(loop_len).sum::<usize>();
        if count > ARC_LIMIT {
            return Err(PartError::new(
                outline_prefix,
                format!("{count} arcs and vertices, more than the limit of {ARC_LIMIT}"),
            ));
        }

        // Numbers first: every later check computes with them.
        check_numbers(&outline, outline_prefix)?;
        for (h, p) in holes.iter().zip(&hole_prefixes) {
            check_numbers(h, p)?;
        }
        if let Some(c) = center_of_mass {
            if !c.x.is_finite() || !c.y.is_finite() {
                return Err(PartError::new("center_of_mass", "not a finite point"));
            }
            if c.x.abs() > COORDINATE_LIMIT || c.y.abs() > COORDINATE_LIMIT {
                return Err(PartError::new(
                    "center_of_mass",
                    format!("coordinate beyond ±{COORDINATE_LIMIT:e}"),
                ));
            }
        }

        let (lo, hi) = loop_box(&outline);
        let size = (hi.x - lo.x).hypot(hi.y - lo.y);
        // A tiny part (1e-300) is validated scaled by an exact power of two, so that no
        // distance, area or predicate underflows, and scaled back.
        if size > 0.0 && size < TINY_PART {
            let k = -(size.log2().round() as i32);
            let up = Frame {
                origin: Point::ZERO,
                scale: 2f64.powi(k),
            };
            let scaled = |l: LoopInput| match l {
                LoopInput::Polygon(p) => {
                    LoopInput::Polygon(p.iter().map(|&q| up.to_local(q)).collect())
                }
                LoopInput::Arcs(a) => LoopInput::Arcs(up.arcs_to_local(&a)),
            };
            let part = Part::new(
                name,
                units,
                scaled(outline),
                holes.into_iter().map(scaled).collect(),
                center_of_mass.map(|c| up.to_local(c)),
            )?;
            let down = Frame {
                origin: Point::ZERO,
                scale: 2f64.powi(-k),
            };
            return Ok(Part {
                outline: down.loop_to_local(&part.outline),
                holes: part.holes.iter().map(|h| down.loop_to_local(h)).collect(),
                center_of_mass: part.center_of_mass.map(|c| down.to_local(c)),
                tolerance: Tolerance::for_size(size),
                ..part
            });
        }
        // A part whose whole extent is a few thousand ulps of its coordinates has no shape
        // that doubles can hold to the promised precision.
        let reach = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
        let ulp = reach * f64::EPSILON;
        if size < MIN_ULPS * ulp {
            return Err(PartError::new(
                outline_prefix,
                format!(
                    "the part is {size:e} across but lies {reach:e} from the origin, where \
                     doubles hold a coordinate only to {ulp:.1e}: its shape is not there to \
                     analyse to 1e-9 of its size (move it nearer the origin)"
                ),
            ));
        }
        let tolerance = Tolerance::for_size(size);

        let outline = make_loop(outline, outline_prefix, &tolerance)?;
        let mut loops = vec![outline];
        for (h, p) in holes.into_iter().zip(&hole_prefixes) {
            loops.push(make_loop(h, p, &tolerance)?);
        }

        // A lone polygon that is strictly star-shaped about its vertex mean is simple
        // (`simple::star_simple`), read in place: a 10⁶-gon's points need no copy.
        let lone_star = match loops.as_slice() {
            [l] if l.polygonal => star_simple_by(l.arcs.len(), |i| l.arcs[i].start()),
            _ => false,
        };
        if !lone_star {
            // Simplicity and disjointness of all loops together, on their vertices (curved
            // arcs flattened within FLATNESS of the part's size).
            let flat: Vec<(Vec<Point>, Vec<usize>)> = loops
                .iter()
                .map(|l| flatten_loop(l, FLATNESS * tolerance.size))
                .collect();
            let refs: Vec<&[Point]> = flat.iter().map(|v| v.0.as_slice()).collect();
            if let Some(c) = find_crossing_in(&refs) {
                let name = |l: usize, i: usize| -> String {
                    let lp = &loops[l];
                    let namer = Namer {
                        prefix: &loop_names[l].0,
                        polygon: loop_names[l].1,
                    };
                    namer.segment(lp.origin[flat[l].1[i]].index(), lp.arcs.len())
                };
                let (la, ia) = c.first;
                let (lb, ib) = c.second;
                let na = name(la, ia);
                let nb = name(lb, ib);
                let message = if la == lb {
                    format!("the boundary intersects itself: it meets {nb}")
                } else if la == 0 {
                    format!("the hole meets the outline at {na}")
                } else {
                    format!("the hole meets {na}")
                };
                return Err(PartError::new(if la == lb { na } else { nb }, message));
            }
            // Each hole inside the outline, and not inside another hole.
            for k in 1..loops.len() {
                let p = flat[k].0[0];
                if !inside_polygon(&flat[0].0, p) {
                    return Err(PartError::new(
                        hole_prefixes[k - 1].clone(),
                        "the hole lies outside the outline",
                    ));
                }
                for j in 1..loops.len() {
                    if j != k && inside_polygon(&flat[j].0, p) {
                        return Err(PartError::new(
                            hole_prefixes[k - 1].clone(),
                            format!("the hole lies inside {}", hole_prefixes[j - 1]),
                        ));
                    }
                }
            }
        }

        let loops: Vec<Loop> = loops
            .into_iter()
            .enumerate()
            .map(|(k, l)| orient_loop(l, &loop_names[k].0, &tolerance))
            .collect::<Result<_, _>>()?;
        let mut loops = loops;
        let outline = loops.remove(0);
        Ok(Part {
            name: name.into(),
            units,
            outline,
            holes: loops,
            center_of_mass,
            tolerance,
        })
    }
}

fn loop_len(l: &LoopInput) -> usize {
    match l {
        LoopInput::Arcs(a) => a.len(),
        LoopInput::Polygon(p) => p.len(),
    }
}

/// The box of the loop's extent (arc ends and a few samples of curves).
fn loop_box(l: &LoopInput) -> (Point, Point) {
    match l {
        LoopInput::Polygon(p) => bounding_box(p.iter().copied()),
        // A segment's ends, a curve's 17 samples (those of `Arc::sample(16)`), with no
        // vector per arc.
        LoopInput::Arcs(arcs) => bounding_box(arcs.iter().flat_map(|a| {
            let (ends, samples) = match a {
                Arc::Segment { from, to } => (Some([*from, *to]), 0),
                _ => (None, 17),
            };
            let curve = (0..=16)
                .take(samples)
                .map(move |i| a.point(i as f64 / 16.0));
            ends.into_iter().flatten().chain(curve)
        })),
    }
}

fn check_number(x: f64, place: impl Fn() -> String) -> Result<(), PartError> {
    if !x.is_finite() {
        return Err(PartError::new(place(), "a number is not finite"));
    }
    if x.abs() > COORDINATE_LIMIT {
        return Err(PartError::new(
            place(),
            format!("{x:e} is beyond the limit of ±{COORDINATE_LIMIT:e}"),
        ));
    }
    Ok(())
}

fn check_numbers(l: &LoopInput, prefix: &str) -> Result<(), PartError> {
    let namer = Namer {
        prefix,
        polygon: matches!(l, LoopInput::Polygon(_)),
    };
    match l {
        LoopInput::Polygon(pts) => {
            for (i, p) in pts.iter().enumerate() {
                check_number(p.x, || namer.item(i))?;
                check_number(p.y, || namer.item(i))?;
            }
        }
        LoopInput::Arcs(arcs) => {
            for (i, a) in arcs.iter().enumerate() {
                if let Arc::Bezier(b) = a {
                    // `Arc::coordinates`' numbers in its order, without a vector per arc.
                    for &x in b.ctrl.iter().flatten() {
                        check_number(x, || namer.item(i))?;
                    }
                    continue;
                }
                for x in a.coordinates() {
                    check_number(x, || namer.item(i))?;
                }
            }
        }
    }
    Ok(())
}

/// Joins, orients and checks one loop.
fn make_loop(input: LoopInput, prefix: &str, tol: &Tolerance) -> Result<Loop, PartError> {
    let namer = Namer {
        prefix,
        polygon: matches!(input, LoopInput::Polygon(_)),
    };
    let (arcs, origin) = match input {
        LoopInput::Polygon(pts) => {
            let arcs = polygon_arcs(pts, &namer)?;
            let origin = (0..arcs.len())
                .map(|index| ArcOrigin::new(index, false))
                .collect();
            (arcs, origin)
        }
        LoopInput::Arcs(arcs) => {
            for (i, a) in arcs.iter().enumerate() {
                check_arc(a, &namer, i)?;
            }
            join(arcs, &namer, tol)?
        }
    };
    let polygonal = arcs.iter().all(|a| matches!(a, Arc::Segment { .. }));
    let l = Loop {
        arcs,
        polygonal,
        origin,
    };
    if polygonal && !has_three_non_collinear(l.arcs.iter().map(Arc::start)) {
        return Err(PartError::new(
            namer.whole(),
            "all points are collinear: a part needs at least three non-collinear points",
        ));
    }
    Ok(l)
}

/// Refuses a loop of zero area, and turns a clockwise one counterclockwise. For simple
/// loops only: a crossing boundary's signed area means nothing.
fn orient_loop(l: Loop, place: &str, tol: &Tolerance) -> Result<Loop, PartError> {
    // In a frame of unit size about the loop's first point (an exact power of two), so
    // that the area of a part of 1e-300 does not underflow.
    let scale = Frame::of_box(Point::ZERO, Point::new(tol.size, 0.0)).scale;
    let frame = Frame {
        origin: l.arcs[0].start(),
        scale,
    };
    let area = if l.polygonal {
        // The shoelace of `polygon_area` on the vertices moved one by one (a 10⁶-gon's
        // loop copied into the frame cost 64 MB for one number).
        let o = frame.to_local(l.arcs[0].start());
        let mut s = 0.0;
        for w in l.arcs.windows(2) {
            s += (frame.to_local(w[0].start()) - o).cross(frame.to_local(w[1].start()) - o);
        }
        if l.arcs.len() < 3 {
            0.0
        } else {
            0.5 * s
        }
    } else {
        // `loop_moments` of the loop moved into the frame, each arc moved as it is
        // integrated (the same sum, without a copy of the loop).
        l.arcs.iter().fold(0.0, |area, a| {
            area + arc_moments(&frame.arc_to_local(a), Point::ZERO).0
        })
    };
    if area.abs() <= tol.area * scale * scale {
        return Err(PartError::new(place, "the boundary encloses zero area"));
    }
    Ok(if area < 0.0 { reverse_loop(l) } else { l })
}

fn reverse_loop(l: Loop) -> Loop {
    Loop {
        arcs: l.arcs.iter().rev().map(Arc::reversed).collect(),
        polygonal: l.polygonal,
        origin: l
            .origin
            .iter()
            .rev()
            .map(|o| ArcOrigin::new(o.index(), !o.reversed))
            .collect(),
    }
}

/// The edges of a polygon, refusing repeated consecutive vertices (an explicit closing
/// vertex equal to the first is allowed and dropped).
fn polygon_arcs(mut pts: Vec<Point>, namer: &Namer) -> Result<Vec<Arc>, PartError> {
    if pts.len() > 3 && pts.first() == pts.last() {
        pts.pop();
    }
    if pts.len() < 3 {
        return Err(PartError::new(
            namer.whole(),
            format!("{} vertices: a polygon needs at least three", pts.len()),
        ));
    }
    let n = pts.len();
    for i in 0..n {
        let j = (i + 1) % n;
        if pts[i] == pts[j] {
            return Err(PartError::new(
                namer.item(j),
                format!("repeats vertex {i} (an edge of zero length)"),
            ));
        }
    }
    Ok((0..n)
        .map(|i| Arc::Segment {
            from: pts[i],
            to: pts[(i + 1) % n],
        })
        .collect())
}

/// Per-arc checks: supported type, degree, zero length.
fn check_arc(a: &Arc, namer: &Namer, i: usize) -> Result<(), PartError> {
    match a {
        Arc::Segment { from, to } => {
            if from == to {
                return Err(PartError::new(namer.item(i), "the segment has zero length"));
            }
        }
        Arc::Bezier(b) => {
            if b.degree() > MAX_DEGREE {
                return Err(PartError::new(
                    namer.item(i),
                    format!("degree {} is above the limit of {MAX_DEGREE}", b.degree()),
                ));
            }
            if b.degree() == 0 {
                return Err(PartError::new(namer.item(i), "the arc is a single point"));
            }
            positive_weights(b).map_err(|m| PartError::new(namer.item(i), m))?;
            let first = b.point(0.0);
            let zero = (0..=16).all(|k| b.point(k as f64 / 16.0) == first)
                && b.ctrl
                    .iter()
                    .all(|c| Point::new(c[0] / c[2], c[1] / c[2]) == first);
            if zero {
                return Err(PartError::new(namer.item(i), "the arc has zero length"));
            }
        }
        Arc::Circular(c) => {
            if c.radius <= 0.0 || c.sweep == 0.0 {
                return Err(PartError::new(namer.item(i), "the arc has zero length"));
            }
        }
    }
    Ok(())
}

/// Turns arcs so that each starts where the previous one ends, and snaps the ends
/// together; refuses arcs that do not meet.
fn join(
    mut arcs: Vec<Arc>,
    namer: &Namer,
    tol: &Tolerance,
) -> Result<(Vec<Arc>, Vec<ArcOrigin>), PartError> {
    let n = arcs.len();
    let mut origin: Vec<ArcOrigin> = (0..n).map(|index| ArcOrigin::new(index, false)).collect();
    if n == 0 {
        return Err(PartError::new(namer.whole(), "the boundary has no arcs"));
    }
    let near = |a: Point, b: Point| (a - b).hypot() <= tol.join;
    if n == 1 {
        if !near(arcs[0].start(), arcs[0].end()) {
            return Err(PartError::new(
                namer.item(0),
                "a boundary of one arc must be closed (its ends do not meet)",
            ));
        }
        return Ok((arcs, origin));
    }
    // Direction of the first arc: its end must meet the second arc.
    let (s1, e1) = (arcs[1].start(), arcs[1].end());
    if !(near(arcs[0].end(), s1) || near(arcs[0].end(), e1)) {
        if near(arcs[0].start(), s1) || near(arcs[0].start(), e1) {
            arcs[0] = arcs[0].reversed();
            origin[0].reversed = true;
        } else {
            return Err(PartError::new(
                namer.item(1),
                format!(
                    "does not meet arc 0: its ends are {} from arc 0's ends",
                    fmt_gap(arcs[0].end(), s1, e1)
                ),
            ));
        }
    }
    for i in 1..n {
        let prev = arcs[i - 1].end();
        if near(arcs[i].start(), prev) {
        } else if near(arcs[i].end(), prev) {
            arcs[i] = arcs[i].reversed();
            origin[i].reversed = true;
        } else {
            return Err(PartError::new(
                namer.item(i),
                format!(
                    "does not meet arc {}: the gap is {}",
                    i - 1,
                    fmt_gap(prev, arcs[i].start(), arcs[i].end())
                ),
            ));
        }
        arcs[i].snap_start(prev);
    }
    let last = arcs[n - 1].end();
    if !near(last, arcs[0].start()) {
        return Err(PartError::new(
            namer.item(n - 1),
            format!(
                "does not meet arc 0: the boundary is not closed (gap {:.6e})",
                (last - arcs[0].start()).hypot()
            ),
        ));
    }
    let first = arcs[0].start();
    arcs[n - 1].snap_end(first);
    Ok((arcs, origin))
}

fn fmt_gap(p: Point, a: Point, b: Point) -> String {
    format!("{:.6e}", (p - a).hypot().min((p - b).hypot()))
}

fn has_three_non_collinear(pts: impl Iterator<Item = Point> + Clone) -> bool {
    let Some(a) = pts.clone().next() else {
        return false;
    };
    let Some(b) = pts.clone().find(|&p| p != a) else {
        return false;
    };
    pts.clone().any(|c| orient(a, b, c) != 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::polygon_area;

    fn poly(v: &[(f64, f64)]) -> LoopInput {
        LoopInput::Polygon(v.iter().map(|&(x, y)| Point::new(x, y)).collect())
    }

    #[test]
    fn clockwise_polygons_are_turned() {
        let p = Part::new(
            "t",
            None,
            poly(&[(0., 0.), (0., 1.), (1., 0.)]),
            vec![],
            None,
        )
        .unwrap();
        assert!(polygon_area(&p.outline.vertices()) > 0.0);
    }

    #[test]
    fn bad_polygons_are_refused_with_the_place() {
        let e = Part::new(
            "t",
            None,
            poly(&[(0., 0.), (1., 1.), (2., 2.)]),
            vec![],
            None,
        )
        .unwrap_err();
        assert!(e.message.contains("collinear"), "{e}");
        let e = Part::new(
            "t",
            None,
            poly(&[(0., 0.), (1., 0.), (1., 0.), (0., 1.)]),
            vec![],
            None,
        )
        .unwrap_err();
        assert_eq!(e.place, "polygon vertex 2");
        let e = Part::new(
            "t",
            None,
            poly(&[(0., 0.), (1., 1.), (1., 0.), (0., 1.)]),
            vec![],
            None,
        )
        .unwrap_err();
        assert!(e.message.contains("intersects itself"), "{e}");
    }

    #[test]
    fn arcs_running_backwards_are_turned() {
        let s = |a: (f64, f64), b: (f64, f64)| Arc::Segment {
            from: Point::new(a.0, a.1),
            to: Point::new(b.0, b.1),
        };
        let arcs = vec![
            s((1., 0.), (0., 0.)),
            s((1., 0.), (1., 1.)),
            s((0., 0.), (1., 1.)),
        ];
        let p = Part::new("t", None, LoopInput::Arcs(arcs), vec![], None).unwrap();
        let v = p.outline.vertices();
        assert_eq!(v.len(), 3);
        assert!(polygon_area(&v) > 0.0);
        let gap = vec![
            s((0., 0.), (1., 0.)),
            s((1., 0.), (1., 1.)),
            s((1., 1.), (0., 0.1)),
        ];
        let e = Part::new("t", None, LoopInput::Arcs(gap), vec![], None).unwrap_err();
        assert_eq!(e.place, "boundary arc 2");
    }

    #[test]
    fn holes_must_stay_inside() {
        let outer = poly(&[(0., 0.), (4., 0.), (4., 4.), (0., 4.)]);
        let inner = poly(&[(1., 1.), (2., 1.), (2., 2.)]);
        assert!(Part::new("t", None, outer.clone(), vec![inner], None).is_ok());
        let out = poly(&[(5., 5.), (6., 5.), (6., 6.)]);
        let e = Part::new("t", None, outer.clone(), vec![out], None).unwrap_err();
        assert!(e.message.contains("outside"), "{e}");
        let cross = poly(&[(3., 3.), (5., 3.), (5., 5.)]);
        let e = Part::new("t", None, outer, vec![cross], None).unwrap_err();
        assert!(e.message.contains("meets"), "{e}");
    }
}
