//! Wall time of the blind analysis (default options) on the harness's campaigns of 1500-2000
//! points: the median and the 95th percentile. `cargo run --release --example time_many -- 40`
use std::time::Instant;
use tumble::analysis::{AnalysisOptions, analyze};
use tumble::progress::NoProgress;
use tumble::recovery::{Pattern, RecoveryOptions, draw_case, observe};

fn main() {
    let want: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(40);
    let opts = RecoveryOptions {
        seed: 11,
        patterns: vec![Pattern::Campaign],
        ..RecoveryOptions::default()
    };
    let mut times = Vec::new();
    let mut i = 0;
    while times.len() < want && i < 20 * want {
        let c = draw_case(&opts, i);
        i += 1;
        let Ok(obs) = observe(&c) else { continue };
        if obs.t_days.len() < 1500 {
            continue;
        }
        let data = obs.fit_data().unwrap();
        let t = Instant::now();
        let _ = analyze(&data, &AnalysisOptions::default(), &NoProgress);
        times.push((t.elapsed().as_secs_f64(), data.len()));
    }
    let mut s: Vec<f64> = times.iter().map(|t| t.0).collect();
    s.sort_by(f64::total_cmp);
    let q = |p: f64| s[((s.len() - 1) as f64 * p).round() as usize];
    let mean_n = times.iter().map(|t| t.1).sum::<usize>() as f64 / times.len() as f64;
    println!(
        "{} analyses of {:.0} points on average: median {:.2} s, 95th percentile {:.2} s, max {:.2} s",
        s.len(),
        mean_n,
        q(0.5),
        q(0.95),
        s[s.len() - 1]
    );
}
