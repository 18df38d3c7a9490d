//! The engine's own tests: the walks against brute-force quadrature, the firing threshold on
//! both cut paths.

use super::defuzzify::ratio;
use super::*;
use crate::aggregate::equal_width::LOG_TINY;
use crate::aggregate::{Activated, AggregatedSet};
use crate::defuzz::Defuzzifier;
use crate::membership::MembershipFunction;
use crate::membership::shapes::*;
use crate::norm::{SNorm, TNorm};
use alloc::boxed::Box;
use alloc::format;
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use proptest::prelude::*;

impl Engine {
    /// The centroid of output 0 by adaptive quadrature alone (no envelope walk), for tests.
    fn centroid_by_quadrature(&self, inputs: &[f64]) -> Option<f64> {
        let mut s = self.scratch();
        let mut out = vec![0.0; self.outputs.len()];
        self.evaluate(inputs, &mut out, &mut s).ok()?;
        let nt = self.outputs[0].terms.len();
        let cuts: Vec<f64> = if self.outputs[0].set_reader().is_some_and(|r| r.lazy_cuts) {
            s.lcuts[..nt]
                .iter()
                .map(|&l| {
                    if l >= LOG_TINY {
                        crate::math::exp(l)
                    } else {
                        0.0
                    }
                })
                .collect()
        } else {
            s.cuts[..nt].to_vec()
        };
        let mut kinks = Vec::with_capacity(20_000);
        let o = &self.outputs[0];
        let set = AggregatedSet {
            terms: &o.terms,
            implication: self.implication,
            activated: Activated::PerTerm(&cuts),
            tolerance: 0.0,
        };
        let (m0, m1) = set.quadrature((o.lo, o.hi), &mut kinks, &mut s.quad, 4096);
        ratio(m1, m0)
    }
}

fn shapes(gauss: bool) -> impl Strategy<Value = MembershipFunction> {
    use MembershipFunction as M;
    let g = prop_oneof![
        (-4f64..4.0, 0.1f64..2.0).prop_map(|(mean, sigma)| M::Gaussian(Gaussian { mean, sigma })),
        (-4f64..4.0, 0.1f64..2.0, -4f64..4.0, 0.1f64..2.0).prop_map(
            |(mean1, sigma1, mean2, sigma2)| M::Gaussian2(Gaussian2 {
                mean1,
                sigma1,
                mean2,
                sigma2
            })
        ),
        (0.05f64..0.9).prop_map(|value| M::Constant(Constant { value })),
    ]
    .boxed();
    let l = prop_oneof![
        (-4f64..4.0, 0f64..3.0, 0f64..3.0).prop_map(|(a, d1, d2)| M::Triangle(Triangle {
            a,
            b: a + d1,
            c: a + d1 + d2 + 0.05
        })),
        (-4f64..4.0, 0f64..2.0, 0f64..2.0, 0f64..2.0).prop_map(|(a, d1, d2, d3)| {
            M::Trapezoid(Trapezoid {
                a,
                b: a + d1,
                c: a + d1 + d2,
                d: a + d1 + d2 + d3,
            })
        }),
        (-4f64..4.0, 0.1f64..3.0).prop_map(|(start, w)| M::Rectangle(Rectangle {
            start,
            end: start + w
        })),
        (0.05f64..0.9).prop_map(|value| M::Constant(Constant { value })),
    ]
    .boxed();
    let family = if gauss { g } else { l };
    // Now and then a term with a height (fuzzylite's), through the same walks.
    prop_oneof![
        3 => family.clone(),
        1 => (family, 0.2f64..1.0).prop_map(|(f, height)| M::Scaled(Scaled {
            height,
            function: Box::new(f),
        })),
    ]
    .boxed()
}

/// An engine whose cuts are the input memberships of `x`: rule k maps term k to term k.
fn engine(outs: &[MembershipFunction], implication: TNorm) -> Engine {
    engine_with(outs, implication, false)
}

/// With `pair`, every rule also asks `z is one` (a second Gaussian input), so that all rules
/// are pair rules and the cuts stay logs for the walk.
fn engine_with(outs: &[MembershipFunction], implication: TNorm, pair: bool) -> Engine {
    use crate::spec::*;
    let terms: Vec<TermSpec> = outs
        .iter()
        .enumerate()
        .map(|(i, f)| TermSpec {
            name: format!("t{i}"),
            function: f.clone(),
        })
        .collect();
    let ins: Vec<TermSpec> = (0..outs.len())
        .map(|i| TermSpec {
            name: format!("t{i}"),
            function: MembershipFunction::Gaussian(Gaussian {
                mean: i as f64 - 2.0,
                sigma: 0.7,
            }),
        })
        .collect();
    let and_z = if pair { " and z is one" } else { "" };
    let text = (0..outs.len())
        .map(|i| format!("if x is t{i}{and_z} then y is t{i}"))
        .collect();
    let mut inputs = vec![InputSpec {
        name: "x".into(),
        range: [-5.0, 5.0],
        out_of_range: OutOfRange::AsGiven,
        enabled: true,
        terms: ins,
    }];
    if pair {
        inputs.push(InputSpec {
            name: "z".into(),
            range: [-5.0, 5.0],
            out_of_range: OutOfRange::AsGiven,
            enabled: true,
            terms: vec![TermSpec {
                name: "one".into(),
                function: MembershipFunction::Gaussian(Gaussian {
                    mean: 0.0,
                    sigma: 1.5,
                }),
            }],
        });
    }
    Engine::new(EngineSpec {
        semantics: crate::spec::Semantics::Exact,
        name: "t".into(),
        description: String::new(),
        inputs,
        outputs: vec![OutputSpec {
            inference: crate::spec::Inference::Automatic,
            name: "y".into(),
            range: [-5.0, 5.0],
            aggregation: SNorm::Maximum,
            defuzzifier: Defuzzifier::EXACT_CENTROID,
            default: None,
            lock_previous: false,
            lock_range: false,
            enabled: true,
            terms,
        }],
        rules: RuleBaseSpec {
            conjunction: TNorm::Minimum,
            disjunction: SNorm::Maximum,
            implication,
            firing_threshold: 0.0,
            activation: Default::default(),
            text,
            tables: vec![],
        },
    })
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// The envelope walk (closed form between exact crossings) agrees with brute-force
    /// adaptive quadrature of max_k T(c_k, mu_k(x)), for both shape families and both
    /// implications.
    #[test]
    fn walk_matches_quadrature(
        outs in any::<bool>().prop_flat_map(|g| prop::collection::vec(shapes(g), 1..6)),
        product in any::<bool>(),
        x in -3f64..3.0,
    ) {
        let e = engine(&outs, if product { TNorm::Product } else { TNorm::Minimum });
        prop_assert!(e.outputs[0].set_reader().is_some_and(|r| r.segments.is_some()));
        let walked = e.eval(&[x]).unwrap()[0];
        let quad = e.centroid_by_quadrature(&[x]).unwrap();
        prop_assert!((walked - quad).abs() < 1e-9, "walk {walked} vs quadrature {quad}: {outs:?}, x = {x}");
    }

    /// The equal-width walk agrees with quadrature on uniform and non-uniform centres.
    #[test]
    fn equal_width_walk_matches_quadrature(
        means in prop::collection::vec(-5f64..5.0, 1..8),
        sigma in 0.2f64..2.0,
        x in -3f64..3.0,
    ) {
        let outs: Vec<MembershipFunction> = means.iter().map(|&mean| MembershipFunction::Gaussian(Gaussian { mean, sigma })).collect();
        let e = engine(&outs, TNorm::Minimum);
        prop_assert!(e.outputs[0].set_reader().is_some_and(|r| r.equal_width.is_some()));
        let walked = e.eval(&[x]).unwrap()[0];
        let quad = e.centroid_by_quadrature(&[x]).unwrap();
        prop_assert!((walked - quad).abs() < 1e-9, "walk {walked} vs quadrature {quad}: {means:?}, sigma {sigma}, x = {x}");
    }

    /// The same with pair rules, whose cuts reach the walk as logs and are exponentiated
    /// only where a piece needs them; `z` moves every cut below 1.
    #[test]
    fn equal_width_walk_from_logs_matches_quadrature(
        means in prop::collection::vec(-5f64..5.0, 1..8),
        sigma in 0.2f64..2.0,
        x in -3f64..3.0,
        z in -4f64..4.0,
    ) {
        let outs: Vec<MembershipFunction> = means.iter().map(|&mean| MembershipFunction::Gaussian(Gaussian { mean, sigma })).collect();
        let e = engine_with(&outs, TNorm::Minimum, true);
        prop_assert!(e.outputs[0].set_reader().is_some_and(|r| r.lazy_cuts));
        let walked = e.eval(&[x, z]).unwrap()[0];
        let quad = e.centroid_by_quadrature(&[x, z]).unwrap();
        prop_assert!((walked - quad).abs() < 1e-9, "walk {walked} vs quadrature {quad}: {means:?}, sigma {sigma}, x = {x}, z = {z}");
    }
}

fn assert_send_sync<T: Send + Sync>() {}

/// A rule fires when its activation equals the firing threshold and not when it is one
/// ulp below it, whether the cuts stay logs (midpoint) or are exponentiated (trapezoid).
#[test]
fn the_firing_threshold_is_exact_on_both_cut_paths() {
    let yaml = |threshold: f64, defuzzifier: &str| {
        format!(
            "name: t
inputs:
  - {{ name: a, range: [-3, 3], terms: [{{ name: A, type: gaussian, mean: 0, sigma: 0.7 }}] }}
  - {{ name: b, range: [-3, 3], terms: [{{ name: B, type: gaussian, mean: 0, sigma: 0.7 }}] }}
outputs:
  - name: y
    range: [-3, 3]
    defuzzifier: {defuzzifier}
    terms:
      - {{ name: L, type: gaussian, mean: -1, sigma: 0.5 }}
      - {{ name: R, type: gaussian, mean: 1, sigma: 0.5 }}
rules:
  firing_threshold: {threshold:e}
  text: [\"if a is A and b is B then y is R\"]
"
        )
    };
    let a = 1.3;
    let t = (a - 0.0) * (1.0 / 0.7);
    let activation = crate::math::exp(-0.5 * t * t);
    for defuzzifier in ["centroid-midpoint:100", "centroid-trapezoid:101"] {
        let at = Engine::from_yaml_str(&yaml(activation, defuzzifier)).unwrap();
        assert!(
            at.outputs[0].set_reader().is_some_and(|r| r.lazy_cuts)
                == defuzzifier.contains("midpoint")
        );
        assert!(
            at.eval(&[a, 0.0]).is_ok(),
            "{defuzzifier}: fires at the threshold"
        );
        let above = f64::from_bits(activation.to_bits() + 1);
        let over = Engine::from_yaml_str(&yaml(above, defuzzifier)).unwrap();
        assert!(
            matches!(over.eval(&[a, 0.0]), Err(Error::NoRuleFired { .. })),
            "{defuzzifier}: does not fire one ulp below the threshold"
        );
    }
}

#[test]
fn engine_and_scratch_are_send_and_sync() {
    assert_send_sync::<Engine>();
    assert_send_sync::<Scratch>();
}
