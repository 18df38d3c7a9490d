//! `erfcx(h) = exp(h^2) erfc(h)` for `0 <= h < 8`, from tabulated piecewise polynomials
//! (`tools/erfcx_table.py`: 64 pieces of width 1/8, degree 9, 1e-16 relative), evaluated by
//! Estrin's scheme. The exact centroid needs `erfc` at every visible plateau edge, where the cut
//! `c = exp(-h^2)` is known: `erfc(h) = c erfcx(h)` costs a short polynomial, against msun's
//! `erfc` with its two divisions, its `exp` and its long chains of dependent operations.

#[allow(clippy::excessive_precision, clippy::unreadable_literal)]
#[rustfmt::skip]
mod table {
    include!("erfcx_table.rs");
}

/// `erfcx(h)` for `0 <= h < 8`, else `None` (and for NaN).
#[inline]
pub fn erfcx_below_8(h: f64) -> Option<f64> {
    let s = h * 8.0;
    if !(s >= 0.0 && s < table::PIECES as f64) {
        return None;
    }
    // The piece whose centre is nearest, as an index and as a double.
    let (k, kf) = crate::math::round_small(s - 0.5);
    let a = table::COEFFS.get(k)?;
    let t = h - (kf + 0.5) * 0.125;
    let (t2, t4) = (t * t, t * t * (t * t));
    let p01 = a[0] + a[1] * t;
    let p23 = a[2] + a[3] * t;
    let p45 = a[4] + a[5] * t;
    let p67 = a[6] + a[7] * t;
    let p89 = a[8] + a[9] * t;
    Some((p01 + t2 * p23) + t4 * ((p45 + t2 * p67) + t4 * p89))
}

#[cfg(test)]
mod tests {
    use super::erfcx_below_8;

    #[test]
    #[allow(clippy::excessive_precision)]
    fn agrees_with_high_precision_values() {
        // exp(h^2) erfc(h) in 40-digit arithmetic (mpmath).
        for (h, v) in [
            (0.0, 1.0),
            (0.3, 0.734_599_334_567_655_142_29),
            (1.25, 0.367_822_916_452_361_092_93),
            (2.5, 0.210_806_364_061_143_580_65),
            (4.75, 0.116_302_707_210_247_307_67),
            (7.9, 0.070_857_477_367_397_134_019),
        ] {
            let ours = erfcx_below_8(h).unwrap_or(f64::NAN);
            assert!(
                (ours / v - 1.0).abs() < 3e-16,
                "erfcx({h}) = {ours:e}, not {v:e}"
            );
        }
    }

    #[test]
    fn agrees_with_erfc_and_stops_at_8() {
        let mut worst = 0.0f64;
        for i in 0..80_000 {
            let h = i as f64 * 1e-4;
            let ours = (-h * h).exp() * erfcx_below_8(h).unwrap_or(f64::NAN);
            let theirs = crate::math::erfc(h);
            // Both carry the rounding of h^2 (relative 2 h^2 eps), and a few ulp.
            let rel = (ours / theirs - 1.0).abs() / (1.0 + 2.0 * h * h);
            worst = worst.max(rel);
            assert!(rel < 1e-15, "h = {h}: {ours:e} vs {theirs:e}");
        }
        std::println!("worst {worst:.2e}");
        assert!(erfcx_below_8(8.0).is_none());
        assert!(erfcx_below_8(-1e-300).is_none());
        assert!(erfcx_below_8(f64::NAN).is_none());
        assert!(erfcx_below_8(f64::INFINITY).is_none());
    }
}
