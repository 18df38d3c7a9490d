//! Fuzzes the text-rule parser, and checks that a parsed rule prints back to itself.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(rule) = fuzzy_core::parse_rule(text) {
        let printed = rule.to_string();
        let again = fuzzy_core::parse_rule(&printed).expect("a printed rule parses");
        assert_eq!(again, rule, "{printed}");
    }
});
