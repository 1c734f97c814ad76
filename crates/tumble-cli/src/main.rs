//! `tumble`: the command-line front end of the tumble library.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// `println!` that ends the process quietly when stdout is closed (e.g. `tumble ... | head`)
/// instead of panicking on the broken pipe.
macro_rules! outln {
    () => {
        $crate::print_line(format_args!(""))
    };
    ($($arg:tt)*) => {
        $crate::print_line(format_args!($($arg)*))
    };
}

fn print_line(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    if let Err(e) = writeln!(std::io::stdout().lock(), "{args}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to standard output: {e}");
        std::process::exit(1);
    }
}

mod analyze_cmd;
mod analyze_many_cmd;
mod analyze_report;
mod csvio;
mod html;
mod identify_cmd;
mod invert_cmd;
mod invert_report;
mod observe_cmd;
mod output;
mod parquet_io;
mod plot;
mod progress_bar;
mod recovery_cmd;
mod recovery_report;
mod reproduce_cmd;
mod reproduce_report;
mod scenario;
mod simulate_cmd;
mod spectrum_cmd;
mod spin;
mod view_cmd;
use analyze_cmd::{AnalyzeArgs, run_analyze};
use analyze_many_cmd::{AnalyzeManyArgs, SurveyArgs, run_analyze_many, run_survey};
use identify_cmd::{IdentifyArgs, run_identify};
use invert_cmd::{InvertArgs, run_invert};
use observe_cmd::{ObserveArgs, run_observe};
use recovery_cmd::{RecoveryArgs, run_recovery};
use reproduce_cmd::{ReproduceArgs, run_reproduce};
use simulate_cmd::{SimulateArgs, run_simulate};
use spectrum_cmd::{SpectrumArgs, run_spectrum};
use spin::{SpinArgs, run_spin, run_table1};
use view_cmd::{ViewArgs, run_view};

#[derive(Parser)]
#[command(
    name = "tumble",
    version,
    about = "Tumbling (NPA) rotation of asteroids and comet nuclei"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

// Every subcommand takes `--flag -3` as a value (and so says what is wrong with it), not as an
// unknown flag.
#[derive(Subcommand)]
enum Command {
    /// Regenerate the paper's Section 3 (Tables 1-2, Figures 1-6, report.html) on built-in defaults.
    #[command(allow_negative_numbers = true)]
    Reproduce(ReproduceArgs),
    /// Name spectral peaks as n/P_phi + m/P_psi in both conventions (the paper's Table 2 labels).
    #[command(allow_negative_numbers = true)]
    Identify(IdentifyArgs),
    /// Solve a torque-free spin state and print its component periods in both conventions.
    #[command(allow_negative_numbers = true)]
    Spin(SpinArgs),
    /// Render the lightcurve of a scenario (shape, spin, geometry, scattering law, times).
    #[command(allow_negative_numbers = true)]
    Simulate(SimulateArgs),
    /// The interactive view of a scenario: the tumbling body with M, the spin vector, the
    /// principal axes, the Sun and the observer, and the linked lightcurve (view.html, offline).
    #[command(allow_negative_numbers = true)]
    View(ViewArgs),
    /// Spectrum of a time series (fft, dirty, clean, lomb-scargle) with peaks and a plot.
    #[command(allow_negative_numbers = true)]
    Spectrum(SpectrumArgs),
    /// Analyze a lightcurve (ALCDEF or CSV): one- and two-period Fourier fits, spectra, and the
    /// physical readings of the two base frequencies; report.html, plots, summary.json.
    #[command(allow_negative_numbers = true)]
    Analyze(AnalyzeArgs),
    /// Analyze every object of a Parquet table (list columns t, mag, optional err and block), one
    /// row of results each (verdict, f1, f2 and their errors, Delta BIC, the best reading),
    /// streamed by row group into a Parquet file.
    #[command(allow_negative_numbers = true)]
    AnalyzeMany(AnalyzeManyArgs),
    /// Write a synthetic survey (random tumblers and principal-axis controls, seeded) as Parquet,
    /// in the layout `analyze-many` reads, with each object's truth.
    #[command(allow_negative_numbers = true)]
    Survey(SurveyArgs),
    /// Physical-model inversion: fit a tumbling (or principal-axis) ellipsoid to the photometry,
    /// fixed geometry or an ephemeris, seeded by the blind analysis (solutions.json, scenarios,
    /// plots, report.html).
    #[command(allow_negative_numbers = true)]
    Invert(Box<InvertArgs>),
    /// Injection and recovery: random tumblers and principal-axis controls, observed as observers
    /// do, analysed blind, scored against the truth (cases.csv, summary.md, recovery curves).
    #[command(allow_negative_numbers = true)]
    Recovery(RecoveryArgs),
    /// Apply an observing run (nightly windows, random losses, Gaussian noise) to a lightcurve CSV.
    #[command(allow_negative_numbers = true)]
    Observe(ObserveArgs),
    /// The four rotation states of the paper's Table 1, solved from their L-convention periods.
    #[command(allow_negative_numbers = true)]
    Table1 {
        /// Print JSON (a list of objects) instead of a table.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Spin(args) => run_spin(&args),
        Command::Reproduce(args) => run_reproduce(&args),
        Command::Identify(args) => run_identify(&args),
        Command::Table1 { json } => run_table1(json),
        Command::Observe(args) => run_observe(&args),
        Command::Spectrum(args) => run_spectrum(&args),
        Command::Analyze(args) => run_analyze(&args),
        Command::AnalyzeMany(args) => run_analyze_many(&args),
        Command::Survey(args) => run_survey(&args),
        Command::Simulate(args) => run_simulate(&args),
        Command::View(args) => run_view(&args),
        Command::Recovery(args) => run_recovery(&args),
        Command::Invert(args) => run_invert(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
