//! Evaluates the paper engine many times (for profilers): `profile_eval SPEC N`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // examples stop on bad input with a message
use fuzzy_core::Engine;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let spec = args.get(1).map(String::as_str).unwrap_or("centroid");
    let n: usize = args
        .get(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let engine = Engine::from_yaml_str(examples::PAPER_TABLE1_YAML)
        .unwrap()
        .with_defuzzifier(spec.parse().unwrap())
        .unwrap();
    let mut s = engine.scratch();
    let mut out = [0.0];
    let mut acc = 0.0;
    let same = std::env::var_os("SAME").is_some();
    let t = std::time::Instant::now();
    for i in 0..n {
        let i = if same { 7 } else { i };
        let e = -6.0 + 12.0 * ((0.5 + 0.7548776662466927 * i as f64).fract());
        let ec = -6.0 + 12.0 * ((0.5 + 0.5698402909980532 * i as f64).fract());
        engine.evaluate(&[e, ec], &mut out, &mut s).unwrap();
        acc += out[0];
    }
    println!(
        "{spec}: {:.1} ns/eval (checksum {acc})",
        t.elapsed().as_nanos() as f64 / n as f64
    );
}
