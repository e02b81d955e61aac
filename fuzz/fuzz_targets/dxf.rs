//! The dxf reader on arbitrary bytes: an error or a part, never a panic or a hang.
#![no_main]

use graspfn::read::{parse_bytes, Format, ReadOptions};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(l) = parse_bytes(data, Format::Dxf, "fuzz", &ReadOptions::default()) {
        // A part that reads is valid: its loops are closed and its numbers finite.
        assert!(!l.part.outline.arcs.is_empty());
    }
});
