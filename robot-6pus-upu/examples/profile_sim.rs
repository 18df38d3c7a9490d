//! Runs the default scenario (fuzzy PI, no interference) N times, for profilers:
//! `cargo run --release -p robot-6pus-upu --example profile_sim -- N`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // a profiling driver stops on a broken fixture
use robot_6pus_upu::config::Config;
use robot_6pus_upu::control::ForceLaw;
use robot_6pus_upu::sim::Simulation;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let cfg = Config::default_config().unwrap();
    let engine = fuzzy_core::Engine::from_yaml_str(fuzzy_core::io::yaml::PAPER_TABLE1).unwrap();
    let t = std::time::Instant::now();
    let mut samples = 0;
    for _ in 0..n {
        samples += Simulation::new(&cfg, ForceLaw::FuzzyPi, false, 1, Some(&engine))
            .unwrap()
            .run()
            .unwrap()
            .len();
    }
    let wall = t.elapsed().as_secs_f64() / n as f64;
    println!(
        "{samples} samples, {:.1} ms per 8.5 s scenario ({:.0}x real time)",
        wall * 1e3,
        8.5 / wall
    );
}
