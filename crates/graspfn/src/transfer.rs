//! Transfer functions (paper §2.3 and the appendix): squeeze `S`, push `P` and
//! push-grasp `G`, each a circular sequence of *steps* and *ramps*.
//!
//! Fact 1 (grasping minimises diameter) and Fact 2 (pushing minimises radius) say that a
//! part starting at `θ` turns down its potential, `d` or `r`, to the bottom of its valley:
//! where the derivative is negative it turns towards larger `θ` and stops at the end of
//! its run; where positive, towards smaller `θ`, stopping at the run's start; where zero
//! (a ramp) it does not turn at all. So each run of the derivative's sign maps to one
//! angle, a run of negative sign and the positive run after it map to the minimum
//! between them and form one *step* `[max, next max)`, and a zero run is a *ramp*
//! where `F(θ) = θ`. Steps and ramps are left-closed and right-open (§2.3).
//!
//! Every function is kept *lifted*: angles on the real line, with
//! `F(θ + period) = F(θ) + period`, and `F` non-decreasing. The image of an interval
//! `[x, y]` is then simply `[F(x), F(y)]`, which is what the planner and the verifier
//! rely on.
//!
//! Fact 3 makes the push-grasp the composition `G = S ∘ P`, lifted: after the push the
//! part sits at `p = P(θ)` and the squeeze turns it, continuously, to the bottom of the
//! valley of `d` that holds `p`, so `G(θ) = S(p)` with `S` lifted. The conventions write
//! this as `p + δ` with `δ = S(p mod 180°) − (p mod 180°)` wrapped into `(−90°, 90°]`;
//! the two agree wherever the squeeze turns the part by at most 90°, and where a
//! valley is wider than that (a part with a single step, such as the flint stone) the
//! lifted composition follows the part's real rotation and the wrapped one does not.

use crate::extrema::{Extrema, Run};
use crate::geom::{angle_close, cyclic_symmetry, lift_into, wrap};
use crate::pair::run_end;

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

    fn value_at(&self, x: f64) -> f64 {
        match self.kind {
            PieceKind::Step { to } => to,
            PieceKind::Ramp => x,
        }
    }

    fn shifted(&self, s: f64) -> TransferPiece {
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
    /// The smallest `T` dividing the period with `F(θ + T) = F(θ) + T`.
    pub symmetry: f64,
}

/// Angles closer than this are the same when pieces are merged or compared (radians).
pub const PIECE_ANGLE: f64 = 1e-9;

impl Transfer {
    /// The squeeze (from the diameter's extrema) or push (from the radius's) function.
    pub fn from_extrema(kind: TransferKind, e: &Extrema) -> Transfer {
        Transfer::from_pieces(kind, e.period, pieces_of_runs(&e.runs, e.period))
    }

    /// A transfer function from contiguous lifted pieces covering one period.
    pub fn from_pieces(kind: TransferKind, period: f64, pieces: Vec<TransferPiece>) -> Transfer {
        let pieces = normalise(merge_steps(pieces, period), period);
        let symmetry = symmetry_of(&pieces, period);
        Transfer {
            kind,
            period,
            pieces,
            symmetry,
        }
    }

    /// The push-grasp function `G = S ∘ P` (lifted; see the module notes).
    pub fn push_grasp(push: &Transfer, squeeze: &Transfer) -> Transfer {
        let mut out = Vec::with_capacity(push.pieces.len() + squeeze.pieces.len());
        for p in &push.pieces {
            match p.kind {
                PieceKind::Step { to } => out.push(TransferPiece {
                    from: p.from,
                    to: p.to,
                    kind: PieceKind::Step {
                        to: squeeze.eval(to),
                    },
                }),
                PieceKind::Ramp => squeeze.restrict(p.from, p.to, &mut out),
            }
        }
        Transfer::from_pieces(TransferKind::PushGrasp, push.period, out)
    }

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
    fn restrict(&self, a: f64, b: f64, out: &mut Vec<TransferPiece>) {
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

/// A piece boundary `b` with `F(b)` (`right`) and `F(b⁻)` (`left`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Breakpoint {
    /// Where.
    pub at: f64,
    /// `F(b)`.
    pub right: f64,
    /// `F(b⁻)`.
    pub left: f64,
}

/// Steps and ramps from the derivative's sign runs: a negative run maps to its end, a
/// positive run to its start, a zero run is a ramp.
pub fn pieces_of_runs(runs: &[Run], period: f64) -> Vec<TransferPiece> {
    let k = runs.len();
    let mut out = Vec::with_capacity(k);
    for i in 0..k {
        let from = runs[i].start;
        let to = run_end(runs, i, period);
        let kind = match runs[i].sign {
            0 => PieceKind::Ramp,
            s if s < 0 => PieceKind::Step { to },
            _ => PieceKind::Step { to: from },
        };
        out.push(TransferPiece { from, to, kind });
    }
    out
}

/// Merges adjacent steps that go to the same angle (also across the period's end).
fn merge_steps(pieces: Vec<TransferPiece>, period: f64) -> Vec<TransferPiece> {
    let mut out: Vec<TransferPiece> = Vec::with_capacity(pieces.len());
    for p in pieces {
        if p.width() <= 0.0 {
            continue;
        }
        if let Some(last) = out.last_mut() {
            if let (PieceKind::Step { to: a }, PieceKind::Step { to: b }) = (last.kind, p.kind) {
                if (a - b).abs() <= PIECE_ANGLE {
                    last.to = p.to;
                    continue;
                }
            }
        }
        out.push(p);
    }
    if out.len() > 1 {
        let first = out[0];
        let last = out[out.len() - 1];
        if let (PieceKind::Step { to: a }, PieceKind::Step { to: b }) = (first.kind, last.kind) {
            if (a + period - b).abs() <= PIECE_ANGLE {
                out.remove(0);
                let l = out.last_mut().expect("at least one piece");
                l.to = first.to + period;
            }
        }
    }
    out
}

/// Rotates and lifts the pieces so that the first starts in `[0, period)` and is the
/// first to start there.
fn normalise(mut pieces: Vec<TransferPiece>, period: f64) -> Vec<TransferPiece> {
    if pieces.is_empty() {
        return pieces;
    }
    // Lift every piece so that its start is in [0, period).
    for p in &mut pieces {
        let s = wrap(p.from, period) - p.from;
        *p = p.shifted(s);
    }
    let first = (0..pieces.len())
        .min_by(|&a, &b| pieces[a].from.total_cmp(&pieces[b].from))
        .unwrap_or(0);
    pieces.rotate_left(first);
    // Pieces after the first that started before it were lifted below: move them up.
    let base = pieces[0].from;
    for p in pieces.iter_mut().skip(1) {
        if p.from < base {
            *p = p.shifted(period);
        }
    }
    // Make the pieces exactly contiguous.
    for i in 1..pieces.len() {
        let prev_to = pieces[i - 1].to;
        pieces[i].from = prev_to;
    }
    let n = pieces.len();
    pieces[n - 1].to = base + period;
    pieces
}

/// The smallest `T = period/m` with the pieces repeating under a shift by `T`.
fn symmetry_of(pieces: &[TransferPiece], period: f64) -> f64 {
    let k = pieces.len();
    if k == 0 || pieces.iter().all(|p| matches!(p.kind, PieceKind::Ramp)) {
        return period;
    }
    let close = |a: f64, b: f64| angle_close(a, b, period, PIECE_ANGLE);
    cyclic_symmetry(k, period, |shift, t| {
        (0..k).all(|i| {
            let a = &pieces[i];
            let b = &pieces[(i + shift) % k];
            close(b.from, a.from + t)
                && close(b.to, a.to + t)
                && match (a.kind, b.kind) {
                    (PieceKind::Ramp, PieceKind::Ramp) => true,
                    (PieceKind::Step { to: x }, PieceKind::Step { to: y }) => close(y, x + t),
                    _ => false,
                }
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn runs(v: &[(f64, i8)]) -> Vec<Run> {
        v.iter().map(|&(start, sign)| Run { start, sign }).collect()
    }

    #[test]
    fn runs_become_steps_between_maxima() {
        // d' < 0 on [0.2, 1), > 0 on [1, 2), < 0 on [2, 2.5), > 0 on [2.5, π + 0.2).
        let r = runs(&[(0.2, -1), (1.0, 1), (2.0, -1), (2.5, 1)]);
        let t = Transfer::from_pieces(TransferKind::Squeeze, PI, pieces_of_runs(&r, PI));
        assert_eq!(t.pieces.len(), 2);
        assert_eq!(t.pieces[0].from, 0.2);
        assert_eq!(t.pieces[0].kind, PieceKind::Step { to: 1.0 });
        assert_eq!(t.pieces[1].kind, PieceKind::Step { to: 2.5 });
        assert!((t.eval(0.5) - 1.0).abs() < 1e-15);
        assert!((t.eval(0.1) - (2.5 - PI)).abs() < 1e-15);
        assert!((t.eval(0.5 + PI) - (1.0 + PI)).abs() < 1e-15);
        assert!((t.eval_left(2.0) - 1.0).abs() < 1e-15);
        assert!((t.eval(2.0) - 2.5).abs() < 1e-15);
    }

    #[test]
    fn ramps_map_to_themselves() {
        let r = runs(&[(0.0, 0), (0.5, -1), (1.0, 1), (2.0, 0), (2.2, 1)]);
        let t = Transfer::from_pieces(TransferKind::Squeeze, PI, pieces_of_runs(&r, PI));
        assert!((t.eval(0.3) - 0.3).abs() < 1e-15);
        assert!((t.eval(0.7) - 1.0).abs() < 1e-15);
        // After the second ramp the part climbs back down to the ramp's end.
        assert!((t.eval(2.5) - 2.2).abs() < 1e-15);
        // Before the first ramp's start (wrapping), positive run → its start 2.2 − π.
        assert!((t.eval(3.0) - 2.2).abs() < 1e-15);
    }
}
