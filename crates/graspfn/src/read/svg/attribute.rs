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
            let (row, col) = position(doc.input_text(), n.range().start);
            format!("{tag} at {row}:{col}")
        }
    }
}

/// Bytes per block of the character counts in [`Positions`].
const BLOCK: usize = 256;

/// Where the lines of a text start, and how many characters precede each block of
/// [`BLOCK`] bytes: `roxmltree`'s `text_pos_at` scans from the start of the text on every
/// call, so naming 40 000 elements without ids took 46 s.
struct Positions {
    key: (usize, usize),
    lines: Vec<usize>,
    chars: Vec<usize>,
}

thread_local! {
    static POSITIONS: std::cell::RefCell<Option<Positions>> = const { std::cell::RefCell::new(None) };
}

/// Line and column (1-based, the column in characters) of byte `pos` of `text`, as
/// `roxmltree` counts them; the index of `text` is built once and kept for the next call.
pub fn position(text: &str, pos: usize) -> (usize, usize) {
    let b = text.as_bytes();
    let pos = pos.min(b.len());
    // Characters before byte p: bytes that do not continue a UTF-8 sequence.
    let starts = |lo: usize, hi: usize| b[lo..hi].iter().filter(|&&c| c & 0xC0 != 0x80).count();
    POSITIONS.with(|cell| {
        let mut cell = cell.borrow_mut();
        let key = (text.as_ptr() as usize, text.len());
        if cell.as_ref().is_none_or(|p| p.key != key) {
            let mut lines = vec![0];
            lines.extend(
                b.iter()
                    .enumerate()
                    .filter(|(_, &c)| c == b'\n')
                    .map(|(i, _)| i + 1),
            );
            let mut chars = Vec::with_capacity(b.len() / BLOCK + 1);
            let mut n = 0;
            for k in (0..b.len()).step_by(BLOCK) {
                chars.push(n);
                n += starts(k, (k + BLOCK).min(b.len()));
            }
            chars.push(n);
            *cell = Some(Positions { key, lines, chars });
        }
        let p = cell.as_ref().expect("built above");
        let line = p.lines.partition_point(|&s| s <= pos) - 1;
        let before = |q: usize| p.chars[q / BLOCK] + starts(q / BLOCK * BLOCK, q);
        (line + 1, before(pos) - before(p.lines[line]) + 1)
    })
}

#[cfg(test)]
mod tests {
    use super::position;

    #[test]
    fn positions_are_roxmltree_s() {
        let text = "<svg>\n  <g>é€ <path/>\n<rect/></g></svg>";
        let doc = roxmltree::Document::parse(text).unwrap();
        for n in doc.descendants().filter(|n| n.is_element()) {
            let at = doc.text_pos_at(n.range().start);
            assert_eq!(
                position(text, n.range().start),
                (at.row as usize, at.col as usize)
            );
        }
        let long: String = (0..3000).map(|i| format!("<r{i}/>")).collect();
        let text = format!("<svg>{long}</svg>");
        let doc = roxmltree::Document::parse(&text).unwrap();
        for n in doc.descendants().filter(|n| n.is_element()).step_by(97) {
            let at = doc.text_pos_at(n.range().start);
            assert_eq!(
                position(&text, n.range().start),
                (at.row as usize, at.col as usize)
            );
        }
    }
}
