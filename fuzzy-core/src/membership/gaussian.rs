//! Gaussians: the seed paper's terms, and MATLAB's two-sided Gaussian.

use super::fuzzylite::Within;
use super::shape::Inverse;
use super::shape::{Shape, finite, fuzzylite_items, params, positive};
use crate::aggregate::segment::{Elementary, Segment, Segments};
use crate::error::ParameterError;
use crate::math::{exp, sqrt};
#[cfg(test)]
use alloc::vec;
#[cfg(test)]
use alloc::vec::Vec;
use serde::{Deserialize, Serialize};

/// `exp(-(x - mean)^2 / (2 sigma^2))` (MATLAB `gaussmf [sigma mean]`, fuzzylite `Gaussian`).
/// `sigma > 0`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gaussian {
    /// Centre.
    pub mean: f64,
    /// Standard deviation, `> 0`.
    pub sigma: f64,
}

impl Shape for Gaussian {
    params!(Gaussian: mean, sigma);
    const CONSEQUENT: bool = false;
    fuzzylite_items!(plain);

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        let t = (x - self.mean) / self.sigma;
        exp(-0.5 * t * t)
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        finite("mean", self.mean)?;
        positive("sigma", self.sigma)
    }

    fn kinks(&self, _: &mut dyn FnMut(f64)) {}

    fn segments(&self, out: &mut Segments) -> bool {
        out.push(Segment {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
            shape: Elementary::Gauss {
                mean: self.mean,
                sigma: self.sigma,
                scale: 1.0,
            },
        });
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Gaussian {
                mean: 0.0,
                sigma: 1.0,
            },
            Gaussian {
                mean: -2.5,
                sigma: 0.3,
            },
        ]
    }
}

/// Two-sided Gaussian (MATLAB `gauss2mf [sigma1 mean1 sigma2 mean2]`, fuzzylite
/// `GaussianProduct`): the left flank of the first Gaussian below `mean1`, the right flank of
/// the second above `mean2`, 1 between (their product where they overlap, `mean2 < mean1`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gaussian2 {
    /// Centre of the left flank.
    pub mean1: f64,
    /// Width of the left flank, `> 0`.
    pub sigma1: f64,
    /// Centre of the right flank.
    pub mean2: f64,
    /// Width of the right flank, `> 0`.
    pub sigma2: f64,
}

impl Shape for Gaussian2 {
    params!(Gaussian2: mean1, sigma1, mean2, sigma2);
    const CONSEQUENT: bool = false;

    fn fuzzylite_degree(&self, x: f64, eps: f64) -> f64 {
        let w = Within(eps);
        let gauss = |m: f64, s: f64| libm::exp((-(x - m) * (x - m)) / (2.0 * s * s));
        let a = if w.lt(x, self.mean1) {
            gauss(self.mean1, self.sigma1)
        } else {
            1.0
        };
        let b = if w.gt(x, self.mean2) {
            gauss(self.mean2, self.sigma2)
        } else {
            1.0
        };
        a * b
    }

    fn inverse(&self, _: f64) -> Option<Inverse> {
        None
    }

    fn is_takagi_sugeno(&self) -> bool {
        false
    }

    #[inline]
    fn degree(&self, x: f64) -> f64 {
        let mut y = 1.0;
        // `!(x >= m)` is `x < m` but takes NaN in, so that NaN gives NaN.
        if !(x >= self.mean1) {
            let t = (x - self.mean1) / self.sigma1;
            y *= exp(-0.5 * t * t);
        }
        if x > self.mean2 {
            let t = (x - self.mean2) / self.sigma2;
            y *= exp(-0.5 * t * t);
        }
        y
    }

    fn degree_bound(&self) -> f64 {
        1.0
    }

    fn validate(&self) -> Result<(), ParameterError> {
        finite("mean1", self.mean1)?;
        finite("mean2", self.mean2)?;
        positive("sigma1", self.sigma1)?;
        positive("sigma2", self.sigma2)
    }

    fn kinks(&self, kink: &mut dyn FnMut(f64)) {
        kink(self.mean1.min(self.mean2));
        kink(self.mean1.max(self.mean2));
    }

    fn segments(&self, out: &mut Segments) -> bool {
        let Gaussian2 {
            mean1,
            sigma1,
            mean2,
            sigma2,
        } = *self;
        let gauss = |mean, sigma, scale| Elementary::Gauss { mean, sigma, scale };
        let (ninf, inf) = (f64::NEG_INFINITY, f64::INFINITY);
        if mean1 <= mean2 {
            out.push(Segment {
                lo: ninf,
                hi: mean1,
                shape: gauss(mean1, sigma1, 1.0),
            });
            out.push(Segment {
                lo: mean1,
                hi: mean2,
                shape: Elementary::Const(1.0),
            });
            out.push(Segment {
                lo: mean2,
                hi: inf,
                shape: gauss(mean2, sigma2, 1.0),
            });
        } else {
            // Between mean2 and mean1 both flanks multiply: a Gaussian again.
            let (v1, v2) = (sigma1 * sigma1, sigma2 * sigma2);
            let v = v1 * v2 / (v1 + v2);
            let mean = v * (mean1 / v1 + mean2 / v2);
            let d = mean1 - mean2;
            let scale = exp(-0.5 * d * d / (v1 + v2));
            out.push(Segment {
                lo: ninf,
                hi: mean2,
                shape: gauss(mean1, sigma1, 1.0),
            });
            out.push(Segment {
                lo: mean2,
                hi: mean1,
                shape: gauss(mean, sqrt(v), scale),
            });
            out.push(Segment {
                lo: mean1,
                hi: inf,
                shape: gauss(mean2, sigma2, 1.0),
            });
        }
        true
    }

    #[cfg(test)]
    fn examples() -> Vec<Self> {
        vec![
            Gaussian2 {
                mean1: -1.0,
                sigma1: 0.5,
                mean2: 1.0,
                sigma2: 0.8,
            },
            // Overlapping flanks: a Gaussian product between the centres.
            Gaussian2 {
                mean1: 1.0,
                sigma1: 0.7,
                mean2: -0.5,
                sigma2: 0.4,
            },
        ]
    }
}
