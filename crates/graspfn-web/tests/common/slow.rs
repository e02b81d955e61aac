//! A part that takes long to plan, for the tests of time limits (the server's, and
//! `graspfn batch --time-limit`, which includes this file by path).

/// 128 000 points of a circle at angles jittered by up to ±0.3 of their spacing, as a JSON
/// part: no symmetry, and slow for what it is rather than for a bug. A near-circle is
/// oriented about one step at a time, so its shortest push-grasp plan has 96 087 actions
/// (0.75 per vertex), and the pipeline is quadratic in the vertices for such a part:
/// its steps are near-uniform, every start of every stage of the chain is about as good as
/// any, and each stage scans all of them (the worst case of `plan::pairs`), 68 s of
/// planning on this machine after 0.6 s of analysis and 0.5 s of `verify::check`; the
/// independent check then simulates each of those actions from each of its million starts
/// (four about each of the 256 000 extrema of the radius) and eight error patterns,
/// 8·10¹¹ rests. Its file is 3.7 MB, read in a tenth of a second.
pub fn slow_part() -> Vec<u8> {
    let n = 128_000;
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut s = String::from("{\"name\": \"slow\", \"polygon\": [");
    for k in 0..n {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let jitter = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.6;
        let t = std::f64::consts::TAU * (k as f64 + jitter) / n as f64;
        if k > 0 {
            s.push(',');
        }
        s.push_str(&format!("[{:.9},{:.9}]", 100.0 * t.cos(), 100.0 * t.sin()));
    }
    s.push_str("]}");
    s.into_bytes()
}
