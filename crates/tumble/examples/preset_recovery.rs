//! Injection and recovery of the `analyze_many` presets on the synthetic survey: for each preset,
//! the time per object on one core and how often it flags the tumblers and the principal-axis
//! controls, finds the true lattice, and (when it reads) puts the true state first, each with its
//! Wilson 95% interval. The table of the `batch` module docs is its output.
//!
//! ```text
//! cargo run --release -p tumble --example preset_recovery -- --objects 300 --presets quick,screen
//! ```
//!
//! Options: `--objects N` (default 300), `--first K` (first case, default 0), `--seed S`
//! (default 1), `--points P` (default 300), `--presets a,b` (default `quick,screen`).

use std::time::Instant;

use tumble::batch::{self, ObjectRow, Preset, SurveyTruth};
use tumble::progress::NoProgress;
use tumble::recovery::{LatticeMatch, Rate, lattice_match};

/// A recovered reading is the true state when its mode agrees and `P_phi_L` and `P_psi` agree to
/// this (relative): the harness's tolerance for a period read from a 300-point campaign.
const SAME_PERIOD_REL: f64 = 0.01;
/// A fitted frequency is on the true lattice within this many standard errors plus
/// `LATTICE_TOL_RESOLUTIONS` of the resolution `1/T` (the recovery harness's rule).
const LATTICE_TOL_SIGMAS: f64 = 3.0;
const LATTICE_TOL_RESOLUTIONS: f64 = 0.1;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    match args.iter().position(|a| a == name) {
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("{name} needs a value")),
        None => default,
    }
}

fn rate(r: Rate) -> String {
    format!(
        "{}/{} ({:.1}%, 95% {:.1}-{:.1}%)",
        r.k,
        r.n,
        100.0 * r.fraction,
        100.0 * r.lo,
        100.0 * r.hi
    )
}

#[derive(Default)]
struct Tally {
    tumblers: usize,
    flagged: usize,
    controls: usize,
    controls_flagged: usize,
    lattice: usize,
    best_true: usize,
    cannot_answer: usize,
    failed: usize,
}

impl Tally {
    fn add(&mut self, row: &ObjectRow, truth: &SurveyTruth, span_days: f64) {
        self.failed += usize::from(row.error.is_some());
        self.cannot_answer += usize::from(row.cannot_answer);
        let Some(mode) = truth.mode else {
            self.controls += 1;
            self.controls_flagged += usize::from(row.tumbling);
            return;
        };
        self.tumblers += 1;
        self.flagged += usize::from(row.tumbling);
        if let (Some(f1), Some(f2), Some(s1), Some(s2)) =
            (row.f1_cpd, row.f2_cpd, row.sigma_f1_cpd, row.sigma_f2_cpd)
        {
            let tol =
                [s1, s2].map(|s| LATTICE_TOL_SIGMAS * s + LATTICE_TOL_RESOLUTIONS / span_days);
            let truth_cpd = [1.0 / truth.p_phi_l_days, 1.0 / truth.p_psi_days];
            if lattice_match([f1, f2], tol, truth_cpd, mode) != LatticeMatch::None {
                self.lattice += 1;
            }
        }
        let near =
            |a: Option<f64>, b: f64| a.is_some_and(|a| ((a - b) / b).abs() < SAME_PERIOD_REL);
        if row.reading_mode == Some(mode.name())
            && near(row.p_phi_l_days, truth.p_phi_l_days)
            && near(row.p_psi_days, truth.p_psi_days)
        {
            self.best_true += 1;
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = arg(&args, "--objects", 300);
    let first: usize = arg(&args, "--first", 0);
    let seed: u64 = arg(&args, "--seed", 1);
    let points: usize = arg(&args, "--points", 300);
    let presets: String = arg(&args, "--presets", "quick,screen".to_string());
    let presets: Vec<Preset> = presets
        .split(',')
        .map(|p| Preset::from_name(p).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    let survey = batch::synthetic_survey(n, first, points, seed, &NoProgress);
    let objects = survey.objects();
    println!(
        "{} objects of the synthetic survey (seed {seed}, cases {first}..), at most {points} points, one core",
        objects.len()
    );
    for preset in presets {
        let opts = preset.options();
        let mut tally = Tally::default();
        let mut seconds = Vec::with_capacity(objects.len());
        for k in 0..objects.len() {
            let points = objects.object(k);
            let start = Instant::now();
            let row = batch::analyze_object(&points, &opts);
            seconds.push(start.elapsed().as_secs_f64());
            let (lo, hi) = points
                .t_days
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &t| {
                    (lo.min(t), hi.max(t))
                });
            tally.add(&row, &survey.truth[k], hi - lo);
        }
        let total: f64 = seconds.iter().sum();
        seconds.sort_by(f64::total_cmp);
        let median = seconds[seconds.len() / 2];
        println!("{}:", preset.name());
        println!(
            "  time per object: mean {:.1} ms, median {:.1} ms ({:.1} objects per second)",
            1e3 * total / objects.len() as f64,
            1e3 * median,
            objects.len() as f64 / total
        );
        for (what, k, n) in [
            ("tumblers flagged", tally.flagged, tally.tumblers),
            ("controls flagged", tally.controls_flagged, tally.controls),
            ("true lattice", tally.lattice, tally.tumblers),
            (
                "best reading the true state",
                tally.best_true,
                tally.tumblers,
            ),
        ] {
            println!("  {what}: {}", rate(Rate::new(k, n)));
        }
        println!(
            "  cannot answer: {}, failed: {}",
            tally.cannot_answer, tally.failed
        );
    }
}
