//! The cascade of the properties that decide what a drawing is: `fill`, which makes an
//! open subpath an outline (SVG fills it as if closed by a straight line); `fill` and
//! `stroke` together, for an element neither filled nor stroked draws nothing (an icon
//! set's transparent bounding box); and `display`, which leaves an element undrawn.
//!
//! A property comes, strongest first, from an `!important` rule of a style sheet, the
//! `style` attribute, the sheet's rules ([`StyleSheet::value`]), and the presentation
//! attribute (`fill="none"`). `fill` and `stroke` are inherited from the parent; at the
//! root `fill` is black, a paint, and `stroke` none; `display` is not inherited, but an undrawn group draws none of its
//! children. A value that is not valid is ignored, as CSS ignores it.

use crate::read::svg::css::{declarations, Declared, StyleSheet};
use roxmltree::Node;

/// Whether a paint property (`fill`, `stroke`) paints: a color, `currentColor`, a
/// gradient or pattern, the context's; or `none`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fill {
    /// A paint.
    Paint,
    /// `none`.
    None,
}

/// The declared value of a property on `n`, by the cascade.
fn declared(sheet: &StyleSheet, n: Node, property: &str) -> Option<String> {
    let inline: Option<Declared> = n.attribute("style").and_then(|s| {
        declarations(s)
            .into_iter()
            .rfind(|(k, _)| k == property)
            .map(|(_, d)| d)
    });
    let sheet = sheet.value(n, property);
    let winner = match (inline, sheet) {
        (Some(i), Some(s)) if s.important && !i.important => Some(s),
        (Some(i), _) => Some(i),
        (None, s) => s,
    };
    winner
        .map(|d| d.value)
        .or_else(|| n.attribute(property).map(|v| v.trim().to_string()))
        .filter(|v| !v.is_empty())
}

/// The paint `property` (`fill` or `stroke`) of `n`, whose parent's is `parent` (at the
/// root: a paint, black, for `fill`; `none` for `stroke`).
pub fn paint(sheet: &StyleSheet, n: Node, property: &str, parent: Fill) -> Fill {
    let Some(v) = declared(sheet, n, property) else {
        return parent;
    };
    if v.eq_ignore_ascii_case("none") {
        Fill::None
    } else if v.eq_ignore_ascii_case("inherit") {
        parent
    } else if svgtypes::Paint::from_str(&v).is_ok() || v.eq_ignore_ascii_case("currentcolor") {
        Fill::Paint
    } else {
        parent
    }
}

/// Whether `n` is visible: `visibility` is inherited (`parent`), `hidden` and `collapse`
/// draw nothing, `visible` draws again.
pub fn visible(sheet: &StyleSheet, n: Node, parent: bool) -> bool {
    match declared(sheet, n, "visibility") {
        Some(v) if v.eq_ignore_ascii_case("hidden") || v.eq_ignore_ascii_case("collapse") => false,
        Some(v) if v.eq_ignore_ascii_case("visible") => true,
        _ => parent,
    }
}

/// Whether `n` is not drawn (`display: none`).
pub fn hidden(sheet: &StyleSheet, n: Node) -> bool {
    declared(sheet, n, "display").is_some_and(|v| v.eq_ignore_ascii_case("none"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use roxmltree::Document;

    #[test]
    fn fill_is_inherited_and_the_style_attribute_wins() {
        let text = r#"<svg xmlns="http://www.w3.org/2000/svg"><style>.open{fill:none}</style>
            <g fill="none"><path id="a"/><path id="b" style="fill:#f00"/><path id="c" fill="bogus"/></g>
            <path id="d"/><path id="e" class="open" fill="red"/><path id="f" class="open" style="display:none"/>
            <path id="g" fill="url(#grad)"/></svg>"#;
        let doc = Document::parse(text).unwrap();
        let sheet = StyleSheet::of(&doc);
        let by_id = |id: &str| {
            doc.descendants()
                .find(|n| n.attribute("id") == Some(id))
                .unwrap()
        };
        let of = |id: &str| {
            let n = by_id(id);
            let p = n.parent_element().unwrap();
            let pf = if p.tag_name().name() == "g" {
                paint(&sheet, p, "fill", Fill::Paint)
            } else {
                Fill::Paint
            };
            paint(&sheet, n, "fill", pf)
        };
        assert_eq!(of("a"), Fill::None);
        assert_eq!(of("b"), Fill::Paint);
        assert_eq!(
            of("c"),
            Fill::None,
            "an invalid value is ignored: inherited"
        );
        assert_eq!(of("d"), Fill::Paint, "black by default");
        assert_eq!(
            of("e"),
            Fill::None,
            "a rule beats the presentation attribute"
        );
        assert_eq!(of("g"), Fill::Paint);
        assert!(hidden(&sheet, by_id("f")) && !hidden(&sheet, by_id("e")));
    }
}
