//! Fuzzes the FCL reader (both dialects) (and, through it, the engine builder, evaluation and the writers).

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    fuzzy_fuzz::exercise(fuzzy_core::io::Format::Fcl, data);
});
