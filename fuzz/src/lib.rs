//! What every fuzz target does with its input: parse it, and if that succeeds build the engine,
//! evaluate it at awkward points and write it in every format. Errors are fine; a panic, a hang
//! or unbounded memory is a bug.

#![forbid(unsafe_code)]

use fuzzy_core::Engine;
use fuzzy_core::io::Format;

/// Parses `data` as `format` and exercises whatever comes out.
pub fn exercise(format: Format, data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(spec) = format.parse(text) else {
        return;
    };
    for f in Format::ALL {
        let _ = f.write(&spec);
        let _ = f.notes(&spec);
    }
    let Ok(engine) = Engine::new(spec) else {
        return;
    };
    let mut scratch = engine.scratch();
    let mut out = vec![0.0; engine.output_count()];
    for x in [
        0.0,
        -1.0,
        0.5,
        7.25,
        1e300,
        -1e-300,
        f64::NAN,
        f64::INFINITY,
    ] {
        let inputs = vec![x; engine.input_count()];
        let _ = engine.evaluate(&inputs, &mut out, &mut scratch);
    }
    if engine.input_count() >= 2 {
        let held = vec![0.0; engine.input_count()];
        let _ = engine.surface(0, 1, 0, 5, 5, &held);
    }
}
