//! Property tests of the engine's invariants (proptest).

#![allow(clippy::unwrap_used, clippy::expect_used)]

mod common;
use common::*;
use fuzzy_core::shapes::*;
use fuzzy_core::{Engine, EngineSpec, io::yaml};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Any input near the universe gives an output inside the output range, in every mode.
    #[test]
    fn output_stays_in_range(e in -7f64..7.0, ec in -7f64..7.0) {
        for spec in MODES {
            let u = paper_engine(spec).eval(&[e, ec]).unwrap()[0];
            prop_assert!((-6.0..=6.0).contains(&u), "{spec} at ({e}, {ec}): {u}");
        }
    }

    /// With inputs clamped to their ranges, any finite input at all gives an output in range.
    /// (Used as given, an input far outside the universe has no membership left in any
    /// Gaussian and no rule fires: that is `Error::NoRuleFired`, as fuzzylite returns NaN.)
    #[test]
    fn clamped_engine_handles_any_finite_input(e in finite(), ec in finite()) {
        for spec in MODES {
            let u = clamped_paper_engine(spec).eval(&[e, ec]).unwrap()[0];
            prop_assert!((-6.0..=6.0).contains(&u), "{spec} at ({e}, {ec}): {u}");
        }
    }

    /// The exact centroid is the limit of the grid rules.
    #[test]
    fn exact_agrees_with_a_fine_grid(e in -7f64..7.0, ec in -7f64..7.0) {
        let exact = EXACT.with(|x| x.eval(&[e, ec]).unwrap()[0]);
        let fine = FINE.with(|x| x.eval(&[e, ec]).unwrap()[0]);
        prop_assert!((exact - fine).abs() < 1e-6, "({e}, {ec}): exact {exact}, trapezoid:100001 {fine}");
        let midpoint = MIDPOINT.with(|x| x.eval(&[e, ec]).unwrap()[0]);
        prop_assert!((exact - midpoint).abs() < 1e-6, "({e}, {ec}): exact {exact}, midpoint:100000 {midpoint}");
    }

    /// Writing a specification to YAML and reading it back gives the same engine.
    #[test]
    fn yaml_round_trip_preserves_the_engine(spec in random_spec()) {
        let text = yaml::write(&spec).unwrap();
        let back: EngineSpec = yaml::parse(&text).unwrap();
        prop_assert_eq!(&back, &spec);
        let (a, b) = (Engine::new(spec.clone()), Engine::new(back));
        match (a, b) {
            (Ok(a), Ok(b)) => {
                for x in [-1.0, 0.0, 0.3, 2.5] {
                    let inputs = vec![x; a.input_count()];
                    let (ra, rb) = (a.eval(&inputs), b.eval(&inputs));
                    prop_assert_eq!(format!("{ra:?}"), format!("{rb:?}"));
                }
            }
            (Err(a), Err(b)) => prop_assert_eq!(a, b),
            (a, b) => prop_assert!(false, "round trip changed validity: {:?} vs {:?}", a.is_ok(), b.is_ok()),
        }
    }

    /// Random engines, valid or not, never panic, whatever the input: NaN, infinities, 1e300.
    #[test]
    fn random_engines_never_panic(spec in random_spec(), xs in prop::collection::vec(any_input(), 3)) {
        if let Ok(engine) = Engine::new(spec) {
            let inputs: Vec<f64> = xs.iter().copied().cycle().take(engine.input_count()).collect();
            let mut s = engine.scratch();
            let mut out = vec![0.0; engine.output_count()];
            match engine.evaluate(&inputs, &mut out, &mut s) {
                Ok(()) => {
                    for (o, y) in out.iter().enumerate() {
                        let [lo, hi] = engine.output_range(o).unwrap();
                        let default = engine.spec().outputs[o].default;
                        prop_assert!((lo - 1e-9..=hi + 1e-9).contains(y) || default.is_some_and(|d| d == *y || d.is_nan() && y.is_nan()),
                            "output {o} = {y} outside [{lo}, {hi}] for {inputs:?}");
                    }
                }
                Err(e) => { let _ = e.to_string(); }
            }
        }
    }
}

const MODES: [&str; 9] = [
    "centroid",
    "centroid-midpoint:100",
    "centroid-trapezoid:101",
    "centroid-samples:101",
    "bisector-midpoint:200",
    "mom-midpoint:200",
    "som",
    "lom",
    "bisector",
];

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e3f64..1e3,
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        Just(1e300),
        Just(-1e300)
    ]
}

fn clamped_paper_engine(defuzzifier: &str) -> Engine {
    let mut spec = paper_engine(defuzzifier).spec().clone();
    for i in &mut spec.inputs {
        i.out_of_range = fuzzy_core::OutOfRange::Clamp;
    }
    Engine::new(spec).unwrap()
}

#[test]
fn far_out_inputs_used_as_given_fire_no_rule() {
    let err = paper_engine("centroid").eval(&[0.0, 860.0]).unwrap_err();
    assert!(
        matches!(err, fuzzy_core::Error::NoRuleFired { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("`U`"), "{err}");
}

thread_local! {
    static EXACT: Engine = paper_engine("centroid");
    static FINE: Engine = paper_engine("centroid-trapezoid:100001");
    static MIDPOINT: Engine = paper_engine("centroid-midpoint:100000");
}

fn any_input() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10f64..10.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => any::<f64>(),
    ]
}

/// Random specifications: every membership shape, norm and defuzzifier, text rules with
/// and/or/not/hedges/weights and rule tables, parameters that are sometimes invalid.
fn random_spec() -> impl Strategy<Value = EngineSpec> {
    use fuzzy_core::{MembershipFunction as M, SNorm, TNorm};
    let mf = prop_oneof![
        (-3f64..3.0, 0.05f64..2.0).prop_map(|(mean, sigma)| M::Gaussian(Gaussian { mean, sigma })),
        (-3f64..3.0, 0.05f64..2.0, -3f64..3.0, 0.05f64..2.0).prop_map(
            |(mean1, sigma1, mean2, sigma2)| M::Gaussian2(Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2
            })
        ),
        (-3f64..3.0, 0f64..2.0, 0f64..2.0).prop_map(|(a, d1, d2)| M::Triangle(Triangle {
            a,
            b: a + d1,
            c: a + d1 + d2 + 0.01
        })),
        (-3f64..3.0, 0f64..2.0, 0f64..2.0, 0f64..2.0).prop_map(|(a, d1, d2, d3)| M::Trapezoid(
            Trapezoid {
                a,
                b: a + d1,
                c: a + d1 + d2,
                d: a + d1 + d2 + d3
            }
        )),
        (0.1f64..2.0, 0.2f64..4.0, -3f64..3.0).prop_map(|(width, slope, center)| M::Bell(Bell {
            width,
            slope,
            center
        })),
        (-10f64..10.0, -3f64..3.0)
            .prop_map(|(slope, center)| M::Sigmoid(Sigmoid { slope, center })),
        (-10f64..10.0, -3f64..3.0, -10f64..10.0, -3f64..3.0).prop_map(
            |(slope1, center1, slope2, center2)| M::DiffSigmoid(DiffSigmoid {
                slope1,
                center1,
                slope2,
                center2
            })
        ),
        (-10f64..10.0, -3f64..3.0, -10f64..10.0, -3f64..3.0).prop_map(
            |(slope1, center1, slope2, center2)| M::ProdSigmoid(ProdSigmoid {
                slope1,
                center1,
                slope2,
                center2
            })
        ),
        (-3f64..3.0, 0.01f64..3.0).prop_map(|(start, w)| M::SShape(SShape {
            start,
            end: start + w
        })),
        (-3f64..3.0, 0.01f64..3.0).prop_map(|(start, w)| M::ZShape(ZShape {
            start,
            end: start + w
        })),
        (-3f64..3.0, 0.01f64..1.0, 0f64..1.0, 0.01f64..1.0).prop_map(|(a, d1, d2, d3)| {
            M::PiShape(PiShape {
                a,
                b: a + d1,
                c: a + d1 + d2,
                d: a + d1 + d2 + d3,
            })
        }),
        (-3f64..3.0, 0f64..3.0).prop_map(|(start, w)| M::Rectangle(Rectangle {
            start,
            end: start + w
        })),
        (0f64..1.0).prop_map(|value| M::Constant(Constant { value })),
        // Sometimes invalid.
        (-3f64..3.0, -1f64..0.0).prop_map(|(mean, sigma)| M::Gaussian(Gaussian { mean, sigma })),
    ];
    let terms = prop::collection::vec(mf, 1..5);
    let tnorm = prop::sample::select(TNorm::ALL.to_vec());
    let snorm = prop::sample::select(SNorm::ALL.to_vec());
    let defuzz = prop::sample::select(vec![
        "centroid",
        "centroid-midpoint:37",
        "centroid-trapezoid:41",
        "centroid-samples:23",
        "bisector-midpoint:50",
        "som-trapezoid:31",
        "mom-samples:29",
        "lom-midpoint:20",
        "bisector",
        "mom",
    ]);
    (
        prop::collection::vec(terms.clone(), 1..3),
        prop::collection::vec(
            (terms, snorm.clone(), defuzz, prop::option::of(-1f64..1.0)),
            1..3,
        ),
        (tnorm.clone(), snorm, tnorm),
        prop::collection::vec(
            (any::<u32>(), any::<u32>(), 0u8..6, 0u32..5, any::<bool>()),
            1..8,
        ),
        any::<bool>(),
    )
        .prop_map(
            |(inputs, outputs, (conjunction, disjunction, implication), rules, table)| {
                build_spec(
                    inputs,
                    outputs,
                    conjunction,
                    disjunction,
                    implication,
                    rules,
                    table,
                )
            },
        )
}

#[allow(clippy::type_complexity)]
fn build_spec(
    inputs: Vec<Vec<fuzzy_core::MembershipFunction>>,
    outputs: Vec<(
        Vec<fuzzy_core::MembershipFunction>,
        fuzzy_core::SNorm,
        &str,
        Option<f64>,
    )>,
    conjunction: fuzzy_core::TNorm,
    disjunction: fuzzy_core::SNorm,
    implication: fuzzy_core::TNorm,
    rules: Vec<(u32, u32, u8, u32, bool)>,
    table: bool,
) -> EngineSpec {
    use fuzzy_core::{InputSpec, OutputSpec, RuleBaseSpec, RuleTableSpec, TermSpec};
    let terms = |fs: &[fuzzy_core::MembershipFunction]| -> Vec<TermSpec> {
        fs.iter()
            .enumerate()
            .map(|(i, f)| TermSpec {
                name: format!("t{i}"),
                function: f.clone(),
            })
            .collect()
    };
    let ins: Vec<InputSpec> = inputs
        .iter()
        .enumerate()
        .map(|(i, fs)| InputSpec {
            name: format!("in{i}"),
            range: [-3.0, 3.0],
            out_of_range: if i % 2 == 0 {
                Default::default()
            } else {
                fuzzy_core::OutOfRange::Clamp
            },
            // Now and then a disabled input: its propositions are 0.
            enabled: i != 2,
            terms: terms(fs),
        })
        .collect();
    let outs: Vec<OutputSpec> = outputs
        .iter()
        .enumerate()
        .map(|(i, (fs, agg, d, default))| OutputSpec {
            inference: fuzzy_core::Inference::Automatic,
            name: format!("out{i}"),
            range: [-3.0, 3.0],
            aggregation: *agg,
            defuzzifier: d.parse().unwrap(),
            default: *default,
            lock_previous: false,
            lock_range: i % 2 == 1,
            enabled: true,
            terms: terms(fs),
        })
        .collect();
    let hedges = [
        "",
        "very ",
        "not ",
        "somewhat ",
        "extremely ",
        "seldom ",
        "any ",
    ];
    let mut text = Vec::new();
    for (a, b, shape, o, neg) in rules {
        let prop = |seed: u32| {
            let v = seed as usize % ins.len();
            let t = (seed as usize / 7) % ins[v].terms.len();
            format!(
                "in{v} is {}t{t}",
                hedges[(seed as usize / 3) % hedges.len()]
            )
        };
        let ant = match shape {
            0 => prop(a),
            1 => format!("{} and {}", prop(a), prop(b)),
            2 => format!("{} or {}", prop(a), prop(b)),
            3 => format!("not ({} or {})", prop(a), prop(b)),
            4 => format!("({} and {}) or {}", prop(a), prop(b), prop(a ^ b)),
            _ => format!("{} and in9 is t0", prop(a)), // unknown variable: invalid
        };
        let ov = o as usize % outs.len();
        let ot = (o as usize / 3) % outs[ov].terms.len();
        let w = if neg { " with 0.5" } else { "" };
        text.push(format!("if {ant} then out{ov} is t{ot}{w}"));
    }
    let mut tables = Vec::new();
    if table && ins.len() >= 2 {
        let (r, c) = (&ins[1], &ins[0]);
        let cells = (0..r.terms.len())
            .map(|i| {
                (0..c.terms.len())
                    .map(|j| {
                        if (i + j) % 3 == 2 {
                            "-".to_string()
                        } else {
                            format!("t{}", (i + j) % outs[0].terms.len())
                        }
                    })
                    .collect()
            })
            .collect();
        tables.push(RuleTableSpec {
            rows: "in1".into(),
            columns: "in0".into(),
            output: "out0".into(),
            row_terms: None,
            column_terms: None,
            cells,
        });
    }
    EngineSpec {
        semantics: fuzzy_core::Semantics::Exact,
        name: "random".into(),
        description: String::new(),
        inputs: ins,
        outputs: outs,
        rules: RuleBaseSpec {
            conjunction,
            disjunction,
            implication,
            firing_threshold: if table { 1e-6 } else { 0.0 },
            activation: Default::default(),
            text,
            tables,
        },
    }
}
