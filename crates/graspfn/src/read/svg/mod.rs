//! SVG drawings: the XML by `roxmltree`, path data, transforms, lengths and the view box
//! by `svgtypes`, and the geometry kept exact.
//!
//! * Path data with every command (`M L H V C S Q T A Z`, absolute and relative): lines
//!   stay segments, `Q`/`T` and `C`/`S` stay polynomial Bézier curves, and elliptical
//!   arcs (`A`) become exact rational quadratic arcs, or circular arcs where they are
//!   circles in the part's frame.
//! * The basic shapes `rect` (rounded corners: exact elliptical quarter arcs), `circle`,
//!   `ellipse`, `polygon`, and `polyline` where it closes on itself.
//! * `transform` on every element and group, composed exactly (an affine map of a
//!   Bézier curve is the curve of the mapped control points).
//! * The y axis turned up (the conventions, "Drawings"): the part is the drawing as seen
//!   on the screen, `y' = bottom − y` where `bottom` is the lower edge of the `viewBox`
//!   (else of the `height`, else 0).
//! * Which outline: `--element ID` (an element, or a group whose outlines are the
//!   candidates), else the closed outline of largest area; the closed outlines inside it
//!   are its holes; the others are named in a warning.
//! * Units: `width`/`height` with the `viewBox` say how long a user unit is; lengths in
//!   every absolute unit of CSS (`px`, `in`, `cm`, `mm`, `Q`, `pt`, `pc`), and a
//!   sentence for those relative to a font or a viewport.
//! * Outlines as renderers fill them: an open subpath of a filled element (`fill` from
//!   attributes, `style` and style sheets, inherited, black by default) is closed by a
//!   straight line; ends that miss each other by no more than the join tolerance are
//!   snapped together; other open subpaths bound nothing and are named in a warning.
//!
//! Not drawn, so not read: `defs`, `symbol`, `clipPath`, `mask`, `marker`, `pattern`,
//! text, and elements with `display: none`. `use` elements are not followed (a warning
//! says so); a nested `svg` element is refused.
//!
//! | module | what |
//! |---|---|
//! | [`attribute`] | names of elements, values quoted in messages |
//! | [`length`] | lengths and their units |
//! | [`css`] | style sheets (`<style>`): rules for `fill` and `display` |
//! | [`style`] | the cascade of `fill` and `display` |
//! | [`document`] | the XML walk, the view box, units and names |
//! | [`shape`] | the basic shapes |
//! | [`path`] | path data |
//! | [`close`] | which subpaths are outlines: fills, the join tolerance |

pub mod attribute;
pub mod close;
pub mod css;
pub mod document;
pub mod length;
pub mod path;
pub mod shape;
pub mod style;

pub use document::{parse, DEPTH_LIMIT};
