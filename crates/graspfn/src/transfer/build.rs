//! Transfer functions built from the derivative's sign runs (Facts 1 and 2), and the
//! push-grasp function as their composition (Fact 3), with their symmetry periods.

use crate::extrema::extremum::Extrema;
use crate::geom::{cyclic_symmetry, wrap};
use crate::pair::run::{run_end, Run};
use crate::tolerance::SYMMETRY;
use crate::transfer::function::{PieceKind, Transfer, TransferKind, TransferPiece, PIECE_ANGLE};

impl Transfer {
    /// The squeeze (from the diameter's extrema) or push (from the radius's) function.
    pub fn from_extrema(kind: TransferKind, e: &Extrema) -> Transfer {
        Transfer::from_pieces(kind, e.period, pieces_of_runs(&e.runs, e.period))
    }

    /// A transfer function from contiguous lifted pieces covering one period.
    pub fn from_pieces(kind: TransferKind, period: f64, pieces: Vec<TransferPiece>) -> Transfer {
        let pieces = normalise(merge_steps(pieces, period), period);
        let (symmetry, symmetry_error) = symmetry_of(&pieces, period);
        Transfer {
            kind,
            period,
            pieces,
            symmetry,
            symmetry_error,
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
            if same_map(last.kind, p.kind, 0.0) {
                last.to = p.to;
                continue;
            }
        }
        out.push(p);
    }
    if out.len() > 1 {
        let first = out[0];
        let last = out[out.len() - 1];
        if same_map(first.kind, last.kind, period) {
            out.remove(0);
            let l = out.last_mut().expect("at least one piece");
            l.to = first.to + period;
        }
    }
    // A single ramp round the whole circle (a disc) is the identity from 0.
    if let [only] = out.as_slice() {
        if only.kind == PieceKind::Ramp {
            return vec![TransferPiece {
                from: 0.0,
                to: period,
                kind: PieceKind::Ramp,
            }];
        }
    }
    out
}

/// Whether two neighbouring pieces are one: steps to one angle (the first's target `shift`
/// above the second's, across the period's end), or two ramps.
fn same_map(a: PieceKind, b: PieceKind, shift: f64) -> bool {
    match (a, b) {
        (PieceKind::Step { to: x }, PieceKind::Step { to: y }) => {
            (x + shift - y).abs() <= PIECE_ANGLE
        }
        (PieceKind::Ramp, PieceKind::Ramp) => true,
        _ => false,
    }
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

/// The smallest `T = period/m` with the pieces repeating under a shift by `T` (ends and
/// targets within [`SYMMETRY`]), and the largest mismatch of that repetition.
fn symmetry_of(pieces: &[TransferPiece], period: f64) -> (f64, f64) {
    let k = pieces.len();
    if k == 0 || pieces.iter().all(|p| matches!(p.kind, PieceKind::Ramp)) {
        return (period, 0.0);
    }
    let dist = |a: f64, b: f64| {
        let d = wrap(a - b, period);
        d.min(period - d)
    };
    // The largest mismatch of the pieces shifted by `shift` places and `t`, or None
    // where their kinds differ or it exceeds the tolerance.
    let mismatch = |shift: usize, t: f64| -> Option<f64> {
        let mut worst = 0.0f64;
        for i in 0..k {
            let a = &pieces[i];
            let b = &pieces[(i + shift) % k];
            worst = worst
                .max(dist(b.from, a.from + t))
                .max(dist(b.to, a.to + t));
            match (a.kind, b.kind) {
                (PieceKind::Ramp, PieceKind::Ramp) => {}
                (PieceKind::Step { to: x }, PieceKind::Step { to: y }) => {
                    worst = worst.max(dist(y, x + t))
                }
                _ => return None,
            }
            // Most shifts fail at their first pieces: stop there.
            if worst > SYMMETRY {
                return None;
            }
        }
        Some(worst)
    };
    let t = cyclic_symmetry(k, period, |shift, t| mismatch(shift, t).is_some());
    let m = (period / t).round() as usize;
    let error = if m > 1 {
        mismatch(k / m, t).unwrap_or(0.0)
    } else {
        0.0
    };
    (t, error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transfer::function::Transfer;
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
