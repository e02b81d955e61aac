//! What every picture of the report shares: one colour scheme, an SVG writer, degree
//! axes, legends, the equal-scale frame in which parts are drawn, and the simplification
//! of drawn curves to the picture's resolution.
//!
//! The SVG is written directly, without a plotting crate: the pictures need exact
//! control over markers, shaded intervals, symbols reused across the trace grids and
//! the `class` / `data-*` attributes that tests and scripts read, and a direct writer
//! keeps every file a few kilobytes with no dependency. Styles are presentation
//! attributes, never `<style>` sheets, so that the pictures can be inlined into one
//! HTML page without their rules leaking into each other.
//!
//! | module | what |
//! |---|---|
//! | [`writer`] | the SVG writer, colours, numbers and text |
//! | [`simplify`] | curves simplified to the pixels, the equal-scale frame |
//! | [`axes`] | axes, ticks and legends |
//! | [`labels`] | label placement |

pub mod axes;
pub mod labels;
pub mod simplify;
pub mod writer;

pub use axes::{legend, nice_ticks, tick_label, ticks_from, Axes, Key};
pub use labels::{wrap_text, Anchor, Labels, Spot};
pub use simplify::{arc_points, loop_points, simplify, simplify_closed, Frame};
pub use writer::{
    colour, com_symbol, deg2, esc, n1, num, plural, poly_d, text_width, triangle_d, unit, Svg, FONT,
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    #[test]
    fn numbers_are_short() {
        assert_eq!(n1(3.0), "3");
        assert_eq!(n1(-0.04), "0");
        assert_eq!(n1(2.25), "2.2");
        assert_eq!(num(0.125, 2), "0.12");
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(2.0, 0.25), "2.00");
        assert_eq!(tick_label(30.0, 30.0), "30");
    }

    #[test]
    fn simplification_keeps_corners_and_drops_collinear_points() {
        let mut pts: Vec<(f64, f64)> = (0..=100).map(|i| (i as f64, 0.0)).collect();
        pts.extend((1..=100).map(|i| (100.0, i as f64)));
        let s = simplify(&pts, 0.25);
        assert_eq!(s, vec![(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)]);
        let circle: Vec<(f64, f64)> = (0..10_000)
            .map(|i| {
                let t = i as f64 / 10_000.0 * std::f64::consts::TAU;
                (200.0 * t.cos(), 200.0 * t.sin())
            })
            .collect();
        let s = simplify_closed(&circle, 0.25);
        assert!(s.len() < 200 && s.len() > 20, "{}", s.len());
    }

    #[test]
    fn frames_keep_equal_scales() {
        let f = Frame::fit(
            Point::new(0.0, 0.0),
            Point::new(4.0, 1.0),
            (0.0, 0.0, 400.0, 400.0),
        );
        assert_eq!(f.scale, 100.0);
        assert_eq!(f.px(Point::new(0.0, 0.0)), (0.0, 250.0));
        assert_eq!(f.px(Point::new(4.0, 1.0)), (400.0, 150.0));
    }
}
