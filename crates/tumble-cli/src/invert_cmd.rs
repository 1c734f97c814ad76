//! `tumble invert`: the physical-model inversion of a lightcurve (`tumble::inversion`), seeded by
//! the blind analysis. Writes every file or none.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use serde_json::{Value, json};
use tumble::dynamics::Convention;
use tumble::dynamics::Mode;
use tumble::fitting::FitData;
use tumble::geometry::PositionTable;
use tumble::inversion::{
    EphemerisInput, Inversion, InversionData, InversionOptions, MODEL_CHOICE_DELTA_BIC,
    ModelVerdict, PeriodProfiles, RotationModel, Seed, Solution, alternative_seeds, invert,
    lattice_seeds, seeds_from_report,
};
use tumble::scattering::{HapkeParams, ScatteringLaw};

use crate::analyze_cmd::{AnalyzeArgs, Prepared, input_is_alcdef, prepare};
use crate::csvio::{csv_text, write_atomic};
use crate::html::escape;
use crate::output::{Staging, check_out};
use crate::plot::{BLUE, GREY, Panel, RED, Series, plot_panels};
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

/// A `--seed-hours` value as a seed (shape and geometry generic; the search grid covers them).
fn parse_seed_hours(text: &str) -> Result<Seed> {
    let bad = || {
        anyhow::anyhow!(
            "--seed-hours {text:?}: expected MODE:P_PHI_L,P_PSI in hours (LAM or SAM) or PA:P"
        )
    };
    let (mode, periods) = text.split_once(':').ok_or_else(bad)?;
    let p: Vec<f64> = periods
        .split(',')
        .map(|v| v.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_>>()?;
    if p.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        bail!("--seed-hours {text:?}: the periods must be positive");
    }
    let model = match (mode.trim().to_ascii_uppercase().as_str(), p.len()) {
        ("LAM", 2) => RotationModel::Tumbler(Mode::Lam),
        ("SAM", 2) => RotationModel::Tumbler(Mode::Sam),
        ("PA", 1) => RotationModel::PrincipalAxis,
        _ => return Err(bad()),
    };
    Ok(Seed {
        model,
        p_phi_l_days: p[0] / HOURS,
        p_psi_days: p.get(1).map_or(f64::NAN, |v| v / HOURS),
        b_over_a: 0.6,
        c_over_a: 0.35,
        aspect_deg: 60.0,
        sun_position_angle_deg: 90.0,
    })
}

/// The ranked readings of a prior `tumble analyze --out DIR` summary as seeds.
fn seeds_from_summary(path: &Path, max: usize) -> Result<Vec<Seed>> {
    let text =
        fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let v: Value =
        serde_json::from_str(&text).with_context(|| format!("{}: not JSON", path.display()))?;
    let Some(list) = v["readings_ranked"].as_array() else {
        bail!(
            "{}: no readings_ranked list (is it the summary.json of `tumble analyze`?)",
            path.display()
        );
    };
    let mut out = Vec::new();
    for (i, r) in list.iter().take(max).enumerate() {
        let field = |name: &str| -> Result<f64> {
            r[name].as_f64().ok_or_else(|| {
                anyhow::anyhow!("{}: readings_ranked[{i}].{name} is missing", path.display())
            })
        };
        let model = match r["mode"].as_str() {
            Some("LAM") => RotationModel::Tumbler(Mode::Lam),
            Some("SAM") => RotationModel::Tumbler(Mode::Sam),
            other => bail!(
                "{}: readings_ranked[{i}].mode is {other:?}, not LAM or SAM",
                path.display()
            ),
        };
        let m = &r["model"];
        let or = |name: &str, d: f64| m[name].as_f64().unwrap_or(d);
        out.push(Seed {
            model,
            p_phi_l_days: field("p_phi_l_days")?,
            p_psi_days: field("p_psi_days")?,
            b_over_a: or("b_over_a", 0.7),
            c_over_a: or("c_over_a", 0.45),
            aspect_deg: or("aspect_deg", 60.0),
            sun_position_angle_deg: or("sun_position_angle_deg", 0.0),
        });
    }
    if out.is_empty() {
        bail!("{}: readings_ranked is empty", path.display());
    }
    Ok(out)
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
    fn law(self) -> ScatteringLaw {
        match self {
            LawArg::LommelSeeliger => ScatteringLaw::LommelSeeliger { w: 0.1 },
            LawArg::Lambert => ScatteringLaw::Lambert { albedo: 0.1 },
            LawArg::HapkeC => ScatteringLaw::Hapke(HapkeParams::c_type()),
            LawArg::HapkeS => ScatteringLaw::Hapke(HapkeParams::s_type()),
        }
    }

    /// The `[scattering]` table of a scenario.
    fn scenario(self) -> &'static str {
        match self {
            // The albedo the inversion fitted with (the scenario's default is 1): the flux
            // column then matches the model too, not only the magnitudes.
            LawArg::LommelSeeliger => "law = \"lommel-seeliger\"\nw = 0.1",
            LawArg::Lambert => "law = \"lambert\"\nalbedo = 0.1",
            LawArg::HapkeC => "law = \"hapke\"\npreset = \"C-type\"",
            LawArg::HapkeS => "law = \"hapke\"\npreset = \"S-type\"",
        }
    }

    fn describe(self) -> &'static str {
        match self {
            LawArg::LommelSeeliger => "Lommel-Seeliger (closed form)",
            LawArg::Lambert => "Lambert (facets, after a closed-form Lommel-Seeliger search)",
            LawArg::HapkeC => "Hapke C-type (facets, after a closed-form Lommel-Seeliger search)",
            LawArg::HapkeS => "Hapke S-type (facets, after a closed-form Lommel-Seeliger search)",
        }
    }
}

const HOURS: f64 = 24.0;

fn hours(v: Option<f64>) -> Value {
    v.map_or(Value::Null, |d| json!(d * HOURS))
}

fn solution_json(s: &Solution) -> Value {
    let p = &s.params;
    let tumbler = matches!(p.model, RotationModel::Tumbler(_));
    json!({
        "rank": s.rank,
        "mode": p.model.name(),
        "p_phi_l_hours": p.p_phi_l_days * HOURS,
        "sigma_p_phi_l_hours": hours(s.sigma_p_phi_l_days),
        "p_phi_s_hours": hours(s.p_phi_s_days),
        "sigma_p_phi_s_hours": hours(s.sigma_p_phi_s_days),
        "p_psi_hours": if tumbler { json!(p.p_psi_days * HOURS) } else { Value::Null },
        "sigma_p_psi_hours": hours(s.sigma_p_psi_days),
        "b_over_a": p.b_over_a,
        "sigma_b_over_a": s.sigma_b_over_a,
        "c_over_a": p.c_over_a,
        "sigma_c_over_a": s.sigma_c_over_a,
        "lambda_deg": finite(p.lambda_deg),
        "sigma_lambda_deg": s.sigma_lambda_deg,
        "beta_deg": finite(p.beta_deg),
        "sigma_beta_deg": s.sigma_beta_deg,
        "equivalent_poles_ecliptic_deg": s.equivalent_poles_ecliptic_deg.iter()
            .map(|(l, b)| json!({"lambda_deg": l, "beta_deg": b}))
            .collect::<Vec<_>>(),
        "aspect_deg": p.aspect_deg,
        "sigma_aspect_deg": s.sigma_aspect_deg,
        "sigma_sun_position_angle_deg": s.sigma_sun_position_angle_deg,
        "sun_position_angle_deg": p.sun_position_angle_deg,
        "phase_deg": p.phase_deg,
        "equivalent_poles_deg": s.equivalent_poles_deg.iter()
            .map(|(a, q)| json!({"aspect_deg": a, "sun_position_angle_deg": q}))
            .collect::<Vec<_>>(),
        "phi0_l_rad": p.phi0_rad,
        "t0_days": p.t0_days,
        "chi2": s.chi2,
        "reduced_chi2": s.reduced_chi2,
        "delta_chi2": s.delta_chi2,
        "bic": s.bic,
        "n_parameters": s.n_parameters,
        // The given seeds are counted first, then the restart's.
        "seed_index": s.seed_index,
        "profiles": s.profiles.as_ref().map(profiles_json),
    })
}

fn finite(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

fn profiles_json(p: &PeriodProfiles) -> Value {
    let pts = |v: &[tumble::inversion::ProfilePoint]| {
        v.iter()
            .map(|q| json!({"period_hours": q.period_days * HOURS, "delta_chi2": q.delta_chi2}))
            .collect::<Vec<_>>()
    };
    let interval =
        |i: Option<(f64, f64)>| i.map_or(Value::Null, |(a, b)| json!([a * HOURS, b * HOURS]));
    json!({
        "p_phi_l": pts(&p.p_phi_l),
        "p_psi": pts(&p.p_psi),
        "interval_p_phi_l_hours": interval(p.interval_p_phi_l_days),
        "interval_p_psi_hours": interval(p.interval_p_psi_days),
    })
}

/// What the ephemeris scenario needs beside the solution.
struct EphemerisScenario {
    reference_jd: f64,
    light_time: bool,
    reduced: bool,
}

/// A `tumble simulate` scenario that renders the solution at the data's times (`times.csv`, on
/// the inversion's time axis): the state is given by its body angular velocity and S-convention
/// precession angle at the solution's `t0`, which is the scenario's `t = 0`.
fn scenario_toml(s: &Solution, law: LawArg, eph: Option<&EphemerisScenario>) -> Result<String> {
    let p = &s.params;
    let state = p.state()?;
    let w = state.omega_body_rad_per_day(p.t0_days);
    let phi_s = state.euler_angles(p.t0_days, Convention::S).phi_rad;
    let geometry = match eph {
        None => format!(
            "[geometry]\naspect_deg = {:?}\nphase_deg = {:?}\nsun_position_angle_deg = {:?}\n",
            p.aspect_deg, p.phase_deg, p.sun_position_angle_deg
        ),
        Some(e) => format!(
            "# The ephemeris files are copies of those the inversion used.{}\n\
             [geometry.ephemeris]\nbody = \"ephemeris_body.txt\"\nobserver = \"ephemeris_observer.txt\"\n\
             sun = \"ephemeris_sun.txt\"\nepoch_jd = {:?}\nm_lambda_deg = {:?}\nm_beta_deg = {:?}\n\
             light_time = {}\n",
            if e.reduced {
                "\n# The data were reduced to unit distances; the render includes them (a slow trend)."
            } else {
                ""
            },
            e.reference_jd,
            p.lambda_deg,
            p.beta_deg,
            e.light_time
        ),
    };
    Ok(format!(
        "# tumble invert: solution {rank} ({mode}, chi2 {chi2:.2}), {law_name} ellipsoid.\n\
         # `tumble simulate` renders it at the data's times (from the data's reference time).\n\
         [shape]\nkind = \"ellipsoid\"\nsemi_axes_km = [1.0, {b:?}, {c:?}]\nresolution = 64\n\n\
         [spin]\nomega_rad_per_day = [{w0:?}, {w1:?}, {w2:?}]\nphi0_s_rad = {phi:?}\n\n\
         {geometry}\n[scattering]\n{law_toml}\n\n[times]\nfile = \"times.csv\"\n",
        rank = s.rank,
        mode = p.model.name(),
        chi2 = s.chi2,
        law_name = law.describe(),
        b = p.b_over_a,
        c = p.c_over_a,
        w0 = w[0],
        w1 = w[1],
        w2 = w[2],
        phi = phi_s,
        law_toml = law.scenario(),
    ))
}

/// The three position tables, read and parsed (each error names its file).
fn read_tables(args: &InvertArgs) -> Result<Option<[(PathBuf, String, PositionTable); 3]>> {
    let (Some(b), Some(o), Some(s)) = (
        &args.ephemeris_body,
        &args.ephemeris_observer,
        &args.ephemeris_sun,
    ) else {
        return Ok(None);
    };
    let read = |path: &Path| -> Result<(PathBuf, String, PositionTable)> {
        let text =
            fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let table = PositionTable::from_horizons(&path.display().to_string(), &text)
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        Ok((path.to_path_buf(), text, table))
    };
    Ok(Some([read(b)?, read(o)?, read(s)?]))
}

pub fn run_invert(args: &InvertArgs) -> Result<()> {
    let opts = InversionOptions {
        phase_deg: args.phase_deg,
        noise_widths: args.noise_widths,
        seed: args.search_seed,
        law: args.law.law(),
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
        .map(|s| parse_seed_hours(s))
        .collect::<Result<_>>()?;
    let prior = match &args.analysis {
        Some(path) => Some(seeds_from_summary(path, args.seeds)?),
        None => None,
    };
    let Prepared {
        data,
        options,
        loaded,
    } = prepare(&args.data)?;
    let mut inv_data = InversionData::from_fit_data(&data)?;
    let mut eph_scenario = None;
    if let Some(tables) = &tables {
        // The data's reference time on the JD scale (TDB taken as the data's scale: the ~69 s of
        // TT - UTC move the geometry by a negligible amount and the rotation phase is fitted).
        let zero_jd = match (loaded.time_scale.as_str(), args.time_zero_jd) {
            ("JD", None) => 0.0,
            ("MJD", None) => 2_400_000.5,
            ("days", Some(z)) if z.is_finite() => z,
            ("days", _) => bail!(
                "the time column is in plain days: give --time-zero-jd (the JD of its zero) \
                 to place the data on the ephemeris"
            ),
            (scale, Some(_)) => {
                bail!("--time-zero-jd is for plain days; the time column is already {scale}")
            }
            (scale, None) => bail!("time scale {scale} cannot be placed on the ephemeris"),
        };
        let reference_jd = zero_jd + data.t_ref_days();
        let light_time = !args.times_light_time_corrected;
        inv_data = inv_data.with_ephemeris(EphemerisInput {
            body: tables[0].2.clone(),
            observer: tables[1].2.clone(),
            sun: tables[2].2.clone(),
            reference_jd,
            light_time,
            reduced_magnitudes: args.reduced_magnitudes,
        })?;
        eph_scenario = Some(EphemerisScenario {
            reference_jd,
            light_time,
            reduced: args.reduced_magnitudes,
        });
    }
    let (report, mut seeds) = match prior {
        Some(seeds) => (None, seeds),
        None => {
            // The analysis sees the magnitudes reduced to unit distances when the ephemeris
            // knows them (a distance trend is no period).
            let reduced;
            let analysed = match inv_data.distance_mag() {
                Some(dm) if dm.iter().any(|&d| d != 0.0) => {
                    let mag: Vec<f64> = loaded.mag.iter().zip(dm).map(|(m, d)| m - d).collect();
                    reduced = FitData::new(&loaded.t_days, &mag, loaded.err.as_deref())?
                        .with_groups(&loaded.block, &loaded.fit_offset)?;
                    &reduced
                }
                _ => &data,
            };
            let bar = Bar::new("analysis");
            let report = tumble::analysis::analyze(analysed, &options, &bar)?;
            bar.finish();
            let mut seeds = seeds_from_report(&report, args.seeds);
            if args.lattice_seeds {
                seeds.extend(lattice_seeds(&report, data.span_days()));
            }
            if args.alternative_seeds > 0 {
                let bar = Bar::new("alternative lattices");
                seeds.extend(alternative_seeds(
                    analysed,
                    &report,
                    &options,
                    args.alternative_seeds,
                    &bar,
                )?);
                bar.finish();
            }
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

    // The written models are those of the law fitted (on facets for Lambert and Hapke).
    let plot_data = if args.law == LawArg::LommelSeeliger {
        inv_data.clone()
    } else {
        inv_data.with_facet_law(opts.law.clone(), opts.facet_resolution)?
    };
    let summary = summary_json(
        &inv,
        report.as_ref(),
        &seeds,
        elapsed,
        &inv_data,
        args.law.describe(),
    );
    let staging = Staging::begin(out)?;
    let stage = staging.dir();
    let written = (|| -> Result<Vec<String>> {
        let mut names = vec!["solutions.json".to_string(), "times.csv".to_string()];
        if let Some(tables) = &tables {
            for ((_, text, _), name) in tables.iter().zip([
                "ephemeris_body.txt",
                "ephemeris_observer.txt",
                "ephemeris_sun.txt",
            ]) {
                write_atomic(&stage.join(name), text.as_bytes())?;
                names.push(name.to_string());
            }
        }
        write_atomic(
            &stage.join("solutions.json"),
            serde_json::to_string_pretty(&summary)?.as_bytes(),
        )?;
        write_atomic(
            &stage.join("times.csv"),
            csv_text(&["time_days"], inv_data.t_days().iter().map(|&t| vec![t])).as_bytes(),
        )?;
        for s in inv.solutions.iter().take(args.plotted) {
            let k = s.rank;
            let toml = scenario_toml(s, args.law, eph_scenario.as_ref())?;
            write_atomic(&stage.join(format!("solution_{k}.toml")), toml.as_bytes())?;
            let model = plot_data.fitted_mag(&s.params)?;
            let t = inv_data.t_days();
            let y = inv_data.mag();
            let resid: Vec<f64> = y.iter().zip(&model).map(|(a, b)| a - b).collect();
            let rows = (0..t.len()).map(|i| vec![t[i], y[i], model[i], resid[i]]);
            write_atomic(
                &stage.join(format!("model_{k}.csv")),
                csv_text(&["time_days", "mag", "model_mag", "residual_mag"], rows).as_bytes(),
            )?;
            let title = format!(
                "solution {k}: {} P_phi_L {:.4} h{} b/a {:.2} c/a {:.2}, reduced chi2 {:.2}",
                s.params.model.name(),
                s.params.p_phi_l_days * HOURS,
                if matches!(s.params.model, RotationModel::Tumbler(_)) {
                    format!(", P_psi {:.4} h,", s.params.p_psi_days * HOURS)
                } else {
                    ",".into()
                },
                s.params.b_over_a,
                s.params.c_over_a,
                s.reduced_chi2
            );
            plot_panels(
                &stage.join(format!("fit_{k}")),
                &[
                    Panel {
                        title,
                        x_label: "time from the reference (days)",
                        y_label: "magnitude (zero points fitted)",
                        series: vec![
                            Series {
                                label: "data",
                                x: t,
                                y,
                                points: true,
                                color: GREY,
                                err: loaded.err.as_deref(),
                            },
                            Series {
                                label: "model",
                                x: t,
                                y: &model,
                                points: true,
                                color: RED,
                                err: None,
                            },
                        ],
                        markers: vec![],
                        invert_y: true,
                        log_y: false,
                    },
                    Panel {
                        title: "residuals".into(),
                        x_label: "time from the reference (days)",
                        y_label: "data - model (mag)",
                        series: vec![Series {
                            label: "residual",
                            x: t,
                            y: &resid,
                            points: true,
                            color: BLUE,
                            err: loaded.err.as_deref(),
                        }],
                        markers: vec![],
                        invert_y: false,
                        log_y: false,
                    },
                ],
            )?;
            names.push(format!("solution_{k}.toml"));
            names.push(format!("model_{k}.csv"));
            names.push(format!("fit_{k}.png"));
            names.push(format!("fit_{k}.svg"));
        }
        write_atomic(
            &stage.join("report.html"),
            report_html(&inv, &summary, args.plotted).as_bytes(),
        )?;
        names.push("report.html".into());
        Ok(names)
    })();
    let names = written?;
    staging.commit()?;
    if args.data.json {
        outln!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        for s in &inv.solutions {
            let pole = if s.params.lambda_deg.is_finite() {
                format!(
                    "lambda {:5.1} beta {:5.1}",
                    s.params.lambda_deg, s.params.beta_deg
                )
            } else {
                format!("aspect {:5.1}", s.params.aspect_deg)
            };
            outln!(
                "{:>2} {:<3} P_phi_L {:>10.5} h  P_psi {:>10.5} h  b/a {:.3}  c/a {:.3}  {pole}  chi2r {:.3}  dchi2 {:.1}",
                s.rank,
                s.params.model.name(),
                s.params.p_phi_l_days * HOURS,
                s.params.p_psi_days * HOURS,
                s.params.b_over_a,
                s.params.c_over_a,
                s.reduced_chi2,
                s.delta_chi2
            );
        }
        outln!("{}", summary["verdict"].as_str().unwrap_or(""));
        if !inv.restart_seeds.is_empty() {
            outln!(
                "the first pass fitted poorly (reduced chi^2 above {}): searched again from {} \
                 readings with the best tumblers' lines",
                args.restart_above_reduced_chi2,
                inv.restart_seeds.len()
            );
        }
        outln!(
            "{} solutions from {} seeds in {elapsed:.1} s; wrote {} ({})",
            inv.solutions.len(),
            seeds.len(),
            out.display(),
            names.join(", ")
        );
    }
    Ok(())
}

fn summary_json(
    inv: &Inversion,
    report: Option<&tumble::analysis::Report>,
    seeds: &[Seed],
    elapsed_s: f64,
    data: &InversionData,
    law: &str,
) -> Value {
    let verdict = match (inv.verdict(), inv.tumbler_minus_principal_axis_bic) {
        (ModelVerdict::Tumbler, Some(d)) => format!(
            "a tumbler is preferred to a principal-axis rotator (BIC lower by {:.1})",
            -d
        ),
        (ModelVerdict::PrincipalAxis, Some(d)) => format!(
            "a principal-axis rotator is preferred to any tumbler found (BIC lower by {d:.1})"
        ),
        (_, Some(d)) => format!(
            "the data do not tell a tumbler from a principal-axis rotator (BIC difference {d:.1}, \
             within {MODEL_CHOICE_DELTA_BIC}): the simpler principal-axis model stands"
        ),
        (_, None) if inv.best_principal_axis.is_some() => {
            "only principal-axis seeds: a principal-axis solution".into()
        }
        (_, None) => "no principal-axis seed: tumbler solutions only".into(),
    };
    json!({
        "points": data.len(),
        "zero_points": data.n_zero_points(),
        "seeds": seeds.len(),
        "seed_list": seeds.iter().map(|s| json!({
            "mode": s.model.name(),
            "p_phi_l_hours": s.p_phi_l_days * HOURS,
            "p_psi_hours": finite(s.p_psi_days * HOURS),
        })).collect::<Vec<_>>(),
        "restart_seeds": inv.restart_seeds.iter().map(|s| json!({
            "mode": s.model.name(),
            "p_phi_l_hours": s.p_phi_l_days * HOURS,
            "p_psi_hours": finite(s.p_psi_days * HOURS),
        })).collect::<Vec<_>>(),
        "analysis_verdict": report.map(|r| json!(r.verdict)),
        "verdict": verdict,
        "model_verdict": inv.verdict(),
        "tumbler_minus_principal_axis_bic": inv.tumbler_minus_principal_axis_bic,
        "chi2_threshold": inv.chi2_threshold,
        "solutions": inv.solutions.iter().map(solution_json).collect::<Vec<_>>(),
        "best_principal_axis": inv.best_principal_axis.as_ref().map(solution_json),
        "starts_evaluated": inv.starts_evaluated,
        "local_fits": inv.local_fits,
        "model_evaluations_estimate": inv.model_evaluations_estimate,
        "facet_model_evaluations_estimate": inv.facet_model_evaluations_estimate,
        "model_points_per_s": inv.model_evaluations_estimate as f64 * data.len() as f64 / elapsed_s,
        "elapsed_s": elapsed_s,
        "model": format!(
            "uniform triaxial ellipsoid, {law}, {}",
            if data.has_ephemeris() {
                "geometry from the ephemeris (pole as ecliptic lambda, beta)"
            } else {
                "fixed geometry"
            }
        ),
    })
}

fn report_html(inv: &Inversion, summary: &Value, plotted: usize) -> String {
    let mut rows = String::new();
    for s in &inv.solutions {
        let p = &s.params;
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{:.5}</td><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.1}</td><td>{:.1}</td><td>{}</td><td>{:.3}</td><td>{:.1}</td></tr>\n",
            s.rank,
            p.model.name(),
            p.p_phi_l_days * HOURS,
            if p.p_psi_days.is_finite() {
                format!("{:.5}", p.p_psi_days * HOURS)
            } else {
                "-".into()
            },
            p.b_over_a,
            p.c_over_a,
            p.aspect_deg,
            p.sun_position_angle_deg,
            if p.lambda_deg.is_finite() {
                format!("{:.1}, {:.1}", p.lambda_deg, p.beta_deg)
            } else {
                "-".into()
            },
            s.reduced_chi2,
            s.delta_chi2
        ));
    }
    let mut figs = String::new();
    for s in inv.solutions.iter().take(plotted) {
        figs.push_str(&format!(
            "<h3>Solution {k}</h3><img src=\"fit_{k}.png\" alt=\"solution {k}\" width=\"900\">\n",
            k = s.rank
        ));
    }
    format!(
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>tumble invert</title></head><body>\n\
         <h1>Physical-model inversion</h1>\n<p>{}</p>\n<p>{}</p>\n\
         <table border=\"1\" cellpadding=\"4\"><tr><th>rank</th><th>mode</th><th>P_phi_L (h)</th><th>P_psi (h)</th>\
         <th>b/a</th><th>c/a</th><th>aspect (deg)</th><th>Sun PA (deg)</th><th>M lambda, beta (deg)</th><th>reduced chi2</th><th>delta chi2</th></tr>\n{rows}</table>\n\
         <p>A fixed geometry leaves four poles that make the same lightcurve (the solution's, its mirror image in the \
         scattering plane, and both turned about the phase-angle bisector); solutions.json lists them. With an ephemeris \
         the aspect and the Sun's position angle are those of the reference time, and the changing geometry tells the \
         four apart (each is a start of the search). solutions.json also holds the chi2 profiles of the periods.</p>\n{figs}</body></html>\n",
        escape(summary["model"].as_str().unwrap_or("")),
        escape(summary["verdict"].as_str().unwrap_or("")),
    )
}
