//! A centroid's grid sums cell by cell: at each cell of the integration grid the aggregated set
//! is `e_i = max_t T(c_t, mu_t(x_i))` (max aggregation, min or product implication), the terms
//! tabulated when the engine is built. Where the terms' envelope is costly to walk (many
//! segments, few cells) or cannot be walked at all, this costs less: each term is folded into
//! the cells where it is not zero (its band) in one plain loop the compiler vectorises, then
//! the cells are summed.
//!
//! The sums are kept in [`LANES`] running pairs, cell `i` into pair `i % LANES`, added up at the
//! end as `(p_0 + p_1) + (p_2 + p_3)`: independent chains a processor overlaps, where a single
//! running sum waits for each addition. (fuzzylite keeps one; the difference is rounding.)
//!
//! A term left out of a cell outside its band changes nothing there: it is `+0` there, and
//! `max(e, T(c, +0))` is `e` for any `e >= +0` but for the sign of a zero, which no sum sees.

use super::grid::Grid;
use crate::math::{fmax, fmin};
use crate::norm::TNorm;
use alloc::vec::Vec;

/// The running sums per point, cell `i` into pair `i % LANES`.
pub const LANES: usize = 4;

/// What one evaluation spends, in instructions, measured with callgrind on fuzzylite's
/// examples (`benches/fuzzylite/compare.sh --instructions`): the cells about this much per
/// cell of a band, per cell for the sums and once; an envelope walk about this much per
/// segment of the terms (from 125 on `mamdani/ObstacleAvoidance`, whose two ramps it walks in
/// fewer instructions than the cells, to 290 on `hybrid/tipper`, in more).
const PER_BAND_CELL: usize = 2;
const PER_CELL: usize = 4;
const ONCE: usize = 250;
const PER_SEGMENT: usize = 150;

/// The implications the cells apply (a term is `T(c, mu)` under it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CellNorm {
    /// `min(c, mu)`.
    Minimum,
    /// `c mu`.
    Product,
}

impl CellNorm {
    /// The cells' form of `t`, if they have one.
    pub fn of(t: TNorm) -> Option<CellNorm> {
        match t {
            TNorm::Minimum => Some(CellNorm::Minimum),
            TNorm::Product => Some(CellNorm::Product),
            TNorm::BoundedDifference
            | TNorm::DrasticProduct
            | TNorm::EinsteinProduct
            | TNorm::HamacherProduct
            | TNorm::NilpotentMinimum => None,
        }
    }
}

/// A cell's shaping of a term, chosen once per output (monomorphised: no test per cell).
trait Shape {
    fn apply(c: f64, mu: f64) -> f64;
}

struct Min;
struct Prod;

impl Shape for Min {
    #[inline(always)]
    fn apply(c: f64, mu: f64) -> f64 {
        fmin(c, mu)
    }
}

impl Shape for Prod {
    #[inline(always)]
    fn apply(c: f64, mu: f64) -> f64 {
        c * mu
    }
}

/// One point's sums over the cells: `sum e_i`, `sum x_i e_i`, and the set at the first and
/// last cell (the trapezoid rule halves them).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CellSums {
    /// `sum e_i`.
    pub m0: f64,
    /// `sum x_i e_i`.
    pub m1: f64,
    /// `e_0`.
    pub first: f64,
    /// `e_{n-1}`.
    pub last: f64,
}

/// An output's terms on its grid, cell by cell.
#[derive(Clone, Debug)]
pub struct Cells {
    norm: CellNorm,
    /// Per term, the cells from its first to its last that is not `+0`, and the term's
    /// degrees on them (empty when it is `+0` everywhere).
    bands: Vec<(usize, Vec<f64>)>,
    /// The grid's abscissae.
    xs: Vec<f64>,
}

impl Cells {
    /// The cells of grid `g` (of `terms` terms) under `norm`, when they cost less than
    /// walking the envelope of terms made of `segments` elementary segments in all (`None`:
    /// the envelope cannot be walked) and every tabulated degree is finite.
    pub fn new(g: &Grid, terms: usize, norm: CellNorm, segments: Option<usize>) -> Option<Cells> {
        let n = g.n;
        if n == 0 || g.tab.len() != n * terms || g.tab.iter().any(|m| !m.is_finite()) {
            return None;
        }
        let bands: Vec<(usize, Vec<f64>)> = g
            .tab
            .chunks_exact(n)
            .map(|row| {
                let zero = |m: &f64| m.to_bits() == 0;
                match (
                    row.iter().position(|m| !zero(m)),
                    row.iter().rposition(|m| !zero(m)),
                ) {
                    (Some(a), Some(b)) => (a, row[a..=b].to_vec()),
                    _ => (0, Vec::new()),
                }
            })
            .collect();
        let banded: usize = bands.iter().map(|b| b.1.len()).sum();
        let cost = PER_BAND_CELL * banded + PER_CELL * n + ONCE;
        if segments.is_some_and(|s| cost >= PER_SEGMENT * s) {
            return None;
        }
        Some(Cells {
            norm,
            bands,
            xs: g.xs[..n].to_vec(),
        })
    }

    /// The first and last cell's abscissae.
    pub fn ends(&self) -> (f64, f64) {
        (
            self.xs.first().copied().unwrap_or(f64::NAN),
            self.xs.last().copied().unwrap_or(f64::NAN),
        )
    }

    /// One point's sums from its `cuts` (one per term; a term is activated when its cut is
    /// positive), the set at each cell into `e` (at least one per cell).
    pub fn point(&self, cuts: &[f64], e: &mut [f64]) -> CellSums {
        match self.norm {
            CellNorm::Minimum => self.sums::<Min>(cuts, e),
            CellNorm::Product => self.sums::<Prod>(cuts, e),
        }
    }

    #[inline(always)]
    fn sums<S: Shape>(&self, cuts: &[f64], e: &mut [f64]) -> CellSums {
        let n = self.xs.len();
        let Some(e) = e.get_mut(..n) else {
            return CellSums::default();
        };
        e.fill(0.0);
        for (&c, (start, band)) in cuts.iter().zip(&self.bands) {
            if !(c > 0.0) {
                continue;
            }
            for (e, &mu) in e.iter_mut().skip(*start).zip(band) {
                *e = fmax(*e, S::apply(c, mu));
            }
        }
        lane_sums(e, &self.xs)
    }
}

/// The sums of a set `e` on the grid `xs` (as many), cell `i` into pair `i % LANES`.
pub fn lane_sums(e: &[f64], xs: &[f64]) -> CellSums {
    let n = e.len().min(xs.len());
    let (e, xs) = (&e[..n], &xs[..n]);
    let mut s0 = [0.0; LANES];
    let mut s1 = [0.0; LANES];
    for e in e.chunks_exact(LANES) {
        for lane in 0..LANES {
            s0[lane] += e[lane];
        }
    }
    let (es, xc) = (e.chunks_exact(LANES), xs.chunks_exact(LANES));
    let (e_rest, x_rest) = (es.remainder(), xc.remainder());
    for (e, x) in es.zip(xc) {
        for lane in 0..LANES {
            s1[lane] += e[lane] * x[lane];
        }
    }
    for (lane, (&e, &x)) in e_rest.iter().zip(x_rest).enumerate() {
        s0[lane] += e;
        s1[lane] += e * x;
    }
    CellSums {
        m0: (s0[0] + s0[1]) + (s0[2] + s0[3]),
        m1: (s1[0] + s1[1]) + (s1[2] + s1[3]),
        first: e.first().copied().unwrap_or(0.0),
        last: e.last().copied().unwrap_or(0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aggregate::{Activated, AggregatedSet};
    use crate::defuzz::Integration;
    use crate::membership::MembershipFunction;
    use crate::membership::shapes::{Ramp, Trapezoid, Triangle};
    use proptest::prelude::*;

    /// A term on `[0, 1]` from four numbers there: a triangle, a trapezoid or a ramp, some
    /// of them zero over much of the range (short bands) and some touching its ends.
    fn term(kind: u8, mut p: [f64; 4]) -> MembershipFunction {
        p.sort_by(f64::total_cmp);
        let [a, b, c, d] = p;
        match kind % 3 {
            0 => Triangle { a, b, c }.into(),
            1 => Trapezoid { a, b, c, d }.into(),
            _ => Ramp { start: d, end: a }.into(),
        }
    }

    proptest! {
        /// The cells give the sums of the grid the set fills (`AggregatedSet::fill_grid`),
        /// summed in the same lanes, bit for bit: leaving a term out where it is zero changes
        /// no sum, and an inactive term (cut 0, negative or NaN) adds nothing.
        #[test]
        fn cells_are_the_filled_grid(
            shapes in proptest::collection::vec((0u8..3, proptest::array::uniform4(0.0f64..1.0)), 1..6),
            cuts in proptest::collection::vec(prop_oneof![Just(0.0), Just(-0.5), Just(f64::NAN), Just(1.0), 0.0f64..1.0], 6),
            n in 1usize..70,
            product in any::<bool>(),
            trapezoid in any::<bool>(),
        ) {
            let terms: Vec<MembershipFunction> = shapes.iter().map(|&(k, p)| term(k, p)).collect();
            let integration = if trapezoid && n >= 2 {
                Integration::Trapezoid { points: n }
            } else {
                Integration::Midpoint { cells: n }
            };
            let g = Grid::new(integration, 0.0, 1.0, n, &terms, 0.0);
            let (norm, implication) = if product {
                (CellNorm::Product, TNorm::Product)
            } else {
                (CellNorm::Minimum, TNorm::Minimum)
            };
            let cells = Cells::new(&g, terms.len(), norm, None).expect("finite degrees");
            let cuts = &cuts[..terms.len()];
            let set = AggregatedSet {
                terms: &terms,
                implication,
                activated: Activated::PerTerm(cuts),
                tolerance: 0.0,
            };
            let mut filled = vec![0.0; n];
            set.fill_grid(&g, &mut filled);
            let want = lane_sums(&filled, &g.xs);
            let got = cells.point(cuts, &mut vec![f64::NAN; n]);
            prop_assert_eq!(got.m0.to_bits(), want.m0.to_bits());
            prop_assert_eq!(got.m1.to_bits(), want.m1.to_bits());
            prop_assert!(got.first == want.first && got.last == want.last);
        }
    }

    /// The lanes: cell `i` into pair `i % 4`, added up as `(p0 + p1) + (p2 + p3)`.
    #[test]
    fn lane_sums_add_in_their_lanes() {
        let e = [1.0, 1e-17, 2.0, 3.0, 1e-17, 5.0];
        let xs = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let s = lane_sums(&e, &xs);
        assert_eq!(s.m0, ((1.0 + 1e-17) + (1e-17 + 5.0)) + (2.0 + 3.0));
        assert_eq!((s.first, s.last), (1.0, 5.0));
    }
}
