//! An independent reading of SVG drawings for the tests: every path, shape and
//! transform flattened densely into polygons (its own path-data tokenizer, arc
//! conversion, transform parser and `rect` rules, written from the SVG 2 text, none of
//! graspfn's reader), y turned up about the bottom of the viewBox, and the part chosen
//! by the README's rule: the ring of largest area, the rings inside it its holes.
//!
//! What is filled is read simply: `fill` and `stroke` from attributes, `style` and
//! `.class{…}` rules, inherited, `fill` black and `stroke` none by default; an element
//! neither filled nor stroked is not drawn. Flattening puts vertices on the curves, so the
//! flat part lies inside the true one by at most the sagitta of a step (`SAMPLES`
//! steps per curve: below `1e-6` of a radius).
#![allow(dead_code)]

use std::f64::consts::{PI, TAU};

/// Steps per curved piece.
pub const SAMPLES: usize = 1024;

pub type P = (f64, f64);

/// An affine map `[a b c d e f]` as SVG writes it: `x' = a x + c y + e`.
#[derive(Clone, Copy, Debug)]
pub struct M([f64; 6]);

impl M {
    pub const ID: M = M([1.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    pub fn apply(&self, p: P) -> P {
        let [a, b, c, d, e, f] = self.0;
        (a * p.0 + c * p.1 + e, b * p.0 + d * p.1 + f)
    }
    /// `self` after `o`: first `o`, then `self`.
    pub fn then_inner(&self, o: &M) -> M {
        let [a, b, c, d, e, f] = self.0;
        let [a2, b2, c2, d2, e2, f2] = o.0;
        M([
            a * a2 + c * b2,
            b * a2 + d * b2,
            a * c2 + c * d2,
            b * c2 + d * d2,
            a * e2 + c * f2 + e,
            b * e2 + d * f2 + f,
        ])
    }
}

fn numbers(s: &str) -> Vec<f64> {
    s.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| t.parse().unwrap())
        .collect()
}

/// A `transform` attribute.
pub fn transform(s: &str) -> M {
    let mut m = M::ID;
    let mut rest = s;
    while let Some(open) = rest.find('(') {
        let name = rest[..open].trim().trim_start_matches(',').trim();
        let close = rest.find(')').unwrap();
        let v = numbers(&rest[open + 1..close]);
        rest = &rest[close + 1..];
        let t = match name {
            "matrix" => M([v[0], v[1], v[2], v[3], v[4], v[5]]),
            "translate" => M([1.0, 0.0, 0.0, 1.0, v[0], *v.get(1).unwrap_or(&0.0)]),
            "scale" => M([v[0], 0.0, 0.0, *v.get(1).unwrap_or(&v[0]), 0.0, 0.0]),
            "rotate" => {
                let (s, c) = v[0].to_radians().sin_cos();
                let r = M([c, s, -s, c, 0.0, 0.0]);
                if v.len() == 3 {
                    let to = M([1.0, 0.0, 0.0, 1.0, v[1], v[2]]);
                    let back = M([1.0, 0.0, 0.0, 1.0, -v[1], -v[2]]);
                    to.then_inner(&r).then_inner(&back)
                } else {
                    r
                }
            }
            "skewX" => M([1.0, 0.0, v[0].to_radians().tan(), 1.0, 0.0, 0.0]),
            "skewY" => M([1.0, v[0].to_radians().tan(), 0.0, 1.0, 0.0, 0.0]),
            other => panic!("transform {other}"),
        };
        m = m.then_inner(&t);
    }
    m
}

/// A ring or an open chain of points, in the element's coordinates.
#[derive(Clone, Debug, Default)]
pub struct Chain {
    pub pts: Vec<P>,
    pub closed: bool,
}

/// Path data tokens: command letters and numbers (`1.5.5` is two numbers, `1e-3` one).
fn tokens(d: &str) -> Vec<Tok> {
    let b = d.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i] as char;
        if c.is_ascii_alphabetic() && c != 'e' && c != 'E' {
            out.push(Tok::Cmd(c));
            i += 1;
        } else if c == '-' || c == '+' || c == '.' || c.is_ascii_digit() {
            let start = i;
            i += 1;
            let mut dot = c == '.';
            while i < b.len() {
                let ch = b[i] as char;
                if ch.is_ascii_digit() {
                    i += 1;
                } else if ch == '.' && !dot {
                    dot = true;
                    i += 1;
                } else if (ch == 'e' || ch == 'E')
                    && i + 1 < b.len()
                    && ((b[i + 1] as char).is_ascii_digit() || b[i + 1] == b'-' || b[i + 1] == b'+')
                {
                    i += 2;
                    while i < b.len() && (b[i] as char).is_ascii_digit() {
                        i += 1;
                    }
                    break;
                } else {
                    break;
                }
            }
            out.push(Tok::Num(d[start..i].to_string()));
        } else {
            i += 1;
        }
    }
    out
}

#[derive(Clone, Debug)]
enum Tok {
    Cmd(char),
    Num(String),
}

fn lerp(a: P, b: P, t: f64) -> P {
    (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t)
}

fn cubic(p: [P; 4], t: f64) -> P {
    let u = 1.0 - t;
    let (b0, b1, b2, b3) = (u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t);
    (
        b0 * p[0].0 + b1 * p[1].0 + b2 * p[2].0 + b3 * p[3].0,
        b0 * p[0].1 + b1 * p[1].1 + b2 * p[2].1 + b3 * p[3].1,
    )
}

/// The SVG arc from `a` to `b` (SVG 2, implementation notes B.2.4), sampled.
fn arc(a: P, b: P, rx: f64, ry: f64, phi_deg: f64, large: bool, sweep: bool) -> Vec<P> {
    let (mut rx, mut ry) = (rx.abs(), ry.abs());
    if a == b {
        return vec![];
    }
    if rx == 0.0 || ry == 0.0 {
        return vec![b];
    }
    let (s, c) = phi_deg.to_radians().sin_cos();
    let dx = (a.0 - b.0) / 2.0;
    let dy = (a.1 - b.1) / 2.0;
    let x1 = c * dx + s * dy;
    let y1 = -s * dx + c * dy;
    let l = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry);
    if l > 1.0 {
        rx *= l.sqrt();
        ry *= l.sqrt();
    }
    let num = (rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1).max(0.0);
    let den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    let mut k = (num / den).sqrt();
    if large == sweep {
        k = -k;
    }
    let cx1 = k * rx * y1 / ry;
    let cy1 = -k * ry * x1 / rx;
    let cx = c * cx1 - s * cy1 + (a.0 + b.0) / 2.0;
    let cy = s * cx1 + c * cy1 + (a.1 + b.1) / 2.0;
    let ang = |ux: f64, uy: f64| uy.atan2(ux);
    let t1 = ang((x1 - cx1) / rx, (y1 - cy1) / ry);
    let mut dt = ang((-x1 - cx1) / rx, (-y1 - cy1) / ry) - t1;
    if sweep && dt < 0.0 {
        dt += TAU;
    }
    if !sweep && dt > 0.0 {
        dt -= TAU;
    }
    (1..=SAMPLES)
        .map(|i| {
            let t = t1 + dt * i as f64 / SAMPLES as f64;
            let (st, ct) = t.sin_cos();
            (
                cx + rx * ct * c - ry * st * s,
                cy + rx * ct * s + ry * st * c,
            )
        })
        .collect()
}

/// Path data as chains (each subpath one), flattened.
pub fn path(d: &str) -> Vec<Chain> {
    let toks = tokens(d);
    let mut chains: Vec<Chain> = Vec::new();
    let mut cur = Chain::default();
    let (mut pos, mut start) = ((0.0, 0.0), (0.0, 0.0));
    let mut last_c: Option<P> = None;
    let mut last_q: Option<P> = None;
    let mut i = 0;
    let mut cmd = ' ';
    let num = |i: &mut usize| -> f64 {
        match &toks[*i] {
            Tok::Num(s) => {
                *i += 1;
                s.parse().unwrap()
            }
            t => panic!("number expected, {t:?}"),
        }
    };
    // An arc flag: one character of a number token, which may hold more.
    let mut pending: Option<String> = None;
    while i < toks.len() || pending.is_some() {
        if pending.is_none() {
            if let Tok::Cmd(c) = toks[i] {
                cmd = c;
                i += 1;
                if c == 'Z' || c == 'z' {
                    if !cur.pts.is_empty() {
                        cur.closed = true;
                        chains.push(std::mem::take(&mut cur));
                    }
                    pos = start;
                    last_c = None;
                    last_q = None;
                    continue;
                }
            }
        }
        let rel = cmd.is_ascii_lowercase();
        let o = if rel { pos } else { (0.0, 0.0) };
        let pt = |i: &mut usize| {
            let x = num(i);
            let y = num(i);
            (x + o.0, y + o.1)
        };
        let (mut nc, mut nq) = (None, None);
        match cmd.to_ascii_uppercase() {
            'M' => {
                let p = pt(&mut i);
                if !cur.pts.is_empty() {
                    chains.push(std::mem::take(&mut cur));
                }
                cur.pts.push(p);
                pos = p;
                start = p;
                cmd = if rel { 'l' } else { 'L' };
            }
            'L' => {
                pos = pt(&mut i);
                cur.pts.push(pos);
            }
            'H' => {
                let x = num(&mut i);
                pos = (if rel { pos.0 + x } else { x }, pos.1);
                cur.pts.push(pos);
            }
            'V' => {
                let y = num(&mut i);
                pos = (pos.0, if rel { pos.1 + y } else { y });
                cur.pts.push(pos);
            }
            'C' | 'S' => {
                let p1 = if cmd.eq_ignore_ascii_case(&'C') {
                    pt(&mut i)
                } else {
                    last_c.map_or(pos, |c| (2.0 * pos.0 - c.0, 2.0 * pos.1 - c.1))
                };
                let p2 = pt(&mut i);
                let p3 = pt(&mut i);
                for k in 1..=SAMPLES {
                    cur.pts
                        .push(cubic([pos, p1, p2, p3], k as f64 / SAMPLES as f64));
                }
                nc = Some(p2);
                pos = p3;
            }
            'Q' | 'T' => {
                let p1 = if cmd.eq_ignore_ascii_case(&'Q') {
                    pt(&mut i)
                } else {
                    last_q.map_or(pos, |c| (2.0 * pos.0 - c.0, 2.0 * pos.1 - c.1))
                };
                let p2 = pt(&mut i);
                for k in 1..=SAMPLES {
                    let t = k as f64 / SAMPLES as f64;
                    cur.pts.push(lerp(lerp(pos, p1, t), lerp(p1, p2, t), t));
                }
                nq = Some(p1);
                pos = p2;
            }
            'A' => {
                let rx = num(&mut i);
                let ry = num(&mut i);
                let phi = num(&mut i);
                // Flags may be written together ("0 01 5 5" or "011 5 5").
                let flag = |i: &mut usize, pending: &mut Option<String>| -> bool {
                    let s = match pending.take() {
                        Some(s) => s,
                        None => match &toks[*i] {
                            Tok::Num(s) => {
                                *i += 1;
                                s.clone()
                            }
                            t => panic!("flag expected, {t:?}"),
                        },
                    };
                    let (f, rest) = s.split_at(1);
                    if !rest.is_empty() {
                        *pending = Some(rest.to_string());
                    }
                    f == "1"
                };
                let large = flag(&mut i, &mut pending);
                let sweep = flag(&mut i, &mut pending);
                let x = match pending.take() {
                    Some(s) => s.parse::<f64>().unwrap(),
                    None => num(&mut i),
                };
                let y = num(&mut i);
                let to = (x + o.0, y + o.1);
                let pts = arc(pos, to, rx, ry, phi, large, sweep);
                cur.pts.extend(pts);
                pos = to;
            }
            c => panic!("command {c}"),
        }
        last_c = nc;
        last_q = nq;
    }
    if !cur.pts.is_empty() {
        chains.push(cur);
    }
    chains
}

/// The ring of an ellipse (or circle) about `(cx, cy)`.
fn ellipse(cx: f64, cy: f64, rx: f64, ry: f64) -> Chain {
    let n = 4 * SAMPLES;
    Chain {
        pts: (0..n)
            .map(|i| {
                let t = TAU * i as f64 / n as f64;
                (cx + rx * t.cos(), cy + ry * t.sin())
            })
            .collect(),
        closed: true,
    }
}

/// A rect by SVG 2's rules for `rx`/`ry`: `auto` takes the other, clamped to half the
/// side, zero makes square corners.
pub fn rect(x: f64, y: f64, w: f64, h: f64, rx: Option<f64>, ry: Option<f64>) -> Chain {
    let (rx, ry) = match (rx, ry) {
        (None, None) => (0.0, 0.0),
        (Some(a), None) => (a, a),
        (None, Some(b)) => (b, b),
        (Some(a), Some(b)) => (a, b),
    };
    let (rx, ry) = (rx.min(w / 2.0), ry.min(h / 2.0));
    if rx == 0.0 || ry == 0.0 {
        return Chain {
            pts: vec![(x, y), (x + w, y), (x + w, y + h), (x, y + h)],
            closed: true,
        };
    }
    let mut pts = Vec::new();
    let corners = [
        (x + w - rx, y + ry, -PI / 2.0),
        (x + w - rx, y + h - ry, 0.0),
        (x + rx, y + h - ry, PI / 2.0),
        (x + rx, y + ry, PI),
    ];
    for (cx, cy, t0) in corners {
        for k in 0..=SAMPLES {
            let t = t0 + PI / 2.0 * k as f64 / SAMPLES as f64;
            pts.push((cx + rx * t.cos(), cy + ry * t.sin()));
        }
    }
    Chain { pts, closed: true }
}

/// A length in px (bare numbers and the absolute units of the corpus).
pub fn len(s: &str) -> f64 {
    let s = s.trim();
    for (u, k) in [
        ("mm", 96.0 / 25.4),
        ("px", 1.0),
        ("in", 96.0),
        ("pt", 96.0 / 72.0),
    ] {
        if let Some(n) = s.strip_suffix(u) {
            return n.trim().parse::<f64>().unwrap() * k;
        }
    }
    s.parse().unwrap()
}

/// `.class{fill:…; stroke:…}` rules of the drawing's `<style>` elements: class,
/// property and whether it paints.
fn class_paints(doc: &roxmltree::Document) -> Vec<(String, String, bool)> {
    let mut out = Vec::new();
    for n in doc.descendants().filter(|n| n.tag_name().name() == "style") {
        let text: String = n.children().filter_map(|c| c.text()).collect();
        for rule in text.split('}') {
            let Some((sel, body)) = rule.split_once('{') else {
                continue;
            };
            for d in body.split(';') {
                let Some((k, v)) = d.split_once(':') else {
                    continue;
                };
                let k = k.trim();
                if k == "fill" || k == "stroke" {
                    for s in sel.split(',') {
                        if let Some(c) = s.trim().strip_prefix('.') {
                            out.push((c.to_string(), k.to_string(), v.trim() != "none"));
                        }
                    }
                }
            }
        }
    }
    out
}

fn style_of<'a>(n: roxmltree::Node<'a, 'a>, key: &str) -> Option<String> {
    let inline = n.attribute("style").and_then(|s| {
        s.split(';').find_map(|d| {
            let (k, v) = d.split_once(':')?;
            (k.trim() == key).then(|| v.trim().to_string())
        })
    });
    inline.or_else(|| n.attribute(key).map(|v| v.trim().to_string()))
}

/// Every drawn chain of the drawing, in the part's frame (y up about the viewBox's
/// bottom), with whether its element is filled.
pub fn drawing(text: &str) -> Vec<(Chain, bool)> {
    let doc = roxmltree::Document::parse_with_options(
        text,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .unwrap();
    let root = doc.root_element();
    let bottom = match root.attribute("viewBox") {
        Some(v) => {
            let v = numbers(v);
            v[1] + v[3]
        }
        None => root.attribute("height").map_or(0.0, len),
    };
    let flip = M([1.0, 0.0, 0.0, -1.0, 0.0, bottom]);
    let classes = class_paints(&doc);
    let mut out = Vec::new();
    fn visit<'a>(
        n: roxmltree::Node<'a, 'a>,
        m: M,
        (filled, stroked): (bool, bool),
        classes: &[(String, String, bool)],
        out: &mut Vec<(Chain, bool)>,
    ) {
        let tag = n.tag_name().name();
        if [
            "defs", "clipPath", "mask", "symbol", "marker", "pattern", "text", "style", "metadata",
            "title",
        ]
        .contains(&tag)
        {
            return;
        }
        if style_of(n, "display").as_deref() == Some("none") {
            return;
        }
        let m = match n.attribute("transform") {
            Some(t) => m.then_inner(&transform(t)),
            None => m,
        };
        let (mut filled, mut stroked) = (filled, stroked);
        for c in n.attribute("class").unwrap_or("").split_whitespace() {
            for (_, k, f) in classes.iter().filter(|(k, _, _)| k == c) {
                if k == "fill" {
                    filled = *f;
                } else {
                    stroked = *f;
                }
            }
        }
        if let Some(f) = style_of(n, "fill") {
            filled = f != "none";
        }
        if let Some(f) = style_of(n, "stroke") {
            stroked = f != "none";
        }
        if !filled && !stroked && n.tag_name().name() != "g" && n.tag_name().name() != "svg" {
            return;
        }
        let a = |k: &str| n.attribute(k).map(len);
        let z = |k: &str| a(k).unwrap_or(0.0);
        let chains: Vec<Chain> = match tag {
            "path" => path(n.attribute("d").unwrap_or("")),
            "rect" => vec![rect(
                z("x"),
                z("y"),
                z("width"),
                z("height"),
                a("rx"),
                a("ry"),
            )],
            "circle" => vec![ellipse(z("cx"), z("cy"), z("r"), z("r"))],
            "ellipse" => vec![ellipse(z("cx"), z("cy"), z("rx"), z("ry"))],
            "polygon" | "polyline" => {
                let v = numbers(n.attribute("points").unwrap_or(""));
                vec![Chain {
                    pts: v.chunks(2).map(|c| (c[0], c[1])).collect(),
                    closed: tag == "polygon",
                }]
            }
            "line" => vec![Chain {
                pts: vec![(z("x1"), z("y1")), (z("x2"), z("y2"))],
                closed: false,
            }],
            _ => {
                for c in n.children().filter(|c| c.is_element()) {
                    visit(c, m, (filled, stroked), classes, out);
                }
                vec![]
            }
        };
        for c in chains {
            let pts = c.pts.iter().map(|&p| m.apply(p)).collect();
            out.push((
                Chain {
                    pts,
                    closed: c.closed,
                },
                filled && tag != "line",
            ));
        }
    }
    visit(root, flip, (true, false), &classes, &mut out);
    out
}

pub fn area(pts: &[P]) -> f64 {
    let n = pts.len();
    (0..n)
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            a.0 * b.1 - a.1 * b.0
        })
        .sum::<f64>()
        / 2.0
}

pub fn inside(poly: &[P], p: P) -> bool {
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) / (b.1 - a.1) * (b.0 - a.0) {
            c = !c;
        }
    }
    c
}

/// The part as the oracle reads it: its outline's points and its area (the outline's
/// less its holes'), and how many holes.
pub struct Oracle {
    pub outline: Vec<P>,
    pub area: f64,
    pub holes: usize,
}

/// The oracle's part of a drawing: rings are the closed chains, the open chains of
/// filled elements (closed by a straight line), and open chains whose ends meet to
/// `join` (relative to the drawing's size).
pub fn part(text: &str, join: f64) -> Oracle {
    let all = drawing(text);
    let pts: Vec<P> = all
        .iter()
        .flat_map(|(c, _)| c.pts.iter().copied())
        .collect();
    let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
    for p in &pts {
        lo = (lo.0.min(p.0), lo.1.min(p.1));
        hi = (hi.0.max(p.0), hi.1.max(p.1));
    }
    let size = ((hi.0 - lo.0).powi(2) + (hi.1 - lo.1).powi(2)).sqrt();
    let rings: Vec<Vec<P>> = all
        .into_iter()
        .filter(|(c, filled)| {
            let (a, b) = (c.pts[0], c.pts[c.pts.len() - 1]);
            let gap = ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
            c.closed || *filled || gap <= join * size
        })
        .map(|(c, _)| c.pts)
        .filter(|r| r.len() > 2 && area(r).abs() > 1e-12 * size * size)
        .collect();
    let main = (0..rings.len())
        .max_by(|&a, &b| area(&rings[a]).abs().total_cmp(&area(&rings[b]).abs()))
        .expect("a ring");
    let mut inner: Vec<usize> = (0..rings.len())
        .filter(|&i| i != main && inside(&rings[main], rings[i][0]))
        .collect();
    inner.sort_by(|&a, &b| area(&rings[b]).abs().total_cmp(&area(&rings[a]).abs()));
    let mut holes: Vec<usize> = Vec::new();
    for i in inner {
        if !holes.iter().any(|&h| inside(&rings[h], rings[i][0])) {
            holes.push(i);
        }
    }
    let a = area(&rings[main]).abs() - holes.iter().map(|&h| area(&rings[h]).abs()).sum::<f64>();
    Oracle {
        outline: rings[main].clone(),
        area: a,
        holes: holes.len(),
    }
}

/// The width of the points across the jaw direction `theta` (the normal is `theta +
/// 90°`): graspfn's `d(θ)`.
pub fn width(pts: &[P], theta: f64) -> f64 {
    let (s, c) = (theta + PI / 2.0).sin_cos();
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for p in pts {
        let v = p.0 * c + p.1 * s;
        lo = lo.min(v);
        hi = hi.max(v);
    }
    hi - lo
}
