//! Writes the three benchmark series of [`tumble::benchmark`] as CSV (`t_days,mag,err`):
//! `cargo run -p tumble --example benchmark_series -- DIR` makes `DIR/small.csv`,
//! `DIR/large.csv` and `DIR/ideal.csv`, the same bytes on every machine.
use std::fmt::Write as _;
use tumble::benchmark::{BenchmarkSet, points};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .ok_or("usage: benchmark_series DIR (the folder the three CSV files go to)")?;
    std::fs::create_dir_all(&dir)?;
    for set in BenchmarkSet::ALL {
        let (t, y, e) = points(set);
        let mut text = String::from("t_days,mag,err\n");
        for ((t, y), e) in t.iter().zip(&y).zip(&e) {
            writeln!(text, "{t:.8},{y:.6},{e:.3}")?;
        }
        let path = std::path::Path::new(&dir).join(format!("{}.csv", set.name()));
        std::fs::write(&path, text)?;
        println!("{}: {} points", path.display(), t.len());
    }
    Ok(())
}
