//! SVG figures of a rule base (feature `plot`, plotters' SVG backend): the membership functions
//! of its variables (MATLAB's `plotmf`, the paper's Fig. 4), a control surface as a heat map
//! (`gensurf`, the paper's Fig. 5), and the line chart both use, which applications reuse for
//! their time series.

use crate::engine::Engine;
use crate::surface::Surface;
use alloc::boxed::Box;
use alloc::format;
use alloc::string::String;
use alloc::vec;
use alloc::vec::Vec;
use plotters::prelude::*;
use std::path::Path;

/// What a figure returns: plotters' errors, boxed.
pub type Plot = core::result::Result<(), Box<dyn std::error::Error>>;

/// The colour of `u` on `[lo, hi]`: blue at `lo`, red at `hi`, grey when not finite.
fn heat(u: f64, [lo, hi]: [f64; 2]) -> RGBColor {
    if !u.is_finite() {
        return RGBColor(200, 200, 200);
    }
    let t = ((u - lo) / (hi - lo)).clamp(0.0, 1.0);
    RGBColor(
        (255.0 * t) as u8,
        (80.0 + 100.0 * (1.0 - (2.0 * t - 1.0).abs())) as u8,
        (255.0 * (1.0 - t)) as u8,
    )
}

/// A labelled, coloured line: `(label, colour, points)`.
pub type Series<'a> = (&'a str, RGBColor, Vec<(f64, f64)>);

/// The `i`-th colour of a palette that tells neighbours apart.
pub fn colour(i: usize) -> RGBColor {
    let (r, g, b) = Palette99::COLORS[i % Palette99::COLORS.len()];
    RGBColor(r, g, b)
}

/// Draws lines into an area: axes with the given labels, a legend, a title.
fn draw_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
) -> core::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (_, _, pts) in series {
        for &(x, y) in pts {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
    }
    if !(x0 < x1) {
        (x0, x1) = (x0.min(0.0), x0.max(0.0) + 1.0);
    }
    if !(y0 <= y1) {
        (y0, y1) = (0.0, 1.0);
    }
    let pad = ((y1 - y0) * 0.08).max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()?;
    for (label, c, pts) in series {
        let c = *c;
        chart
            .draw_series(LineSeries::new(
                pts.iter()
                    .copied()
                    .filter(|p| p.0.is_finite() && p.1.is_finite()),
                c.stroke_width(2),
            ))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}

/// A line chart in an SVG file.
pub fn line_chart(path: &Path, title: &str, x_desc: &str, y_desc: &str, series: &[Series]) -> Plot {
    let root = SVGBackend::new(path, (960, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    draw_lines(&root, title, x_desc, y_desc, series)?;
    root.present()?;
    Ok(())
}

/// One panel of [`panels_chart`]: `(title, x label, y label, lines)`.
pub type Panel<'a> = (&'a str, &'a str, &'a str, Vec<Series<'a>>);

/// Line charts stacked in one SVG file, one panel under the other, each `height` pixels high.
pub fn panels_chart(path: &Path, height: u32, panels: &[Panel]) -> Plot {
    let n = panels.len().max(1);
    let root = SVGBackend::new(path, (960, height * n as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    for (area, (title, x_desc, y_desc, series)) in root.split_evenly((n, 1)).iter().zip(panels) {
        draw_lines(area, title, x_desc, y_desc, series)?;
    }
    root.present()?;
    Ok(())
}

/// The terms of each variable sampled on `points` points over its range: `(variable, term, x,
/// degree)` rows, inputs first. Takagi-Sugeno consequents (linear, formulas) have no curve and
/// are left out.
pub fn membership_samples(engine: &Engine, points: usize) -> Vec<(String, String, f64, f64)> {
    let mut rows = Vec::new();
    for v in engine.spec().variables() {
        let [lo, hi] = v.range;
        for t in v.terms.iter().filter(|t| !t.function.is_consequent()) {
            for k in 0..points {
                let x = lo + (hi - lo) * k as f64 / (points.max(2) - 1) as f64;
                rows.push((v.name.into(), t.name.clone(), x, t.function.degree(x)));
            }
        }
    }
    rows
}

/// The membership functions of the variables named (all when `variables` is empty), one panel
/// per variable, stacked, in one SVG file.
pub fn membership_svg(path: &Path, engine: &Engine, variables: &[&str]) -> Plot {
    let rows = membership_samples(engine, 601);
    let mut names: Vec<&str> = Vec::new();
    for (v, ..) in &rows {
        if !names.contains(&v.as_str()) && (variables.is_empty() || variables.contains(&v.as_str()))
        {
            names.push(v);
        }
    }
    if names.is_empty() {
        return Err("no variable with membership functions to plot".into());
    }
    let height = 420 * names.len() as u32;
    let root = SVGBackend::new(path, (960, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((names.len(), 1));
    for (panel, name) in panels.iter().zip(&names) {
        let mut terms: Vec<&str> = Vec::new();
        for (v, t, ..) in &rows {
            if v == name && !terms.contains(&t.as_str()) {
                terms.push(t);
            }
        }
        let series: Vec<Series> = terms
            .iter()
            .enumerate()
            .map(|(i, t)| {
                let pts = rows
                    .iter()
                    .filter(|r| r.0 == *name && r.1 == *t)
                    .map(|r| (r.2, r.3))
                    .collect();
                (*t, colour(i), pts)
            })
            .collect();
        draw_lines(
            panel,
            &format!("Membership functions of {name} ({})", engine.name()),
            name,
            "membership degree [-]",
            &series,
        )?;
    }
    root.present()?;
    Ok(())
}

/// The surface's `(nx, ny)`, at least 2 x 2 to be drawn.
fn grid_size(s: &Surface) -> core::result::Result<(usize, usize), Box<dyn std::error::Error>> {
    let (nx, ny) = (s.xs.len(), s.ys.len());
    if nx < 2 || ny < 2 {
        return Err("a surface needs at least 2 x 2 points".into());
    }
    Ok((nx, ny))
}

/// A control surface as a heat map (red: the output's upper range, blue: its lower range).
pub fn surface_svg(
    path: &Path,
    engine: &Engine,
    s: &Surface,
    axes: [&str; 2],
    output: usize,
    title: &str,
) -> Plot {
    let (nx, ny) = grid_size(s)?;
    let root = SVGBackend::new(path, (760, 660)).into_drawing_area();
    root.fill(&WHITE)?;
    let (ex, ey) = ([s.xs[0], s.xs[nx - 1]], [s.ys[0], s.ys[ny - 1]]);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(ex[0]..ex[1], ey[0]..ey[1])?;
    chart
        .configure_mesh()
        .x_desc(axes[0])
        .y_desc(axes[1])
        .draw()?;
    let (dx, dy) = (
        (ex[1] - ex[0]) / (nx - 1) as f64,
        (ey[1] - ey[0]) / (ny - 1) as f64,
    );
    let [ulo, uhi] = engine.output_range(output).unwrap_or([-1.0, 1.0]);
    chart.draw_series(
        (0..ny)
            .flat_map(|j| (0..nx).map(move |i| (i, j)))
            .map(|(i, j)| {
                let u = s.at(i, j).unwrap_or(f64::NAN);
                let c = heat(u, [ulo, uhi]);
                let (x, y) = (s.xs[i], s.ys[j]);
                Rectangle::new(
                    [(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)],
                    c.filled(),
                )
            }),
    )?;
    root.present()?;
    Ok(())
}

/// A control surface as a 3-D surface (MATLAB's `gensurf` view, the paper's Fig. 5), coloured
/// by the output with a colour bar beside it; `s` as [`surface_svg`] takes it.
pub fn surface_3d_svg(
    path: &Path,
    engine: &Engine,
    s: &Surface,
    axes: [&str; 2],
    output: usize,
    title: &str,
) -> Plot {
    let (nx, ny) = grid_size(s)?;
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 17))?;
    let (main, bar) = root.split_horizontally(780);
    let (ex, ey) = ([s.xs[0], s.xs[nx - 1]], [s.ys[0], s.ys[ny - 1]]);
    let range = engine.output_range(output).unwrap_or([-1.0, 1.0]);
    let mut chart = ChartBuilder::on(&main).margin(20).build_cartesian_3d(
        ex[0]..ex[1],
        range[0]..range[1],
        ey[0]..ey[1],
    )?;
    chart.with_projection(|mut p| {
        p.pitch = 0.45;
        p.yaw = 0.6;
        p.scale = 0.85;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .light_grid_style(BLACK.mix(0.12))
        .max_light_lines(3)
        .draw()?;
    // Quads from the far corner to the near one (x and y descending), so nearer ones cover
    // farther ones: plotters draws in the order given.
    let at = |i: usize, j: usize| s.at(i, j).unwrap_or(f64::NAN);
    let mut quads = Vec::with_capacity((nx - 1) * (ny - 1));
    for j in (0..ny - 1).rev() {
        for i in (0..nx - 1).rev() {
            let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let mean = corners.iter().map(|&(a, b)| at(a, b)).sum::<f64>() / 4.0;
            let points: Vec<(f64, f64, f64)> = corners
                .iter()
                .map(|&(a, b)| (s.xs[a], at(a, b), s.ys[b]))
                .collect();
            quads.push(Polygon::new(points, heat(mean, range).filled()));
        }
    }
    chart.draw_series(quads)?;
    // Axis names at the ends of the x and y (depth) axes.
    let style = ("sans-serif", 16).into_font().color(&BLACK);
    chart.draw_series([
        Text::new(axes[0].to_string(), (ex[1], range[0], ey[0]), style.clone()),
        Text::new(axes[1].to_string(), (ex[0], range[0], ey[1]), style),
    ])?;
    colour_bar(
        &bar,
        range,
        engine.output_names().nth(output).unwrap_or("output"),
    )?;
    root.present()?;
    Ok(())
}

/// A vertical colour bar over `range`, labelled `name`.
fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    range: [f64; 2],
    name: &str,
) -> core::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area)
        .margin_top(60)
        .margin_bottom(60)
        .margin_right(10)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..1.0, range[0]..range[1])?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .disable_y_mesh()
        .y_desc(name)
        .draw()?;
    let steps = 64;
    let h = (range[1] - range[0]) / steps as f64;
    chart.draw_series((0..steps).map(|k| {
        let lo = range[0] + h * k as f64;
        Rectangle::new(
            [(0.0, lo), (1.0, lo + h)],
            heat(lo + h / 2.0, range).filled(),
        )
    }))?;
    Ok(())
}
