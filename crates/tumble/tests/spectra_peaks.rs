//! Peaks on synthetic spectra with known answers: refinement, merging, SNR, aliases, errors.
//!
//! The spectra are a flat floor plus parabolic bumps `A (1 - ((f - fc)/w)^2)` (clipped at 0). A
//! parabola through three samples of a parabola is the parabola itself, so refined frequencies and
//! powers are exact up to rounding, and with the bumps covering a small part of every noise window
//! the median noise is the floor exactly: every expected number below is known in closed form.

use tumble::spectra::{
    AliasKind, FreqGrid, PeakOptions, SpectraError, find_peaks, window_sidelobes,
};

const DF: f64 = 0.001;
const RES: f64 = 0.034;
/// Half-width of the bumps: wider than 2 steps (three samples on the parabola), narrower than
/// the resolution.
const W: f64 = 0.02;
/// Rounding of `f0 + k df` and of the parabola's coefficients (values ~1e2, ~1e4 grid steps): far
/// below 1e-9 of a step.
const FREQ_TOL: f64 = 1e-9 * DF;
const POWER_TOL: f64 = 1e-9;

fn grid(n: usize) -> FreqGrid {
    FreqGrid::new(0.0, DF, n).unwrap()
}

fn spectrum(grid: &FreqGrid, floor: impl Fn(f64) -> f64, bumps: &[(f64, f64)]) -> Vec<f64> {
    spectrum_w(grid, floor, bumps, W)
}

fn spectrum_w(
    grid: &FreqGrid,
    floor: impl Fn(f64) -> f64,
    bumps: &[(f64, f64)],
    w: f64,
) -> Vec<f64> {
    (0..grid.n())
        .map(|k| {
            let f = grid.freq_cpd(k);
            let bump = bumps
                .iter()
                .map(|&(fc, a)| a * (1.0 - ((f - fc) / w).powi(2)).max(0.0))
                .sum::<f64>();
            floor(f) + bump
        })
        .collect()
}

fn opts() -> PeakOptions {
    PeakOptions {
        resolution_cpd: RES,
        noise_window_cpd: 2.0,
        min_snr: 4.0,
        max_peaks: 50,
        alias_tolerance_cpd: None,
    }
}

#[test]
fn refinement_snr_and_order_are_exact_on_parabolic_peaks() {
    let g = grid(12000);
    // Off-grid centres; local noise floors 1 (f < 6) and 4 (f >= 6).
    let bumps = [(3.0004, 100.0), (8.4567, 60.0), (10.1, 30.0)];
    let p = spectrum(&g, |f| if f < 6.0 { 1.0 } else { 4.0 }, &bumps);
    let peaks = find_peaks(&g, &p, None, &opts()).unwrap();
    assert_eq!(peaks.len(), 3, "{peaks:#?}");
    for (peak, &(fc, a)) in peaks.iter().zip(&bumps) {
        let floor = if fc < 6.0 { 1.0 } else { 4.0 };
        assert!((peak.freq_cpd - fc).abs() < FREQ_TOL, "{peak:?} vs {fc}");
        assert!((peak.power - (floor + a)).abs() < POWER_TOL, "{peak:?}");
        assert_eq!(peak.noise, floor);
        assert!((peak.snr - (floor + a) / floor).abs() < POWER_TOL);
        assert!(peak.alias_of.is_none() && peak.false_alarm.is_none());
        assert!((g.freq_cpd(peak.index) - fc).abs() <= 0.5 * DF);
    }
    // max_peaks keeps the strongest; min_snr drops the weak one (SNR (4+30)/4 = 8.5).
    let two = find_peaks(
        &g,
        &p,
        None,
        &PeakOptions {
            max_peaks: 2,
            ..opts()
        },
    )
    .unwrap();
    assert_eq!(two, peaks[..2]);
    let strong = find_peaks(
        &g,
        &p,
        None,
        &PeakOptions {
            min_snr: 9.0,
            ..opts()
        },
    )
    .unwrap();
    assert_eq!(strong.len(), 2);
    assert!(
        find_peaks(
            &g,
            &p,
            None,
            &PeakOptions {
                max_peaks: 0,
                ..opts()
            }
        )
        .unwrap()
        .is_empty()
    );
}

#[test]
fn peaks_within_the_resolution_merge_and_resolved_ones_do_not() {
    let g = grid(12000);
    // Narrow bumps (half-width 0.008 c/d) so that 0.6 RES = 0.0204 c/d apart they do not overlap:
    // two maxima within the resolution (the stronger survives), and two at 1.5 RES (both survive).
    let p = spectrum_w(
        &g,
        |_| 1.0,
        &[
            (2.0, 50.0),
            (2.0 + 0.6 * RES, 40.0),
            (5.0, 50.0),
            (5.0 + 1.5 * RES, 40.0),
        ],
        0.008,
    );
    let peaks = find_peaks(&g, &p, None, &opts()).unwrap();
    let freqs: Vec<f64> = peaks.iter().map(|p| p.freq_cpd).collect();
    assert_eq!(peaks.len(), 3, "{freqs:?}");
    assert!(freqs.iter().any(|f| (f - 2.0).abs() < 1e-6));
    assert!(!freqs.iter().any(|f| (f - 2.0 - 0.6 * RES).abs() < 1e-3));
    assert!(freqs.iter().any(|f| (f - 5.0 - 1.5 * RES).abs() < 1e-6));
    // A noise bump on the flank of a peak (0.6 RES away) never becomes a peak of its own either.
    let flank = spectrum(&g, |_| 1.0, &[(7.0, 100.0), (7.0 + 0.6 * RES, 10.0)]);
    assert_eq!(find_peaks(&g, &flank, None, &opts()).unwrap().len(), 1);
}

#[test]
fn local_noise_excludes_the_peaks_own_resolution_element() {
    let g = grid(12000);
    // A broad bump (half-width 0.9 RES) on a floor of 1, in a narrow noise window of 3 RES: the
    // bump fills 60 % of the window, so a median that included the peak's own element (+-1 RES)
    // would lie on the bump; without it, every remaining sample (1 to 1.5 RES away) is floor.
    let fc = 4.0;
    let wide = 0.9 * RES;
    let p: Vec<f64> = (0..g.n())
        .map(|k| {
            let f = g.freq_cpd(k);
            1.0 + 100.0 * (1.0 - ((f - fc) / wide).powi(2)).max(0.0)
        })
        .collect();
    let o = PeakOptions {
        noise_window_cpd: 3.0 * RES,
        ..opts()
    };
    let peaks = find_peaks(&g, &p, None, &o).unwrap();
    assert_eq!(peaks.len(), 1);
    assert_eq!(peaks[0].noise, 1.0);
}

#[test]
fn daily_aliases_are_flagged_with_their_parent() {
    let g = grid(12000);
    let parent = 3.0;
    let bumps = [
        (parent, 100.0),
        (parent + 1.0 + 0.01, 50.0), // within the default tolerance (RES)
        (parent - 1.0, 40.0),
        (parent + 2.0, 30.0),
        (parent - 2.0 - 0.02, 20.0),
        (3.5, 45.0),                 // unrelated
        (parent + 1.0 + 2.0, 25.0),  // +2 c/d from a flagged alias, +3 from the parent: not flagged
        (parent + 1.0 + 0.05, 10.0), // outside the tolerance of +1 (but 1.5 RES from that alias)
    ];
    let p = spectrum(&g, |_| 1.0, &bumps);
    let peaks = find_peaks(&g, &p, None, &opts()).unwrap();
    let at = |f: f64| {
        peaks
            .iter()
            .find(|p| (p.freq_cpd - f).abs() < 1e-6)
            .unwrap_or_else(|| panic!("{f}: {peaks:#?}"))
    };
    let daily = |f: f64| at(f).alias_of.map(|a| (a.parent_freq_cpd, a.kind));
    assert_eq!(at(parent).alias_of, None);
    for (f, n) in [
        (parent + 1.01, 1),
        (parent - 1.0, -1),
        (parent + 2.0, 2),
        (parent - 2.02, -2),
    ] {
        let (pf, kind) = daily(f).unwrap_or_else(|| panic!("{f} not flagged"));
        assert!((pf - parent).abs() < 1e-9);
        assert_eq!(kind, AliasKind::Daily { cycles_per_day: n });
    }
    assert_eq!(daily(3.5), None);
    assert_eq!(daily(6.0), None);
    assert_eq!(daily(parent + 1.05), None);
    // A tolerance of 0.005 c/d no longer reaches the +1.01 and -2.02 aliases.
    let tight = find_peaks(
        &g,
        &p,
        None,
        &PeakOptions {
            alias_tolerance_cpd: Some(0.005),
            ..opts()
        },
    )
    .unwrap();
    let flagged: Vec<f64> = tight
        .iter()
        .filter(|p| p.alias_of.is_some())
        .map(|p| p.freq_cpd)
        .collect();
    assert_eq!(flagged.len(), 2, "{flagged:?}");
}

/// A window |W|^2 on 0..3 c/d: main lobe at 0 (power 1), sidelobes at 0.37 (0.3), 1.0 (0.5),
/// 2.0 (0.2) and a weak one at 1.6 (0.005, below `SIDELOBE_MIN_REL_POWER`).
fn window() -> (FreqGrid, Vec<f64>) {
    let g = grid(3000);
    let lobes = [(0.37, 0.3), (1.0, 0.5), (2.0, 0.2), (1.6, 0.005)];
    let p = (0..g.n())
        .map(|k| {
            let f = g.freq_cpd(k);
            let main = (1.0 - (f / W).powi(2)).max(0.0);
            let side: f64 = lobes
                .iter()
                .map(|&(fc, a)| a * (1.0 - ((f - fc) / W).powi(2)).max(0.0))
                .sum();
            main + side + 1e-4
        })
        .collect();
    (g, p)
}

#[test]
fn window_sidelobes_are_found_and_refined() {
    let (wg, wp) = window();
    let lobes = window_sidelobes(&wg, &wp).unwrap();
    let want = [(1.0, 0.5), (0.37, 0.3), (2.0, 0.2)];
    assert_eq!(lobes.len(), want.len(), "{lobes:?}");
    for ((o, r), (wo, wr)) in lobes.iter().zip(want) {
        assert!((o - wo).abs() < FREQ_TOL, "{o} vs {wo}");
        // Relative to W(0) = 1 + 1e-4, on a floor of 1e-4.
        assert!(
            (r - (wr + 1e-4) / (1.0 + 1e-4)).abs() < POWER_TOL,
            "{r} vs {wr}"
        );
    }
}

#[test]
fn sidelobe_aliases_are_flagged_only_when_leakage_explains_them() {
    let (wg, wp) = window();
    let g = grid(12000);
    let bumps = [
        (3.0, 100.0),
        (3.37, 25.0), // leakage 0.3 * 101: flagged +0.37
        (2.63, 20.0), // flagged -0.37
        (8.0, 99.0),
        (8.37, 95.0), // too strong for a 0.3 sidelobe of 100 (> 3 * 30): a true term
        (4.6, 5.0),   // at the weak 1.6 c/d lobe: not used
    ];
    let p = spectrum(&g, |_| 1.0, &bumps);
    let peaks = find_peaks(&g, &p, Some((&wg, &wp)), &opts()).unwrap();
    let kind = |f: f64| {
        let p = peaks
            .iter()
            .find(|p| (p.freq_cpd - f).abs() < 1e-6)
            .unwrap_or_else(|| panic!("{f}: {peaks:#?}"));
        p.alias_of.map(|a| (a.parent_freq_cpd, a.kind))
    };
    let (parent, k) = kind(3.37).unwrap();
    assert!((parent - 3.0).abs() < 1e-9);
    assert!(
        matches!(k, AliasKind::WindowSidelobe { offset_cpd } if (offset_cpd - 0.37).abs() < 1e-6)
    );
    assert!(
        matches!(kind(2.63), Some((_, AliasKind::WindowSidelobe { offset_cpd })) if (offset_cpd + 0.37).abs() < 1e-6)
    );
    assert_eq!(kind(8.37), None);
    assert_eq!(kind(4.6), None);
    // 4.0 would be a daily alias even though the window also has a lobe at 1.0: Daily wins.
    let p = spectrum(&g, |_| 1.0, &[(3.0, 100.0), (4.0, 30.0)]);
    let peaks = find_peaks(&g, &p, Some((&wg, &wp)), &opts()).unwrap();
    assert_eq!(
        peaks[1].alias_of.unwrap().kind,
        AliasKind::Daily { cycles_per_day: 1 }
    );
}

#[test]
fn bad_input_gives_typed_errors() {
    let g = grid(100);
    let p = vec![1.0; 100];
    let is_param = |r: Result<_, SpectraError>, name: &str| matches!(r, Err(SpectraError::InvalidParameter { name: n, .. }) if n == name);
    assert!(is_param(find_peaks(&g, &p[..99], None, &opts()), "power"));
    let mut nan = p.clone();
    nan[7] = f64::NAN;
    assert!(is_param(find_peaks(&g, &nan, None, &opts()), "power"));
    for (o, name) in [
        (
            PeakOptions {
                resolution_cpd: 0.0,
                ..opts()
            },
            "resolution_cpd",
        ),
        (
            PeakOptions {
                resolution_cpd: f64::INFINITY,
                ..opts()
            },
            "resolution_cpd",
        ),
        (
            PeakOptions {
                noise_window_cpd: RES,
                ..opts()
            },
            "noise_window_cpd",
        ),
        (
            PeakOptions {
                min_snr: -1.0,
                ..opts()
            },
            "min_snr",
        ),
        (
            PeakOptions {
                alias_tolerance_cpd: Some(f64::NAN),
                ..opts()
            },
            "alias_tolerance_cpd",
        ),
    ] {
        assert!(is_param(find_peaks(&g, &p, None, &o), name), "{name}");
    }
    // (An invalid grid cannot be built: see `bad_input_gives_typed_errors` of `spectra_lomb_scargle.rs`.)
    // The window must start at 0 and match its grid.
    let shifted = FreqGrid::new(0.5, DF, 100).unwrap();
    assert!(is_param(
        find_peaks(&g, &p, Some((&shifted, &p)), &opts()),
        "window grid start (c/d)"
    ));
    assert!(is_param(
        find_peaks(&g, &p, Some((&g, &p[..50])), &opts()),
        "window power"
    ));
    // Degenerate but valid: a flat spectrum has no peaks; a grid of 2 points has no interior.
    assert!(find_peaks(&g, &p, None, &opts()).unwrap().is_empty());
    assert!(
        find_peaks(&grid(2), &[1.0, 2.0], None, &opts())
            .unwrap()
            .is_empty()
    );
}
