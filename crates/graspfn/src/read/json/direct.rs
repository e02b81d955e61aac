//! A valid JSON part read straight into its points and arcs (issue 15): the polygon's
//! vertices go from the text into a `Vec<Point>`, each boundary arc from a small value
//! into an [`Arc`], with no value tree of the whole file (which cost a heap block per
//! vertex: a 10⁶-gon's tree took more time and memory than the analysis).
//!
//! This reading only says yes or no: any error, a key given twice, both 'polygon' and
//! 'boundary', or anything it does not expect, and it gives up (`None`), so that the
//! careful reading ([`crate::read::json::walk`]) reads the file again and names the
//! error's place exactly as it always has. What it takes it takes to the same part:
//! numbers go through `serde_json`'s own parser either way, arcs (but plain Bézier
//! arcs, [`FileArc`]) through the same [`walk::arc`], and the rest of the object (name, units, holes, center of mass)
//! through the same [`walk::input_from_object`].

use crate::curve::arc::{Arc, RationalBezier, MAX_DEGREE};
use crate::geom::Point;
use crate::part::LoopInput;
use crate::read::input::PartInput;
use crate::read::json::walk;
use crate::read::strict::Strict;
use serde::de::{self, Deserialize, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};
use std::fmt;

/// The part of a valid file, or `None` (read it again with [`walk`]).
pub fn input(bytes: &[u8], default_name: &str) -> Option<PartInput> {
    // Every point of a polygon opens a bracket: their count bounds the number of points,
    // so that the list is allocated once (not grown by doubling, a copy each time).
    let brackets = bytes.iter().filter(|&&b| b == b'[').count();
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let top = TopSeed { brackets }.deserialize(&mut de).ok()?;
    de.end().ok()?;
    let outline = match (top.polygon, top.boundary) {
        (Some(p), None) => LoopInput::Polygon(p),
        (None, Some(b)) => LoopInput::Arcs(b),
        _ => return None,
    };
    walk::input_from_object(&top.rest, Some(outline), default_name).ok()
}

/// The top-level object: its outline read straight, every other key as a value.
struct Top {
    polygon: Option<Vec<Point>>,
    boundary: Option<Vec<Arc>>,
    rest: Map<String, Value>,
}

/// Gives up: the careful reading will say why.
fn give_up<E: de::Error>() -> E {
    E::custom("read again with the value tree")
}

/// Reads a [`Top`], its polygon's list allocated for at most `brackets` points.
struct TopSeed {
    brackets: usize,
}

impl<'de> DeserializeSeed<'de> for TopSeed {
    type Value = Top;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Top, D::Error> {
        struct V(usize);
        impl<'de> Visitor<'de> for V {
            type Value = Top;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a part object")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Top, A::Error> {
                let mut top = Top {
                    polygon: None,
                    boundary: None,
                    rest: Map::new(),
                };
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "polygon" if top.polygon.is_none() => {
                            top.polygon = Some(map.next_value_seed(PolygonSeed(self.0))?)
                        }
                        "boundary" if top.boundary.is_none() => {
                            top.boundary = Some(map.next_value::<Boundary>()?.0)
                        }
                        "polygon" | "boundary" => return Err(give_up()),
                        _ if top.rest.contains_key(&key) => return Err(give_up()),
                        _ => {
                            let Strict(v) = map.next_value()?;
                            top.rest.insert(key, v);
                        }
                    }
                }
                Ok(top)
            }
        }
        d.deserialize_map(V(self.brackets))
    }
}

/// A list of `[x, y]` points, at most the given number (the capacity reserved).
struct PolygonSeed(usize);

impl<'de> DeserializeSeed<'de> for PolygonSeed {
    type Value = Vec<Point>;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Vec<Point>, D::Error> {
        struct V(usize);
        impl<'de> Visitor<'de> for V {
            type Value = Vec<Point>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of points")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<Point>, A::Error> {
                let mut pts = Vec::with_capacity(self.0.min(crate::part::ARC_LIMIT + 1));
                while let Some([x, y]) = seq.next_element::<[f64; 2]>()? {
                    pts.push(Point::new(x, y));
                }
                Ok(pts)
            }
        }
        d.deserialize_seq(V(self.0))
    }
}

/// A list of arcs ([`FileArc`]).
struct Boundary(Vec<Arc>);

impl<'de> Deserialize<'de> for Boundary {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Boundary, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Boundary;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of arcs")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Boundary, A::Error> {
                let mut arcs = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 20));
                while let Some(FileArc(a)) = seq.next_element()? {
                    arcs.push(a);
                }
                Ok(Boundary(arcs))
            }
        }
        d.deserialize_seq(V)
    }
}

/// One arc: a plain Bézier arc (the keys `type`, `bezier`, and `points`, nothing else)
/// straight into its points, as most drawings' arcs are (a value tree per arc cost a
/// dozen heap blocks); any other through its value, rebuilt, by [`walk::arc`].
struct FileArc(Arc);

impl<'de> Deserialize<'de> for FileArc {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<FileArc, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = FileArc;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an arc")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<FileArc, A::Error> {
                let mut points: Option<Vec<[f64; 2]>> = None;
                let mut rest = Map::new();
                while let Some(key) = map.next_key::<String>()? {
                    if rest.contains_key(&key) || (key == "points" && points.is_some()) {
                        return Err(give_up());
                    }
                    if key == "points" {
                        // Not a list of pairs of numbers: no arc takes it (the careful
                        // reading says why).
                        points = Some(map.next_value()?);
                    } else {
                        let Strict(v) = map.next_value()?;
                        rest.insert(key, v);
                    }
                }
                let plain =
                    rest.len() == 1 && rest.get("type").and_then(Value::as_str) == Some("bezier");
                let arc = match points {
                    Some(p) if plain && (2..=MAX_DEGREE + 1).contains(&p.len()) => {
                        let pts: Vec<Point> = p.iter().map(|&[x, y]| Point::new(x, y)).collect();
                        Arc::Bezier(RationalBezier::from_points(&pts))
                    }
                    points => {
                        if let Some(p) = points {
                            let list = p.iter().map(|&[x, y]| Value::from(vec![x, y])).collect();
                            rest.insert("points".into(), Value::Array(list));
                        }
                        // The place is only for the message, which this reading never
                        // shows.
                        walk::arc(&Value::Object(rest), "").map_err(|_| give_up())?
                    }
                };
                Ok(FileArc(arc))
            }
        }
        d.deserialize_map(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::read::json::walk::input_from_value;

    /// The careful reading alone, as every file was read before this one existed.
    fn careful(bytes: &[u8]) -> Option<PartInput> {
        let Strict(v) = serde_json::from_slice(bytes).ok()?;
        input_from_value(&v, "p").ok()
    }

    fn files() -> Vec<Vec<u8>> {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut out = Vec::new();
        for dir in ["../../examples", "tests/data/bad"] {
            for e in std::fs::read_dir(root.join(dir)).unwrap() {
                let p = e.unwrap().path();
                if p.extension().is_some_and(|x| x == "json") {
                    out.push(std::fs::read(p).unwrap());
                }
            }
        }
        out.push(br#"{"name": "h", "polygon": [[0,0],[4,0],[4,4],[0,4]], "holes": [{"polygon": [[1,1],[2,1],[2,2]]}], "center_of_mass": [2, 2.5], "units": "mm"}"#.to_vec());
        out.push(br#"{"polygon": [[0,0],[1,0],[0,1]], "polygon": [[0,0],[2,0],[0,2]]}"#.to_vec());
        out.push(br#"{"polygon": [[0,0],[1,0],[0,1]], "boundary": []}"#.to_vec());
        out.push(br#"{"polygon": [[0,0],[1,0,5],[0,1]]}"#.to_vec());
        out.push(br#"{"polygon": [[0,0],[1e400,0],[0,1]]}"#.to_vec());
        out.push(br#"{"name": 3, "polygon": [[0,0],[1,0],[0,1]]}"#.to_vec());
        // Bezier arcs, plain and not: weights, another key, a polynomial between.
        out.push(br#"{"boundary": [{"type": "bezier", "points": [[0,0],[1,-1],[2,0]]}, {"points": [[2,0],[3,1.5e0],[1,2]], "type": "bezier", "weights": [1, 2, 1]}, {"type": "bezier", "points": [[1,2],[-0,1.0]], "note": "x"}, {"type": "polynomial", "x": [-0.0, 0], "y": [1, -1]}]}"#.to_vec());
        out.push(br#"{"boundary": [{"type": "bezier", "points": [[0,0],[4,0]]}, {"type": "bezier", "points": [[4,0],[4,4],[0,4]]}, {"type": "segment", "from": [0,4], "to": [0,0]}], "name": "b"}"#.to_vec());
        out.push(br#"{"x": {"a": 1, "a": 2}, "polygon": [[0,0],[1,0],[0,1]]}"#.to_vec());
        out
    }

    #[test]
    fn both_readings_take_the_same_files_to_the_same_part() {
        let mut taken = 0;
        let mut tried = 0;
        for f in files() {
            // The file, and mutations of it: a byte dropped, a digit made a letter, a
            // bracket doubled, at every 7th place.
            let mut variants = vec![f.clone()];
            for i in (0..f.len()).step_by(7) {
                let mut a = f.clone();
                a.remove(i);
                variants.push(a);
                let mut b = f.clone();
                if b[i].is_ascii_digit() {
                    b[i] = b'x';
                    variants.push(b);
                }
                let mut c = f.clone();
                c.insert(i, b'[');
                variants.push(c);
            }
            for v in variants {
                tried += 1;
                let fast = input(&v, "p");
                let slow = careful(&v);
                if let Some(x) = &fast {
                    taken += 1;
                    assert_eq!(Some(x), slow.as_ref(), "{}", String::from_utf8_lossy(&v));
                }
                // What the careful reading takes, the fast one takes too (else a valid
                // file would pay for two readings).
                if slow.is_some() {
                    assert!(fast.is_some(), "{}", String::from_utf8_lossy(&v));
                }
            }
        }
        assert!(taken > 20 && tried > 1000, "{taken} of {tried}");
    }
}
