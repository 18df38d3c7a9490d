//! Criterion benchmarks of the workspace: `cargo bench -p benches`.

#![forbid(unsafe_code)]

/// Deterministic, well-spread evaluation points in `[lo, hi]^2` (a Weyl sequence), so that every
/// benchmark sees the same varied inputs.
pub fn points(n: usize, lo: f64, hi: f64) -> Vec<[f64; 2]> {
    let (a1, a2) = (0.754_877_666_246_692_7, 0.569_840_290_998_053_2);
    (0..n)
        .map(|i| {
            let (u, v) = ((0.5 + a1 * i as f64).fract(), (0.5 + a2 * i as f64).fract());
            [lo + (hi - lo) * u, lo + (hi - lo) * v]
        })
        .collect()
}
