//! Style sheets: the rules of `<style>` elements, as Illustrator writes them
//! (`<style><![CDATA[.cls-1{fill:none;stroke:#000}]]></style>` with `class="cls-1"`),
//! for the properties that decide what a drawing is: `fill` (is an open subpath an
//! outline?), `stroke` (is an unfilled element drawn at all?) and `display` (is the
//! element drawn?).
//!
//! Selectors made of one compound are read: a type (`path`), the universal `*`, classes
//! (`.cls-1`) and ids (`#a`), alone or together (`path.cut`), in lists (`a, .b`).
//! Others (descendant and child combinators, attribute selectors, pseudo-classes) and
//! at-rules (`@media`) are not; the sheet names those that set a property read here, so
//! that the reader can say so rather than read the drawing otherwise than it is drawn.

use roxmltree::{Document, Node};

/// The properties read from style sheets.
pub const PROPERTIES: &[&str] = &["fill", "stroke", "display"];

/// One compound selector: a type (or any), ids and classes, all to match.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Compound {
    tag: Option<String>,
    ids: Vec<String>,
    classes: Vec<String>,
}

/// A declaration of a property by a rule, with what decides between rules: importance,
/// specificity (ids, classes, types) and the order in the document.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Rule {
    selector: Compound,
    property: String,
    value: String,
    important: bool,
    specificity: (usize, usize, usize),
    order: usize,
}

/// The rules of a drawing's `<style>` elements.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct StyleSheet {
    rules: Vec<Rule>,
    /// Selectors and at-rules that are not read although they set `fill`, `stroke` or `display`.
    pub unsupported: Vec<String>,
}

/// A declared value and whether it is `!important`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Declared {
    /// The value, trimmed, without `!important`.
    pub value: String,
    /// Whether it was `!important`.
    pub important: bool,
}

/// The declarations of a block (`fill: none; stroke: red`) for the properties read.
pub fn declarations(block: &str) -> Vec<(String, Declared)> {
    block
        .split(';')
        .filter_map(|d| {
            let (k, v) = d.split_once(':')?;
            let k = k.trim().to_ascii_lowercase();
            if !PROPERTIES.contains(&k.as_str()) {
                return None;
            }
            let v = v.trim();
            let (v, important) = match v.to_ascii_lowercase().rfind("!important") {
                Some(i) => (v[..i].trim(), true),
                None => (v, false),
            };
            Some((
                k,
                Declared {
                    value: v.to_string(),
                    important,
                },
            ))
        })
        .collect()
}

/// Text without its `/* … */` comments.
fn without_comments(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(i) = rest.find("/*") {
        out.push_str(&rest[..i]);
        rest = rest[i + 2..]
            .find("*/")
            .map_or("", |j| &rest[i + 2 + j + 2..]);
    }
    out.push_str(rest);
    out
}

/// A compound selector, or `None` for one that is not read.
fn compound(s: &str) -> Option<Compound> {
    let ident = |c: char| c.is_alphanumeric() || c == '-' || c == '_' || !c.is_ascii();
    let mut c = Compound {
        tag: None,
        ids: vec![],
        classes: vec![],
    };
    let head_len = s.find(['.', '#']).unwrap_or(s.len());
    let head = &s[..head_len];
    if head != "*" && !head.is_empty() {
        if !head.chars().all(ident) {
            return None;
        }
        c.tag = Some(head.to_string());
    }
    let mut rest = &s[head_len..];
    while let Some(kind) = rest.chars().next() {
        let body = &rest[1..];
        let len = body.find(|ch: char| !ident(ch)).unwrap_or(body.len());
        if len == 0 {
            return None;
        }
        let name = body[..len].to_string();
        match kind {
            '.' => c.classes.push(name),
            '#' => c.ids.push(name),
            _ => return None,
        }
        rest = &body[len..];
    }
    Some(c)
}

impl Compound {
    fn matches(&self, n: Node) -> bool {
        if self
            .tag
            .as_deref()
            .is_some_and(|t| t != n.tag_name().name())
        {
            return false;
        }
        if !self
            .ids
            .iter()
            .all(|id| n.attribute("id") == Some(id.as_str()))
        {
            return false;
        }
        let classes: Vec<&str> = n
            .attribute("class")
            .unwrap_or("")
            .split_whitespace()
            .collect();
        self.classes.iter().all(|c| classes.contains(&c.as_str()))
    }

    fn specificity(&self) -> (usize, usize, usize) {
        (
            self.ids.len(),
            self.classes.len(),
            usize::from(self.tag.is_some()),
        )
    }
}

impl StyleSheet {
    /// The rules of every `<style>` element of the drawing (of type CSS), in order.
    pub fn of(doc: &Document) -> StyleSheet {
        let mut sheet = StyleSheet::default();
        for n in doc
            .descendants()
            .filter(|n| n.has_tag_name("style") || n.tag_name().name() == "style")
        {
            if n.attribute("type")
                .is_some_and(|t| !t.trim().eq_ignore_ascii_case("text/css") && !t.trim().is_empty())
            {
                continue;
            }
            let text: String = n.children().filter_map(|c| c.text()).collect();
            sheet.add(&without_comments(&text));
        }
        sheet
    }

    /// The rules of one sheet's text.
    fn add(&mut self, text: &str) {
        let mut rest = text;
        while let Some(open) = rest.find('{') {
            let prelude = rest[..open].trim();
            // The block, to its matching brace (an at-rule's block holds blocks).
            let mut depth = 0usize;
            let mut close = rest.len();
            for (i, ch) in rest[open..].char_indices() {
                match ch {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            close = open + i;
                            break;
                        }
                    }
                    _ => {}
                }
            }
            let block = &rest[(open + 1).min(close)..close];
            rest = rest.get(close + 1..).unwrap_or("");
            // `@import …;` and the like before the prelude are statements, not rules.
            let prelude = prelude.rsplit(';').next().unwrap_or("").trim();
            let decls = declarations(block);
            if prelude.starts_with('@') {
                if PROPERTIES.iter().any(|p| block.contains(p)) {
                    self.unsupported.push(prelude.to_string());
                }
                continue;
            }
            for sel in prelude.split(',').map(str::trim) {
                let Some(c) = compound(sel) else {
                    if !decls.is_empty() {
                        self.unsupported.push(sel.to_string());
                    }
                    continue;
                };
                for (property, d) in &decls {
                    let order = self.rules.len();
                    self.rules.push(Rule {
                        specificity: c.specificity(),
                        selector: c.clone(),
                        property: property.clone(),
                        value: d.value.clone(),
                        important: d.important,
                        order,
                    });
                }
            }
        }
    }

    /// The value the sheet gives `property` on `n`, if any: the rule that wins by
    /// importance, then specificity, then order.
    pub fn value(&self, n: Node, property: &str) -> Option<Declared> {
        self.rules
            .iter()
            .filter(|r| r.property == property && r.selector.matches(n))
            .max_by_key(|r| (r.important, r.specificity, r.order))
            .map(|r| Declared {
                value: r.value.clone(),
                important: r.important,
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(text: &str) -> Document<'_> {
        Document::parse(text).unwrap()
    }

    #[test]
    fn illustrator_classes_in_cdata_are_read() {
        let text = r#"<svg xmlns="http://www.w3.org/2000/svg"><defs><style><![CDATA[
            /* cut lines */ .cls-1{fill:none;stroke:#231f20;} .cls-2, #b {fill: #fff !important}
            path.cls-1.x { fill: red }
            g > path { fill: none } @media print { path { fill: none } }
        ]]></style></defs><path id="a" class="cls-1"/><path id="b" class="cls-1"/><path id="c" class="x cls-1"/></svg>"#;
        let d = doc(text);
        let sheet = StyleSheet::of(&d);
        let by_id = |id: &str| {
            d.descendants()
                .find(|n| n.attribute("id") == Some(id))
                .unwrap()
        };
        assert_eq!(sheet.value(by_id("a"), "fill").unwrap().value, "none");
        // An id rule that is important wins over a class rule.
        assert_eq!(sheet.value(by_id("b"), "fill").unwrap().value, "#fff");
        // The more specific compound wins.
        assert_eq!(sheet.value(by_id("c"), "fill").unwrap().value, "red");
        assert_eq!(
            sheet.unsupported,
            vec!["g > path".to_string(), "@media print".to_string()]
        );
    }
}
