use std::time::Instant;
use tumble::recovery::{RecoveryOptions, draw_case, observe, truth};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let idx: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let seed: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let opts = RecoveryOptions {
        seed,
        ..Default::default()
    };
    let c = draw_case(&opts, idx);
    let obs = observe(&c).unwrap();
    let tr = truth(&c, &obs).unwrap();
    let data = obs.fit_data().unwrap();
    let e = [1.0 / c.p_phi_l_days, 1.0 / c.p_psi_days];
    println!(
        "case {:?} {:?} {:?} x={:.3} T={:.3} N={} fphiL={:.5} fpsi={:.5} snr_needed={:.1} needed={:?}",
        c.pattern,
        c.photometry,
        c.mode,
        c.x,
        data.span_days(),
        data.len(),
        e[0],
        e[1],
        tr.weakest_needed_snr,
        tr.needed
    );
    for l in tr.lines.iter().take(10) {
        println!(
            "  true line ({},{}) f={:.5} A={:.4} snr={:.1}",
            l.n_l, l.m_l, l.freq_cpd, l.amplitude_mag, l.snr
        );
    }
    let t = Instant::now();
    let fa = tumble::fitting::analyze(&data, &opts.analysis.search, &tumble::progress::NoProgress)
        .unwrap();
    eprintln!(
        "fitting::analyze {:.2} s pairs {}",
        t.elapsed().as_secs_f64(),
        fa.pairs_scanned
    );
    let t = Instant::now();
    let rep =
        tumble::analysis::analyze(&data, &opts.analysis, &tumble::progress::NoProgress).unwrap();
    eprintln!(
        "analysis::analyze {:.2} s readings {}",
        t.elapsed().as_secs_f64(),
        rep.readings_ranked.len()
    );
    let fit = &rep.fit;
    println!(
        "  VERDICT {:?} trend dBIC {:?} notes {:?}",
        rep.verdict, rep.trend_delta_bic, rep.notes
    );
    let res = 1.0 / data.span_days();
    let coords = |f: f64| tumble::lattice::nearest_combination(f, e, 12, 0.1 * res).map(|x| x.0);
    for l in &fit.lines {
        println!(
            "  line f={:.5} A={:.4} snr={:.1} sig={:.2e} truth={:?}",
            l.freq_cpd,
            l.amplitude_mag,
            l.snr,
            l.sigma_freq_cpd,
            coords(l.freq_cpd)
        );
    }
    for r in &fit.relation_lattices {
        println!(
            "  rel g=({:.5},{:.5}) score={:.1} n={} truth={:?},{:?}",
            r.g_cpd[0],
            r.g_cpd[1],
            r.score,
            r.explained.len(),
            coords(r.g_cpd[0]),
            coords(r.g_cpd[1])
        );
    }
    println!(
        "  single P={:.5} d bic={:.1}; dBIC={:?} rejected={}",
        fit.single.period_days(0),
        fit.single.bic,
        fit.delta_bic,
        fit.single_period_rejected
    );
    for (i, cd) in fit.candidates.iter().enumerate() {
        println!(
            "  cand {} f=({:.5},{:.5}) bic={:.1} chi2r={:.3} seed={:?} truth={:?},{:?}",
            i,
            cd.fit.freqs_cpd[0],
            cd.fit.freqs_cpd[1],
            cd.fit.bic,
            cd.fit.reduced_chi2,
            cd.seed_cpd,
            coords(cd.fit.freqs_cpd[0]),
            coords(cd.fit.freqs_cpd[1])
        );
    }
    if let Some(two) = &fit.two {
        println!(
            "  two f=({:.5},{:.5}) order {} bic {:.1} chi2r {:.2}",
            two.freqs_cpd[0], two.freqs_cpd[1], two.order, two.bic, two.reduced_chi2
        );
        let mut ts: Vec<_> = two.terms.iter().filter(|t| t.significant).collect();
        ts.sort_by(|a, b| b.amplitude_mag.total_cmp(&a.amplitude_mag));
        for t in ts.iter().take(12) {
            println!(
                "     term ({},{}) f={:.5} A={:.4} snr={:.1} truth={:?}",
                t.term.j,
                t.term.k,
                t.freq_cpd,
                t.amplitude_mag,
                t.snr,
                coords(t.freq_cpd.abs())
            );
        }
    }
    if let Some(l) = &rep.lattice {
        println!(
            "  lattice g=({:.5},{:.5}) index {} truth={:?},{:?}",
            l.g_cpd[0],
            l.g_cpd[1],
            l.index,
            coords(l.g_cpd[0]),
            coords(l.g_cpd[1])
        );
    }
    if let (Some(mode), Some(l), Some(two)) = (c.mode, &rep.lattice, &fit.two) {
        let common = tumble::analysis::CommonLines::fit(
            &data,
            l.g_cpd,
            0.5 / data.span_days(),
            fit.fmax_cpd,
            two.reduced_chi2.max(1.0),
        );
        let show = |name: &str, mode, pl, ps| {
            if let Some(d) =
                tumble::analysis::state_misfit(&common, mode, pl, ps, &opts.analysis.rank, true)
            {
                println!(
                    "  {name} {mode} chi2 {:.1} shape {:?} asp {:.1} ph {:.1} pa {:.1} scale {:.2}",
                    d.chi2, d.shape, d.aspect_deg, d.phase_deg, d.sun_position_angle_deg, d.scale
                );
                for l in &d.lines {
                    if l.2 > 3.0 * l.3 || l.4 > 0.01 {
                        println!(
                            "     {:?} f={:.4} data {:.4}+-{:.4} model {:.4}",
                            l.0, l.1, l.2, l.3, l.4
                        );
                    }
                }
            } else {
                println!("  {name}: no misfit");
            }
        };
        match rep.readings_ranked.iter().find(|r| {
            r.reading.mode == mode
                && ((r.reading.p_phi_l_days / c.p_phi_l_days) - 1.0).abs() < 0.01
                && ((r.reading.p_psi_days / c.p_psi_days) - 1.0).abs() < 0.01
        }) {
            Some(r) => {
                println!("  TRUE is rank {}", r.rank);
                show("TRUE", mode, r.reading.p_phi_l_days, r.reading.p_psi_days)
            }
            None => println!("  TRUE not listed"),
        }
        if let Some(r) = rep.readings_ranked.first() {
            show(
                "TOP",
                r.reading.mode,
                r.reading.p_phi_l_days,
                r.reading.p_psi_days,
            );
        }
    }
    for r in rep.readings_ranked.iter().take(8) {
        println!(
            "  #{} score {:.3} {} PphiL={:.5} Ppsi={:.5}",
            r.rank, r.score, r.reading.description, r.reading.p_phi_l_days, r.reading.p_psi_days
        );
    }
}
#[allow(dead_code)]
fn _unused() {}
