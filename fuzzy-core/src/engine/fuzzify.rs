//! The first step of an evaluation: each input's value (checked, clamped where the input says
//! so) and the membership degree of each of its terms that a rule reads (`Input::read`; the
//! others are never read), with two fast paths for Gaussian terms:
//! a partition of equally spaced Gaussians of one width follows from two exponentials, and all
//! Gaussian inputs give the logs of their degrees without any (see `Plan::log_cuts`).

use super::{Engine, Scratch};
use crate::error::{Error, Result};
use crate::math::{exp, fmax, fmin};
use crate::membership::MembershipFunction;
use crate::spec::{InputSpec, OutOfRange};
use alloc::sync::Arc;
use alloc::vec::Vec;

/// An input variable, compiled.
#[derive(Clone, Debug)]
pub(super) struct Input {
    pub name: Arc<str>,
    pub lo: f64,
    pub hi: f64,
    pub clamp: bool,
    /// Where its terms' degrees start in `Scratch::mu`.
    pub offset: usize,
    pub terms: Vec<MembershipFunction>,
    partition: Option<GaussianPartition>,
    /// The terms' means and `1/sigma`s when all are Gaussian (their logs are then exact and
    /// free), in blocks of [`GAUSS_BLOCK`] padded with zeros, so that the logs are computed a
    /// whole block at a time (the padding's logs land in the next input's slots before they
    /// are written, or in the spare slots of `Scratch::lmu`).
    pub gaussian: Option<Vec<GaussBlock>>,
    /// Per term, whether a rule reads its degree (`Input::mark_read`; until then every
    /// term): the degrees no rule reads are never computed (nothing else reads them).
    pub read: Vec<bool>,
}

impl Input {
    /// The input `v`, its degrees written from `offset` on.
    pub fn new(v: &InputSpec, offset: usize) -> Input {
        let terms: Vec<MembershipFunction> = v.terms.iter().map(|t| t.function.clone()).collect();
        let gaussian = terms
            .iter()
            .map(MembershipFunction::as_gaussian)
            .collect::<Option<Vec<(f64, f64)>>>()
            .map(|g| {
                g.chunks(GAUSS_BLOCK)
                    .map(|c| {
                        let mut b = GaussBlock::default();
                        for (k, &(m, sigma)) in c.iter().enumerate() {
                            (b.means[k], b.inv_sigmas[k]) = (m, 1.0 / sigma);
                        }
                        b
                    })
                    .collect()
            });
        Input {
            name: Arc::from(v.name.as_str()),
            lo: v.range[0],
            hi: v.range[1],
            clamp: v.out_of_range == OutOfRange::Clamp,
            offset,
            partition: GaussianPartition::detect(&terms),
            read: alloc::vec![true; terms.len()],
            terms,
            gaussian,
        }
    }
}

/// Gaussian input terms are fuzzified this many at a time.
pub(super) const GAUSS_BLOCK: usize = 8;

/// Up to [`GAUSS_BLOCK`] Gaussian terms (padded with zeros).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct GaussBlock {
    means: [f64; GAUSS_BLOCK],
    inv_sigmas: [f64; GAUSS_BLOCK],
}

impl GaussBlock {
    /// `ln mu = -((x - mean) / sigma)^2 / 2` of each term: a fixed-size loop, which compiles
    /// to a few vector instructions.
    #[inline]
    fn logs(&self, x: f64) -> [f64; GAUSS_BLOCK] {
        core::array::from_fn(|k| {
            let t = (x - self.means[k]) * self.inv_sigmas[k];
            -0.5 * t * t
        })
    }
}

/// Gaussians of one width at equally spaced centres `m0 + k delta`: their degrees follow from
/// two exponentials, `g_{k+1} = g_k R q^k` with `R = exp(t0 d - d^2/2)` and `q = exp(-d^2)`.
#[derive(Clone, Copy, Debug)]
struct GaussianPartition {
    m0: f64,
    inv_sigma: f64,
    /// `delta / sigma`.
    d: f64,
    q: f64,
    last: f64,
}

impl GaussianPartition {
    fn detect(terms: &[MembershipFunction]) -> Option<GaussianPartition> {
        let mut ms = Vec::new();
        let mut sigma = None;
        for t in terms {
            match t.as_gaussian() {
                Some((mean, s)) if sigma.is_none_or(|x| x == s) => {
                    sigma = Some(s);
                    ms.push(mean);
                }
                _ => return None,
            }
        }
        let sigma = sigma?;
        if ms.len() < 2 {
            return None;
        }
        let delta = ms[1] - ms[0];
        if !(delta > 0.0) {
            return None;
        }
        let scale = ms.iter().fold(0.0f64, |a, m| a.max(m.abs())).max(delta);
        if ms
            .iter()
            .enumerate()
            .any(|(k, m)| (m - (ms[0] + k as f64 * delta)).abs() > 1e-13 * scale)
        {
            return None;
        }
        let d = delta / sigma;
        Some(GaussianPartition {
            m0: ms[0],
            inv_sigma: 1.0 / sigma,
            d,
            q: exp(-d * d),
            last: (ms.len() - 1) as f64 * d,
        })
    }

    /// Writes the degrees of `x`; `false` (nothing written) when `x` is too far out for the
    /// recurrence to stay accurate.
    #[inline]
    fn degrees(&self, x: f64, out: &mut [f64]) -> bool {
        let t0 = (x - self.m0) * self.inv_sigma;
        if !(t0.abs() <= 30.0 && (t0 - self.last).abs() <= 30.0) {
            return false;
        }
        let mut g = exp(-0.5 * t0 * t0);
        let mut r = exp(t0 * self.d - 0.5 * self.d * self.d);
        for o in out.iter_mut() {
            *o = g;
            g *= r;
            r *= self.q;
        }
        true
    }
}

impl Input {
    /// Marks which terms the rules read: `reads(k)` for the term at flat index `k` of the
    /// memberships.
    pub fn mark_read(&mut self, reads: impl Fn(usize) -> bool) {
        for (t, r) in self.read.iter_mut().enumerate() {
            *r = reads(self.offset + t);
        }
    }
}

impl Engine {
    /// Checks and stores the inputs (`Scratch::xs`) and writes their terms' degrees that a
    /// rule reads (`Scratch::mu`), or their logs (`Scratch::lmu`) when the plan keeps the cuts
    /// as logs.
    #[inline]
    pub(super) fn fuzzify(&self, inputs: &[f64], s: &mut Scratch) -> Result<()> {
        self.fuzzify_into(inputs, s, self.plan.log_cuts)
    }

    /// [`Engine::fuzzify`], always into `Scratch::mu` (the degrees themselves, never their
    /// logs).
    pub(super) fn fuzzify_degrees(&self, inputs: &[f64], s: &mut Scratch) -> Result<()> {
        self.fuzzify_into(inputs, s, false)
    }

    /// Checks and stores the inputs, then writes their degrees, or their logs when `logs` (the
    /// plan's Gaussian blocks).
    #[inline]
    fn fuzzify_into(&self, inputs: &[f64], s: &mut Scratch, logs: bool) -> Result<()> {
        for (i, (v, &x0)) in self.inputs.iter().zip(inputs).enumerate() {
            if !x0.is_finite() {
                return Err(Error::NonFiniteInput {
                    variable: v.name.clone(),
                    value: x0,
                });
            }
            let x = if v.clamp {
                fmin(fmax(x0, v.lo), v.hi)
            } else {
                x0
            };
            s.xs[i] = x;
            if logs {
                // All Gaussian: the logs of the degrees are exact and cost no exp; the rules
                // work on them, and only the cuts are exponentiated.
                if let Some(blocks) = &v.gaussian {
                    for (b, block) in blocks.iter().enumerate() {
                        let at = v.offset + b * GAUSS_BLOCK;
                        let Some(out) = s.lmu.get_mut(at..at + GAUSS_BLOCK) else {
                            break;
                        };
                        out.copy_from_slice(&block.logs(x));
                    }
                }
                continue;
            }
            self.degrees(i, x, s);
        }
        Ok(())
    }

    /// Input `i`'s terms' degrees at every point of a block, `xs` its (checked, clamped)
    /// values: term `t`'s into `mu[t * block..][..xs.len()]` if a rule reads it, each what
    /// [`Engine::fuzzify`] writes for that point, bit for bit (a Gaussian partition, every
    /// term, point by point through its recurrence; any other input a term at a time;
    /// `s.mu` is overwritten).
    pub(super) fn degree_columns(
        &self,
        i: usize,
        xs: &[f64],
        mu: &mut [f64],
        block: usize,
        s: &mut Scratch,
    ) {
        let v = &self.inputs[i];
        if v.partition.is_some() {
            for (p, &x) in xs.iter().enumerate() {
                self.degrees(i, x, s);
                for (t, &m) in s.mu[v.offset..v.offset + v.terms.len()].iter().enumerate() {
                    mu[t * block + p] = m;
                }
            }
            return;
        }
        for (t, (mf, &read)) in v.terms.iter().zip(&v.read).enumerate() {
            if read {
                mf.degrees_into(xs, &mut mu[t * block..(t + 1) * block], self.tolerance);
            }
        }
    }

    /// The logs of input `i`'s (Gaussian) terms' degrees at every point of a block, as
    /// [`Engine::fuzzify`] writes them into `Scratch::lmu` for each point (`GaussBlock::logs`,
    /// term by term): term `t`'s into `lmu[t * block..][..xs.len()]`.
    pub(super) fn log_columns(&self, i: usize, xs: &[f64], lmu: &mut [f64], block: usize) {
        let v = &self.inputs[i];
        let Some(blocks) = &v.gaussian else {
            return;
        };
        for t in 0..v.terms.len() {
            let b = &blocks[t / GAUSS_BLOCK];
            let (mean, inv_sigma) = (b.means[t % GAUSS_BLOCK], b.inv_sigmas[t % GAUSS_BLOCK]);
            for (l, &x) in lmu[t * block..(t + 1) * block].iter_mut().zip(xs) {
                let t = (x - mean) * inv_sigma;
                *l = -0.5 * t * t;
            }
        }
    }

    /// Writes input `i`'s terms' degrees at `x` into `Scratch::mu`.
    #[inline]
    fn degrees(&self, i: usize, x: f64, s: &mut Scratch) {
        let v = &self.inputs[i];
        let mu = &mut s.mu[v.offset..v.offset + v.terms.len()];
        if !v.partition.is_some_and(|p| p.degrees(x, mu)) {
            let eps = self.tolerance;
            let degree = |mf: &MembershipFunction| {
                if eps > 0.0 {
                    mf.fuzzylite_degree(x, eps)
                } else {
                    mf.degree(x)
                }
            };
            for ((m, mf), &read) in mu.iter_mut().zip(&v.terms).zip(&v.read) {
                if read {
                    *m = degree(mf);
                }
            }
        }
    }
}
