//! Elementary functions of the simulation's hot path, inline: the platform's are as accurate
//! but sit behind calls (`tanh` through `expm1`), and were 8% (`tanh`, the guide friction) and
//! 5% (`sin_cos`, the platform rotation) of a simulation step.

// Cephes' rational approximation below 0.625 (relative error 2.5e-16): `x + x^3 P(x^2)/Q(x^2)`.
const P: [f64; 3] = [-0.9643991794250523, -99.28772310019185, -1614.6876844170845];
const Q: [f64; 3] = [112.81167849163293, 2235.4883906010045, 4844.063053251255];

/// `tanh(x)` within 2 ulp of the platform's: Cephes' rational below `|x| = 0.625`,
/// `1 - 2 / (e^(2|x|) + 1)` with the inlined [`fuzzy_core::math::exp`] up to 20, and `+-1` beyond
/// (where `tanh` rounds to it); NaN stays NaN.
#[inline]
pub fn tanh(x: f64) -> f64 {
    let z = x.abs();
    if z < 0.625 {
        if z == 0.0 {
            return x; // the sign of zero
        }
        let s = x * x;
        x + x * s * ((P[0] * s + P[1]) * s + P[2]) / (((s + Q[0]) * s + Q[1]) * s + Q[2])
    } else if z < 20.0 {
        let e = fuzzy_core::math::exp(2.0 * z);
        (1.0 - 2.0 / (e + 1.0)).copysign(x)
    } else if z.is_nan() {
        x
    } else {
        1.0f64.copysign(x)
    }
}

// FDLIBM's kernels for |x| <= pi/4 (< 1 ulp), the ones glibc and musl use.
const S: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-06,
    -2.5050760253406863e-08,
    1.58969099521155e-10,
];
const C: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-05,
    -2.7557314351390663e-07,
    2.087572321298175e-09,
    -1.1359647557788195e-11,
];

/// `(sin x, cos x)` within 1 ulp of the platform's: FDLIBM's polynomial kernels for
/// `|x| <= pi/4` (the platform orientation angles stay far inside), the platform's beyond.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() <= core::f64::consts::FRAC_PI_4) {
        return x.sin_cos();
    }
    let z = x * x;
    let v = z * x;
    let rs = S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])));
    let sin = x + v * (S[0] + z * rs);
    let rc = z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let cos = w + (((1.0 - w) - hz) + z * rc);
    (sin, cos)
}

#[cfg(test)]
mod tests {
    use super::{sin_cos, tanh};

    #[test]
    fn tanh_agrees_with_the_platform_within_two_ulp() {
        let mut worst = 0.0f64;
        for i in 0..400_000 {
            // Dense near 0 and across the branch points, out to the saturation.
            let x = (i as f64 / 400_000.0).powi(3) * 25.0;
            for x in [x, -x] {
                let (ours, platform) = (tanh(x), x.tanh());
                let ulps = (ours - platform).abs()
                    / (platform.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
                worst = worst.max(ulps);
                assert!(ulps <= 2.0, "tanh({x:e}) = {ours:e}, platform {platform:e}");
            }
        }
        println!("worst {worst:.2} ulp");
        assert_eq!(tanh(0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(tanh(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(tanh(f64::INFINITY), 1.0);
        assert_eq!(tanh(f64::NEG_INFINITY), -1.0);
        assert!(tanh(f64::NAN).is_nan());
        assert_eq!(tanh(1e-300), 1e-300);
    }

    #[test]
    fn sin_cos_agrees_with_the_platform_within_one_ulp() {
        for i in -200_000..=200_000 {
            let x = i as f64 / 200_000.0 * 0.8;
            let ((s, c), (ps, pc)) = (sin_cos(x), x.sin_cos());
            for (ours, platform) in [(s, ps), (c, pc)] {
                let ulp = (platform.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
                assert!(
                    (ours - platform).abs() <= ulp,
                    "sin_cos({x:e}): {ours:e} vs {platform:e}"
                );
            }
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(sin_cos(3.0), 3.0f64.sin_cos());
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
    }
}
