//! The showcase's SVG figures: like the paper's Figs. 4, 5 and 7-11, every branch's driving
//! force, and the mechanism itself at a few instants.

use crate::control::ForceLaw;
use crate::model::kinematics::{Kinematics, Pose};
use crate::report::find;
use crate::scenario::Outcome;
use crate::sim::Sample;
use plotters::prelude::*;
use std::path::Path;

use fuzzy_core::plot::{Plot, Series, line_chart};

fn pick(o: Option<&Outcome>, f: impl Fn(&Sample) -> f64) -> Vec<(f64, f64)> {
    o.map(|o| o.samples.iter().step_by(4).map(|s| (s.t, f(s))).collect())
        .unwrap_or_default()
}

const BRANCH_COLOURS: [RGBColor; 5] = [
    RGBColor(200, 30, 30),
    RGBColor(30, 120, 200),
    RGBColor(30, 160, 60),
    RGBColor(200, 120, 0),
    RGBColor(120, 50, 170),
];

/// Branch 6's thrust under PI and fuzzy PI against the reference (taken from the fuzzy PI run).
fn thrust_chart(path: &Path, title: &str, pi: Option<&Outcome>, fz: Option<&Outcome>) -> Plot {
    line_chart(
        path,
        title,
        "time t [s]",
        "thrust f6 [N]",
        &[
            ("reference f6,ref", BLACK, pick(fz, |s| s.f6_ref)),
            ("PI", RGBColor(30, 120, 200), pick(pi, |s| s.f6)),
            ("fuzzy PI", RGBColor(200, 30, 30), pick(fz, |s| s.f6)),
        ],
    )
}

/// The figure files [`write_figures`] writes, in the report's order, with their captions.
pub const FIGURES: [(&str, &str); 11] = [
    (
        "fig04_membership_functions.svg",
        "Fig. 4: the membership functions of E (EC and U have the same seven terms)",
    ),
    (
        "fig05_control_surface.svg",
        "Fig. 5: the control surface U(E, EC) of Table 1 (exact centroid)",
    ),
    (
        "fig07_force_no_interference.svg",
        "Fig. 7: branch 6's thrust against its minimum-norm reference, no interference",
    ),
    (
        "fig08_force_error_no_interference.svg",
        "Fig. 8: branch 6's force error, no interference",
    ),
    (
        "fig09_force_interference.svg",
        "Fig. 9: branch 6's thrust with interference under the PI and the fuzzy PI, a panel each, and every law's error as a 50 ms moving RMS",
    ),
    (
        "fig10_branch_motion.svg",
        "Fig. 10: slider positions of branches 1-5",
    ),
    (
        "fig11_branch_errors.svg",
        "Fig. 11: position errors of branches 1-5",
    ),
    (
        "fig12_branch_forces.svg",
        "Every branch's driving force (thrust at the nut), PI and fuzzy PI, no interference",
    ),
    (
        "fig13_pose.svg",
        "The mechanism at the trajectory's waypoints: from above and from the side",
    ),
    (
        "fig_bode.svg",
        "The force loop in the frequency domain: the plant measured on the simulation and each law's loop",
    ),
    (
        "fig_sweeps.svg",
        "Sweeps (written by `robot-6pus-upu sweep`): RMS force error against each factor, 95 % bands over seeds",
    ),
];

/// The moving RMS of `f` over the samples, over `window` samples, every 4th sample.
fn moving_rms(o: Option<&Outcome>, window: usize, f: impl Fn(&Sample) -> f64) -> Vec<(f64, f64)> {
    let Some(o) = o else { return Vec::new() };
    let sq: Vec<f64> = o.samples.iter().map(|s| f(s).powi(2)).collect();
    let mut sum = 0.0;
    let mut out = Vec::with_capacity(sq.len() / 4 + 1);
    for (k, s) in o.samples.iter().enumerate() {
        sum += sq[k];
        if k >= window {
            sum -= sq[k - window];
        }
        if k % 4 == 0 {
            let n = (k + 1).min(window) as f64;
            out.push((s.t, (sum.max(0.0) / n).sqrt()));
        }
    }
    out
}

/// Writes the figures: every one of [`FIGURES`] but the Bode plot (`frequency::write`'s) and
/// the sweeps (`sweep`'s).
pub fn write_figures(
    dir: &Path,
    outcomes: &[Outcome],
    engine: &fuzzy_core::Engine,
    cfg: &crate::config::Config,
) -> Plot {
    membership_figure(&dir.join("fig04_membership_functions.svg"), engine)?;
    surface_figure(&dir.join("fig05_control_surface.svg"), engine)?;
    let (pi, fz) = (
        find(outcomes, ForceLaw::Pi, false),
        find(outcomes, ForceLaw::FuzzyPi, false),
    );
    let (pii, fzi, pzi) = (
        find(outcomes, ForceLaw::Pi, true),
        find(outcomes, ForceLaw::FuzzyPi, true),
        find(outcomes, ForceLaw::FuzzyPiPositional, true),
    );
    thrust_chart(
        &dir.join("fig07_force_no_interference.svg"),
        "Branch-6 thrust against its minimum-norm reference, no interference",
        pi,
        fz,
    )?;
    line_chart(
        &dir.join("fig08_force_error_no_interference.svg"),
        "Branch-6 force error f6,ref - f6, no interference",
        "time t [s]",
        "force error [N]",
        &[
            ("PI", RGBColor(30, 120, 200), pick(pi, |s| s.f6_ref - s.f6)),
            (
                "fuzzy PI",
                RGBColor(200, 30, 30),
                pick(fz, |s| s.f6_ref - s.f6),
            ),
        ],
    )?;
    let i = &cfg.interference;
    let pi_title = format!(
        "PI: branch-6 thrust with interference (process {} N at {} Hz, sensor {} N), seed 1",
        i.process_sigma, i.process_bandwidth, i.sensor_sigma
    );
    // 50 ms of samples: the error's envelope without the noise's spikes.
    let window = (0.05 / cfg.simulation.step).round().max(1.0) as usize;
    let error = |s: &Sample| s.f6_ref - s.f6;
    fuzzy_core::plot::panels_chart(
        &dir.join("fig09_force_interference.svg"),
        340,
        &[
            (
                &pi_title,
                "time t [s]",
                "thrust f6 [N]",
                vec![
                    ("reference f6,ref", BLACK, pick(pii, |s| s.f6_ref)),
                    ("PI", RGBColor(30, 120, 200), pick(pii, |s| s.f6)),
                ],
            ),
            (
                "fuzzy PI: the same interference",
                "time t [s]",
                "thrust f6 [N]",
                vec![
                    ("reference f6,ref", BLACK, pick(fzi, |s| s.f6_ref)),
                    ("fuzzy PI", RGBColor(200, 30, 30), pick(fzi, |s| s.f6)),
                ],
            ),
            (
                "Force error f6,ref - f6 as a 50 ms moving RMS",
                "time t [s]",
                "moving RMS error [N]",
                vec![
                    ("PI", RGBColor(30, 120, 200), moving_rms(pii, window, error)),
                    (
                        "fuzzy PI",
                        RGBColor(200, 30, 30),
                        moving_rms(fzi, window, error),
                    ),
                    (
                        "positional fuzzy PI",
                        RGBColor(200, 120, 0),
                        moving_rms(pzi, window, error),
                    ),
                ],
            ),
        ],
    )?;
    let names = ["branch 1", "branch 2", "branch 3", "branch 4", "branch 5"];
    let motion: Vec<Series> = (0..5)
        .map(|k| (names[k], BRANCH_COLOURS[k], pick(fz, |s| s.rho[k] * 1e3)))
        .collect();
    line_chart(
        &dir.join("fig10_branch_motion.svg"),
        "Slider positions of branches 1-5 (fuzzy PI, no interference)",
        "time t [s]",
        "slider position rho [mm]",
        &motion,
    )?;
    let errors: Vec<Series> = (0..5)
        .map(|k| {
            (
                names[k],
                BRANCH_COLOURS[k],
                pick(fz, |s| (s.rho_d[k] - s.rho[k]) * 1e6),
            )
        })
        .collect();
    line_chart(
        &dir.join("fig11_branch_errors.svg"),
        "Position errors rho_d - rho of branches 1-5 (fuzzy PI, no interference)",
        "time t [s]",
        "position error [um]",
        &errors,
    )?;
    branch_forces(&dir.join("fig12_branch_forces.svg"), pi, fz)?;
    pose_figure(&dir.join("fig13_pose.svg"), cfg, fz)?;
    Ok(())
}

/// Six panels: branch k's thrust under the PI and the fuzzy PI (branch 6 with its reference).
fn branch_forces(path: &Path, pi: Option<&Outcome>, fz: Option<&Outcome>) -> Plot {
    const TITLES: [&str; 6] = [
        "Branch 1 (position control)",
        "Branch 2 (position control)",
        "Branch 3 (position control)",
        "Branch 4 (position control)",
        "Branch 5 (position control)",
        "Branch 6 (force control)",
    ];
    let panels: Vec<fuzzy_core::plot::Panel> = (0..6)
        .map(|k| {
            let mut lines = vec![
                ("PI", RGBColor(30, 120, 200), pick(pi, |s| s.thrusts[k])),
                (
                    "fuzzy PI",
                    RGBColor(200, 30, 30),
                    pick(fz, |s| s.thrusts[k]),
                ),
            ];
            if k == 5 {
                lines.insert(0, ("reference f6,ref", BLACK, pick(fz, |s| s.f6_ref)));
            }
            (TITLES[k], "time t [s]", "driving force [N]", lines)
        })
        .collect();
    fuzzy_core::plot::panels_chart(path, 260, &panels)
}

/// The mechanism at a few instants (the waypoints of the fuzzy PI's run): from above (x, y)
/// and from the side (x, z). Columns in grey, sliders as dots, links, the platform's S-joint
/// hexagon, and the UPU leg from the base's centre to the platform's.
fn pose_figure(path: &Path, cfg: &crate::config::Config, run: Option<&Outcome>) -> Plot {
    let Some(run) = run else { return Ok(()) };
    let k = Kinematics::new(&cfg.robot);
    let tr = &cfg.trajectory;
    let segments = tr.waypoints_mm.len().saturating_sub(1);
    let instants: Vec<f64> = (0..=segments)
        .map(|i| tr.initial_hold + i as f64 * (tr.segment_time + tr.dwell_time))
        .collect();
    let colours = [
        RGBColor(30, 120, 200),
        RGBColor(200, 30, 30),
        RGBColor(30, 160, 60),
        RGBColor(200, 120, 0),
        RGBColor(120, 50, 170),
    ];
    let root = SVGBackend::new(path, (1200, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "The 6PUS-UPU at the trajectory's waypoints (fuzzy PI, no interference)",
        ("sans-serif", 18),
    )?;
    let (top, side) = root.split_horizontally(600);
    let r = cfg.robot.geometry.base_radius * 1.15;
    let h = cfg.robot.geometry.home_height * 1.15;
    let mut above = ChartBuilder::on(&top)
        .caption("from above", ("sans-serif", 15))
        .margin(15)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-r..r, -r..r)?;
    above
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("y [m]")
        .draw()?;
    let mut beside = ChartBuilder::on(&side)
        .caption("from the side", ("sans-serif", 15))
        .margin(15)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-r..r, 0.0..h)?;
    beside
        .configure_mesh()
        .x_desc("x [m]")
        .y_desc("z [m]")
        .draw()?;
    // The columns.
    let grey = RGBColor(150, 150, 150);
    above.draw_series(
        k.a.iter()
            .map(|a| Circle::new((a.x, a.y), 5, grey.filled())),
    )?;
    beside.draw_series(
        k.a.iter()
            .map(|a| PathElement::new(vec![(a.x, 0.0), (a.x, h)], grey.stroke_width(3))),
    )?;
    for (n, &t) in instants.iter().enumerate() {
        let Some(sample) = run.samples.iter().find(|s| s.t >= t).or(run.samples.last()) else {
            continue;
        };
        let q = Pose::from_row_slice(&sample.pose);
        let Ok(state) = k.state(&q) else { continue };
        let c = colours[n % colours.len()];
        let p = nalgebra::Vector3::new(q[0], q[1], q[2]);
        let joints: Vec<nalgebra::Vector3<f64>> = (0..6).map(|i| p + state.r * k.b[i]).collect();
        let sliders: Vec<nalgebra::Vector3<f64>> = (0..6)
            .map(|i| k.a[i] + nalgebra::Vector3::new(0.0, 0.0, state.rho[i]))
            .collect();
        let hexagon = |f: fn(&nalgebra::Vector3<f64>) -> (f64, f64)| -> Vec<(f64, f64)> {
            joints.iter().chain(joints.first()).map(f).collect()
        };
        let label = format!("t = {t:.1} s");
        above
            .draw_series([PathElement::new(hexagon(|v| (v.x, v.y)), c.stroke_width(2))])?
            .label(label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], c.stroke_width(2)));
        beside.draw_series([PathElement::new(hexagon(|v| (v.x, v.z)), c.stroke_width(2))])?;
        for (s, j) in sliders.iter().zip(&joints) {
            above.draw_series([PathElement::new(vec![(s.x, s.y), (j.x, j.y)], c.mix(0.6))])?;
            beside.draw_series([PathElement::new(vec![(s.x, s.z), (j.x, j.z)], c.mix(0.6))])?;
            beside.draw_series([Circle::new((s.x, s.z), 4, c.filled())])?;
        }
        // The UPU leg, from the base's centre to the platform's.
        beside.draw_series([PathElement::new(
            vec![(0.0, 0.0), (p.x, p.z)],
            c.stroke_width(3),
        )])?;
        above.draw_series([Circle::new((p.x, p.y), 4, c.filled())])?;
    }
    above
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    root.present()?;
    Ok(())
}

fn membership_figure(path: &Path, engine: &fuzzy_core::Engine) -> Plot {
    // Every variable of the paper's rule base has the same seven terms: one panel says it all.
    let first: Vec<&str> = engine.input_names().take(1).collect();
    fuzzy_core::plot::membership_svg(path, engine, &first)
}

fn surface_figure(path: &Path, engine: &fuzzy_core::Engine) -> Plot {
    let s = engine.surface(0, 1, 0, 31, 31, &[0.0, 0.0])?;
    let names: Vec<&str> = engine.input_names().collect();
    fuzzy_core::plot::surface_3d_svg(
        path,
        engine,
        &s,
        [
            names.first().copied().unwrap_or("E"),
            names.get(1).copied().unwrap_or("EC"),
        ],
        0,
        "Control surface U(E, EC) of the paper's Table 1 (exact centroid)",
    )
}
