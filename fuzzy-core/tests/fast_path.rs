//! The fast path of all-Gaussian rule bases (logs of the memberships, pair rules, the
//! equal-width walk with prefix sums) against the grid rules computed point by point.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::Engine;
use proptest::prelude::*;
use std::fmt::Write;

/// A rule base with two Gaussian inputs of `ne` and `nc` terms (more than 8 spans two of the
/// fuzzification's blocks), an output of `nu` Gaussians of one width, and the given pair rules
/// `(e term, ec term, u term)`: output terms without a rule stay at zero.
fn spec(ne: usize, nc: usize, nu: usize, sigma_u: f64, rules: &[(usize, usize, usize)]) -> String {
    let mut y = String::from("name: fast\ninputs:\n");
    for (name, n) in [("E", ne), ("EC", nc)] {
        let _ = write!(y, "  - name: {name}\n    range: [-3, 3]\n    terms:\n");
        for k in 0..n {
            let mean = -3.0 + 6.0 * k as f64 / (n.max(2) - 1) as f64;
            let sigma = 0.3 + 0.1 * (k % 4) as f64;
            let _ = writeln!(
                y,
                "      - {{ name: t{k}, type: gaussian, mean: {mean}, sigma: {sigma} }}"
            );
        }
    }
    let _ = write!(y, "outputs:\n  - name: U\n    range: [-3, 3]\n    terms:\n");
    for k in 0..nu {
        let mean = -3.5 + 7.0 * k as f64 / (nu - 1) as f64;
        let _ = writeln!(
            y,
            "      - {{ name: t{k}, type: gaussian, mean: {mean}, sigma: {sigma_u} }}"
        );
    }
    y.push_str("rules:\n  text:\n");
    for &(a, b, c) in rules {
        let _ = writeln!(y, "    - if E is t{a} and EC is t{b} then U is t{c}");
    }
    y
}

/// `sum(x mu) / sum(mu)` over `xs`, `mu` the max over rules of `min(rule, term)`.
fn brute_force(y: &str, inputs: [f64; 2], xs: &[f64], weights: impl Fn(usize) -> f64) -> f64 {
    let spec: fuzzy_core::EngineSpec = fuzzy_core::io::yaml::parse(y).unwrap();
    let degree = |v: &fuzzy_core::InputSpec, t: &str, x: f64| {
        v.terms
            .iter()
            .find(|s| s.name == t)
            .unwrap()
            .function
            .degree(x)
    };
    let out = &spec.outputs[0];
    let mut cuts = vec![0.0f64; out.terms.len()];
    for r in &spec.rules.text {
        let w: Vec<&str> = r.split_whitespace().collect();
        let (a, b, c) = (w[3], w[7], w[11]);
        let act = degree(&spec.inputs[0], a, inputs[0]).min(degree(&spec.inputs[1], b, inputs[1]));
        let k: usize = c[1..].parse().unwrap();
        cuts[k] = cuts[k].max(act);
    }
    let (mut s0, mut s1) = (0.0, 0.0);
    for (i, &x) in xs.iter().enumerate() {
        let mu = out
            .terms
            .iter()
            .zip(&cuts)
            .map(|(t, &c)| t.function.degree(x).min(c))
            .fold(0.0, f64::max);
        s0 += weights(i) * mu;
        s1 += weights(i) * x * mu;
    }
    s1 / s0
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn grid_centroids_agree_with_the_grid_point_by_point(
        (ne, nc, nu) in (1usize..13, 1usize..13, 2usize..10),
        sigma_u in 0.2f64..1.5,
        picks in prop::collection::vec((any::<usize>(), any::<usize>(), any::<usize>()), 1..40),
        e in -3f64..3.0,
        ec in -3f64..3.0,
        n in 2usize..300,
    ) {
        let rules: Vec<_> = picks.iter().map(|&(a, b, c)| (a % ne, b % nc, c % nu)).collect();
        let y = spec(ne, nc, nu, sigma_u, &rules);
        let base = Engine::from_yaml_str(&y).unwrap();
        let dx = 6.0 / n as f64;
        let cells: Vec<f64> = (0..n).map(|i| -3.0 + (i as f64 + 0.5) * dx).collect();
        let points: Vec<f64> =
            (0..n).map(|i| if i + 1 == n { 3.0 } else { -3.0 + i as f64 * (6.0 / (n - 1) as f64) }).collect();
        for (d, xs, trapezoid) in [
            (format!("centroid-midpoint:{n}"), &cells, false),
            (format!("centroid-samples:{n}"), &points, false),
            (format!("centroid-trapezoid:{n}"), &points, true),
        ] {
            let engine = base.with_defuzzifier(d.parse().unwrap()).unwrap();
            let got = engine.eval(&[e, ec]).unwrap()[0];
            let half_ends = |i: usize| if trapezoid && (i == 0 || i + 1 == n) { 0.5 } else { 1.0 };
            let want = brute_force(&y, [e, ec], xs, half_ends);
            prop_assert!((got - want).abs() <= 1e-12 * (1.0 + want.abs()), "{d} at ({e}, {ec}): {got} vs {want}\n{y}");
        }
    }
}
