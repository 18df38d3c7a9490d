//! Numbers as text that reads back to the same bits: `%.17g`, as the reference files write them.

/// Formats `v` like C's `%.17g`: 17 significant digits, trailing zeros dropped, exponent form
/// outside `1e-5 <= |v| < 1e17`. Parsing the result gives `v` back exactly.
pub fn g17(v: f64) -> String {
    if v.is_nan() {
        return "nan".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if v == 0.0 {
        return if v.is_sign_negative() {
            "-0".into()
        } else {
            "0".into()
        };
    }
    let sci = format!("{v:.16e}");
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    if (-5..17).contains(&exp) {
        let decimals = (16 - exp).max(0) as usize;
        strip(format!("{v:.decimals$}"))
    } else {
        let m = strip(mantissa.to_string());
        format!("{m}e{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
    }
}

fn strip(s: String) -> String {
    if s.contains('.') {
        let t = s.trim_end_matches('0');
        t.trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::g17;

    #[test]
    fn matches_printf() {
        assert_eq!(g17(5.322_210_369_842_865), "5.3222103698428649");
        assert_eq!(g17(-5.9), "-5.9000000000000004");
        assert_eq!(g17(6.0), "6");
        assert_eq!(g17(0.1), "0.10000000000000001");
        assert_eq!(g17(1e-7), "9.9999999999999995e-08");
        assert_eq!(g17(1e20), "1e+20");
        assert_eq!(g17(f64::NAN), "nan");
    }

    #[test]
    fn round_trips() {
        for v in [
            1.0 / 3.0,
            -2.5e-300,
            123_456_789.123_456_78,
            4.9e-324,
            f64::MAX,
            -0.0,
        ] {
            assert_eq!(g17(v).parse::<f64>().unwrap().to_bits(), v.to_bits(), "{v}");
        }
    }
}
