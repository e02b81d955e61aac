//! A part that takes long to plan, for the tests of time limits (the server's, and
//! `graspfn batch --time-limit`, which includes this file by path).

/// Points of a circle at jittered angles, as a JSON part: no symmetry, and a push-grasp
/// plan of about a thousand actions that takes this machine half a minute.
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
