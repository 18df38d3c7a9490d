//! Fuzzes the formula parser (Takagi-Sugeno `Function` terms), evaluation, and printing back.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(e) = fuzzy_core::Expression::parse(text) {
        let _ = e.eval(&|i| i as f64 - 0.5);
        let printed = e.to_string();
        let again = fuzzy_core::Expression::parse(&printed);
        assert!(again.is_ok(), "{printed}");
    }
});
