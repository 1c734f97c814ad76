//! The blind analysis on the hard cases, made by the harness's own observing code: a
//! one-night fast tumbler (2008 TC3-like), an Apophis-like SAM in relative photometry, a
//! principal-axis control, and data that cannot answer.

use tumble::analysis::{AnalysisOptions, Verdict, analyze};
use tumble::dynamics::{Body, Mode, SpinState};
use tumble::progress::NoProgress;
use tumble::recovery::{Case, LawKind, Pattern, Photometry, observe};

/// A case with the given state and sampling (the harness's renderer, frame losses and noise).
#[allow(clippy::too_many_arguments)]
fn case(
    mode: Option<Mode>,
    semi: [f64; 2],
    periods_days: [f64; 2],
    windows_days: Vec<(f64, f64)>,
    cadence_days: f64,
    photometry: Photometry,
    noise_mag: f64,
    seed: u64,
) -> Case {
    let body = Body::from_semi_axes_km([1.0, semi[0], semi[1]]).unwrap();
    let (x, energy, p) = match mode {
        Some(m) => {
            let st = SpinState::from_periods_l(&body, m, periods_days[0], periods_days[1]).unwrap();
            let p = st.periods();
            (
                st.x(),
                st.energy_km2_per_day2(),
                [p.phi_l_days, p.phi_s_days, p.psi_days],
            )
        }
        None => (0.0, f64::NAN, [periods_days[0], f64::NAN, f64::NAN]),
    };
    Case {
        index: 0,
        pattern: Pattern::Week,
        photometry,
        mode,
        x,
        b_over_a: semi[0],
        c_over_a: semi[1],
        aspect_deg: 60.0,
        phase_deg: 25.0,
        sun_position_angle_deg: 40.0,
        law: LawKind::LommelSeeliger,
        noise_mag,
        p_phi_l_days: p[0],
        p_phi_s_days: p[1],
        p_psi_days: p[2],
        energy_km2_per_day2: energy,
        phi0_rad: 0.7,
        t_offset_days: 0.0,
        windows_days,
        cadence_days,
        observing_seed: seed,
    }
}

fn nights(n: usize, every_days: f64, hours: f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let t = k as f64 * every_days;
            (t, t + hours / 24.0)
        })
        .collect()
}

/// The true reading's rank among the ranked readings (mode, P_phi_L and P_psi within 1%).
fn rank_of(report: &tumble::analysis::Report, c: &Case) -> Option<usize> {
    let rel = |a: f64, b: f64| ((a - b) / b).abs();
    report
        .readings_ranked
        .iter()
        .position(|r| {
            Some(r.reading.mode) == c.mode
                && rel(r.reading.p_phi_l_days, c.p_phi_l_days) < 0.01
                && rel(r.reading.p_psi_days, c.p_psi_days) < 0.01
        })
        .map(|i| i + 1)
}

fn run(c: &Case) -> tumble::analysis::Report {
    let data = observe(c).unwrap().fit_data().unwrap();
    analyze(&data, &AnalysisOptions::default(), &NoProgress).unwrap()
}

/// 2008 TC3-like: a fast LAM (P_phi_L 99.2 s, P_psi 97.0 s) in one 2-hour run at 10 s cadence.
/// Spans under a day used to be refused outright (a fixed 2 c/d noise window); now the search
/// range and the windows follow the span and the cadence.
#[test]
fn one_night_fast_tumbler() {
    let s = 86_400.0;
    let c = case(
        Some(Mode::Lam),
        [0.55, 0.45],
        [99.2 / s, 97.0 / s],
        vec![(0.0, 2.0 / 24.0)],
        10.0 / s,
        Photometry::Calibrated,
        0.02,
        5,
    );
    let r = run(&c);
    eprintln!(
        "TC3-like: verdict {:?}, true reading rank {:?}, notes {:?}",
        r.verdict,
        rank_of(&r, &c),
        r.notes
    );
    assert_eq!(r.verdict, Verdict::Tumbling);
    assert!(rank_of(&r, &c).is_some_and(|k| k <= 3));
}

/// Apophis-like SAM (P_phi_S 27.38 h, P_psi 263 h, so P_phi_L 30.56 h) in relative photometry:
/// 30 nights of 8 h over 60 days, a zero point per night.
#[test]
fn apophis_like_sam_relative_photometry() {
    let p_psi = 263.0 / 24.0;
    let p_phi_s = 27.38 / 24.0;
    let p_phi_l = 1.0 / (1.0 / p_phi_s - 1.0 / p_psi);
    let c = case(
        Some(Mode::Sam),
        [0.8, 0.65],
        [p_phi_l, p_psi],
        nights(30, 2.0, 8.0),
        5.0 / 1440.0,
        Photometry::Relative,
        0.02,
        9,
    );
    let r = run(&c);
    eprintln!(
        "Apophis-like: verdict {:?}, rank {:?}, notes {:?}, top {:?}",
        r.verdict,
        rank_of(&r, &c),
        r.notes,
        r.readings_ranked.first().map(|x| &x.reading.description)
    );
    assert_eq!(r.verdict, Verdict::Tumbling);
    assert!(rank_of(&r, &c).is_some(), "the true reading is listed");
}

/// A principal-axis rotator (7.3 h, 8 nights): one period, not a tumbler.
#[test]
fn principal_axis_control_keeps_one_period() {
    let c = case(
        None,
        [0.7, 0.5],
        [7.3 / 24.0, f64::NAN],
        nights(8, 1.0, 7.0),
        5.0 / 1440.0,
        Photometry::Calibrated,
        0.02,
        3,
    );
    let r = run(&c);
    assert_eq!(r.verdict, Verdict::OnePeriod, "{:?}", r.notes);
    let p = r.fit.single.period_days(0);
    assert!((p / c.p_phi_l_days - 1.0).abs() < 0.01, "{p}");
}

/// Relative photometry of a slow rotator: 5-hour nights of a 6-day principal-axis rotation. The
/// blocks cannot test the period, and the analysis must say so rather than report a tumbler.
#[test]
fn short_blocks_cannot_test_a_slow_period() {
    let c = case(
        None,
        [0.6, 0.5],
        [6.0, f64::NAN],
        nights(20, 1.0, 5.0),
        10.0 / 1440.0,
        Photometry::Relative,
        0.01,
        4,
    );
    let r = run(&c);
    eprintln!("slow relative: {:?} {:?}", r.verdict, r.notes);
    assert_ne!(r.verdict, Verdict::Tumbling);
    assert!(!r.notes.is_empty(), "the analysis says why");
}

/// Pure noise: no line, and the analysis says the data show nothing to analyse.
#[test]
fn noise_alone_cannot_answer() {
    let c = case(
        None,
        [0.999, 0.998],
        [0.3, f64::NAN],
        nights(5, 1.0, 6.0),
        5.0 / 1440.0,
        Photometry::Calibrated,
        0.02,
        8,
    );
    let r = run(&c);
    assert_eq!(r.verdict, Verdict::CannotAnswer, "{:?}", r.notes);
    assert!(r.notes.iter().any(|n| n.contains("no line is detected")));
}

// ---------------------------------------------------------------------------------------------
// The series the analysis reads: CSV text, blocks and zero points
// ---------------------------------------------------------------------------------------------

mod series_input {
    use tumble::fitting::FitData;
    use tumble::timeseries::TimeSeries;
    use tumble::timeseries::csv::{CsvHint, CsvOptions, TimeFormat, parse};

    /// A BOM, comments (also indented) and blank lines are skipped but counted; quoted fields keep
    /// their commas and `""` quotes; the block column numbers blocks by first appearance; the
    /// rows are sorted by time with their blocks.
    #[test]
    fn csv_text_with_quotes_comments_and_blocks() {
        let text = "\u{feff}# made by hand\n\
                    MJD_UTC , Mag, mag_err,\"night, site\"\n\
                    \n\
                    58051.5, 22.0, 0.10,\"b, \"\"west\"\"\"\n\
                    \x20 # an indented comment\n\
                    58051.25, 22.5, 0.20, a\n\
                    58051.75, 21.5, 0.30,\"b, \"\"west\"\"\"\n";
        let opts = CsvOptions {
            block_col: Some("NIGHT, SITE".into()),
            blocks_zero_point_fitted: true,
            ..CsvOptions::default()
        };
        let r = parse(text, &opts).unwrap();
        assert_eq!(r.headers, ["MJD_UTC", "Mag", "mag_err", "night, site"]);
        assert_eq!(r.header_line, 2);
        assert_eq!(r.time_col, "MJD_UTC");
        assert_eq!(r.time_format, TimeFormat::Mjd);
        assert_eq!(r.kept_lines, [4, 6, 7]);
        assert!(r.was_unsorted);
        assert_eq!(r.block_names, ["b, \"west\"", "a"]);
        let s = &r.series;
        assert_eq!(s.t_days(), &[58051.25, 58051.5, 58051.75][..]);
        assert_eq!(s.mag(), &[22.5, 22.0, 21.5][..]);
        assert_eq!(s.mag_err(), Some(&[0.2, 0.1, 0.3][..]));
        assert_eq!(s.blocks(), Some(&[1, 0, 0][..]));
        assert_eq!(s.zero_point_fitted(), &[true, true][..]);
        // RFC 4180: a quote only opens a quoted field at its start, so after a blank it is a
        // character like any other and the comma inside splits the field.
        let r = parse("t,mag, \"x, y\"\n1,2, \"a, b\"\n", &CsvOptions::default()).unwrap();
        assert_eq!(r.headers, ["t", "mag", "\"x", "y\""]);
    }

    /// Every error names its line (0: the text as a whole) and the column; what a front end can
    /// offer (a flag) is a hint, not text.
    #[test]
    fn csv_errors_name_line_and_column() {
        let e = |text: &str, opts: &CsvOptions| parse(text, opts).unwrap_err();
        let d = CsvOptions::default();
        let x = e("# only a comment\n\n", &d);
        assert_eq!(
            (x.line, x.message.as_str()),
            (0, "no header line (and no data)")
        );
        let x = e("a,mag\n1,2\n", &d);
        assert_eq!((x.line, x.hint), (1, Some(CsvHint::NameTimeColumn)));
        let x = e("t,b\n1,2\n", &d);
        assert_eq!((x.line, x.hint), (1, Some(CsvHint::NameMagColumn)));
        let x = e("t,mag\n1,2\n2,x2\n", &d);
        assert_eq!(x.line, 3);
        assert!(x.message.contains("\"mag\"") && x.message.contains("not a number"));
        let x = e("t,mag\n1,2\n\n2,nan\n", &d);
        assert_eq!((x.line, x.hint), (4, Some(CsvHint::SkipInvalid)));
        let x = e("t,mag,err\n1,2,0.1\n2,3\n", &d);
        assert_eq!(x.line, 3);
        assert!(x.message.contains("2 fields") && x.message.contains("field 3"));
        let x = e("t,mag,err\n1,2,-0.1\n", &d);
        assert!(x.line == 2 && x.message.contains("must be positive"));
        let blocks = CsvOptions {
            block_col: Some("night".into()),
            ..CsvOptions::default()
        };
        let x = e("t,mag,night\n1,2,a\n2,3,\n", &blocks);
        assert!(x.line == 3 && x.message.contains("(block) is empty"));
        let x = e("t,mag\n1,2\n", &blocks);
        assert!(x.line == 1 && x.message.contains("\"night\""));
        let skip = CsvOptions {
            skip_invalid: true,
            ..CsvOptions::default()
        };
        let x = e("t,mag\n1,\n2,inf\n", &skip);
        assert_eq!(x.message, "no data rows (2 invalid rows skipped)");
        let r = parse("t,mag\n1,\n2,5\n3,6\n", &skip).unwrap();
        assert_eq!((r.skipped_rows, r.series.len()), (1, 2));
        assert_eq!(r.time_format, TimeFormat::Days);
    }

    /// `with_blocks` takes the blocks in input order and keeps them with their points through the
    /// sort; `FitData::from_series` of a blocked series is the fit data of the same points, blocks
    /// and flags given directly (sorted input: the same points in the same order).
    #[test]
    fn blocks_follow_the_sort_into_the_fit_data() {
        let t = vec![3.0, 1.0, 2.0, 0.0];
        let m = vec![10.3, 10.1, 10.2, 10.0];
        let s = TimeSeries::new(t, m, None)
            .unwrap()
            .with_blocks(&[1, 0, 1, 0], &[false, true])
            .unwrap();
        assert_eq!(s.blocks(), Some(&[0, 0, 1, 1][..]));
        let from_series = FitData::from_series(&s).unwrap();
        let direct = FitData::new(&[0.0, 1.0, 2.0, 3.0], &[10.0, 10.1, 10.2, 10.3], None)
            .unwrap()
            .with_groups(&[0, 0, 1, 1], &[false, true])
            .unwrap();
        assert_eq!(from_series, direct);
        assert!(
            TimeSeries::new(vec![0.0, 1.0], vec![1.0, 2.0], None)
                .unwrap()
                .with_blocks(&[0, 2], &[false, true])
                .is_err()
        );
        assert!(
            TimeSeries::new(vec![0.0, 1.0], vec![1.0, 2.0], None)
                .unwrap()
                .with_blocks(&[0], &[false])
                .is_err()
        );
    }
}

// ---------------------------------------------------------------------------------------------
// The summary: units, published comparison, schema order
// ---------------------------------------------------------------------------------------------

mod summary {
    use tumble::analysis::summary::Published;
    use tumble::analysis::{AnalysisOptions, Source, study};
    use tumble::inversion::{RotationModel, Seed, seeds_from_report, seeds_from_summary_json};
    use tumble::progress::NoProgress;
    use tumble::timeseries::TimeSeries;

    /// A period, hours, that the fit should find to a small fraction (see `PERIOD_TOL_HOURS`).
    const PERIOD_HOURS: f64 = 7.2;
    /// 240 points over 5 days with 0.01 mag noise: the period's standard error is ~1e-4 h, so
    /// 0.01 h is a wide but still telling bound.
    const PERIOD_TOL_HOURS: f64 = 0.01;
    /// Relative tolerance of identities between unit conversions (a few roundings).
    const UNIT_REL_TOL: f64 = 1e-12;

    /// A double-peaked lightcurve of period `PERIOD_HOURS` in three nights, deterministic noise.
    fn series() -> TimeSeries {
        let f_cpd = 24.0 / PERIOD_HOURS;
        let mut state = 12345u64;
        let mut noise = || {
            // 64-bit LCG, top 53 bits to [-0.5, 0.5): a uniform deviate of sd 0.29.
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let (mut t, mut m) = (Vec::new(), Vec::new());
        for night in 0..3 {
            for k in 0..80 {
                let tk = 2.0 * night as f64 + k as f64 * (6.0 / 24.0) / 80.0;
                let ph = std::f64::consts::TAU * f_cpd * tk;
                t.push(tk);
                m.push(0.3 * (2.0 * ph).cos() + 0.05 * ph.sin() + 0.035 * noise());
            }
        }
        let n = t.len();
        TimeSeries::new(t, m, Some(vec![0.01; n])).unwrap()
    }

    /// The top-level keys of a JSON object's text in the order written.
    fn top_level_keys(json: &str) -> Vec<String> {
        let (mut depth, mut in_str, mut esc) = (0i32, false, false);
        let (mut keys, mut cur) = (Vec::new(), String::new());
        let bytes: Vec<char> = json.chars().collect();
        for (i, &c) in bytes.iter().enumerate() {
            if in_str {
                if esc {
                    esc = false;
                } else if c == '\\' {
                    esc = true;
                } else if c == '"' {
                    in_str = false;
                    // A key: a string at depth 1 followed by a colon.
                    if depth == 1 && bytes.get(i + 1) == Some(&':') {
                        keys.push(cur.clone());
                    }
                } else {
                    cur.push(c);
                }
                continue;
            }
            match c {
                '"' => {
                    in_str = true;
                    cur.clear();
                }
                '{' | '[' => depth += 1,
                '}' | ']' => depth -= 1,
                _ => {}
            }
        }
        keys
    }

    #[test]
    fn summary_is_in_hours_and_cycles_per_hour_with_sorted_keys() {
        let s = series();
        let source = Source {
            name: "hand-made".into(),
            time_scale: "days".into(),
            ..Source::default()
        };
        let published = Published {
            period_hours: Some(PERIOD_HOURS),
            pair_per_hour: Some([0.2, 0.1]),
        };
        let st = study(
            &s,
            &source,
            &AnalysisOptions::default(),
            &published,
            &NoProgress,
            &NoProgress,
        )
        .unwrap();
        let sm = &st.summary;
        assert!(
            (sm.single_period_hours - PERIOD_HOURS).abs() < PERIOD_TOL_HOURS,
            "{} h",
            sm.single_period_hours
        );
        let rel = |a: f64, b: f64| ((a - b) / b).abs();
        // P [h] = 1 / f [1/h], the same fit in three places.
        let f = sm.single.f_per_hour.unwrap();
        assert!(rel(1.0 / f, sm.single_period_hours) < UNIT_REL_TOL);
        assert_eq!(sm.single.period_hours, Some(sm.single_period_hours));
        assert!(sm.single.f1_per_hour.is_none() && sm.single.p1_hours.is_none());
        assert_eq!(sm.single.delta_bic, 0.0);
        assert_eq!((sm.n_points, sm.input.as_str()), (240, "hand-made"));
        assert!(rel(sm.span_days, 4.0 + 79.0 / 80.0 * 0.25) < UNIT_REL_TOL);
        let p = sm.published.unwrap().single.unwrap();
        assert_eq!(p.published_period_hours, PERIOD_HOURS);
        assert!(rel(p.difference_hours, sm.single_period_hours - PERIOD_HOURS) < UNIT_REL_TOL);
        // The best fit is the least-squares minimum at its order, so held at the true period its
        // chi-square is no smaller; the held fit has one parameter fewer (the frequency is
        // given), which the BIC rewards by ln n.
        let ln_n = (sm.n_points as f64).ln();
        assert!(p.bic_at_published_minus_best > -ln_n - 1e-6, "{p:?}");
        assert!(p.bic_at_published_minus_best < 0.0, "{p:?}");
        // The pair is reported in increasing order, whatever the order given.
        let q = sm.published.unwrap().pair.unwrap();
        assert_eq!(
            (q.published_f1_per_hour, q.published_f2_per_hour),
            (0.1, 0.2)
        );
        for c in &sm.candidates {
            let (f1, f2) = (c.fit.f1_per_hour.unwrap(), c.fit.f2_per_hour.unwrap());
            assert!(rel(1.0 / f1, c.fit.p1_hours.unwrap()) < UNIT_REL_TOL);
            assert!(rel(1.0 / f2, c.fit.p2_hours.unwrap()) < UNIT_REL_TOL);
        }
        // Peaks: the period is the inverse frequency.
        for pk in &sm.spectrum_peaks_per_hour {
            assert!(rel(pk.period_hours * pk.freq_per_hour, 1.0) < UNIT_REL_TOL);
        }
        // Written directly (no `Value` on the way), the top-level keys are already sorted.
        let text = serde_json::to_string(sm).unwrap();
        let keys = top_level_keys(&text);
        let mut sorted = keys.clone();
        sorted.sort();
        assert_eq!(keys, sorted);
        assert!(keys.len() > 30 && keys.contains(&"published".to_string()));
        // `tumble invert --analysis summary.json` reads this text back: its seeds are the
        // report's ranked readings, bit for bit (JSON writes the shortest round-trip digits).
        let expect: Vec<Seed> = seeds_from_report(&st.report, 3)
            .into_iter()
            .filter(|s| matches!(s.model, RotationModel::Tumbler(_)))
            .collect();
        assert!(
            !expect.is_empty(),
            "the two-period candidates have readings"
        );
        assert_eq!(seeds_from_summary_json(&text, 3).unwrap(), expect);
    }
}
