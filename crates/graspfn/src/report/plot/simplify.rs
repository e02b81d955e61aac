//! Drawn curves simplified to the picture's resolution, and the equal-scale frame in
//! which parts are drawn.

use crate::curve::arc::Arc;
use crate::geom::Point;

/// Ramer–Douglas–Peucker: the points of `pts` to keep so that no dropped point is
/// farther than `tol` from the kept polyline (an open polyline; both ends kept).
pub fn simplify(pts: &[(f64, f64)], tol: f64) -> Vec<(f64, f64)> {
    let n = pts.len();
    if n <= 2 {
        return pts.to_vec();
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0usize, n - 1)];
    let tol2 = tol * tol;
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (ax, ay) = pts[a];
        let (bx, by) = pts[b];
        let (dx, dy) = (bx - ax, by - ay);
        let len2 = dx * dx + dy * dy;
        let mut best = (0.0, a);
        for (i, &(px, py)) in pts.iter().enumerate().take(b).skip(a + 1) {
            let d2 = if len2 == 0.0 {
                (px - ax).powi(2) + (py - ay).powi(2)
            } else {
                let c = (px - ax) * dy - (py - ay) * dx;
                c * c / len2
            };
            if d2 > best.0 {
                best = (d2, i);
            }
        }
        if best.0 > tol2 {
            keep[best.1] = true;
            stack.push((a, best.1));
            stack.push((best.1, b));
        }
    }
    pts.iter()
        .zip(keep)
        .filter_map(|(&p, k)| k.then_some(p))
        .collect()
}

/// A closed polyline simplified to `tol`: split at the first point and the point
/// farthest from it, each half simplified.
pub fn simplify_closed(pts: &[(f64, f64)], tol: f64) -> Vec<(f64, f64)> {
    let n = pts.len();
    if n <= 3 {
        return pts.to_vec();
    }
    let (x0, y0) = pts[0];
    let far = (1..n)
        .max_by(|&i, &j| {
            let di = (pts[i].0 - x0).powi(2) + (pts[i].1 - y0).powi(2);
            let dj = (pts[j].0 - x0).powi(2) + (pts[j].1 - y0).powi(2);
            di.total_cmp(&dj)
        })
        .unwrap_or(n / 2);
    let mut first = simplify(&pts[..=far], tol);
    let mut second: Vec<(f64, f64)> = pts[far..].to_vec();
    second.push(pts[0]);
    let second = simplify(&second, tol);
    first.pop();
    first.extend_from_slice(&second[..second.len() - 1]);
    first
}

/// Points along one arc, dense enough that straight pieces between them stray less
/// than a fraction of a pixel at `scale` pixels per unit (segments: the start only; the
/// end is the next arc's start).
pub fn arc_points(arc: &Arc, scale: f64, out: &mut Vec<Point>) {
    match arc {
        Arc::Segment { from, .. } => out.push(*from),
        _ => {
            // Length of a coarse sampling, in pixels, sets the density: one point per
            // 1.5 px, so the chord error is far below a pixel for any sane curvature.
            let coarse = arc.sample(16);
            let len: f64 = coarse.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
            let k = ((len * scale / 1.5).ceil() as usize).clamp(4, 2048);
            out.extend((0..k).map(|i| arc.point(i as f64 / k as f64)));
        }
    }
}

/// Points along a closed loop of arcs (see [`arc_points`]).
pub fn loop_points(arcs: &[Arc], scale: f64) -> Vec<Point> {
    let mut out = Vec::with_capacity(arcs.len() + 16);
    for a in arcs {
        arc_points(a, scale, &mut out);
    }
    out
}

/// A part-frame-to-pixels map with equal scales on both axes and `y` pointing up.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    /// Pixels per unit of length.
    pub scale: f64,
    /// Pixel position of the part-frame origin.
    pub origin: (f64, f64),
}

impl Frame {
    /// The frame that fits the box `lo..hi` (part units) centred in the pixel rectangle
    /// `(x, y, w, h)`.
    pub fn fit(lo: Point, hi: Point, rect: (f64, f64, f64, f64)) -> Frame {
        let bw = (hi.x - lo.x).max(1e-300);
        let bh = (hi.y - lo.y).max(1e-300);
        let scale = (rect.2 / bw).min(rect.3 / bh);
        let cx = 0.5 * (lo.x + hi.x);
        let cy = 0.5 * (lo.y + hi.y);
        let px = rect.0 + 0.5 * rect.2;
        let py = rect.1 + 0.5 * rect.3;
        Frame {
            scale,
            origin: (px - scale * cx, py + scale * cy),
        }
    }

    /// The pixel position of a part-frame point.
    pub fn px(&self, p: Point) -> (f64, f64) {
        (
            self.origin.0 + self.scale * p.x,
            self.origin.1 - self.scale * p.y,
        )
    }

    /// Pixel positions of many points.
    pub fn pxs(&self, pts: &[Point]) -> Vec<(f64, f64)> {
        pts.iter().map(|&p| self.px(p)).collect()
    }
}
