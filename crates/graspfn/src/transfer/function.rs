//! A transfer function as a lifted, non-decreasing circular sequence of steps and ramps,
//! and what the planner and the verifier ask of it: values (one at a time, or many through
//! a [`Lookup`]), one-sided limits, breakpoints, the widest step and the largest jump.

use crate::geom::lift_into;

/// A step or a ramp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PieceKind {
    /// Every angle of the interval goes to `to` (lifted: it may lie outside the
    /// interval, by less than a period).
    Step {
        /// The angle the step maps to.
        to: f64,
    },
    /// `F(θ) = θ` on the interval.
    Ramp,
}

/// One piece `[from, to)` of a transfer function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransferPiece {
    /// Start (included).
    pub from: f64,
    /// End (excluded).
    pub to: f64,
    /// What the piece does.
    pub kind: PieceKind,
}

impl TransferPiece {
    /// The piece's width.
    pub fn width(&self) -> f64 {
        self.to - self.from
    }

    /// `F(x)` on this piece (lifted).
    pub fn value_at(&self, x: f64) -> f64 {
        match self.kind {
            PieceKind::Step { to } => to,
            PieceKind::Ramp => x,
        }
    }

    /// The piece moved by `s` (both its interval and its image).
    pub fn shifted(&self, s: f64) -> TransferPiece {
        TransferPiece {
            from: self.from + s,
            to: self.to + s,
            kind: match self.kind {
                PieceKind::Step { to } => PieceKind::Step { to: to + s },
                PieceKind::Ramp => PieceKind::Ramp,
            },
        }
    }
}

/// Which transfer function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TransferKind {
    /// Squeeze, period π.
    Squeeze,
    /// Push, period 2π.
    Push,
    /// Push-grasp, period 2π.
    PushGrasp,
}

/// A transfer function: pieces covering `[pieces[0].from, pieces[0].from + period)`,
/// with `pieces[0].from` in `[0, period)` the first piece start there.
#[derive(Clone, Debug, PartialEq)]
pub struct Transfer {
    /// Which function.
    pub kind: TransferKind,
    /// π or 2π.
    pub period: f64,
    /// The pieces, contiguous and increasing.
    pub pieces: Vec<TransferPiece>,
    /// The smallest `T` dividing the period with `F(θ + T) = F(θ) + T`, to within
    /// [`SYMMETRY`](crate::tolerance::SYMMETRY).
    pub symmetry: f64,
    /// How far `F(θ + T)` is from `F(θ) + T` at most (radians, 0 for `T` the period):
    /// what plans made under the symmetry lose of their margin.
    pub symmetry_error: f64,
}

/// Angles closer than this are the same when pieces are merged or compared (radians).
pub const PIECE_ANGLE: f64 = 1e-9;

/// Jumps of a transfer function equal within this (radians) are equally large.
pub const JUMP_TIE: f64 = 1e-9;

impl Transfer {
    /// The index of the piece holding `x` and the whole periods by which `x` lies
    /// beyond the first period.
    fn locate(&self, x: f64) -> (usize, f64) {
        let start = self.pieces[0].from;
        let xl = lift_into(x, start, self.period);
        let i = self
            .pieces
            .partition_point(|p| p.from <= xl)
            .saturating_sub(1);
        (i, x - xl)
    }

    /// `F(x)`, lifted.
    pub fn eval(&self, x: f64) -> f64 {
        let (i, off) = self.locate(x);
        self.pieces[i].value_at(x - off) + off
    }

    /// `F(x⁻)`, the limit from the left, lifted.
    pub fn eval_left(&self, x: f64) -> f64 {
        let (i, off) = self.locate(x);
        let xl = x - off;
        if xl == self.pieces[i].from {
            let prev = if i == 0 {
                self.pieces[self.pieces.len() - 1].shifted(-self.period)
            } else {
                self.pieces[i - 1]
            };
            return prev.value_at(xl) + off;
        }
        self.pieces[i].value_at(xl) + off
    }

    /// Appends this function's pieces restricted to `[a, b)` (lifted, `b − a ≤ period`).
    pub fn restrict(&self, a: f64, b: f64, out: &mut Vec<TransferPiece>) {
        let (mut i, mut off) = self.locate(a);
        let mut x = a;
        let n = self.pieces.len();
        for _ in 0..=n + 1 {
            if x >= b {
                break;
            }
            let p = self.pieces[i].shifted(off);
            let end = p.to.min(b);
            if end > x {
                out.push(TransferPiece {
                    from: x,
                    to: end,
                    kind: p.kind,
                });
            }
            x = end;
            i += 1;
            if i == n {
                i = 0;
                off += self.period;
            }
        }
    }

    /// Piece boundaries (lifted starts) over `[lo, lo + span]`, with `F` just after
    /// (`F(b)`) and just before (`F(b⁻)`) each.
    pub fn breakpoints(&self, lo: f64, span: f64) -> Vec<Breakpoint> {
        let n = self.pieces.len();
        let (mut i, mut off) = self.locate(lo);
        // Start at the piece boundary at or before lo.
        let mut out = Vec::new();
        let mut guard = 0usize;
        loop {
            let p = self.pieces[i].shifted(off);
            if p.from > lo + span + 1e-15 || guard > 4 * n + 8 + (span / self.period) as usize * n {
                break;
            }
            let (j, extra) = if i == 0 {
                (n - 1, off - self.period)
            } else {
                (i - 1, off)
            };
            let prev = self.pieces[j].shifted(extra);
            out.push(Breakpoint {
                at: p.from,
                right: p.value_at(p.from),
                left: prev.value_at(p.from),
                ramp_after: matches!(p.kind, PieceKind::Ramp),
            });
            i += 1;
            if i == n {
                i = 0;
                off += self.period;
            }
            guard += 1;
        }
        out
    }

    /// The widest step.
    ///
    /// Steps whose widths agree within `tie` (radians) are equally wide, and the first of
    /// them is chosen: the choice must not depend on rounding (a part and its scaled copy,
    /// whose two equal steps differ in the last bits, get the same plan).
    pub fn widest_step(&self, tie: f64) -> Option<TransferPiece> {
        let mut best: Option<TransferPiece> = None;
        for p in &self.pieces {
            if matches!(p.kind, PieceKind::Step { .. })
                && best.is_none_or(|b| p.width() > b.width() + tie)
            {
                best = Some(*p);
            }
        }
        best
    }

    /// Whether the function is the identity (one ramp around the circle).
    pub fn is_identity(&self) -> bool {
        self.pieces
            .iter()
            .all(|p| matches!(p.kind, PieceKind::Ramp))
    }
}

/// [`Transfer::eval`] at many points: the same values, the piece found by a grid over the
/// period that narrows the binary search to a few pieces. The narrowed search is used only
/// where the pieces just outside it show that it holds the partition point, so the piece
/// is always the one [`Transfer::eval`] finds.
pub struct Lookup<'a> {
    f: &'a Transfer,
    /// `grid[c]`: the pieces starting at or before the `c`-th grid point.
    grid: Vec<u32>,
    scale: f64,
}

impl<'a> Lookup<'a> {
    /// A grid of one cell per piece over `f`'s period.
    pub fn new(f: &'a Transfer) -> Lookup<'a> {
        let n = f.pieces.len();
        let increasing = f.pieces.windows(2).all(|w| w[0].from < w[1].from);
        let cells = if increasing && n < u32::MAX as usize {
            n
        } else {
            0
        };
        let start = f.pieces[0].from;
        let scale = cells as f64 / f.period;
        let grid = (0..=cells)
            .map(|c| {
                let x = start + c as f64 / scale;
                f.pieces.partition_point(|p| p.from <= x) as u32
            })
            .collect();
        Lookup { f, grid, scale }
    }

    /// `F(x)`, lifted: [`Transfer::eval`].
    pub fn eval(&self, x: f64) -> f64 {
        let f = self.f;
        let start = f.pieces[0].from;
        let xl = lift_into(x, start, f.period);
        let off = x - xl;
        let all = &f.pieces;
        let cells = self.grid.len() - 1;
        let mut at = None;
        if cells > 0 {
            let c = ((xl - start) * self.scale).max(0.0) as usize;
            let lo = self.grid[c.min(cells).saturating_sub(1)] as usize;
            let hi = self.grid[(c + 2).min(cells)] as usize;
            if (lo == 0 || all[lo - 1].from <= xl) && (hi == all.len() || all[hi].from > xl) {
                at = Some(lo + all[lo..hi].partition_point(|p| p.from <= xl));
            }
        }
        let pp = at.unwrap_or_else(|| all.partition_point(|p| p.from <= xl));
        all[pp.saturating_sub(1)].value_at(x - off) + off
    }
}

/// A piece boundary `b` with `F(b)` (`right`) and `F(b⁻)` (`left`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Breakpoint {
    /// Where.
    pub at: f64,
    /// `F(b)`.
    pub right: f64,
    /// `F(b⁻)`.
    pub left: f64,
    /// Whether the piece that starts at `b` is a ramp (`F(x) = x` on it).
    pub ramp_after: bool,
}

/// The breakpoint with the largest jump `F(b) − F(b⁻)`: cutting the circle there
/// gives the narrowest image of the whole circle, `T` minus the jump. Of jumps equal
/// within [`JUMP_TIE`] the first is taken, so that rounding never changes the choice.
pub fn largest_jump(bps: &[Breakpoint]) -> Breakpoint {
    let jump = |b: &Breakpoint| b.right - b.left;
    let max = bps.iter().map(jump).fold(f64::NEG_INFINITY, f64::max);
    bps.iter()
        .copied()
        .find(|b| jump(b) >= max - JUMP_TIE)
        .unwrap_or(Breakpoint {
            at: 0.0,
            right: 0.0,
            left: 0.0,
            ramp_after: false,
        })
}
