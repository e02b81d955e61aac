//! The names by which messages call elements and quote the file.

use roxmltree::{Document, Node};

/// Control characters shown as escapes, so that a message stays on one line.
pub fn one_line(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// A value quoted in a message, cut at 40 characters.
pub fn short(s: &str) -> String {
    if s.chars().count() > 40 {
        format!("{}…", s.chars().take(40).collect::<String>())
    } else {
        s.to_string()
    }
}

/// How errors and warnings name an element: `path#outline`, or, without an id, by its
/// tag and where its start tag begins, `path at 12:5` (line and column): drawing programs
/// write whole drawings on one line, where a line alone tells nothing apart.
pub fn name_of(doc: &Document, n: Node) -> String {
    let tag = n.tag_name().name();
    match n.attribute("id") {
        Some(id) if !id.is_empty() => format!("{tag}#{id}"),
        _ => {
            let at = doc.text_pos_at(n.range().start);
            format!("{tag} at {}:{}", at.row, at.col)
        }
    }
}
