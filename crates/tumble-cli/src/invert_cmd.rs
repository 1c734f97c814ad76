//! `tumble invert`: the physical-model inversion of a lightcurve (`tumble::inversion`), seeded by
//! the blind analysis. Writes every file or none.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use tumble::fitting::FitData;
use tumble::geometry::PositionTable;
use tumble::inversion::{
    EphemerisInput, InversionData, InversionOptions, InversionReport, LawPreset, Seed, SeedChoice,
    invert, parse_seed_hours, seeds_from_analysis, seeds_from_summary_json, time_zero_jd,
};

use crate::analyze_cmd::{AnalyzeArgs, Prepared, input_is_alcdef, prepare};
use crate::invert_report::{EphemerisScenario, Outputs, print_summary, write_outputs};
use crate::output::{Staging, check_out};
use crate::progress_bar::Bar;

#[derive(Args)]
pub struct InvertArgs {
    #[command(flatten)]
    pub data: AnalyzeArgs,
    /// The phase angle of the run, degrees (a fixed geometry); fitted when not given.
    #[arg(long)]
    pub phase_deg: Option<f64>,
    /// Ranked readings of the blind analysis that seed the search (best first).
    #[arg(long, default_value_t = 200)]
    pub seeds: usize,
    /// Seed of the search's random starts.
    #[arg(long, default_value_t = 1)]
    pub search_seed: u64,
    /// Keep the solutions within this many noise widths sqrt(2 nu) of the best chi^2.
    #[arg(long, default_value_t = 1.0)]
    pub noise_widths: f64,
    /// Scenario files and plots written for the best solutions (at most).
    #[arg(long, default_value_t = 5)]
    pub plotted: usize,
    /// JPL Horizons VECTORS file of the body (ecliptic J2000, AU, TDB): with the observer's and
    /// the Sun's, the geometry of every point comes from the ephemeris and the pole is fitted as
    /// ecliptic lambda, beta.
    #[arg(long, requires_all = ["ephemeris_observer", "ephemeris_sun"])]
    pub ephemeris_body: Option<PathBuf>,
    /// Horizons VECTORS file of the observer (e.g. the Earth's geocentre).
    #[arg(long, requires_all = ["ephemeris_body", "ephemeris_sun"])]
    pub ephemeris_observer: Option<PathBuf>,
    /// Horizons VECTORS file of the Sun.
    #[arg(long, requires_all = ["ephemeris_body", "ephemeris_observer"])]
    pub ephemeris_sun: Option<PathBuf>,
    /// JD of the data's time zero, for a time column in plain days (JD and MJD columns need none).
    #[arg(long)]
    pub time_zero_jd: Option<f64>,
    /// The times are already corrected for light time (the ephemeris then does not correct them).
    #[arg(long)]
    pub times_light_time_corrected: bool,
    /// The magnitudes are already reduced to unit distances (absolute magnitudes such as H_r);
    /// otherwise 5 log10(r Delta) from the ephemeris is part of the model.
    #[arg(long)]
    pub reduced_magnitudes: bool,
    /// Scattering law of the final fits: lommel-seeliger (closed form), lambert, hapke-c or
    /// hapke-s (rendered on a tessellated ellipsoid after a closed-form search).
    #[arg(long, value_enum, default_value_t = LawArg::LommelSeeliger)]
    pub law: LawArg,
    /// Resolution of the tessellated ellipsoid for lambert and hapke (8 n^2 facets).
    #[arg(long, default_value_t = 12)]
    pub facet_resolution: usize,
    /// Smallest b/a and c/b fitted (0.02 to 0.99).
    #[arg(long, default_value_t = tumble::inversion::DEFAULT_MIN_AXIS_RATIO)]
    pub min_axis_ratio: f64,
    /// Solutions (best first) given chi^2 profiles of their two periods.
    #[arg(long, default_value_t = 1)]
    pub profiled: usize,
    /// Random starts per seed (shape, pole and phases drawn uniformly), beside the phase grid.
    #[arg(long, default_value_t = 24)]
    pub random_starts: usize,
    /// Short fits per seed from its best starts.
    #[arg(long, default_value_t = 3)]
    pub fits_per_seed: usize,
    /// Fits polished to convergence per model kind (LAM, SAM, principal axis).
    #[arg(long, default_value_t = 4)]
    pub polished_per_model: usize,
    /// When the best fit's reduced chi^2 exceeds this, search again from the best tumblers'
    /// periods and every reading with the same allowed lines, with at least 12 short fits
    /// per seed (a fit that misses real structure is often a wrong local minimum).
    #[arg(long, value_name = "X", default_value_t = tumble::inversion::RESTART_REDUCED_CHI2)]
    pub restart_above_reduced_chi2: f64,
    /// Never restart the search, however poor the best fit.
    #[arg(long)]
    pub no_restart: bool,
    /// Extra seeds, each MODE:P_PHI_L,P_PSI in hours (MODE is LAM or SAM; PA:P for a
    /// principal-axis rotator), e.g. a published solution; repeat the flag for more.
    #[arg(long = "seed-hours", value_name = "MODE:P1[,P2]")]
    pub seed_hours: Vec<String>,
    /// Also seed every small reading of the analysis's best frequency pair (f_phi_L, f_psi as
    /// small integer combinations of f1, f2; tens of seeds more): slower, and it finds minima
    /// that the ranked readings leave out.
    #[arg(long, conflicts_with = "analysis")]
    pub lattice_seeds: bool,
    /// Also seed the best K readings of each lattice next to the analysis's adopted one (its
    /// next two two-period candidates and the pairs of its four strongest lines, each ranked as
    /// the analysis ranks its own): for data whose best pair is an alias of the truth. 0 turns
    /// them off.
    #[arg(
        long,
        value_name = "K",
        default_value_t = 0,
        conflicts_with = "analysis"
    )]
    pub alternative_seeds: usize,
    /// Seeds from a prior `tumble analyze` summary (its ranked readings) instead of running the
    /// analysis again.
    #[arg(long, value_name = "SUMMARY.json")]
    pub analysis: Option<PathBuf>,
}

/// The scattering law of `tumble invert`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LawArg {
    LommelSeeliger,
    Lambert,
    HapkeC,
    HapkeS,
}

impl LawArg {
    pub fn preset(self) -> LawPreset {
        match self {
            LawArg::LommelSeeliger => LawPreset::LommelSeeliger,
            LawArg::Lambert => LawPreset::Lambert,
            LawArg::HapkeC => LawPreset::HapkeC,
            LawArg::HapkeS => LawPreset::HapkeS,
        }
    }
}

/// The three position tables, read and parsed (each error names its file).
fn read_tables(args: &InvertArgs) -> Result<Option<[(String, PositionTable); 3]>> {
    let (Some(b), Some(o), Some(s)) = (
        &args.ephemeris_body,
        &args.ephemeris_observer,
        &args.ephemeris_sun,
    ) else {
        return Ok(None);
    };
    let read = |path: &Path| -> Result<(String, PositionTable)> {
        let text =
            fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let table = PositionTable::from_horizons(&path.display().to_string(), &text)
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        Ok((text, table))
    };
    Ok(Some([read(b)?, read(o)?, read(s)?]))
}

pub fn run_invert(args: &InvertArgs) -> Result<()> {
    let opts = InversionOptions {
        phase_deg: args.phase_deg,
        noise_widths: args.noise_widths,
        seed: args.search_seed,
        law: args.law.preset().law(),
        facet_resolution: args.facet_resolution,
        min_axis_ratio: args.min_axis_ratio,
        profiled: args.profiled,
        random_starts: args.random_starts,
        fits_per_seed: args.fits_per_seed,
        polished_per_model: args.polished_per_model,
        restart_above_reduced_chi2: (!args.no_restart).then_some(args.restart_above_reduced_chi2),
        ..InversionOptions::default()
    };
    opts.validate()?;
    if args.seeds == 0 {
        bail!("--seeds must be at least 1");
    }
    let out = &args.data.out;
    check_out(out)?;
    let tables = read_tables(args)?;
    if tables.is_some() && args.phase_deg.is_some() {
        bail!("--phase-deg is for a fixed geometry; the ephemeris gives the phase angle");
    }
    if tables.is_none()
        && (args.time_zero_jd.is_some()
            || args.reduced_magnitudes
            || args.times_light_time_corrected)
    {
        bail!(
            "--time-zero-jd, --reduced-magnitudes and --times-light-time-corrected need the \
             ephemeris (--ephemeris-body, --ephemeris-observer, --ephemeris-sun)"
        );
    }
    if tables.is_some() && input_is_alcdef(&args.data)? {
        bail!(
            "an ephemeris fit of ALCDEF input is not supported: the combined ALCDEF series may \
             already carry light-time (LTCDAYS) and distance (UCORMAG) corrections, which the \
             ephemeris would apply again; give the photometry as CSV (times in JD or MJD as \
             observed, magnitudes as observed or reduced with --reduced-magnitudes)"
        );
    }
    // Seeds given on the command line are checked before any work.
    let extra: Vec<Seed> = args
        .seed_hours
        .iter()
        .map(|s| parse_seed_hours(s).map_err(|e| anyhow::anyhow!("--seed-hours {s:?}: {e}")))
        .collect::<Result<_>>()?;
    // The ranked readings of a prior `tumble analyze --out DIR` summary.
    let prior = match &args.analysis {
        Some(path) => {
            let text = fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            let seeds = seeds_from_summary_json(&text, args.seeds);
            Some(seeds.map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?)
        }
        None => None,
    };
    let p: Prepared = prepare(&args.data)?;
    let mut inv_data = InversionData::from_fit_data(&p.data)?;
    let mut eph_scenario = None;
    if let Some(tables) = &tables {
        let zero_jd = time_zero_jd(&p.loaded.time_scale, args.time_zero_jd)
            .context("--time-zero-jd gives the JD of the zero of a time column in plain days")?;
        let eph = EphemerisScenario {
            reference_jd: zero_jd + p.data.t_ref_days(),
            light_time: !args.times_light_time_corrected,
            reduced: args.reduced_magnitudes,
        };
        inv_data = inv_data.with_ephemeris(EphemerisInput {
            body: tables[0].1.clone(),
            observer: tables[1].1.clone(),
            sun: tables[2].1.clone(),
            reference_jd: eph.reference_jd,
            light_time: eph.light_time,
            reduced_magnitudes: eph.reduced,
        })?;
        eph_scenario = Some(eph);
    }
    let (analysis, mut seeds) = match prior {
        Some(seeds) => (None, seeds),
        None => {
            let reduced;
            let analysed = match inv_data.distance_reduced_mag(&p.loaded.mag) {
                Some(mag) => {
                    reduced = FitData::new(&p.loaded.t_days, &mag, p.loaded.err.as_deref())?
                        .with_groups(&p.loaded.block, &p.loaded.fit_offset)?;
                    &reduced
                }
                None => &p.data,
            };
            let bar = Bar::new("analysis");
            let report = tumble::analysis::analyze(analysed, &p.options, &bar)?;
            bar.finish();
            let choice = SeedChoice {
                ranked: args.seeds,
                lattice: args.lattice_seeds,
                alternative_per_lattice: args.alternative_seeds,
            };
            let bar = Bar::new("alternative lattices");
            let seeds = seeds_from_analysis(analysed, &report, &p.options, choice, &bar)?;
            bar.finish();
            (Some(report), seeds)
        }
    };
    seeds.extend(extra);
    if seeds.is_empty() {
        bail!("the blind analysis found no period to start the inversion from");
    }
    let bar = Bar::new("inversion");
    let t = std::time::Instant::now();
    let inv = invert(&inv_data, &seeds, &opts, &bar)?;
    let elapsed = t.elapsed().as_secs_f64();
    bar.finish();
    let report = InversionReport::new(
        &inv,
        &inv_data,
        &seeds,
        analysis.as_ref().map(|r| r.verdict),
        args.law.preset().description(),
        elapsed,
    );
    let staging = Staging::begin(out)?;
    let names = write_outputs(
        staging.dir(),
        &Outputs {
            inv: &inv,
            report: &report,
            data: &inv_data,
            mag_err: p.loaded.err.as_deref(),
            tables: tables.as_ref(),
            eph: eph_scenario.as_ref(),
            args,
        },
    )?;
    staging.commit()?;
    if args.data.json {
        outln!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_summary(&inv, &report, args.restart_above_reduced_chi2, out, &names);
    }
    Ok(())
}
