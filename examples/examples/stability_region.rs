//! The stable region of the sampled fuzzy-PI loop over (K1, K2), for the first-order plant of
//! `fuzzy-pi/testdata`: `cargo run -p examples --example stability_region [OUT_DIR]` writes
//! `stability_region.svg` (default `out/`) and marks where the paper's Table 3 gains fall.
//!
//! The loop is `u(k) = u(k-1) + K1 Ts e(k) + K2 (e(k) - e(k-1))` on the zero-order-hold plant.

use fuzzy_core::Engine;
use fuzzy_pi::stability::{self, LoopForm, Time};
use fuzzy_pi::{FuzzyPi, FuzzyPiConfig, Rate, StateSpace, analysis, linearize};
use plotters::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out_dir = std::env::args().nth(1).unwrap_or_else(|| "out".into());
    std::fs::create_dir_all(&out_dir)?;
    let ts = 1e-3;
    let plant = StateSpace::first_order(0.05, 1.0)?;
    let engine = Engine::from_yaml_str(examples::PAPER_TABLE1_YAML)?;
    let g = linearize::local_gains(&engine, 0.0, 0.0)?;
    let mut marks = Vec::new();
    for (label, rate) in [
        ("Table 3, ec difference", Rate::Difference),
        ("Table 3, ec per second", Rate::PerSecond),
    ] {
        let c = FuzzyPi::new(
            engine.clone(),
            FuzzyPiConfig {
                rate,
                ..FuzzyPiConfig::paper_table3(ts)
            },
        )?;
        let [k1, k2] = analysis::loop_gains(&c, g)?;
        let r = stability::analyse(&plant, k1, k2, LoopForm::Pi, Time::Discrete { ts })?;
        println!(
            "{label}: K1 = {k1:.2}, K2 = {k2:.4}: stable = {}, margin = {:.4}",
            r.stable, r.margin
        );
        marks.push((label, k1, k2, r.stable));
    }
    let (dk1, dk2) = (2.5, 1.5);
    let (k1s, k2s): (Vec<f64>, Vec<f64>) = (
        (0..=120).map(|i| i as f64 * dk1).collect(),
        (0..=110).map(|j| -15.0 + j as f64 * dk2).collect(),
    );
    let region = stability::region(&plant, &k1s, &k2s, LoopForm::Pi, Time::Discrete { ts })?;
    let stable = region.iter().filter(|p| p.stable).count();
    println!("{stable} of {} grid points stable", region.len());
    let path = std::path::Path::new(&out_dir).join("stability_region.svg");
    let root = SVGBackend::new(&path, (820, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Stable gains of the sampled PI loop (tau = 50 ms, Ts = 1 ms)",
            ("sans-serif", 18),
        )
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0f64..300f64, -15f64..150f64)?;
    chart
        .configure_mesh()
        .x_desc("K1 (integral gain) [1/s]")
        .y_desc("K2 (proportional gain) [-]")
        .draw()?;
    chart
        .draw_series(region.iter().map(|p| {
            let colour = if p.stable {
                RGBColor(170, 220, 170)
            } else {
                RGBColor(240, 190, 190)
            };
            Rectangle::new(
                [
                    (p.k1 - dk1 / 2.0, p.k2 - dk2 / 2.0),
                    (p.k1 + dk1 / 2.0, p.k2 + dk2 / 2.0),
                ],
                colour.filled(),
            )
        }))?
        .label("green: stable, red: unstable")
        .legend(|(x, y)| {
            Rectangle::new(
                [(x, y - 5), (x + 15, y + 5)],
                RGBColor(170, 220, 170).filled(),
            )
        });
    for (label, k1, k2, ok) in marks {
        let k2c = k2.min(148.0);
        let colour = if ok { BLUE } else { RED };
        chart
            .draw_series([Circle::new((k1, k2c), 6, colour.filled())])?
            .label(format!(
                "{label}: K1 = {k1:.1}, K2 = {k2:.3}{}",
                if k2 > 148.0 { " (off the chart)" } else { "" }
            ))
            .legend(move |(x, y)| Circle::new((x + 7, y), 5, colour.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    root.present()?;
    println!("wrote {}", path.display());
    Ok(())
}
