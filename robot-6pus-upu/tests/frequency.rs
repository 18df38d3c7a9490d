//! The force loop in the frequency domain: the plant measured on the simulation passes 1:1 at
//! low frequencies (u_F adds to the thrust command), its loop with the Table 3 PI has the
//! margins a stable loop has, and the proportional gain at which the measured loop turns
//! unstable is the simulation's own limit, within 15 %.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use robot_6pus_upu::config::Config;
use robot_6pus_upu::frequency;

#[test]
fn the_measured_loop_predicts_the_simulated_stability_limit() {
    let cfg = Config::default_config().unwrap();
    let r = frequency::analyse(&cfg, 16, 2).unwrap();
    let low = r.plant[0];
    assert!(
        (low.re - 1.0).abs() < 0.05 && low.im.abs() < 0.05,
        "{low:?}"
    );
    // The Nyquist point is real.
    let top = r.plant.last().unwrap();
    assert!(top.im.abs() < 1e-9 * top.re.abs(), "{top:?}");
    assert!(
        r.gain_margin_db.unwrap() > 6.0 && r.phase_margin_deg.unwrap() > 45.0,
        "{r:?}"
    );
    assert!(r.sensitivity_peak_db < 6.0);
    let (p, s) = (r.predicted_kp_limit.unwrap(), r.simulated_kp_limit.unwrap());
    assert!((p - s).abs() <= 0.15 * s, "predicted {p}, simulated {s}");
    // The plant identified as a sampled state-space model: fuzzy-pi's sampled-loop analysis
    // (closed-loop eigenvalues) finds the same limit as the Nyquist criterion on the
    // measurement, and so the simulated one within 15 %.
    let m = r.loop_model.as_ref().unwrap();
    assert!(
        m.fit_max_relative_error < 0.05 && m.pole_radius < 1.0,
        "{m:?}"
    );
    let e = m.kp_limit.unwrap();
    assert!((e - p).abs() <= 0.02 * p, "eigenvalues {e}, Nyquist {p}");
    assert!((e - s).abs() <= 0.15 * s, "eigenvalues {e}, simulated {s}");
    assert!(m.region.len() >= 5);
    // Each law's loop, and the region's edge for several K_I.
    assert_eq!(r.laws.len(), 4);
    // The positional fuzzy PI's default gains keep a gain margin (its derivative path is what
    // limits it).
    let (_, pos) = r
        .laws
        .iter()
        .find(|(name, _)| name == "fuzzy_pi_positional")
        .unwrap();
    assert!(
        pos.law.kd > 0.0 && pos.gain_margin_db.unwrap() > 6.0,
        "{pos:?}"
    );
    assert!(r.region.len() >= 5 && r.region.iter().all(|[_, kp]| *kp > 0.0));
}
