//! The whole analysis on arbitrary bytes: the first byte chooses the format (JSON, SVG,
//! DXF), the rest is the file; a part that reads is analysed and planned (squeeze and
//! push-grasp). Errors are fine; panics and hangs are not.
#![no_main]

use graspfn::read::{parse_bytes, Format, ReadOptions};
use graspfn::{analyze, PlanKind};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let format = match first % 3 {
        0 => Format::Json,
        1 => Format::Svg,
        _ => Format::Dxf,
    };
    let Ok(loaded) = parse_bytes(rest, format, "fuzz", &ReadOptions::default()) else {
        return;
    };
    match analyze(&loaded.part) {
        Ok(a) => {
            for kind in [PlanKind::Squeeze, PlanKind::PushGrasp] {
                let _ = a.plan(kind);
            }
        }
        Err(graspfn::Error::Part(e)) => {
            let _ = loaded.rename(e);
        }
        Err(_) => {}
    }
});
