//! The aggregated output set as a list of elementary pieces, for the exact centroid and for grid
//! sums whose cost does not grow with the resolution.
//!
//! With max aggregation and min (or product) implication the aggregated set is the upper envelope
//! `max_k min(c_k, mu_k(x))` of the clipped output terms. When every term is made of constant,
//! Gaussian or linear segments, the envelope is too: [`Envelope::build`] walks it from left to
//! right, finding the exact points where one clipped term overtakes another (closed form: a
//! quadratic in the log domain for Gaussians, a line otherwise). On each piece the integrals of
//! `mu` and `x mu` are closed form (erf and exp, or polynomials), and a grid sum over the piece is
//! the difference of two prefix sums of the tabulated term.

use super::segment::{Elementary, Segment, Segments, gauss_moments};
use crate::math::{fmax, fmin, ln, ln_call, sqrt};
use crate::norm::TNorm;

/// One piece of the envelope: `shape` on `[lo, hi)`, which is `factor * mu_term(x)` unless the
/// shape is constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// Left end.
    pub lo: f64,
    /// Right end.
    pub hi: f64,
    /// The function.
    pub shape: Elementary,
    /// The output term the piece comes from.
    pub term: u32,
    /// `shape = factor * mu_term` on the piece (1 for min implication, the cut for product).
    pub factor: f64,
    /// For a Gaussian piece, `[v(lo), g(lo), v(hi), g(hi)]` when the builder already knows them,
    /// NaN otherwise: `g` is the unscaled Gaussian and `v(x) = sign(z) erfc(|z|)` with
    /// `z = (x - mean)/(sigma sqrt 2)`, the signed complement of `erf(z) = sign(z) (1 - |v|)`,
    /// which keeps differences of erf in the tails free of cancellation.
    pub known: [f64; 4],
}

/// `erf(z_b) - erf(z_a)` from signed complements `v = sign(z) erfc(|z|)`.
#[inline]
pub fn erf_gap(va: f64, vb: f64) -> f64 {
    // The sign bit carries the sign of z, also when erfc underflows to 0 (v = -0.0).
    let sign = |v: f64| if v.is_sign_negative() { -1.0 } else { 1.0 };
    let (sa, sb) = (sign(va), sign(vb));
    if sa == sb {
        sa * (va.abs() - vb.abs())
    } else {
        sb * (1.0 - vb.abs()) - sa * (1.0 - va.abs())
    }
}

/// The signed complement `sign(z) erfc(|z|)` of `erf(z)` (see [`Piece::known`]).
#[inline]
pub fn signed_erfc(z: f64) -> f64 {
    let q = crate::math::erfc(z.abs());
    if z < 0.0 { -q } else { q }
}

/// No endpoint values known.
pub const UNKNOWN: [f64; 4] = [f64::NAN; 4];

impl Piece {
    /// `(integral of mu, integral of x mu)` over the piece, closed form.
    #[inline]
    pub fn moments(&self) -> (f64, f64) {
        if let Elementary::Gauss { mean, sigma, scale } = self.shape {
            if !(self.known[0].is_nan() || self.known[2].is_nan()) {
                let [va, ga, vb, gb] = self.known;
                return gauss_moments(mean, sigma, scale, erf_gap(va, vb), ga, gb);
            }
        }
        self.shape.moments(self.lo, self.hi)
    }
}

/// Where an envelope walk hands its pieces: a list, or a running sum.
pub trait PieceSink {
    /// Whether the sink reads [`Piece::known`] (the walks skip computing it otherwise).
    const KNOWN: bool = true;

    /// Takes the next piece (left to right).
    fn piece(&mut self, p: &Piece);

    /// Takes the next piece when it is the Gaussian `term` (`mean`, `sigma`) itself on
    /// `[lo, hi]`, with its end values `known` (see [`Piece::known`]).
    #[inline(always)]
    fn gauss(&mut self, term: u32, mean: f64, sigma: f64, (lo, hi): (f64, f64), known: [f64; 4]) {
        self.piece(&Piece {
            lo,
            hi,
            shape: Elementary::Gauss {
                mean,
                sigma,
                scale: 1.0,
            },
            term,
            factor: 1.0,
            known,
        });
    }

    /// Takes the next piece when it is the constant `c` (a plateau of `term`) on `[lo, hi]`.
    #[inline(always)]
    fn constant(&mut self, term: u32, c: f64, (lo, hi): (f64, f64)) {
        self.piece(&Piece {
            lo,
            hi,
            shape: Elementary::Const(c),
            term,
            factor: 1.0,
            known: UNKNOWN,
        });
    }
}

impl PieceSink for &mut alloc::vec::Vec<Piece> {
    #[inline]
    fn piece(&mut self, p: &Piece) {
        self.push(*p);
    }
}

/// Sums `(integral of mu, integral of x mu)` exactly.
#[derive(Clone, Copy, Debug, Default)]
pub struct MomentSum {
    /// Integral of mu so far.
    pub m0: f64,
    /// Integral of x mu so far.
    pub m1: f64,
}

impl PieceSink for MomentSum {
    #[inline(always)]
    fn piece(&mut self, p: &Piece) {
        let (a, b) = p.moments();
        self.m0 += a;
        self.m1 += b;
    }

    // The walks' two kinds of piece in closed form, inline (the general `piece` is a call).
    #[inline(always)]
    fn gauss(&mut self, _: u32, mean: f64, sigma: f64, (lo, hi): (f64, f64), known: [f64; 4]) {
        if known[0].is_nan() || known[2].is_nan() {
            let shape = Elementary::Gauss {
                mean,
                sigma,
                scale: 1.0,
            };
            let (a, b) = shape.moments(lo, hi);
            self.m0 += a;
            self.m1 += b;
            return;
        }
        let [va, ga, vb, gb] = known;
        let (m0, m1) = gauss_moments(mean, sigma, 1.0, erf_gap(va, vb), ga, gb);
        self.m0 += m0;
        self.m1 += m1;
    }

    #[inline(always)]
    fn constant(&mut self, _: u32, c: f64, (lo, hi): (f64, f64)) {
        let w = hi - lo;
        self.m0 += c * w;
        self.m1 += c * w * 0.5 * (lo + hi);
    }
}

/// How a term's activation shapes its set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Implication {
    /// `min(c, mu)`.
    Clip,
    /// `c * mu`.
    Scale,
}

impl Implication {
    /// How the t-norm `t` shapes a term, when the walk knows it (min and product).
    pub fn of(t: TNorm) -> Option<Implication> {
        match t {
            TNorm::Minimum => Some(Implication::Clip),
            TNorm::Product => Some(Implication::Scale),
            TNorm::BoundedDifference
            | TNorm::DrasticProduct
            | TNorm::EinsteinProduct
            | TNorm::HamacherProduct
            | TNorm::NilpotentMinimum => None,
        }
    }
}

/// Builds the clipped (or scaled) segments of one term, restricted to `[lo, hi]`.
pub fn implicate(
    term: &Segments,
    cut: f64,
    how: Implication,
    lo: f64,
    hi: f64,
    out: &mut Segments,
) {
    out.clear();
    for s in term.as_slice() {
        let a = fmax(s.lo, lo);
        let b = fmin(s.hi, hi);
        if !(b > a) {
            continue;
        }
        match how {
            Implication::Scale => out.push(Segment {
                lo: a,
                hi: b,
                shape: s.shape.scaled(cut),
            }),
            Implication::Clip => clip_into(s.shape, cut, a, b, out),
        }
    }
    // (`Segments::push` keeps no segment of zero width: nothing to drop.)
}

fn clip_into(shape: Elementary, c: f64, a: f64, b: f64, out: &mut Segments) {
    match shape {
        Elementary::Const(v) => out.push(Segment {
            lo: a,
            hi: b,
            shape: Elementary::Const(fmin(v, c)),
        }),
        Elementary::Gauss { mean, sigma, scale } => {
            if scale <= c {
                out.push(Segment {
                    lo: a,
                    hi: b,
                    shape,
                });
                return;
            }
            let w = sigma * sqrt(2.0 * ln(scale / c));
            let (l, r) = (mean - w, mean + w);
            let l1 = fmin(fmax(l, a), b);
            let r1 = fmin(fmax(r, a), b);
            out.push(Segment {
                lo: a,
                hi: l1,
                shape,
            });
            out.push(Segment {
                lo: l1,
                hi: r1,
                shape: Elementary::Const(c),
            });
            out.push(Segment {
                lo: r1,
                hi: b,
                shape,
            });
        }
        Elementary::Linear { slope, x0, y0 } => {
            let va = shape.value(a);
            let vb = shape.value(b);
            if va <= c && vb <= c {
                out.push(Segment {
                    lo: a,
                    hi: b,
                    shape,
                });
            } else if va >= c && vb >= c {
                out.push(Segment {
                    lo: a,
                    hi: b,
                    shape: Elementary::Const(c),
                });
            } else {
                let xc = fmin(fmax(x0 + (c - y0) / slope, a), b);
                if va < c {
                    out.push(Segment {
                        lo: a,
                        hi: xc,
                        shape,
                    });
                    out.push(Segment {
                        lo: xc,
                        hi: b,
                        shape: Elementary::Const(c),
                    });
                } else {
                    out.push(Segment {
                        lo: a,
                        hi: xc,
                        shape: Elementary::Const(c),
                    });
                    out.push(Segment {
                        lo: xc,
                        hi: b,
                        shape,
                    });
                }
            }
        }
    }
}

/// `(ln value, d/dx ln, half the second derivative of ln)` of a log-quadratic shape at `x`.
#[inline]
fn log_quad(s: &Elementary, x: f64) -> (f64, f64, f64) {
    match *s {
        Elementary::Const(v) => (ln_call(v), 0.0, 0.0),
        Elementary::Gauss { mean, sigma, scale } => {
            let inv = 1.0 / (sigma * sigma);
            let d = x - mean;
            (ln_call(scale) - 0.5 * d * d * inv, -d * inv, -0.5 * inv)
        }
        Elementary::Linear { .. } => (f64::NAN, f64::NAN, f64::NAN),
    }
}

/// Two shapes whose values differ by less than this (relative) at a point count as equal there,
/// and their slopes decide which is above: crossing points are computed only to about 1e-15
/// in x, and a value near a crossing inherits that error relative to its own size.
const TOL: f64 = 1e-10;

/// A few units in the last place of an abscissa.
const X_ULPS: f64 = 4.0 * f64::EPSILON;

/// The first point in `[a, b)` from which `s` lies strictly above `d`, if any.
#[inline]
fn overtake(s: &Elementary, d: &Elementary, a: f64, b: f64, eps: f64) -> Option<f64> {
    if s.is_linear() || d.is_linear() {
        let (sa, da) = (s.value(a), d.value(a));
        // (Gaussians never meet lines: such terms are not walked.)
        let slope = |sh: &Elementary| match *sh {
            Elementary::Linear { slope, .. } => slope,
            Elementary::Const(_) | Elementary::Gauss { .. } => 0.0,
        };
        let (ss, sd) = (slope(s), slope(d));
        let diff = sa - da;
        // Equal within rounding: relative, plus what an x rounded to 1 ulp does to the values.
        let tol = TOL * fmax(sa.abs(), da.abs())
            + X_ULPS * (a.abs() + 1.0) * (ss.abs() + sd.abs())
            + 1e-300;
        let q1 = ss - sd;
        if diff > tol {
            return Some(a);
        }
        if q1 > 0.0 {
            if diff >= -tol {
                return Some(a);
            }
            // An upward crossing within eps of a counts as at a.
            let t = fmax(-diff / q1, 0.0);
            if a + t < b {
                return Some(if t > eps { a + t } else { a });
            }
        }
        return None;
    }
    // Log domain: both shapes are constants or Gaussians.
    let sv = match *s {
        Elementary::Const(v) => v,
        Elementary::Gauss { .. } | Elementary::Linear { .. } => 1.0,
    };
    if sv <= 0.0 {
        return None;
    }
    if let Elementary::Const(v) = *d {
        if v <= 0.0 {
            return Some(a);
        }
        if let Elementary::Const(sv) = *s {
            // Two constants: the log-domain test below, `ln(sv / v) > TOL`, without the logs.
            return if sv > v * (1.0 + TOL) { Some(a) } else { None };
        }
    }
    let (ls, ds, hs) = log_quad(s, a);
    let (ld, dd, hd) = log_quad(d, a);
    let (q0, q1, q2) = (ls - ld, ds - dd, hs - hd);
    let tol = TOL + X_ULPS * (a.abs() + 1.0) * (ds.abs() + dd.abs());
    if q0 > tol {
        return Some(a);
    }
    if q0 >= -tol && (q1 > 1e-12 * (ds.abs() + dd.abs()) || (q1 >= 0.0 && q2 > 0.0)) {
        return Some(a);
    }
    // Smallest t > eps with q(t) = q2 t^2 + q1 t + q0 crossing upwards.
    let t = if q2.abs() <= 1e-14 * (hs.abs() + hd.abs()) {
        if q1 > 0.0 { -q0 / q1 } else { return None }
    } else {
        let disc = q1 * q1 - 4.0 * q2 * q0;
        if disc < 0.0 {
            return None;
        }
        let sq = sqrt(disc);
        let qq = -0.5 * (q1 + if q1 >= 0.0 { sq } else { -sq });
        let (mut r1, mut r2) = (qq / q2, if qq != 0.0 { q0 / qq } else { qq / q2 });
        if r1 > r2 {
            core::mem::swap(&mut r1, &mut r2);
        }
        // The first upward crossing; one within eps of a counts as at a (a downward one there
        // is the crossing just passed).
        let up = |r: f64| 2.0 * q2 * r + q1 > 0.0;
        if r1 > -eps && up(r1) {
            r1
        } else if r2 > -eps && up(r2) {
            r2
        } else {
            return None;
        }
    };
    if a + t < b {
        Some(if t > eps { a + t } else { a })
    } else {
        None
    }
}

/// Work space for building an envelope (allocated once, reused).
#[derive(Clone, Debug, Default)]
pub struct Envelope {
    /// The pieces, left to right, covering `[lo, hi]`.
    pub pieces: alloc::vec::Vec<Piece>,
    /// Work space of the equal-width walk: `(term, start, how)` of the terms on the envelope.
    pub(crate) stack: alloc::vec::Vec<(u32, f64, super::equal_width::Crossing)>,
    /// Per term: the cut of the equal-width walk.
    pub(crate) cuts: alloc::vec::Vec<super::equal_width::TermCut>,
    /// The active terms' clipped segments: slots reused from one build to the next (a
    /// `Segments` is large, so they are filled in place, never moved).
    terms: alloc::vec::Vec<(u32, f64, Segments)>,
    /// How many of `terms` the current build uses.
    n_terms: usize,
    cursor: alloc::vec::Vec<usize>,
}

impl Envelope {
    /// Work space for outputs with up to `terms` terms.
    pub fn with_capacity(terms: usize) -> Self {
        Envelope {
            pieces: alloc::vec::Vec::with_capacity(8 * terms * terms + 16),
            stack: alloc::vec::Vec::with_capacity(terms + 1),
            cuts: alloc::vec::Vec::with_capacity(terms),
            terms: alloc::vec::Vec::with_capacity(terms),
            n_terms: 0,
            cursor: alloc::vec::Vec::with_capacity(terms),
        }
    }

    /// Walks the envelope of the active terms (`cuts[k] > 0`) over `[lo, hi]`.
    /// Returns `false` when the walk could not be completed (it then falls back to quadrature).
    pub fn build(
        &mut self,
        term_segments: &[Segments],
        cuts: &[f64],
        how: Implication,
        lo: f64,
        hi: f64,
    ) -> bool {
        self.pieces.clear();
        self.n_terms = 0;
        self.cursor.clear();
        for (k, (segs, &c)) in term_segments.iter().zip(cuts).enumerate() {
            if c > 0.0 {
                if self.terms.len() == self.n_terms {
                    self.terms.push((0, 0.0, Segments::default()));
                }
                let slot = &mut self.terms[self.n_terms];
                implicate(segs, c, how, lo, hi, &mut slot.2);
                if slot.2.overflowed() || segs.overflowed() {
                    return false;
                }
                if slot.2.len > 0 {
                    slot.0 = k as u32;
                    slot.1 = if how == Implication::Scale { c } else { 1.0 };
                    self.n_terms += 1;
                    self.cursor.push(0);
                }
            }
        }
        let n_terms = self.n_terms;
        if n_terms == 0 {
            return true;
        }
        let (terms, cursor, pieces) = (
            &self.terms[..n_terms],
            &mut self.cursor[..n_terms],
            &mut self.pieces,
        );
        // Dominant term at lo.
        let mut d = 0;
        let mut best = f64::NEG_INFINITY;
        for (j, (_, _, segs)) in terms.iter().enumerate() {
            let v = segs.items[0].shape.value(lo);
            if v > best {
                best = v;
                d = j;
            }
        }
        let mut dseg = 0usize;
        let mut x = lo;
        let eps = 1e-12 * (hi - lo);
        let total: usize = terms.iter().map(|t| t.2.len).sum();
        let mut guard = 4 * total * total + 64;
        loop {
            if guard == 0 {
                return false;
            }
            guard -= 1;
            let (dterm, dfactor, dsegs) = &terms[d];
            let Some(dcur) = dsegs.as_slice().get(dseg) else {
                return false;
            };
            let dshape = &dcur.shape;
            let mut next = fmin(dcur.hi, hi);
            let mut who: Option<(usize, usize)> = None;
            for (j, ((_, _, segs), cur)) in terms.iter().zip(cursor.iter_mut()).enumerate() {
                if j == d {
                    continue;
                }
                let items = segs.as_slice();
                let mut c = *cur;
                while c + 1 < items.len() && items[c].hi <= x {
                    c += 1;
                }
                *cur = c;
                while let Some(s) = items.get(c) {
                    let a = fmax(x, s.lo);
                    if a >= next {
                        break;
                    }
                    let b = fmin(next, s.hi);
                    if let Some(t) = overtake(&s.shape, dshape, a, b, eps) {
                        if t < next || who.is_none() && t <= next {
                            next = t;
                            who = Some((j, c));
                        }
                        break;
                    }
                    c += 1;
                }
            }
            if next > x {
                pieces.push(Piece {
                    lo: x,
                    hi: next,
                    shape: *dshape,
                    term: *dterm,
                    factor: *dfactor,
                    known: UNKNOWN,
                });
            }
            x = next;
            if x >= hi {
                break;
            }
            match who {
                Some((j, s)) => {
                    d = j;
                    dseg = s;
                }
                None => {
                    if dseg + 1 < dsegs.len {
                        dseg += 1;
                    } else {
                        return false;
                    }
                }
            }
        }
        true
    }
}
