//! The guide friction of the plant (robot-model.md section 5.3): `F_c tanh(rho' / 1 mm/s)` on
//! every slider. It is evaluated six times per RK4 stage, so `tanh` is computed inline: the
//! platform's is a call to `expm1` behind a call, and was 8% of a simulation step.

/// Slider speed at which the smooth sign reaches `tanh(1)` (m/s).
pub const SPEED_SCALE: f64 = 1e-3;

/// The friction force (N) opposing a slider moving at `speed` (m/s), for Coulomb level
/// `coulomb` (N).
///
/// ```
/// use robot_6pus_upu::friction::force;
/// assert_eq!(force(20.0, 0.0), 0.0);
/// assert_eq!(force(20.0, 1.0), 20.0); // saturated
/// assert!((force(20.0, -1e-3) + 20.0 * 1f64.tanh()).abs() < 1e-12);
/// ```
#[inline]
pub fn force(coulomb: f64, speed: f64) -> f64 {
    coulomb * tanh(speed / SPEED_SCALE)
}

// Cephes' rational approximation below 0.625 (relative error 2.5e-16): `x + x^3 P(x^2)/Q(x^2)`.
const P: [f64; 3] = [-0.9643991794250523, -99.28772310019185, -1614.6876844170845];
const Q: [f64; 3] = [112.81167849163293, 2235.4883906010045, 4844.063053251255];

/// `tanh(x)` within 2 ulp of the platform's: Cephes' rational below `|x| = 0.625`,
/// `1 - 2 / (e^(2|x|) + 1)` with the inlined [`fuzzy_core::exp`] up to 20, and `+-1` beyond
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
        let e = fuzzy_core::exp(2.0 * z);
        (1.0 - 2.0 / (e + 1.0)).copysign(x)
    } else if z.is_nan() {
        x
    } else {
        1.0f64.copysign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::tanh;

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
}
