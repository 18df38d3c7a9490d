//! The exact gradients (the exact centroid of Mamdani engines, Takagi-Sugeno outputs) against
//! central differences of fuzzy-core's own evaluation of the engine, parameter by parameter
//! (so the derivative checked is the engine's).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::{Engine, EngineSpec, TNorm};
use fuzzy_tune::activations::Work;
use fuzzy_tune::exact::Exact;
use fuzzy_tune::mamdani::Mamdani;
use fuzzy_tune::params::Selection;
use proptest::prelude::*;

/// `spec` with its `i`-th parameter (in `Selection::parse(spec, "all")`'s order) moved by
/// `shift(i)`.
fn moved(spec: &EngineSpec, shift: impl Fn(usize) -> f64) -> EngineSpec {
    let selection = Selection::parse(spec, "all").unwrap();
    let x: Vec<f64> = selection
        .values(spec)
        .iter()
        .enumerate()
        .map(|(i, v)| v + shift(i))
        .collect();
    selection.apply(spec, &x).unwrap()
}

/// The paper engine with every parameter moved by `moves` (cycled), and the given norms.
fn paper(moves: &[f64], conjunction: TNorm, implication: TNorm) -> EngineSpec {
    let mut spec = fuzzy_core::io::yaml::parse(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    spec.rules.conjunction = conjunction;
    spec.rules.implication = implication;
    moved(&spec, |i| moves[i % moves.len()])
}

/// Two inputs of three triangles, an output of triangles and trapezoids, a 3 x 3 table.
fn piecewise_linear(moves: &[f64], conjunction: TNorm, implication: TNorm) -> EngineSpec {
    let yaml = r#"
name: piecewise
inputs:
  - name: a
    range: [-1, 1]
    terms:
      - { name: N, type: triangle, a: -2, b: -1, c: 0.1 }
      - { name: Z, type: triangle, a: -1, b: 0, c: 1 }
      - { name: P, type: triangle, a: -0.1, b: 1, c: 2 }
  - name: b
    range: [-1, 1]
    terms:
      - { name: N, type: trapezoid, a: -2, b: -1.5, c: -0.8, d: 0.2 }
      - { name: Z, type: triangle, a: -0.9, b: 0, c: 0.9 }
      - { name: P, type: trapezoid, a: -0.2, b: 0.7, c: 1.5, d: 2 }
outputs:
  - name: y
    range: [-1, 1]
    terms:
      - { name: N, type: trapezoid, a: -1.2, b: -1, c: -0.7, d: -0.1 }
      - { name: Z, type: triangle, a: -0.6, b: 0, c: 0.6 }
      - { name: P, type: triangle, a: 0.1, b: 0.8, c: 1.3 }
rules:
  tables:
    - rows: b
      columns: a
      output: y
      cells:
        - [P, P, Z]
        - [P, Z, N]
        - [Z, N, N]
  text:
    - if a is Z and b is Z then y is Z with 0.7
"#;
    let mut spec = fuzzy_core::io::yaml::parse(yaml).unwrap();
    spec.rules.conjunction = conjunction;
    spec.rules.implication = implication;
    // Moves keep each term's points in order: each point by its own 0.05 move, plus 0.01 by
    // a move shared by three parameters in a row (the points stay ordered: gaps of 0.1 at
    // least, moves of 0.12 at most in total).
    moved(&spec, |i| {
        0.05 * moves[i % moves.len()] + 0.01 * moves[(i / 3) % moves.len()]
    })
}

fn eval(spec: &EngineSpec, x: &[f64]) -> f64 {
    Engine::new(spec.clone()).unwrap().eval(x).unwrap()[0]
}

/// Checks the model's gradient at `x` against central differences for every parameter.
fn check(spec: &EngineSpec, x: &[f64]) -> std::result::Result<(), TestCaseError> {
    let selection = Selection::parse(spec, "all").unwrap();
    let model = Exact::new(spec, &selection).unwrap();
    model.check([x].into_iter()).unwrap();
    let mut grad = vec![0.0; selection.len()];
    let Some(y) = model
        .value_and_gradient(x, &mut grad, &mut Work::default())
        .unwrap()
    else {
        return Err(TestCaseError::reject("no rule fires: nothing to compare"));
    };
    prop_assert!((y - eval(spec, x)).abs() < 1e-12, "{y}");
    let p = selection.values(spec);
    let largest = grad.iter().fold(0.0f64, |m, g| m.max(g.abs()));
    for i in 0..p.len() {
        let h = 1e-6 * p[i].abs().max(1.0);
        let (mut up, mut down) = (p.clone(), p.clone());
        up[i] += h;
        down[i] -= h;
        let (f_up, f_down) = (
            eval(&selection.apply(spec, &up).unwrap(), x),
            eval(&selection.apply(spec, &down).unwrap(), x),
        );
        let numeric = (f_up - f_down) / (2.0 * h);
        let close = |d: f64, rel: f64| {
            (d - grad[i]).abs() <= rel * grad[i].abs() + 1e-8 * largest.max(1e-3)
        };
        // At a kink (the point on a term's corner, which a parameter moves), the exact
        // gradient is the derivative on one side of it, and the central difference their mean.
        let one_sided = [(f_up - y) / h, (y - f_down) / h];
        prop_assert!(
            close(numeric, 1e-6) || one_sided.iter().any(|&d| close(d, 1e-4)),
            "{} at {x:?}: central differences {numeric}, one-sided {one_sided:?}, exact {}",
            selection.parameters[i].path,
            grad[i]
        );
    }
    Ok(())
}

/// A Takagi-Sugeno engine: triangle and gaussian inputs, constant and linear consequents,
/// two rules into one term, a weighted rule, read by `defuzzifier`.
fn sugeno(moves: &[f64], conjunction: TNorm, defuzzifier: &str) -> EngineSpec {
    let yaml = r#"
name: sugeno
inputs:
  - name: a
    range: [-1, 1]
    terms:
      - { name: N, type: triangle, a: -2, b: -1, c: 0.4 }
      - { name: P, type: triangle, a: -0.4, b: 1, c: 2 }
  - name: b
    range: [-1, 1]
    terms:
      - { name: N, type: gaussian, mean: -1, sigma: 0.7 }
      - { name: P, type: bell, width: 0.8, slope: 2, center: 1 }
outputs:
  - name: y
    range: [-5, 5]
    defuzzifier: weighted_average
    terms:
      - { name: L, type: linear, coefficients: [1.5, -0.5, 0.2] }
      - { name: C, type: constant, value: 0.7 }
      - { name: M, type: linear, coefficients: [-0.3, 0.8] }
rules:
  text:
    - if a is N and b is N then y is L
    - if a is N and b is P then y is C
    - if a is P and b is N then y is C with 0.6
    - if a is P and b is P then y is M
"#;
    let mut spec = fuzzy_core::io::yaml::parse(yaml).unwrap();
    spec.rules.conjunction = conjunction;
    spec.outputs[0].defuzzifier = defuzzifier.parse().unwrap();
    moved(&spec, |i| 0.1 * moves[i % moves.len()])
}

/// A Tsukamoto engine: every monotonic shape fuzzy-core inverts, weights below 1 so that no
/// activation reaches 1 (where the sigmoid's inverse is infinite).
fn tsukamoto(moves: &[f64], conjunction: TNorm, defuzzifier: &str) -> EngineSpec {
    let yaml = r#"
name: tsukamoto
inputs:
  - name: a
    range: [-1, 1]
    terms:
      - { name: N, type: gaussian, mean: -1, sigma: 0.8 }
      - { name: P, type: triangle, a: -0.6, b: 1, c: 2 }
  - name: b
    range: [-1, 1]
    terms:
      - { name: N, type: trapezoid, a: -2, b: -1.5, c: -0.5, d: 0.6 }
      - { name: P, type: gaussian, mean: 1, sigma: 0.9 }
outputs:
  - name: y
    range: [0, 10]
    defuzzifier: weighted_average
    terms:
      - { name: R, type: ramp, start: 1, end: 6 }
      - { name: G, type: sigmoid, slope: 1.3, center: 5 }
      - { name: S, type: s_shape, start: 2, end: 8 }
      - { name: Z, type: z_shape, start: 3, end: 9 }
      - { name: C, type: concave, inflection: 4, end: 7 }
rules:
  text:
    - if a is N and b is N then y is R with 0.95
    - if a is N and b is P then y is G with 0.9
    - if a is P and b is N then y is S with 0.85
    - if a is P and b is P then y is Z with 0.9
    - if a is P then y is C with 0.8
"#;
    let mut spec = fuzzy_core::io::yaml::parse(yaml).unwrap();
    spec.rules.conjunction = conjunction;
    spec.outputs[0].defuzzifier = defuzzifier.parse().unwrap();
    moved(&spec, |i| 0.1 * moves[i % moves.len()])
}

const NORMS: [(TNorm, TNorm); 3] = [
    (TNorm::Minimum, TNorm::Minimum),
    (TNorm::Product, TNorm::Minimum),
    (TNorm::Minimum, TNorm::Product),
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn the_paper_engines_gradient_is_the_engines(
        moves in prop::collection::vec(-0.3f64..0.3, 5),
        x in (-6.5f64..6.5, -6.5f64..6.5),
        norms in 0usize..3,
    ) {
        let (and, then) = NORMS[norms];
        check(&paper(&moves, and, then), &[x.0, x.1])?;
    }

    #[test]
    fn a_piecewise_linear_engines_gradient_is_the_engines(
        moves in prop::collection::vec(-1.0f64..1.0, 7),
        x in (-1.0f64..1.0, -1.0f64..1.0),
        norms in 0usize..3,
    ) {
        let (and, then) = NORMS[norms];
        check(&piecewise_linear(&moves, and, then), &[x.0, x.1])?;
    }
}

proptest! {
    // 48 cases over the two engines: 24 each on average, as when each had its test.
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn takagi_sugeno_and_tsukamoto_engines_gradients_are_the_engines(
        moves in prop::collection::vec(-1.0f64..1.0, 7),
        x in (-1.0f64..1.0, -1.0f64..1.0),
        product in any::<bool>(),
        average in any::<bool>(),
        inverse in any::<bool>(),
    ) {
        let and = if product { TNorm::Product } else { TNorm::Minimum };
        let d = if average { "weighted_average" } else { "weighted_sum" };
        let spec = if inverse { tsukamoto(&moves, and, d) } else { sugeno(&moves, and, d) };
        check(&spec, &[x.0, x.1])?;
    }
}

#[test]
fn engines_outside_the_form_say_why() {
    let mut spec = paper(&[0.0], TNorm::Minimum, TNorm::Minimum);
    spec.rules.conjunction = TNorm::EinsteinProduct;
    let selection = Selection::parse(&spec, "all").unwrap();
    let e = Mamdani::new(&spec, &selection).unwrap_err().to_string();
    assert!(e.contains("conjunction EinsteinProduct"), "{e}");
    let mut spec = paper(&[0.0], TNorm::Minimum, TNorm::Minimum);
    spec.outputs[0].defuzzifier = "bisector".parse().unwrap();
    let e = Mamdani::new(&spec, &selection).unwrap_err().to_string();
    assert!(e.contains("exact centroid"), "{e}");
    // Gaussian and triangle terms in one output are integrated by quadrature, not walked.
    let mut spec = paper(&[0.0], TNorm::Minimum, TNorm::Minimum);
    spec.outputs[0].terms[3].function =
        fuzzy_core::MembershipFunction::Triangle(fuzzy_core::shapes::Triangle {
            a: -2.0,
            b: 0.0,
            c: 2.0,
        });
    let selection = Selection::parse(&spec, "all").unwrap();
    let e = Mamdani::new(&spec, &selection).unwrap_err().to_string();
    assert!(e.contains("mixes gaussian and piecewise-linear"), "{e}");
}
