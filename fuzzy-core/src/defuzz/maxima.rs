//! The bisector and the maxima (smallest, mean, largest): exactly from the pieces of a walked
//! envelope, or on an integration grid as fuzzylite computes them.

use super::Maxima;
use crate::aggregate::envelope::Piece;
use crate::aggregate::segment::Elementary;
use crate::math::{fmax, fmin};

/// The point that halves the area of the set made of `pieces`, by bisection on the closed-form
/// integral of the piece where the half is reached.
pub(crate) fn exact_bisector(pieces: &[Piece]) -> Option<f64> {
    if pieces.is_empty() {
        return None;
    }
    let total: f64 = pieces.iter().map(|p| p.shape.moments(p.lo, p.hi).0).sum();
    if !(total > 0.0) {
        return None;
    }
    let half = 0.5 * total;
    let mut acc = 0.0;
    for p in pieces {
        let a = p.shape.moments(p.lo, p.hi).0;
        if acc + a >= half && a > 0.0 {
            // Bisection on the piece's own closed-form integral.
            let (mut lo, mut hi) = (p.lo, p.hi);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if acc + p.shape.moments(p.lo, mid).0 < half {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        acc += a;
    }
    pieces.last().map(|p| p.hi)
}

/// The maxima of the set made of `pieces`, exactly: a piece reaches the height of the set
/// within `1e-12` relative, on a plateau (its whole width counts) or at one point (its peak).
pub(crate) fn exact_maxima(which: Maxima, pieces: &[Piece]) -> Option<f64> {
    if pieces.is_empty() {
        return None;
    }
    let peak = |p: &Piece| -> (f64, f64) {
        match p.shape {
            Elementary::Const(v) => (v, 0.5 * (p.lo + p.hi)),
            Elementary::Linear { .. } => {
                let (a, b) = (p.shape.value(p.lo), p.shape.value(p.hi));
                if a >= b { (a, p.lo) } else { (b, p.hi) }
            }
            Elementary::Gauss { mean, .. } => {
                let x = fmin(fmax(mean, p.lo), p.hi);
                (p.shape.value(x), x)
            }
        }
    };
    let h = pieces.iter().map(|p| peak(p).0).fold(0.0, fmax);
    if !(h > 0.0) {
        return None;
    }
    let tol = 1e-12 * h;
    let (mut smallest, mut largest) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut measure, mut weighted, mut points, mut count) = (0.0, 0.0, 0.0, 0.0);
    for p in pieces {
        let (v, x) = peak(p);
        if v < h - tol {
            continue;
        }
        let (l, r) = match p.shape {
            Elementary::Const(_) => (p.lo, p.hi),
            Elementary::Linear { slope: 0.0, .. } => (p.lo, p.hi),
            Elementary::Linear { .. } | Elementary::Gauss { .. } => (x, x),
        };
        smallest = fmin(smallest, l);
        largest = fmax(largest, r);
        measure += r - l;
        weighted += (r - l) * 0.5 * (l + r);
        points += x;
        count += 1.0;
    }
    Some(match which {
        Maxima::Smallest => smallest,
        Maxima::Largest => largest,
        Maxima::Mean => {
            if measure > 0.0 {
                weighted / measure
            } else {
                points / count
            }
        }
    })
}

/// The bisector of the set sampled as `e` at `xs`, walking in from both ends as fuzzylite does.
pub(crate) fn grid_bisector(e: &[f64], xs: &[f64], lo: f64, hi: f64) -> Option<f64> {
    let n = e.len();
    if n == 0 {
        return None;
    }
    let (mut left, mut right) = (0usize, 0usize);
    let (mut la, mut ra) = (0.0, 0.0);
    let (mut xl, mut xr) = (lo, hi);
    for _ in 0..n {
        if la <= ra {
            xl = xs[left];
            la += e[left];
            left += 1;
        } else {
            xr = xs[n - 1 - right];
            ra += e[n - 1 - right];
            right += 1;
        }
    }
    let total = la + ra;
    if total > 0.0 {
        Some((la * xr + ra * xl) / total)
    } else {
        None
    }
}

/// fuzzylite 6.0's comparisons to within `eps`.
fn eq6(a: f64, b: f64, eps: f64) -> bool {
    a == b || (a - b).abs() < eps || (a.is_nan() && b.is_nan())
}

/// fuzzylite 6.0's bisector of the set sampled as `e` at `xs` (its midpoints over
/// `[lo, hi]`): the two-sided sweep that grows the smaller side, areas compared to within
/// `eps`, then the inverse weighted average of the last points.
pub(crate) fn fuzzylite6_bisector(
    e: &[f64],
    xs: &[f64],
    lo: f64,
    hi: f64,
    eps: f64,
) -> Option<f64> {
    let n = e.len();
    let (mut left, mut right) = (0usize, 0usize);
    let (mut la, mut ra) = (0.0, 0.0);
    let (mut xl, mut xr) = (lo, hi);
    for _ in 0..n {
        if eq6(la, ra, eps) || la < ra {
            xl = xs[left];
            la += e[left];
            left += 1;
        } else {
            xr = xs[n - 1 - right];
            ra += e[n - 1 - right];
            right += 1;
        }
    }
    Some((la * xr + ra * xl) / (la + ra))
}

/// fuzzylite 6.0's maxima of the set sampled as `e` at `xs` (midpoints over `range`), ties to
/// within `eps`: the smallest and the largest point of the maximum, and the middle of its first
/// plateau.
pub(crate) fn fuzzylite6_maxima(
    which: Maxima,
    e: &[f64],
    xs: &[f64],
    (lo, hi): (f64, f64),
    eps: f64,
) -> f64 {
    let gt = |a: f64, b: f64| !eq6(a, b, eps) && a > b;
    let lt = |a: f64, b: f64| !eq6(a, b, eps) && a < b;
    let mut ymax = -1.0;
    match which {
        Maxima::Smallest => {
            let mut at = lo;
            for (&y, &x) in e.iter().zip(xs) {
                if gt(y, ymax) {
                    (at, ymax) = (x, y);
                }
            }
            at
        }
        Maxima::Largest => {
            let mut at = hi;
            for (&y, &x) in e.iter().zip(xs) {
                if eq6(y, ymax, eps) || y > ymax {
                    (at, ymax) = (x, y);
                }
            }
            at
        }
        Maxima::Mean => {
            let (mut first, mut last, mut plateau) = (lo, hi, false);
            for (&y, &x) in e.iter().zip(xs) {
                if gt(y, ymax) {
                    (ymax, first, last, plateau) = (y, x, x, true);
                } else if plateau && eq6(y, ymax, eps) {
                    last = x;
                } else if lt(y, ymax) {
                    plateau = false;
                }
            }
            0.5 * (last + first)
        }
    }
}

/// fuzzylite 7's bisector of the set sampled as `e` at `xs` (its midpoints): the mean of every
/// point whose cumulative area (non-finite values skipped) is, as a fraction of the whole,
/// closest to one half, ties exact. `None` for an empty set.
pub(crate) fn fuzzylite_bisector(e: &[f64], xs: &[f64]) -> Option<f64> {
    let total: f64 = e.iter().filter(|v| v.is_finite()).sum();
    let distance = |sum: f64| (sum / total - 0.5).abs();
    let (mut best, mut sum) = (f64::INFINITY, 0.0);
    for &v in e {
        if v.is_finite() {
            sum += v;
        }
        let d = distance(sum);
        if d < best {
            best = d;
        }
    }
    let (mut at, mut count, mut sum) = (0.0, 0usize, 0.0);
    for (&v, &x) in e.iter().zip(xs) {
        if v.is_finite() {
            sum += v;
        }
        if distance(sum) == best {
            at += x;
            count += 1;
        }
    }
    if count == 0 {
        return None;
    }
    Some(at / count as f64)
}

/// The maxima of the set sampled as `e` at `xs`: exact ties, as in fuzzylite 7 (fuzzylite 6
/// took the first plateau to within 1e-6).
pub(crate) fn grid_maxima(which: Maxima, e: &[f64], xs: &[f64]) -> Option<f64> {
    let h = e.iter().copied().fold(0.0, fmax);
    if !(h > 0.0) {
        return None;
    }
    let at_max = |v: f64| v >= h;
    let first = e.iter().position(|&v| at_max(v))?;
    let last = e.iter().rposition(|&v| at_max(v))?;
    Some(match which {
        Maxima::Smallest => xs[first],
        Maxima::Largest => xs[last],
        Maxima::Mean => {
            let (mut s, mut c) = (0.0, 0.0);
            for (v, x) in e.iter().zip(xs) {
                if at_max(*v) {
                    s += x;
                    c += 1.0;
                }
            }
            s / c
        }
    })
}
