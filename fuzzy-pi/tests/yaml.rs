//! Controllers from YAML, presets, and the continuous PI loop against simulation.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use fuzzy_pi::stability::{self, LoopForm, Time};
use fuzzy_pi::{Controller, Form, FuzzyPi, FuzzyPiConfig, PidGains, StateSpace};
use nalgebra::DVector;

const CONTROLLER: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/controllers/paper_fuzzy_pi.yaml"
);

#[test]
fn shipped_controller_file_is_the_table3_preset() {
    let c = FuzzyPi::from_yaml_file(CONTROLLER).unwrap();
    assert_eq!(*c.config(), FuzzyPiConfig::paper_table3(0.001));
    let mut d = c.clone();
    assert!((d.update(1.0, 0.0).unwrap() - 0.208_745_364_678_801_9).abs() < 1e-12);
}

#[test]
fn yaml_errors_say_where() {
    let err = FuzzyPi::from_yaml_str("engine: x.yaml\nk_e: 0.1\nk_ec: 0.17\nts: 0.001\nform: { incremental: { k_du: 0.75 } }\nkdu: 1\n", None).unwrap_err();
    assert!(err.to_string().contains("kdu"), "{err}");
    let err = FuzzyPi::from_yaml_str(
        "k_e: 0.1\nk_ec: 0.17\nts: 0.001\nform: { incremental: { k_du: 0.75 } }\n",
        None,
    )
    .unwrap_err();
    assert!(err.to_string().contains("exactly one of `engine`"), "{err}");
    let text = std::fs::read_to_string(CONTROLLER)
        .unwrap()
        .replace("ts: 0.001", "ts: -1");
    let err = FuzzyPi::from_yaml_str(&text, std::path::Path::new(CONTROLLER).parent()).unwrap_err();
    assert_eq!(err.to_string(), "ts: must be finite and > 0, got -1");
}

#[test]
fn positional_form_and_presets() {
    let mut c = FuzzyPi::from_yaml_file(CONTROLLER).unwrap();
    let mut cfg = *c.config();
    cfg.form = Form::Positional {
        k_fp: 0.65,
        k_fi: 5.7,
    };
    c = FuzzyPi::new(c.engine().clone(), cfg).unwrap();
    let u = c.update(1.0, 0.0).unwrap();
    let f = c.last_fuzzy_output();
    assert!((u - (0.65 * f + 5.7 * f * 0.001)).abs() < 1e-15);
    assert_eq!(
        PidGains::PAPER_TABLE3_FORCE_PI,
        PidGains {
            kp: 0.65,
            ki: 5.7,
            kd: 0.0
        }
    );
    assert!(
        FuzzyPi::new(
            c.engine().clone(),
            FuzzyPiConfig {
                ts: f64::NAN,
                ..cfg
            }
        )
        .is_err()
    );
}

#[test]
fn continuous_pi_loop_matches_simulation() {
    // x' = A x + B u, u' = K1 e + K2 e', e = -C x: simulate with the algebraic e' = -C x'.
    let p = StateSpace::from_rows(
        &[vec![0.0, 1.0], vec![-2.0, -0.5]],
        &[0.0, 1.0],
        &[1.0, 0.2],
    )
    .unwrap();
    let (k1, k2) = (1.5, 0.7);
    let phi = stability::closed_loop(&p, k1, k2, LoopForm::Pi, Time::Continuous).unwrap();
    let mut z = DVector::from_vec(vec![1.0, -0.5, 0.2]);
    let z0 = z.clone();
    let h = 1e-4;
    let f = |z: &DVector<f64>| {
        let x = z.rows(0, 2).into_owned();
        let u = z[2];
        let xd = &p.a * &x + &p.b * u;
        let e = -(&p.c * &x)[(0, 0)];
        let ed = -(&p.c * &xd)[(0, 0)];
        DVector::from_vec(vec![xd[0], xd[1], k1 * e + k2 * ed])
    };
    for _ in 0..10_000 {
        let a = f(&z);
        let b = f(&(&z + &a * (h / 2.0)));
        let c = f(&(&z + &b * (h / 2.0)));
        let d = f(&(&z + &c * h));
        z += (a + b * 2.0 + c * 2.0 + d) * (h / 6.0);
    }
    let exact = (&phi * 1.0).exp() * z0;
    assert!((z - exact).norm() < 1e-10);
}

#[test]
fn undefined_paper_loop_is_an_error() {
    let p = StateSpace::from_rows(&[vec![-1.0]], &[2.0], &[0.5]).unwrap(); // C B = 1
    let err = stability::closed_loop(&p, 1.0, -1.0, LoopForm::Paper, Time::Continuous).unwrap_err();
    assert!(err.to_string().contains("1 + K2 C B = 0"), "{err}");
}
