//! The two structures the pair search (`plan::pairs`) runs on: the first index from a
//! point whose value reaches a threshold ([`Firsts`], a max-tree over blocks), and the
//! starts' wake-ups by the limit that wakes them ([`Wakes`], buckets over the limits of a
//! chain, which only grow).

/// No entry.
pub const NONE: u32 = u32::MAX;

/// Values per block of [`Firsts`].
const BLOCK: usize = 16;

/// The first index `q ≥ from` with `v[q] ≥ t`, for any `from` and `t`: a scan of the rest
/// of `from`'s block, a max-tree over the blocks' maxima (small enough to stay in cache),
/// a scan of the block it finds. `O(BLOCK + log(n / BLOCK))`.
pub struct Firsts {
    v: Vec<f64>,
    size: usize,
    blocks: usize,
    tree: Vec<f64>,
}

impl Firsts {
    /// Over the values `v`.
    pub fn new(v: &[f64]) -> Firsts {
        let blocks = v.len().div_ceil(BLOCK).max(1);
        let size = blocks.next_power_of_two();
        let mut tree = vec![f64::NEG_INFINITY; 2 * size];
        for (b, c) in v.chunks(BLOCK).enumerate() {
            tree[size + b] = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        }
        for i in (1..size).rev() {
            tree[i] = tree[2 * i].max(tree[2 * i + 1]);
        }
        Firsts {
            v: v.to_vec(),
            size,
            blocks,
            tree,
        }
    }

    /// `v[q]`.
    #[inline]
    pub fn value(&self, q: usize) -> f64 {
        self.v[q]
    }

    /// The largest value.
    pub fn max(&self) -> f64 {
        self.tree[1]
    }

    /// The first `q ≥ from` with `v[q] ≥ t`.
    pub fn first(&self, from: usize, t: f64) -> Option<usize> {
        let n = self.v.len();
        if from >= n {
            return None;
        }
        let b = from / BLOCK;
        let end = ((b + 1) * BLOCK).min(n);
        if let Some(d) = self.v[from..end].iter().position(|&x| x >= t) {
            return Some(from + d);
        }
        let b = self.first_block(b + 1, t)?;
        let lo = b * BLOCK;
        let d = self.v[lo..(lo + BLOCK).min(n)]
            .iter()
            .position(|&x| x >= t)?;
        Some(lo + d)
    }

    /// The first block `b ≥ from` whose maximum reaches `t`.
    fn first_block(&self, from: usize, t: f64) -> Option<usize> {
        if from >= self.blocks {
            return None;
        }
        let mut i = from + self.size;
        if self.tree[i] < t {
            // Up while the node is a right child, then across to the right sibling,
            // until a sibling reaches t; then down to its first leaf that does.
            loop {
                while i & 1 == 1 {
                    i >>= 1;
                    if i <= 1 {
                        return None;
                    }
                }
                i += 1;
                if self.tree[i] >= t {
                    break;
                }
            }
            while i < self.size {
                i *= 2;
                if self.tree[i] < t {
                    i += 1;
                }
            }
        }
        Some(i - self.size).filter(|&b| b < self.blocks)
    }
}

/// Each start's one pending wake-up: a key (the start wakes once the limit is above it)
/// and a point its end pointer has reached. The keys go into buckets by value, from the
/// first limit to the cap; a limit takes the buckets below its own whole, and checks its
/// own bucket's keys one by one, so the buckets only decide the work, never the answer.
pub struct Wakes {
    key: Vec<f64>,
    from: Vec<u32>,
    next: Vec<u32>,
    head: Vec<u32>,
    base: f64,
    scale: f64,
    cur: usize,
}

impl Wakes {
    /// For `starts` starts, limits from `base` up to about `top`, in `buckets` buckets.
    pub fn new(starts: usize, base: f64, top: f64, buckets: usize) -> Wakes {
        let buckets = buckets.max(1);
        let span = top - base;
        Wakes {
            key: vec![f64::INFINITY; starts],
            from: vec![0; starts],
            next: vec![NONE; starts],
            head: vec![NONE; buckets],
            base,
            scale: if span > 0.0 {
                buckets as f64 / span
            } else {
                0.0
            },
            cur: 0,
        }
    }

    fn bucket(&self, key: f64) -> usize {
        let x = (key - self.base) * self.scale;
        let last = self.head.len() - 1;
        if x >= last as f64 {
            last
        } else if x > 0.0 {
            (x as usize).max(self.cur)
        } else {
            self.cur
        }
    }

    /// Start `p` wakes once the limit is above `key` (never if `key` is infinite), its
    /// pointer at `from` or beyond. A start has one wake-up at a time.
    pub fn set(&mut self, p: usize, key: f64, from: usize) {
        if key.is_nan() || key == f64::INFINITY {
            return;
        }
        self.key[p] = key;
        self.from[p] = from as u32;
        let b = self.bucket(key);
        self.next[p] = self.head[b];
        self.head[b] = p as u32;
    }

    /// The starts whose keys are below `limit` (not below any earlier limit), taken out,
    /// with their points, into `out`.
    pub fn due(&mut self, limit: f64, out: &mut Vec<(usize, usize)>) {
        let last = self.bucket(limit);
        for b in self.cur..=last {
            let mut e = std::mem::replace(&mut self.head[b], NONE);
            self.cur = b;
            while e != NONE {
                let p = e as usize;
                e = self.next[p];
                if self.key[p] < limit {
                    out.push((p, self.from[p] as usize));
                } else {
                    let (key, from) = (self.key[p], self.from[p] as usize);
                    self.set(p, key, from);
                }
            }
        }
        self.cur = last;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tiny deterministic generator.
    fn rng(seed: &mut u64) -> f64 {
        *seed ^= *seed << 13;
        *seed ^= *seed >> 7;
        *seed ^= *seed << 17;
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn firsts_finds_what_a_scan_finds() {
        let mut s = 0x1234_5678_9abc_def1u64;
        for n in [1usize, 2, 15, 16, 17, 100, 1000] {
            let v: Vec<f64> = (0..n).map(|_| rng(&mut s)).collect();
            let f = Firsts::new(&v);
            for _ in 0..300 {
                let from = (rng(&mut s) * (n + 2) as f64) as usize;
                let t = rng(&mut s) * 1.1;
                let want = (from..n).find(|&q| v[q] >= t);
                assert_eq!(f.first(from, t), want, "n {n} from {from} t {t}");
            }
        }
    }

    #[test]
    fn wakes_give_every_key_below_the_limit_once() {
        let mut s = 0x0fed_cba9_8765_4321u64;
        let n = 500;
        let mut w = Wakes::new(n, 0.0, 1.0, 64);
        let mut keys: Vec<f64> = (0..n).map(|_| rng(&mut s) * 1.5).collect();
        for (p, &k) in keys.iter().enumerate() {
            w.set(p, k, p);
        }
        let mut limit = 0.0;
        let mut out = Vec::new();
        while limit < 2.0 {
            limit += rng(&mut s) * 0.05;
            out.clear();
            w.due(limit, &mut out);
            for &(p, from) in &out {
                assert!(keys[p] < limit && from == p, "{p}");
                keys[p] = f64::INFINITY;
                if p % 3 == 0 {
                    // Woken again later.
                    keys[p] = limit + rng(&mut s) * 0.3;
                    w.set(p, keys[p], p);
                }
            }
            assert!(
                keys.iter().all(|&k| k >= limit),
                "a key below {limit} was kept"
            );
        }
    }
}
