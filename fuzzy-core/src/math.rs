//! The few elementary functions the engine needs, from `std` when it is there (the platform's
//! libm is the fastest) and from the `libm` crate in `no_std` builds; `exp` is our own inlined
//! table method (see `crate::exp`), with the library's for the rare far arguments.

#[cfg(feature = "std")]
mod imp {
    #[inline]
    pub fn exp(x: f64) -> f64 {
        crate::exp::exp(x, f64::exp)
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
        crate::exp::exp(x, libm::exp)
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

pub use imp::{cos, exp, ln, powf, sqrt};

/// `ln` behind a call boundary: LLVM treats the `ln` intrinsic as free to speculate, and hoists
/// it above the branches that make it unnecessary (computing `ln 0` on paths that return early).
#[inline(never)]
pub fn ln_call(x: f64) -> f64 {
    ln(x)
}

/// The nearest integer to `x`, for `-0.5 <= x < 2^51`, as an integer and as a double, from the
/// bits of `x + 1.5 * 2^52` (ties to even): no conversion instructions, unlike `as` and its
/// saturation checks.
#[inline]
pub fn round_small(x: f64) -> (usize, f64) {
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
    crate::erf::erf(x)
}

/// The complementary error function, accurate in the tails where `1 - erf` cancels.
#[inline]
pub fn erfc(x: f64) -> f64 {
    crate::erf::erfc(x)
}

/// `erf(b) - erf(a)` computed without cancellation when both lie in the same tail.
#[inline]
pub fn erf_diff(a: f64, b: f64) -> f64 {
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
pub fn fmax(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// The smaller of two numbers that are known not to be NaN.
#[inline(always)]
pub fn fmin(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}
