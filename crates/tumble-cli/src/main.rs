//! `tumble`: the command-line front end of the tumble library.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod csvio;
mod observe_cmd;
mod plot;
mod progress_bar;
mod scenario;
mod simulate_cmd;
mod spectrum_cmd;
mod spin;
use observe_cmd::{ObserveArgs, run_observe};
use simulate_cmd::{SimulateArgs, run_simulate};
use spectrum_cmd::{SpectrumArgs, run_spectrum};
use spin::{SpinArgs, run_spin, run_table1};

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

#[derive(Subcommand)]
enum Command {
    /// Solve a torque-free spin state and print its component periods in both conventions.
    Spin(SpinArgs),
    /// The four rotation states of the paper's Table 1, solved from their L-convention periods.
    /// Render the lightcurve of a scenario (shape, spin, geometry, scattering law, times).
    Simulate(SimulateArgs),
    /// Spectrum of a time series (fft, dirty, clean, lomb-scargle) with peaks and a plot.
    Spectrum(SpectrumArgs),
    /// Apply an observing run (nightly windows, random losses, Gaussian noise) to a lightcurve CSV.
    Observe(ObserveArgs),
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
        Command::Table1 { json } => run_table1(json),
        Command::Observe(args) => run_observe(&args),
        Command::Spectrum(args) => run_spectrum(&args),
        Command::Simulate(args) => run_simulate(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
