//! `report.html`: one self-contained page with the verdict tables, the figures of merit, the
//! frequency-domain margins, every figure (embedded as data URLs) and the settings the run used.
//! No script, style sheet or image is fetched: the file can be mailed or archived as it is.

use crate::figures::FIGURES;
use crate::report::{Claim, Comparison, Comparisons, Run};
use crate::scenario::Outcome;
use base64::Engine as _;
use html_escape::{encode_double_quoted_attribute, encode_text};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What the report shows: the run, and the claims and comparisons its summary holds.
pub struct Report<'a> {
    /// The run.
    pub run: &'a Run<'a>,
    /// The paper's claims (as configured).
    pub claims: &'a [Claim],
    /// The comparisons.
    pub comparisons: &'a Comparisons,
}

/// The figure at `path` as an `<img>` with a data URL, or a note that it is missing.
fn figure(path: &Path, caption: &str) -> String {
    match std::fs::read(path) {
        Ok(bytes) => format!(
            "<figure><img alt=\"{}\" src=\"data:image/svg+xml;base64,{}\"><figcaption>{}</figcaption></figure>\n",
            encode_double_quoted_attribute(caption),
            base64::engine::general_purpose::STANDARD.encode(bytes),
            encode_text(caption)
        ),
        Err(_) => format!(
            "<p class=\"missing\">{} ({}: not written)</p>\n",
            encode_text(caption),
            encode_text(&path.display().to_string())
        ),
    }
}

/// One comparison as a table: its gains, then its claims with verdicts and intervals.
fn comparison_table(out: &mut String, name: &str, c: &Comparison) {
    let gains: Vec<String> = c
        .gains
        .iter()
        .map(|(law, g)| {
            let kd = if g.kd != 0.0 {
                format!(", K<sub>D</sub> {:.3}", g.kd)
            } else {
                String::new()
            };
            format!(
                "{} (K<sub>P</sub> {:.2}, K<sub>I</sub> {:.2}{kd})",
                encode_text(law),
                g.kp,
                g.ki
            )
        })
        .collect();
    let _ = write!(
        out,
        "<h3>{}</h3>\n<p>{}</p>\n<p>Small-signal gains: {}</p>\n<table>\n<tr><th>claim</th><th>verdict</th><th>value</th><th>95 % interval</th></tr>\n",
        encode_text(name),
        encode_text(c.what),
        gains.join("; ")
    );
    for claim in &c.claims {
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td class=\"{v}\">{v}</td><td>{:+.2}</td><td>[{:+.2}, {:+.2}]</td></tr>",
            encode_text(&claim.claim),
            claim.value,
            claim.ci95[0],
            claim.ci95[1],
            v = claim.verdict
        );
    }
    out.push_str("</table>\n");
}

/// The figures of merit of `outcomes`, one row per scenario.
fn scenario_table(out: &mut String, outcomes: &[Outcome], cfg: &crate::config::Config) {
    out.push_str("<table>\n<tr><th>scenario</th><th>seeds</th><th>K<sub>P</sub>, K<sub>I</sub></th><th>e<sub>F6</sub> max [N]</th><th>e<sub>F6</sub> RMS [N]</th><th>max position error 1-5 [um]</th><th>internal-force index [N]</th><th>peak current [A]</th></tr>\n");
    for o in outcomes {
        let m = &o.metrics;
        let gains = o
            .scenario
            .law
            .small_signal_gains(cfg)
            .map_or("-".to_string(), |(kp, ki)| format!("{kp:.2}, {ki:.2}"));
        let pos: Vec<String> = m
            .position_error_max_mm
            .iter()
            .map(|v| format!("{:.1}", v * 1e3))
            .collect();
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{gains}</td><td>{:.2}</td><td>{:.2}</td><td>{}</td><td>{:.1}</td><td>{:.2}</td></tr>",
            encode_text(&o.scenario.name()),
            o.seeds,
            m.force_error_max_n,
            m.force_error_rms_n,
            pos.join(" "),
            m.internal_force_index,
            m.peak_current_a
        );
    }
    out.push_str("</table>\n");
}

const STYLE: &str = "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}\
th{background:#eee}.holds{color:#176317;font-weight:bold}.fails{color:#a31515;font-weight:bold}\
.undecided{color:#8a6d00;font-weight:bold}figure{margin:2em 0}img{max-width:100%;height:auto;border:1px solid #ddd}\
figcaption{font-size:0.9em;color:#555}pre{background:#f6f6f6;padding:1em;overflow-x:auto;font-size:0.8em}";

/// Counts the figures that loaded (`naturalWidth > 0`) into the page's title, so that a
/// headless browser's DOM says whether every figure rendered.
const CHECK: &str = "window.addEventListener('load',function(){var i=document.images,n=0;\
for(var k=0;k<i.length;k++){if(i[k].complete&&i[k].naturalWidth>0){n++;}}\
document.title='rendered '+n+' of '+i.length+' figures';});";

/// Writes `dir/report.html`: the file written.
pub fn write(dir: &Path, r: &Report) -> std::io::Result<PathBuf> {
    let mut out = String::with_capacity(4 << 20);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>robot-6pus-upu compare</title>\n<style>{STYLE}</style><script>{CHECK}</script></head><body>\n\
         <h1>The 6PUS-UPU under hybrid position/force control: PI against fuzzy PI</h1>\n\
         <p>Written by <code>robot-6pus-upu compare</code>. Verdicts: <span class=\"holds\">holds</span> when the whole 95 % interval over seeds (paired by seed) is below 0, <span class=\"fails\">fails</span> when all of it is above, <span class=\"undecided\">undecided</span> when it straddles 0. Values are the fuzzy law's figure minus the PI's (N), so negative is better for the fuzzy law.</p>\n"
    );
    out.push_str("<h2>The paper's claims, as configured</h2>\n<table>\n<tr><th>claim</th><th>verdict</th><th>numbers</th></tr>\n");
    for c in r.claims {
        let v = if c.holds { "holds" } else { "fails" };
        let numbers: Vec<String> = c
            .numbers
            .as_object()
            .map(|o| {
                o.iter()
                    .map(|(k, v)| match v.as_f64() {
                        Some(x) => format!("{k} = {x:.3}"),
                        None => format!("{k} = {v}"),
                    })
                    .collect()
            })
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td class=\"{v}\">{v}</td><td>{}</td></tr>",
            encode_text(&c.claim),
            encode_text(&numbers.join(", "))
        );
    }
    out.push_str("</table>\n<h2>The comparisons</h2>\n");
    let c = r.comparisons;
    comparison_table(&mut out, "Matched small-signal gains", &c.matched_gains);
    comparison_table(&mut out, "As configured", &c.as_configured);
    if let Some(t) = &c.tuned {
        comparison_table(&mut out, "Each law at its own optimum", t);
    }
    if let Some(p) = &c.paper_settings {
        comparison_table(&mut out, "The paper's literal settings", p);
    }
    out.push_str("<h2>Figures of merit</h2>\n<h3>As configured</h3>\n");
    scenario_table(&mut out, r.run.outcomes, r.run.cfg);
    out.push_str("<h3>At the paper's literal settings</h3>\n");
    scenario_table(&mut out, r.run.paper_outcomes, r.run.paper_cfg);
    out.push_str("<h2>The force loop in the frequency domain</h2>\n<table>\n<tr><th>law</th><th>K<sub>P</sub>, K<sub>I</sub>, K<sub>D</sub></th><th>gain margin [dB]</th><th>phase margin [deg]</th><th>sensitivity peak [dB]</th><th>predicted K<sub>P</sub> limit</th></tr>\n");
    let opt = |v: Option<f64>| v.map_or("none measured".to_string(), |v| format!("{v:.1}"));
    let configured = r.run.frequency.laws.iter().map(|(n, m)| (n, m, ""));
    let paper = r
        .run
        .frequency
        .paper_laws
        .iter()
        .map(|(n, m)| (n, m, " (paper's literal settings)"));
    for (name, m, which) in configured.chain(paper) {
        let _ = writeln!(
            out,
            "<tr><td>{}{which}</td><td>{:.2}, {:.2}, {:.4}</td><td>{}</td><td>{}</td><td>{:.2}</td><td>{}</td></tr>",
            encode_text(name),
            m.law.kp + m.law.kp_direct,
            m.law.ki,
            m.law.kd,
            opt(m.gain_margin_db),
            opt(m.phase_margin_deg),
            m.sensitivity_peak_db,
            opt(m.predicted_kp_limit)
        );
    }
    let model = r.run.frequency.loop_model.as_ref();
    let _ = writeln!(
        out,
        "</table>\n<p>The PI's K<sub>P</sub> limit at its K<sub>I</sub>: {} by the Nyquist criterion on the measured plant, {} by the eigenvalues of fuzzy-pi's sampled loop on the plant identified from it ({}), {} in the simulation.</p>",
        opt(r.run.frequency.predicted_kp_limit),
        opt(model.and_then(|m| m.kp_limit)),
        model.map_or_else(
            || encode_text(
                r.run
                    .frequency
                    .loop_model_error
                    .as_deref()
                    .unwrap_or("not identified")
            )
            .to_string(),
            |m| format!(
                "order {}, within {:.1} % of the measurement",
                m.a.len(),
                100.0 * m.fit_max_relative_error
            )
        ),
        opt(r.run.frequency.simulated_kp_limit)
    );
    out.push_str("<h2>Figures</h2>\n");
    for (file, caption) in FIGURES {
        let path = if file == "fig_sweeps.svg" {
            match r.run.sweeps.iter().find(|p| p.ends_with(file)) {
                Some(p) => p.clone(),
                None => {
                    let _ = writeln!(
                        out,
                        "<p class=\"missing\">{}: not shown: {}.</p>",
                        encode_text(caption),
                        encode_text(r.run.sweeps_note.unwrap_or("no sweep found"))
                    );
                    continue;
                }
            }
        } else {
            dir.join(file)
        };
        out.push_str(&figure(&path, caption));
    }
    let settings = serde_json::to_string_pretty(r.run.cfg).unwrap_or_default();
    let _ = write!(
        out,
        "<h2>Settings</h2>\n<p>The configuration the run used (robot-6pus-upu/config/robot.yaml's keys).</p>\n<pre>{}</pre>\n</body></html>\n",
        encode_text(&settings)
    );
    let path = dir.join("report.html");
    std::fs::write(&path, out)?;
    Ok(path)
}
