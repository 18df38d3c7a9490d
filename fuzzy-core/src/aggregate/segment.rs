//! The elementary functions a membership function is made of, piece by piece (constants,
//! Gaussians, straight lines), and their closed-form moments: what the exact centroid and the
//! constant-time grid sums work on.

use crate::math::{erf_diff, exp};

/// An elementary function on one segment of the real line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Elementary {
    /// `value`.
    Const(f64),
    /// `scale * exp(-(x - mean)^2 / (2 sigma^2))`.
    Gauss {
        /// Centre.
        mean: f64,
        /// Width.
        sigma: f64,
        /// Height factor (`> 0`).
        scale: f64,
    },
    /// `y0 + slope * (x - x0)`, anchored at a point of its segment (a foot, where the value is
    /// small) so that values near the anchor carry no cancellation.
    Linear {
        /// Slope.
        slope: f64,
        /// Anchor abscissa.
        x0: f64,
        /// Value at the anchor.
        y0: f64,
    },
}

impl Elementary {
    /// The value at `x`.
    #[inline]
    pub fn value(&self, x: f64) -> f64 {
        match *self {
            Elementary::Const(v) => v,
            Elementary::Gauss { mean, sigma, scale } => {
                let t = (x - mean) / sigma;
                scale * exp(-0.5 * t * t)
            }
            Elementary::Linear { slope, x0, y0 } => y0 + slope * (x - x0),
        }
    }

    /// The line through `(x0, y0)` and `(x1, y1)`, anchored at its foot (the end where it is
    /// lower), so that values near the foot carry no cancellation.
    pub fn line(x0: f64, y0: f64, x1: f64, y1: f64) -> Elementary {
        let slope = (y1 - y0) / (x1 - x0);
        if y0 <= y1 {
            Elementary::Linear { slope, x0, y0 }
        } else {
            Elementary::Linear {
                slope,
                x0: x1,
                y0: y1,
            }
        }
    }

    /// Multiplies the shape by `f >= 0` (product implication).
    #[inline]
    pub(crate) fn scaled(self, f: f64) -> Elementary {
        match self {
            Elementary::Const(v) => Elementary::Const(v * f),
            Elementary::Gauss { mean, sigma, scale } => Elementary::Gauss {
                mean,
                sigma,
                scale: scale * f,
            },
            Elementary::Linear { slope, x0, y0 } => Elementary::Linear {
                slope: slope * f,
                x0,
                y0: y0 * f,
            },
        }
    }

    /// `(integral of mu, integral of x mu)` over `[a, b]`, closed form.
    #[inline]
    pub fn moments(&self, a: f64, b: f64) -> (f64, f64) {
        let w = b - a;
        match *self {
            Elementary::Const(v) => (v * w, v * w * 0.5 * (a + b)),
            Elementary::Linear { slope, x0, y0 } => {
                // In u = x - x0: m0 = w (y0 + s (ua + ub)/2), m1 = x0 m0 + w (y0 (ua + ub)/2 + s (ua^2 + ua ub + ub^2)/3).
                let (ua, ub) = (a - x0, b - x0);
                let m0 = w * (y0 + slope * 0.5 * (ua + ub));
                let m1 = x0 * m0
                    + w * (y0 * 0.5 * (ua + ub) + slope * (ua * ua + ua * ub + ub * ub) / 3.0);
                (m0, m1)
            }
            Elementary::Gauss { mean, sigma, scale } => {
                const FRAC_1_SQRT_2: f64 = core::f64::consts::FRAC_1_SQRT_2;
                let ta = (a - mean) / sigma;
                let tb = (b - mean) / sigma;
                let gap = erf_diff(ta * FRAC_1_SQRT_2, tb * FRAC_1_SQRT_2);
                gauss_moments(
                    mean,
                    sigma,
                    scale,
                    gap,
                    exp(-0.5 * ta * ta),
                    exp(-0.5 * tb * tb),
                )
            }
        }
    }

    /// Whether the shape belongs to the log-quadratic family (constants and Gaussians).
    #[inline]
    pub(crate) fn is_linear(&self) -> bool {
        matches!(self, Elementary::Linear { .. })
    }
}

/// A shape on `[lo, hi)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Left end (may be `-inf`).
    pub lo: f64,
    /// Right end (may be `+inf`).
    pub hi: f64,
    /// The function on it.
    pub shape: Elementary,
}

/// Maximum number of segments of one (clipped) term: a shape has at most 5 segments, and
/// clipping splits each into at most 3.
pub const MAX_SEGMENTS: usize = 16;

/// A short, fixed-capacity list of segments (no allocation).
#[derive(Clone, Copy, Debug)]
pub struct Segments {
    pub(crate) len: usize,
    overflow: bool,
    pub(crate) items: [Segment; MAX_SEGMENTS],
}

impl Default for Segments {
    fn default() -> Self {
        Segments {
            len: 0,
            overflow: false,
            items: [Segment {
                lo: 0.0,
                hi: 0.0,
                shape: Elementary::Const(0.0),
            }; MAX_SEGMENTS],
        }
    }
}

impl Segments {
    /// Empties the list.
    pub fn clear(&mut self) {
        self.len = 0;
        self.overflow = false;
    }

    /// Whether a push did not fit.
    pub fn overflowed(&self) -> bool {
        self.overflow
    }
    /// Appends a segment of positive width (empty ones are skipped). The capacity covers every
    /// shape this crate builds; should it ever be exceeded, the list is marked overflowed and
    /// the envelope walk declines (the engine then integrates by quadrature).
    pub fn push(&mut self, s: Segment) {
        if !(s.hi > s.lo) {
            return;
        }
        if self.len < MAX_SEGMENTS {
            self.items[self.len] = s;
            self.len += 1;
        } else {
            self.overflow = true;
        }
    }

    /// Removes segments of zero width.
    pub fn drop_empty(&mut self) {
        let mut j = 0;
        for i in 0..self.len {
            if self.items[i].hi > self.items[i].lo {
                self.items[j] = self.items[i];
                j += 1;
            }
        }
        self.len = j;
    }
    /// Multiplies every segment's values by `h >= 0` (a term's height).
    pub fn scale(&mut self, h: f64) {
        for s in &mut self.items[..self.len] {
            s.shape = match s.shape {
                Elementary::Const(v) => Elementary::Const(v * h),
                Elementary::Linear { slope, x0, y0 } => Elementary::Linear {
                    slope: slope * h,
                    x0,
                    y0: y0 * h,
                },
                Elementary::Gauss { mean, sigma, scale } => Elementary::Gauss {
                    mean,
                    sigma,
                    scale: scale * h,
                },
            };
        }
    }

    /// The segments.
    pub fn as_slice(&self) -> &[Segment] {
        &self.items[..self.len]
    }
    /// Whether any segment is Gaussian, and whether any is linear.
    pub fn families(&self) -> (bool, bool) {
        let mut g = false;
        let mut l = false;
        for s in self.as_slice() {
            match s.shape {
                Elementary::Gauss { .. } => g = true,
                Elementary::Linear { .. } => l = true,
                Elementary::Const(_) => {}
            }
        }
        (g, l)
    }
}

/// `(integral of mu, integral of x mu)` of `scale * exp(-(x - mean)^2 / (2 sigma^2))` over an
/// interval, from `erf(z_b) - erf(z_a)` (`z = (x - mean) / (sigma sqrt 2)`) and the unscaled
/// Gaussian's values `g(a)`, `g(b)` at its ends: the one formula every Gaussian piece uses.
#[inline(always)]
pub fn gauss_moments(
    mean: f64,
    sigma: f64,
    scale: f64,
    erf_gap: f64,
    ga: f64,
    gb: f64,
) -> (f64, f64) {
    const SQRT_HALF_PI: f64 = 1.253_314_137_315_500_3;
    let m0 = scale * sigma * SQRT_HALF_PI * erf_gap;
    (m0, mean * m0 + scale * sigma * sigma * (ga - gb))
}
