//! The checks of MODEL.md section 11 on the kinematics and dynamics.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use nalgebra::Vector3;
use proptest::prelude::*;
use robot_6pus_upu::Error;
use robot_6pus_upu::model::dynamics::{self, Dynamics, Generalised};
use robot_6pus_upu::model::kinematics::{self, Kinematics, Pose, Sliders};
use robot_6pus_upu::params::RobotParams;

fn model() -> (RobotParams, Kinematics, Dynamics) {
    let p = RobotParams::default_model().unwrap();
    let k = Kinematics::new(&p);
    let d = Dynamics::new(&p);
    (p, k, d)
}

#[test]
fn home_values_match_the_model() {
    let (p, k, _) = model();
    let s = k.state(&kinematics::home(&p)).unwrap();
    for i in 0..6 {
        assert!((s.rho[i] - 0.4297).abs() < 5e-5, "rho_{i} = {}", s.rho[i]);
        assert!((s.u[i].z - 0.767).abs() < 5e-4, "u_z = {}", s.u[i].z);
        assert!(
            (s.j[(i, 2)] - 1.0).abs() < 1e-12,
            "z column of J_rho is 1 at home"
        );
    }
    let sv = s.j.svd(false, false).singular_values;
    let mut sv: Vec<f64> = sv.iter().copied().collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    for (got, want) in sv.iter().zip([2.449, 1.466, 1.466, 0.475, 0.475]) {
        assert!((got - want).abs() < 1e-3, "singular values {sv:?}");
    }
    assert!((Kinematics::condition(&s.j) - 5.2).abs() < 0.05);
    let j5 = s.j.fixed_rows::<5>(0).into_owned();
    let sv5 = j5.svd(false, false).singular_values;
    assert!(
        (sv5.max() / sv5.min() - 8.6).abs() < 0.1,
        "cond of the 5 x 5 block: {}",
        sv5.max() / sv5.min()
    );
}

#[test]
fn static_balance_at_home() {
    let (p, k, d) = model();
    let q = kinematics::home(&p);
    let s = k.state(&q).unwrap();
    let mm = d.model(&s, &Pose::zeros(), &Sliders::zeros(), &Vector3::zeros());
    let weight = 89.0 * 9.81 + 6.0 * 9.5 * 9.81;
    assert!(
        (mm.n - Generalised::from([0.0, 0.0, weight, 0.0, 0.0])).amax() < 1e-9,
        "F' = {}",
        mm.n
    );
    assert!((weight - 1432.3).abs() < 0.05);
    let f = dynamics::static_thrusts(&k, &d, &q).unwrap();
    for i in 0..6 {
        assert!((f[i] - 238.7).abs() < 0.05, "thrust {i} = {}", f[i]);
    }
    assert!(dynamics::internal_force(&s, &f) < 1e-9);
    // Applying these thrusts statically leaves the platform at rest: J^T f - n = 0.
    assert!((s.j.transpose() * f - mm.n).amax() < 1e-9);
}

fn pose() -> impl Strategy<Value = Pose> {
    (
        -0.12f64..0.12,
        -0.12f64..0.12,
        0.88f64..0.97,
        -0.08f64..0.08,
        -0.08f64..0.08,
    )
        .prop_map(|(x, y, z, a, b)| Pose::from([x, y, z, a, b]))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 100, ..ProptestConfig::default() })]

    /// J_rho against a central finite difference of the inverse kinematics.
    #[test]
    fn jacobian_matches_finite_differences(q in pose()) {
        let (_, k, _) = model();
        let s = k.state(&q).unwrap();
        let h = 1e-6;
        for c in 0..5 {
            let mut dq = Pose::zeros();
            dq[c] = h;
            let fd = (k.sliders(&(q + dq)).unwrap() - k.sliders(&(q - dq)).unwrap()) / (2.0 * h);
            prop_assert!((fd - s.j.column(c)).amax() < 1e-8, "column {c}: {} vs {}", fd, s.j.column(c));
        }
    }

    /// J_omega against the finite-difference rotation rate R' R^T.
    #[test]
    fn angular_velocity_matches_rotation_rate(q in pose(), qd in pose()) {
        let h = 1e-6;
        let rdot = (Kinematics::rotation(&(q + qd * h)) - Kinematics::rotation(&(q - qd * h))) / (2.0 * h);
        let w = rdot * Kinematics::rotation(&q).transpose();
        let w = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        let jw = Kinematics::angular_jacobian(&q) * qd;
        prop_assert!((w - jw).amax() < 1e-8, "{w} vs {jw}");
    }

    /// G f* = F', and f* is the brute-force minimum along the null space of G.
    #[test]
    fn min_norm_is_the_null_space_minimum(q in pose(), fp in prop::collection::vec(-500f64..2000.0, 5)) {
        let (_, k, _) = model();
        let s = k.state(&q).unwrap();
        let fprime = Generalised::from_column_slice(&fp);
        let f = dynamics::min_norm(&s, &fprime, &[1.0; 6]).unwrap();
        prop_assert!((s.j.transpose() * f - fprime).amax() < 1e-9 * (1.0 + fprime.amax()));
        // Brute force, independent of the formula: a particular solution with f_6 = 0, the null
        // direction n = [n5; 1] of G, and the minimum of |f_p + t n|^2 over t.
        let g = s.j.transpose();
        let g5 = g.fixed_columns::<5>(0).into_owned();
        let g6 = g.column(5).into_owned();
        let f5 = g5.lu().solve(&fprime).unwrap();
        let n5 = g5.lu().solve(&(-g6)).unwrap();
        let fp_ = Sliders::from_fn(|i, _| if i < 5 { f5[i] } else { 0.0 });
        let n = Sliders::from_fn(|i, _| if i < 5 { n5[i] } else { 1.0 });
        prop_assert!((g * n).amax() < 1e-9);
        let t = -fp_.dot(&n) / n.dot(&n);
        let brute = fp_ + n * t;
        prop_assert!((brute - f).amax() < 1e-9 * (1.0 + f.amax()), "{brute} vs {f}");
        prop_assert!(dynamics::internal_force(&s, &f) < 1e-8 * (1.0 + f.norm()));
    }

    /// Forward kinematics from sliders 1-5 recovers the pose.
    #[test]
    fn forward_kinematics_recovers_the_pose(q in pose()) {
        let (p, k, _) = model();
        let rho = k.sliders(&q).unwrap();
        let back = k.forward(&[rho[0], rho[1], rho[2], rho[3], rho[4]], &kinematics::home(&p), 20).unwrap();
        prop_assert!((back - q).amax() < 1e-10, "{back} vs {q}");
    }
}

/// The tracker follows a smooth motion (one chord step and Newton per call) and recovers from
/// a jump; its pose rate inverts the slider rates.
#[test]
fn the_pose_tracker_follows_the_measured_sliders() {
    let (p, k, _) = model();
    let mut tracker = robot_6pus_upu::control::PoseTracker::new(kinematics::home(&p), 4);
    let mut out = kinematics::PoseState::zeros();
    let path = |t: f64| {
        Pose::from([
            0.05 * (3.0 * t).sin(),
            -0.04 * (2.0 * t).sin(),
            0.928 + 0.01 * t.sin(),
            0.05 * (4.0 * t).sin(),
            -0.03 * (5.0 * t).cos(),
        ])
    };
    let mut check = |q: Pose| {
        let rho = k.sliders(&q).unwrap();
        let found = tracker
            .track(&k, &[rho[0], rho[1], rho[2], rho[3], rho[4]], &mut out)
            .unwrap();
        assert!((found - q).amax() < 1e-12, "{found} vs {q}");
        assert!((out.rho - rho).amax() < 1e-9);
        let qd = Pose::from([0.1, -0.2, 0.05, 0.3, -0.1]);
        let rhod = out.j * qd;
        let back = tracker.rate(&[rhod[0], rhod[1], rhod[2], rhod[3], rhod[4]]);
        assert!((back - qd).amax() < 1e-9, "{back} vs {qd}");
    };
    for n in 0..2000 {
        check(path(n as f64 * 5e-4));
    }
    // A jump of 6 cm and 0.1 rad: the extrapolation and the chord are far off.
    check(path(0.0) + Pose::from([0.06, 0.0, 0.0, 0.1, 0.0]));
    check(path(1.0));
    // Two poses whose extrapolation leaves the workspace: the tracker restarts from the last
    // solution.
    let shift = |x: f64| kinematics::home(&p) + Pose::from([x, 0.0, 0.0, 0.0, 0.0]);
    check(shift(-0.1));
    check(shift(0.15));
    assert!(k.sliders(&(shift(0.15) * 2.0 - shift(-0.1))).is_err());
    check(shift(0.12));
}

/// From home, Newton's first steps towards these poses leave the workspace: the forward
/// kinematics halve them and still converge.
#[test]
fn forward_kinematics_damps_steps_that_leave_the_workspace() {
    let (p, k, _) = model();
    let home = kinematics::home(&p);
    for (axis, offset) in [(0, 0.2), (1, 0.22), (1, 0.24)] {
        let mut q = home;
        q[axis] += offset;
        let rho = k.sliders(&q).unwrap();
        let back = k
            .forward(&[rho[0], rho[1], rho[2], rho[3], rho[4]], &home, 30)
            .unwrap();
        assert!((back - q).amax() < 1e-10, "{back} vs {q}");
    }
}

#[test]
fn unreachable_poses_name_the_leg() {
    let (_, k, _) = model();
    let err = k
        .sliders(&Pose::from([0.9, 0.0, 0.928, 0.0, 0.0]))
        .unwrap_err();
    match err {
        Error::Unreachable { leg, .. } => assert!((1..=6).contains(&leg)),
        other => panic!("{other}"),
    }
    assert!(err.to_string().contains("out of reach of leg"), "{err}");
    assert!(
        k.state(&Pose::from([f64::NAN, 0.0, 0.9, 0.0, 0.0]))
            .is_err()
    );
}

#[test]
fn parameter_file_errors_say_where() {
    let bad = robot_6pus_upu::params::DEFAULT_YAML.replace("link_length: 0.650", "link_length: -1");
    assert!(
        RobotParams::from_yaml(&bad)
            .unwrap_err()
            .to_string()
            .contains("geometry.link_length")
    );
    let typo = robot_6pus_upu::params::DEFAULT_YAML.replace("slider: 8.0", "slidr: 8.0");
    let err = RobotParams::from_yaml(&typo).unwrap_err().to_string();
    assert!(err.contains("slidr") && err.contains("line"), "{err}");
}

/// With no gravity, friction or actuation the mechanism's kinetic energy 1/2 q'^T M q' is
/// constant: this checks M and the Coriolis/centripetal terms of n together.
#[test]
fn unforced_motion_conserves_energy() {
    let mut p = RobotParams::default_model().unwrap();
    p.masses.gravity = 0.0;
    let k = Kinematics::new(&p);
    let d = Dynamics::new(&p);
    let accel = |q: &Pose, qd: &Pose| -> Pose {
        let s = k.state(q).unwrap();
        let (jd, jwd) = k.jacobian_rate_times(q, qd).unwrap();
        let mm = d.model(&s, qd, &jd, &jwd);
        mm.m.lu().solve(&(-mm.n)).unwrap()
    };
    let energy = |q: &Pose, qd: &Pose| {
        let s = k.state(q).unwrap();
        let mm = d.model(&s, qd, &Sliders::zeros(), &Vector3::zeros());
        0.5 * qd.dot(&(mm.m * qd))
    };
    let mut q = Pose::from([0.01, -0.02, 0.93, 0.02, -0.01]);
    let mut v = Pose::from([0.05, 0.04, -0.03, 0.3, -0.2]);
    let e0 = energy(&q, &v);
    let h = 1e-3;
    for _ in 0..250 {
        let (k1q, k1v) = (v, accel(&q, &v));
        let (k2q, k2v) = (
            v + k1v * (h / 2.0),
            accel(&(q + k1q * (h / 2.0)), &(v + k1v * (h / 2.0))),
        );
        let (k3q, k3v) = (
            v + k2v * (h / 2.0),
            accel(&(q + k2q * (h / 2.0)), &(v + k2v * (h / 2.0))),
        );
        let (k4q, k4v) = (v + k3v * h, accel(&(q + k3q * h), &(v + k3v * h)));
        q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
        v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
    }
    let e1 = energy(&q, &v);
    println!(
        "kinetic energy {e0:.12e} -> {e1:.12e} (relative drift {:.2e})",
        (e1 - e0).abs() / e0
    );
    assert!((e1 - e0).abs() < 1e-8 * e0, "{e0} -> {e1}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 100, ..ProptestConfig::default() })]

    /// The analytic Jacobian rates against central differences of the Jacobians.
    #[test]
    fn analytic_rates_match_finite_differences(q in pose(), qd in pose()) {
        let (_, k, _) = model();
        let qd = qd * 0.5;
        let s = k.state(&q).unwrap();
        let (a, aw) = k.rates(&s, &q, &qd);
        let (f, fw) = k.jacobian_rate_times(&q, &qd).unwrap();
        prop_assert!((a - f).amax() < 1e-7 * (1.0 + f.amax()), "{a} vs {f}");
        prop_assert!((aw - fw).amax() < 1e-7 * (1.0 + fw.amax()));
    }
}
