//! Every combination of an output's term shape, defuzzifier, inference, aggregation and
//! implication, and of the activation methods, under every semantics: the engine is either
//! built, and then evaluates without panicking to a number, NaN or the default, or refused by
//! `Engine::new` with an error that names what it refuses (the shape, the method, the
//! semantics or the kind of term). That each built combination gives the anchors' numbers is
//! the work of the conformance scoreboards (`fuzzylite_debian.rs`, `random_fll.rs`,
//! `octave_toolkit.rs`, `wild.rs`), which draw from the same vocabulary.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_core::shapes::*;
use fuzzy_core::{
    Activation, Defuzzifier, Engine, EngineSpec, Inference, InputSpec, Integration,
    MembershipFunction as M, Method, OutOfRange, OutputSpec, RuleBaseSpec, SNorm, Semantics, TNorm,
    TermSpec,
};

/// Two terms of every shape on `[0, 10]`.
fn shapes() -> Vec<(M, M)> {
    vec![
        (
            M::Gaussian(Gaussian {
                mean: 2.0,
                sigma: 1.5,
            }),
            M::Gaussian(Gaussian {
                mean: 8.0,
                sigma: 1.5,
            }),
        ),
        (
            M::Gaussian2(Gaussian2 {
                mean1: 1.0,
                sigma1: 1.0,
                mean2: 3.0,
                sigma2: 1.0,
            }),
            M::Gaussian2(Gaussian2 {
                mean1: 6.0,
                sigma1: 1.0,
                mean2: 8.0,
                sigma2: 1.0,
            }),
        ),
        (
            M::Triangle(Triangle {
                a: 0.0,
                b: 2.5,
                c: 5.0,
            }),
            M::Triangle(Triangle {
                a: 5.0,
                b: 7.5,
                c: 10.0,
            }),
        ),
        (
            M::Trapezoid(Trapezoid {
                a: 0.0,
                b: 1.0,
                c: 3.0,
                d: 5.0,
            }),
            M::Trapezoid(Trapezoid {
                a: 5.0,
                b: 7.0,
                c: 9.0,
                d: 10.0,
            }),
        ),
        (
            M::Bell(Bell {
                width: 2.0,
                slope: 2.0,
                center: 2.0,
            }),
            M::Bell(Bell {
                width: 2.0,
                slope: 2.5,
                center: 8.0,
            }),
        ),
        (
            M::Sigmoid(Sigmoid {
                slope: -2.0,
                center: 3.0,
            }),
            M::Sigmoid(Sigmoid {
                slope: 2.0,
                center: 7.0,
            }),
        ),
        (
            M::DiffSigmoid(DiffSigmoid {
                slope1: 3.0,
                center1: 1.0,
                slope2: 3.0,
                center2: 4.0,
            }),
            M::DiffSigmoid(DiffSigmoid {
                slope1: 3.0,
                center1: 6.0,
                slope2: 3.0,
                center2: 9.0,
            }),
        ),
        (
            M::ProdSigmoid(ProdSigmoid {
                slope1: 3.0,
                center1: 1.0,
                slope2: -3.0,
                center2: 4.0,
            }),
            M::ProdSigmoid(ProdSigmoid {
                slope1: 3.0,
                center1: 6.0,
                slope2: -3.0,
                center2: 9.0,
            }),
        ),
        (
            M::SShape(SShape {
                start: 4.0,
                end: 9.0,
            }),
            M::SShape(SShape {
                start: 1.0,
                end: 6.0,
            }),
        ),
        (
            M::ZShape(ZShape {
                start: 1.0,
                end: 6.0,
            }),
            M::ZShape(ZShape {
                start: 4.0,
                end: 9.0,
            }),
        ),
        (
            M::PiShape(PiShape {
                a: 0.0,
                b: 1.0,
                c: 3.0,
                d: 5.0,
            }),
            M::PiShape(PiShape {
                a: 5.0,
                b: 7.0,
                c: 8.0,
                d: 10.0,
            }),
        ),
        (
            M::Rectangle(Rectangle {
                start: 0.0,
                end: 4.0,
            }),
            M::Rectangle(Rectangle {
                start: 6.0,
                end: 10.0,
            }),
        ),
        (
            M::Constant(Constant { value: 2.0 }),
            M::Constant(Constant { value: 8.0 }),
        ),
        (
            M::Ramp(Ramp {
                start: 5.0,
                end: 0.0,
            }),
            M::Ramp(Ramp {
                start: 5.0,
                end: 10.0,
            }),
        ),
        (
            M::Concave(Concave {
                inflection: 0.0,
                end: 5.0,
            }),
            M::Concave(Concave {
                inflection: 10.0,
                end: 5.0,
            }),
        ),
        (
            M::Cosine(Cosine {
                center: 2.0,
                width: 4.0,
            }),
            M::Cosine(Cosine {
                center: 8.0,
                width: 4.0,
            }),
        ),
        (
            M::Spike(Spike {
                center: 2.0,
                width: 4.0,
            }),
            M::Spike(Spike {
                center: 8.0,
                width: 4.0,
            }),
        ),
        (
            M::Discrete(Discrete {
                points: vec![[0.0, 0.0], [2.0, 1.0], [5.0, 0.0]],
            }),
            M::Discrete(Discrete {
                points: vec![[5.0, 0.0], [8.0, 1.0], [10.0, 0.0]],
            }),
        ),
        (
            M::Linear(Linear {
                coefficients: vec![0.5, 1.0],
            }),
            M::Linear(Linear {
                coefficients: vec![-0.5, 9.0],
            }),
        ),
        (
            M::Function(Function {
                expression: "x + 1".into(),
            }),
            M::Function(Function {
                expression: "in + 2".into(),
            }),
        ),
        (
            M::Scaled(Scaled {
                height: 0.5,
                function: Box::new(M::Triangle(Triangle {
                    a: 0.0,
                    b: 2.5,
                    c: 5.0,
                })),
            }),
            M::Scaled(Scaled {
                height: 0.8,
                function: Box::new(M::Triangle(Triangle {
                    a: 5.0,
                    b: 7.5,
                    c: 10.0,
                })),
            }),
        ),
    ]
}

fn engine_spec(
    (a, b): (M, M),
    defuzzifier: Defuzzifier,
    inference: Inference,
    (aggregation, implication): (SNorm, TNorm),
    activation: Activation,
) -> EngineSpec {
    let tri = |a, b, c| M::Triangle(Triangle { a, b, c });
    EngineSpec {
        name: "combination".into(),
        description: String::new(),
        semantics: Semantics::Exact,
        inputs: vec![InputSpec {
            name: "in".into(),
            range: [0.0, 10.0],
            out_of_range: OutOfRange::AsGiven,
            enabled: true,
            terms: vec![
                TermSpec {
                    name: "lo".into(),
                    function: tri(-1.0, 0.0, 6.0),
                },
                TermSpec {
                    name: "hi".into(),
                    function: tri(4.0, 10.0, 11.0),
                },
            ],
        }],
        outputs: vec![OutputSpec {
            name: "out".into(),
            range: [0.0, 10.0],
            aggregation,
            defuzzifier,
            inference,
            default: None,
            lock_previous: false,
            lock_range: false,
            enabled: true,
            terms: vec![
                TermSpec {
                    name: "a".into(),
                    function: a,
                },
                TermSpec {
                    name: "b".into(),
                    function: b,
                },
            ],
        }],
        rules: RuleBaseSpec {
            conjunction: TNorm::Minimum,
            disjunction: SNorm::Maximum,
            implication,
            firing_threshold: 0.0,
            activation,
            text: vec![
                "if in is lo then out is a".into(),
                "if in is hi then out is b".into(),
                "if in is very lo and in is not hi then out is a with 0.5".into(),
            ],
            tables: Vec::new(),
        },
    }
}

/// Builds, and evaluates if built; panics with the combination if a refusal names nothing.
fn try_one(mut spec: EngineSpec, semantics: Semantics, built: &mut usize, refused: &mut usize) {
    spec.use_semantics(semantics);
    let what = format!(
        "{} {} {:?} {:?} {:?} {} under {}",
        spec.outputs[0].terms[0].function.kind(),
        spec.outputs[0].defuzzifier,
        spec.outputs[0].inference,
        spec.outputs[0].aggregation,
        spec.rules.implication,
        spec.rules.activation,
        semantics.name()
    );
    let kind = spec.outputs[0].terms[0].function.kind();
    let method = spec.outputs[0].defuzzifier.method.name();
    match Engine::new(spec) {
        Ok(engine) => {
            *built += 1;
            let mut scratch = engine.scratch();
            let mut out = [0.0];
            for x in [0.0, 2.5, 5.0, 7.5, 10.0, -3.0, 13.0] {
                match engine.evaluate(&[x], &mut out, &mut scratch) {
                    Ok(()) => assert!(
                        !out[0].is_infinite() || semantics.is_fuzzylite(),
                        "{what} at {x}: {}",
                        out[0]
                    ),
                    Err(e) => assert!(
                        e.to_string().contains("no rule fired"),
                        "{what} at {x}: {e}"
                    ),
                }
            }
        }
        Err(e) => {
            *refused += 1;
            let m = e.to_string();
            let named = [
                kind,
                method,
                semantics.name(),
                "Takagi-Sugeno",
                "monotonic",
                "Tsukamoto",
                "grid",
            ]
            .iter()
            .any(|w| m.contains(w));
            assert!(named, "{what}: the refusal names nothing: {m}");
        }
    }
}

#[test]
fn every_combination_is_built_or_refused_by_name() {
    let (mut built, mut refused) = (0, 0);
    let methods = Method::ALL;
    for semantics in Semantics::ALL {
        for pair in shapes() {
            for method in methods {
                let integrations = if method.is_weighted() {
                    vec![Integration::Exact]
                } else {
                    vec![Integration::Exact, Integration::Midpoint { cells: 100 }]
                };
                for integration in integrations {
                    for inference in [
                        Inference::Automatic,
                        Inference::TakagiSugeno,
                        Inference::Tsukamoto,
                    ] {
                        if !method.is_weighted() && inference != Inference::Automatic {
                            continue;
                        }
                        let spec = engine_spec(
                            pair.clone(),
                            Defuzzifier {
                                method,
                                integration,
                            },
                            inference,
                            (SNorm::Maximum, TNorm::Minimum),
                            Activation::General,
                        );
                        try_one(spec, semantics, &mut built, &mut refused);
                    }
                }
            }
        }
        // Every aggregation and implication, with triangles and Gaussians, on a grid and exactly.
        for pair in shapes().into_iter().take(3) {
            for aggregation in SNorm::ALL {
                for implication in TNorm::ALL {
                    for integration in [Integration::Exact, Integration::Midpoint { cells: 100 }] {
                        let spec = engine_spec(
                            pair.clone(),
                            Defuzzifier {
                                method: Method::Centroid,
                                integration,
                            },
                            Inference::Automatic,
                            (aggregation, implication),
                            Activation::General,
                        );
                        try_one(spec, semantics, &mut built, &mut refused);
                    }
                }
            }
        }
        for activation in [
            "general",
            "proportional",
            "threshold >= 0.5",
            "first 1 0",
            "last 2 0.1",
            "highest 1",
            "lowest 2",
        ] {
            let spec = engine_spec(
                shapes().remove(2),
                Defuzzifier {
                    method: Method::Centroid,
                    integration: Integration::Midpoint { cells: 100 },
                },
                Inference::Automatic,
                (SNorm::Maximum, TNorm::Minimum),
                activation.parse().unwrap(),
            );
            try_one(spec, semantics, &mut built, &mut refused);
        }
    }
    println!("{built} combinations built, {refused} refused by name");
    assert!(
        built > 1000 && refused > 100,
        "{built} built, {refused} refused"
    );
}

/// MATLAB's and Octave's `NOT` on a Mamdani consequent complements the output term: the rule
/// `then out is not b` gives what a `hedged` term `[not] b` gives, and fuzzylite's reading (the
/// activation's complement) gives another number.
#[test]
fn a_negated_mamdani_consequent_complements_the_term_under_matlab() {
    let with_terms = |extra: &str, rule: &str| {
        format!(
            "name: t\nsemantics: matlab\ninputs:\n  - name: in\n    range: [0, 10]\n    terms:\n      - {{ name: lo, type: triangle, a: 0, b: 2, c: 8 }}\noutputs:\n  - name: out\n    range: [0, 10]\n    defuzzifier: centroid-samples:101\n    terms:\n      - {{ name: b, type: triangle, a: 0, b: 2, c: 6 }}\n{extra}rules:\n  text:\n    - {rule}\n"
        )
    };
    let negated = Engine::from_yaml_str(&with_terms("", "if in is lo then out is not b")).unwrap();
    let explicit = Engine::from_yaml_str(&with_terms(
        "      - { name: c, type: hedged, hedges: [not], function: { type: triangle, a: 0, b: 2, c: 6 } }\n",
        "if in is lo then out is c",
    ))
    .unwrap();
    for x in [1.0, 3.0, 5.0] {
        assert_eq!(
            negated.eval(&[x]).unwrap(),
            explicit.eval(&[x]).unwrap(),
            "at {x}"
        );
    }
    let mut spec = negated.spec().clone();
    spec.use_semantics(Semantics::Fuzzylite);
    let fl = Engine::new(spec).unwrap();
    assert_ne!(fl.eval(&[3.0]).unwrap(), negated.eval(&[3.0]).unwrap());
}
