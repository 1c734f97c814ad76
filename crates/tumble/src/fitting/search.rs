//! The search for the best one- and two-period fits, seeded from the peaks of a Lomb-Scargle
//! periodogram.
//!
//! 1. **Seeds.** The generalised Lomb-Scargle periodogram of the block-centred data from `1/T` to
//!    `fmax` (`1/(10 T)` steps); its strongest peaks `f_p` give the base candidates `f_p` and
//!    `f_p/2` (a double-peaked lightcurve puts its strongest peak at twice the base frequency).
//! 2. **One period.** Each base candidate: a scan of `+-box` at `0.05/T` with the order-4 series,
//!    then Levenberg-Marquardt; the three best are refitted at every order `1..=single_max_order`
//!    and the lowest BIC wins.
//! 3. **Two periods.** Every non-degenerate pair of base candidates: a grid scan of the box
//!    `+-box` around the pair with the `search_order` series, Levenberg-Marquardt at `order` from
//!    the grid's best point; the refined solutions, freed of duplicates, are the candidates, ranked
//!    by BIC (all at the same order, so by chi-square). The best is refitted at orders `2..=order`.
//! 4. **Errors.** Every reported fit's standard errors are inflated by its red-noise factor
//!    ([`Fit::with_red_noise`]).

use rayon::prelude::*;

use super::lines::{self, LineEstimate, RelationLattice};
use super::model::{self, Layout, min_combination_cpd, terms};
use super::{Fit, FitData, FitError, fit};
use crate::progress::Progress;
use crate::spectra::{
    FreqGrid, LombScargleOptions, LsMethod, Peak, PeakOptions, Spectrum, find_peaks, lomb_scargle,
};
use crate::timeseries::TimeSeries;
use crate::tolerances::{
    FIT_BIC_STRONG_EVIDENCE, FIT_MIN_COMBINATION_RESOLUTIONS, MONOMODAL_MAX_AMPLITUDE_MAG,
};

/// Options of [`analyze`]. Widths and steps are in units of the resolution `1/T`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SearchOptions {
    /// Highest order of the two-period series (default 4, as Pravec et al. 2005 use).
    pub order: usize,
    /// Order of the two-period grid scans (default 3: the scans are the cost).
    pub search_order: usize,
    /// Highest order at which the leading candidates are compared and the best is refitted
    /// (default 8; only orders with at least 6 points per parameter).
    pub max_order: usize,
    /// Highest order tried for the single-period series (default 8).
    pub single_max_order: usize,
    /// Lowest base frequency, c/d (default `0.5/T`).
    pub fmin_cpd: Option<f64>,
    /// Highest frequency searched, c/d (default `None`: the pseudo-Nyquist frequency of the
    /// data, [`FitData::auto_fmax_cpd`]).
    pub fmax_cpd: Option<f64>,
    /// Number of periodogram peaks that seed the search (default 3; the prewhitened lines seed it
    /// too).
    pub seed_peaks: usize,
    /// Further base frequencies to try, c/d (e.g. published values).
    pub extra_seeds_cpd: Vec<f64>,
    /// Two-period candidates kept (default 10).
    pub max_candidates: usize,
    /// Half width of the scan box around each seed (default 1).
    pub box_half_width_resolutions: f64,
    /// Step of the two-period scan (default 0.5).
    pub box_step_resolutions: f64,
    /// Also scan the whole plane `fmin <= f1 < f2 <= global_fmax_cpd` (step `0.25/T`, at
    /// `search_order`), and refine its best local minima, so that a pair with no periodogram peak
    /// near it is not missed. Default off (the cost grows as the square of the range).
    pub global_scan: bool,
    /// Upper end of the global scan, c/d (default: the highest base candidate).
    pub global_fmax_cpd: Option<f64>,
    /// Seed two-period fits from the integer relations of the prewhitened lines (default true).
    pub line_seeds: bool,
    /// Strongest peaks of the periodogram of the best single-period fit's residuals, each paired
    /// with that fit's frequency as a two-period seed (default 0). A line of the second period
    /// `j f1 + k f2` with `k = +-1` spans, with `f1`, the lattice of `(f1, f2)` itself: one
    /// prewhitening step finds the second period's lattice without the prewhitened lines' cost.
    pub residual_seeds: usize,
    /// Base candidates whose single-period scan is refined by Levenberg-Marquardt, the best by
    /// their scan's chi-square (default `usize::MAX`: all).
    pub single_refined: usize,
    /// Two-period starts refined by Levenberg-Marquardt (default `usize::MAX`: all): the box
    /// scans, by their best chi-square, and the relation seeds, by the chi-square at their point
    /// (both at `search_order`), ranked together and the best kept.
    pub pairs_refined: usize,
    /// Refit the double-peaked alternative of a single-peaked fit and the best two-period
    /// candidate at one order, the lowest BIC of the linear fits at their frequencies, by one
    /// Levenberg-Marquardt (default false: every order is refined and the lowest BIC wins). The
    /// single-period refit always works this way (and, lean, reuses the candidate when its order
    /// is the scan's). A two-period pair must then also be non-degenerate at `max_order`, the
    /// highest order it may be reported at, to be scanned or refined.
    pub lean_refits: bool,
    /// How widely the relations of the prewhitened lines are searched.
    pub relations: lines::RelationSearch,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            order: 4,
            search_order: 3,
            max_order: 8,
            single_max_order: 8,
            fmin_cpd: None,
            fmax_cpd: None,
            seed_peaks: 3,
            extra_seeds_cpd: Vec::new(),
            max_candidates: 10,
            box_half_width_resolutions: 1.0,
            box_step_resolutions: 0.5,
            global_scan: false,
            global_fmax_cpd: None,
            line_seeds: true,
            residual_seeds: 0,
            single_refined: usize::MAX,
            pairs_refined: usize::MAX,
            lean_refits: false,
            relations: lines::RelationSearch::default(),
        }
    }
}

impl SearchOptions {
    /// Check every option (done by [`analyze`] before any work).
    pub fn validate(&self) -> Result<(), FitError> {
        let bad = |name, value: f64, reason| {
            Err(FitError::InvalidParameter {
                name,
                value,
                reason,
            })
        };
        if !(2..=12).contains(&self.order) {
            return bad("order", self.order as f64, "must be in 2..=12");
        }
        if !(self.order..=16).contains(&self.max_order) {
            return bad("max_order", self.max_order as f64, "must be in order..=16");
        }
        if !(1..=self.order).contains(&self.search_order) {
            return bad(
                "search_order",
                self.search_order as f64,
                "must be in 1..=order",
            );
        }
        if !(1..=24).contains(&self.single_max_order) {
            return bad(
                "single_max_order",
                self.single_max_order as f64,
                "must be in 1..=24",
            );
        }
        if let Some(f) = self.fmax_cpd
            && !(f.is_finite() && f > 0.0)
        {
            return bad("fmax_cpd", f, "must be positive");
        }
        if let Some(f) = self.fmin_cpd
            && !(f.is_finite() && f > 0.0 && self.fmax_cpd.is_none_or(|m| f < m))
        {
            return bad("fmin_cpd", f, "must be positive and below fmax_cpd");
        }
        if self.seed_peaks == 0 && self.extra_seeds_cpd.is_empty() {
            return bad(
                "seed_peaks",
                0.0,
                "no seeds: give seed peaks or extra seeds",
            );
        }
        for &f in &self.extra_seeds_cpd {
            if !(f.is_finite() && f > 0.0) {
                return bad("extra seed (c/d)", f, "must be positive");
            }
        }
        if self.max_candidates == 0 {
            return bad("max_candidates", 0.0, "must be at least 1");
        }
        if self.single_refined == 0 {
            return bad("single_refined", 0.0, "must be at least 1");
        }
        if self.pairs_refined == 0 {
            return bad("pairs_refined", 0.0, "must be at least 1");
        }
        if self.residual_seeds > MAX_RESIDUAL_SEEDS {
            return bad(
                "residual_seeds",
                self.residual_seeds as f64,
                "must be at most MAX_RESIDUAL_SEEDS (10)",
            );
        }
        let w = self.box_half_width_resolutions;
        let s = self.box_step_resolutions;
        if !(w.is_finite() && w > 0.0 && w <= 10.0) {
            return bad("box_half_width_resolutions", w, "must be in (0, 10]");
        }
        if let Some(f) = self.global_fmax_cpd
            && !(f.is_finite() && f > 0.0)
        {
            return bad("global_fmax_cpd", f, "must be positive");
        }
        if !(s.is_finite() && s > 0.0 && s <= w) {
            return bad(
                "box_step_resolutions",
                s,
                "must be positive and at most the half width",
            );
        }
        Ok(())
    }
}

/// A two-period solution with the seed pair it came from.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Candidate {
    pub fit: Fit,
    /// The base-frequency pair whose box scan led here, c/d.
    pub seed_cpd: [f64; 2],
    /// The BIC that ranks the candidates: of `fit` (at `order`), or for the leading candidates of
    /// the linear fit at their best order up to `max_order` when lower.
    pub rank_bic: f64,
    /// The order of `rank_bic`.
    pub best_order: usize,
}

impl Candidate {
    fn new(fit: Fit, seed_cpd: [f64; 2]) -> Candidate {
        Candidate {
            rank_bic: fit.bic,
            best_order: fit.order,
            fit,
            seed_cpd,
        }
    }
}

/// What [`analyze`] found.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Analysis {
    /// The seed periodogram (generalised Lomb-Scargle, standard normalisation).
    pub periodogram: Spectrum,
    pub peaks: Vec<Peak>,
    /// Base-frequency candidates, c/d.
    pub bases_cpd: Vec<f64>,
    /// The best single-period fit (order chosen by BIC), at the rotation period: when the best fit
    /// is single-peaked with an amplitude above
    /// [`MONOMODAL_MAX_AMPLITUDE_MAG`](crate::tolerances::MONOMODAL_MAX_AMPLITUDE_MAG), this is
    /// the fit at half its frequency (double-peaked), and the single-peaked fit is kept in
    /// `single_monomodal`.
    pub single: Fit,
    pub single_monomodal: Option<Fit>,
    /// Lowest base frequency searched, c/d.
    pub fmin_cpd: f64,
    /// Highest frequency searched, c/d.
    pub fmax_cpd: f64,
    /// The single-period solutions from every base candidate at the scan order, best first.
    pub single_candidates: Vec<Fit>,
    /// The best two-period fit (order chosen by BIC), if any could be fitted.
    pub two: Option<Fit>,
    /// Distinct two-period solutions at `order`, best first by [`Candidate::rank_bic`].
    pub candidates: Vec<Candidate>,
    /// `BIC(single) - BIC(two)`.
    pub delta_bic: Option<f64>,
    /// `delta_bic > FIT_BIC_STRONG_EVIDENCE`.
    pub single_period_rejected: bool,
    /// Pairs of base candidates whose boxes were scanned.
    pub pairs_scanned: usize,
    /// Grid points of the global scan (0 when off).
    pub global_evaluations: usize,
    /// The prewhitened lines, strongest first.
    pub lines: Vec<LineEstimate>,
    /// The lattices their integer relations suggest, best first (each seeds a fit).
    pub relation_lattices: Vec<RelationLattice>,
    /// Offsets (c/d) of the strong sidelobes of the spectral window: where aliases lie.
    pub alias_offsets_cpd: Vec<f64>,
}

/// Accuracy of the seed periodogram's fast (NUFFT) sums relative to its largest power: far below
/// any peak that seeds a fit, and the periodogram is reported only as a plot and a table.
const SEED_LS_REL_TOL: f64 = 1e-6;
/// Order of the single-period scans.
const SINGLE_SCAN_ORDER: usize = 4;
/// Step of the single-period scans, in `1/T`.
const SINGLE_SCAN_STEP: f64 = 0.05;
/// Single-period solutions refitted at every order.
const SINGLE_REFIT: usize = 3;
/// Base candidates closer than this (in `1/T`) are one.
const SAME_BASE_RESOLUTIONS: f64 = 0.25;
/// Two solutions whose frequencies all agree within this (in `1/T`) are one candidate.
const SAME_SOLUTION_RESOLUTIONS: f64 = 0.2;

/// Search the best one- and two-period fits of `data`.
pub fn analyze(
    data: &FitData,
    opts: &SearchOptions,
    progress: &dyn Progress,
) -> Result<Analysis, FitError> {
    opts.validate()?;
    let span = data.span_days();
    let res = 1.0 / span;
    // With free zero points, a period much longer than a block is constrained only by the
    // blocks' slopes, which extinction trends mimic. By default a base must complete a third of a
    // cycle (and show a turning point) within the longest block: f >= 1/(3 longest block).
    let longest = data.longest_fitted_block_days();
    let fmin_default = if longest > 0.0 {
        (0.5 * res).max(1.0 / (3.0 * longest))
    } else {
        0.5 * res
    };
    let fmin_base = opts.fmin_cpd.unwrap_or(fmin_default);
    let fmax_cpd = opts.fmax_cpd.unwrap_or_else(|| data.auto_fmax_cpd());
    if fmax_cpd <= fmin_base {
        return Err(FitError::InvalidParameter {
            name: "fmax_cpd",
            value: fmax_cpd,
            reason: "is not above the lowest base frequency (fmin): the data's cadence and span leave no frequency to search",
        });
    }

    // 1. Seeds.
    let series = TimeSeries::new(
        data.centered_t().to_vec(),
        data.centered_mag().to_vec(),
        data.has_errors()
            .then(|| data.weights().iter().map(|w| 1.0 / w.sqrt()).collect()),
    )
    .map_err(crate::spectra::SpectraError::from)?;
    let grid = FreqGrid::from_range(res.min(fmax_cpd * 0.5), fmax_cpd, res / 10.0)?;
    let ls_opts = LombScargleOptions {
        method: LsMethod::Fast {
            rel_tol: SEED_LS_REL_TOL,
        },
        ..LombScargleOptions::default()
    };
    let periodogram = lomb_scargle(&series, &grid, &ls_opts)?;
    let peak_opts = seed_peak_options(span, opts.seed_peaks.max(1));
    let peaks = if opts.seed_peaks > 0 {
        find_peaks(&periodogram.grid, periodogram.power(), None, &peak_opts)?
    } else {
        Vec::new()
    };
    let mut bases: Vec<f64> = Vec::new();
    let mut push = |f: f64| {
        if f >= fmin_base
            && !bases
                .iter()
                .any(|b| (b - f).abs() < SAME_BASE_RESOLUTIONS * res)
        {
            bases.push(f);
        }
    };
    for p in peaks.iter().take(opts.seed_peaks) {
        push(p.freq_cpd);
        push(0.5 * p.freq_cpd);
    }
    for &f in &opts.extra_seeds_cpd {
        push(f);
    }
    if bases.is_empty() {
        return Err(FitError::NoSolution {
            what: "period",
            reason: "the periodogram has no peak above the lowest base frequency".into(),
        });
    }

    // 2. One period.
    let single_layout = Layout {
        n_offsets: data.n_offsets(),
        terms: terms(SINGLE_SCAN_ORDER.min(opts.single_max_order), false),
    };
    // Each base's scan, then Levenberg-Marquardt from the best `single_refined` scans (in base
    // order, so that ties keep it).
    let scans: Vec<Option<(f64, f64)>> = bases
        .par_iter()
        .map(|&f0| {
            let steps = (opts.box_half_width_resolutions / SINGLE_SCAN_STEP).round() as i64;
            (-steps..=steps)
                .map(|i| f0 + i as f64 * SINGLE_SCAN_STEP * res)
                .filter(|&f| f >= fmin_base)
                .filter_map(|f| model::chi2_at(data, &single_layout, &[f]).map(|c| (c, f)))
                .min_by(|a, b| a.0.total_cmp(&b.0))
        })
        .collect();
    let chosen = best_indices(&scans, opts.single_refined, |s| s.map(|(c, _)| c));
    let mut single_candidates: Vec<Fit> = chosen
        .par_iter()
        .filter_map(|&i| {
            let (_, f) = scans[i]?;
            fit(data, &[f], single_layout.terms.len(), true)
                .ok()
                .filter(|fit| fit.freqs_cpd[0] >= fmin_base)
        })
        .collect();
    single_candidates.sort_by(|a, b| a.bic.total_cmp(&b.bic));
    dedupe(&mut single_candidates, res);
    // Each of the best candidates at its best order by the BIC of the linear fit at its refined
    // frequency (cheap), then Levenberg-Marquardt at that order only.
    let single = single_candidates
        .iter()
        .take(SINGLE_REFIT)
        .collect::<Vec<_>>()
        .par_iter()
        .filter_map(|c| {
            let f = c.freqs_cpd[0];
            let order = best_single_order(data, f, 1..=opts.single_max_order)?;
            if opts.lean_refits && order == c.order {
                // Already refined at that order.
                return Some((*c).clone());
            }
            fit(data, &c.freqs_cpd, order, true).ok()
        })
        .filter(|f| f.freqs_cpd[0] >= fmin_base)
        .collect::<Vec<Fit>>()
        // In candidate order: rayon's `min_by` may return any of equal minima (two seeds that
        // converge to one BIC with errors apart in the last bits), which made the result depend
        // on the thread schedule.
        .into_iter()
        .min_by(|a, b| a.bic.total_cmp(&b.bic))
        .ok_or_else(|| FitError::NoSolution {
            what: "single-period series",
            reason: "every seed failed (too few points for the order?)".into(),
        })?;
    // A large-amplitude single-peaked fit is half of a double-peaked rotation lightcurve.
    let (maxima, amplitude) = single.maxima_per_cycle();
    let (single, single_monomodal) = if maxima == 1 && amplitude > MONOMODAL_MAX_AMPLITUDE_MAG {
        let f_half = 0.5 * single.freqs_cpd[0];
        let orders = 1..=opts.single_max_order.max(2 * single.order);
        let doubled = if opts.lean_refits {
            best_single_order(data, f_half, orders)
                .and_then(|order| fit(data, &[f_half], order, true).ok())
        } else {
            orders
                .filter_map(|order| fit(data, &[f_half], order, true).ok())
                .min_by(|a, b| a.bic.total_cmp(&b.bic))
        };
        match doubled {
            Some(d) => (d, Some(single)),
            None => (single, None),
        }
    } else {
        (single, None)
    };

    // 3. Two periods.
    // A lean search refines its candidates below `max_order` and may report them at it: a pair
    // degenerate at `max_order` is neither scanned nor refined, since there it spans the
    // harmonics of one period.
    let accept_order = if opts.lean_refits {
        opts.max_order
    } else {
        opts.order
    };
    let scan_order = if opts.lean_refits {
        opts.max_order
    } else {
        opts.search_order
    };
    let min_comb = SEARCH_MIN_COMBINATION_RESOLUTIONS * res;
    let mut pairs = Vec::new();
    for (i, &a) in bases.iter().enumerate() {
        for &b in &bases[i + 1..] {
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            if min_combination_cpd(lo, hi, scan_order) >= min_comb {
                pairs.push([lo, hi]);
            }
        }
    }
    // Pairs of the single fit's frequency with the strongest lines of its residuals.
    if opts.residual_seeds > 0 {
        let f_single = single.freqs_cpd[0];
        for r in residual_peaks(data, &single, &grid, &ls_opts, span, opts.residual_seeds) {
            let (lo, hi) = if f_single < r {
                (f_single, r)
            } else {
                (r, f_single)
            };
            let known = pairs.iter().any(|p: &[f64; 2]| {
                (p[0] - lo).abs() < SAME_BASE_RESOLUTIONS * res
                    && (p[1] - hi).abs() < SAME_BASE_RESOLUTIONS * res
            });
            if lo >= fmin_base && !known && min_combination_cpd(lo, hi, scan_order) >= min_comb {
                pairs.push([lo, hi]);
            }
        }
    }
    progress.start(pairs.len() as u64);

    let steps = (opts.box_half_width_resolutions / opts.box_step_resolutions).round() as i64;
    let box_scans: Vec<Option<(f64, [f64; 2])>> = pairs
        .par_iter()
        .map(|&[a, b]| {
            let mut best: Option<(f64, [f64; 2])> = None;
            for i in -steps..=steps {
                let f1 = a + i as f64 * opts.box_step_resolutions * res;
                for k in -steps..=steps {
                    let f2 = b + k as f64 * opts.box_step_resolutions * res;
                    if f1 < fmin_base
                        || f2 < fmin_base
                        || min_combination_cpd(f1, f2, scan_order) < min_comb
                    {
                        continue;
                    }
                    let layout = Layout::new(data, opts.search_order, &[f1, f2]);
                    if let Some(c) = model::chi2_at(data, &layout, &[f1, f2])
                        && best.is_none_or(|(bc, _)| c < bc)
                    {
                        best = Some((c, [f1, f2]));
                    }
                }
            }
            best
        })
        .collect();
    // Seeds from the relations of the prewhitened lines: no scan (the relation fixes each base to
    // a fraction of 1/T).
    let found_lines = if opts.line_seeds {
        // Lines may lie below the lowest base (a base is a lattice vector, a line any point).
        lines::prewhiten_at_most(
            data,
            (0.5 * fmin_base).max(0.5 * res),
            fmax_cpd,
            opts.relations.lines,
        )
    } else {
        Vec::new()
    };
    let alias_offsets_cpd = lines::alias_offsets(data);
    let relations = lines::relation_lattices(
        &found_lines,
        span,
        fmax_cpd,
        RELATION_CANDIDATES,
        &alias_offsets_cpd,
        opts.relations,
    );
    let relation_seeds: Vec<[f64; 2]> = relations
        .iter()
        .filter_map(|r| searchable_basis(r.g_cpd, fmin_base, min_comb, accept_order))
        .collect();
    // Every start, box scans first and relation seeds after (the order of the candidates): its
    // point, its seed and the chi-square that chooses the `pairs_refined` refined (a relation
    // seed's at its point; infinite when that fit is singular, so that such seeds come last, and
    // when every start is refined anyway).
    let mut starts: Vec<Option<Start>> = box_scans
        .iter()
        .zip(&pairs)
        .map(|(s, &pair)| s.map(|(c, f)| (c, f, pair)))
        .collect();
    let relation_chi2 = |f: [f64; 2]| {
        if opts.pairs_refined == usize::MAX {
            return f64::INFINITY;
        }
        let layout = Layout::new(data, opts.search_order, &f);
        model::chi2_at(data, &layout, &f).unwrap_or(f64::INFINITY)
    };
    starts.extend(
        relation_seeds
            .iter()
            .map(|&f| Some((relation_chi2(f), f, f))),
    );
    let chosen = best_indices(&starts, opts.pairs_refined, |s| s.map(|(c, _, _)| c));
    let n_pairs = pairs.len();
    progress.advance((n_pairs - chosen.iter().filter(|&&i| i < n_pairs).count()) as u64);
    let mut candidates: Vec<Candidate> = chosen
        .par_iter()
        .filter_map(|&i| {
            let out = starts[i].and_then(|(_, f, seed)| {
                let fit = fit(data, &f, opts.order, true).ok()?;
                let (f1, f2) = (fit.freqs_cpd[0], fit.freqs_cpd[1]);
                let ok = f1 >= fmin_base
                    && f2 >= fmin_base
                    && min_combination_cpd(f1, f2, accept_order) >= min_comb;
                ok.then(|| Candidate::new(normalise_pair(fit), seed))
            });
            if i < n_pairs {
                progress.advance(1);
            }
            out
        })
        .collect();
    let mut global_evaluations = 0;
    if opts.global_scan {
        let fmax = opts
            .global_fmax_cpd
            .unwrap_or_else(|| bases.iter().copied().fold(fmin_base, f64::max));
        let (found, evaluations) = global_minima(data, opts, fmin_base, fmax, res, min_comb)?;
        global_evaluations = evaluations;
        let refined: Vec<Candidate> = found
            .par_iter()
            .filter_map(|&f| {
                let fit = fit(data, &f, opts.order, true).ok()?;
                let (f1, f2) = (fit.freqs_cpd[0], fit.freqs_cpd[1]);
                (f1 >= fmin_base
                    && f2 >= fmin_base
                    && min_combination_cpd(f1, f2, accept_order) >= min_comb)
                    .then(|| Candidate::new(normalise_pair(fit), f))
            })
            .collect();
        candidates.extend(refined);
    }
    candidates.sort_by(|a, b| a.fit.bic.total_cmp(&b.fit.bic));
    let mut kept: Vec<Candidate> = Vec::new();
    for c in candidates {
        let same = kept.iter().any(|k| {
            (k.fit.freqs_cpd[0] - c.fit.freqs_cpd[0]).abs() < SAME_SOLUTION_RESOLUTIONS * res
                && (k.fit.freqs_cpd[1] - c.fit.freqs_cpd[1]).abs() < SAME_SOLUTION_RESOLUTIONS * res
        });
        if !same {
            kept.push(c);
        }
        if kept.len() == opts.max_candidates {
            break;
        }
    }
    // The leading candidates compared at their best order up to `max_order` (linear fits at the
    // refined frequencies): a strongly non-sinusoidal lightcurve (a state near the separatrix, a
    // high SNR) is not represented at order 4 by the true lattice or a wrong one, and the
    // comparison at order 4 is then a toss-up.
    let lead = kept.len().min(HIGH_ORDER_CANDIDATES);
    let best_order = |f: [f64; 2]| -> Option<(f64, usize)> {
        (2..=opts.max_order)
            .filter(|&order| min_combination_cpd(f[0], f[1], order) >= min_comb)
            .filter_map(|order| {
                let layout = Layout::new(data, order, &f);
                let p = layout.n_linear() + 2;
                if data.len() < HIGH_ORDER_POINTS_PER_PARAMETER * p {
                    return None;
                }
                model::chi2_at(data, &layout, &f).map(|c| (super::bic(c, data.len(), p), order))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0))
    };
    let mut lead_kept: Vec<Candidate> = kept
        .drain(..lead)
        .collect::<Vec<_>>()
        .into_par_iter()
        .map(|mut c| {
            let f = [c.fit.freqs_cpd[0], c.fit.freqs_cpd[1]];
            if let Some((b, o)) = best_order(f)
                && b < c.rank_bic
            {
                c.rank_bic = b;
                c.best_order = o;
            }
            c
        })
        .collect();
    // The leading candidates' rank BIC is at most their order-`order` BIC, which is at most every
    // later candidate's: the whole list stays sorted.
    lead_kept.sort_by(|a, b| a.rank_bic.total_cmp(&b.rank_bic));
    let best_high_order = lead_kept.first().map(|c| c.best_order);
    lead_kept.append(&mut kept);
    let kept = lead_kept;
    let two = kept.first().and_then(|best| {
        let top = best_high_order.unwrap_or(opts.order).max(opts.order);
        if opts.lean_refits {
            // `best_order` is the linear BIC's choice in 2..=max_order; at `order` the candidate
            // is already refined.
            let order = best.best_order;
            let f = if order == best.fit.order {
                Some(best.fit.clone())
            } else {
                fit(data, &best.fit.freqs_cpd, order, true).ok()
            };
            return f
                .filter(|f| {
                    min_combination_cpd(f.freqs_cpd[0], f.freqs_cpd[1], f.order) >= min_comb
                })
                .map(normalise_pair);
        }
        (2..=top)
            .filter_map(|order| fit(data, &best.fit.freqs_cpd, order, true).ok())
            .filter(|f| min_combination_cpd(f.freqs_cpd[0], f.freqs_cpd[1], f.order) >= min_comb)
            .map(normalise_pair)
            .min_by(|a, b| a.bic.total_cmp(&b.bic))
    });
    let delta_bic = two.as_ref().map(|t| single.bic - t.bic);
    // Standard errors of every reported fit allow for time-correlated residuals.
    let red = |f: Fit| f.with_red_noise(data);
    let single = red(single);
    let single_monomodal = single_monomodal.map(red);
    let two = two.map(red);
    let single_candidates: Vec<Fit> = single_candidates.into_iter().map(red).collect();
    let kept: Vec<Candidate> = kept
        .into_iter()
        .map(|c| Candidate {
            fit: red(c.fit),
            ..c
        })
        .collect();
    Ok(Analysis {
        periodogram,
        peaks,
        bases_cpd: bases,
        single,
        single_monomodal,
        fmin_cpd: fmin_base,
        fmax_cpd,
        single_candidates,
        two,
        candidates: kept,
        single_period_rejected: delta_bic.is_some_and(|d| d > FIT_BIC_STRONG_EVIDENCE),
        delta_bic,
        pairs_scanned: pairs.len(),
        global_evaluations,
        lines: found_lines,
        relation_lattices: relations,
        alias_offsets_cpd,
    })
}

/// The search keeps only two-period solutions whose terms are at least this many resolution
/// elements apart (`|a f1 + b f2|` over the design's term differences), the threshold of a single
/// fit. A larger one (1.0) would guard against dense lattices whose extra points fit the true lines
/// by leakage, but it also rejects true pairs closer than a resolution element: 'Oumuamua's
/// (0.126, 0.135)/h of Fraser et al. (2018) is one. Measured on the reduced harness (100 cases,
/// seed 1): 0.5 finds the true lattice in 70% of the strong tumblers, 1.0 in 72%, 1.5 in 68%, one
/// case apart of about 50 (a 2% step), within the noise of the measurement.
pub(crate) const SEARCH_MIN_COMBINATION_RESOLUTIONS: f64 = FIT_MIN_COMBINATION_RESOLUTIONS;

/// Leading candidates compared at their best order up to `max_order`.
const HIGH_ORDER_CANDIDATES: usize = 4;
/// A higher order is tried only with at least this many points per parameter (below it the
/// linear fit of a gapped series is ill-conditioned and its BIC unreliable).
const HIGH_ORDER_POINTS_PER_PARAMETER: usize = 6;

/// A two-period start: the chi-square that ranks it, its point, and its seed pair.
type Start = (f64, [f64; 2], [f64; 2]);

/// Most [`SearchOptions::residual_seeds`].
pub const MAX_RESIDUAL_SEEDS: usize = 10;

/// The indices of the `k` smallest keys (`None` never chosen), in index order: a tie keeps the
/// earlier index, so the choice does not depend on the thread schedule.
fn best_indices<T>(items: &[T], k: usize, key: impl Fn(&T) -> Option<f64>) -> Vec<usize> {
    let mut keyed: Vec<(f64, usize)> = items
        .iter()
        .enumerate()
        .filter_map(|(i, t)| key(t).map(|c| (c, i)))
        .collect();
    if k < keyed.len() {
        keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        keyed.truncate(k);
    }
    let mut idx: Vec<usize> = keyed.into_iter().map(|(_, i)| i).collect();
    idx.sort_unstable();
    idx
}

/// The peak search of the seed periodograms: every local maximum above the noise, the `k`
/// strongest, the noise from a window of at least `8/T`.
fn seed_peak_options(span: f64, k: usize) -> PeakOptions {
    let mut o = PeakOptions::for_span(span);
    o.min_snr = 1.0;
    o.max_peaks = k;
    // As `8 res` with `res = 1/span`, the seed search's own expression (the same bits).
    o.noise_window_cpd = o.noise_window_cpd.max(8.0 * (1.0 / span));
    o
}

/// The order in `orders` whose linear single-period fit at `f` has the lowest BIC (the first of
/// equal ones).
fn best_single_order(
    data: &FitData,
    f: f64,
    orders: std::ops::RangeInclusive<usize>,
) -> Option<usize> {
    orders
        .filter_map(|order| {
            let layout = Layout::new(data, order, &[f]);
            let p = layout.n_linear() + 1;
            model::chi2_at(data, &layout, &[f]).map(|x| (super::bic(x, data.len(), p), order))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, order)| order)
}

/// The strongest peaks (c/d) of the periodogram of `single`'s residuals on `grid`.
fn residual_peaks(
    data: &FitData,
    single: &Fit,
    grid: &FreqGrid,
    ls_opts: &LombScargleOptions,
    span: f64,
    k: usize,
) -> Vec<f64> {
    let resid = single.residuals_mag(data);
    let Ok(series) = TimeSeries::new(
        data.centered_t().to_vec(),
        resid,
        data.has_errors()
            .then(|| data.weights().iter().map(|w| 1.0 / w.sqrt()).collect()),
    ) else {
        return Vec::new();
    };
    let Ok(pg) = lomb_scargle(&series, grid, ls_opts) else {
        return Vec::new();
    };
    find_peaks(&pg.grid, pg.power(), None, &seed_peak_options(span, k))
        .map(|p| p.into_iter().take(k).map(|p| p.freq_cpd).collect())
        .unwrap_or_default()
}

/// Relation lattices that seed fits.
const RELATION_CANDIDATES: usize = 8;

/// A basis of the lattice of `g` (reduced, `g1 < g2`) whose frequencies are both at least `fmin`
/// and whose design is not degenerate: `g` itself, else `(g2 - g1, g2)`, `(g2, g1 + g2)`.
fn searchable_basis(g: [f64; 2], fmin: f64, min_comb: f64, order: usize) -> Option<[f64; 2]> {
    let [g1, g2] = g;
    [[g1, g2], [g2 - g1, g2], [g2, g1 + g2], [g2, g2 + 2.0 * g1]]
        .into_iter()
        .map(|[a, b]| if a <= b { [a, b] } else { [b, a] })
        .find(|&[a, b]| a >= fmin && b >= fmin && min_combination_cpd(a, b, order) >= min_comb)
}

/// Most grid points a global scan may evaluate (about a minute of work for 300 points).
pub(crate) const GLOBAL_SCAN_MAX_EVALUATIONS: usize = 2_000_000;
/// Step of the global scan, in `1/T`: a chi-square minimum of the two-period series is about
/// `1/T` wide in each frequency, so four steps per width find every one.
const GLOBAL_STEP_RESOLUTIONS: f64 = 0.25;
/// Local minima of the global scan refined by Levenberg-Marquardt.
const GLOBAL_MINIMA: usize = 20;

/// The best local minima (8-neighbour) of chi-square over the grid `fmin <= f1 < f2 <= fmax`.
fn global_minima(
    data: &FitData,
    opts: &SearchOptions,
    fmin: f64,
    fmax: f64,
    res: f64,
    min_comb: f64,
) -> Result<(Vec<[f64; 2]>, usize), FitError> {
    let step = GLOBAL_STEP_RESOLUTIONS * res;
    let n = ((fmax - fmin) / step).floor() as usize + 1;
    let evaluations = n * n.saturating_sub(1) / 2;
    if fmax <= fmin || evaluations > GLOBAL_SCAN_MAX_EVALUATIONS {
        return Err(FitError::InvalidParameter {
            name: "global_fmax_cpd",
            value: fmax,
            reason: "the global scan would need no or too many grid points (at most GLOBAL_SCAN_MAX_EVALUATIONS): narrow the range",
        });
    }
    let f = |i: usize| fmin + i as f64 * step;
    // chi2[i][k] for k > i; infinite where degenerate or not evaluated.
    let rows: Vec<Vec<f64>> = (0..n)
        .into_par_iter()
        .map(|i| {
            (0..n)
                .map(|k| {
                    if k <= i || min_combination_cpd(f(i), f(k), opts.search_order) < min_comb {
                        return f64::INFINITY;
                    }
                    let layout = Layout::new(data, opts.search_order, &[f(i), f(k)]);
                    model::chi2_at(data, &layout, &[f(i), f(k)]).unwrap_or(f64::INFINITY)
                })
                .collect()
        })
        .collect();
    let mut minima: Vec<(f64, [f64; 2])> = Vec::new();
    for i in 0..n {
        for k in i + 1..n {
            let c = rows[i][k];
            if !c.is_finite() {
                continue;
            }
            let mut is_min = true;
            for di in -1i64..=1 {
                for dk in -1i64..=1 {
                    if di == 0 && dk == 0 {
                        continue;
                    }
                    let (a, b) = (i as i64 + di, k as i64 + dk);
                    if a < 0 || b < 0 || a as usize >= n || b as usize >= n {
                        continue;
                    }
                    if rows[a as usize][b as usize] < c {
                        is_min = false;
                    }
                }
            }
            if is_min {
                minima.push((c, [f(i), f(k)]));
            }
        }
    }
    minima.sort_by(|a, b| a.0.total_cmp(&b.0));
    minima.truncate(GLOBAL_MINIMA);
    Ok((minima.into_iter().map(|(_, f)| f).collect(), evaluations))
}

/// Order a two-period fit so that `f1 < f2`, swapping `j` and `k` of every term.
fn normalise_pair(mut fit: Fit) -> Fit {
    if fit.freqs_cpd.len() == 2 && fit.freqs_cpd[0] > fit.freqs_cpd[1] {
        fit.freqs_cpd.swap(0, 1);
        fit.sigma_freqs_cpd.swap(0, 1);
        for t in &mut fit.terms {
            let (j, k) = (t.term.k, t.term.j);
            // Keep the stored sign convention: j >= 0, and k > 0 when j = 0.
            if j < 0 || (j == 0 && k < 0) {
                // cos(-x) = cos x, S sin(x) = (-S) sin(-x).
                t.term = super::Term { j: -j, k: -k };
                t.freq_cpd = -t.freq_cpd;
                t.sin_mag = -t.sin_mag;
            } else {
                t.term = super::Term { j, k };
            }
        }
    }
    fit
}

/// Drop single-period solutions within `SAME_SOLUTION_RESOLUTIONS / T` of a better one.
fn dedupe(fits: &mut Vec<Fit>, res: f64) {
    let mut kept: Vec<Fit> = Vec::new();
    for f in fits.drain(..) {
        if !kept
            .iter()
            .any(|k| (k.freqs_cpd[0] - f.freqs_cpd[0]).abs() < SAME_SOLUTION_RESOLUTIONS * res)
        {
            kept.push(f);
        }
    }
    *fits = kept;
}

#[cfg(test)]
mod tests {
    use super::best_indices;

    /// The `k` smallest keys in index order; ties keep the earlier index; `None` is never
    /// chosen; `k` beyond the keyed items returns them all.
    #[test]
    fn best_indices_choose_the_smallest_in_index_order() {
        let keys = [Some(3.0), None, Some(1.0), Some(2.0), Some(1.0), Some(0.5)];
        assert_eq!(best_indices(&keys, 1, |k| *k), vec![5]);
        assert_eq!(best_indices(&keys, 2, |k| *k), vec![2, 5]);
        // A tie for the third place goes to the earlier index (2 before 4).
        assert_eq!(best_indices(&keys, 3, |k| *k), vec![2, 4, 5]);
        assert_eq!(best_indices(&keys, 5, |k| *k), vec![0, 2, 3, 4, 5]);
        assert_eq!(best_indices(&keys, usize::MAX, |k| *k), vec![0, 2, 3, 4, 5]);
        assert_eq!(
            best_indices(&[None::<f64>; 3], 2, |k| *k),
            Vec::<usize>::new()
        );
    }
}
