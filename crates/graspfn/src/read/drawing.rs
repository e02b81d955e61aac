//! What the SVG and DXF readers share: exact affine maps of arcs, elliptical arcs as
//! exact rational quadratic Bézier arcs, and the choice of the part among a drawing's
//! closed outlines (the largest is the part, the outlines inside it its holes).

use crate::curve::arc::{Arc, CircularArc, RationalBezier};
use crate::error::PartError;
use crate::geom::{angle_of, bounding_box, dir, dir_deriv, polygon_area, Point, Vec2};
use crate::part::{inside_polygon, LoopInput};
use crate::read::input::{Loaded, LoopPlaces, PartInput, Places, ReadOptions};
use crate::read::units;
use kurbo::Affine;
use std::f64::consts::{FRAC_PI_2, TAU};

/// Relative tolerance under which an ellipse is a circle (its conjugate semi-axes equal
/// and perpendicular): a circle is kept as a circular arc, exactly.
const CIRCLE_REL: f64 = 1e-12;

/// An elliptical arc `P(t) = c + u·cos t + v·sin t` for `t` from `t0` by `dt` (`u`, `v`
/// conjugate semi-axes; `dt` signed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse {
    /// The center.
    pub c: Point,
    /// The semi-axis at `t = 0`.
    pub u: Vec2,
    /// The semi-axis at `t = π/2`.
    pub v: Vec2,
    /// The start parameter.
    pub t0: f64,
    /// The signed extent of the parameter, `|dt| ≤ 2π`.
    pub dt: f64,
}

/// The linear part of an affine map applied to a vector.
pub fn linear(m: Affine, v: Vec2) -> Vec2 {
    let [a, b, c, d, _, _] = m.as_coeffs();
    Vec2::new(a * v.x + c * v.y, b * v.x + d * v.y)
}

impl Ellipse {
    /// The point at parameter `t`.
    pub fn point(&self, t: f64) -> Point {
        let (s, c) = t.sin_cos();
        self.c + self.u * c + self.v * s
    }

    /// The point at the start.
    pub fn start(&self) -> Point {
        self.point(self.t0)
    }

    /// The point at the end.
    pub fn end(&self) -> Point {
        self.point(self.t0 + self.dt)
    }

    /// The image under an affine map (exact: an affine image of an ellipse is an
    /// ellipse with the mapped center and semi-axes).
    pub fn transformed(&self, m: Affine) -> Ellipse {
        Ellipse {
            c: m * self.c,
            u: linear(m, self.u),
            v: linear(m, self.v),
            ..*self
        }
    }

    /// Whether it is a circle.
    fn is_circle(&self) -> bool {
        let (uu, vv, uv) = (self.u.hypot2(), self.v.hypot2(), self.u.dot(self.v));
        uu > 0.0 && (uu - vv).abs() <= CIRCLE_REL * uu && uv.abs() <= CIRCLE_REL * uu
    }

    /// The arc as graspfn arcs: one circular arc for a circle; otherwise rational
    /// quadratic Bézier arcs, each over at most a quarter of the parameter, exact (a
    /// conic): ends `P(a)`, `P(b)`, middle control point `c + (u·cos m + v·sin m)/cos h`
    /// where the end tangents meet (`m` the middle parameter, `h` half the extent), of
    /// weight `cos h`. `from` and `to`, where given, are the exact ends.
    pub fn to_arcs(&self, from: Option<Point>, to: Option<Point>) -> Vec<Arc> {
        let dt = self.dt.clamp(-TAU, TAU);
        if self.is_circle() {
            let s = if self.u.cross(self.v) >= 0.0 {
                1.0
            } else {
                -1.0
            };
            let alpha = angle_of(self.u);
            return vec![Arc::Circular(CircularArc {
                center: self.c,
                radius: self.u.hypot(),
                start: alpha + s * self.t0,
                sweep: s * dt,
            })];
        }
        let k = ((dt.abs() / FRAC_PI_2 - 1e-12).ceil() as usize).clamp(1, 4);
        let step = dt / k as f64;
        let half = 0.5 * step;
        let w = half.cos();
        (0..k)
            .map(|i| {
                let a = self.t0 + i as f64 * step;
                let mut p0 = self.point(a);
                let mut p2 = self.point(a + step);
                if i == 0 {
                    p0 = from.unwrap_or(p0);
                }
                if i == k - 1 {
                    p2 = to.unwrap_or(p2);
                }
                let (s, c) = (a + half).sin_cos();
                let p1 = self.c + (self.u * c + self.v * s) / w;
                Arc::Bezier(RationalBezier::from_weighted(&[p0, p1, p2], &[1.0, w, 1.0]))
            })
            .collect()
    }
}

/// A circular arc as an ellipse.
fn circle_as_ellipse(c: &CircularArc) -> Ellipse {
    Ellipse {
        c: c.center,
        u: c.radius * dir(c.start),
        v: c.radius * dir_deriv(c.start),
        t0: 0.0,
        dt: c.sweep,
    }
}

/// The image of an arc under an affine map, exactly: control points of segments and
/// (rational) Bézier curves are mapped, weights unchanged; circular arcs become the
/// mapped ellipse (a circular arc again under a similarity).
pub fn transform_arc(a: &Arc, m: Affine) -> Vec<Arc> {
    match a {
        Arc::Segment { from, to } => vec![Arc::Segment {
            from: m * *from,
            to: m * *to,
        }],
        Arc::Bezier(b) => vec![Arc::Bezier(RationalBezier {
            ctrl: b
                .ctrl
                .iter()
                .map(|&[x, y, w]| {
                    if w == 0.0 {
                        [x, y, w]
                    } else {
                        let p = m * Point::new(x / w, y / w);
                        [p.x * w, p.y * w, w]
                    }
                })
                .collect(),
        })],
        Arc::Circular(c) => {
            let e = circle_as_ellipse(c).transformed(m);
            e.to_arcs(Some(m * a.start()), Some(m * a.end()))
        }
    }
}

/// Whether an arc is a single point (a segment of zero length, a curve whose control
/// points coincide): drawing programs write such pieces routinely, and dropping them
/// leaves the part as it is.
pub fn is_degenerate(a: &Arc) -> bool {
    match a {
        Arc::Segment { from, to } => from == to,
        Arc::Bezier(b) => {
            let pts: Vec<Point> = b
                .ctrl
                .iter()
                .map(|c| Point::new(c[0] / c[2], c[1] / c[2]))
                .collect();
            pts.iter().all(|p| *p == pts[0])
        }
        Arc::Circular(c) => c.radius == 0.0 || c.sweep == 0.0,
    }
}

/// One arc of a drawing and the drawing's name for it.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// The arc, in the part's frame.
    pub arc: Arc,
    /// Where it is in the file (`path#p command 3 (C)`, `ARC 2F`).
    pub place: String,
}

/// A closed outline of a drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// Its name in the file (`path#p`, `path#p subpath 2`, `CIRCLE 1A`).
    pub name: String,
    /// Its arcs in order, each starting where the previous ends.
    pub curves: Vec<Curve>,
    poly: Vec<Point>,
    area: f64,
    bbox: (Point, Point),
}

/// Samples per curved arc for choosing outlines (never for the part's geometry).
const SAMPLES: usize = 32;

impl Outline {
    /// A closed outline from its arcs.
    pub fn new(name: String, curves: Vec<Curve>) -> Outline {
        let mut poly = Vec::new();
        for c in &curves {
            match &c.arc {
                Arc::Segment { from, .. } => poly.push(*from),
                a => poly.extend((0..SAMPLES).map(|i| a.point(i as f64 / SAMPLES as f64))),
            }
        }
        let area = polygon_area(&poly).abs();
        let bbox = bounding_box(poly.iter().copied());
        Outline {
            name,
            curves,
            poly,
            area,
            bbox,
        }
    }

    /// Where `other` lies relative to this outline, judged on up to 64 of its points.
    fn locate(&self, other: &Outline) -> Where {
        let (lo, hi) = self.bbox;
        let (olo, ohi) = other.bbox;
        if ohi.x < lo.x || olo.x > hi.x || ohi.y < lo.y || olo.y > hi.y {
            return Where::Outside;
        }
        let n = other.poly.len();
        let step = n.div_ceil(64).max(1);
        let (mut inside, mut outside) = (0, 0);
        for p in other.poly.iter().step_by(step) {
            if inside_polygon(&self.poly, *p) {
                inside += 1;
            } else {
                outside += 1;
            }
        }
        match (inside, outside) {
            (_, 0) => Where::Inside,
            (0, _) => Where::Outside,
            _ => Where::Crossing,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Where {
    Inside,
    Outside,
    Crossing,
}

impl Outline {
    /// The area of its sampled polygon (for choosing outlines, never the part's).
    pub fn sampled_area(&self) -> f64 {
        self.area
    }

    /// Whether `other` crosses this outline, some of its points inside and some outside
    /// (an SVG reader chosen `--element` does not take another element's outline that
    /// does so as a hole).
    pub fn is_crossed_by(&self, other: &Outline) -> bool {
        self.locate(other) == Where::Crossing
    }
}

/// The part chosen in a drawing: its outline, its holes, and warnings.
#[derive(Clone, Debug)]
pub struct Assembly {
    /// The part's outline.
    pub outline: Outline,
    /// Its holes.
    pub holes: Vec<Outline>,
    /// Warnings for people.
    pub warnings: Vec<String>,
}

fn list(names: &[&str]) -> String {
    list_at_most(names, 10, ", ")
}

/// The first `max` of `names` joined by `sep`, and how many more there are.
pub fn list_at_most(names: &[&str], max: usize, sep: &str) -> String {
    let mut s = names
        .iter()
        .take(max)
        .copied()
        .collect::<Vec<_>>()
        .join(sep);
    if names.len() > max {
        s.push_str(&format!(" and {} more", names.len() - max));
    }
    s
}

/// Whether a chain of curves closes: its ends meet within the join tolerance of its
/// size.
pub fn closes(curves: &[Curve]) -> bool {
    closes_at(
        curves,
        curves[0].arc.start(),
        curves[curves.len() - 1].arc.end(),
    )
}

/// Whether a chain of curves from `s` to `e` closes (see [`closes`]).
pub fn closes_at(curves: &[Curve], s: Point, e: Point) -> bool {
    let pts: Vec<Point> = curves.iter().flat_map(|c| c.arc.sample(4)).collect();
    let (lo, hi) = bounding_box(pts);
    (s - e).hypot() <= crate::tolerance::JOIN_REL * (hi - lo).hypot()
}

/// The join tolerance of a drawing: how far apart the ends of two pieces may lie and
/// still be joined into one outline. CAD exports close their loops only to the precision
/// they write (`1e-7` to `1e-4` of a unit), so the default is
/// [`JOIN_DRAWING_REL`](crate::tolerance::JOIN_DRAWING_REL) of the drawing's size;
/// `--join-tolerance` sets it, as a length in the part's units (those after `--units`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JoinTolerance {
    /// The tolerance, in the drawing's coordinates.
    pub tol: f64,
    /// The rounding of the drawing's coordinates,
    /// [`JOIN_REL`](crate::tolerance::JOIN_REL) of its size: a gap no wider is no gap.
    pub rounding: f64,
    /// The drawing's size (the diagonal of its bounding box), in its coordinates.
    pub size: f64,
    /// The part's units per unit of the drawing (the conversion `--units` makes).
    pub scale: f64,
    /// Whether `--join-tolerance` gave it.
    pub given: bool,
}

impl JoinTolerance {
    /// The tolerance for a drawing of the given size whose unit is `source_mm`
    /// millimetres long (where it says).
    pub fn new(
        opts: &ReadOptions,
        size: f64,
        source_mm: Option<f64>,
    ) -> Result<JoinTolerance, PartError> {
        let scale = units::part_per_file(source_mm, opts);
        let rounding = crate::tolerance::JOIN_REL * size;
        let tol = units::join_tolerance(size, source_mm, opts)?;
        Ok(JoinTolerance {
            tol: tol.max(rounding),
            rounding,
            size,
            scale,
            given: opts.join_tolerance.is_some(),
        })
    }

    /// A length of the drawing in the part's units, for messages (`1.414e-4`).
    pub fn show(&self, d: f64) -> String {
        format!("{:.3e}", d * self.scale)
    }

    /// A `--join-tolerance` (in the part's units) that joins ends `d` apart: `d` rounded
    /// up to two significant digits.
    pub fn suggest(&self, d: f64) -> String {
        let x = d * self.scale;
        let e = x.log10().floor() - 1.0;
        let step = 10f64.powf(e);
        format!("{:.1e}", (x / step).floor() * step + step)
    }
}

/// Chooses the part among closed outlines: the one of largest area among `candidates`
/// (every outline when `None`) is the part's outline; the outlines inside it, and not
/// inside another of them, are its holes (an outline that crosses it is taken as a hole,
/// so that validation says where they meet). The rest are named in a warning; `how`
/// tells how to choose another (`--element ID`).
pub fn assemble(
    outlines: Vec<Outline>,
    candidates: Option<&[usize]>,
    how: &str,
) -> Result<Assembly, PartError> {
    let all: Vec<usize> = (0..outlines.len()).collect();
    let cands = candidates.unwrap_or(&all);
    let Some(&main) = cands
        .iter()
        .max_by(|&&a, &&b| outlines[a].area.total_cmp(&outlines[b].area))
    else {
        return Err(PartError::new("", "the drawing has no closed outline"));
    };
    let mut warnings = Vec::new();
    let top = outlines[main].area;
    let ties: Vec<&str> = cands
        .iter()
        .filter(|&&i| i != main && (outlines[i].area - top).abs() <= 1e-9 * top)
        .map(|&i| outlines[i].name.as_str())
        .collect();
    if !ties.is_empty() {
        warnings.push(format!(
            "{} has as large an area as {}: reading {} (choose with {how})",
            outlines[main].name,
            list(&ties),
            outlines[main].name
        ));
    }
    let mut inner = Vec::new();
    let mut outside = Vec::new();
    for (i, o) in outlines.iter().enumerate() {
        if i == main {
            continue;
        }
        match outlines[main].locate(o) {
            Where::Outside => outside.push(i),
            _ if o.area >= top => outside.push(i),
            _ => inner.push(i),
        }
    }
    // Holes: inner outlines not inside another inner outline (those are islands).
    inner.sort_by(|&a, &b| outlines[b].area.total_cmp(&outlines[a].area));
    let mut holes: Vec<usize> = Vec::new();
    let mut islands = Vec::new();
    for &i in &inner {
        crate::cancel::checkpoint();
        if holes
            .iter()
            .any(|&h| outlines[h].locate(&outlines[i]) == Where::Inside)
        {
            islands.push(i);
        } else {
            holes.push(i);
        }
    }
    holes.sort_unstable();
    let main_name = outlines[main].name.clone();
    if !outside.is_empty() {
        let names: Vec<&str> = outside.iter().map(|&i| outlines[i].name.as_str()).collect();
        warnings.push(format!(
            "read {main_name}, the closed outline of largest area, as the part; {} other closed outline{} outside it {} not read: {} (choose another with {how})",
            names.len(),
            if names.len() == 1 { "" } else { "s" },
            if names.len() == 1 { "is" } else { "are" },
            list(&names)
        ));
    }
    if !islands.is_empty() {
        let names: Vec<&str> = islands.iter().map(|&i| outlines[i].name.as_str()).collect();
        warnings.push(format!(
            "{} closed outline{} inside holes of {main_name} {} not read (a part inside a hole is another part): {}",
            names.len(),
            if names.len() == 1 { "" } else { "s" },
            if names.len() == 1 { "is" } else { "are" },
            list(&names)
        ));
    }
    let mut slots: Vec<Option<Outline>> = outlines.into_iter().map(Some).collect();
    let outline = slots[main].take().expect("chosen once");
    let holes = holes
        .iter()
        .map(|&h| slots[h].take().expect("each hole once"))
        .collect();
    Ok(Assembly {
        outline,
        holes,
        warnings,
    })
}

/// Validates the chosen part: its places for errors, `--units`, [`crate::part::Part::new`].
/// `source_mm` is the length of one coordinate in millimetres, where the drawing says.
pub fn finish(
    name: String,
    units_name: Option<String>,
    source_mm: Option<f64>,
    asm: Assembly,
    mut warnings: Vec<String>,
    opts: &ReadOptions,
) -> Result<Loaded, PartError> {
    warnings.extend(asm.warnings);
    let loops: Vec<&Outline> = std::iter::once(&asm.outline).chain(&asm.holes).collect();
    let places = Places::new(
        loops
            .iter()
            .map(|o| LoopPlaces {
                whole: o.name.clone(),
                arcs: o.curves.iter().map(|c| c.place.clone()).collect(),
            })
            .collect(),
    );
    let arcs = |o: &Outline| LoopInput::Arcs(o.curves.iter().map(|c| c.arc.clone()).collect());
    let input = PartInput {
        name,
        units: units_name,
        outline: arcs(&asm.outline),
        holes: asm.holes.iter().map(arcs).collect(),
        center_of_mass: None,
    };
    let input = units::apply_to_input(input, source_mm, opts)?;
    let part = input.build().map_err(|e| places.rename(e))?;
    Ok(Loaded {
        part,
        warnings,
        places,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_ellipse_becomes_exact_rational_quadratics() {
        let e = Ellipse {
            c: Point::new(1.0, 2.0),
            u: Vec2::new(3.0, 0.0),
            v: Vec2::new(0.0, 1.5),
            t0: 0.2,
            dt: 5.0,
        };
        let arcs = e.to_arcs(None, None);
        assert_eq!(arcs.len(), 4);
        for a in &arcs {
            for i in 0..=16 {
                let p = a.point(i as f64 / 16.0) - e.c;
                let q = (p.x / 3.0).powi(2) + (p.y / 1.5).powi(2);
                assert!((q - 1.0).abs() < 1e-14, "{q}");
            }
        }
        assert!((arcs[0].start() - e.start()).hypot() < 1e-15);
        assert!((arcs[3].end() - e.end()).hypot() < 1e-14);
    }

    #[test]
    fn a_circle_stays_circular_under_a_similarity_and_not_under_a_shear() {
        let c = CircularArc {
            center: Point::new(1.0, 1.0),
            radius: 2.0,
            start: 0.5,
            sweep: 2.0,
        };
        let m = Affine::rotate(0.3).then_scale(2.0);
        let out = transform_arc(&Arc::Circular(c), m);
        assert_eq!(out.len(), 1);
        let Arc::Circular(d) = out[0] else { panic!() };
        assert!((d.radius - 4.0).abs() < 1e-14 && (d.sweep - 2.0).abs() < 1e-15);
        let flip = Affine::new([1.0, 0.0, 0.0, -1.0, 0.0, 0.0]);
        let out = transform_arc(&Arc::Circular(c), flip);
        let Arc::Circular(d) = out[0] else { panic!() };
        assert!((d.sweep + 2.0).abs() < 1e-15);
        assert!((out[0].start() - flip * Arc::Circular(c).start()).hypot() < 1e-14);
        let shear = Affine::new([1.0, 0.0, 0.5, 1.0, 0.0, 0.0]);
        let out = transform_arc(&Arc::Circular(c), shear);
        assert!(out.len() == 2 && out.iter().all(|a| matches!(a, Arc::Bezier(_))));
        for a in &out {
            for i in 0..=8 {
                let p = a.point(i as f64 / 8.0);
                let q = shear.inverse() * p;
                assert!(((q - c.center).hypot() - 2.0).abs() < 1e-13);
            }
        }
    }
}
