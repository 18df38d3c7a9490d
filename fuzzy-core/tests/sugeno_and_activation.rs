//! Takagi-Sugeno inference, fuzzylite's activation methods and the output options
//! (lock-previous, lock-range), checked against values worked out by hand from the definitions.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::shapes::*;
use fuzzy_core::{Engine, Error};

/// One input `x` on [0, 1] with three triangles; at x = 0.4: a = 0.2, b = 0.8, c = 0 (two
/// rules fire). Outputs are constants 10, 20, 30.
fn engine(extra: &str, rules: &str) -> Engine {
    let yaml = format!(
        r#"
name: ts
inputs:
  - name: x
    range: [0, 1]
    terms:
      - {{ name: a, type: triangle, a: -0.5, b: 0, c: 0.5 }}
      - {{ name: b, type: triangle, a: 0, b: 0.5, c: 1 }}
      - {{ name: c, type: triangle, a: 0.5, b: 1, c: 1.5 }}
  - name: y
    range: [0, 10]
    terms:
      - {{ name: any_y, type: rectangle, start: -100, end: 100 }}
outputs:
  - name: u
    range: [0, 100]
    defuzzifier: weighted_average
    aggregation: sum
    default: -1
{extra}
    terms:
      - {{ name: ten, type: constant, value: 10 }}
      - {{ name: twenty, type: constant, value: 20 }}
      - {{ name: thirty, type: constant, value: 30 }}
      - {{ name: lin, type: linear, coefficients: [2, 0.5, 1] }}
      - {{ name: f, type: function, expression: "x * 100 + y" }}
rules:
{rules}
  text:
    - if x is a then u is ten
    - if x is b then u is twenty
    - if x is c then u is thirty
"#
    );
    Engine::from_yaml_str(&yaml).unwrap_or_else(|e| panic!("{e}"))
}

fn eval(e: &Engine, x: f64, y: f64) -> f64 {
    e.eval(&[x, y]).unwrap()[0]
}

fn close(a: f64, b: f64) {
    assert!((a - b).abs() < 1e-12, "{a} vs {b}");
}

#[test]
fn weighted_average_and_sum() {
    let e = engine("", "");
    // (0.2 * 10 + 0.8 * 20) / (0.2 + 0.8)
    close(eval(&e, 0.4, 0.0), 18.0);
    let yaml = e
        .to_yaml()
        .unwrap()
        .replace("weighted_average", "weighted_sum");
    let s = Engine::from_yaml_str(&yaml).unwrap();
    close(eval(&s, 0.4, 0.0), 0.2 * 10.0 + 0.8 * 20.0);
}

#[test]
fn linear_and_function_consequents() {
    let base = engine("", "");
    let mut spec = base.spec().clone();
    spec.rules.text = vec![
        "if x is a then u is lin".into(),
        "if x is b then u is f".into(),
    ];
    let e = Engine::new(spec).unwrap();
    // lin = 2 x + 0.5 y + 1 = 2.8 + 1 = ... at (0.4, 2): 0.8 + 1 + 1 = 2.8; f = w * 100 + y with
    // w the rule's activation 0.8: 82.
    let (wa, wb) = (0.2, 0.8);
    let lin = 2.0 * 0.4 + 0.5 * 2.0 + 1.0;
    let f = wb * 100.0 + 2.0;
    close(eval(&e, 0.4, 2.0), (wa * lin + wb * f) / (wa + wb));
}

#[test]
fn activations_of_one_term_add_up_when_the_aggregation_is_a_sum() {
    let base = engine("", "");
    let mut spec = base.spec().clone();
    spec.rules.text.push("if x is a then u is thirty".into());
    spec.rules.text.push("if x is a then u is thirty".into());
    let e = Engine::new(spec.clone()).unwrap();
    // Terms: ten 0.2, twenty 0.8, thirty 0.2 + 0.2.
    close(
        eval(&e, 0.4, 0.0),
        (0.2 * 10.0 + 0.8 * 20.0 + 0.4 * 30.0) / 1.4,
    );
    spec.outputs[0].aggregation = fuzzy_core::SNorm::Maximum;
    let m = Engine::new(spec).unwrap();
    close(
        eval(&m, 0.4, 0.0),
        (0.2 * 10.0 + 0.8 * 20.0 + 0.2 * 30.0) / 1.2,
    );
}

#[test]
fn activation_methods() {
    // At x = 0.4 the activations are a 0.2, b 0.8, c 0; add a fourth rule "x is b" weight 0.5
    // (0.4) into thirty: rules [0.2 ten, 0.8 twenty, 0 thirty, 0.4 thirty].
    let with = |activation: &str| {
        let base = engine("", &format!("  activation: '{activation}'"));
        let mut spec = base.spec().clone();
        spec.rules
            .text
            .push("if x is b then u is thirty with 0.5".into());
        Engine::new(spec).unwrap()
    };
    let all = (0.2 * 10.0 + 0.8 * 20.0 + 0.4 * 30.0) / 1.4;
    close(eval(&with("general"), 0.4, 0.0), all);
    // Proportional: every activation divided by their sum; a weighted average does not change.
    close(eval(&with("proportional"), 0.4, 0.0), all);
    // Threshold >= 0.4: twenty (0.8) and thirty (0.4).
    close(
        eval(&with("threshold >= 0.4"), 0.4, 0.0),
        (0.8 * 20.0 + 0.4 * 30.0) / 1.2,
    );
    close(eval(&with("threshold < 0.4"), 0.4, 0.0), 10.0);
    // First 2 with activation >= 0.3: twenty, thirty (the 0.2 rule is below the threshold).
    close(
        eval(&with("first 2 0.3"), 0.4, 0.0),
        (0.8 * 20.0 + 0.4 * 30.0) / 1.2,
    );
    close(eval(&with("first 1"), 0.4, 0.0), 10.0);
    // Last 1: the fourth rule, thirty.
    close(eval(&with("last 1"), 0.4, 0.0), 30.0);
    close(
        eval(&with("last 2"), 0.4, 0.0),
        (0.8 * 20.0 + 0.4 * 30.0) / 1.2,
    );
    // Highest 2: 0.8 and 0.4. Lowest 2 among those that fire: 0.2 and 0.4.
    close(
        eval(&with("highest 2"), 0.4, 0.0),
        (0.8 * 20.0 + 0.4 * 30.0) / 1.2,
    );
    close(
        eval(&with("lowest 2"), 0.4, 0.0),
        (0.2 * 10.0 + 0.4 * 30.0) / 0.6,
    );
    close(eval(&with("lowest 1"), 0.4, 0.0), 10.0);
    // Proportional changes a weighted sum: the activations sum to 1.
    let base = engine("", "  activation: proportional");
    let yaml = base
        .to_yaml()
        .unwrap()
        .replace("weighted_average", "weighted_sum");
    close(
        eval(&Engine::from_yaml_str(&yaml).unwrap(), 0.4, 0.0),
        0.2 * 10.0 + 0.8 * 20.0,
    );
    // Zero rules is refused.
    let bad = Engine::from_yaml_str(
        &base
            .to_yaml()
            .unwrap()
            .replace("activation: proportional", "activation: highest 0"),
    );
    assert!(matches!(bad, Err(Error::Parameter { .. })), "{bad:?}");
}

#[test]
fn lock_previous_keeps_the_last_value_and_lock_range_clamps() {
    // No rule fires at x = 2 (outside every triangle).
    let e = engine("    lock_previous: true", "");
    let mut s = e.scratch();
    let mut u = [0.0];
    e.evaluate(&[2.0, 0.0], &mut u, &mut s).unwrap();
    assert_eq!(u[0], -1.0, "no previous value yet: the default");
    e.evaluate(&[0.4, 0.0], &mut u, &mut s).unwrap();
    close(u[0], 18.0);
    e.evaluate(&[2.0, 0.0], &mut u, &mut s).unwrap();
    close(u[0], 18.0);
    // A fresh scratch has no memory.
    close(e.eval(&[2.0, 0.0]).unwrap()[0], -1.0);
    let base = engine("    lock_range: true", "");
    let mut spec = base.spec().clone();
    spec.outputs[0].terms[0].function =
        fuzzy_core::MembershipFunction::Constant(Constant { value: 500.0 });
    let c = Engine::new(spec).unwrap();
    assert_eq!(eval(&c, 0.0, 0.0), 100.0, "clamped to the range's top");
}

#[test]
fn rules_can_read_an_output_activation() {
    // A chained rule: `if u is twenty then v is hi`, evaluated after the rules that set u.
    let yaml = r#"
name: chain
inputs:
  - name: x
    range: [0, 1]
    terms:
      - { name: b, type: triangle, a: 0, b: 0.5, c: 1 }
outputs:
  - name: u
    range: [0, 1]
    defuzzifier: centroid-midpoint:100
    terms:
      - { name: mid, type: triangle, a: 0, b: 0.5, c: 1 }
  - name: v
    range: [0, 1]
    defuzzifier: weighted_average
    terms:
      - { name: hi, type: constant, value: 0.9 }
      - { name: lo, type: constant, value: 0.1 }
rules:
  text:
    - if x is b then u is mid
    - if u is mid then v is hi
    - if u is not mid then v is lo
"#;
    let e = Engine::from_yaml_str(yaml).unwrap();
    // x = 0.3: b = 0.6, so u.mid fires 0.6; v: hi 0.6, lo 0.4.
    let out = e.eval(&[0.3]).unwrap();
    close(out[1], (0.6 * 0.9 + 0.4 * 0.1) / 1.0);
}

#[test]
fn takagi_sugeno_terms_are_checked() {
    let base = engine("", "");
    let mut spec = base.spec().clone();
    spec.outputs[0].terms[3].function = fuzzy_core::MembershipFunction::Linear(Linear {
        coefficients: vec![1.0],
    });
    let e = Engine::new(spec).unwrap_err().to_string();
    assert!(e.contains("one coefficient per input (2)"), "{e}");
    let mut spec = base.spec().clone();
    spec.outputs[0].terms[4].function = fuzzy_core::MembershipFunction::Function(Function {
        expression: "x + nosuch".into(),
    });
    let e = Engine::new(spec).unwrap_err().to_string();
    assert!(e.contains("`nosuch`"), "{e}");
    let mut spec = base.spec().clone();
    spec.outputs[0].defuzzifier = "centroid".parse().unwrap();
    let e = Engine::new(spec).unwrap_err().to_string();
    assert!(e.contains("Takagi-Sugeno consequent"), "{e}");
}

#[test]
fn activation_methods_survive_fll_and_yaml() {
    use fuzzy_core::io::{fll, yaml};
    for a in [
        "general",
        "proportional",
        "threshold != 0.25",
        "first 3 0.5",
        "last 2 0",
        "highest 4",
        "lowest 1",
    ] {
        let activation: fuzzy_core::Activation = a.parse().unwrap();
        let mut spec = engine("", "").spec().clone();
        spec.rules.activation = activation;
        let back = fll::parse(&fll::write(&spec).unwrap()).unwrap();
        assert_eq!(back.rules.activation, activation, "{a}");
        let back = yaml::parse(&yaml::write(&spec).unwrap()).unwrap();
        assert_eq!(back.rules.activation, activation, "{a}");
    }
    assert!("highest two".parse::<fuzzy_core::Activation>().is_err());
    assert!("threshold => 1".parse::<fuzzy_core::Activation>().is_err());
}

#[test]
fn consequent_hedges_change_the_activation_a_term_receives() {
    let base = engine("", "");
    let mut spec = base.spec().clone();
    spec.rules.text = vec![
        "if x is a then u is very ten".into(),
        "if x is b then u is somewhat twenty".into(),
    ];
    let e = Engine::new(spec.clone()).unwrap();
    // x = 0.4: a 0.2 -> very 0.04; b 0.8 -> somewhat sqrt(0.8).
    let (wa, wb) = (0.04, 0.8f64.sqrt());
    close(eval(&e, 0.4, 0.0), (wa * 10.0 + wb * 20.0) / (wa + wb));
    // Through .fll and back, the same; .fis cannot say it.
    let back = fuzzy_core::io::fll::parse(&fuzzy_core::io::fll::write(&spec).unwrap()).unwrap();
    close(
        eval(&Engine::new(back).unwrap(), 0.4, 0.0),
        (wa * 10.0 + wb * 20.0) / (wa + wb),
    );
    spec.outputs[0].terms.truncate(3); // constants only: .fis can say those
    let e = fuzzy_core::io::fis::write(&spec).unwrap_err().to_string();
    assert!(e.contains("hedges on a consequent"), "{e}");
}

#[test]
fn disabled_variables_as_fuzzylite() {
    let fll = "Engine: d
InputVariable: a
  enabled: true
  range: 0 1
  term: x Triangle -1 0 1
InputVariable: b
  enabled: false
  range: 0 1
  term: y Triangle -1 0 1
OutputVariable: o
  range: 0 1
  defuzzifier: WeightedAverage TakagiSugeno
  aggregation: none
  default: -1
  term: z Constant 0.5
  term: w Constant 0.25
OutputVariable: off
  enabled: false
  range: 0 1
  defuzzifier: WeightedAverage
  aggregation: none
  default: 7
  term: q Constant 1
RuleBlock: r
  rule: if a is x and b is y then o is z
  rule: if a is x or not b is y then o is w and off is q
";
    let spec = fuzzy_core::io::fll::parse(fll).unwrap();
    assert!(!spec.inputs[1].enabled && !spec.outputs[1].enabled);
    let e = Engine::new(spec.clone()).unwrap();
    // a = 0.25: x = 0.75. Rule 1: min(0.75, 0) = 0, does not fire. Rule 2: max(0.75, 0) (the
    // disabled proposition is 0 whatever its `not`) into w; the disabled output is NaN.
    let out = e.eval(&[0.25, 0.0]).unwrap();
    assert_eq!(out[0], 0.25);
    assert!(out[1].is_nan());
    // Kept through .fll and YAML; .fis cannot say it.
    let back = fuzzy_core::io::fll::parse(&fuzzy_core::io::fll::write(&spec).unwrap()).unwrap();
    assert!(!back.inputs[1].enabled && !back.outputs[1].enabled);
    let y = fuzzy_core::io::yaml::parse(&fuzzy_core::io::yaml::write(&spec).unwrap()).unwrap();
    assert!(!y.inputs[1].enabled && !y.outputs[1].enabled);
    assert!(fuzzy_core::io::fis::write(&spec).is_err());
}

/// A consequent into a disabled output is skipped, and the consequents after it keep their own
/// hedges (fuzzylite's `Consequent::modify` hedges each enabled proposition by its own).
#[test]
fn consequents_after_a_disabled_output_keep_their_hedges() {
    let fll = "Engine: d
InputVariable: a
  range: 0 1
  term: x Triangle -1 0 1
OutputVariable: off
  enabled: false
  range: 0 1
  defuzzifier: WeightedAverage
  aggregation: none
  default: 7
  term: q Constant 1
OutputVariable: o
  range: 0 1
  defuzzifier: WeightedAverage TakagiSugeno
  aggregation: none
  default: -1
  term: z Constant 0.5
  term: w Constant 0.25
RuleBlock: r
  rule: if a is x then off is q and o is very z
  rule: if a is not x then o is w
";
    let e = Engine::new(fuzzy_core::io::fll::parse(fll).unwrap()).unwrap();
    // a = 0.5: x = 0.5, so z receives very 0.5 = 0.25 (not 0.5) and w receives 0.5.
    let out = e.eval(&[0.5]).unwrap();
    assert!(out[0].is_nan());
    close(out[1], (0.25 * 0.5 + 0.5 * 0.25) / (0.25 + 0.5));
}

#[test]
fn term_heights_as_fuzzylite() {
    let fll = "Engine: h
InputVariable: a
  range: 0 1
  term: lo Triangle -1 0 1 0.5
  term: hi Discrete 0 0 1 1 0.8
OutputVariable: o
  range: 0 1
  defuzzifier: Centroid 100
  default: nan
  term: x Triangle 0 0.25 0.5 0.5
  term: y Ramp 0.5 1 0.9
RuleBlock: r
  rule: if a is lo then o is x
  rule: if a is hi then o is y
";
    let spec = fuzzy_core::io::fll::parse(fll).unwrap();
    let lo = &spec.inputs[0].terms[0].function;
    assert!(
        matches!(lo, fuzzy_core::MembershipFunction::Scaled(Scaled { height, .. }) if *height == 0.5)
    );
    assert_eq!(lo.degree(0.0), 0.5);
    assert_eq!(spec.inputs[0].terms[1].function.degree(0.5), 0.4);
    let e = Engine::new(spec.clone()).unwrap();
    // a = 0.5: lo 0.25, hi 0.4. The set: min(0.25, 0.5 tri) and min(0.4, 0.9 ramp), summed on
    // fuzzylite's 100 midpoints, by hand.
    let (tri, ramp) = (
        |x: f64| {
            0.5 * if x <= 0.25 {
                x / 0.25
            } else {
                ((0.5 - x) / 0.25).max(0.0)
            }
        },
        |x: f64| 0.9 * ((x - 0.5) / 0.5).clamp(0.0, 1.0),
    );
    let (mut m0, mut m1) = (0.0, 0.0);
    for i in 0..100 {
        let x = (i as f64 + 0.5) / 100.0;
        let v = tri(x).min(0.25).max(ramp(x).min(0.4));
        m0 += v;
        m1 += v * x;
    }
    assert!((e.eval(&[0.5,]).unwrap()[0] - m1 / m0).abs() < 1e-12);
    // The exact centroid through the same scaled segments agrees with a fine grid.
    let mut exact = spec.clone();
    exact.outputs[0].defuzzifier = "centroid".parse().unwrap();
    let mut fine = spec.clone();
    fine.outputs[0].defuzzifier = "centroid-midpoint:100000".parse().unwrap();
    let (a, b) = (
        Engine::new(exact).unwrap().eval(&[0.5]).unwrap()[0],
        Engine::new(fine).unwrap().eval(&[0.5]).unwrap()[0],
    );
    assert!((a - b).abs() < 1e-8, "{a} vs {b}");
    // Through .fll and YAML, the same engine; .fis has no heights.
    let back = fuzzy_core::io::fll::parse(&fuzzy_core::io::fll::write(&spec).unwrap()).unwrap();
    assert_eq!(back.inputs, spec.inputs);
    let y = fuzzy_core::io::yaml::parse(&fuzzy_core::io::yaml::write(&spec).unwrap()).unwrap();
    assert_eq!(y.inputs, spec.inputs);
    assert!(fuzzy_core::io::fis::write(&spec).is_err());
}
