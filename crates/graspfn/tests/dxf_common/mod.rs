//! For the DXF tests: shapes described as what they are (segments, circular arcs,
//! elliptical arcs, NURBS), written as DXF text the way drawing programs write it
//! ([`Dxf`]), and an oracle that knows nothing of graspfn's reader: each shape flattened
//! densely (de Boor's algorithm for the splines, the parametric forms for the rest),
//! its area by the shoelace formula and its diameter `d(θ)` as the width of the
//! flattening's convex hull.

#![allow(dead_code)]

use std::f64::consts::{PI, TAU};
use std::fmt::Write;

/// A point.
pub type P = (f64, f64);

/// A piece of an outline as the drawing means it.
#[derive(Clone, Debug)]
pub enum Seg {
    Line(P, P),
    /// Center, radius, start and end angles in degrees; counterclockwise.
    Arc(P, f64, f64, f64),
    /// Center, major axis (from the center), ratio, start and end parameters (radians).
    Ellipse(P, P, f64, f64, f64),
    /// Degree, knots, control points, weights.
    Spline(usize, Vec<f64>, Vec<P>, Vec<f64>),
}

/// de Boor's algorithm in homogeneous coordinates, written for the oracle.
fn de_boor(p: usize, knots: &[f64], ctrl: &[P], w: &[f64], u: f64) -> P {
    let n = ctrl.len() - 1;
    let mut k = p;
    while k < n && knots[k + 1] <= u {
        k += 1;
    }
    let mut d: Vec<[f64; 3]> = (0..=p)
        .map(|j| {
            let (c, wt) = (ctrl[j + k - p], w[j + k - p]);
            [c.0 * wt, c.1 * wt, wt]
        })
        .collect();
    for r in 1..=p {
        for j in (r..=p).rev() {
            let i = j + k - p;
            let a = (u - knots[i]) / (knots[i + 1 + p - r] - knots[i]);
            let prev = d[j - 1];
            for (x, y) in d[j].iter_mut().zip(prev) {
                *x = (1.0 - a) * y + a * *x;
            }
        }
    }
    (d[p][0] / d[p][2], d[p][1] / d[p][2])
}

impl Seg {
    /// The point at `t` in `[0, 1]`.
    pub fn at(&self, t: f64) -> P {
        match self {
            Seg::Line(a, b) => (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)),
            Seg::Arc(c, r, a0, a1) => {
                let mut sweep = (a1 - a0).rem_euclid(360.0);
                if sweep == 0.0 {
                    sweep = 360.0;
                }
                let a = (a0 + t * sweep).to_radians();
                (c.0 + r * a.cos(), c.1 + r * a.sin())
            }
            Seg::Ellipse(c, u, ratio, t0, t1) => {
                let mut dt = (t1 - t0).rem_euclid(TAU);
                if dt == 0.0 {
                    dt = TAU;
                }
                let s = t0 + t * dt;
                let v = (-u.1 * ratio, u.0 * ratio);
                (
                    c.0 + u.0 * s.cos() + v.0 * s.sin(),
                    c.1 + u.1 * s.cos() + v.1 * s.sin(),
                )
            }
            Seg::Spline(p, k, c, w) => {
                let (a, b) = (k[*p], k[c.len()]);
                let u = a + t * (b - a);
                de_boor(*p, k, c, w, u.min(b - 1e-13 * (b - a)).max(a))
            }
        }
    }
}

/// A shape: its outline and holes, each a closed loop of pieces in order.
#[derive(Clone, Debug)]
pub struct Shape {
    pub outline: Vec<Seg>,
    pub holes: Vec<Vec<Seg>>,
}

/// Samples of each piece of a loop.
pub const DENSE: usize = 20_000;

fn flatten(l: &[Seg]) -> Vec<P> {
    let mut pts = Vec::new();
    for s in l {
        let n = if matches!(s, Seg::Line(..)) { 1 } else { DENSE };
        pts.extend((0..n).map(|i| s.at(i as f64 / n as f64)));
    }
    pts
}

fn shoelace(p: &[P]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a.0 * b.1 - a.1 * b.0
        })
        .sum::<f64>()
        / 2.0
}

fn hull(mut p: Vec<P>) -> Vec<P> {
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let cross = |o: P, a: P, b: P| (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0);
    let mut h: Vec<P> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let it: Box<dyn Iterator<Item = &P>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in it {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// The oracle's numbers for a shape.
pub struct Truth {
    pub area: f64,
    hull: Vec<P>,
    pub size: f64,
}

impl Truth {
    pub fn of(s: &Shape) -> Truth {
        let outline = flatten(&s.outline);
        let area = shoelace(&outline).abs()
            - s.holes
                .iter()
                .map(|h| shoelace(&flatten(h)).abs())
                .sum::<f64>();
        let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
        for p in &outline {
            lo = (lo.0.min(p.0), lo.1.min(p.1));
            hi = (hi.0.max(p.0), hi.1.max(p.1));
        }
        Truth {
            area,
            hull: hull(outline),
            size: ((hi.0 - lo.0).powi(2) + (hi.1 - lo.1).powi(2)).sqrt(),
        }
    }

    /// The width between jaws at the angle `θ` (radians): the extent along
    /// `(−sin θ, cos θ)`.
    pub fn d(&self, th: f64) -> f64 {
        let n = (-th.sin(), th.cos());
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for p in &self.hull {
            let v = p.0 * n.0 + p.1 * n.1;
            lo = lo.min(v);
            hi = hi.max(v);
        }
        hi - lo
    }

    /// The least and greatest width over a grid of angles.
    pub fn range(&self) -> (f64, f64) {
        (0..7200)
            .map(|i| self.d(i as f64 * PI / 7200.0))
            .fold((f64::MAX, f64::MIN), |(a, b), d| (a.min(d), b.max(d)))
    }
}

/// Checks a part read from a drawing against the oracle: the area to `area_rel`, and
/// the diameter's extrema to `tol`: each extremum's value is the width at its angle, the
/// smallest minimum is no wider than any angle of the grid, the largest maximum no
/// narrower.
pub fn assert_matches(part: &graspfn::Part, truth: &Truth, area_rel: f64, tol: f64, what: &str) {
    let a = graspfn::analyze(part).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(
        (a.area - truth.area).abs() <= area_rel * truth.area,
        "{what}: area {} vs {}",
        a.area,
        truth.area
    );
    let ex = &a.diameter.extrema;
    let (lo, hi) = truth.range();
    if ex.is_empty() {
        // A constant width (a disc): no extrema, and the oracle's width constant.
        assert!(
            hi - lo <= tol,
            "{what}: no extrema, but the width runs {lo} to {hi}"
        );
        return;
    }
    for e in ex {
        let d = truth.d(e.angle);
        assert!(
            (e.value - d).abs() <= tol,
            "{what}: {:?} at {}°: {} vs the width there {d}",
            e.kind,
            e.angle.to_degrees(),
            e.value
        );
    }
    let min = ex.iter().map(|e| e.value).fold(f64::MAX, f64::min);
    let max = ex.iter().map(|e| e.value).fold(f64::MIN, f64::max);
    assert!(min <= lo + tol, "{what}: smallest extremum {min} vs {lo}");
    assert!(max >= hi - tol, "{what}: largest extremum {max} vs {hi}");
}

// ------------------------------------------------------------------- the writer

/// DXF text as a program writes it: its version, whether entities carry handles and
/// subclass markers, its line ends, and how many decimals it writes.
pub struct Dxf {
    pub version: &'static str,
    pub handles: bool,
    pub subclass: bool,
    pub crlf: bool,
    pub decimals: Option<usize>,
    pub header: Vec<(i32, String, String)>,
    next: u32,
    blocks: String,
    entities: String,
    in_block: bool,
}

impl Dxf {
    /// LibreCAD's R12: AC1009, no handles, no subclass markers.
    pub fn r12() -> Dxf {
        Dxf::new("AC1009", false, false)
    }
    /// R2000 and later with handles and subclass markers (ezdxf, AutoCAD, SolidWorks).
    pub fn new(version: &'static str, handles: bool, subclass: bool) -> Dxf {
        Dxf {
            version,
            handles,
            subclass,
            crlf: false,
            decimals: None,
            header: Vec::new(),
            next: 0x20,
            blocks: String::new(),
            entities: String::new(),
            in_block: false,
        }
    }
    /// A header variable.
    pub fn var(mut self, name: &str, code: i32, value: &str) -> Dxf {
        self.header
            .push((code, name.to_string(), value.to_string()));
        self
    }

    fn num(&self, x: f64) -> String {
        match self.decimals {
            Some(d) => format!("{x:.d$}"),
            None => format!("{x:?}"),
        }
    }
    fn out(&mut self) -> &mut String {
        if self.in_block {
            &mut self.blocks
        } else {
            &mut self.entities
        }
    }
    fn pair(&mut self, code: i32, value: &str) {
        let s = format!("{code:>3}\n{value}\n");
        self.out().push_str(&s);
    }
    fn xy(&mut self, code: i32, p: P) {
        let (x, y) = (self.num(p.0), self.num(p.1));
        self.pair(code, &x);
        self.pair(code + 10, &y);
        self.pair(code + 20, "0.0");
    }
    fn extrusion(&mut self, z: f64) {
        self.pair(210, "0.0");
        self.pair(220, "0.0");
        self.f(230, z);
    }
    fn f(&mut self, code: i32, x: f64) {
        let s = self.num(x);
        self.pair(code, &s);
    }
    /// Starts an entity: type, handle, layer, subclass markers.
    fn start(&mut self, kind: &str, layer: &str, classes: &[&str]) {
        self.pair(0, kind);
        if self.handles {
            let h = format!("{:X}", self.next);
            self.next += 1;
            self.pair(5, &h);
        }
        if self.subclass {
            self.pair(100, "AcDbEntity");
        }
        self.pair(8, layer);
        if self.subclass {
            for c in classes {
                self.pair(100, c);
            }
        }
    }

    pub fn line(&mut self, layer: &str, a: P, b: P) -> &mut Self {
        self.start("LINE", layer, &["AcDbLine"]);
        self.xy(10, a);
        self.xy(11, b);
        self
    }
    /// An ARC; `mirrored` writes it in the object coordinates of extrusion (0, 0, −1),
    /// as AutoCAD does for an arc mirrored in the drawing.
    pub fn arc(
        &mut self,
        layer: &str,
        c: P,
        r: f64,
        a0: f64,
        a1: f64,
        mirrored: bool,
    ) -> &mut Self {
        self.start("ARC", layer, &["AcDbCircle"]);
        if mirrored {
            // The world's arc from a0 to a1 counterclockwise is, in the OCS x → −x, the
            // arc from 180 − a1 to 180 − a0 counterclockwise, about (−cx, cy).
            self.xy(10, (-c.0, c.1));
            self.f(40, r);
            self.extrusion(-1.0);
            if self.subclass {
                self.pair(100, "AcDbArc");
            }
            self.f(50, 180.0 - a1);
            self.f(51, 180.0 - a0);
        } else {
            self.xy(10, c);
            self.f(40, r);
            if self.subclass {
                self.pair(100, "AcDbArc");
            }
            self.f(50, a0);
            self.f(51, a1);
        }
        self
    }
    pub fn circle(&mut self, layer: &str, c: P, r: f64) -> &mut Self {
        self.start("CIRCLE", layer, &["AcDbCircle"]);
        self.xy(10, c);
        self.f(40, r);
        self
    }
    pub fn ellipse(&mut self, layer: &str, c: P, u: P, ratio: f64, t0: f64, t1: f64) -> &mut Self {
        self.start("ELLIPSE", layer, &["AcDbEllipse"]);
        self.xy(10, c);
        self.xy(11, u);
        self.f(40, ratio);
        self.f(41, t0);
        self.f(42, t1);
        self
    }
    /// An LWPOLYLINE of `(x, y, bulge)` vertices.
    pub fn lwpolyline(&mut self, layer: &str, v: &[(f64, f64, f64)], closed: bool) -> &mut Self {
        self.start("LWPOLYLINE", layer, &["AcDbPolyline"]);
        self.pair(90, &v.len().to_string());
        self.pair(70, if closed { "1" } else { "0" });
        for &(x, y, b) in v {
            self.f(10, x);
            self.f(20, y);
            if b != 0.0 {
                self.f(42, b);
            }
        }
        self
    }
    /// A POLYLINE with VERTEX entities and a SEQEND; `flags` 1 closed, 8 3D.
    pub fn polyline(&mut self, layer: &str, v: &[(f64, f64, f64)], flags: i32) -> &mut Self {
        let class = if flags & 8 != 0 {
            "AcDb3dPolyline"
        } else {
            "AcDb2dPolyline"
        };
        self.start("POLYLINE", layer, &[class]);
        self.pair(66, "1");
        self.xy(10, (0.0, 0.0));
        self.pair(70, &flags.to_string());
        for &(x, y, b) in v {
            let vclass = if flags & 8 != 0 {
                "AcDb3dPolylineVertex"
            } else {
                "AcDb2dVertex"
            };
            self.start("VERTEX", layer, &["AcDbVertex", vclass]);
            self.xy(10, (x, y));
            if b != 0.0 {
                self.f(42, b);
            }
            self.pair(70, if flags & 8 != 0 { "32" } else { "0" });
        }
        self.start("SEQEND", layer, &[]);
        self
    }
    /// A SPLINE by control points (weights written where not all 1).
    pub fn spline(
        &mut self,
        layer: &str,
        deg: usize,
        knots: &[f64],
        ctrl: &[P],
        w: &[f64],
        flags: i32,
    ) -> &mut Self {
        self.start("SPLINE", layer, &["AcDbSpline"]);
        self.extrusion(1.0);
        let rational = w.iter().any(|&x| x != 1.0);
        self.pair(70, &(flags | if rational { 4 } else { 0 }).to_string());
        self.pair(71, &deg.to_string());
        self.pair(72, &knots.len().to_string());
        self.pair(73, &ctrl.len().to_string());
        self.pair(74, "0");
        self.pair(42, "0.0000001");
        self.pair(43, "0.0000001");
        for &k in knots {
            self.f(40, k);
        }
        if rational {
            for &x in w {
                self.f(41, x);
            }
        }
        for &c in ctrl {
            self.xy(10, c);
        }
        self
    }
    /// A SPLINE given by fit points alone.
    pub fn fit_spline(&mut self, layer: &str, fit: &[P]) -> &mut Self {
        self.start("SPLINE", layer, &["AcDbSpline"]);
        self.pair(70, "8");
        self.pair(71, "3");
        self.pair(72, "0");
        self.pair(73, "0");
        self.pair(74, &fit.len().to_string());
        for &c in fit {
            self.xy(11, c);
        }
        self
    }
    pub fn text(&mut self, layer: &str, at: P, s: &str) -> &mut Self {
        self.start("TEXT", layer, &["AcDbText"]);
        self.xy(10, at);
        self.f(40, 2.5);
        self.pair(1, s);
        self
    }
    pub fn point(&mut self, layer: &str, at: P) -> &mut Self {
        self.start("POINT", layer, &["AcDbPoint"]);
        self.xy(10, at);
        self
    }
    pub fn insert(
        &mut self,
        layer: &str,
        block: &str,
        at: P,
        scale: (f64, f64),
        rot: f64,
    ) -> &mut Self {
        self.start("INSERT", layer, &["AcDbBlockReference"]);
        self.pair(2, block);
        self.xy(10, at);
        self.f(41, scale.0);
        self.f(42, scale.1);
        self.f(50, rot);
        self
    }
    /// Entities written from now on go into the block `name` with base point `base`,
    /// until [`Dxf::end_block`].
    pub fn block(&mut self, name: &str, base: P) -> &mut Self {
        self.in_block = true;
        self.start("BLOCK", "0", &["AcDbBlockBegin"]);
        self.pair(2, name);
        self.pair(70, "0");
        self.xy(10, base);
        self.pair(3, name);
        self
    }
    pub fn end_block(&mut self) -> &mut Self {
        self.start("ENDBLK", "0", &["AcDbBlockEnd"]);
        self.in_block = false;
        self
    }

    /// Each piece of a loop as its own entity (LINE, ARC, ELLIPSE, SPLINE).
    pub fn entities_of(&mut self, layer: &str, l: &[Seg]) -> &mut Self {
        for s in l {
            match s {
                Seg::Line(a, b) => self.line(layer, *a, *b),
                Seg::Arc(c, r, a0, a1) => self.arc(layer, *c, *r, *a0, *a1, false),
                Seg::Ellipse(c, u, ratio, t0, t1) => self.ellipse(layer, *c, *u, *ratio, *t0, *t1),
                Seg::Spline(p, k, c, w) => self.spline(layer, *p, k, c, w, 8),
            };
        }
        self
    }

    /// The whole file.
    pub fn finish(&self) -> String {
        let mut s = String::new();
        let mut pair = |c: i32, v: &str| {
            let _ = write!(s, "{c:>3}\n{v}\n");
        };
        pair(0, "SECTION");
        pair(2, "HEADER");
        pair(9, "$ACADVER");
        pair(1, self.version);
        for (code, name, value) in &self.header {
            pair(9, name);
            pair(*code, value);
        }
        pair(0, "ENDSEC");
        let mut s2 = s;
        if !self.blocks.is_empty() {
            s2.push_str("  0\nSECTION\n  2\nBLOCKS\n");
            s2.push_str(&self.blocks);
            s2.push_str("  0\nENDSEC\n");
        }
        s2.push_str("  0\nSECTION\n  2\nENTITIES\n");
        s2.push_str(&self.entities);
        s2.push_str("  0\nENDSEC\n  0\nEOF\n");
        if self.crlf {
            s2.replace('\n', "\r\n")
        } else {
            s2
        }
    }
}

/// A loop of cubic Bézier pieces through the corners of a polygon, each piece one
/// clamped single-span SPLINE: a smooth closed blob of size about `r`.
pub fn bezier_blob(n: usize, r: f64, wobble: f64) -> Vec<Seg> {
    let pt = |k: usize| {
        let a = TAU * k as f64 / n as f64;
        let rr = r * (1.0 + wobble * (3.0 * a).cos());
        (rr * a.cos(), rr * a.sin())
    };
    let tangent = |k: usize| {
        let (a, b) = (pt((k + n - 1) % n), pt((k + 1) % n));
        ((b.0 - a.0) / 6.0, (b.1 - a.1) / 6.0)
    };
    (0..n)
        .map(|k| {
            let (p0, p3) = (pt(k), pt((k + 1) % n));
            let (t0, t3) = (tangent(k), tangent((k + 1) % n));
            let ctrl = vec![
                p0,
                (p0.0 + t0.0, p0.1 + t0.1),
                (p3.0 - t3.0, p3.1 - t3.1),
                p3,
            ];
            Seg::Spline(3, vec![0., 0., 0., 0., 1., 1., 1., 1.], ctrl, vec![1.0; 4])
        })
        .collect()
}

/// The same loop with every spline's last control point moved by `gap` (in a direction
/// that turns from piece to piece), as fitted exports leave their loops.
pub fn with_gaps(l: &[Seg], gap: f64) -> Vec<Seg> {
    l.iter()
        .enumerate()
        .map(|(k, s)| match s {
            Seg::Spline(p, kn, c, w) => {
                let mut c = c.clone();
                let a = 1.3 * k as f64;
                let last = c.len() - 1;
                c[last] = (c[last].0 + gap * a.cos(), c[last].1 + gap * a.sin());
                Seg::Spline(*p, kn.clone(), c, w.clone())
            }
            other => other.clone(),
        })
        .collect()
}

/// A rectangle `[x0, x1] × [y0, y1]` with corners rounded to `r`, counterclockwise from
/// the bottom edge.
pub fn rounded_rect(x0: f64, y0: f64, x1: f64, y1: f64, r: f64) -> Vec<Seg> {
    vec![
        Seg::Line((x0 + r, y0), (x1 - r, y0)),
        Seg::Arc((x1 - r, y0 + r), r, 270.0, 360.0),
        Seg::Line((x1, y0 + r), (x1, y1 - r)),
        Seg::Arc((x1 - r, y1 - r), r, 0.0, 90.0),
        Seg::Line((x1 - r, y1), (x0 + r, y1)),
        Seg::Arc((x0 + r, y1 - r), r, 90.0, 180.0),
        Seg::Line((x0, y1 - r), (x0, y0 + r)),
        Seg::Arc((x0 + r, y0 + r), r, 180.0, 270.0),
    ]
}

/// A circle as one arc.
pub fn circle(c: P, r: f64) -> Vec<Seg> {
    vec![Seg::Arc(c, r, 0.0, 360.0)]
}
