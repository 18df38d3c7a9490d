//! Loads the paper's rule base and prints its control surface on a coarse grid, as the paper's
#![allow(clippy::unwrap_used, clippy::expect_used)] // examples stop on bad input with a message
//! Fig. 5 shows it: `cargo run -p examples --example paper_surface`.

use fuzzy_core::Engine;

fn main() -> Result<(), fuzzy_core::Error> {
    let engine = Engine::from_yaml_str(examples::PAPER_TABLE1_YAML)?;
    let s = engine.surface(0, 1, 0, 13, 13, &[0.0, 0.0])?;
    print!("EC\\E ");
    for x in &s.xs {
        print!("{x:>6.1}");
    }
    println!();
    for (j, y) in s.ys.iter().enumerate() {
        print!("{y:>5.1}");
        for i in 0..s.xs.len() {
            print!("{:>6.2}", s.at(i, j).unwrap_or(f64::NAN));
        }
        println!();
    }
    Ok(())
}
