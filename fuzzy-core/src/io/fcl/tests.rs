use super::*;
use crate::Engine;

const FUZZYLITE: &str = "//Code automatically generated with fuzzylite 6.0.

FUNCTION_BLOCK tipper

VAR_INPUT
  service: REAL;
END_VAR

VAR_OUTPUT
  tip: REAL;
END_VAR

FUZZIFY service
  RANGE := (0.000 .. 10.000);
  TERM poor := Gaussian 0.000 1.500;
  TERM good := Gaussian 5.000 1.500;
END_FUZZIFY

DEFUZZIFY tip
  RANGE := (0.000 .. 30.000);
  TERM cheap := Triangle 0.000 5.000 10.000;
  TERM generous := (20, 0) (25, 1) (30, 0);
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
END_DEFUZZIFY

RULEBLOCK
  AND : MIN;
  OR : MAX;
  ACT : MIN;
  RULE 1 : if service is poor then tip is cheap
  RULE 2 : if service is good then tip is generous
END_RULEBLOCK

END_FUNCTION_BLOCK
";

const JFUZZYLOGIC: &str = "/* the same, as jFuzzyLogic writes it */
FUNCTION_BLOCK tipper
VAR_INPUT
  service : REAL;
END_VAR
VAR_OUTPUT
  tip : REAL;
END_VAR
FUZZIFY service
  RANGE := (0 .. 10);
  TERM poor := GAUSS 0 1.5;
  TERM good := gauss 5 1.5;
END_FUZZIFY
DEFUZZIFY tip
  TERM cheap := TRIAN 0 5 10;
  TERM generous := (20, 0) (25, 1) (30, 0);
  METHOD : COG;
  DEFAULT := NC;
END_DEFUZZIFY
RULEBLOCK No1
  AND : MIN;
  ACCU : MAX;
  RULE 1 : IF service IS poor THEN tip IS cheap;
  RULE 2 : IF service IS good THEN tip IS generous;
END_RULEBLOCK
END_FUNCTION_BLOCK
";

#[test]
fn the_dialects_are_told_apart() {
    assert_eq!(read::Dialect::of(FUZZYLITE), read::Dialect::Fuzzylite);
    assert_eq!(read::Dialect::of(JFUZZYLOGIC), read::Dialect::JFuzzyLogic);
}

#[test]
fn both_dialects_read_the_same_engine() {
    let a = parse(FUZZYLITE).unwrap();
    let b = parse(JFUZZYLOGIC).unwrap();
    assert_eq!(a.inputs, b.inputs);
    assert_eq!(a.outputs[0].terms, b.outputs[0].terms);
    // jFuzzyLogic's range is estimated from the terms; `NC` keeps the previous value.
    assert_eq!(b.outputs[0].range, [0.0, 30.0]);
    assert!(b.outputs[0].lock_previous);
    assert_eq!(
        a.rules.disjunction, b.rules.disjunction,
        "OR is AND's De Morgan partner"
    );
    let (ea, eb) = (Engine::new(a).unwrap(), Engine::new(b).unwrap());
    assert_eq!(ea.eval(&[2.0]).unwrap(), eb.eval(&[2.0]).unwrap());
}

#[test]
fn writing_reads_back_the_same_engine() {
    let a = parse(FUZZYLITE).unwrap();
    let back = parse(&write(&a).unwrap()).unwrap();
    // (Debug, where NaN equals NaN.)
    assert_eq!(format!("{back:?}"), format!("{a:?}"));
}

#[test]
fn what_fcl_cannot_say_is_refused_with_its_name() {
    let mut a = parse(FUZZYLITE).unwrap();
    a.inputs[0].name = "service level".into();
    let e = write(&a).unwrap_err().to_string();
    assert!(e.contains("service level"), "{e}");
    let e = parse(&FUZZYLITE.replace("  ACCU : MAX;\n", ""))
        .unwrap_err()
        .to_string();
    assert!(e.contains("no ACCU"), "{e}");
    let e = parse(&FUZZYLITE.replace("tip is cheap", "tip is"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 32, column 3"), "{e}");
}
