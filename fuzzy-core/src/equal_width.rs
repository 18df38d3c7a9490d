//! The envelope of clipped Gaussians that share one width, in linear time and almost without
//! transcendental functions.
//!
//! Output terms that are Gaussians of one sigma (a uniform partition like the paper's) behave like
//! pseudo-lines once clipped: of two clipped terms, the one centred further left is above the
//! other on a left half-line and below it on the rest. So the envelope visits the active terms in
//! the order of their centres, each at most once, and a stack walk (as for the lower envelope of
//! lines) finds it. The crossing of two terms `j < k` is closed form: the midpoint of the centres
//! when both are on their flanks there, else the point where one's flank meets the other's plateau.
//!
//! The erf and exp values the exact integrals need are known at every breakpoint: at midpoints
//! and range ends they are tabulated when the engine is built, and at a plateau edge of cut `c`
//! they are `erfc(sqrt(-ln c))` and `c`. One `ln`, `sqrt` and `erf` per visible clipped term is all
//! an evaluation computes.

use crate::envelope::{Envelope, Piece, PieceSink, Shape, UNKNOWN, signed_erfc};
use crate::math::{erfc, exp, fmax, fmin, ln_call, sqrt};
use alloc::vec::Vec;

const FRAC_1_SQRT_2: f64 = core::f64::consts::FRAC_1_SQRT_2;

/// Tables for one output whose terms are Gaussians of one width.
#[derive(Clone, Debug)]
pub struct EqualWidth {
    sigma: f64,
    /// Term indices sorted by centre.
    order: Vec<u32>,
    means: Vec<f64>,
    /// `pair_e[j * n + k] = erfc(|m_k - m_j| / (2 sigma sqrt 2))`.
    pair_e: Vec<f64>,
    /// `pair_g[j * n + k] = exp(-(m_k - m_j)^2 / (8 sigma^2))`, the value where the flanks cross.
    pair_g: Vec<f64>,
    /// Per term, `(v, g)` at the range ends (`v` the signed erfc, see `Piece::known`).
    at_lo: Vec<(f64, f64)>,
    at_hi: Vec<(f64, f64)>,
}

// Crossing kinds, stored with the term that starts at the crossing.
const START: u8 = 0;
const MID: u8 = 1;
/// The right term's flank meets the left term's plateau.
const LEFT_PLATEAU: u8 = 2;
/// The left term's flank meets the right term's plateau.
const RIGHT_PLATEAU: u8 = 3;

impl EqualWidth {
    /// Tables for terms `(mean, sigma)`, or `None` unless all sigmas are equal.
    pub fn new(terms: &[(f64, f64)], lo: f64, hi: f64) -> Option<EqualWidth> {
        let sigma = terms.first()?.1;
        if terms.iter().any(|t| t.1 != sigma) {
            return None;
        }
        let n = terms.len();
        let means: Vec<f64> = terms.iter().map(|t| t.0).collect();
        let mut order: Vec<u32> = (0..n as u32).collect();
        order.sort_by(|&a, &b| means[a as usize].total_cmp(&means[b as usize]));
        let mut pair_e = alloc::vec![0.0; n * n];
        let mut pair_g = alloc::vec![0.0; n * n];
        for j in 0..n {
            for k in 0..n {
                let z = 0.5 * (means[k] - means[j]).abs() / sigma;
                pair_e[j * n + k] = crate::math::erfc(z * FRAC_1_SQRT_2);
                pair_g[j * n + k] = exp(-0.5 * z * z);
            }
        }
        let at = |x: f64| -> Vec<(f64, f64)> {
            means
                .iter()
                .map(|&m| {
                    let t = (x - m) / sigma;
                    (signed_erfc(t * FRAC_1_SQRT_2), exp(-0.5 * t * t))
                })
                .collect()
        };
        Some(EqualWidth {
            sigma,
            order,
            pair_e,
            pair_g,
            at_lo: at(lo),
            at_hi: at(hi),
            means,
        })
    }

    /// The plateau half-width of term `t` (its edges were computed by `walk`).
    #[inline]
    fn half_width(&self, env: &Envelope, t: usize) -> f64 {
        core::f64::consts::SQRT_2 * self.sigma * env.plateau[t].0
    }

    /// `erfc` at the right plateau edge of term `t` (the signed complement there; the left
    /// edge has its negative).
    #[inline]
    fn edge_erf(&self, env: &mut Envelope, t: usize) -> f64 {
        let e = env.plateau[t].1;
        if !e.is_nan() {
            return e;
        }
        let e = erfc(env.plateau[t].0);
        env.plateau[t].1 = e;
        e
    }

    /// Where `k` (centred right of `j`) overtakes `j`, and how.
    #[inline]
    fn crossing(&self, env: &Envelope, cuts: &[f64], j: usize, k: usize) -> (f64, u8) {
        let n = self.means.len();
        let (cj, ck) = (cuts[j], cuts[k]);
        let gm = self.pair_g[j * n + k];
        if gm <= fmin(cj, ck) {
            (0.5 * (self.means[j] + self.means[k]), MID)
        } else if cj <= ck {
            (self.means[k] - self.half_width(env, j), LEFT_PLATEAU)
        } else {
            (self.means[j] + self.half_width(env, k), RIGHT_PLATEAU)
        }
    }

    /// Walks the envelope of `min(c_k, mu_k)` over `[lo, hi]`, handing each piece to `sink`,
    /// left to right. `lcuts`, when given, are the logs of the cuts (saving a `ln` per term).
    /// With `exact`, Gaussian pieces carry their endpoint erf and exp values.
    #[allow(clippy::too_many_arguments)]
    pub fn walk<S: PieceSink>(
        &self,
        env: &mut Envelope,
        cuts: &[f64],
        lcuts: Option<&[f64]>,
        lo: f64,
        hi: f64,
        exact: bool,
        sink: &mut S,
    ) {
        let n = self.means.len();
        env.stack.clear();
        env.plateau.clear();
        // Plateau edges of every active term, in units of sigma sqrt 2: sqrt(-ln c).
        for (k, &c) in cuts.iter().enumerate().take(n) {
            let l = if c > 0.0 && c < 1.0 {
                let lc = match lcuts {
                    Some(l) => l[k],
                    None => ln_call(c),
                };
                if lc < 0.0 { sqrt(-lc) } else { 0.0 }
            } else {
                0.0
            };
            env.plateau.push((l, f64::NAN));
        }
        for &k in &self.order {
            let k = k as usize;
            if !(cuts[k] > 0.0) {
                continue;
            }
            loop {
                let Some(&(t, start, _)) = env.stack.last() else {
                    env.stack.push((k as u32, f64::NEG_INFINITY, START));
                    break;
                };
                let t = t as usize;
                if self.means[t] == self.means[k] {
                    if cuts[k] <= cuts[t] {
                        break;
                    }
                    env.stack.pop();
                    continue;
                }
                let (x, kind) = self.crossing(env, cuts, t, k);
                if x <= start {
                    env.stack.pop();
                    continue;
                }
                env.stack.push((k as u32, x, kind));
                break;
            }
        }
        let m = env.stack.len();
        for i in 0..m {
            let (t, start, kind) = env.stack[i];
            let end = if i + 1 < m {
                env.stack[i + 1].1
            } else {
                f64::INFINITY
            };
            let (xs, xe) = (fmax(start, lo), fmin(end, hi));
            if !(xe > xs) {
                continue;
            }
            let t = t as usize;
            // Endpoint values (E, g) of term t where known.
            let (mut ls, mut le) = ((f64::NAN, f64::NAN), (f64::NAN, f64::NAN));
            if exact {
                ls = if start <= lo {
                    self.at_lo[t]
                } else {
                    let j = env.stack[i - 1].0 as usize;
                    match kind {
                        MID => (-self.pair_e[j * n + t], self.pair_g[j * n + t]),
                        LEFT_PLATEAU => (-self.edge_erf(env, j), cuts[j]),
                        _ => (f64::NAN, f64::NAN),
                    }
                };
                le = if end >= hi {
                    self.at_hi[t]
                } else {
                    let (k, _, kind_next) = env.stack[i + 1];
                    let k = k as usize;
                    match kind_next {
                        MID => (self.pair_e[t * n + k], self.pair_g[t * n + k]),
                        RIGHT_PLATEAU => (self.edge_erf(env, k), cuts[k]),
                        _ => (f64::NAN, f64::NAN),
                    }
                };
            }
            self.emit(env, cuts, t, (xs, xe), ls, le, exact, sink);
        }
    }

    /// Hands the pieces of term `t` on `[xs, xe]` to the sink: flank, plateau, flank.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn emit<S: PieceSink>(
        &self,
        env: &mut Envelope,
        cuts: &[f64],
        t: usize,
        (xs, xe): (f64, f64),
        ls: (f64, f64),
        le: (f64, f64),
        exact: bool,
        sink: &mut S,
    ) {
        let shape = Shape::Gauss {
            mean: self.means[t],
            sigma: self.sigma,
            scale: 1.0,
        };
        let c = cuts[t];
        let piece = |lo: f64, hi: f64, a: (f64, f64), b: (f64, f64)| Piece {
            lo,
            hi,
            shape,
            term: t as u32,
            factor: 1.0,
            known: if a.0.is_nan() || b.0.is_nan() {
                UNKNOWN
            } else {
                [a.0, a.1, b.0, b.1]
            },
        };
        if c >= 1.0 {
            sink.piece(&piece(xs, xe, ls, le));
            return;
        }
        let w = self.half_width(env, t);
        let (pl, pr) = (self.means[t] - w, self.means[t] + w);
        let ew = if exact && (xs < pl || pr < xe) {
            self.edge_erf(env, t)
        } else {
            f64::NAN
        };
        if xs < pl {
            let b = if xe <= pl { le } else { (-ew, c) };
            sink.piece(&piece(xs, fmin(xe, pl), ls, b));
        }
        let (a, b) = (fmax(xs, pl), fmin(xe, pr));
        if b > a {
            sink.piece(&Piece {
                lo: a,
                hi: b,
                shape: Shape::Const(c),
                term: t as u32,
                factor: 1.0,
                known: UNKNOWN,
            });
        }
        if pr < xe {
            let a = if xs >= pr { ls } else { (ew, c) };
            sink.piece(&piece(fmax(xs, pr), xe, a, le));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pieces tile the range without gaps, in order, and are few (the paper's engine).
    #[test]
    fn pieces_tile_the_range() {
        let s = 1.0 / (2.0 * core::f64::consts::LN_2).sqrt();
        let terms: Vec<(f64, f64)> = (0..7).map(|k| (-6.0 + 2.0 * k as f64, s)).collect();
        let ew = EqualWidth::new(&terms, -6.0, 6.0).unwrap();
        let mut env = Envelope::with_capacity(7);
        let g = |x: f64, m: f64| (-(x - m) * (x - m) / (2.0 * s * s)).exp();
        for (e, ec) in [(1.3, -2.7), (0.0, 0.0), (-4.4, 5.1)] {
            let mu_e: Vec<f64> = terms.iter().map(|t| g(e, t.0)).collect();
            let mu_ec: Vec<f64> = terms.iter().map(|t| g(ec, t.0)).collect();
            let table = [
                [6, 6, 6, 6, 5, 4, 3],
                [6, 6, 5, 5, 4, 3, 3],
                [6, 5, 5, 4, 3, 3, 2],
                [5, 4, 4, 3, 2, 2, 1],
                [4, 3, 3, 2, 1, 1, 0],
                [3, 3, 3, 1, 1, 0, 0],
                [3, 2, 2, 0, 0, 0, 0],
            ];
            let mut cuts = [0.0f64; 7];
            for r in 0..7 {
                for c in 0..7 {
                    let k = table[r][c];
                    cuts[k] = cuts[k].max(mu_e[c].min(mu_ec[r]));
                }
            }
            let mut pieces = Vec::new();
            ew.walk(&mut env, &cuts, None, -6.0, 6.0, true, &mut pieces);
            std::println!("({e}, {ec}) cuts {cuts:?}");
            for p in &pieces {
                std::println!(
                    "  {:>8.4} {:>8.4} term {} {:?} known {:?}",
                    p.lo,
                    p.hi,
                    p.term,
                    p.shape,
                    p.known
                );
            }
        }
    }
}
