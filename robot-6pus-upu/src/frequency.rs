//! The force loop in the frequency domain.
//!
//! Branch 6's plant, from the force correction `u_F` to the thrust measured, is linearised at
//! its operating point along the trajectory by measuring it on the simulation itself: a small
//! sinusoid is added to `u_F` (the feedforward law, no interference), the unprobed run is
//! subtracted, and one DFT bin over whole periods gives `P(e^{jwTs})` at the controller's
//! sample time: the servo, the screw, the mechanism and the position loops of branches 1-5 are
//! all in it, as they are in the loop (the reference's own response to `u_F`, through the
//! measured pose, is not). With a law's small-signal controller, `C(z) = K_P F(z) + K_I Ts z /
//! (z - 1)` (fuzzy-pi's PI; `F` the fuzzy PI's EC filter, 1 for the PIs), the loop gain `L = C P`
//! gives the Bode plot, the gain and phase margins (the smallest over all crossovers) and the
//! sensitivity peak, and `L = -1` solved for `K_P` at fixed `K_I` gives the smallest positive
//! `K_P` on the stability boundary, which [`simulated_kp_limit`] checks against the simulation's
//! own limit (bisection on closed-loop runs).

use crate::config::Config;
use crate::control::{ForceLaw, Probe};
use crate::error::{Error, Result};
use crate::sim::Simulation;
use std::f64::consts::PI;

/// The plant's response at one frequency.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Point {
    /// Frequency (Hz).
    pub hz: f64,
    /// `P(e^{jwTs})`, real part (N/N).
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// A complex number, enough of one for the loop's arithmetic.
#[derive(Clone, Copy, Debug, PartialEq)]
struct C(f64, f64);

impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
    fn arg(self) -> f64 {
        self.1.atan2(self.0)
    }
}

/// The frequencies measured: `n` log-spaced from 0.5 Hz (or the lowest with 4 periods in the
/// measured part of the run) to 0.49 of the sample rate, then the Nyquist frequency itself (the
/// loop turns unstable there: the controller's one-tick delay makes the plant's phase -180
/// degrees at half the sample rate).
pub fn frequencies(cfg: &Config, n: usize) -> Vec<f64> {
    let nyquist = 0.5 / cfg.control.sample_time;
    let duration =
        crate::trajectory::Trajectory::new(&cfg.trajectory, cfg.robot.geometry.home_height)
            .duration();
    let lowest = (4.0 / (0.8 * duration)).max(0.5);
    let top = 0.98 * nyquist;
    if !(lowest < top) {
        // A run too short for any frequency but the Nyquist one.
        return vec![nyquist];
    }
    let (lo, hi) = (lowest.ln(), top.ln());
    (0..n)
        .map(|i| (lo + (hi - lo) * i as f64 / (n.max(2) - 1) as f64).exp())
        .chain([nyquist])
        .collect()
}

/// Branch 6's thrust at every controller tick of a run of the feedforward law (no
/// interference), with `probe` added to `u_F` if given.
fn thrusts(cfg: &Config, probe: Option<Probe>) -> Result<Vec<f64>> {
    let mut sim = Simulation::new(cfg, ForceLaw::Feedforward, false, 0, None)?;
    if let Some(p) = probe {
        sim.probe(p);
    }
    let every = sim.steps_per_tick();
    let samples = sim.run()?;
    // The sample ending step k * every - 1 is the thrust the controller reads at tick k.
    Ok(std::iter::once(f64::NAN)
        .chain(samples.chunks_exact(every).map(|c| c[every - 1].f6))
        .collect())
}

/// Measures the plant at `freqs` with sines of `amplitude` N, on `threads` threads.
pub fn plant(cfg: &Config, freqs: &[f64], amplitude: f64, threads: usize) -> Result<Vec<Point>> {
    if !(amplitude > 0.0 && amplitude.is_finite()) {
        return Err(Error::Config(format!(
            "probe amplitude {amplitude}: must be positive"
        )));
    }
    let ts = cfg.control.sample_time;
    let base = thrusts(cfg, None)?;
    let nyquist = 0.5 / ts;
    // `None`: fewer than 3 whole periods fit in the run after its first fifth.
    let one = |hz: f64| -> Result<Option<Point>> {
        let n = base.len();
        let k0 = (n / 5).max(1);
        let period = 1.0 / (hz * ts);
        let periods = ((n - k0.min(n)) as f64 / period).floor();
        if periods < 3.0 {
            return Ok(None);
        }
        let y = thrusts(cfg, Some(Probe { amplitude, hz }))?;
        let len = ((periods * period).round() as usize).min(y.len().min(n) - k0);
        let w = 2.0 * PI * hz * ts;
        let at_nyquist = hz == nyquist;
        let (mut u, mut r) = (C(0.0, 0.0), C(0.0, 0.0));
        for k in k0..k0 + len {
            // At the Nyquist frequency the kernel is exactly (-1)^k: P is real there.
            let e = if at_nyquist {
                C(if k % 2 == 0 { 1.0 } else { -1.0 }, 0.0)
            } else {
                C((w * k as f64).cos(), -(w * k as f64).sin())
            };
            let uk = amplitude * (w * k as f64).cos();
            u = u.add(e.mul(C(uk, 0.0)));
            r = r.add(e.mul(C(y[k] - base[k], 0.0)));
        }
        let p = r.div(u);
        let im = if at_nyquist { 0.0 } else { p.1 };
        Ok(Some(Point { hz, re: p.0, im }))
    };
    let chunk = freqs.len().div_ceil(threads.max(1)).max(1);
    let results: Vec<Result<Vec<Point>>> = std::thread::scope(|s| {
        let handles: Vec<_> = freqs
            .chunks(chunk)
            .map(|c| {
                s.spawn(move || {
                    c.iter()
                        .filter_map(|&f| one(f).transpose())
                        .collect::<Result<Vec<_>>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(Error::Config("a measurement thread failed".into())))
            })
            .collect()
    });
    let mut out = Vec::with_capacity(freqs.len());
    for r in results {
        out.extend(r?);
    }
    if out.len() < 2 {
        return Err(Error::Config(
            "the run is too short to measure the force loop at two frequencies".into(),
        ));
    }
    Ok(out)
}

/// A law's small-signal controller: fuzzy-pi's PI `u(k) = K_P e(k) + K_I Ts sum e`, its
/// proportional path through the fuzzy PI's first-order EC filter (time constant `ec_filter`,
/// `ec_f(k) = ec_f(k-1) + (ec(k) - ec_f(k-1)) Ts / (tf + Ts)`) if it has one. The positional
/// fuzzy PI adds a proportional path that bypasses the filter (`kp_direct = k_fp k_e`) and a
/// derivative on the filtered error rate (`kd = k_fp k_ec`); both are 0 for the other laws.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Law {
    /// Proportional gain (through the EC filter, when there is one).
    pub kp: f64,
    /// Integral gain (1/s).
    pub ki: f64,
    /// The EC filter's time constant (s), for the fuzzy PIs.
    pub ec_filter: Option<f64>,
    /// Proportional gain that bypasses the filter.
    pub kp_direct: f64,
    /// Derivative gain (s) on the filtered error rate.
    pub kd: f64,
}

impl Law {
    /// A PI `(kp, ki)` with the proportional path through the EC filter `ec_filter`.
    pub fn pi(kp: f64, ki: f64, ec_filter: Option<f64>) -> Law {
        Law {
            kp,
            ki,
            ec_filter,
            kp_direct: 0.0,
            kd: 0.0,
        }
    }

    /// `(F(z), R(z))` at `z = e^{jwTs}`: `C = K_P F + R`, with `R` the integral, the direct
    /// proportional and the filtered derivative paths.
    fn parts(&self, hz: f64, ts: f64) -> (C, C) {
        let w = 2.0 * PI * hz * ts;
        let z = C(w.cos(), w.sin());
        let f = match self.ec_filter {
            Some(tf) => {
                let a = tf / (tf + ts);
                C(1.0 - a, 0.0).mul(z.div(z.add(C(-a, 0.0))))
            }
            None => C(1.0, 0.0),
        };
        let integral = C(self.ki * ts, 0.0).mul(z.div(z.add(C(-1.0, 0.0))));
        // (1 - 1/z) / Ts, through the filter.
        let derivative = C(1.0, 0.0)
            .add(C(-1.0, 0.0).div(z))
            .mul(C(self.kd / ts, 0.0))
            .mul(f);
        (f, integral.add(C(self.kp_direct, 0.0)).add(derivative))
    }

    fn at(&self, hz: f64, ts: f64) -> C {
        let (f, r) = self.parts(hz, ts);
        C(self.kp, 0.0).mul(f).add(r)
    }
}

/// The phases of `values` (radians), unwrapped along them: each within half a turn of the one
/// before.
fn unwrapped(values: impl Iterator<Item = C>) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for v in values {
        let mut a = v.arg();
        if let Some(&last) = out.last() {
            while a - last > PI {
                a -= 2.0 * PI;
            }
            while a - last < -PI {
                a += 2.0 * PI;
            }
        }
        out.push(a);
    }
    out
}

/// What the loop of a law (a PI, or a fuzzy PI near zero error) with the measured plant gives.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Margins {
    /// The controller.
    pub law: Law,
    /// Gain margin (dB): the smallest over the phase crossovers (`None`: none measured).
    pub gain_margin_db: Option<f64>,
    /// Its frequency (Hz).
    pub phase_crossover_hz: Option<f64>,
    /// Phase margin (degrees): the smallest over the gain crossovers.
    pub phase_margin_deg: Option<f64>,
    /// Its frequency (Hz).
    pub gain_crossover_hz: Option<f64>,
    /// The largest `|1 / (1 + L)|` measured (dB).
    pub sensitivity_peak_db: f64,
    /// The smallest `K_P > 0` with `L = -1` at `K_I` fixed: on the stability boundary, where
    /// the loop turns unstable if it is stable below (`None`: none in the frequencies
    /// measured).
    pub predicted_kp_limit: Option<f64>,
}

/// The loop of `law` on the measured `plant` (sample time `ts`).
pub fn margins(plant: &[Point], law: Law, ts: f64) -> Margins {
    let loops: Vec<(f64, C)> = plant
        .iter()
        .map(|p| (p.hz, law.at(p.hz, ts).mul(C(p.re, p.im))))
        .collect();
    let phase = unwrapped(loops.iter().map(|(_, l)| *l));
    let between = |i: usize, t: f64| -> f64 { t.clamp(0.0, 1.0) + i as f64 };
    let interp = |x: f64, f: &dyn Fn(usize) -> f64| -> f64 {
        let i = (x.floor() as usize).min(loops.len().saturating_sub(2));
        let t = x - i as f64;
        f(i) + (f(i + 1) - f(i)) * t
    };
    let hz = |x: f64| interp(x, &|i| loops[i].0.ln()).exp();
    let (mut gain_cross, mut phase_cross) = (Vec::new(), Vec::new());
    // Within 1e-9 rad of -180 degrees counts as on it (the Nyquist point is real).
    let on = |p: f64| if p.abs() < 1e-9 { 0.0 } else { p };
    for i in 0..loops.len().saturating_sub(1) {
        let (m0, m1) = (loops[i].1.abs().ln(), loops[i + 1].1.abs().ln());
        if (m0 >= 0.0) != (m1 >= 0.0) {
            gain_cross.push(between(i, m0 / (m0 - m1)));
        }
        // Every odd multiple of -180 degrees the unwrapped phase passes.
        let (p0, p1) = (phase[i], phase[i + 1]);
        let turns = |p: f64| ((p + PI) / (2.0 * PI)).floor();
        if turns(p0) != turns(p1) || on(p1 + PI) == 0.0 {
            let target = if on(p1 + PI) == 0.0 {
                p1
            } else {
                (turns(p0.max(p1)) * 2.0 - 1.0) * PI
            };
            let t = if p1 == p0 {
                1.0
            } else {
                (target - p0) / (p1 - p0)
            };
            phase_cross.push(between(i, t));
        }
    }
    // The margin at a crossing: the loop gain below 0 dB at a phase crossover, the phase's
    // distance from the nearest odd multiple of -180 degrees at a gain crossover.
    let gain_db = |x: f64| -20.0 * interp(x, &|i| loops[i].1.abs().log10());
    let phase_deg = |x: f64| {
        let d = (interp(x, &|i| phase[i]) + PI).rem_euclid(2.0 * PI);
        d.min(2.0 * PI - d).to_degrees()
    };
    // The smallest margin over the crossings, and where it is.
    let smallest = |crossings: &[f64], margin: &dyn Fn(f64) -> f64| -> Option<(f64, f64)> {
        crossings
            .iter()
            .map(|&x| (x, margin(x)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let gm = smallest(&phase_cross, &gain_db);
    let pm = smallest(&gain_cross, &phase_deg);
    let sensitivity_peak_db = loops
        .iter()
        .map(|(_, l)| -20.0 * l.add(C(1.0, 0.0)).abs().log10())
        .fold(f64::NEG_INFINITY, f64::max);
    // L = -1  <=>  K_P = (-1/P - I) / F: real where its imaginary part changes sign.
    let k: Vec<C> = plant
        .iter()
        .map(|p| {
            let (f, i) = law.parts(p.hz, ts);
            C(-1.0, 0.0)
                .div(C(p.re, p.im))
                .add(i.mul(C(-1.0, 0.0)))
                .div(f)
        })
        .collect();
    let real = |c: C| c.1.abs() <= 1e-9 * c.abs();
    let on_axis = k.iter().filter(|c| real(**c)).map(|c| c.0);
    let crossing = (0..k.len().saturating_sub(1))
        .filter(|&i| !real(k[i]) && !real(k[i + 1]) && (k[i].1 > 0.0) != (k[i + 1].1 > 0.0))
        .map(|i| {
            let t = k[i].1 / (k[i].1 - k[i + 1].1);
            k[i].0 + (k[i + 1].0 - k[i].0) * t
        });
    let predicted_kp_limit = on_axis
        .chain(crossing)
        .filter(|kp| *kp > 0.0)
        .fold(None, |m: Option<f64>, kp| Some(m.map_or(kp, |m| m.min(kp))));
    Margins {
        law,
        gain_margin_db: gm.map(|(_, m)| m),
        phase_crossover_hz: gm.map(|(x, _)| hz(x)),
        phase_margin_deg: pm.map(|(_, m)| m),
        gain_crossover_hz: pm.map(|(x, _)| hz(x)),
        sensitivity_peak_db,
        predicted_kp_limit,
    }
}

/// Whether the PI `(kp, ki)` keeps the force loop stable in the simulation (no interference):
/// its RMS force error stays below 50 N (a few N when stable; hundreds, or a refused step, when
/// not).
fn stable_in_simulation(cfg: &Config, kp: f64, ki: f64) -> bool {
    let mut c = cfg.clone();
    c.control.force_pi.kp = kp;
    c.control.force_pi.ki = ki;
    let Ok(sim) = Simulation::new(&c, ForceLaw::Pi, false, 0, None) else {
        return false;
    };
    match sim.run() {
        Ok(samples) => {
            let m = crate::scenario::metrics(&samples, cfg.simulation.metrics_after);
            m.force_error_rms_n.is_finite() && m.force_error_rms_n < 50.0
        }
        Err(_) => false,
    }
}

/// The proportional gain at which the simulated PI loop (`K_I` fixed at `ki`) turns unstable,
/// by bisection between `lo` (stable) and `hi` to within `tolerance`; `None` if `hi` is stable
/// or `lo` is not.
pub fn simulated_kp_limit(cfg: &Config, ki: f64, lo: f64, hi: f64, tolerance: f64) -> Option<f64> {
    if !stable_in_simulation(cfg, lo, ki) || stable_in_simulation(cfg, hi, ki) {
        return None;
    }
    let (mut lo, mut hi) = (lo, hi);
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        if stable_in_simulation(cfg, mid, ki) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// What `compare` reports of the force loop in the frequency domain.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FrequencyResponse {
    /// The configured PI's gain margin (dB).
    pub gain_margin_db: Option<f64>,
    /// The configured PI's phase margin (degrees).
    pub phase_margin_deg: Option<f64>,
    /// The configured PI's sensitivity peak (dB).
    pub sensitivity_peak_db: f64,
    /// The proportional gain at which the simulated PI loop turns unstable (`K_I` as
    /// configured; no interference).
    pub simulated_kp_limit: Option<f64>,
    /// The same limit predicted from the measured plant.
    pub predicted_kp_limit: Option<f64>,
    /// Each law's small-signal loop ([`law_margins`]: `pi`, `pi_matched`, `fuzzy_pi` and
    /// `fuzzy_pi_positional` near zero error, the fuzzy PIs' filtered paths through the EC
    /// filter).
    pub laws: Vec<(String, Margins)>,
    /// The stability boundary at fixed `K_I`: `[K_I, smallest K_P > 0 with L = -1]` for the
    /// PI on the measured plant (the largest stable K_P where the loop is stable below it).
    pub region: Vec<[f64; 2]>,
    /// The plant measured.
    pub plant: Vec<Point>,
    /// The laws at the paper's literal settings on the same measured plant (filled by
    /// `compare`; the plant was measured under the configured position law, not the paper's
    /// PID, which moves the mechanism differently). The paper's incremental fuzzy PI has a
    /// small-signal K_P above the PI's limit: unstable near zero error, its loop is held only
    /// by EC's saturation.
    pub paper_laws: Vec<(String, Margins)>,
    /// The plant identified as a sampled state-space model, and the PI's stability limit and
    /// region fuzzy-pi's sampled-loop analysis finds on it ([`crate::loop_model`]).
    pub loop_model: Option<crate::loop_model::LoopModel>,
    /// Why the plant was not identified, if it was not (too few frequencies on a short run).
    pub loop_model_error: Option<String>,
    /// The probe's amplitude (N).
    pub probe_amplitude_n: f64,
}

/// Each law's small-signal loop on `plant` under `cfg` (the laws' own gains, the fuzzy PIs'
/// filtered paths through the configured EC filter). For the positional fuzzy PI the
/// predicted limit is left out: it would scale only its filtered proportional path.
pub fn law_margins(cfg: &Config, plant: &[Point]) -> Vec<(String, Margins)> {
    let ts = cfg.control.sample_time;
    let f = cfg.control.fuzzy.ec_filter;
    let filter = (f > 0.0).then_some(f);
    [
        ForceLaw::Pi,
        ForceLaw::PiMatched,
        ForceLaw::FuzzyPi,
        ForceLaw::FuzzyPiPositional,
    ]
    .iter()
    .filter_map(|&law| {
        let g = law.small_signal(cfg)?;
        // The PIs' proportional path is direct, the fuzzy PI's filtered: either is the `kp`
        // the predicted limit scales.
        let l = match law {
            ForceLaw::Pi | ForceLaw::PiMatched | ForceLaw::Feedforward => {
                Law::pi(g.kp_direct, g.ki, None)
            }
            ForceLaw::FuzzyPi => Law::pi(g.kp_filtered, g.ki, filter),
            ForceLaw::FuzzyPiPositional => Law {
                kp: g.kp_filtered,
                ki: g.ki,
                ec_filter: filter,
                kp_direct: g.kp_direct,
                kd: g.kd,
            },
        };
        let mut m = margins(plant, l, ts);
        if law == ForceLaw::FuzzyPiPositional {
            m.predicted_kp_limit = None;
        }
        Some((law.name().to_string(), m))
    })
    .collect()
}

/// The frequency response of `cfg`'s force loop: the plant at `n` frequencies (and the
/// Nyquist one), each law's margins, the stable region's edge, and the simulated limit.
pub fn analyse(cfg: &Config, n: usize, threads: usize) -> Result<FrequencyResponse> {
    const AMPLITUDE: f64 = 2.0;
    let ts = cfg.control.sample_time;
    let plant = plant(cfg, &frequencies(cfg, n), AMPLITUDE, threads)?;
    let (kp, ki) = (cfg.control.force_pi.kp, cfg.control.force_pi.ki);
    let laws = law_margins(cfg, &plant);
    let pi = margins(&plant, Law::pi(kp, ki, None), ts);
    let kis: Vec<f64> = [0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0]
        .iter()
        .map(|f| f * ki.max(1e-9))
        .collect();
    let (loop_model, loop_model_error) = match crate::loop_model::identify(&plant, ts, ki, &kis) {
        Ok(m) => (Some(m), None),
        Err(e) => (None, Some(e.to_string())),
    };
    let region = kis
        .iter()
        .filter_map(|&k| {
            let l = Law::pi(1.0, k, None);
            margins(&plant, l, ts).predicted_kp_limit.map(|p| [k, p])
        })
        .collect();
    Ok(FrequencyResponse {
        gain_margin_db: pi.gain_margin_db,
        phase_margin_deg: pi.phase_margin_deg,
        sensitivity_peak_db: pi.sensitivity_peak_db,
        simulated_kp_limit: simulated_kp_limit(cfg, ki, kp, 20.0 * kp.max(0.5), 0.05),
        predicted_kp_limit: pi.predicted_kp_limit,
        laws,
        region,
        plant,
        paper_laws: Vec::new(),
        loop_model,
        loop_model_error,
        probe_amplitude_n: AMPLITUDE,
    })
}

/// Writes `frequency.csv` (the plant and each law's loop) and `fig_bode.svg` into `dir`.
pub fn write(dir: &std::path::Path, r: &FrequencyResponse, ts: f64) -> std::io::Result<()> {
    let mut text = String::from("hz,plant_db,plant_deg");
    for (name, _) in &r.laws {
        text += &format!(",{name}_loop_db,{name}_loop_deg");
    }
    text += "\n";
    let loops: Vec<Vec<C>> = r
        .laws
        .iter()
        .map(|(_, m)| {
            r.plant
                .iter()
                .map(|p| m.law.at(p.hz, ts).mul(C(p.re, p.im)))
                .collect()
        })
        .collect();
    let db = |c: C| 20.0 * c.abs().log10();
    for (i, p) in r.plant.iter().enumerate() {
        let c = C(p.re, p.im);
        text += &format!("{},{},{}", p.hz, db(c), c.arg().to_degrees());
        for l in &loops {
            text += &format!(",{},{}", db(l[i]), l[i].arg().to_degrees());
        }
        text += "\n";
    }
    std::fs::write(dir.join("frequency.csv"), text)?;
    bode(&dir.join("fig_bode.svg"), r, &loops).map_err(|e| std::io::Error::other(e.to_string()))
}

/// The Bode plot: magnitude (dB) and phase (degrees) of the plant and of each law's loop.
fn bode(path: &std::path::Path, r: &FrequencyResponse, loops: &[Vec<C>]) -> fuzzy_core::plot::Plot {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (1000, 800)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, bottom) = root.split_vertically(400);
    let hz: Vec<f64> = r.plant.iter().map(|p| p.hz).collect();
    let (lo, hi) = (hz[0], hz[hz.len() - 1]);
    let plant: Vec<C> = r.plant.iter().map(|p| C(p.re, p.im)).collect();
    let mut series: Vec<(String, &[C], RGBColor)> = vec![("plant P".into(), &plant, BLACK)];
    let colours = [
        RGBColor(30, 120, 200),
        RGBColor(90, 170, 90),
        RGBColor(200, 30, 30),
    ];
    for ((name, _), (l, c)) in r.laws.iter().zip(loops.iter().zip(colours)) {
        series.push((format!("loop C P, {name}"), l, c));
    }
    let mut mag = ChartBuilder::on(&top)
        .caption(
            "Branch 6's force loop: plant (u_F to measured thrust) and loops",
            ("sans-serif", 16),
        )
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d((lo..hi).log_scale(), -30.0..30.0)?;
    mag.configure_mesh()
        .x_desc("frequency [Hz]")
        .y_desc("magnitude [dB]")
        .draw()?;
    for (name, s, c) in &series {
        let c = *c;
        mag.draw_series(LineSeries::new(
            hz.iter()
                .zip(s.iter())
                .map(|(f, v)| (*f, (20.0 * v.abs().log10()).clamp(-30.0, 30.0))),
            c.stroke_width(2),
        ))?
        .label(name.clone())
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], c));
    }
    mag.configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    let mut ph = ChartBuilder::on(&bottom)
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(50)
        .build_cartesian_2d((lo..hi).log_scale(), -270.0..90.0)?;
    ph.configure_mesh()
        .x_desc("frequency [Hz]")
        .y_desc("phase [deg]")
        .draw()?;
    for (_, s, c) in &series {
        let pts: Vec<(f64, f64)> = hz
            .iter()
            .zip(unwrapped(s.iter().copied()))
            .map(|(f, a)| (*f, a.to_degrees()))
            .collect();
        ph.draw_series(LineSeries::new(pts, c.stroke_width(2)))?;
    }
    ph.draw_series(LineSeries::new(
        [(lo, -180.0), (hi, -180.0)],
        BLACK.mix(0.4),
    ))?;
    root.present()?;
    Ok(())
}
