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
use super::max_of_shaped;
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

/// An output's terms on its grid, cell by cell.
#[derive(Clone, Debug)]
pub struct Cells {
    /// Minimum or product (`max(e, T(c, +0)) = e` holds for both).
    implication: TNorm,
    /// Per term, the cells from its first to its last that is not `+0`, and the term's
    /// degrees on them (empty when it is `+0` everywhere).
    bands: Vec<(usize, Vec<f64>)>,
}

impl Cells {
    /// The cells of grid `g` (of `terms` terms) under min or product `implication`, when they
    /// cost less than walking the envelope of terms made of `segments` elementary segments in
    /// all (`None`: the envelope cannot be walked) and every tabulated degree is finite.
    pub fn new(
        g: &Grid,
        terms: usize,
        implication: TNorm,
        segments: Option<usize>,
    ) -> Option<Cells> {
        match implication {
            TNorm::Minimum | TNorm::Product => {}
            TNorm::BoundedDifference
            | TNorm::DrasticProduct
            | TNorm::EinsteinProduct
            | TNorm::HamacherProduct
            | TNorm::NilpotentMinimum => return None,
        }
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
        Some(Cells { implication, bands })
    }

    /// One point's `(sum e_i, sum x_i e_i)` from its `cuts` (one per term; a term is activated
    /// when its cut is positive) on the grid `xs` the cells were made from, the set at each
    /// cell into `e` (at least one per cell).
    pub fn point(&self, cuts: &[f64], xs: &[f64], e: &mut [f64]) -> (f64, f64) {
        let Some(e) = e.get_mut(..xs.len()) else {
            return (0.0, 0.0);
        };
        e.fill(0.0);
        for (&c, (start, band)) in cuts.iter().zip(&self.bands) {
            if c > 0.0 {
                if let Some(e) = e.get_mut(*start..start + band.len()) {
                    // (No tolerance: min and product compare nothing.)
                    max_of_shaped::<false>(e, band, c, self.implication, 0.0);
                }
            }
        }
        lane_sums(e, xs)
    }
}

/// `(sum e_i, sum x_i e_i)` of a set `e` on the grid `xs` (as many), cell `i` into pair
/// `i % LANES`.
pub fn lane_sums(e: &[f64], xs: &[f64]) -> (f64, f64) {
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
    (
        (s0[0] + s0[1]) + (s0[2] + s0[3]),
        (s1[0] + s1[1]) + (s1[2] + s1[3]),
    )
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
            let implication = if product { TNorm::Product } else { TNorm::Minimum };
            let cells = Cells::new(&g, terms.len(), implication, None).expect("finite degrees");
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
            let mut e = vec![f64::NAN; n];
            let got = cells.point(cuts, &g.xs, &mut e);
            prop_assert_eq!(got.0.to_bits(), want.0.to_bits());
            prop_assert_eq!(got.1.to_bits(), want.1.to_bits());
            // The set itself, cell by cell (but for the sign of a zero).
            prop_assert!(e.iter().zip(&filled).all(|(a, b)| a == b), "{e:?} {filled:?}");
        }
    }

    /// The lanes: cell `i` into pair `i % 4`, added up as `(p0 + p1) + (p2 + p3)`.
    #[test]
    fn lane_sums_add_in_their_lanes() {
        let e = [1.0, 1e-17, 2.0, 3.0, 1e-17, 5.0];
        let xs = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let (m0, m1) = lane_sums(&e, &xs);
        assert_eq!(m0, ((1.0 + 1e-17) + (1e-17 + 5.0)) + (2.0 + 3.0));
        assert_eq!(m1, ((1.0 + 5e-17) + (2e-17 + 30.0)) + (6.0 + 12.0));
    }
}
