//! The integration grid of an output: its terms sampled once when the engine is built, with
//! running sums from either side, so that a grid sum over a stretch of the envelope costs two
//! lookups whatever the resolution.

use super::envelope::{Piece, PieceSink};
use super::equal_width::VisibleTerm;
use super::segment::Elementary;
use crate::defuzz::Integration;
use crate::math::{fmax, fmin};
use crate::membership::MembershipFunction;
use alloc::vec;
use alloc::vec::Vec;

#[derive(Clone, Debug)]
pub(crate) struct Grid {
    /// The number of points.
    pub n: usize,
    /// The abscissae.
    pub xs: Vec<f64>,
    /// `tab[k * n + i] = mu_k(x_i)`.
    pub tab: Vec<f64>,
    /// `prefix[k * (n + 1) + i] = [sum_{j < i} mu_k(x_j), sum_{j < i} x_j mu_k(x_j)]`, the two
    /// side by side (a piece's two sums are one vector operation).
    prefix: Vec<[f64; 2]>,
    /// The same from the right, `sum_{j >= i}`: a falling flank's sum is a difference of these,
    /// each dominated by the flank's own largest values (a difference of prefix sums would
    /// lose a far tail below the rounding of the peak before it).
    suffix: Vec<[f64; 2]>,
    /// `ones[i] = [i, sum_{j < i} x_j]`, the same sums for the constant 1.
    ones: Vec<[f64; 2]>,
    /// `x_i = lo + (i + offset) / inv_dx`.
    inv_dx: f64,
    offset: f64,
    n_f64: f64,
}

impl Grid {
    /// `[sum mu, sum x mu]` of `term` over the points `a..b` of a rising stretch, from the
    /// left's running sums.
    #[inline(always)]
    fn rising(&self, term: u32, a: usize, b: usize) -> [f64; 2] {
        let base = term as usize * (self.n + 1);
        let (p, q) = (self.prefix[base + b], self.prefix[base + a]);
        [p[0] - q[0], p[1] - q[1]]
    }

    /// The same over a falling stretch, from the right's running sums (see `Grid::suffix`).
    #[inline(always)]
    fn falling(&self, term: u32, a: usize, b: usize) -> [f64; 2] {
        let base = term as usize * (self.n + 1);
        let (p, q) = (self.suffix[base + a], self.suffix[base + b]);
        [p[0] - q[0], p[1] - q[1]]
    }

    /// `[count, sum x]` over the points `a..b`, the sums of the constant 1.
    #[inline(always)]
    fn constant(&self, a: usize, b: usize) -> [f64; 2] {
        let (p, q) = (self.ones[b], self.ones[a]);
        [p[0] - q[0], p[1] - q[1]]
    }

    /// How many grid points lie strictly left of `x`.
    #[inline]
    fn count_below(&self, lo: f64, x: f64) -> usize {
        // Clamped into [0, n] (NaN to 0), then the nearest integer, and up when below: no
        // branches, as piece ends fall anywhere.
        let t = fmin(fmax((x - lo) * self.inv_dx - self.offset, 0.0), self.n_f64);
        let (k, kf) = crate::math::round_small(t);
        k + usize::from(kf < t)
    }
}

/// Grid sums of an envelope by prefix sums: constant time per piece.
pub(crate) struct GridSum<'a> {
    g: &'a Grid,
    lo: f64,
    hi: f64,
    i0: usize,
    /// `sum mu` so far.
    pub m0: f64,
    /// `sum x mu` so far.
    pub m1: f64,
}

impl<'a> GridSum<'a> {
    /// An empty sum over the grid `g` of the range `[lo, hi]`.
    #[inline]
    pub fn new(g: &'a Grid, lo: f64, hi: f64) -> GridSum<'a> {
        GridSum {
            g,
            lo,
            hi,
            i0: 0,
            m0: 0.0,
            m1: 0.0,
        }
    }

    /// The grid points below `x`, all of them from the range's end on (it belongs to the last
    /// piece).
    #[inline(always)]
    fn below(&self, x: f64) -> usize {
        if x >= self.hi {
            self.g.n
        } else {
            self.g.count_below(self.lo, x)
        }
    }

    /// Adds `w` times the sums `[sum mu, sum x mu]` of a stretch.
    #[inline(always)]
    fn add(&mut self, w: f64, [s0, s1]: [f64; 2]) {
        self.m0 += w * s0;
        self.m1 += w * s1;
    }

    /// A visible term of an equal-width walk: flank, plateau, flank, summed without branches
    /// (an empty part adds zeros). Its ends are ordered, and so are their indices, from `i0`
    /// (the previous term's end) on.
    #[inline(always)]
    pub fn term(&mut self, v: VisibleTerm) {
        let g = self.g;
        let i0 = self.i0;
        let (ib, ic, ie) = (
            self.below(v.plateau.0),
            self.below(v.plateau.1),
            self.below(v.hi),
        );
        self.add(1.0, g.rising(v.term, i0, ib));
        // No point on the plateau: its sums are zeros, whatever the cut (never computed).
        let cut = if ic > ib { v.cut() } else { 0.0 };
        self.add(cut, g.constant(ib, ic));
        self.add(1.0, g.falling(v.term, ic, ie));
        self.i0 = ie;
    }
}

impl PieceSink for GridSum<'_> {
    const KNOWN: bool = false;

    #[inline(always)]
    fn piece(&mut self, p: &Piece) {
        let g = self.g;
        let i1 = self.below(p.hi).max(self.i0);
        let i0 = self.i0;
        if i1 > i0 {
            let (w, sums) = match p.shape {
                Elementary::Const(v) => (v, g.constant(i0, i1)),
                Elementary::Gauss { mean, .. } if p.lo >= mean => {
                    (p.factor, g.falling(p.term, i0, i1))
                }
                Elementary::Linear { slope, .. } if slope < 0.0 => {
                    (p.factor, g.falling(p.term, i0, i1))
                }
                Elementary::Gauss { .. } | Elementary::Linear { .. } => {
                    (p.factor, g.rising(p.term, i0, i1))
                }
            };
            self.add(w, sums);
        }
        self.i0 = i1;
    }
}

impl Grid {
    /// The terms sampled on the grid of `integration` over `[lo, hi]` (`n` points), with their
    /// running sums; with fuzzylite's comparisons to within `tolerance` when it is not 0.
    pub fn new(
        integration: Integration,
        lo: f64,
        hi: f64,
        n: usize,
        terms: &[MembershipFunction],
        tolerance: f64,
    ) -> Grid {
        let xs: Vec<f64> = (0..n).map(|i| integration.abscissa(lo, hi, i)).collect();
        let mut tab = Vec::with_capacity(n * terms.len());
        let mut prefix = Vec::with_capacity((n + 1) * terms.len());
        for t in terms {
            let (mut s0, mut s1) = (0.0, 0.0);
            prefix.push([0.0, 0.0]);
            for &x in &xs {
                let m = if tolerance > 0.0 {
                    t.fuzzylite_degree(x, tolerance)
                } else {
                    t.degree(x)
                };
                tab.push(m);
                s0 += m;
                s1 += x * m;
                prefix.push([s0, s1]);
            }
        }
        let mut suffix = vec![[0.0, 0.0]; (n + 1) * terms.len()];
        for k in 0..terms.len() {
            let (mut s0, mut s1) = (0.0, 0.0);
            for i in (0..n).rev() {
                let (x, m) = (xs[i], tab[k * n + i]);
                s0 += m;
                s1 += x * m;
                suffix[k * (n + 1) + i] = [s0, s1];
            }
        }
        // Where point `i` lies: `x_i = lo + (i + offset) / inv_dx` (no grid is built for the
        // exact integration).
        let (inv_dx, offset) = match integration {
            Integration::Midpoint { cells } => (cells as f64 / (hi - lo), 0.5),
            Integration::Trapezoid { .. } | Integration::Samples { .. } | Integration::Exact => {
                ((n.max(2) - 1) as f64 / (hi - lo), 0.0)
            }
        };
        let mut ones = Vec::with_capacity(n + 1);
        let mut s = 0.0;
        ones.push([0.0, 0.0]);
        for (i, &x) in xs.iter().enumerate() {
            s += x;
            ones.push([(i + 1) as f64, s]);
        }
        Grid {
            n,
            xs,
            tab,
            prefix,
            suffix,
            ones,
            inv_dx,
            offset,
            n_f64: n as f64,
        }
    }
}
