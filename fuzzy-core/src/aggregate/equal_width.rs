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
//! they are `erfc(sqrt(-ln c))` and `c`. The walk decides on the logs of the cuts (which
//! all-Gaussian rule bases hand it directly, without an `exp`): one `sqrt` per active term, and
//! one `exp` (the cut) and `erfc` per visible clipped term, is all an evaluation computes; that
//! `erfc` is `c erfcx(h)`, a tabulated polynomial (`crate::math::erfcx`).

use super::envelope::{Envelope, PieceSink, UNKNOWN, signed_erfc};
use crate::math::{erfc, exp, fmax, fmin, ln_call, sqrt};
use alloc::vec::Vec;

const FRAC_1_SQRT_2: f64 = core::f64::consts::FRAC_1_SQRT_2;

/// Tables for one output whose terms are Gaussians of one width.
#[derive(Clone, Debug)]
pub struct EqualWidth {
    sigma: f64,
    /// The term index at each centre position (the walk works in centre order).
    order: Vec<u32>,
    /// Per centre position.
    terms: Vec<TermTable>,
    /// Per pair of centre positions `p < q`, at `p * n + q`.
    pairs: Vec<PairTable>,
}

/// What the walk reads of one term.
#[derive(Clone, Copy, Debug)]
struct TermTable {
    mean: f64,
    /// `(v, g)` at the range ends (`v` the signed erfc, see `Piece::known`).
    at_lo: (f64, f64),
    at_hi: (f64, f64),
}

/// What the walk reads of two terms: where their flanks cross, half-way between the centres.
#[derive(Clone, Copy, Debug)]
struct PairTable {
    /// `ln g`.
    lg: f64,
    /// `erfc(|m_q - m_p| / (2 sigma sqrt 2))`.
    e: f64,
    /// `g = exp(-(m_q - m_p)^2 / (8 sigma^2))`, the value where the flanks cross.
    g: f64,
}

/// How a term takes over the envelope from the one before it on the walk's stack.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Crossing {
    /// It is the first term: nothing before it.
    Start,
    /// The two flanks cross, half-way between the centres.
    Mid,
    /// Its flank meets the left term's plateau.
    LeftPlateau,
    /// The left term's flank meets its plateau.
    RightPlateau,
}

impl EqualWidth {
    /// Tables for terms `(mean, sigma)`, or `None` unless all sigmas are equal.
    pub fn new(terms: &[(f64, f64)], lo: f64, hi: f64) -> Option<EqualWidth> {
        let sigma = terms.first()?.1;
        if terms.iter().any(|t| t.1 != sigma) {
            return None;
        }
        let n = terms.len();
        let mut order: Vec<u32> = (0..n as u32).collect();
        order.sort_by(|&a, &b| terms[a as usize].0.total_cmp(&terms[b as usize].0));
        let means: Vec<f64> = order.iter().map(|&t| terms[t as usize].0).collect();
        let mut pairs = Vec::with_capacity(n * n);
        for &mj in &means {
            for &mk in &means {
                let z = 0.5 * (mk - mj).abs() / sigma;
                pairs.push(PairTable {
                    lg: -0.5 * z * z,
                    e: crate::math::erfc(z * FRAC_1_SQRT_2),
                    g: exp(-0.5 * z * z),
                });
            }
        }
        let at = |x: f64, m: f64| {
            let t = (x - m) / sigma;
            (signed_erfc(t * FRAC_1_SQRT_2), exp(-0.5 * t * t))
        };
        Some(EqualWidth {
            sigma,
            order,
            terms: means
                .iter()
                .map(|&mean| TermTable {
                    mean,
                    at_lo: at(lo, mean),
                    at_hi: at(hi, mean),
                })
                .collect(),
            pairs,
        })
    }

    /// The stack walk: the visible terms in centre order, each with the point where it takes
    /// over and how, into `stack`; `level(k)` is the cut at centre position `k`, and the
    /// terms' cuts are written into `st`.
    #[inline]
    fn visible(
        &self,
        st: &mut [TermCut],
        stack: &mut Vec<(u32, f64, Crossing)>,
        level: impl Fn(usize) -> TermCut,
    ) {
        let n = st.len();
        let (terms, pairs) = (&self.terms[..n], &self.pairs[..n * n]);
        let w_unit = core::f64::consts::SQRT_2 * self.sigma;
        stack.clear();
        // Every term's cut first, in a loop without branches: their square roots overlap,
        // where inside the walk each would wait behind its branches (3% of an evaluation).
        for (k, t) in st.iter_mut().enumerate() {
            *t = level(k);
        }
        for k in 0..n {
            let lk = st[k].lc;
            if lk == f64::NEG_INFINITY {
                continue;
            }
            let mk = terms[k].mean;
            loop {
                let Some(&(t, start, _)) = stack.last() else {
                    stack.push((k as u32, f64::NEG_INFINITY, Crossing::Start));
                    break;
                };
                let t = t as usize;
                let (mt, lt) = (terms[t].mean, st[t].lc);
                if mt == mk {
                    if lk <= lt {
                        break;
                    }
                    stack.pop();
                    continue;
                }
                // Where k (centred right of t) overtakes t: the midpoint of the centres when
                // both are on their flanks there, else a flank meets a plateau.
                let (x, kind) = if pairs[t * n + k].lg <= fmin(lt, lk) {
                    (0.5 * (mt + mk), Crossing::Mid)
                } else if lt <= lk {
                    (mk - w_unit * st[t].h, Crossing::LeftPlateau)
                } else {
                    (mt + w_unit * st[k].h, Crossing::RightPlateau)
                };
                if x <= start {
                    stack.pop();
                    continue;
                }
                stack.push((k as u32, x, kind));
                break;
            }
        }
    }

    /// Runs the stack walk for `levels` into `env` (cuts and stack); `false` when `levels`
    /// are too short (nothing is visible then).
    #[inline]
    fn prepare(&self, env: &mut Envelope, levels: Levels<'_>) -> bool {
        let n = self.order.len();
        // Per centre position, written when the term is active: the log of the cut and the
        // plateau half-width in units of sigma sqrt 2, sqrt(-ln c) (0 for c >= 1).
        if env.cuts.len() != n {
            env.cuts.clear();
            env.cuts.resize(n, TermCut::default());
        }
        let (st, stack) = (&mut env.cuts[..n], &mut env.stack);
        let order = &self.order[..];
        // The engine passes one level per term; fewer would be its own mistake, never the
        // user's, and show nothing.
        match levels {
            Levels::Cuts(c) => {
                if c.len() < n {
                    return false;
                }
                self.visible(st, stack, |k| TermCut::from_cut(c[order[k] as usize]));
            }
            Levels::Logs(l) => {
                if l.len() < n {
                    return false;
                }
                self.visible(st, stack, |k| TermCut::from_log(l[order[k] as usize]));
            }
            Levels::Both { cuts, logs } => {
                if cuts.len() < n || logs.len() < n {
                    return false;
                }
                self.visible(st, stack, |k| {
                    let t = order[k] as usize;
                    TermCut::from_both(cuts[t], logs[t])
                });
            }
        }
        true
    }

    /// The visible terms of the envelope of `min(c_k, mu_k)` over `[lo, hi]`, left to right,
    /// each whole (see [`VisibleTerm`]): for sums that take a clipped term in one step. (Not
    /// inlined: in its caller's body it costs 2% more instructions, measured with callgrind.)
    #[inline(never)]
    pub fn visible_terms(
        &self,
        env: &mut Envelope,
        levels: Levels<'_>,
        (lo, hi): (f64, f64),
        mut f: impl FnMut(VisibleTerm),
    ) {
        if !self.prepare(env, levels) {
            return;
        }
        let n = self.order.len();
        let st = &mut env.cuts[..n];
        let terms = &self.terms[..n];
        let w_unit = core::f64::consts::SQRT_2 * self.sigma;
        let stack = &env.stack[..];
        for i in 0..stack.len() {
            let Some(Span { p, xs, xe, .. }) = span(stack, i, (lo, hi)) else {
                continue;
            };
            let tc = &st[p];
            // h = 0 for a term that is not clipped: an empty plateau at its centre.
            let (mean, w) = (terms[p].mean, w_unit * tc.h);
            let clamp = |x: f64| fmin(fmax(x, xs), xe);
            f(VisibleTerm {
                term: self.order[p],
                hi: xe,
                plateau: (clamp(mean - w), clamp(mean + w)),
                known_cut: tc.c,
                log_cut: tc.lc,
            });
        }
    }

    /// Walks the envelope of `min(c_k, mu_k)` over `[lo, hi]`, handing each piece to `sink`,
    /// left to right, and returns the sink. `levels` are the cuts or their logs; from logs a
    /// cut is exponentiated only when a piece needs its value. For sinks that take them
    /// (`PieceSink::KNOWN`), Gaussian pieces carry their endpoint erf and exp values.
    pub fn walk<S: PieceSink>(
        &self,
        env: &mut Envelope,
        levels: Levels<'_>,
        (lo, hi): (f64, f64),
        mut sink: S,
    ) -> S {
        if !self.prepare(env, levels) {
            return sink;
        }
        let n = self.order.len();
        let st = &mut env.cuts[..n];
        let (terms, pairs) = (&self.terms[..n], &self.pairs[..n * n]);
        let w_unit = core::f64::consts::SQRT_2 * self.sigma;
        let stack = &env.stack[..];
        let known = |a: (f64, f64), b: (f64, f64)| {
            if a.0.is_nan() || b.0.is_nan() {
                UNKNOWN
            } else {
                [a.0, a.1, b.0, b.1]
            }
        };
        for i in 0..stack.len() {
            let Some(Span {
                p,
                kind,
                start,
                end,
                xs,
                xe,
                ..
            }) = span(stack, i, (lo, hi))
            else {
                continue;
            };
            let tt = terms[p];
            // Endpoint values (v, g) of the term where known.
            let (mut ls, mut le) = ((f64::NAN, f64::NAN), (f64::NAN, f64::NAN));
            if S::KNOWN {
                ls = if start <= lo {
                    tt.at_lo
                } else {
                    let j = stack[i - 1].0 as usize;
                    match kind {
                        Crossing::Mid => (-pairs[j * n + p].e, pairs[j * n + p].g),
                        Crossing::LeftPlateau => (-st[j].edge_erfc(), st[j].cut()),
                        // Not known in closed form here: computed by the sink.
                        Crossing::Start | Crossing::RightPlateau => (f64::NAN, f64::NAN),
                    }
                };
                le = if end >= hi {
                    tt.at_hi
                } else {
                    let (k, _, kind_next) = stack[i + 1];
                    let k = k as usize;
                    match kind_next {
                        Crossing::Mid => (pairs[p * n + k].e, pairs[p * n + k].g),
                        Crossing::RightPlateau => (st[k].edge_erfc(), st[k].cut()),
                        Crossing::Start | Crossing::LeftPlateau => (f64::NAN, f64::NAN),
                    }
                };
            }
            let term = self.order[p];
            let (mean, sigma) = (tt.mean, self.sigma);
            let tc = &mut st[p];
            if tc.lc >= 0.0 {
                sink.gauss(term, mean, sigma, (xs, xe), known(ls, le));
                continue;
            }
            let w = w_unit * tc.h;
            let (pl, pr) = (mean - w, mean + w);
            let c = tc.cut();
            let ew = if S::KNOWN && (xs < pl || pr < xe) {
                tc.edge_erfc()
            } else {
                f64::NAN
            };
            if xs < pl {
                let b = if xe <= pl { le } else { (-ew, c) };
                sink.gauss(term, mean, sigma, (xs, fmin(xe, pl)), known(ls, b));
            }
            let (a, b) = (fmax(xs, pl), fmin(xe, pr));
            if b > a {
                sink.constant(term, c, (a, b));
            }
            if pr < xe {
                let a = if xs >= pr { ls } else { (ew, c) };
                sink.gauss(term, mean, sigma, (fmax(xs, pr), xe), known(a, le));
            }
        }
        sink
    }
}

/// One entry of the walk's stack that shows on `[lo, hi]`.
struct Span {
    /// Its term's centre position.
    p: usize,
    /// How it takes over from the entry before.
    kind: Crossing,
    /// Where it takes over, and where the next entry does (`-inf`, `inf` at the ends).
    start: f64,
    end: f64,
    /// `[start, end]` within `[lo, hi]`, `xs < xe`.
    xs: f64,
    xe: f64,
}

/// Entry `i` of `stack` where it shows on `[lo, hi]`, or `None`.
#[inline(always)]
fn span(stack: &[(u32, f64, Crossing)], i: usize, (lo, hi): (f64, f64)) -> Option<Span> {
    let (p, start, kind) = *stack.get(i)?;
    let end = stack.get(i + 1).map_or(f64::INFINITY, |s| s.1);
    let (xs, xe) = (fmax(start, lo), fmin(end, hi));
    (xe > xs).then_some(Span {
        p: p as usize,
        kind,
        start,
        end,
        xs,
        xe,
    })
}

/// A visible term of the envelope on `[lo, hi)`, from the previous term's right end (or the
/// range's left end) to `hi`, where the envelope is `min(cut, mu_term)`: the cut on `plateau`
/// (within `[lo, hi]`; empty when the term is not clipped) and the term itself on either side.
#[derive(Clone, Copy, Debug)]
pub struct VisibleTerm {
    /// The output term.
    pub term: u32,
    /// Right end.
    pub hi: f64,
    /// Where the term is clipped, `lo <= plateau.0 <= plateau.1 <= hi`.
    pub plateau: (f64, f64),
    /// The cut, NaN until computed from its log (`VisibleTerm::cut`).
    known_cut: f64,
    log_cut: f64,
}

impl VisibleTerm {
    /// The cut: as given, or from its log (one `exp`, which a sum that takes no point of the
    /// plateau never pays).
    #[inline]
    pub fn cut(&self) -> f64 {
        if self.known_cut.is_nan() {
            exp(self.log_cut)
        } else {
            self.known_cut
        }
    }
}

/// The activation levels of an output's terms, as given or as their logs.
#[derive(Clone, Copy, Debug)]
pub enum Levels<'a> {
    /// The cuts (a term is active when its cut is positive).
    Cuts(&'a [f64]),
    /// The logs of the cuts (`-inf`, or below the log of the least positive double, when
    /// inactive).
    Logs(&'a [f64]),
    /// Both, as the all-Gaussian rule bases compute them when the cuts are needed too.
    Both {
        /// The cuts.
        cuts: &'a [f64],
        /// Their logs.
        logs: &'a [f64],
    },
}

/// Logs below this give a cut that `exp` rounds to zero.
pub const LOG_TINY: f64 = -745.0;

/// One term's cut during a walk.
#[derive(Clone, Copy, Debug, Default)]
pub struct TermCut {
    /// `ln c`, `-inf` when inactive, 0 when `c >= 1`.
    lc: f64,
    /// `c`, NaN until needed.
    c: f64,
    /// `sqrt(-ln c)`, the plateau half-width in units of sigma sqrt 2.
    h: f64,
    /// `erfc(h)`, NaN until needed.
    e: f64,
}

impl TermCut {
    /// From a cut (active when positive).
    #[inline]
    fn from_cut(c: f64) -> TermCut {
        let lc = if !(c > 0.0) {
            f64::NEG_INFINITY
        } else if c < 1.0 {
            ln_call(c)
        } else {
            0.0
        };
        TermCut::new(lc, c)
    }

    /// From the log of a cut (active from `LOG_TINY` on).
    #[inline]
    fn from_log(lc: f64) -> TermCut {
        let lc = if lc >= LOG_TINY {
            lc
        } else {
            f64::NEG_INFINITY
        };
        TermCut::new(lc, f64::NAN)
    }

    /// From a cut and its log (active when the cut is positive).
    #[inline]
    fn from_both(c: f64, lc: f64) -> TermCut {
        if !(c > 0.0) {
            TermCut::new(f64::NEG_INFINITY, c)
        } else {
            TermCut::new(if c < 1.0 { lc } else { 0.0 }, c)
        }
    }

    #[inline]
    fn new(lc: f64, c: f64) -> TermCut {
        TermCut {
            lc,
            c,
            // sqrt(inf) for inactive terms, which no piece reads.
            h: sqrt(fmax(-lc, 0.0)),
            e: f64::NAN,
        }
    }

    #[inline]
    fn cut(&mut self) -> f64 {
        if self.c.is_nan() {
            self.c = exp(self.lc);
        }
        self.c
    }

    /// `erfc` at the right plateau edge (the signed complement there; the left edge has its
    /// negative).
    #[inline]
    fn edge_erfc(&mut self) -> f64 {
        if self.e.is_nan() {
            // erfc(h) = c erfcx(h), the cut c = exp(-h^2) known (or needed) anyway.
            self.e = match crate::math::erfcx::erfcx_below_8(self.h) {
                Some(x) => self.cut() * x,
                None => erfc(self.h),
            };
        }
        self.e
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
            ew.walk(&mut env, Levels::Cuts(&cuts), (-6.0, 6.0), &mut pieces);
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
