//! The elementary functions the engine computes with, in one place: `exp` is our own inlined
//! table method ([`exp`], with the platform's for the rare far arguments), `erf` and `erfc` are
//! msun's ported to call it, `erfcx` a tabulated polynomial for the exact centroid's plateau
//! edges; `ln`, `sqrt`, `powf` and `cos` come from `std` when it is there (the platform's libm is
//! the fastest) and from the `libm` crate in `no_std` builds.
//!
//! [`exp`], [`erf`] and [`erfc`] are public so that code evaluated beside the engine (a
//! controller, a plant model) computes with the same functions, to the bit, and as fast.

mod erf;
pub(crate) mod erfcx;
mod exp;

#[cfg(feature = "std")]
mod imp {
    #[inline]
    pub fn exp(x: f64) -> f64 {
        super::exp::exp(x, f64::exp)
    }
    #[inline]
    pub fn ln(x: f64) -> f64 {
        x.ln()
    }
    #[inline]
    pub fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    #[inline]
    pub fn powf(x: f64, y: f64) -> f64 {
        x.powf(y)
    }
    #[inline]
    pub fn cos(x: f64) -> f64 {
        x.cos()
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    #[inline]
    pub fn exp(x: f64) -> f64 {
        super::exp::exp(x, libm::exp)
    }
    #[inline]
    pub fn ln(x: f64) -> f64 {
        libm::log(x)
    }
    #[inline]
    pub fn sqrt(x: f64) -> f64 {
        libm::sqrt(x)
    }
    #[inline]
    pub fn powf(x: f64, y: f64) -> f64 {
        libm::pow(x, y)
    }
    #[inline]
    pub fn cos(x: f64) -> f64 {
        libm::cos(x)
    }
}

pub(crate) use imp::{cos, ln, powf, sqrt};

/// `e^x` as the engine computes it: the table method of ARM's optimized-routines (the one glibc
/// uses, 0.51 ulp), inlined, with the platform's (or, without `std`, the `libm` crate's) `exp`
/// for the far arguments (`|x| >= 512`, tiny, NaN, infinities). The platform's `exp` is as
/// accurate but is a call, and differs from this one in the last bit now and then.
///
/// ```
/// let x = 0.75_f64;
/// assert!((fuzzy_core::math::exp(x) - x.exp()).abs() <= f64::EPSILON * x.exp());
/// assert_eq!(fuzzy_core::math::exp(f64::NEG_INFINITY), 0.0);
/// ```
#[inline]
pub fn exp(x: f64) -> f64 {
    imp::exp(x)
}

/// `ln` behind a call boundary: LLVM treats the `ln` intrinsic as free to speculate, and hoists
/// it above the branches that make it unnecessary (computing `ln 0` on paths that return early).
#[inline(never)]
pub(crate) fn ln_call(x: f64) -> f64 {
    ln(x)
}

/// The nearest integer to `x`, for `-0.5 <= x < 2^51`, as an integer and as a double, from the
/// bits of `x + 1.5 * 2^52` (ties to even): no conversion instructions, unlike `as` and its
/// saturation checks.
#[inline]
pub(crate) fn round_small(x: f64) -> (usize, f64) {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let kd = x + SHIFT;
    (
        kd.to_bits().wrapping_sub(SHIFT.to_bits()) as usize,
        kd - SHIFT,
    )
}

/// The error function (no platform version exists in `std`).
#[inline]
pub fn erf(x: f64) -> f64 {
    erf::erf(x)
}

/// The complementary error function, accurate in the tails where `1 - erf` cancels.
#[inline]
pub fn erfc(x: f64) -> f64 {
    erf::erfc(x)
}

/// `erf(b) - erf(a)` computed without cancellation when both lie in the same tail.
#[inline]
pub(crate) fn erf_diff(a: f64, b: f64) -> f64 {
    if a > 0.5 && b > 0.5 {
        erfc(a) - erfc(b)
    } else if a < -0.5 && b < -0.5 {
        erfc(-b) - erfc(-a)
    } else {
        erf(b) - erf(a)
    }
}

/// The larger of two numbers that are known not to be NaN (compiles to one `maxpd`).
#[inline(always)]
pub(crate) fn fmax(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of two numbers that are known not to be NaN.
#[inline(always)]
pub(crate) fn fmin(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}
