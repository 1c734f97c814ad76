//! The files of `tumble analyze` beyond `summary.json`: the tables of the fit and the spectra,
//! the plots and `report.html`, all from a [`Study`].

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Result;
use tumble::analysis::summary::Summary;
use tumble::analysis::{Report, Study};
use tumble::fitting::{Analysis, Fit, FitData};

use crate::analyze_cmd::Loaded;
use crate::csvio::{csv_text, write_atomic};
use crate::html::escape;
use crate::output::pretty_json;
use crate::plot::{self, Panel, Series};

fn per_hour(f_cpd: f64) -> f64 {
    f_cpd / 24.0
}

/// A value as `summary.json` has it (`null` when not finite), for the report's text.
fn json_number(x: Option<f64>) -> String {
    serde_json::to_string(&x).unwrap_or_else(|_| "null".into())
}

/// A value read back from `summary.json`: NaN where the file has `null`.
fn finite(x: f64) -> f64 {
    if x.is_finite() { x } else { f64::NAN }
}

/// Every file of `analyze`: summary.json (whose text is returned), peaks.json, report.html and
/// [`write_tables_and_plots`].
pub(crate) fn write_outputs(
    loaded: &Loaded,
    study: &Study,
    out: &dyn Fn(&str) -> PathBuf,
) -> Result<String> {
    write_tables_and_plots(loaded, study, out)?;
    write_atomic(
        &out("peaks.json"),
        pretty_json(&study.summary.spectrum_peaks_per_hour)?.as_bytes(),
    )?;
    let text = pretty_json(&study.summary)?;
    write_atomic(&out("summary.json"), text.as_bytes())?;
    write_atomic(&out("report.html"), report_html(loaded, study).as_bytes())?;
    Ok(text)
}

/// The tables (data_fit, spectrum, periodogram, candidates), interpretations.json and the plots.
fn write_tables_and_plots(
    loaded: &Loaded,
    study: &Study,
    out: &dyn Fn(&str) -> PathBuf,
) -> Result<()> {
    let (data, a, cl, t0) = (&study.data, &study.report.fit, &study.clean, study.t0_days);
    let adopted = study.adopted();
    let t = &study.t_days;
    let mag = data.mag();
    let corrected = &study.corrected_mag;
    let model: Vec<f64> = t.iter().map(|&t| adopted.model_mag(t)).collect();
    let resid_two = adopted.residuals_mag(data);
    let resid_single = a.single.residuals_mag(data);
    let err = loaded
        .err
        .clone()
        .unwrap_or_else(|| vec![f64::NAN; t.len()]);
    let rows = (0..t.len()).map(|n| {
        vec![
            t[n],
            mag[n],
            err[n],
            data.groups()[n] as f64,
            corrected[n],
            model[n],
            resid_two[n],
            resid_single[n],
        ]
    });
    write_atomic(
        &out("data_fit.csv"),
        csv_text(
            &[
                "time_days",
                "mag",
                "mag_err",
                "block",
                "mag_on_reference_zero_point",
                "model_mag",
                "residual_mag",
                "residual_single_mag",
            ],
            rows,
        )
        .as_bytes(),
    )?;
    let rows = (0..cl.grid.n()).map(|k| {
        vec![
            per_hour(cl.grid.freq_cpd(k)),
            cl.dirty_power[k],
            cl.clean_power[k],
            cl.residual_power[k],
        ]
    });
    write_atomic(
        &out("spectrum.csv"),
        csv_text(
            &[
                "freq_per_hour",
                "dirty_power",
                "clean_power",
                "residual_power",
            ],
            rows,
        )
        .as_bytes(),
    )?;
    let pg = &a.periodogram;
    write_atomic(
        &out("periodogram.csv"),
        csv_text(
            &["freq_per_hour", "lomb_scargle_power"],
            (0..pg.grid.n()).map(|k| vec![per_hour(pg.grid.freq_cpd(k)), pg.values[k]]),
        )
        .as_bytes(),
    )?;
    let best_bic = a.candidates.first().map_or(f64::NAN, |c| c.rank_bic);
    write_atomic(
        &out("candidates.csv"),
        csv_text(
            &[
                "rank",
                "f1_per_hour",
                "f1_sigma_per_hour",
                "f2_per_hour",
                "f2_sigma_per_hour",
                "order",
                "chi2",
                "reduced_chi2",
                "bic",
                "delta_bic",
            ],
            a.candidates.iter().enumerate().map(|(i, c)| {
                vec![
                    (i + 1) as f64,
                    per_hour(c.fit.freqs_cpd[0]),
                    per_hour(c.fit.sigma_freqs_cpd[0]),
                    per_hour(c.fit.freqs_cpd[1]),
                    per_hour(c.fit.sigma_freqs_cpd[1]),
                    c.fit.order as f64,
                    c.fit.chi2,
                    c.fit.reduced_chi2,
                    c.rank_bic,
                    c.rank_bic - best_bic,
                ]
            }),
        )
        .as_bytes(),
    )?;
    write_atomic(
        &out("interpretations.json"),
        pretty_json(&study.summary.interpretations)?.as_bytes(),
    )?;

    // Plots.
    let f_per_hour: Vec<f64> = (0..cl.grid.n())
        .map(|k| per_hour(cl.grid.freq_cpd(k)))
        .collect();
    let mut markers = Vec::new();
    if let Some(two) = &a.two {
        markers.push((per_hour(two.freqs_cpd[0]), "f1".to_string()));
        markers.push((per_hour(two.freqs_cpd[1]), "f2".to_string()));
    }
    let panel = |title: &str, clean: bool, log_y| Panel {
        title: title.into(),
        x_label: "frequency [cycles/hour]",
        y_label: "power [mag^2]",
        series: vec![Series {
            label: if clean { "clean" } else { "dirty" },
            x: &f_per_hour,
            y: if clean {
                &cl.clean_power
            } else {
                &cl.dirty_power
            },
            points: false,
            color: if clean { plot::BLUE } else { plot::GREY },
            err: None,
        }],
        markers: markers.clone(),
        invert_y: false,
        log_y,
    };
    plot::plot_panels(
        &out("spectrum"),
        &[
            panel("dirty spectrum", false, false),
            // The same on a log axis: weak combination lines beside the strong ones.
            panel("dirty spectrum, log power", false, true),
            panel("CLEAN spectrum", true, false),
        ],
    )?;
    let folded = folded_panels(adopted, data, corrected);
    let panels: Vec<Panel> = folded
        .iter()
        .map(|(title, px, py, cx, cy)| Panel {
            title: title.clone(),
            x_label: "phase",
            y_label: "magnitude (zero points applied)",
            series: vec![
                Series {
                    label: "data",
                    x: px,
                    y: py,
                    points: true,
                    color: plot::BLUE,
                    err: loaded.err.as_deref(),
                },
                Series {
                    label: "fit",
                    x: cx,
                    y: cy,
                    points: false,
                    color: plot::RED,
                    err: None,
                },
            ],
            markers: Vec::new(),
            invert_y: true,
            log_y: false,
        })
        .collect();
    plot::plot_panels(&out("folded"), &panels)?;
    let t_rel: Vec<f64> = t.iter().map(|x| x - t0).collect();
    plot::plot_panels(
        &out("residuals"),
        &[Panel {
            title: format!(
                "residuals of the {} fit (rms {:.4} mag)",
                if adopted.is_two_period() {
                    "two-period"
                } else {
                    "single-period"
                },
                adopted.rms_residual_mag
            ),
            x_label: "time - first point (days)",
            y_label: "residual (mag)",
            series: vec![Series {
                label: "residual",
                x: &t_rel,
                y: &resid_two,
                points: true,
                color: plot::BLUE,
                err: loaded.err.as_deref(),
            }],
            markers: Vec::new(),
            invert_y: true,
            log_y: false,
        }],
    )?;
    Ok(())
}

type FoldedPanel = (String, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

/// Pravec et al.'s display of a two-period fit: for each period, the data less every other term,
/// folded on that period, with that period's own terms drawn over it.
fn folded_panels(fit: &Fit, data: &FitData, corrected: &[f64]) -> Vec<FoldedPanel> {
    let t = data.t_days();
    let n_periods = fit.freqs_cpd.len();
    (0..n_periods)
        .map(|q| {
            let own = |term: tumble::fitting::Term| {
                if n_periods == 1 {
                    true
                } else if q == 0 {
                    term.k == 0
                } else {
                    term.j == 0
                }
            };
            let p = fit.period_days(q);
            let (mut px, mut py) = (Vec::new(), Vec::new());
            for (n, &tn) in t.iter().enumerate() {
                let others = fit.model_mag(tn) - fit.c0_mag - fit.partial_mag(tn, own);
                px.push(((tn - fit.t_ref_days) / p).rem_euclid(1.0));
                py.push(corrected[n] - others);
            }
            let cx: Vec<f64> = (0..=400).map(|i| i as f64 / 400.0).collect();
            let cy = cx
                .iter()
                .map(|&ph| fit.c0_mag + fit.partial_mag(fit.t_ref_days + ph * p, own))
                .collect();
            (
                format!("P{} = {:.5} h (other terms subtracted)", q + 1, 24.0 * p),
                px,
                py,
                cx,
                cy,
            )
        })
        .collect()
}

/// `report.html`.
fn report_html(loaded: &Loaded, study: &Study) -> String {
    let (data, a, readings, peaks) = (
        &study.data,
        &study.report.fit,
        &study.readings,
        &study.peaks,
    );
    let summary: &Summary = &study.summary;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>tumble analyze</title>\
         <style>body{{font-family:sans-serif;max-width:1100px;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}</style></head><body>\
         <h1>tumble analyze: {}</h1><p>{} points over {:.3} d ({}), {} block(s); lowest base frequency searched {:.5}/h.</p>",
        escape(&loaded.source.name),
        data.len(),
        data.span_days(),
        escape(&loaded.source.time_scale),
        loaded.fit_offset.len(),
        per_hour(a.fmin_cpd)
    );
    if !loaded.source.notes.is_empty() {
        h.push_str("<h2>Notes on the input</h2><ul>");
        for n in &loaded.source.notes {
            let _ = write!(h, "<li>{}</li>", escape(n));
        }
        h.push_str("</ul>");
    }
    let s = &a.single;
    let _ = write!(
        h,
        "<h2>One period or two</h2><p>Standard errors are scaled by the reduced &chi;&sup2; and by the red-noise factor &beta; of the residuals.</p>\
         <p>Best single period: <b>{:.5} &plusmn; {:.5} h</b> (order {}, BIC {:.1}, rms {:.4} mag){}.</p>",
        24.0 * s.period_days(0),
        24.0 * s.sigma_freqs_cpd[0] / (s.freqs_cpd[0] * s.freqs_cpd[0]),
        s.order,
        s.bic,
        s.rms_residual_mag,
        if a.single_monomodal.is_some() {
            " &mdash; doubled from a single-peaked fit of large amplitude"
        } else {
            ""
        }
    );
    if let Some(two) = &a.two {
        let _ = write!(
            h,
            "<p>Best two-period fit: f1 = <b>{:.5} &plusmn; {:.5}</b>/h (P1 = {:.4} h), f2 = <b>{:.5} &plusmn; {:.5}</b>/h (P2 = {:.4} h), order {}, BIC {:.1}, rms {:.4} mag.</p>\
             <p>BIC(single) &minus; BIC(two) = {:.1}: the single period is <b>{}</b> (threshold {}).</p>",
            per_hour(two.freqs_cpd[0]),
            per_hour(two.sigma_freqs_cpd[0]),
            24.0 * two.period_days(0),
            per_hour(two.freqs_cpd[1]),
            per_hour(two.sigma_freqs_cpd[1]),
            24.0 * two.period_days(1),
            two.order,
            two.bic,
            two.rms_residual_mag,
            a.delta_bic.unwrap_or(f64::NAN),
            if a.single_period_rejected {
                "rejected"
            } else {
                "not rejected"
            },
            tumble::tolerances::FIT_BIC_STRONG_EVIDENCE
        );
        h.push_str("<h3>Significant terms</h3><table><tr><th>j</th><th>k</th><th>freq (/h)</th><th>amplitude (mag)</th><th>S/N</th></tr>");
        for t in two.terms.iter().filter(|t| t.significant) {
            let _ = write!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{:.5}</td><td>{:.4}</td><td>{:.1}</td></tr>",
                t.term.j,
                t.term.k,
                per_hour(t.freq_cpd.abs()),
                t.amplitude_mag,
                t.snr
            );
        }
        h.push_str("</table>");
    }
    h.push_str("<h2>Two-period candidates</h2><table><tr><th>rank</th><th>f1 (/h)</th><th>f2 (/h)</th><th>P1 (h)</th><th>P2 (h)</th><th>BIC</th><th>&Delta;BIC</th><th>reduced &chi;&sup2;</th></tr>");
    let best = a.candidates.first().map_or(0.0, |c| c.rank_bic);
    for (i, c) in a.candidates.iter().enumerate() {
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{:.5}</td><td>{:.5}</td><td>{:.4}</td><td>{:.4}</td><td>{:.1}</td><td>{:.1}</td><td>{:.3}</td></tr>",
            i + 1,
            per_hour(c.fit.freqs_cpd[0]),
            per_hour(c.fit.freqs_cpd[1]),
            24.0 * c.fit.period_days(0),
            24.0 * c.fit.period_days(1),
            c.rank_bic,
            c.rank_bic - best,
            c.fit.reduced_chi2
        );
    }
    h.push_str("</table><p>Candidates within &Delta;BIC &lt; 10 of the best are not distinguished by these data.</p>");
    if let Some(p) = &summary.published {
        h.push_str("<h2>Published values</h2><ul>");
        if let Some(s) = &p.single {
            let _ = write!(
                h,
                "<li>Single period: fitted {:.5} h, published {} h: {:+.5} h ({:+.3}%, {:+.1} standard errors). \
                 The fit held at the published period has a BIC {:+.1} from the best.</li>",
                finite(s.fitted_period_hours),
                json_number(Some(s.published_period_hours)),
                finite(s.difference_hours),
                finite(s.difference_percent),
                finite(s.difference_sigmas),
                finite(s.bic_at_published_minus_best)
            );
        }
        if let Some(q) = &p.pair {
            let (rank, f1, f2, d1, d2, dbic) = match &q.nearest_candidate {
                Some(n) => (
                    n.rank.to_string(),
                    finite(n.f1_per_hour),
                    finite(n.f2_per_hour),
                    finite(n.f1_minus_published_per_hour),
                    finite(n.f2_minus_published_per_hour),
                    finite(n.delta_bic),
                ),
                None => (
                    "null".into(),
                    f64::NAN,
                    f64::NAN,
                    f64::NAN,
                    f64::NAN,
                    f64::NAN,
                ),
            };
            let _ = write!(
                h,
                "<li>Pair: published ({}, {})/h; nearest candidate rank {} at ({:.5}, {:.5})/h, off by ({:+.5}, {:+.5})/h, &Delta;BIC {:.1} from the best. \
                 The fit held at the published pair has a BIC {:+.1} from the best two-period fit.</li>",
                json_number(Some(q.published_f1_per_hour)),
                json_number(Some(q.published_f2_per_hour)),
                rank,
                f1,
                f2,
                d1,
                d2,
                dbic,
                q.bic_at_published_minus_best_two.map_or(f64::NAN, finite)
            );
        }
        h.push_str("</ul>");
    }
    let list = &summary.competing_candidates_readings;
    if list.len() > 1 {
        h.push_str(
            "<h2>Admissible readings of every competing candidate (&Delta;BIC &lt; 10)</h2><ul>",
        );
        for c in list {
            let _ = write!(
                h,
                "<li>rank {} ({:.5}, {:.5})/h, &Delta;BIC {:.1}: {} admissible readings",
                c.rank,
                finite(c.f1_per_hour),
                finite(c.f2_per_hour),
                finite(c.delta_bic),
                c.admissible_readings.len()
            );
            h.push_str("<ul>");
            for r in c
                .admissible_readings
                .iter()
                .filter(|r| r.forbidden_terms == 0)
                .take(6)
            {
                let _ = write!(
                    h,
                    "<li>[{}] {}</li>",
                    escape(&r.basis),
                    escape(&r.description)
                );
            }
            h.push_str("</ul>");
            h.push_str("</li>");
        }
        h.push_str("</ul><p>Only readings with no ellipsoid-forbidden term are listed here; interpretations.json has them all for the best candidate.</p>");
    }
    if !readings.is_empty() {
        h.push_str("<h2>Physical readings of (f1, f2)</h2><table><tr><th>reading</th><th>admissible</th><th>fraction of shapes</th><th>ellipsoid-forbidden terms</th><th>why not / solved state</th></tr>");
        for br in readings {
            let r = &br.reading;
            let detail = match (&r.reason, &r.state) {
                (Some(reason), _) => escape(reason),
                (None, Some(st)) => format!(
                    "x = {:.4}, k&sup2; = {:.4}, theta {:.1}&ndash;{:.1} deg at semi-axes {:.3}, {:.3}, {:.3}",
                    st.x,
                    st.k2,
                    st.theta_min_deg,
                    st.theta_max_deg,
                    st.semi_axes_km[0],
                    st.semi_axes_km[1],
                    st.semi_axes_km[2]
                ),
                _ => String::new(),
            };
            let _ = write!(
                h,
                "<tr><td style=\"text-align:left\">[{}] {}</td><td>{}</td><td>{:.2}</td><td>{}</td><td style=\"text-align:left\">{}</td></tr>",
                escape(&br.basis),
                escape(&r.description),
                if r.admissible { "yes" } else { "no" },
                r.admissible_fraction,
                r.forbidden_terms.len(),
                detail
            );
        }
        h.push_str("</table>");
    }
    h.push_str("<h2>Spectrum peaks (dirty)</h2><table><tr><th>freq (/h)</th><th>period (h)</th><th>S/N</th></tr>");
    for p in peaks.iter().take(15) {
        let _ = write!(
            h,
            "<tr><td>{:.5}</td><td>{:.4}</td><td>{:.1}</td></tr>",
            per_hour(p.freq_cpd),
            24.0 / p.freq_cpd,
            p.snr
        );
    }
    h.push_str("</table><h2>Plots</h2><img src=\"folded.svg\" width=\"100%\"><img src=\"spectrum.svg\" width=\"100%\"><img src=\"residuals.svg\" width=\"100%\"></body></html>");
    h
}

/// The terminal's summary.
pub(crate) fn print_summary(a: &Analysis, report: &Report) {
    outln!(
        "best single period: {:.5} h (order {}, BIC {:.1})",
        24.0 * a.single.period_days(0),
        a.single.order,
        a.single.bic
    );
    match &a.two {
        Some(two) => {
            outln!(
                "best two-period fit: f1 = {:.5} +- {:.5} /h, f2 = {:.5} +- {:.5} /h (order {}, BIC {:.1})",
                per_hour(two.freqs_cpd[0]),
                per_hour(two.sigma_freqs_cpd[0]),
                per_hour(two.freqs_cpd[1]),
                per_hour(two.sigma_freqs_cpd[1]),
                two.order,
                two.bic
            );
            outln!(
                "BIC(single) - BIC(two) = {:.1}: single period {}",
                a.delta_bic.unwrap_or(f64::NAN),
                if a.single_period_rejected {
                    "rejected"
                } else {
                    "not rejected (no second period needed)"
                }
            );
        }
        None => outln!("no two-period fit could be made"),
    }
    if report.verdict == tumble::analysis::Verdict::CannotAnswer {
        outln!("verdict: the data cannot answer (see the notes)");
    }
    if report.single_period_rejected {
        for r in report.readings_ranked.iter().filter(|r| r.refined).take(3) {
            outln!(
                "reading {} (misfit {:.1}): {}",
                r.rank,
                r.score,
                r.reading.description
            );
        }
        if report.indistinguishable_readings > 1 {
            outln!(
                "{} readings are within {} of the best misfit: the data do not tell them apart",
                report.indistinguishable_readings,
                tumble::analysis::INDISTINGUISHABLE_DCHI2
            );
        }
    }
}
